/**
 * @file MeanCurvatureSkeleton.h
 * @brief Mean curvature flow curve skeleton (Tagliasacchi, Alhashim, Olson, Zhang, SGP 2012) through CGAL 5.5's
 * Mean_curvature_flow_skeletonization. This is the only file of PolycubeHex that includes CGAL.
 *
 * Preconditions (CGAL's, which crashes instead of failing on violations; SurfaceCheck enforces them):
 * a triangulated surface mesh without borders, edge- and vertex-manifold, with one connected component,
 * oriented outward (inward input runs six times longer and gives a degenerate skeleton).
 *
 * License: CGAL's skeletonization package is GPL-3.0-or-later; a binary that links this file is therefore
 * distributed under the GPL (see README.md, "License").
 */
#ifndef PolycubeHex_MeanCurvatureSkeleton_h
#define PolycubeHex_MeanCurvatureSkeleton_h

#include "Common/Progress.h"
#include "Skeleton/SkeletonGraph.h"
#include "Mesh/TriangleMesh.h"

namespace polycubehex
{

/// CGAL's parameters with CGAL's defaults; lengths relative to the bounding-box diagonal, angles in degrees.
struct MeanCurvatureSkeletonParameters
{
  double QualitySpeedTradeoff = 0.1;          ///< w_H: larger is faster, less smooth
  double MediallyCenteredSpeedTradeoff = 0.2; ///< w_M: larger pulls harder towards the medial axis
  bool MediallyCentered = true;
  double AreaVariationFactor = 1e-4; ///< stop when the area change per iteration falls below this fraction
  int MaxIterations = 500;
  double MaxTriangleAngle = 110.0; ///< degrees; larger angles are split during remeshing
  double MinEdgeLength = 0.002;    ///< fraction of the bounding-box diagonal; shorter edges are collapsed
};

struct MeanCurvatureSkeletonResult
{
  SkeletonGraph Graph; ///< SurfaceToSkeleton holds CGAL's correspondence: -1 where CGAL assigned none
  int Iterations = 0;
  bool Converged = false; ///< false when MaxIterations stopped the contraction
};

/**
 * Contracts the surface by mean curvature flow, one CGAL iteration at a time (so that progress can be
 * reported; the stopping rule is CGAL's contract_until_convergence), then converts the meso-skeleton.
 * @pre mesh passed PrepareSurface.
 */
MeanCurvatureSkeletonResult ComputeMeanCurvatureSkeleton(const TriangleMesh& mesh,
  const MeanCurvatureSkeletonParameters& parameters, const ProgressCallback& progress = {});

/// CGAL's one-call API (extract_mean_curvature_flow_skeleton) with its defaults: the benchmark's reference.
SkeletonGraph ExtractMeanCurvatureSkeletonWithCGALDefaults(const TriangleMesh& mesh);

} // namespace polycubehex

#endif
