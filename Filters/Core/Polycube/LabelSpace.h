/**
 * @file LabelSpace.h
 * @brief The rotation of every triangle into "label space", where gHBECVT labels normals and where the polycube
 * is axis-aligned (the paper's §3: x'_T = Q_T x_T, with Q_T the local frame of T's skeleton point).
 *
 * Plain local frames are not enough for a polycube: (1) the frame's normal-plane axes come from parallel
 * transport, so on a tube of square section they need not face its flat sides; (2) every branch of a tree
 * would be straightened onto the same local axis, folding a T onto a line; (3) a chart that wraps around a
 * cycle of the skeleton can never be a polycube face. Hence, per skeleton chain c (SkeletonGraph.h):
 *   - the normal-plane axes are turned about the tangent by the angle θ_c that aligns them with the chain's
 *     triangle normals (the 4-fold symmetric mean: θ = atan2(Σ w sin 4φ, Σ w cos 4φ) / 4, φ the normal's angle
 *     in the (U, V) plane, w = area · (1 − (n·T)²)²), giving the frame Q̃_s = rows (T, U', V');
 *   - an orientation P_c from the 24 rotations of the cube: for the root chain the one nearest Q̃_rootᵀ (so that
 *     label space is close to the world near the root, whatever the pose); for a later chain the one nearest
 *     L_j Q̃_firstᵀ, where L_j is the label-space rotation at the point j it starts from (so that a branch
 *     leaving at a right angle gets a perpendicular polycube arm, and a continuing one the same axes);
 *   - L_s = P_c Q̃_s on chains that are bridges of the graph (they straighten: a bent tube becomes a straight
 *     box), and L_s = P_c Q̃_first, constant, on chains that lie on cycles (they keep their shape, so that the
 *     labeling turns by quarter turns around the cycle as a polycube must);
 *   - a sharp turn of a bridge chain — the tangent turning by more than 45° within two radii of arc length, as
 *     at the corner of an L, unlike the gentle bend of the paper's parabola — starts a new orientation there,
 *     snapped like a branch, so that the L keeps its corner instead of being straightened into a bar.
 * Without a skeleton (HBECVT) label space is the world: L = I.
 */
#ifndef PolycubeHex_LabelSpace_h
#define PolycubeHex_LabelSpace_h

#include "Mesh/TriangleMesh.h"
#include "Polycube/PolycubeArms.h"
#include "Skeleton/SkeletonFrames.h"
#include "Skeleton/SkeletonGraph.h"

#include <Eigen/Dense>

#include <vector>

namespace polycubehex
{

/// The rotation among the 24 of the cube (signed permutation matrices of determinant 1) nearest to R.
Eigen::Matrix3d NearestCubeRotation(const Eigen::Matrix3d& r);

/**
 * Label-space rotation of every skeleton point (see above).
 * @param triangleSkeletonPoint skeleton point of each triangle (all valid), used for the alignment angles.
 * @param radius local radius of each skeleton point (vtkCurveSkeleton's Radius), the scale of a sharp turn.
 */
std::vector<Eigen::Matrix3d> SkeletonLabelSpace(const TriangleMesh& mesh,
  const std::vector<int>& triangleSkeletonPoint, const SkeletonGraph& skeleton, const SkeletonFrames& frames,
  const std::vector<double>& radius);

/**
 * Label space of a body with branches (PolycubeArms.h: legs, ears, tails): `body` wherever the shape is not a
 * branch, and along each branch, beyond its base, its frames aligned with its flat sides and straightened, turned
 * by the cube rotation nearest the body where it leaves it and blended from the body over one of its radii.
 * @param limbs SkeletonLimbs(skeleton, radius).
 */
std::vector<Eigen::Matrix3d> BodyAndBranchesLabelSpace(const TriangleMesh& mesh,
  const std::vector<int>& triangleSkeletonPoint, const SkeletonGraph& skeleton, const SkeletonFrames& frames,
  const std::vector<SkeletonLimb>& limbs, const Eigen::Matrix3d& body);

/// Per skeleton point, the label space the filter labels in first, and the one it tries after the first and world
/// axes both failed (empty: none).
struct SkeletonLabelSpaces
{
  std::vector<Eigen::Matrix3d> First;
  std::vector<Eigen::Matrix3d> Alternative;
};

/**
 * With branches, BodyAndBranchesLabelSpace with the world's axes as the body first, and SkeletonLabelSpace's plain
 * frames as the alternative; without (a tube, a cycle, a shape of handles), SkeletonLabelSpace alone. A skeleton's
 * frames straighten a tube, but along a body that is no tube (the bunny's trunk, a head) they turn with a skeleton
 * that only wanders through it, and the chains snapped from a limb's tip (DecomposeSkeleton's root) orient the body
 * arbitrarily: every shared model with branches folded there (the bunny 367 triangles, homer 1532, cheburashka
 * 690), and only the world-axes fallback gave a polycube, which flattened the limbs. With the body in world axes
 * and the limbs straightened the bunny is valid in the skeleton's frames, both ears arms (Hausdorff 2.4% of the
 * diagonal against 4.1%), the dumbbell's worst hex 0.161 against 0.086 (and 6.5 s against 55 s). Not everywhere:
 * cheburashka in 9 random poses was valid in 3 with it against 7 with the plain frames, hence the alternative
 * (PolycubeParameters::AlternativeLabelSpace): 7 of 9 again, and homer 7 against 6.
 * @param limbs SkeletonLimbs(skeleton, radius).
 */
SkeletonLabelSpaces LabelSpacesOf(const TriangleMesh& mesh, const std::vector<int>& triangleSkeletonPoint,
  const SkeletonGraph& skeleton, const SkeletonFrames& frames, const std::vector<double>& radius,
  const std::vector<SkeletonLimb>& limbs);

} // namespace polycubehex

#endif
