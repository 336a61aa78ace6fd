#include "vtkSLOSegmentation.h"

#include "Segmentation/SLOSegmentation.h"
#include "vtkPolycubeHexParallel.h"
#include "vtkPolycubeHexSurface.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkMultiProcessController.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <exception>

vtkStandardNewMacro(vtkSLOSegmentation);
vtkCxxSetObjectMacro(vtkSLOSegmentation, Controller, vtkMultiProcessController);

vtkSLOSegmentation::vtkSLOSegmentation()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkSLOSegmentation::~vtkSLOSegmentation()
{
  this->SetController(nullptr);
}

int vtkSLOSegmentation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // On several ranks, rank 0 computes on the whole surface (vtkPolycubeHexParallel.h); first, before any return.
  const vtkSmartPointer<vtkPolyData> input =
    polycubehex::GatherOnFirstRank(this->Controller, vtkPolyData::GetData(inputVector[0], 0));
  if (!input)
  {
    return 1; // another rank computes; this one's outputs stay empty
  }
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);

  // Parameter errors first: they do not depend on the surface.
  if (this->NumberOfModes < 1)
  {
    vtkErrorMacro("NumberOfModes must be at least 1 (got " << this->NumberOfModes << ").");
    return 0;
  }
  if (this->NumberOfSegments < 1)
  {
    vtkErrorMacro("NumberOfSegments must be at least 1 (got " << this->NumberOfSegments << ").");
    return 0;
  }
  if (!(this->Eta >= 0.0))
  {
    vtkErrorMacro("Eta must be >= 0 (got " << this->Eta << "); 0 is k-means.");
    return 0;
  }
  polycubehex::CheckedSurface surface;
  if (!polycubehex::ExtractCheckedSurface(this, input, surface))
  {
    return 0;
  }
  const int n = surface.Mesh.NumberOfPoints();
  if (this->NumberOfSegments > n)
  {
    vtkErrorMacro("NumberOfSegments (" << this->NumberOfSegments << ") is larger than the number of vertices ("
                                       << n << ").");
    return 0;
  }
  if (this->NumberOfModes + 1 >= n)
  {
    vtkErrorMacro("NumberOfModes (" << this->NumberOfModes << ") needs more than " << this->NumberOfModes + 1
                                    << " vertices; the surface has " << n << ".");
    return 0;
  }

  polycubehex::SLOSegmentationParameters parameters;
  parameters.NumberOfModes = this->NumberOfModes;
  parameters.NumberOfSegments = this->NumberOfSegments;
  parameters.Eta = this->Eta;
  parameters.RingSize = this->RingSize;
  parameters.Tolerance = this->Tolerance;
  parameters.MaxIterations = this->MaxIterations;
  parameters.Seed = static_cast<std::uint32_t>(this->Seed);
  parameters.Seeding = this->Seeding == KMEANS_PLUS_PLUS ? polycubehex::SeedingMethod::KMeansPlusPlus
                                                         : polycubehex::SeedingMethod::FarthestPoint;
  parameters.CurvatureEpsilon = this->CurvatureEpsilon;
  parameters.MinimumSegmentSize = this->MinimumSegmentSize;
  parameters.Method = this->ClusteringMethod == PAM
    ? polycubehex::ClusteringMethod::PAM
    : (this->ClusteringMethod == KMEANS ? polycubehex::ClusteringMethod::KMeans : polycubehex::ClusteringMethod::CVT);

  polycubehex::SLOSegmentationResult result;
  try
  {
    result = polycubehex::SegmentBySLO(surface.Mesh, parameters, [this](double f) { this->UpdateProgress(f); });
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Segmentation failed: " << e.what());
    return 0;
  }
  if (!result.Error.empty())
  {
    vtkErrorMacro("Segmentation failed: " << result.Error);
    return 0;
  }

  polycubehex::BuildSurfaceOutput(input, surface, output);
  polycubehex::AddArray<vtkIntArray>(output->GetPointData(), "SegmentId", result.VertexSegments);
  vtkNew<vtkDoubleArray> modes;
  modes->SetName("SLOModes");
  modes->SetNumberOfComponents(this->NumberOfModes);
  modes->SetNumberOfTuples(n);
  const Eigen::MatrixXd& embedding = result.Embedding.Coordinates;
  for (int i = 0; i < n; ++i)
  {
    for (int k = 0; k < this->NumberOfModes; ++k)
    {
      modes->SetTypedComponent(i, k, embedding(i, k));
    }
  }
  output->GetPointData()->AddArray(modes);
  output->GetPointData()->SetActiveScalars("SegmentId");
  polycubehex::AddArray<vtkIntArray>(output->GetCellData(), "SegmentId", result.TriangleSegments);
  output->GetCellData()->SetActiveScalars("SegmentId");
  const Eigen::VectorXd& values = result.Embedding.Eigenvalues;
  polycubehex::AddFieldValues(
    output->GetFieldData(), "SLOEigenvalues", std::vector<double>(values.data(), values.data() + values.size()));
  polycubehex::AddFieldValues(output->GetFieldData(), "ClusteringEnergy", result.Clustering.Energy);
  polycubehex::AddFieldValue(output->GetFieldData(), "NumberOfIterations", result.Clustering.Iterations);
  polycubehex::AddFieldValue(output->GetFieldData(), "NumberOfSegments", result.NumberOfSegments);
  if (!result.Clustering.Converged)
  {
    vtkWarningMacro("The clustering stopped at MaxIterations (" << this->MaxIterations
                                                                << ") before the energy converged.");
  }
  return 1;
}

void vtkSLOSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* methods[] = { "CVT", "KMeans", "PAM" };
  os << indent << "NumberOfModes: " << this->NumberOfModes << "\n";
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
  os << indent << "Eta: " << this->Eta << "\n";
  os << indent << "RingSize: " << this->RingSize << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Seeding: " << (this->Seeding == KMEANS_PLUS_PLUS ? "KMeansPlusPlus" : "FarthestPoint") << "\n";
  os << indent << "CurvatureEpsilon: " << this->CurvatureEpsilon << "\n";
  os << indent << "MinimumSegmentSize: " << this->MinimumSegmentSize << "\n";
  os << indent << "ClusteringMethod: " << methods[this->ClusteringMethod] << "\n";
}
