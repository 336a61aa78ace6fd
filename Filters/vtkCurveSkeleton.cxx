#include "vtkCurveSkeleton.h"

#include "Skeleton/MeanCurvatureSkeleton.h"
#include "Skeleton/SkeletonFrames.h"
#include "vtkPolycubeHexParallel.h"
#include "vtkPolycubeHexSurface.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <exception>

vtkStandardNewMacro(vtkCurveSkeleton);
vtkCxxSetObjectMacro(vtkCurveSkeleton, Controller, vtkMultiProcessController);

vtkCurveSkeleton::vtkCurveSkeleton()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
  this->SetNumberOfOutputPorts(2);
}

vtkCurveSkeleton::~vtkCurveSkeleton()
{
  this->SetController(nullptr);
}

int vtkCurveSkeleton::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // On several ranks, rank 0 computes on the whole surface (vtkPolycubeHexParallel.h); first, before any return.
  const vtkSmartPointer<vtkPolyData> input =
    polycubehex::GatherOnFirstRank(this->Controller, vtkPolyData::GetData(inputVector[0], 0));
  if (!input)
  {
    return 1; // another rank computes; this one's outputs stay empty
  }
  vtkPolyData* skeletonOutput = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* surfaceOutput = vtkPolyData::GetData(outputVector, 1);

  polycubehex::CheckedSurface surface;
  if (!polycubehex::ExtractCheckedSurface(this, input, surface))
  {
    return 0;
  }

  polycubehex::MeanCurvatureSkeletonParameters parameters;
  parameters.QualitySpeedTradeoff = this->QualitySpeedTradeoff;
  parameters.MediallyCenteredSpeedTradeoff = this->MediallyCenteredSpeedTradeoff;
  parameters.MediallyCentered = this->MediallyCentered;
  parameters.AreaVariationFactor = this->AreaVariationFactor;
  parameters.MaxIterations = this->MaxIterations;
  parameters.MaxTriangleAngle = this->MaxTriangleAngle;
  parameters.MinEdgeLength = this->MinEdgeLength;

  polycubehex::MeanCurvatureSkeletonResult result;
  polycubehex::SkeletonFrames frames;
  std::vector<double> radii;
  try
  {
    result = polycubehex::ComputeMeanCurvatureSkeleton(
      surface.Mesh, parameters, [this](double f) { this->UpdateProgress(0.9 * f); });
    const polycubehex::MeshTopology topology(surface.Mesh);
    polycubehex::CompleteSurfaceCorrespondence(topology, surface.Mesh.Points, result.Graph);
    auto refine = [&]() {
      if (this->RefineCorrespondence)
      {
        polycubehex::RefineSurfaceCorrespondence(surface.Mesh.Points, result.Graph);
      }
      radii = polycubehex::SkeletonRadii(result.Graph, surface.Mesh.Points);
    };
    refine();
    if (this->PruneFactor > 0.0 &&
      polycubehex::PruneShortBranches(result.Graph, radii, this->PruneFactor) > 0)
    {
      refine();
    }
    frames = polycubehex::ComputeSkeletonFrames(result.Graph, this->TangentSmoothing);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Skeletonization failed: " << e.what());
    return 0;
  }
  const polycubehex::SkeletonGraph& graph = result.Graph;
  if (graph.NumberOfPoints() == 0)
  {
    vtkErrorMacro("Skeletonization produced no skeleton point.");
    return 0;
  }
  if (!result.Converged)
  {
    vtkWarningMacro("The contraction stopped at MaxIterations (" << this->MaxIterations
                                                                  << ") before the area converged.");
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(graph.NumberOfPoints());
  for (int i = 0; i < graph.NumberOfPoints(); ++i)
  {
    points->SetPoint(i, graph.Points[i].data());
  }
  vtkNew<vtkCellArray> lines;
  lines->AllocateExact(graph.NumberOfEdges(), 2 * graph.NumberOfEdges());
  for (const auto& e : graph.Edges)
  {
    const vtkIdType ids[2] = { e[0], e[1] };
    lines->InsertNextCell(2, ids);
  }
  skeletonOutput->SetPoints(points);
  skeletonOutput->SetLines(lines);
  vtkPointData* pd = skeletonOutput->GetPointData();
  polycubehex::AddArray<vtkDoubleArray>(pd, "Radius", radii);
  polycubehex::AddArray<vtkIntArray>(pd, "Degree", polycubehex::SkeletonDegrees(graph));
  polycubehex::AddVectors(pd, "Tangent", frames.Tangent);
  polycubehex::AddVectors(pd, "FrameU", frames.U);
  polycubehex::AddVectors(pd, "FrameV", frames.V);
  pd->SetActiveScalars("Radius");
  pd->SetActiveVectors("Tangent");
  polycubehex::AddFieldValue(skeletonOutput->GetFieldData(), "NumberOfCycles", polycubehex::SkeletonCycleCount(graph));
  polycubehex::AddFieldValue(skeletonOutput->GetFieldData(), "NumberOfIterations", result.Iterations);
  polycubehex::AddFieldValue(skeletonOutput->GetFieldData(), "Converged", result.Converged ? 1 : 0);

  polycubehex::BuildSurfaceOutput(input, surface, surfaceOutput);
  polycubehex::AddArray<vtkIntArray>(surfaceOutput->GetPointData(), "SkeletonPointId", graph.SurfaceToSkeleton);
  polycubehex::AddArray<vtkIntArray>(surfaceOutput->GetCellData(), "SkeletonPointId",
    polycubehex::TriangleMajority(surface.Mesh, graph.SurfaceToSkeleton));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCurveSkeleton::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "QualitySpeedTradeoff: " << this->QualitySpeedTradeoff << "\n";
  os << indent << "MediallyCenteredSpeedTradeoff: " << this->MediallyCenteredSpeedTradeoff << "\n";
  os << indent << "MediallyCentered: " << (this->MediallyCentered ? "On" : "Off") << "\n";
  os << indent << "AreaVariationFactor: " << this->AreaVariationFactor << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "MaxTriangleAngle: " << this->MaxTriangleAngle << "\n";
  os << indent << "MinEdgeLength: " << this->MinEdgeLength << "\n";
  os << indent << "PruneFactor: " << this->PruneFactor << "\n";
  os << indent << "RefineCorrespondence: " << (this->RefineCorrespondence ? "On" : "Off") << "\n";
  os << indent << "TangentSmoothing: " << this->TangentSmoothing << "\n";
}
