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
 * move, in index order, sweep after sweep, while a sweep lowers the number of flipped triangles.
 *
 * Preconditions: `labels` and `coordinates` come from DeformToPolycube on the same mesh (every chart planar).
 */
#ifndef PolycubeHex_PolycubeUntangling_h
#define PolycubeHex_PolycubeUntangling_h

#include "TriangleMesh.h"

#include <vector>

namespace polycubehex
{

/// Twice the area of triangle t on the polycube, signed by its label: > 0 when it faces its label's direction.
double SignedPolycubeArea(const TriangleMesh& mesh, const std::vector<int>& labels, const std::vector<Vec3>& x, int t);

/**
 * Moves the vertices around flipped triangles along their free axes, at most `maxSweeps` sweeps.
 * @param flipThreshold a triangle counts as flipped when SignedPolycubeArea is at or below this.
 * @return the number of flipped triangles left.
 */
int UntanglePolycube(const TriangleMesh& mesh, const MeshTopology& topology, const std::vector<int>& labels,
  double flipThreshold, int maxSweeps, std::vector<Vec3>& coordinates);

/**
 * For what single moves cannot unfold (a fan squeezed into the reflex corner of a face): per chart with flipped
 * triangles, a patch of 5 vertex rings around them — in every chart it reaches, each vertex moving along the
 * axes that no chart fixes — is laid out again by the foldover-free map of Garanzha et al. 2021 (the map from
 * the input triangles, flattened, minimizing a regularized distortion while its ε shrinks, by L-BFGS), each
 * triangle in its own chart's plane, the patch's outline fixed; kept when the flipped triangles decrease. The ε
 * stages stop after 20 without fewer inverted triangles (an outline may admit no unfolded layout), and a patch
 * laid out in vain is not tried again on unchanged triangles and coordinates.
 * @return the number of flipped triangles left.
 */
int UntanglePatches(const TriangleMesh& mesh, const MeshTopology& topology, const std::vector<int>& labels,
  double flipThreshold, std::vector<Vec3>& coordinates);

} // namespace polycubehex

#endif
