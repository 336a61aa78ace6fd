/**
 * @file HexUntangling.h
 * @brief Unfolds the inverted hexes of a mesh, or relaxes its worst ones, by moving the free vertices around them
 * together.
 *
 * The guarded smoothing (HexSmoothing.h) moves one vertex at a time and never lets the worst hex around it get
 * worse, so it cannot leave a fold that needs several vertices to move together, or a neighbour to get worse
 * for a while. Here the free vertices of a region of hex rings around the inverted hexes move together,
 * minimizing the foldover-free energy of Garanzha et al. 2021 ("Foldover-free maps in 50 lines of code") in
 * 3D: per Jacobian sample of every hex of the region (the 8 corners and the centre, where vtkMeshQuality's
 * scaled Jacobian looks), with J the sample's three edge vectors over the hex's initial mean edge length,
 * D = det J and χ(D) = (D + sqrt(ε² + D²)) / 2, the energy tr(JᵀJ) / χ(D)^(2/3) + (D² + 1) / χ(D), by L-BFGS
 * while ε shrinks (once every sample is unfolded, ε = 1e-10: χ(D) = D to rounding, a true barrier). UntangleHexes
 * keeps its result only when fewer hexes are inverted; RelaxHexes leaves that choice to its caller. The energy's
 * hexes (and the sliding vertices' projections) are evaluated in parallel (Parallel.h), in chunks of a fixed
 * size with the gradient gathered per vertex in a fixed order, so the result does not depend on the cores.
 *
 * Preconditions: hexes in VTK_HEXAHEDRON order (HexMesh.h); `fixed` has one entry per point.
 */
#ifndef PolycubeHex_HexUntangling_h
#define PolycubeHex_HexUntangling_h

#include "Hex/HexMesh.h"

#include <functional>
#include <vector>

namespace polycubehex
{

/**
 * @param fixed per point, non-zero for vertices that must not move (the boundary, when it must stay on the
 *   input surface).
 * @param rings how many rings of hexes (sharing a vertex) around the inverted ones form the region.
 * @return the number of hexes left with a scaled Jacobian ≤ 0.
 */
int UntangleHexes(HexMesh& mesh, const std::vector<char>& fixed, int rings = 2);

/// A plane a boundary vertex may slide in (its surface's tangent plane): unit, orthogonal tangents.
struct SlidingPlane
{
  bool Slides = false;
  Vec3 Tangents[2] = { { 1.0, 0.0, 0.0 }, { 0.0, 1.0, 0.0 } };
};

/// Where a sliding vertex v goes for a point p of its plane (onto the surface it must stay on).
using SurfaceProjector = std::function<Vec3(int v, const Vec3& p)>;

/**
 * Relaxes the hexes with seeds[h] set and `rings` rings around them with the same energy (which weighs every
 * hex's distortion, not only the worst's), unfolding first, then `stages` more ε stages (100 L-BFGS steps
 * each). Vertices with planes[v].Slides move in their plane only; each evaluation puts them where `projector`
 * says (the gradient treats the projection as the identity, the line search sees the true energy); the caller
 * decides whether to keep the result (nothing here guarantees the minimum rises). Returns the number of
 * vertices that moved.
 */
int RelaxHexes(HexMesh& mesh, const std::vector<char>& seeds, const std::vector<char>& fixed,
  const std::vector<SlidingPlane>& planes, const SurfaceProjector& projector, int rings = 2, int stages = 2);

} // namespace polycubehex

#endif
