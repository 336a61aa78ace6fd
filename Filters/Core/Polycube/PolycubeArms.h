/**
 * @file PolycubeArms.h
 * @brief Which protrusions of a shape got a polycube arm of their own: the skeleton's branches and the charts at
 * their tips.
 *
 * The paper's point is that the curve skeleton lets every limb, ear or tail become its own polycube arm, so that
 * the hex mesh can follow it. A limb of the skeleton is the run from an end (degree 1) inward, up to a junction
 * (degree ≥ 3) or to the first point whose radius is more than twice the run's median (the body: an ear on a
 * sphere, whose skeleton has no junction); a run that reaches another end is a whole tube, no limb. A branch is a
 * limb longer than 2 of its radii (the median radius of its points but the base) and not the body's
 * continuation: at a junction where only limbs meet, the limb of the largest volume (Σ r² ds) is the body (the
 * bunny's trunk beside its ears). A branch is an arm when the chart at its tip (its triangle farthest from the
 * base) lies on the branch, at least 90% of that chart's area on triangles of its points beyond the base's
 * radius: the cap of an arm. An ear squeezed into the head's block has a tip chart that runs on over the head.
 */
#ifndef PolycubeHex_PolycubeArms_h
#define PolycubeHex_PolycubeArms_h

#include "Mesh/TriangleMesh.h"
#include "Skeleton/SkeletonGraph.h"

#include <vector>

namespace polycubehex
{

/// A run of the skeleton from its base (a junction, or the first point of the body) to an end (above).
struct SkeletonLimb
{
  std::vector<int> Points;       ///< from the base to the end
  std::vector<double> ArcLength; ///< per point, along the limb from the base
  double Radius = 0.0;           ///< the median radius of its points but the base
  double Base = 0.0;             ///< the base's radius: how far the limb runs inside the body
  bool IsBranch = false;         ///< a protrusion (above)
};

/// The limbs of a skeleton, by end point, each marked whether it is a branch.
/// @param radius per skeleton point, its local radius (SkeletonRadii).
std::vector<SkeletonLimb> SkeletonLimbs(const SkeletonGraph& skeleton, const std::vector<double>& radius);

struct ArmCount
{
  int Branches = 0;
  int Arms = 0; ///< branches with a polycube arm of their own
};

/// Whether any of `limbs` is a branch.
bool HasBranch(const std::vector<SkeletonLimb>& limbs);

/**
 * @param triangleSkeletonPoint per triangle of `mesh`, its skeleton point (all valid).
 * @param limbs SkeletonLimbs(skeleton, …).
 * @param charts per triangle, its polycube chart.
 */
ArmCount CountArms(const TriangleMesh& mesh, const std::vector<int>& triangleSkeletonPoint,
  const SkeletonGraph& skeleton, const std::vector<SkeletonLimb>& limbs, const std::vector<int>& charts);

/**
 * Per triangle, the area below which the repair takes a chart holding it for noise (RepairLabeling): the global
 * minimumChartArea × the surface's area, or on a branch (beyond its base) half its radius squared where that is
 * smaller. A thin protrusion's faces are small against the whole surface — a leg's cap, an ear's rim — and a global
 * floor merges them away, and the protrusion with them; half r² keeps a branch's cap (about 1.8 r²) and sides.
 * @param limbs SkeletonLimbs(skeleton, …).
 */
std::vector<double> ChartAreaFloors(const TriangleMesh& mesh, const std::vector<int>& triangleSkeletonPoint,
  const SkeletonGraph& skeleton, const std::vector<SkeletonLimb>& limbs, double minimumChartArea);

} // namespace polycubehex

#endif
