/**
 * @class   vtkPolycubeHexMesher
 * @brief   All-hex mesh of a shape through its polycube: grid, parametric mapping, pillowing, smoothing.
 *
 * vtkPolycubeHexMesher takes the labelled surface of vtkGHBECVTPolycube (output 0, with `PolycubeValid` = 1),
 * snaps the chart planes to an integer lattice of cell size h (keeping their order and at least one cell
 * between distinct planes), fills the quantized polycube with axis-aligned unit hexes (the parametric-domain
 * mesh), maps the grid's boundary vertices through the polycube triangle that holds them onto the input
 * triangle (barycentric) and its interior by a discrete harmonic map, adds one pillow layer along the boundary
 * (Pillowing), and smooths: Jacobian-guarded Laplacian sweeps with boundary vertices projected back onto the
 * input surface, then gradient ascent on the worst elements' scaled Jacobian.
 *
 * Input: output 0 of vtkGHBECVTPolycube: a closed triangle surface with point data `PolycubeCoordinates`, cell
 * data `PolycubeLabel` and field data `PolycubeValid` = 1. An invalid or missing polycube is an error.
 *
 * Output port 0 "Hex Mesh": a vtkUnstructuredGrid of VTK_HEXAHEDRON cells only, with cell data `ScaledJacobian`
 * (vtkMeshQuality's HexScaledJacobian), point data `ParametricCoordinates`, field data `MinScaledJacobian`,
 * `MeanScaledJacobian`, `NumberOfInvertedCells` (scaled Jacobian ≤ 0), `HausdorffDistance` (two-sided, point to
 * cell, between the mesh boundary and the input, vtkHausdorffDistancePointSetFilter), `RelativeHausdorffDistance`
 * (divided by the input's bounding-box diagonal), `CellSize` (the one used: when a grid leaves an inverted hex
 * or one below AcceptableScaledJacobian, or the polycube folds on the lattice, grids of 0.85, 0.7, 0.6 and 0.5
 * times it are tried and the first without either kept, else the best), `GridAttempts` (how many grids were
 * made, the kept one among them), `GridCells` (before pillowing), `Seconds` (quantization and grid, mapping,
 * pillowing, smoothing, quality) and `SmoothingSeconds` (the smoothing's steps: Laplacian sweeps, optimization,
 * relaxation for the mean, relaxation for the minimum, climb of the mean, boundary fitting).
 * Output port 1 "Parametric Hex Mesh": the same hexes at `ParametricCoordinates` (polycube coordinates).
 * Output port 2 "Surface Distance": the input surface (checked) with point data `SurfaceDistance`, each point's
 * distance to the hex mesh's boundary, to show where the mesh misses the shape. All three carry field data
 * `MeanDistance` (the mean of the two one-sided mean point distances, boundary to input and input to boundary)
 * and `RelativeMeanDistance` (over the bounding-box diagonal) beside the Hausdorff distance, and `CreaseDeviation`
 * and `RelativeCreaseDeviation`: the largest distance from the ends and midpoints of the input's crease edges (the
 * normals of their two triangles turn by more than 30°) to the nearest edge of the hex mesh's boundary, 0 when every
 * crease lies on hex edges (a box, the L-block) or there is none.
 *
 * Preconditions: the input comes from vtkGHBECVTPolycube unchanged (same triangles as its polycube surface).
 */
#ifndef vtkPolycubeHexMesher_h
#define vtkPolycubeHexMesher_h

#include "PolycubeHexFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

class vtkMultiProcessController;

class POLYCUBEHEXFILTERS_EXPORT vtkPolycubeHexMesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkPolycubeHexMesher* New();
  vtkTypeMacro(vtkPolycubeHexMesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Edge length h of the grid cells, relative to the polycube's bounding-box diagonal. Default 0.03. */
  vtkSetClampMacro(CellSize, double, 1e-4, 1.0);
  vtkGetMacro(CellSize, double);
  ///@}

  ///@{
  /**
   * When positive, h is chosen instead so that the polycube holds about this many grid cells (before
   * pillowing), and CellSize is ignored. Default 0.
   */
  vtkSetClampMacro(TargetNumberOfCells, int, 0, VTK_INT_MAX);
  vtkGetMacro(TargetNumberOfCells, int);
  ///@}

  ///@{
  /**
   * The largest grid made, in cells (before pillowing). A CellSize or TargetNumberOfCells that would give more is
   * refused with an error naming the cell size that would fit, and the output is empty; retries with smaller cells
   * stop before it. A hex takes about 1 KiB through the meshing, so the default, 20 million, stays within 24 GiB.
   */
  vtkSetClampMacro(MaximumNumberOfCells, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaximumNumberOfCells, int);
  ///@}

  ///@{
  /**
   * A grid with no inverted hex is tried again with smaller cells (see CellSize in the output's field data)
   * while its worst hex's scaled Jacobian is below this. 0: only inverted hexes cause a retry. Default 0.1.
   */
  vtkSetClampMacro(AcceptableScaledJacobian, double, 0.0, 1.0);
  vtkGetMacro(AcceptableScaledJacobian, double);
  ///@}

  ///@{
  /** Add one layer of hexes along the boundary, so that no hex keeps two boundary faces. Default on. */
  vtkSetMacro(Pillowing, bool);
  vtkGetMacro(Pillowing, bool);
  vtkBooleanMacro(Pillowing, bool);
  ///@}

  ///@{
  /** Jacobian-guarded Laplacian smoothing sweeps. Default 30. */
  vtkSetClampMacro(SmoothingIterations, int, 0, 10000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /**
   * Rounds of gradient ascent on the scaled Jacobian of the worst hexes (it stops early when no move helps),
   * also run after each relaxation round (all the hexes moved together, boundary vertices sliding on the input). Default 100.
   */
  vtkSetClampMacro(OptimizationIterations, int, 0, 10000);
  vtkGetMacro(OptimizationIterations, int);
  ///@}

  ///@{
  /**
   * Let boundary vertices inside polycube faces move during smoothing, projected back onto the input surface;
   * off: the boundary stays where the parametric mapping put it. Default on.
   */
  vtkSetMacro(ProjectToSurface, bool);
  vtkGetMacro(ProjectToSurface, bool);
  vtkBooleanMacro(ProjectToSurface, bool);
  ///@}

  ///@{
  /**
   * Last step of the smoothing: the input's samples that the boundary misses by more than 0.3 boundary edges pull
   * the nearest boundary faces' vertices, which slide on the input towards them (onto tips, ears and creases that
   * the mapping missed), each move kept when no hex around it falls below min(its worst, 0.4), never below the
   * mesh's worst; the creases of a CAD tessellation pull from 0.05 edges, so that hex edges follow them (a chamfer
   * inside a polycube face). Needs ProjectToSurface. Default on.
   */
  vtkSetMacro(BoundaryFitting, bool);
  vtkGetMacro(BoundaryFitting, bool);
  vtkBooleanMacro(BoundaryFitting, bool);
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
  vtkPolycubeHexMesher();
  ~vtkPolycubeHexMesher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double CellSize = 0.03;
  int TargetNumberOfCells = 0;
  int MaximumNumberOfCells = 20000000;
  double AcceptableScaledJacobian = 0.1;
  bool Pillowing = true;
  int SmoothingIterations = 30;
  int OptimizationIterations = 100;
  bool ProjectToSurface = true;
  bool BoundaryFitting = true;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkPolycubeHexMesher(const vtkPolycubeHexMesher&) = delete;
  void operator=(const vtkPolycubeHexMesher&) = delete;
};

#endif
