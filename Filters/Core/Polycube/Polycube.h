/**
 * @file Polycube.h
 * @brief A valid polycube from a closed surface, automatically: gHBECVT (or HBECVT) labeling in label space,
 * repair, and the deformation check, iterated until valid or a bound (the paper's §3, with the repair our own
 * pipeline needs instead of hand edits).
 *
 * Steps: label by the CVT (PolycubeLabeling.h), again without the generators that strayed (StrayLabels), and cap the
 * tips (CapTips, 4 · MinimumChartArea each); repair and check the conditions up to MaxRepairIterations times (until
 * they hold, or a round changes nothing); deform (PolycubeDeformation.h); then, up to MaxRepairIterations times while
 * triangles flip, give each flipped triangle the best-fitting label of its edge neighbours, repair, and deform again,
 * keeping the new labeling only if it is valid and flips fewer triangles. When at most 2% of the triangles (or 100) are
 * still flipped: the patch untangling (PatchUntangling.h), stiff lengths for polycube edges the fit shrank below a
 * quarter of their label-space length, and trials relabelling the last (at most 120) folds as a whole with each label
 * around them — the surface re-solved only within 4 vertex rings of the triangles whose label changed, the rest held
 * where it was unfolded, and patches left unchanged keeping their earlier layouts —, each kept only when it folds less.
 * A pass whose first fit flips more than twelve times what the patch stage takes (24% of the triangles, on a mesh of
 * 5000 or more) stops there, invalid: measured, the single-vertex untangling and the relabel rounds together leave at
 * least a twelfth of a fit's flips. The polycube is valid when the conditions hold and no deformed triangle is flipped;
 * otherwise InvalidReasons says what failed.
 *
 * Reach: the relabel and untangling stages count in vertex rings, so on a finer mesh of the same shape the same
 * fold spans more rings and more triangles, and stays out of their reach (the bunny Loop-subdivided once: 295
 * triangles left folded after the patch stage, more than the trials take). With SearchReach = r the relabel
 * rounds move the fold front up to r rings per round, the patches reach 5r rings, the trials re-solve within 4r
 * rings and take up to 120 r² folds. A pass that ends invalid with a valid labeling says in Folds whether its
 * stages took on all the folds left (Within) or more were left than they take on (Beyond: more than the patch
 * stage's 2% (at least 100: on small meshes, such as refined CAD tessellations, 2% is a handful of triangles),
 * or than the trials' 120 r²).
 *
 * With pre-segments, each segment is labelled by its own CVT (boundary term inside the segment only) and the
 * labels are joined before the repair.
 */
#ifndef PolycubeHex_Polycube_h
#define PolycubeHex_Polycube_h

#include "Common/Progress.h"
#include "Mesh/TriangleMesh.h"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace polycubehex
{

struct PolycubeParameters
{
  double Lambda = 0.4;            ///< λ of Eq. (3) with the full normal distance (the authors' 0.1 on halved distances)
  int RingSize = 2;               ///< ω of the triangle neighbourhoods
  double Tolerance = 1e-4;
  int MaxIterations = 100;
  double MinimumChartArea = 0.002; ///< fraction of the total area
  int MaxRepairIterations = 10;
  /// r ≥ 1, the relabel and untangling stages' reach in multiples of their rings (above); the fallback doubles it.
  int SearchReach = 1;
  /// ≥ 0, the λ|μ smoothing iterations (SurfaceSmoothing.h) of the copy of the surface that the fallback labels
  /// and deforms first; it goes on with more (ConstructPolycubeWithFallback).
  int SmoothingIterations = 0;
  /// Per triangle, optional: the area below which a chart holding it is tiny for the repair (RepairLabeling's
  /// chartAreaFloors), for floors that follow the shape's local size (PolycubeArms.h).
  std::vector<double> ChartAreaFloors;
  /// Per triangle, optional: a second label space that the first passes try, after the given one and world axes
  /// both failed (ConstructPolycubeWithFallback; for the skeleton's plain frames beside LabelSpacesOf's body and
  /// branches).
  std::vector<Eigen::Matrix3d> AlternativeLabelSpace;
};

struct PolycubeResult
{
  std::vector<int> Labels; ///< 0..5 = +X, −X, +Y, −Y, +Z, −Z
  std::vector<int> Charts;
  std::vector<char> IsCorner;
  std::vector<Vec3> Coordinates; ///< the polycube surface, in the polycube's axes
  /// Rotation from the input's coordinates to the polycube's axes, in which Labels and Coordinates are given:
  /// the identity unless only a cube-aligned pose gave a valid polycube (ConstructPolycubeWithFallback).
  Eigen::Matrix3d Frame = Eigen::Matrix3d::Identity();
  int NumberOfCharts = 0;
  int NumberOfCorners = 0;
  int FlippedTriangles = 0;
  int Iterations = 0; ///< repair rounds used
  int CVTIterations = 0;
  int CVTCharts = 0;  ///< charts of the CVT labeling, before the repair
  int CVTCorners = 0; ///< corners of the CVT labeling, before the repair
  bool Valid = false;
  int SearchReach = 1; ///< the reach of the stages that made this result
  int SmoothingIterations = 0; ///< the smoothing of the surface copy that made it (ConstructPolycubeWithFallback)
  /// For an invalid result with a valid labeling whose first fit was not beyond repair: whether the stages took
  /// on all the folds left and failed (Within), or more were left than they take on (Beyond: more reach may help).
  enum class FoldReach
  {
    NotApplicable,
    Within,
    Beyond
  };
  FoldReach Folds = FoldReach::NotApplicable;
  std::vector<std::string> InvalidReasons;
  double LabelingSeconds = 0.0, RepairSeconds = 0.0, DeformationSeconds = 0.0;
};

/**
 * @param labelSpace per-triangle rotation into label space (LabelSpace.h); empty for HBECVT (world axes).
 * @param segments per-triangle pre-segment (e.g. vtkSLOSegmentation's cell SegmentId); empty for none.
 */
PolycubeResult ConstructPolycube(const TriangleMesh& mesh, const std::vector<Eigen::Matrix3d>& labelSpace,
  const std::vector<int>& segments, const PolycubeParameters& parameters, const ProgressCallback& progress = {});

/**
 * No hand edits: the skeleton's frames first (gHBECVT), world axes (HBECVT) when those give no valid polycube,
 * as on shapes whose parts are not tubes; the skeleton's result is kept when both or neither are valid. The
 * world-axes pass runs on another thread at the same time, so that falling back costs no wall time, and stops
 * as soon as the skeleton's pass turns out valid. When neither is valid (or, without a skeleton, the world-axes
 * pass is not), HBECVT runs in poses that depend on the shape rather than on its coordinates: the cube-aligned
 * frame (CubeAlignment.h; skipped when it is the world's up to the cube's symmetries, already tried) and that
 * frame turned by PoseJitterDegrees about each of its axes one way, then the other way, two at a time on two
 * threads, the first valid one in that order kept (with its Frame), as if they ran one after the other. Validity
 * turns on small changes of pose (fertility: valid in 7 of 12 poses within 5° of its given one), so a few nearby
 * poses are cheap restarts. `usedLabelSpace` says whether the skeleton's result was kept.
 * When neither the first passes nor the poses give a valid polycube and the attempt that came closest (the
 * fewest folds among those with Folds set) had its folds Beyond reach, all of it is tried again with twice the
 * SearchReach, up to four times the given one: the first passes, then the poses, skipped when the world-axes
 * pass is Beyond reach again (the poses are world-axes passes too) except at the last reach. The first valid
 * result is kept (its SearchReach says which); when none is, the result of the first passes at the given reach.
 * At the given reach the poses always follow the first passes: a pass can also end Beyond reach for its pose's
 * labeling rather than the mesh's resolution (fertility turned by 117°: 375 folds left in world axes at every
 * reach, valid in a fallback pose). Where the closest attempt failed Within reach, more reach is not tried
 * (fertility decimated by half: 49 folds in a pose, invalid at every reach).
 * Noise: when no reach gives a valid polycube, all of the above runs again on copies of the surface smoothed by
 * SmoothingIterations, then 10, 30, 90 and 270 λ|μ iterations (those above SmoothingIterations;
 * SurfaceSmoothing.h): noise of half an edge length tilts the normals enough to cut the labeling into shreds
 * whose fit folds a quarter of the triangles or more. The copy has the same triangles, so its labels and polycube surface
 * are a valid polycube of the input itself; SmoothingIterations in the result says which copy made it (0: the
 * input).
 * Progress is reported from the calling thread only, monotonically; every attempt takes half of what is left.
 * `topology`, when given, is MeshTopology(mesh), which is then not built again.
 */
PolycubeResult ConstructPolycubeWithFallback(const TriangleMesh& mesh, const std::vector<Eigen::Matrix3d>& labelSpace,
  const std::vector<int>& segments, const PolycubeParameters& parameters, bool& usedLabelSpace,
  const ProgressCallback& progress = {}, const MeshTopology* topology = nullptr);

} // namespace polycubehex

#endif
