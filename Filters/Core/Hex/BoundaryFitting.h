/**
 * @file BoundaryFitting.h
 * @brief Where the hex mesh's boundary misses the input surface, and which boundary vertices should move to cover it.
 *
 * The boundary vertices of a hex mesh lie on the input (the smoothing projects them), so the boundary is never
 * off the surface at a vertex; it misses the surface where a bilinear face cuts across a tip, a thin ear or a
 * crease that no vertex sits on. Those misses are what the two-sided Hausdorff distance measures from the
 * surface's side. Each input point farther than a tolerance from the boundary pulls the vertices of the boundary
 * face nearest to it, weighted by where on the face the nearest point lies; a vertex's pull is the weighted mean
 * of the gaps. Moved by its pull (and projected back), the vertex slides on the surface towards the part its face
 * missed, as in the two-sided fitting of surface approximation (Cohen-Steiner et al.'s variational shape
 * approximation, ICP with both directions).
 *
 * The creases of a CAD tessellation (FeatureCreases) are sampled along their length and pull from closer: a crease
 * inside a polycube face (a chamfer) lies on no polycube edge, and pulled from a twentieth of an edge the boundary
 * vertices nearest to it go onto it, so that the hex edges between them run along it.
 *
 * Preconditions: `quads` are the boundary faces of `mesh` (BoundaryQuads); the tolerance and the spacing are
 * positive.
 */
#ifndef PolycubeHex_BoundaryFitting_h
#define PolycubeHex_BoundaryFitting_h

#include "Hex/HexMesh.h"

namespace polycubehex
{

struct BoundaryPulls
{
  std::vector<Vec3> Pull;    ///< per mesh vertex, the weighted mean gap (zero where nothing pulls)
  std::vector<double> Weight; ///< per mesh vertex, the sum of the weights pulling it (0: not pulled)
  double Largest = 0.0;      ///< the largest distance from an input point to the boundary
  int Misses = 0;            ///< input points farther than the tolerance
};

/// The boundary quads, each split into two triangles along the diagonal from its corner 0 to its corner 2.
TriangleMesh BoundaryTriangles(const HexMesh& mesh, const std::vector<Quad>& quads);

/// The mean length of the quads' edges (each counted once per quad).
double MeanQuadEdgeLength(const HexMesh& mesh, const std::vector<Quad>& quads);

/// The input's vertices, and points along each edge longer than `spacing` at most `spacing` apart: a CAD surface's
/// long triangles have their crease edges sampled too.
std::vector<Vec3> SurfaceSamples(const TriangleMesh& input, const MeshTopology& topology, double spacing);

/// Points along the given edges of the input (its creases), at most `spacing` apart, their ends included.
std::vector<Vec3> EdgeSamples(
  const TriangleMesh& input, const MeshTopology& topology, const std::vector<int>& edges, double spacing);

/// The pulls of the samples farther than their tolerance (one per sample) from the boundary faces.
BoundaryPulls FindBoundaryPulls(const HexMesh& mesh, const std::vector<Quad>& quads, const std::vector<Vec3>& samples,
  const std::vector<double>& tolerances);

} // namespace polycubehex

#endif
