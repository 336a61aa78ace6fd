/**
 * @file Pillowing.h
 * @brief One pillow layer: a new layer of hexes between the grid's boundary and the surface.
 *
 * Every boundary vertex is duplicated: the copy stays where the vertex was (on the surface, with its surface
 * point and parametric position) and becomes the new boundary, the original moves inward by `depth` times the
 * mean length of its boundary edges or its shortest inward hex edge, whichever is shorter (so that the two sides
 * of a part one cell thick never meet), along the sum of the normals of the polycube faces it lies on (so that a
 * vertex on a polycube edge moves diagonally and one at a corner along the cube diagonal); every boundary quad
 * (a, b, c, d), outward, gets the hex (a, b, c, d, a′, b′, c′, d′). A grid hex on a polycube edge had two
 * boundary faces; after pillowing none has more than one, which is what pillowing is for.
 *
 * Preconditions: the boundary quads form a closed, consistently outward surface.
 */
#ifndef PolycubeHex_Pillowing_h
#define PolycubeHex_Pillowing_h

#include "Hex/ParametricMapping.h"

namespace polycubehex
{

/**
 * @param mesh the hex mesh on the shape; @param parametric its vertices in the parametric domain (cells);
 * @param map boundary flags, surface points and face counts per vertex, extended for the new vertices.
 */
void Pillow(HexMesh& mesh, std::vector<Vec3>& parametric, ParametricMap& map, double depth);

} // namespace polycubehex

#endif
