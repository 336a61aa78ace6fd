/**
 * @file CubeAlignment.h
 * @brief The rotation that best aligns a surface's normals with the axes of a cube: a pose for HBECVT that
 * depends on the shape, not on the coordinates the surface came in.
 *
 * HBECVT labels normals against the world's axes, so its labeling — and whether the polycube is valid — follows
 * the input's pose: the real test surfaces came out valid in their given poses but only in 11 of 18 random
 * rotations (without the fallback poses). The frame maximizes the area-weighted 4-fold alignment
 *   E(R) = Σ_T A_T Σ_d ((R n_T)_d)⁴ / Σ_T A_T,
 * which is 1 when every normal lies along an axis, through the surface's fourth moment tensor of normals
 * (so each evaluation costs the same whatever the number of triangles): gradient ascent on the rotation from
 * 27 starts spread over the rotations modulo the cube's symmetries, the best kept. E is invariant under the
 * cube's 24 rotations; the one returned orders the axes by decreasing extent of the vertices along them and
 * points the first two towards their positive third moment, so that a rotated copy of a surface gets the
 * frame rotated with it (up to ties in extent or skewness).
 *
 * Preconditions: the mesh has at least one triangle of nonzero area.
 */
#ifndef PolycubeHex_CubeAlignment_h
#define PolycubeHex_CubeAlignment_h

#include "Mesh/TriangleMesh.h"

#include <Eigen/Dense>

namespace polycubehex
{

/// E(R) above for the mesh's normals.
double CubeAlignmentEnergy(const TriangleMesh& mesh, const Eigen::Matrix3d& rotation);

/// The rotation R (input coordinates → aligned, R x) that maximizes E, in the canonical order above.
Eigen::Matrix3d CubeAlignedFrame(const TriangleMesh& mesh);

} // namespace polycubehex

#endif
