/**
 * @file PatchUntangling.h
 * @brief Lays out again, fold-free, the neighbourhoods of the folds that single vertex moves cannot undo.
 *
 * A fan squeezed into the reflex corner of a polycube face (PolycubeUntangling.h moves one vertex at a time) needs
 * its whole neighbourhood laid out again: the triangles around the folds, in every chart they touch, with each
 * vertex moving along the axes that no chart fixes, are re-mapped by the foldover-free method of Garanzha et al.
 * 2021 ("Foldover-free maps in 50 lines of code"), the patch's outline fixed.
 *
 * Preconditions: `labels` and `coordinates` come from DeformToPolycube on the same mesh (every chart planar).
 */
#ifndef PolycubeHex_PatchUntangling_h
#define PolycubeHex_PatchUntangling_h

#include "Mesh/TriangleMesh.h"

#include <map>
#include <vector>

namespace polycubehex
{

/// Patch layouts already computed (see UntanglePatches).
struct PatchLayoutCache
{
  /// A patch's signature (its triangles, their labels, their vertices' coordinates) → its unknowns' layout.
  std::map<std::vector<double>, std::vector<double>> Layouts;
};

/**
 * For what single moves cannot unfold (a fan squeezed into the reflex corner of a face): the triangles within 5
 * vertex rings of the flipped ones, in whatever charts, split into patches that share no vertex; each patch —
 * every vertex moving along the axes that no chart fixes — is laid out again by the foldover-free map of
 * Garanzha et al. 2021 (the map from the input triangles, flattened, minimizing a regularized distortion while
 * its ε shrinks, by L-BFGS), each triangle in its own chart's plane, the patch's outline fixed; kept when its
 * flipped triangles decrease. The ε stages stop after 8 without fewer inverted triangles (an outline may admit
 * no unfolded layout). Patches share no vertex, so their layouts are independent: they run in parallel
 * (Parallel.h), with the same result as one after the other. Two rounds, the second on what the first left.
 * @param cache layouts of earlier calls: a patch with the same triangles, labels and coordinates as one laid out
 * before takes that layout again without solving (callers that try many labelings which differ only locally
 * would otherwise lay out every unchanged patch again); may be null.
 * @param reach the patches reach 5 · reach vertex rings around the folds instead of 5: on a finer mesh the same
 * fold spans more rings (Polycube.h, "reach").
 * @return the number of flipped triangles left.
 */
int UntanglePatches(const TriangleMesh& mesh, const MeshTopology& topology, const std::vector<int>& labels,
  double flipThreshold, std::vector<Vec3>& coordinates, PatchLayoutCache* cache = nullptr, int reach = 1);

} // namespace polycubehex

#endif
