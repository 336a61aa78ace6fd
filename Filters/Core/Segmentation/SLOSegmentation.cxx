#include "Segmentation/SLOSegmentation.h"

#include "Mesh/Curvature.h"
#include "Segmentation/KMedoids.h"
#include "Segmentation/SecondaryLaplacian.h"
#include "Segmentation/SegmentConnectivity.h"
#include "Segmentation/SpectralEmbedding.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace polycubehex
{

namespace
{
double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

SLOEmbedding ComputeSLOEmbedding(const TriangleMesh& mesh, int numberOfModes, double curvatureEpsilon,
  const ProgressCallback& progress)
{
  SLOEmbedding embedding;
  const double diagonal = BoundingBoxDiagonal(mesh.Points);
  const std::vector<Tensor2> forms = SecondFundamentalForms(mesh, VertexNormals(mesh));
  const SecondaryLaplacian slo = AssembleSecondaryLaplacian(mesh, forms, curvatureEpsilon / diagonal);
  embedding.ClampedTriangles = slo.ClampedTriangles;
  ReportProgress(progress, 0.25); // the operator costs about a quarter of the eigen solve (benchmark)
  const EigenPairs pairs = SmallestEigenPairs(slo.Stiffness, slo.Mass, numberOfModes + 1);
  if (!pairs.Converged)
  {
    embedding.Error = "eigen solve: " + pairs.Error;
    return embedding;
  }
  embedding.Eigenvalues = pairs.Values.tail(numberOfModes);
  embedding.Coordinates = pairs.Vectors.rightCols(numberOfModes);
  // Eigenvectors are defined up to sign: fix it (largest-magnitude entry positive) for reproducible output.
  for (int k = 0; k < numberOfModes; ++k)
  {
    Eigen::Index at;
    embedding.Coordinates.col(k).cwiseAbs().maxCoeff(&at);
    if (embedding.Coordinates(at, k) < 0.0)
    {
      embedding.Coordinates.col(k) *= -1.0;
    }
  }
  // Commute-time weighting: mode k scaled by 1/sqrt(λ_k), so that the smoothest modes, which separate the
  // large parts, weigh most, and a localized higher mode cannot dominate the distances.
  for (int k = 0; k < numberOfModes; ++k)
  {
    embedding.Coordinates.col(k) /= std::sqrt(std::max(embedding.Eigenvalues[k], 1e-300));
  }
  const double rms = std::sqrt(embedding.Coordinates.squaredNorm() / std::max<Eigen::Index>(1, mesh.NumberOfPoints()));
  if (rms > 0.0)
  {
    embedding.Coordinates /= rms;
  }
  return embedding;
}

SLOClustering ClusterEmbedding(const Eigen::MatrixXd& embedding, const CompressedRows& vertexRings,
  const SLOSegmentationParameters& parameters, const ProgressCallback& progress)
{
  SLOClustering clustering;
  if (parameters.Method == ClusteringMethod::PAM)
  {
    const MedoidsResult pam = PartitionAroundMedoids(embedding, parameters.NumberOfSegments, 1000, progress);
    clustering.Labels = pam.Labels;
    clustering.Energy = { pam.Cost };
    clustering.Iterations = pam.Swaps;
    clustering.Converged = true;
    return clustering;
  }
  const std::vector<int> seeds =
    SeedGenerators(embedding, parameters.NumberOfSegments, parameters.Seeding, parameters.Seed);
  Eigen::MatrixXd generators(static_cast<Eigen::Index>(seeds.size()), embedding.cols());
  for (size_t k = 0; k < seeds.size(); ++k)
  {
    generators.row(k) = embedding.row(seeds[k]);
  }
  CVTParameters cvt;
  cvt.Eta = parameters.Method == ClusteringMethod::KMeans ? 0.0 : parameters.Eta;
  cvt.Tolerance = parameters.Tolerance;
  cvt.MaxIterations = parameters.MaxIterations;
  const CVTResult result = BoundaryEnhancedCVT(embedding, vertexRings, generators, cvt, progress);
  clustering.Labels = result.Labels;
  clustering.Energy = result.Energy;
  clustering.Iterations = result.Iterations;
  clustering.Converged = result.Converged;
  return clustering;
}

SLOSegmentationResult SegmentBySLO(
  const TriangleMesh& mesh, const SLOSegmentationParameters& parameters, const ProgressCallback& progress)
{
  SLOSegmentationResult result;
  auto start = std::chrono::steady_clock::now();
  result.Embedding = ComputeSLOEmbedding(mesh, parameters.NumberOfModes, parameters.CurvatureEpsilon,
    [&](double f) { ReportProgress(progress, 0.4 * f); });
  result.EmbeddingSeconds = Seconds(start);
  if (!result.Embedding.Error.empty())
  {
    result.Error = result.Embedding.Error;
    return result;
  }
  ReportProgress(progress, 0.4);
  start = std::chrono::steady_clock::now();
  const MeshTopology topology(mesh);
  const CompressedRows rings = topology.VertexRings(parameters.RingSize);
  result.Clustering = ClusterEmbedding(result.Embedding.Coordinates, rings, parameters,
    [&](double f) { ReportProgress(progress, 0.4 + 0.55 * f); });
  const WeightedGraph graph = VertexGraph(mesh, topology);
  result.VertexSegments = MakeSegmentsConnected(graph, result.Clustering.Labels, parameters.MinimumSegmentSize);
  result.NumberOfSegments = 1 + *std::max_element(result.VertexSegments.begin(), result.VertexSegments.end());
  result.TriangleSegments = TriangleMajority(mesh, result.VertexSegments);
  result.ClusteringSeconds = Seconds(start);
  ReportProgress(progress, 1.0);
  return result;
}

} // namespace polycubehex
