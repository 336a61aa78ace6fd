/**
 * @file StarQuality.h
 * @brief The scaled Jacobians of the hexes around one vertex while only that vertex moves, and the figures the
 * smoothing's climbs read off them (HexSmoothing.h): the worst, the sum and a soft minimum.
 */
#ifndef PolycubeHex_StarQuality_h
#define PolycubeHex_StarQuality_h

#include "Hex/HexMesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace polycubehex
{

/// Sharpness k of the soft minimum −log Σ exp(−k J) / k that the optimization climbs.
constexpr double SoftMinimumSharpness = 20.0;

// The Jacobian samples of the hexes around one vertex while only that vertex moves (its climb evaluates them
// many times): per hex, HexJacobianSamples values, the hexes in the order of `hexes`' row.
class StarJacobians
{
public:
  StarJacobians(const HexMesh& mesh, const CompressedRows& hexes, int v)
    : Values(HexJacobianSamples * static_cast<size_t>(hexes.RowSize(v)))
  {
    double* values = this->Values.data();
    for (const int* h = hexes.RowBegin(v); h != hexes.RowEnd(v); ++h, values += HexJacobianSamples)
    {
      const Hex& hex = mesh.Hexes[*h];
      this->Hexes.emplace_back(
        mesh, *h, static_cast<int>(std::find(hex.begin(), hex.end(), v) - hex.begin()), values);
    }
  }

  /// The samples of the last evaluation, or of the construction.
  const std::vector<double>& Samples() const { return this->Values; }

  const std::vector<double>& Evaluate(const HexMesh& mesh)
  {
    for (size_t k = 0; k < this->Hexes.size(); ++k)
    {
      this->Hexes[k].Evaluate(mesh, this->Values.data() + HexJacobianSamples * k);
    }
    return this->Values;
  }

private:
  std::vector<MovingCornerJacobians> Hexes;
  std::vector<double> Values;
};

// From a star's samples: the worst hex's scaled Jacobian (as the minimum of HexScaledJacobian over the hexes).
inline double WorstOf(const std::vector<double>& samples)
{
  double worst = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < samples.size(); k += HexJacobianSamples)
  {
    worst = std::min(worst, *std::min_element(samples.data() + k, samples.data() + k + HexJacobianSamples));
  }
  return worst;
}

// The sum of the hexes' scaled Jacobians.
inline double SumOf(const std::vector<double>& samples)
{
  double sum = 0.0;
  for (size_t k = 0; k < samples.size(); k += HexJacobianSamples)
  {
    sum += *std::min_element(samples.data() + k, samples.data() + k + HexJacobianSamples);
  }
  return sum;
}

// A soft minimum over every sample: smooth where a hex's own minimum switches samples.
inline double SoftMinimumOf(const std::vector<double>& samples)
{
  double worst = std::numeric_limits<double>::infinity();
  for (double c : samples)
  {
    worst = std::min(worst, c);
  }
  double sum = 0.0;
  for (double c : samples)
  {
    sum += std::exp(-SoftMinimumSharpness * (c - worst));
  }
  return worst - std::log(sum) / SoftMinimumSharpness;
}

} // namespace polycubehex

#endif
