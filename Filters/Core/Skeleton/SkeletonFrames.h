/**
 * @file SkeletonFrames.h
 * @brief Local frames along a curve skeleton (paper §3, Fig. 2b): a tangent and two axes of the normal plane at
 * every skeleton point, which gHBECVT uses to rotate triangle normals into the frame of their skeleton point.
 *
 * The graph is cut into chains (maximal paths through points of degree 2). Chains are visited breadth-first
 * from a root (the lowest-index end point, else the lowest-index junction, else point 0). Along a chain the
 * tangent is the mean of the unit edge directions within `smoothing` edges, oriented in the walking direction,
 * and the normal-plane axes are carried by parallel transport (the minimal rotation taking one tangent to the
 * next), so that they do not twist. A junction takes the frame of the chain that reaches it first, and every
 * other branch starts from that frame. On a cycle the frame that comes back differs from the one that left by
 * the cycle's holonomy: that is geometry, not an error, and later stages must allow for it.
 *
 * Rows of the rotation Q from global to local axes are (Tangent, U, V): x' = Q x.
 */
#ifndef PolycubeHex_SkeletonFrames_h
#define PolycubeHex_SkeletonFrames_h

#include "Skeleton/SkeletonGraph.h"

#include <vector>

namespace polycubehex
{

struct SkeletonFrames
{
  std::vector<Vec3> Tangent;
  std::vector<Vec3> U;
  std::vector<Vec3> V;
};

/// Orthonormal, right-handed (Tangent × U = V) frames for every point of `skeleton`.
SkeletonFrames ComputeSkeletonFrames(const SkeletonGraph& skeleton, int smoothing = 2);

} // namespace polycubehex

#endif
