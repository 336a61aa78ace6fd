/**
 * @file SurfaceSmoothing.h
 * @brief Taubin's λ|μ smoothing of a closed triangle surface (Taubin 1995): a low-pass filter of the vertex
 * positions that removes noise at the scale of the edges without the shrinkage of plain Laplacian smoothing.
 *
 * Each iteration moves every vertex by λ (then by μ < −λ) times the umbrella vector, the mean of its
 * neighbours minus itself, all vertices at once (so the result does not depend on the vertex order). With
 * λ = 0.5, μ = −0.53 the pass band ends at k ≈ 0.1 of the umbrella operator's spectrum.
 *
 * Preconditions: `topology` is MeshTopology(mesh). The triangles are unchanged: what is computed on the
 * smoothed points (a labeling, a polycube surface) holds for the same triangles at the input's points.
 */
#ifndef PolycubeHex_SurfaceSmoothing_h
#define PolycubeHex_SurfaceSmoothing_h

#include "Mesh/TriangleMesh.h"

#include <vector>

namespace polycubehex
{

/// The points of `mesh` after `iterations` λ|μ iterations (none: the points as they are).
std::vector<Vec3> TaubinSmoothedPoints(const TriangleMesh& mesh, const MeshTopology& topology, int iterations);

} // namespace polycubehex

#endif
