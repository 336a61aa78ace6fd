/**
 * @class   vtkGHBECVTPolycube
 * @brief   Automatic polycube of a closed surface by a generalized harmonic boundary-enhanced CVT (gHBECVT).
 *
 * vtkGHBECVTPolycube labels every triangle with one of the six directions +X, −X, +Y, −Y, +Z, −Z by the CVT of
 * the paper's Eq. (3) on triangle normals, each rotated into the local frame of its curve-skeleton point
 * (gHBECVT; without the skeleton, world normals: HBECVT; a skeleton with branches — legs, ears, tails — labels the
 * body in world axes and each branch in its own straightened frames, the plain frames kept as a fallback:
 * LabelSpace.h), with a boundary-enhanced term
 * over ω-ring triangle neighbourhoods. The labeling is then repaired automatically into a valid polycube labeling (no chart beside
 * its opposite, at least 4 neighbours per chart, valid corners, no tiny charts or spikes) and checked by
 * deforming the surface into the polycube, every chart onto an axis-aligned plane, until no triangle flips.
 *
 * Input port 0: a closed triangle surface; it may carry cell data `SegmentId` (vtkSLOSegmentation, used with
 * UsePreSegmentation) and `SkeletonPointId` (output 1 of vtkCurveSkeleton). Input port 1 (optional): a skeleton
 * (output 0 of vtkCurveSkeleton, with `Tangent`, `FrameU`, `FrameV`); with UseCurveSkeleton on and nothing
 * connected, the skeleton is computed with vtkCurveSkeleton's defaults.
 *
 * When the skeleton's frames give no valid polycube, the labeling is redone in world axes (HBECVT) and kept if
 * that one is valid; field data `UsedCurveSkeleton` says which was kept. When neither is valid, HBECVT is tried
 * in the surface's cube-aligned pose, then in that pose turned by 2° about each of its axes, one way and then the
 * other (poses that depend on the shape, not on its coordinates); the first valid one is kept, and then the
 * labels and `PolycubeCoordinates` are in that pose's axes: field data `PolycubeFrame` (9 values, row-major) is
 * the rotation from the input's coordinates to the polycube's axes, the identity otherwise.
 *
 * The relabel and untangling stages reach a number of vertex rings around the folds, so on a finer mesh of the
 * same shape the same fold can lie beyond them (the bunny Loop-subdivided once). When neither the passes nor
 * the poses give a valid polycube and the attempt that came closest (the fewest folds) ended with more folds
 * than those stages take on, the passes (and the poses, unless the world-axes pass is beyond reach again) are
 * tried again with twice the reach, up to four times SearchReach; field data `SearchReach` is the reach of the
 * kept result. When no reach does, everything is tried again on copies of the surface smoothed by
 * SmoothingIterations, then 10, 30, 90 and 270 iterations of Taubin's λ|μ filter (noise of half an edge length
 * shreds the labeling); the copies have the input's triangles, so their polycube is one of the input, whose
 * points the outputs keep. Field data `SmoothingIterations` says which copy made the result (0: the input).
 *
 * A surface whose triangles span whole parts of it (a CAD tessellation: vtkCylinderSource's caps are fans of
 * slivers) has ring neighbourhoods that are not local, and its labeling goes wrong. Where one triangle and its
 * two rings cover more than MaximumRingArea of the area, the surface is first refined without loss (edges split
 * at their midpoints, then flipped to Delaunay within planes, round after round; SurfaceRefinement.h), with a
 * warning; the outputs then hold the refined triangles, with the input's cell data copied to each part of a
 * triangle and its point data interpolated (floating point) or copied from the nearest input point (the rest).
 * Field data `RefinementRounds` says how many rounds (0: the input's triangles).
 *
 * Output port 0 "Labeled Surface": the input with cell data `PolycubeLabel` (0..5 = +X, −X, +Y, −Y, +Z, −Z, in the
 * polycube's own axes) and `ChartId`, point data `PolycubeCoordinates` and `IsCorner`, field data
 * `NumberOfCharts`, `NumberOfCorners`, `PolycubeValid`, `FlippedTriangles`, `InvalidReasons`, `Iterations`,
 * `UsedCurveSkeleton`, `PolycubeFrame`, `SearchReach`, `SmoothingIterations`, `RefinementRounds`, `CVTNumberOfCharts`,
 * `CVTNumberOfCorners` (before repair), `Seconds` (labeling, repair, deformation).
 * With the skeleton, field data `NumberOfBranches` counts its protrusions (limbs longer than 2 of their radii: legs,
 * ears, tails) and `NumberOfArms` those that got a polycube arm of their own, the chart at
 * the tip lying on the branch (PolycubeArms.h); both are −1 without the skeleton.
 * Output port 1 "Polycube": the same triangles at `PolycubeCoordinates`, with the same cell data.
 *
 * Preconditions: those of vtkCurveSkeleton (closed, manifold, one component; repaired or reported by the
 * shared input check).
 */
#ifndef vtkGHBECVTPolycube_h
#define vtkGHBECVTPolycube_h

#include "PolycubeHexFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkMultiProcessController;

class POLYCUBEHEXFILTERS_EXPORT vtkGHBECVTPolycube : public vtkPolyDataAlgorithm
{
public:
  static vtkGHBECVTPolycube* New();
  vtkTypeMacro(vtkGHBECVTPolycube, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Connects the skeleton (output 0 of vtkCurveSkeleton) to input port 1.
  void SetSkeletonConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /** Rotate normals into the skeleton's local frames (gHBECVT); off: world normals (HBECVT). Default on. */
  vtkSetMacro(UseCurveSkeleton, bool);
  vtkGetMacro(UseCurveSkeleton, bool);
  vtkBooleanMacro(UseCurveSkeleton, bool);
  ///@}

  ///@{
  /** Label each cell SegmentId part of the input by its own CVT, then join them (the paper's §4). Default off. */
  vtkSetMacro(UsePreSegmentation, bool);
  vtkGetMacro(UsePreSegmentation, bool);
  vtkBooleanMacro(UsePreSegmentation, bool);
  ///@}

  ///@{
  /**
   * Weight λ of the boundary-enhanced term against the squared normal distance ‖n − c‖² (in [0, 4]). The
   * default 0.4 equals the authors' 0.1 on halved distances.
   */
  vtkSetClampMacro(Lambda, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Lambda, double);
  ///@}

  ///@{
  /** Size ω, in rings of triangles sharing a vertex, of the neighbourhood of the boundary term. Default 2. */
  vtkSetClampMacro(RingSize, int, 1, 20);
  vtkGetMacro(RingSize, int);
  ///@}

  ///@{
  /** The CVT stops when the relative change of its energy falls below this. Default 1e-4. */
  vtkSetClampMacro(Tolerance, double, 0.0, 1.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /** Upper bound on the CVT iterations. Default 100. */
  vtkSetClampMacro(MaxIterations, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaxIterations, int);
  ///@}

  ///@{
  /**
   * Charts smaller than this fraction of the area are merged away by the repair. Default 0.002. With the skeleton,
   * a chart on a protrusion (a leg, an ear: PolycubeArms.h) is merged only below half the protrusion's radius
   * squared where that is smaller: against the whole surface a thin leg's cap is as small as noise, and merging it
   * took the leg with it (the quadruped's two thin legs, the bunny's ears: Hausdorff 18.6% and 16.2% of the
   * diagonal, against 1.5% and 4.1% with the local floor).
   */
  vtkSetClampMacro(MinimumChartArea, double, 0.0, 1.0);
  vtkGetMacro(MinimumChartArea, double);
  ///@}

  ///@{
  /** Upper bound on repair-and-deform iterations. Default 10. */
  vtkSetClampMacro(MaxRepairIterations, int, 1, 1000);
  vtkGetMacro(MaxRepairIterations, int);
  ///@}

  ///@{
  /**
   * The reach the relabel and untangling stages start with, in multiples of their vertex rings (the relabel
   * rounds move the fold front SearchReach rings a round, the patches reach 5 · SearchReach rings, the trials
   * re-solve within 4 · SearchReach rings and take up to 120 · SearchReach² folds). Doubled, up to four times
   * this value, while the closest attempt's folds stay beyond reach. Default 1; 2 or 4 skip the first attempts
   * on a mesh known to be fine.
   */
  vtkSetClampMacro(SearchReach, int, 1, 64);
  vtkGetMacro(SearchReach, int);
  ///@}

  ///@{
  /**
   * The λ|μ smoothing iterations of the surface copy that the polycube is first built on (default 0: the input
   * itself). Where no pass, pose or reach gives a valid polycube, the filter goes on with copies smoothed by
   * 10, 30, 90 and 270 iterations (those above this value). A value above 0 skips the attempts on the surface
   * as it is, for one known to be too noisy for them.
   */
  vtkSetClampMacro(SmoothingIterations, int, 0, 1000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /**
   * The largest fraction of the surface's area that one triangle and its two rings of neighbours may cover
   * before the surface is refined (above). Default 0.1: every model of Data/ and ../shared/data stays below
   * 0.06, vtkCylinderSource's 48-sided cylinder is at 0.54. 1 never refines.
   */
  vtkSetClampMacro(MaximumRingArea, double, 0.001, 1.0);
  vtkGetMacro(MaximumRingArea, double);
  ///@}

  ///@{
  /**
   * The processes the input is spread over; default: the global controller (ParaView's or mpiexec's ranks). With
   * several, rank 0 computes on every rank's piece put together and the other ranks' outputs stay empty, without
   * error (vtkPolycubeHexParallel.h). nullptr: this process alone.
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkGHBECVTPolycube();
  ~vtkGHBECVTPolycube() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool UseCurveSkeleton = true;
  bool UsePreSegmentation = false;
  double Lambda = 0.4;
  int RingSize = 2;
  double Tolerance = 1e-4;
  int MaxIterations = 100;
  double MinimumChartArea = 0.002;
  int MaxRepairIterations = 10;
  int SearchReach = 1;
  int SmoothingIterations = 0;
  double MaximumRingArea = 0.1;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkGHBECVTPolycube(const vtkGHBECVTPolycube&) = delete;
  void operator=(const vtkGHBECVTPolycube&) = delete;
};

#endif
