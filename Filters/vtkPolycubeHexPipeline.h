/**
 * @class   vtkPolycubeHexPipeline
 * @brief   Closed triangle surface to all-hex mesh in one filter: skeleton, polycube (pre-segmented when that
 *          helps) and hex mesher.
 *
 * vtkPolycubeHexPipeline runs the method's filters on its input as `polycubehex.mesh_surface` and the
 * `polycubehex` command do: vtkCurveSkeleton; vtkGHBECVTPolycube on the skeleton's surface with its skeleton;
 * when that polycube is not valid (Segmentation Auto), or always (Always), vtkSLOSegmentation and the polycube
 * again with the segments as pre-segmentation, kept when it is valid or when it is the only one; then
 * vtkPolycubeHexMesher. It is ParaView's "Surface To Hex Mesh": one filter where the three stages would take three
 * filters and two connected ports; the stage filters stay for those who want to see each stage.
 *
 * Input: a closed triangle surface (vtkPolyData), checked by the skeleton stage.
 *
 * Output port 0 "Hex Mesh": vtkPolycubeHexMesher's output 0 (hexahedra, cell data `ScaledJacobian`, field data
 * with the polycube's, e.g. `NumberOfCharts`, `UsedCurveSkeleton`, `NumberOfArms`, and the mesh's, e.g.
 * `MinScaledJacobian`, `RelativeHausdorffDistance`), and in field data besides `UsedPreSegmentation` (1 when the
 * pre-segmented polycube was kept) and `StageSeconds` (skeleton, segmentation, polycube, hex mesh).
 * Output port 1 "Surface Distance": the mesher's output 2, the input with point data `SurfaceDistance`.
 *
 * A stage that fails is an error naming the stage ("polycube: no valid polycube (...)") and both outputs are
 * empty; the stages' warnings are this filter's, with the stage's name in front. Progress moves through the
 * stages (skeleton to 0.15, polycube to 0.4, the pre-segmented polycube to 0.5, the hex mesh to 1).
 */
#ifndef vtkPolycubeHexPipeline_h
#define vtkPolycubeHexPipeline_h

#include "PolycubeHexFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

class vtkMultiProcessController;

class POLYCUBEHEXFILTERS_EXPORT vtkPolycubeHexPipeline : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkPolycubeHexPipeline* New();
  vtkTypeMacro(vtkPolycubeHexPipeline, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** When the SLO pre-segmentation runs: only when the polycube without it is not valid, always, or never. */
  enum SegmentationModes
  {
    SEGMENTATION_AUTO = 0,
    SEGMENTATION_ALWAYS = 1,
    SEGMENTATION_NEVER = 2
  };

  ///@{
  /** vtkGHBECVTPolycube's UseCurveSkeleton: label in the skeleton's frames (gHBECVT). Default on. */
  vtkSetMacro(UseCurveSkeleton, bool);
  vtkGetMacro(UseCurveSkeleton, bool);
  vtkBooleanMacro(UseCurveSkeleton, bool);
  ///@}

  ///@{
  /** See SegmentationModes. Default SEGMENTATION_AUTO. */
  vtkSetClampMacro(Segmentation, int, SEGMENTATION_AUTO, SEGMENTATION_NEVER);
  vtkGetMacro(Segmentation, int);
  ///@}

  ///@{
  /** vtkSLOSegmentation's NumberOfSegments for the pre-segmentation. Default 8. */
  vtkSetClampMacro(NumberOfSegments, int, 1, 64);
  vtkGetMacro(NumberOfSegments, int);
  ///@}

  ///@{
  /** vtkGHBECVTPolycube's MaximumRingArea (a CAD tessellation is refined above it; 1: never). Default 0.1. */
  vtkSetClampMacro(MaximumRingArea, double, 0.001, 1.0);
  vtkGetMacro(MaximumRingArea, double);
  ///@}

  ///@{
  /** vtkPolycubeHexMesher's CellSize, TargetNumberOfCells, MaximumNumberOfCells, Pillowing, BoundaryFitting. */
  vtkSetClampMacro(CellSize, double, 1e-4, 1.0);
  vtkGetMacro(CellSize, double);
  vtkSetClampMacro(TargetNumberOfCells, int, 0, VTK_INT_MAX);
  vtkGetMacro(TargetNumberOfCells, int);
  vtkSetClampMacro(MaximumNumberOfCells, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaximumNumberOfCells, int);
  vtkSetMacro(Pillowing, bool);
  vtkGetMacro(Pillowing, bool);
  vtkBooleanMacro(Pillowing, bool);
  vtkSetMacro(BoundaryFitting, bool);
  vtkGetMacro(BoundaryFitting, bool);
  vtkBooleanMacro(BoundaryFitting, bool);
  ///@}

  ///@{
  /**
   * The processes the input is spread over; default: the global controller. With several, rank 0 runs the
   * stages on every rank's piece put together and the other ranks' outputs stay empty (vtkPolycubeHexParallel.h).
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkPolycubeHexPipeline();
  ~vtkPolycubeHexPipeline() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * Updates one stage's filter with its progress mapped onto [start, end] of this filter's and its warnings
   * passed on; on failure reports its errors as this filter's error, named by `stage`, and returns false.
   */
  bool RunStage(vtkAlgorithm* filter, const char* stage, double start, double end, double& seconds);

  bool UseCurveSkeleton = true;
  int Segmentation = SEGMENTATION_AUTO;
  int NumberOfSegments = 8;
  double MaximumRingArea = 0.1;
  double CellSize = 0.03;
  int TargetNumberOfCells = 0;
  int MaximumNumberOfCells = 20000000;
  bool Pillowing = true;
  bool BoundaryFitting = true;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkPolycubeHexPipeline(const vtkPolycubeHexPipeline&) = delete;
  void operator=(const vtkPolycubeHexPipeline&) = delete;
};

#endif
