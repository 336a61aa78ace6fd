/**
 * @file SurfaceProjection.h
 * @brief Projecting a point back onto a triangle surface near where it was: closest point by a local walk.
 *
 * From a start triangle, the closest point among the triangles sharing a vertex with the current one, moving
 * to that triangle until it no longer changes. Local on purpose: a boundary vertex of a hex mesh slides on the
 * part of the surface it came from and never jumps across a thin gap to another part.
 *
 * Preconditions: `start` is a triangle of `mesh`.
 */
#ifndef PolycubeHex_SurfaceProjection_h
#define PolycubeHex_SurfaceProjection_h

#include "Hex/ParametricMapping.h"
#include "Mesh/TriangleLocator.h"

namespace polycubehex
{

SurfacePoint ProjectNear(const TriangleMesh& mesh, const MeshTopology& topology, const Vec3& p, int start);

} // namespace polycubehex

#endif
