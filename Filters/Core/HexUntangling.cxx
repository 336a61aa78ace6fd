#include "HexUntangling.h"

#include "LBFGS.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace polycubehex
{

namespace
{
constexpr int EpsilonStages = 50;
constexpr int StallStages = 20;
constexpr int IterationsPerStage = 100;

// Each Jacobian sample of a hex is three edge vectors, each a combination of the 8 vertices: at a corner the
// three edges leaving it (right-handed), at the centre the principal axes over 4 (Verdict's).
struct SampleTable
{
  double Coefficients[HexJacobianSamples][3][8] = {};
  SampleTable()
  {
    constexpr int cornerEdges[8][3] = { { 1, 3, 4 }, { 2, 0, 5 }, { 3, 1, 6 }, { 0, 2, 7 }, { 7, 5, 0 },
      { 4, 6, 1 }, { 5, 7, 2 }, { 6, 4, 3 } };
    for (int c = 0; c < 8; ++c)
    {
      for (int k = 0; k < 3; ++k)
      {
        this->Coefficients[c][k][cornerEdges[c][k]] += 1.0;
        this->Coefficients[c][k][c] -= 1.0;
      }
    }
    constexpr double axes[3][8] = { { -1, 1, 1, -1, -1, 1, 1, -1 }, { -1, -1, 1, 1, -1, -1, 1, 1 },
      { -1, -1, -1, -1, 1, 1, 1, 1 } };
    for (int k = 0; k < 3; ++k)
    {
      for (int v = 0; v < 8; ++v)
      {
        this->Coefficients[8][k][v] = axes[k][v] / 4.0;
      }
    }
  }
};

const SampleTable& Samples()
{
  static const SampleTable table;
  return table;
}

struct HexProblem
{
  const HexMesh* Mesh = nullptr;
  std::vector<int> Hexes;           // of the region
  std::vector<double> InverseScale; // per region hex
  std::vector<int> Unknown;         // per point: index of its first coordinate in z, or -1
  double Epsilon = 1.0;

  Eigen::Vector3d Point(const Eigen::VectorXd& z, int v) const
  {
    const int u = this->Unknown[v];
    return u >= 0 ? Eigen::Vector3d(z[u], z[u + 1], z[u + 2])
                  : Eigen::Vector3d(this->Mesh->Points[v][0], this->Mesh->Points[v][1], this->Mesh->Points[v][2]);
  }

  double Energy(const Eigen::VectorXd& z, Eigen::VectorXd* gradient, double* minimumDeterminant = nullptr) const
  {
    const SampleTable& table = Samples();
    if (gradient)
    {
      gradient->setZero(z.size());
    }
    double energy = 0.0, worst = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < this->Hexes.size(); ++i)
    {
      const Hex& hex = this->Mesh->Hexes[this->Hexes[i]];
      Eigen::Vector3d p[8];
      for (int v = 0; v < 8; ++v)
      {
        p[v] = this->Point(z, hex[v]);
      }
      for (int s = 0; s < HexJacobianSamples; ++s)
      {
        Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
        for (int k = 0; k < 3; ++k)
        {
          for (int v = 0; v < 8; ++v)
          {
            j.col(k) += table.Coefficients[s][k][v] * p[v];
          }
        }
        j *= this->InverseScale[i];
        const double d = j.determinant();
        worst = std::min(worst, d);
        const double root = std::sqrt(this->Epsilon * this->Epsilon + d * d);
        const double chi = 0.5 * (d + root);
        const double chiPrime = 0.5 * (1.0 + d / root);
        const double trace = j.squaredNorm();
        const double shape = trace / std::cbrt(chi * chi);
        const double volume = (d * d + 1.0) / chi;
        energy += shape + volume;
        if (!gradient)
        {
          continue;
        }
        Eigen::Matrix3d cofactor;
        cofactor.col(0) = j.col(1).cross(j.col(2));
        cofactor.col(1) = j.col(2).cross(j.col(0));
        cofactor.col(2) = j.col(0).cross(j.col(1));
        const Eigen::Matrix3d dj = 2.0 * j / std::cbrt(chi * chi) -
          (2.0 / 3.0) * shape / chi * chiPrime * cofactor + (2.0 * d / chi - volume / chi * chiPrime) * cofactor;
        for (int v = 0; v < 8; ++v)
        {
          const int u = this->Unknown[hex[v]];
          if (u < 0)
          {
            continue;
          }
          Eigen::Vector3d g = Eigen::Vector3d::Zero();
          for (int k = 0; k < 3; ++k)
          {
            g += table.Coefficients[s][k][v] * dj.col(k);
          }
          g *= this->InverseScale[i];
          for (int c = 0; c < 3; ++c)
          {
            (*gradient)[u + c] += g[c];
          }
        }
      }
    }
    if (minimumDeterminant)
    {
      *minimumDeterminant = worst;
    }
    return energy;
  }
};

} // namespace

int UntangleHexes(HexMesh& mesh, const std::vector<char>& fixed, int rings)
{
  const int np = mesh.NumberOfPoints();
  const int before = CountInvertedHexes(mesh);
  if (before == 0)
  {
    return 0;
  }
  const CompressedRows hexes = VertexHexes(mesh);
  // The region: rings of hexes around the inverted ones; its free vertices are those all of whose hexes are in it.
  std::vector<char> inRegion(mesh.NumberOfHexes(), 0);
  std::vector<int> frontier;
  for (int h = 0; h < mesh.NumberOfHexes(); ++h)
  {
    if (HexScaledJacobian(mesh, h) <= 0.0)
    {
      inRegion[h] = 1;
      frontier.push_back(h);
    }
  }
  for (int ring = 0; ring < rings; ++ring)
  {
    std::vector<int> next;
    for (int h : frontier)
    {
      for (int v : mesh.Hexes[h])
      {
        for (const int* g = hexes.RowBegin(v); g != hexes.RowEnd(v); ++g)
        {
          if (!inRegion[*g])
          {
            inRegion[*g] = 1;
            next.push_back(*g);
          }
        }
      }
    }
    frontier.swap(next);
  }
  HexProblem problem;
  problem.Mesh = &mesh;
  problem.Unknown.assign(np, -1);
  int unknowns = 0;
  for (int h = 0; h < mesh.NumberOfHexes(); ++h)
  {
    if (!inRegion[h])
    {
      continue;
    }
    problem.Hexes.push_back(h);
    double length = 0.0;
    constexpr int edges[12][2] = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 }, { 4, 5 }, { 5, 6 }, { 6, 7 }, { 7, 4 },
      { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };
    for (const auto& e : edges)
    {
      const Vec3& a = mesh.Points[mesh.Hexes[h][e[0]]];
      const Vec3& b = mesh.Points[mesh.Hexes[h][e[1]]];
      length += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2])) / 12.0;
    }
    problem.InverseScale.push_back(1.0 / std::max(length, 1e-300));
    for (int v : mesh.Hexes[h])
    {
      if (fixed[v] || problem.Unknown[v] >= 0)
      {
        continue;
      }
      bool inside = true;
      for (const int* g = hexes.RowBegin(v); g != hexes.RowEnd(v); ++g)
      {
        inside = inside && inRegion[*g];
      }
      if (inside)
      {
        problem.Unknown[v] = 3 * unknowns++;
      }
    }
  }
  if (unknowns == 0)
  {
    return before;
  }
  Eigen::VectorXd z(3 * unknowns);
  for (int v = 0; v < np; ++v)
  {
    if (problem.Unknown[v] >= 0)
    {
      for (int c = 0; c < 3; ++c)
      {
        z[problem.Unknown[v] + c] = mesh.Points[v][c];
      }
    }
  }
  double minimum = 0.0;
  double energy = problem.Energy(z, nullptr, &minimum);
  problem.Epsilon = std::max(1e-3, 2.0 * std::abs(minimum));
  double best = minimum;
  int lastGain = 0;
  for (int stage = 0; stage < EpsilonStages && minimum <= 0.0 && stage - lastGain <= StallStages; ++stage)
  {
    MinimizeLBFGS(problem, z, IterationsPerStage);
    const double previous = energy;
    energy = problem.Energy(z, nullptr, &minimum);
    if (minimum > best)
    {
      best = minimum;
      lastGain = stage;
    }
    problem.Epsilon = NextEpsilon(problem.Epsilon, minimum, energy, previous);
    energy = problem.Energy(z, nullptr, &minimum);
  }
  const std::vector<Vec3> original = mesh.Points;
  for (int v = 0; v < np; ++v)
  {
    if (problem.Unknown[v] >= 0)
    {
      for (int c = 0; c < 3; ++c)
      {
        mesh.Points[v][c] = z[problem.Unknown[v] + c];
      }
    }
  }
  const int after = CountInvertedHexes(mesh);
  if (after >= before)
  {
    mesh.Points = original;
    return before;
  }
  return after;
}

} // namespace polycubehex
