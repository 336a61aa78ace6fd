#include "vtkGHBECVTPolycube.h"

#include "Polycube/LabelSpace.h"
#include "Polycube/Polycube.h"
#include "Polycube/PolycubeArms.h"
#include "Skeleton/SkeletonFrames.h"
#include "Skeleton/SkeletonGraph.h"
#include "vtkCurveSkeleton.h"
#include "vtkPolycubeHexParallel.h"
#include "vtkPolycubeHexSurface.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCharArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <cmath>
#include <exception>

vtkStandardNewMacro(vtkGHBECVTPolycube);
vtkCxxSetObjectMacro(vtkGHBECVTPolycube, Controller, vtkMultiProcessController);

namespace
{
// The skeleton graph and frames of a vtkCurveSkeleton output 0; an empty message when it is one.
std::string ReadSkeleton(vtkPolyData* skeleton, polycubehex::SkeletonGraph& graph, polycubehex::SkeletonFrames& frames,
  std::vector<double>& radius)
{
  if (!skeleton || skeleton->GetNumberOfPoints() == 0)
  {
    return "it has no points";
  }
  vtkDataArray* arrays[3] = { skeleton->GetPointData()->GetArray("Tangent"),
    skeleton->GetPointData()->GetArray("FrameU"), skeleton->GetPointData()->GetArray("FrameV") };
  for (vtkDataArray* a : arrays)
  {
    if (!a || a->GetNumberOfComponents() != 3)
    {
      return "it lacks the 3-component point arrays Tangent, FrameU and FrameV";
    }
  }
  vtkDataArray* radii = skeleton->GetPointData()->GetArray("Radius");
  if (!radii)
  {
    return "it lacks the point array Radius";
  }
  if (skeleton->GetNumberOfPolys() + skeleton->GetNumberOfStrips() > 0)
  {
    return "it has surface cells (a skeleton has lines only)";
  }
  const vtkIdType n = skeleton->GetNumberOfPoints();
  graph.Points.resize(n);
  frames.Tangent.resize(n);
  frames.U.resize(n);
  frames.V.resize(n);
  radius.resize(n);
  for (vtkDataArray* a : { arrays[0], arrays[1], arrays[2], radii })
  {
    if (a->GetNumberOfTuples() != n)
    {
      return std::string("its point array ") + a->GetName() + " has " + std::to_string(a->GetNumberOfTuples()) +
        " tuples for " + std::to_string(n) + " points";
    }
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    radius[i] = radii->GetTuple1(i);
    skeleton->GetPoint(i, graph.Points[i].data());
    arrays[0]->GetTuple(i, frames.Tangent[i].data());
    arrays[1]->GetTuple(i, frames.U[i].data());
    arrays[2]->GetTuple(i, frames.V[i].data());
    double sum = radius[i];
    for (int c = 0; c < 3; ++c)
    {
      sum += graph.Points[i][c] + frames.Tangent[i][c] + frames.U[i][c] + frames.V[i][c];
    }
    if (!std::isfinite(sum))
    {
      return "point " + std::to_string(i) + " has a non-finite coordinate, radius or frame";
    }
  }
  vtkNew<vtkIdList> ids;
  vtkCellArray* lines = skeleton->GetLines();
  for (vtkIdType c = 0; lines && c < lines->GetNumberOfCells(); ++c)
  {
    lines->GetCellAtId(c, ids);
    for (vtkIdType k = 0; k + 1 < ids->GetNumberOfIds(); ++k)
    {
      const vtkIdType a = ids->GetId(k), b = ids->GetId(k + 1);
      if (a < 0 || b < 0 || a >= n || b >= n)
      {
        return "line " + std::to_string(c) + " refers to point " + std::to_string(a < 0 || a >= n ? a : b) +
          " of " + std::to_string(n);
      }
      graph.Edges.push_back({ static_cast<int>(std::min(a, b)), static_cast<int>(std::max(a, b)) });
    }
  }
  return "";
}

} // namespace

vtkGHBECVTPolycube::vtkGHBECVTPolycube()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

vtkGHBECVTPolycube::~vtkGHBECVTPolycube()
{
  this->SetController(nullptr);
}

int vtkGHBECVTPolycube::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{
// The curve skeleton the labeling reads, and each triangle's point on it.
struct SkeletonInput
{
  polycubehex::SkeletonGraph Graph;
  polycubehex::SkeletonFrames Frames;
  std::vector<double> Radius;
  std::vector<int> TrianglePoint;
  std::vector<polycubehex::SkeletonLimb> Limbs; ///< SkeletonLimbs: its protrusions among them
};

// The skeleton on input port 1, or one computed here when nothing is connected. False, with an error reported,
// when the skeleton is unusable.
bool ReadSkeletonInput(vtkGHBECVTPolycube* self, vtkPolyData* input, vtkPolyData* skeletonInput,
  const polycubehex::CheckedSurface& surface, SkeletonInput& read)
{
  const int nt = surface.Mesh.NumberOfTriangles();
  vtkSmartPointer<vtkPolyData> skeleton = skeletonInput;
  vtkSmartPointer<vtkDataArray> triangleSkeleton = surface.Cells->GetCellData()->GetArray("SkeletonPointId");
  if (!skeleton)
  {
    vtkNew<vtkPolyData> clean;
    polycubehex::BuildSurfaceOutput(input, surface, clean);
    vtkNew<vtkCurveSkeleton> skeletonizer;
    skeletonizer->SetController(nullptr); // this rank alone: the surface is already whole here
    skeletonizer->SetInputData(clean);
    skeletonizer->Update();
    skeleton = skeletonizer->GetOutput(0);
    triangleSkeleton = skeletonizer->GetOutput(1)->GetCellData()->GetArray("SkeletonPointId");
    if (skeleton->GetNumberOfPoints() == 0 || !triangleSkeleton)
    {
      vtkErrorWithObjectMacro(self, "The curve skeleton of the input could not be computed.");
      return false;
    }
  }
  const std::string problem = ReadSkeleton(skeleton, read.Graph, read.Frames, read.Radius);
  if (!problem.empty())
  {
    vtkErrorWithObjectMacro(
      self, "Input port 1 is not a curve skeleton (output 0 of vtkCurveSkeleton): " << problem << ".");
    return false;
  }
  if (!triangleSkeleton || triangleSkeleton->GetNumberOfTuples() != nt)
  {
    vtkErrorWithObjectMacro(self,
      "With a skeleton on input port 1, input port 0 needs the cell data SkeletonPointId: connect "
      "output 1 of the same vtkCurveSkeleton to input port 0.");
    return false;
  }
  read.TrianglePoint.resize(nt);
  for (int t = 0; t < nt; ++t)
  {
    read.TrianglePoint[t] = static_cast<int>(triangleSkeleton->GetTuple1(t));
    if (read.TrianglePoint[t] < 0 || read.TrianglePoint[t] >= read.Graph.NumberOfPoints())
    {
      vtkErrorWithObjectMacro(self,
        "SkeletonPointId " << read.TrianglePoint[t] << " of triangle " << t
                           << " refers to no point of the skeleton on input port 1.");
      return false;
    }
  }
  read.Limbs = polycubehex::SkeletonLimbs(read.Graph, read.Radius);
  return true;
}

// Per triangle, the label space of its skeleton point (empty for an empty `pointSpace`).
std::vector<Eigen::Matrix3d> TriangleLabelSpace(
  const SkeletonInput& skeleton, const std::vector<Eigen::Matrix3d>& pointSpace)
{
  std::vector<Eigen::Matrix3d> labelSpace;
  for (size_t t = 0; !pointSpace.empty() && t < skeleton.TrianglePoint.size(); ++t)
  {
    labelSpace.push_back(pointSpace[skeleton.TrianglePoint[t]]);
  }
  return labelSpace;
}

// The pre-segments (cell data SegmentId of vtkSLOSegmentation). False, with an error reported, when absent.
bool ReadSegments(vtkGHBECVTPolycube* self, const polycubehex::CheckedSurface& surface, std::vector<int>& segments)
{
  const int nt = surface.Mesh.NumberOfTriangles();
  vtkDataArray* ids = surface.Cells->GetCellData()->GetArray("SegmentId");
  if (!ids || ids->GetNumberOfTuples() != nt)
  {
    vtkErrorWithObjectMacro(
      self, "UsePreSegmentation is on but the input has no cell data SegmentId (from vtkSLOSegmentation).");
    return false;
  }
  segments.resize(nt);
  for (int t = 0; t < nt; ++t)
  {
    segments[t] = static_cast<int>(ids->GetTuple1(t));
  }
  return true;
}

// Output 0's arrays: the labels and charts, the polycube coordinates, and the figures in field data.
void AddPolycubeArrays(const polycubehex::PolycubeResult& result, bool usedSkeleton, int refinementRounds,
  const polycubehex::ArmCount& arms, vtkPolyData* labeled)
{
  polycubehex::AddArray<vtkIntArray>(labeled->GetCellData(), "PolycubeLabel", result.Labels);
  polycubehex::AddArray<vtkIntArray>(labeled->GetCellData(), "ChartId", result.Charts);
  labeled->GetCellData()->SetActiveScalars("PolycubeLabel");
  polycubehex::AddVectors(labeled->GetPointData(), "PolycubeCoordinates", result.Coordinates);
  polycubehex::AddArray<vtkCharArray>(labeled->GetPointData(), "IsCorner", result.IsCorner);
  vtkFieldData* field = labeled->GetFieldData();
  polycubehex::AddFieldValue(field, "NumberOfCharts", result.NumberOfCharts);
  polycubehex::AddFieldValue(field, "NumberOfCorners", result.NumberOfCorners);
  polycubehex::AddFieldValue(field, "PolycubeValid", result.Valid ? 1 : 0);
  polycubehex::AddFieldValue(field, "FlippedTriangles", result.FlippedTriangles);
  polycubehex::AddFieldValue(field, "Iterations", result.Iterations);
  polycubehex::AddFieldValue(field, "UsedCurveSkeleton", usedSkeleton ? 1 : 0);
  polycubehex::AddFieldValue(field, "SearchReach", result.SearchReach);
  polycubehex::AddFieldValue(field, "SmoothingIterations", result.SmoothingIterations);
  polycubehex::AddFieldValue(field, "RefinementRounds", refinementRounds);
  std::vector<double> frame; // row-major: the polycube's axes in the input's coordinates
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      frame.push_back(result.Frame(i, j));
    }
  }
  polycubehex::AddFieldValues(field, "PolycubeFrame", frame);
  polycubehex::AddFieldValue(field, "CVTNumberOfCharts", result.CVTCharts);
  polycubehex::AddFieldValue(field, "CVTNumberOfCorners", result.CVTCorners);
  polycubehex::AddFieldValue(field, "NumberOfBranches", arms.Branches);
  polycubehex::AddFieldValue(field, "NumberOfArms", arms.Arms);
  vtkNew<vtkDoubleArray> seconds;
  seconds->SetName("Seconds"); // labeling, repair, deformation
  seconds->InsertNextValue(result.LabelingSeconds);
  seconds->InsertNextValue(result.RepairSeconds);
  seconds->InsertNextValue(result.DeformationSeconds);
  field->AddArray(seconds);
  vtkNew<vtkStringArray> reasons;
  reasons->SetName("InvalidReasons");
  for (const std::string& r : result.InvalidReasons)
  {
    reasons->InsertNextValue(r);
  }
  field->AddArray(reasons);
}
} // namespace

int vtkGHBECVTPolycube::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // On several ranks, rank 0 computes on the whole surface and skeleton (vtkPolycubeHexParallel.h); first, before
  // any return, and on every rank alike (whether port 1 is connected is the same on all).
  const vtkSmartPointer<vtkPolyData> input =
    polycubehex::GatherOnFirstRank(this->Controller, vtkPolyData::GetData(inputVector[0], 0));
  const vtkSmartPointer<vtkPolyData> skeletonInput = this->GetNumberOfInputConnections(1) > 0
    ? polycubehex::GatherOnFirstRank(this->Controller, vtkPolyData::GetData(inputVector[1], 0))
    : nullptr;
  if (!input)
  {
    return 1; // another rank computes; this one's outputs stay empty
  }
  vtkPolyData* labeled = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* polycube = vtkPolyData::GetData(outputVector, 1);

  polycubehex::CheckedSurface surface;
  if (!polycubehex::ExtractCheckedSurface(this, input, surface))
  {
    return 0;
  }
  const int refinementRounds = polycubehex::RefineCheckedSurface(this, surface, this->MaximumRingArea);
  const polycubehex::TriangleMesh& mesh = surface.Mesh;
  std::vector<Eigen::Matrix3d> labelSpace, plainFrames;
  SkeletonInput skeleton;
  if (this->UseCurveSkeleton)
  {
    if (!ReadSkeletonInput(this, input, skeletonInput, surface, skeleton))
    {
      return 0;
    }
    const polycubehex::SkeletonLabelSpaces spaces = polycubehex::LabelSpacesOf(
      mesh, skeleton.TrianglePoint, skeleton.Graph, skeleton.Frames, skeleton.Radius, skeleton.Limbs);
    labelSpace = TriangleLabelSpace(skeleton, spaces.First);
    plainFrames = TriangleLabelSpace(skeleton, spaces.Alternative);
  }
  this->UpdateProgress(0.2);
  std::vector<int> segments;
  if (this->UsePreSegmentation && !ReadSegments(this, surface, segments))
  {
    return 0;
  }

  polycubehex::PolycubeParameters parameters;
  parameters.Lambda = this->Lambda;
  parameters.RingSize = this->RingSize;
  parameters.Tolerance = this->Tolerance;
  parameters.MaxIterations = this->MaxIterations;
  parameters.MinimumChartArea = this->MinimumChartArea;
  parameters.MaxRepairIterations = this->MaxRepairIterations;
  parameters.SearchReach = this->SearchReach;
  parameters.SmoothingIterations = this->SmoothingIterations;
  // With branches the skeleton's plain frames are tried too, when the body and branches and world axes both fail
  // (cheburashka in random poses: valid in 7 of 9 with the plain frames, 3 of 9 without them).
  parameters.AlternativeLabelSpace = plainFrames;
  if (this->UseCurveSkeleton)
  {
    // A thin protrusion's faces are small for the whole surface but not for the protrusion (PolycubeArms.h).
    parameters.ChartAreaFloors = polycubehex::ChartAreaFloors(
      mesh, skeleton.TrianglePoint, skeleton.Graph, skeleton.Limbs, this->MinimumChartArea);
  }
  polycubehex::PolycubeResult result;
  bool usedSkeleton = false;
  try
  {
    result = polycubehex::ConstructPolycubeWithFallback(mesh, labelSpace, segments, parameters, usedSkeleton,
      [this](double f) { this->UpdateProgress(0.2 + 0.8 * f); }, surface.Topology.get());
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Polycube construction failed: " << e.what());
    return 0;
  }

  polycubehex::BuildSurfaceOutput(input, surface, labeled);
  // Branches and arms (PolycubeArms.h) need the skeleton; without it, −1.
  const polycubehex::ArmCount arms = this->UseCurveSkeleton
    ? polycubehex::CountArms(mesh, skeleton.TrianglePoint, skeleton.Graph, skeleton.Limbs, result.Charts)
    : polycubehex::ArmCount{ -1, -1 };
  AddPolycubeArrays(result, usedSkeleton, refinementRounds, arms, labeled);
  polycube->ShallowCopy(labeled);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.NumberOfPoints());
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    points->SetPoint(v, result.Coordinates[v].data());
  }
  polycube->SetPoints(points);
  if (!result.Valid)
  {
    std::string all;
    for (const std::string& r : result.InvalidReasons)
    {
      all += (all.empty() ? "" : "; ") + r;
    }
    vtkWarningMacro("No valid polycube after " << result.Iterations << " repair iterations: " << all << ".");
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkGHBECVTPolycube::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UseCurveSkeleton: " << (this->UseCurveSkeleton ? "On" : "Off") << "\n";
  os << indent << "UsePreSegmentation: " << (this->UsePreSegmentation ? "On" : "Off") << "\n";
  os << indent << "Lambda: " << this->Lambda << "\n";
  os << indent << "RingSize: " << this->RingSize << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "MinimumChartArea: " << this->MinimumChartArea << "\n";
  os << indent << "MaxRepairIterations: " << this->MaxRepairIterations << "\n";
  os << indent << "SearchReach: " << this->SearchReach << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "MaximumRingArea: " << this->MaximumRingArea << "\n";
}
