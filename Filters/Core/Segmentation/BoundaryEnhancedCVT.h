/**
 * @file BoundaryEnhancedCVT.h
 * @brief Harmonic boundary-enhanced centroidal Voronoi tessellation (the paper's Eq. 1–3): clustering of
 * points x_i ∈ R^p (vertices in the SLO embedding, or triangle normals for the polycube) with a term that
 * favours clusters that are compact on the surface.
 *
 *     dist²(i, k) = ‖x_i − c_k‖² + η ñ_k(i),   ñ_k(i) = |{ j ∈ N_ω(i) : label(j) ≠ k }| / |N_ω(i)|
 *     E = Σ_i L / Σ_l dist²(i, l)⁻¹                                  (harmonic energy, Eq. 2 / Eq. 3)
 *     c_k ← Σ_i μ_ik x_i / Σ_i μ_ik,   μ_ik = (Σ_l dist²(i, k) / dist²(i, l))⁻²
 *
 * N_ω(i) is the ω-ring neighbourhood of element i, i itself included (MeshTopology::VertexRings or
 * TriangleRings); ñ is normalized by its size so that η means the same at every mesh resolution, and when a
 * cluster k other than i's own is evaluated, i counts as "not in k". Each iteration assigns every element to
 * its nearest generator under dist² (with ñ from the previous labels), updates the generators, and stops when
 * the relative energy change falls below the tolerance. η = 0 is plain (harmonic) k-means.
 *
 * μ is the K-harmonic-means membership times weight (Zhang, Hsu & Dayal 1999); dist² is clamped away from
 * zero so that an element sitting on a generator does not divide by zero.
 */
#ifndef PolycubeHex_BoundaryEnhancedCVT_h
#define PolycubeHex_BoundaryEnhancedCVT_h

#include "Common/Progress.h"
#include "Mesh/TriangleMesh.h"

#include <Eigen/Dense>

#include <cstdint>
#include <vector>

namespace polycubehex
{

struct CVTParameters
{
  double Eta = 0.0;          ///< weight of the boundary term (the paper's η, λ for polycubes)
  double Tolerance = 1e-4;   ///< on (E_i − E_{i+1}) / E_i
  int MaxIterations = 100;
  bool UnitGenerators = false; ///< renormalize the generators (clustering of unit normals)
};

struct CVTResult
{
  std::vector<int> Labels;
  Eigen::MatrixXd Generators;    ///< one row per cluster
  std::vector<double> Energy;    ///< E after each iteration
  int Iterations = 0;
  bool Converged = false;
};

/**
 * Clusters the rows of `data` around the rows of `initialGenerators`.
 * @pre neighborhoods.NumberOfRows() == data.rows(); every row of neighborhoods holds its own index.
 */
CVTResult BoundaryEnhancedCVT(const Eigen::MatrixXd& data, const CompressedRows& neighborhoods,
  const Eigen::MatrixXd& initialGenerators, const CVTParameters& parameters,
  const ProgressCallback& progress = {});

enum class SeedingMethod
{
  FarthestPoint, ///< start at row Seed mod n, then repeatedly the row farthest from those chosen
  KMeansPlusPlus ///< k-means++ D² sampling with a Mersenne twister seeded by Seed
};

/// Indices of `count` distinct rows of `data` to start the generators from; deterministic for a given seed.
std::vector<int> SeedGenerators(const Eigen::MatrixXd& data, int count, SeedingMethod method, std::uint32_t seed);

} // namespace polycubehex

#endif
