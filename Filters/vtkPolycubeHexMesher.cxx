#include "vtkPolycubeHexMesher.h"

#include "Hex/HexMesher.h"
#include "Mesh/Curvature.h"
#include "vtkPolycubeHexParallel.h"
#include "vtkPolycubeHexSurface.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellLocator.h>
#include <vtkIdList.h>
#include <vtkMath.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkHausdorffDistancePointSetFilter.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMeshQuality.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <chrono>
#include <cmath>
#include <new>

vtkStandardNewMacro(vtkPolycubeHexMesher);
vtkCxxSetObjectMacro(vtkPolycubeHexMesher, Controller, vtkMultiProcessController);

namespace
{
void BuildGrid(const polycubehex::HexMesh& mesh, const std::vector<polycubehex::Vec3>& points, vtkUnstructuredGrid* grid)
{
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  p->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
  {
    p->SetPoint(static_cast<vtkIdType>(i), points[i].data());
  }
  grid->SetPoints(p);
  grid->Allocate(mesh.NumberOfHexes());
  for (const polycubehex::Hex& hex : mesh.Hexes)
  {
    const vtkIdType ids[8] = { hex[0], hex[1], hex[2], hex[3], hex[4], hex[5], hex[6], hex[7] };
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
  }
}

// The scaled Jacobian of every hex (vtkMeshQuality's HexScaledJacobian), as cell data of both meshes.
struct Quality
{
  double Minimum = 1.0, Mean = 0.0;
  int Inverted = 0;
};

Quality AddScaledJacobians(vtkUnstructuredGrid* output, vtkUnstructuredGrid* parametricOutput)
{
  vtkNew<vtkMeshQuality> quality;
  vtkNew<vtkUnstructuredGrid> copy;
  copy->ShallowCopy(output);
  quality->SetInputData(copy);
  quality->SetHexQualityMeasureToScaledJacobian();
  quality->SaveCellQualityOn();
  quality->Update();
  vtkDataArray* values = quality->GetOutput()->GetCellData()->GetArray("Quality");
  vtkNew<vtkDoubleArray> scaledJacobian;
  scaledJacobian->SetName("ScaledJacobian");
  scaledJacobian->SetNumberOfTuples(output->GetNumberOfCells());
  Quality result;
  for (vtkIdType c = 0; c < output->GetNumberOfCells(); ++c)
  {
    const double q = values->GetTuple1(c);
    scaledJacobian->SetValue(c, q);
    result.Minimum = std::min(result.Minimum, q);
    result.Mean += q / output->GetNumberOfCells();
    result.Inverted += q <= 0.0 ? 1 : 0;
  }
  output->GetCellData()->AddArray(scaledJacobian);
  output->GetCellData()->SetActiveScalars("ScaledJacobian");
  parametricOutput->GetCellData()->AddArray(scaledJacobian);
  return result;
}

double MeanOf(vtkDataArray* values)
{
  double sum = 0.0;
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    sum += values->GetTuple1(i);
  }
  return values->GetNumberOfTuples() > 0 ? sum / values->GetNumberOfTuples() : 0.0;
}

// How closely the hex mesh's boundary follows the input (vtkHausdorffDistancePointSetFilter, point to cell, both
// ways): the Hausdorff distance, the mean of the two one-sided mean point distances, and on `distances` (the
// checked input surface) point data SurfaceDistance, each input point's distance to the boundary.
struct Fidelity
{
  double Hausdorff = 0.0, Mean = 0.0;
  double Crease = 0.0; ///< CreaseDeviation (below)
};

// The input's creases — edges whose two triangles' normals turn by more than CreaseAngle (HexSmoothing.h) — should
// lie on hex edges: the largest distance from a crease edge's ends and midpoint to the nearest edge of the hex
// mesh's boundary (0 without creases).

double CreaseDeviation(const polycubehex::TriangleMesh& input, const polycubehex::MeshTopology& topology,
  vtkPolyData* boundary)
{
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < boundary->GetNumberOfCells(); ++c)
  {
    boundary->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      const vtkIdType edge[2] = { ids->GetId(k), ids->GetId((k + 1) % ids->GetNumberOfIds()) };
      lines->InsertNextCell(2, edge);
    }
  }
  vtkNew<vtkPolyData> edges;
  edges->SetPoints(boundary->GetPoints());
  edges->SetLines(lines);
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(edges);
  locator->BuildLocator();
  double deviation = 0.0;
  for (int e : polycubehex::CreaseEdges(input, topology, polycubehex::CreaseAngle))
  {
    const polycubehex::Vec3& a = input.Points[topology.GetEdgeVertices()[e][0]];
    const polycubehex::Vec3& b = input.Points[topology.GetEdgeVertices()[e][1]];
    for (double t : { 0.0, 0.5, 1.0 })
    {
      double point[3] = { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) };
      double closest[3], squared;
      vtkIdType cell;
      int sub;
      locator->FindClosestPoint(point, closest, cell, sub, squared);
      deviation = std::max(deviation, std::sqrt(squared));
    }
  }
  return deviation;
}

Fidelity MeasureFidelity(vtkUnstructuredGrid* hexes, vtkPolyData* input, const polycubehex::CheckedSurface& surface,
  vtkPolyData* distances)
{
  vtkNew<vtkUnstructuredGrid> copy;
  copy->ShallowCopy(hexes);
  vtkNew<vtkDataSetSurfaceFilter> boundary;
  boundary->SetInputData(copy);
  vtkNew<vtkPolyData> inputSurface;
  inputSurface->ShallowCopy(surface.Cells);
  vtkNew<vtkHausdorffDistancePointSetFilter> hausdorff;
  hausdorff->SetInputConnection(0, boundary->GetOutputPort());
  hausdorff->SetInputData(1, inputSurface);
  hausdorff->SetTargetDistanceMethodToPointToCell();
  hausdorff->Update();
  Fidelity fidelity;
  fidelity.Hausdorff = hausdorff->GetOutput(0)->GetFieldData()->GetArray("HausdorffDistance")->GetTuple1(0);
  vtkDataArray* toInput = hausdorff->GetOutput(0)->GetPointData()->GetArray("Distance");
  vtkDataArray* toBoundary = hausdorff->GetOutput(1)->GetPointData()->GetArray("Distance");
  fidelity.Mean = 0.5 * (MeanOf(toInput) + MeanOf(toBoundary));
  fidelity.Crease = CreaseDeviation(surface.Mesh, *surface.Topology, boundary->GetOutput());
  polycubehex::BuildSurfaceOutput(input, surface, distances);
  std::vector<double> perPoint(surface.Mesh.NumberOfPoints());
  for (size_t v = 0; v < perPoint.size(); ++v)
  {
    perPoint[v] = toBoundary->GetTuple1(surface.SourcePoint[v]);
  }
  polycubehex::AddArray<vtkDoubleArray>(distances->GetPointData(), "SurfaceDistance", perPoint);
  distances->GetPointData()->SetActiveScalars("SurfaceDistance");
  return fidelity;
}
} // namespace

vtkPolycubeHexMesher::vtkPolycubeHexMesher()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
  this->SetNumberOfOutputPorts(3);
}

vtkPolycubeHexMesher::~vtkPolycubeHexMesher()
{
  this->SetController(nullptr);
}

int vtkPolycubeHexMesher::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 2)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPolyData");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

int vtkPolycubeHexMesher::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkPolycubeHexMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // On several ranks, rank 0 computes on the whole surface (vtkPolycubeHexParallel.h); first, before any return.
  const vtkSmartPointer<vtkPolyData> input =
    polycubehex::GatherOnFirstRank(this->Controller, vtkPolyData::GetData(inputVector[0], 0));
  if (!input)
  {
    return 1; // another rank computes; this one's outputs stay empty
  }
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkUnstructuredGrid* parametricOutput = vtkUnstructuredGrid::GetData(outputVector, 1);
  vtkPolyData* distanceOutput = vtkPolyData::GetData(outputVector, 2);

  polycubehex::CheckedSurface surface;
  if (!polycubehex::ExtractCheckedSurface(this, input, surface))
  {
    return 0;
  }
  vtkDataArray* valid = input->GetFieldData()->GetArray("PolycubeValid");
  vtkDataArray* coordinates = input->GetPointData()->GetArray("PolycubeCoordinates");
  vtkDataArray* labelArray = surface.Cells->GetCellData()->GetArray("PolycubeLabel");
  if (!valid || valid->GetNumberOfTuples() < 1 || !coordinates || coordinates->GetNumberOfComponents() != 3 ||
    coordinates->GetNumberOfTuples() != input->GetNumberOfPoints() || !labelArray ||
    labelArray->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("The input is not a polycube: it needs field data PolycubeValid, point data PolycubeCoordinates "
                  "(3 components) and cell data PolycubeLabel; connect output 0 of vtkGHBECVTPolycube.");
    return 0;
  }
  if (valid->GetTuple1(0) != 1.0)
  {
    const std::string why = polycubehex::InvalidReasons(input->GetFieldData());
    const std::string reasons = why.empty() ? "" : ": " + why;
    vtkErrorMacro("The input polycube is not valid (PolycubeValid = 0" << reasons
                                                                       << "); no hex mesh is made from it.");
    return 0;
  }
  const polycubehex::TriangleMesh& mesh = surface.Mesh;
  std::vector<polycubehex::Vec3> polycube(mesh.NumberOfPoints());
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    coordinates->GetTuple(surface.SourcePoint[v], polycube[v].data());
    if (!std::isfinite(polycube[v][0] + polycube[v][1] + polycube[v][2]))
    {
      vtkErrorMacro("PolycubeCoordinates of point " << surface.SourcePoint[v] << " are not finite.");
      return 0;
    }
  }
  std::vector<int> labels(mesh.NumberOfTriangles());
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    labels[t] = static_cast<int>(labelArray->GetTuple1(t));
    if (labels[t] < 0 || labels[t] > 5)
    {
      vtkErrorMacro("PolycubeLabel " << labels[t] << " of cell " << t << " is not in 0..5.");
      return 0;
    }
  }

  polycubehex::HexMesherParameters parameters;
  const polycubehex::TriangleMesh polycubeSurface{ polycube, mesh.Triangles };
  if (this->TargetNumberOfCells > 0)
  {
    parameters.CellSize = std::cbrt(std::abs(polycubehex::SignedVolume(polycubeSurface)) / this->TargetNumberOfCells);
  }
  else
  {
    parameters.CellSize = this->CellSize * polycubehex::BoundingBoxDiagonal(polycube);
  }
  parameters.AcceptableScaledJacobian = this->AcceptableScaledJacobian;
  parameters.MaximumCells = this->MaximumNumberOfCells;
  parameters.Pillowing = this->Pillowing;
  parameters.Smoothing.SmoothingIterations = this->SmoothingIterations;
  parameters.Smoothing.OptimizationIterations = this->OptimizationIterations;
  parameters.Smoothing.ProjectToSurface = this->ProjectToSurface;
  parameters.Smoothing.FitBoundary = this->BoundaryFitting;
  this->UpdateProgress(0.05);
  polycubehex::HexMesherResult result;
  try
  {
    result = polycubehex::MeshPolycube(
      mesh, polycube, labels, parameters, [this](double f) { this->UpdateProgress(0.05 + 0.85 * f); });
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro("Hex meshing ran out of memory; try a larger CellSize or a smaller MaximumNumberOfCells.");
    return 0;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Hex meshing failed: " << e.what());
    return 0;
  }
  if (result.EstimatedCells > 0.0)
  {
    // Cells grow with the cube of 1 / h: this h fits (TargetNumberOfCells is the maximum, then).
    const double fitting = 1.01 * parameters.CellSize * std::cbrt(result.EstimatedCells / parameters.MaximumCells) /
      polycubehex::BoundingBoxDiagonal(polycube);
    vtkErrorMacro("Hex meshing refused: the grid would hold about "
      << static_cast<long long>(result.EstimatedCells) << " cells, more than MaximumNumberOfCells ("
      << this->MaximumNumberOfCells << "); a CellSize of " << fitting << " or more (TargetNumberOfCells of "
      << this->MaximumNumberOfCells << " or fewer) would fit.");
    return 0;
  }
  if (!result.Error.empty())
  {
    vtkErrorMacro("Hex meshing failed at " << result.Error << ".");
    return 0;
  }

  const auto start = std::chrono::steady_clock::now();
  BuildGrid(result.Mesh, result.Mesh.Points, output);
  BuildGrid(result.Mesh, result.Parametric, parametricOutput);
  polycubehex::AddVectors(output->GetPointData(), "ParametricCoordinates", result.Parametric);
  polycubehex::AddVectors(parametricOutput->GetPointData(), "ParametricCoordinates", result.Parametric);

  const Quality quality = AddScaledJacobians(output, parametricOutput);
  this->UpdateProgress(0.95);
  const Fidelity fidelity = MeasureFidelity(output, input, surface, distanceOutput);
  const double diagonal = polycubehex::BoundingBoxDiagonal(mesh.Points);
  const double qualitySeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  for (vtkFieldData* field :
    { output->GetFieldData(), parametricOutput->GetFieldData(), distanceOutput->GetFieldData() })
  {
    polycubehex::AddFieldValues(field, "MinScaledJacobian", { quality.Minimum });
    polycubehex::AddFieldValues(field, "MeanScaledJacobian", { quality.Mean });
    polycubehex::AddFieldValue(field, "NumberOfInvertedCells", quality.Inverted);
    polycubehex::AddFieldValues(field, "HausdorffDistance", { fidelity.Hausdorff });
    polycubehex::AddFieldValues(
      field, "RelativeHausdorffDistance", { diagonal > 0.0 ? fidelity.Hausdorff / diagonal : 0.0 });
    polycubehex::AddFieldValues(field, "MeanDistance", { fidelity.Mean });
    polycubehex::AddFieldValues(field, "RelativeMeanDistance", { diagonal > 0.0 ? fidelity.Mean / diagonal : 0.0 });
    polycubehex::AddFieldValues(field, "CreaseDeviation", { fidelity.Crease });
    polycubehex::AddFieldValues(
      field, "RelativeCreaseDeviation", { diagonal > 0.0 ? fidelity.Crease / diagonal : 0.0 });
    polycubehex::AddFieldValues(field, "CellSize", { result.CellSize });
    polycubehex::AddFieldValue(field, "GridAttempts", result.Attempts);
    polycubehex::AddFieldValue(field, "GridCells", result.GridHexes);
    polycubehex::AddFieldValues(field, "Seconds",
      { result.Seconds[0], result.Seconds[1], result.Seconds[2], result.Seconds[3], qualitySeconds });
    polycubehex::AddFieldValues(field, "SmoothingSeconds",
      std::vector<double>(result.SmoothingSteps.begin(), result.SmoothingSteps.end()));
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPolycubeHexMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CellSize: " << this->CellSize << "\n";
  os << indent << "TargetNumberOfCells: " << this->TargetNumberOfCells << "\n";
  os << indent << "MaximumNumberOfCells: " << this->MaximumNumberOfCells << "\n";
  os << indent << "AcceptableScaledJacobian: " << this->AcceptableScaledJacobian << "\n";
  os << indent << "Pillowing: " << (this->Pillowing ? "On" : "Off") << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "OptimizationIterations: " << this->OptimizationIterations << "\n";
  os << indent << "ProjectToSurface: " << (this->ProjectToSurface ? "On" : "Off") << "\n";
  os << indent << "BoundaryFitting: " << (this->BoundaryFitting ? "On" : "Off") << "\n";
}
