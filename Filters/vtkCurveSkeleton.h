/**
 * @class   vtkCurveSkeleton
 * @brief   Mean-curvature-flow curve skeleton of a closed surface, with radii and local frames.
 *
 * vtkCurveSkeleton contracts a closed triangle surface by mean curvature flow (Tagliasacchi et al., SGP 2012,
 * through CGAL 5.5's Mean_curvature_flow_skeletonization) into a graph of points and line cells. Every
 * skeleton point gets a local frame: `Tangent`, smoothed along its chain, and `FrameU`, `FrameV`, the axes of
 * the normal plane carried by parallel transport so that they do not twist; at a junction each branch starts
 * from the junction's frame. The rows (Tangent, FrameU, FrameV) form the rotation from global to local axes
 * that vtkGHBECVTPolycube applies to triangle normals.
 *
 * Output port 0, "Skeleton": points and VTK_LINE cells; point data `Radius` (mean distance to the surface
 * vertices the point carries), `Degree`, `Tangent`, `FrameU`, `FrameV`; field data `NumberOfCycles`,
 * `NumberOfIterations`, `Converged`.
 * Output port 1, "Surface": the input surface with point data `SkeletonPointId` for every vertex (vertices
 * CGAL leaves unassigned take the point of their nearest assigned neighbour along the surface) and cell
 * data `SkeletonPointId` (the point at least two of the triangle's vertices belong to). With
 * RefineCorrespondence (default), each vertex's point is then moved along the skeleton to the nearest point
 * of the branch CGAL assigned it to.
 *
 * Preconditions: a closed, edge- and vertex-manifold, single-component triangle surface with finite
 * coordinates and no zero-area triangle. Polygons are triangulated, duplicate points merged and an inward
 * surface flipped outward (with a warning); any other defect is an error naming it, with empty outputs.
 *
 * CGAL's skeletonization is GPL-3.0-or-later: binaries linking this class are GPL (see README.md).
 */
#ifndef vtkCurveSkeleton_h
#define vtkCurveSkeleton_h

#include "PolycubeHexFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkMultiProcessController;

class POLYCUBEHEXFILTERS_EXPORT vtkCurveSkeleton : public vtkPolyDataAlgorithm
{
public:
  static vtkCurveSkeleton* New();
  vtkTypeMacro(vtkCurveSkeleton, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Weight of the velocity term of the flow (CGAL's quality_speed_tradeoff, w_H). Larger values contract
   * faster and give a less smooth skeleton. Default 0.1.
   */
  vtkSetClampMacro(QualitySpeedTradeoff, double, 1e-6, VTK_DOUBLE_MAX);
  vtkGetMacro(QualitySpeedTradeoff, double);
  ///@}

  ///@{
  /**
   * Weight pulling the contraction towards the medial axis (CGAL's medially_centered_speed_tradeoff, w_M);
   * used when MediallyCentered is on. Default 0.2.
   */
  vtkSetClampMacro(MediallyCenteredSpeedTradeoff, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MediallyCenteredSpeedTradeoff, double);
  ///@}

  ///@{
  /** Whether the skeleton is pulled to the medial axis (slower, better centred). Default on. */
  vtkSetMacro(MediallyCentered, bool);
  vtkGetMacro(MediallyCentered, bool);
  vtkBooleanMacro(MediallyCentered, bool);
  ///@}

  ///@{
  /**
   * The contraction stops when the surface area changes by less than this fraction of the original area in
   * one iteration (CGAL's area_variation_factor). Default 1e-4.
   */
  vtkSetClampMacro(AreaVariationFactor, double, 0.0, 1.0);
  vtkGetMacro(AreaVariationFactor, double);
  ///@}

  ///@{
  /** Upper bound on contraction iterations (CGAL's max_iterations). Default 500. */
  vtkSetClampMacro(MaxIterations, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaxIterations, int);
  ///@}

  ///@{
  /**
   * During remeshing, triangles with an angle larger than this (degrees) are split (CGAL's
   * max_triangle_angle). Default 110.
   */
  vtkSetClampMacro(MaxTriangleAngle, double, 60.0, 180.0);
  vtkGetMacro(MaxTriangleAngle, double);
  ///@}

  ///@{
  /**
   * During remeshing, edges shorter than this fraction of the bounding-box diagonal are collapsed (CGAL's
   * min_edge_length, whose default is 0.002 of the diagonal). Default 0.002.
   */
  vtkSetClampMacro(MinEdgeLength, double, 0.0, 1.0);
  vtkGetMacro(MinEdgeLength, double);
  ///@}

  ///@{
  /**
   * Terminal branches shorter than PruneFactor times the radius at their junction are removed (twigs that
   * CGAL's contraction leaves at rounded ends and on irregular meshes), shortest first; 0 keeps CGAL's graph
   * as it is. Default 1.5.
   */
  vtkSetClampMacro(PruneFactor, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(PruneFactor, double);
  ///@}

  ///@{
  /**
   * Whether each surface vertex's skeleton point, as CGAL's contraction leaves it, is moved along the
   * skeleton to the nearest point of the same branch. CGAL's vertices drift along the skeleton while they
   * contract (most on irregular meshes), so its raw correspondence can be far from the vertex. Default on.
   */
  vtkSetMacro(RefineCorrespondence, bool);
  vtkGetMacro(RefineCorrespondence, bool);
  vtkBooleanMacro(RefineCorrespondence, bool);
  ///@}

  ///@{
  /**
   * Number of skeleton edges on each side of a point whose directions are averaged into its tangent.
   * Default 2.
   */
  vtkSetClampMacro(TangentSmoothing, int, 1, 100);
  vtkGetMacro(TangentSmoothing, int);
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
  vtkCurveSkeleton();
  ~vtkCurveSkeleton() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double QualitySpeedTradeoff = 0.1;
  double MediallyCenteredSpeedTradeoff = 0.2;
  bool MediallyCentered = true;
  double AreaVariationFactor = 1e-4;
  int MaxIterations = 500;
  double MaxTriangleAngle = 110.0;
  double MinEdgeLength = 0.002;
  double PruneFactor = 1.5;
  bool RefineCorrespondence = true;
  int TangentSmoothing = 2;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkCurveSkeleton(const vtkCurveSkeleton&) = delete;
  void operator=(const vtkCurveSkeleton&) = delete;
};

#endif
