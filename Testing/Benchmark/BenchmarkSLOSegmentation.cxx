// Benchmark of vtkSLOSegmentation: seconds per stage (curvature + operator, eigen solve, CVT clustering),
// PAM on the same embedding and the ratio PAM / CVT, the whole filter, and boundary length and connected
// components of the raw clusters. Then a scaling table on one model refined and coarsened.
//   BenchmarkSLOSegmentation [--segments L] [--no-pam] [--scaling MODEL] MODEL...
#include "../Cxx/FilterTesting.h"
#include "BenchmarkMesh.h"
#include "Mesh/Curvature.h"
#include "Segmentation/SLOSegmentation.h"
#include "Segmentation/SecondaryLaplacian.h"
#include "Segmentation/SegmentConnectivity.h"
#include "Segmentation/SpectralEmbedding.h"
#include "Mesh/SurfaceCheck.h"
#include "vtkSLOSegmentation.h"

#include <vtkLoopSubdivisionFilter.h>
#include <vtkQuadricDecimation.h>
#include <vtkTriangleFilter.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

using namespace polycubehex;

namespace
{
double Since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool ToMesh(vtkPolyData* surface, TriangleMesh& mesh)
{
  std::vector<int> source;
  SurfaceReport report;
  return PrepareSurface(ToTriangleMesh(surface), 0, mesh, source, report);
}

struct Row
{
  double Operator = 0, Eigen = 0, CVT = 0, PAM = -1, Filter = 0;
  double CVTBoundary = 0, KMeansBoundary = 0, PAMBoundary = -1;
  int CVTComponents = 0, KMeansComponents = 0, PAMComponents = -1;
};

Row Measure(vtkPolyData* surface, const TriangleMesh& mesh, int segments, bool pam)
{
  Row row;
  SLOSegmentationParameters parameters;
  parameters.NumberOfSegments = segments;
  auto start = std::chrono::steady_clock::now();
  const std::vector<Tensor2> forms = SecondFundamentalForms(mesh, VertexNormals(mesh));
  const SecondaryLaplacian slo =
    AssembleSecondaryLaplacian(mesh, forms, parameters.CurvatureEpsilon / BoundingBoxDiagonal(mesh.Points));
  row.Operator = Since(start);
  start = std::chrono::steady_clock::now();
  const EigenPairs pairs = SmallestEigenPairs(slo.Stiffness, slo.Mass, parameters.NumberOfModes + 1);
  row.Eigen = Since(start);
  const SLOEmbedding embedding = ComputeSLOEmbedding(mesh, parameters.NumberOfModes, parameters.CurvatureEpsilon);
  const MeshTopology topology(mesh);
  const WeightedGraph graph = VertexGraph(mesh, topology);
  auto quality = [&](const std::vector<int>& labels, double& boundary, int& components) {
    std::vector<int> pieces;
    components = LabelComponents(graph, labels, pieces);
    boundary = BoundaryLength(graph, labels) / BoundingBoxDiagonal(mesh.Points);
  };
  start = std::chrono::steady_clock::now();
  const CompressedRows rings = topology.VertexRings(parameters.RingSize);
  const SLOClustering cvt = ClusterEmbedding(embedding.Coordinates, rings, parameters);
  row.CVT = Since(start);
  quality(cvt.Labels, row.CVTBoundary, row.CVTComponents);
  parameters.Method = ClusteringMethod::KMeans;
  quality(ClusterEmbedding(embedding.Coordinates, rings, parameters).Labels, row.KMeansBoundary, row.KMeansComponents);
  if (pam)
  {
    parameters.Method = ClusteringMethod::PAM;
    start = std::chrono::steady_clock::now();
    const SLOClustering medoids = ClusterEmbedding(embedding.Coordinates, rings, parameters);
    row.PAM = Since(start);
    quality(medoids.Labels, row.PAMBoundary, row.PAMComponents);
  }
  vtkNew<vtkSLOSegmentation> filter;
  filter->SetInputData(surface);
  filter->SetNumberOfSegments(segments);
  start = std::chrono::steady_clock::now();
  filter->Update();
  row.Filter = Since(start);
  return row;
}
} // namespace

int main(int argc, char* argv[])
{
  int segments = 8;
  bool pam = true;
  std::string scaling;
  std::vector<std::string> models;
  for (int a = 1; a < argc; ++a)
  {
    if (!std::strcmp(argv[a], "--segments") && a + 1 < argc)
    {
      segments = std::atoi(argv[++a]);
    }
    else if (!std::strcmp(argv[a], "--no-pam"))
    {
      pam = false;
    }
    else if (!std::strcmp(argv[a], "--scaling") && a + 1 < argc)
    {
      scaling = argv[++a];
    }
    else
    {
      models.push_back(argv[a]);
    }
  }
  std::printf("Stages (seconds), L = %d segments, p = 3 modes; boundary length of the raw clusters in bbox "
              "diagonals, connected components of the raw clusters.\n\n",
    segments);
  std::printf("| model | triangles | curvature + operator | eigen solve | CVT | PAM | PAM / CVT | whole filter | "
              "boundary CVT / k-means / PAM | components CVT / k-means / PAM |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---|---|\n");
  for (const std::string& path : models)
  {
    auto surface = filtertesting::ReadSurface(path);
    TriangleMesh mesh;
    if (!ToMesh(surface, mesh))
    {
      std::printf("| %s | (not a valid surface) |\n", path.c_str());
      continue;
    }
    const Row r = Measure(surface, mesh, segments, pam);
    const std::string name = path.substr(path.find_last_of('/') + 1);
    std::printf("| %s | %d | %.3f | %.3f | %.3f | %s | %s | %.3f | %.2f / %.2f / %s | %d / %d / %s |\n", name.c_str(),
      mesh.NumberOfTriangles(), r.Operator, r.Eigen, r.CVT, pam ? std::to_string(r.PAM).substr(0, 7).c_str() : "-",
      pam ? std::to_string(r.PAM / r.CVT).substr(0, 6).c_str() : "-", r.Filter, r.CVTBoundary, r.KMeansBoundary,
      pam ? std::to_string(r.PAMBoundary).substr(0, 5).c_str() : "-", r.CVTComponents, r.KMeansComponents,
      pam ? std::to_string(r.PAMComponents).c_str() : "-");
    std::fflush(stdout);
  }
  if (!scaling.empty())
  {
    std::printf("\nScaling on %s (coarsened by vtkQuadricDecimation, refined by vtkLoopSubdivisionFilter); PAM only "
                "up to 25k triangles.\n\n",
      scaling.c_str());
    std::printf("| triangles | curvature + operator | eigen solve | CVT | PAM | whole filter |\n");
    std::printf("|---:|---:|---:|---:|---:|---:|\n");
    auto base = filtertesting::ReadSurface(scaling);
    std::vector<vtkSmartPointer<vtkPolyData>> levels;
    vtkNew<vtkQuadricDecimation> coarse;
    coarse->SetInputData(base);
    coarse->SetTargetReduction(0.8);
    coarse->Update();
    levels.push_back(coarse->GetOutput());
    levels.push_back(base);
    vtkNew<vtkLoopSubdivisionFilter> fine;
    fine->SetInputData(base);
    fine->SetNumberOfSubdivisions(1);
    fine->Update();
    levels.push_back(fine->GetOutput());
    vtkNew<vtkLoopSubdivisionFilter> finer;
    finer->SetInputData(base);
    finer->SetNumberOfSubdivisions(2);
    vtkNew<vtkQuadricDecimation> half;
    half->SetInputConnection(finer->GetOutputPort());
    half->SetTargetReduction(0.5);
    half->Update();
    levels.push_back(half->GetOutput());
    for (auto& level : levels)
    {
      TriangleMesh mesh;
      if (!ToMesh(level, mesh))
      {
        std::printf("| %lld | (not a valid surface after resampling) |\n", static_cast<long long>(level->GetNumberOfCells()));
        continue;
      }
      const bool withPam = pam && mesh.NumberOfTriangles() <= 26000;
      const Row r = Measure(level, mesh, segments, withPam);
      std::printf("| %d | %.3f | %.3f | %.3f | %s | %.3f |\n", mesh.NumberOfTriangles(), r.Operator, r.Eigen, r.CVT,
        withPam ? std::to_string(r.PAM).substr(0, 7).c_str() : "-", r.Filter);
      std::fflush(stdout);
    }
  }
  return 0;
}
