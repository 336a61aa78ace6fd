/**
 * @file PolycubeUntangling.h
 * @brief Unfolds a polycube surface by moving vertices along the axes that no chart plane fixes.
 *
 * On the polycube surface every vertex has its coordinate along axis d fixed by the plane of the ±d chart it
 * belongs to; the other coordinates are free: two inside a chart, one along a polycube edge, none at a corner.
 * The least-squares fit (PolycubeDeformation.h) can fold triangles inside a chart, typically at the concave
 * corner of a non-convex face, where no convex-combination map is fold-free either. Along its free axes the
 * signed area of every triangle around a vertex is linear in the vertex's position, so the position that
 * maximizes the smallest distance to the opposite edges (the Chebyshev centre of the star's kernel, a linear
 * program in at most three unknowns, solved exactly by enumerating its vertices) unfolds the whole star
 * whenever the kernel is not empty, and otherwise lifts its worst triangle. Vertices around flipped triangles
 * move, in index order, sweep after sweep, while a sweep lowers the number of flipped triangles. A move sees only
 * its vertex's neighbours, so the classes of moving vertices linked through neighbours are swept in parallel,
 * with the result of one sweep in index order. What single moves cannot unfold, PatchUntangling.h lays out again.
 *
 * Preconditions: `labels` and `coordinates` come from DeformToPolycube on the same mesh (every chart planar).
 */
#ifndef PolycubeHex_PolycubeUntangling_h
#define PolycubeHex_PolycubeUntangling_h

#include "Mesh/TriangleMesh.h"

#include <vector>

namespace polycubehex
{

/// Twice the area of triangle t on the polycube, signed by its label: > 0 when it faces its label's direction.
double SignedPolycubeArea(const TriangleMesh& mesh, const std::vector<int>& labels, const std::vector<Vec3>& x, int t);

/**
 * Moves the vertices around flipped triangles along their free axes, at most `maxSweeps` sweeps.
 * @param flipThreshold a triangle counts as flipped when SignedPolycubeArea is at or below this.
 * @param movable per vertex, nonzero where it may move; null: everywhere.
 * @return the number of flipped triangles left.
 */
int UntanglePolycube(const TriangleMesh& mesh, const MeshTopology& topology, const std::vector<int>& labels,
  double flipThreshold, int maxSweeps, std::vector<Vec3>& coordinates, const std::vector<char>* movable = nullptr);

/// Per vertex, bit d set when a ±d chart fixes its d-coordinate.
std::vector<int> PolycubeFixedAxes(const TriangleMesh& mesh, const std::vector<int>& labels);

/// The triangles whose SignedPolycubeArea is at or below `threshold`.
int CountFlippedPolycubeTriangles(
  const TriangleMesh& mesh, const std::vector<int>& labels, const std::vector<Vec3>& x, double threshold);

namespace detail
{
/// One constraint of a star's linear program in the unknowns z = (the m free coordinates, r):
/// Coefficients · free + Height · r >= Bound (Height = -1 for a triangle's distance, 0 for the bounding box).
struct StarConstraint
{
  double Coefficients[2] = { 0.0, 0.0 };
  double Height = 0.0;
  double Bound = 0.0;
  double Value(const double* free, double r, int m) const
  {
    double value = this->Height * r;
    for (int j = 0; j < m; ++j)
    {
      value += this->Coefficients[j] * free[j];
    }
    return value - this->Bound;
  }
};

/**
 * The star's Chebyshev centre: max r subject to the constraints (each within `tolerance`), found by enumerating
 * the vertices of the arrangement (every choice of m + 1 tight constraints) in the order i < j (< k); ties go to
 * the first. Its free coordinates are written to `best`. With `vectorized`, a program with m = 2 and at most 32
 * constraints has all its vertices solved at once by a vectorized kernel, with the same bits as the vertex-by-vertex
 * solves (Eigen's 3 × 3 inverse), which the other programs use.
 * @return r, or -infinity when no vertex is feasible.
 */
double ChebyshevCentre(const std::vector<StarConstraint>& constraints, int m, double tolerance, double* best,
  std::vector<double>& scratch, bool vectorized = true);
} // namespace detail

} // namespace polycubehex

#endif
