/**
 * @file SurfaceRefinement.h
 * @brief Lossless refinement of a surface whose triangles span whole parts of it (CAD tessellations), so that
 * the polycube labeling's ring neighbourhoods are local.
 *
 * The CVT's boundary term (BoundaryEnhancedCVT.h) and the relabel stages count labels over rings of triangles
 * sharing vertices. On a CAD export those rings are not local: vtkCylinderSource (48 sides, 188 triangles,
 * every vertex on a rim, the caps fans of slivers) has triangles whose 2-ring covers 54% of the surface, against
 * at most 5.1% on every model of Data/ and ../shared/data. Its labeling gave cap triangles side labels, and its
 * polycube, though valid, mapped triangles to a two-thousandth of their area; the hex mesher ground for 950 s
 * on it and left inverted hexes.
 *
 * A round splits all three edges of every triangle whose 2-ring covers more than the given fraction of the
 * area at their midpoints (1 → 4); a neighbour with one or two of its edges split is split conformingly
 * (1 → 2, or 1 → 3 with its quad cut along the shorter diagonal). Then, within planes, edges are flipped to
 * Delaunay (FlipCoplanarEdges): splitting alone keeps the slivers of a polygon's triangulation, whose thin
 * triangles along a curved rim flipped when the polycube straightened the rim, and the relabel stages then
 * gave them the side's labels. Rounds go on until every 2-ring is small enough. Splitting at midpoints and
 * flipping within a plane move no point of the surface, so the refined surface is the input's surface with
 * more triangles; orientation is kept. The same cylinder meshes in 2 s with none inverted.
 *
 * Preconditions: `mesh` is a valid surface (SurfaceCheck.h), `topology` is MeshTopology(mesh).
 */
#ifndef PolycubeHex_SurfaceRefinement_h
#define PolycubeHex_SurfaceRefinement_h

#include "Mesh/TriangleMesh.h"

#include <utility>
#include <vector>

namespace polycubehex
{

/// The rings the refinement looks at: the labeling's default ω (PolycubeParameters::RingSize).
constexpr int RefinementRings = 2;

/// The largest fraction of the surface's area covered by one triangle together with its `rings` rings.
double LargestRingAreaFraction(const TriangleMesh& mesh, const MeshTopology& topology, int rings = RefinementRings);

/**
 * Whether LargestRingAreaFraction(mesh, topology) ≤ `maximumFraction`, decided where it can be by a bound that
 * costs a pass over the vertices' neighbours instead of the rings: a triangle's two-ring lies in the stars of its
 * corners and of their neighbours (the vertices of its one-ring).
 */
bool RingsAreLocal(const TriangleMesh& mesh, const MeshTopology& topology, double maximumFraction);

struct RefinedSurface
{
  TriangleMesh Mesh;
  /// Per point, where it lies on the input: a convex combination of input points, in increasing index order
  /// (three at most unless flips joined coplanar triangles). An input point keeps its index, weight 1.
  std::vector<std::vector<std::pair<int, double>>> Sources;
  /// Per triangle, the input triangle it lies in (or, after a flip, one of the coplanar ones it overlaps).
  std::vector<int> SourceTriangle;
  int Rounds = 0;                  ///< refinement rounds applied (0: the input as it was)
  int Flips = 0;                   ///< edges flipped by FlipCoplanarEdges after the rounds
  double LargestFractionBefore = 0.0, LargestFractionAfter = 0.0; ///< LargestRingAreaFraction, both ends
};

/**
 * Delaunay flips within planes: an edge whose two triangles are coplanar (normals within 1.4e-6 rad) and whose
 * opposite angles sum to more than π is replaced by the other diagonal of their (convex) quad, pass after pass
 * until none is left. Lossless: the two new triangles cover the same part of the same plane. Each new triangle
 * takes the place (the index) of one it replaces. @return the number of flips.
 */
int FlipCoplanarEdges(TriangleMesh& mesh);

/**
 * Refines until no triangle's RefinementRings-ring covers more than `maximumFraction` of the area, at most
 * `maxRounds` rounds, and no round that would take the mesh past `maxTriangles`. Deterministic: the same
 * mesh gives the same refinement, point for point. With nothing to refine, or `maximumFraction` ≥ 1, the input
 * itself (Rounds 0).
 */
RefinedSurface RefineToLocalRings(const TriangleMesh& mesh, const MeshTopology& topology, double maximumFraction,
  int maxRounds = 8, int maxTriangles = 2000000);

} // namespace polycubehex

#endif
