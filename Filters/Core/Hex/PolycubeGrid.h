/**
 * @file PolycubeGrid.h
 * @brief The axis-aligned grid of unit cells filling a quantized polycube: the parametric-domain hex mesh.
 *
 * A cell is inside when the ray from its centre along +X leaves the solid once more than it enters it: the ray
 * runs at half-integer Y and Z, where it can only cross ±X faces (at integer X), and is nudged by an
 * irrational fraction of a cell so that it never runs along a triangle edge inside a face. A column whose
 * crossings do not alternate means the polycube surface overlaps itself.
 *
 * Preconditions: the surface's chart planes lie at integers (PolycubeQuantization.h), no triangle is flipped.
 */
#ifndef PolycubeHex_PolycubeGrid_h
#define PolycubeHex_PolycubeGrid_h

#include "Hex/HexMesh.h"

#include <string>
#include <vector>

namespace polycubehex
{

/**
 * @param lattice the polycube surface in lattice units; @param labels 0..5 per triangle.
 * @return the hexes (vertices at integer points, shared); empty with `error` set on failure.
 */
HexMesh FillPolycube(const TriangleMesh& lattice, const std::vector<int>& labels, std::string& error);

} // namespace polycubehex

#endif
