/**
 * @file SLOSegmentation.h
 * @brief The paper's §2 end to end: SLO eigenfunctions embed the vertices, a boundary-enhanced CVT (or the
 * k-means / PAM baselines) clusters them, and the clusters become connected segments.
 *
 * Steps: vertex normals and per-triangle second fundamental forms (Curvature.h); the SLO with curvature floor
 * ε = CurvatureEpsilon / bounding-box diagonal (SecondaryLaplacian.h); the NumberOfModes smallest non-trivial
 * eigenpairs (SpectralEmbedding.h); the embedding scaled to unit root-mean-square norm, so that η is
 * dimensionless; seeding (SeedGenerators) and clustering (BoundaryEnhancedCVT, with η = 0 for k-means, or
 * PartitionAroundMedoids); connected segments (SegmentConnectivity.h); triangle segments by majority of the
 * vertices (the smallest on a three-way tie).
 *
 * Precondition: a closed, manifold, single-component surface (SurfaceCheck) with more vertices than
 * NumberOfModes + 1 and than NumberOfSegments.
 */
#ifndef PolycubeHex_SLOSegmentation_h
#define PolycubeHex_SLOSegmentation_h

#include "Segmentation/BoundaryEnhancedCVT.h"
#include "Common/Progress.h"
#include "Mesh/TriangleMesh.h"

#include <Eigen/Dense>

#include <cstdint>
#include <string>
#include <vector>

namespace polycubehex
{

enum class ClusteringMethod
{
  CVT,    ///< boundary-enhanced harmonic CVT (the paper's method)
  KMeans, ///< the same iteration with η = 0
  PAM     ///< partitioning around medoids (the paper's baseline)
};

struct SLOSegmentationParameters
{
  int NumberOfModes = 3;
  int NumberOfSegments = 4;
  double Eta = 0.5;
  int RingSize = 2;
  double Tolerance = 1e-4;
  int MaxIterations = 100;
  std::uint32_t Seed = 0;
  SeedingMethod Seeding = SeedingMethod::FarthestPoint;
  double CurvatureEpsilon = 0.1;    ///< curvature floor times the bounding-box diagonal
  double MinimumSegmentSize = 0.01; ///< fraction of the area
  ClusteringMethod Method = ClusteringMethod::CVT;
};

struct SLOEmbedding
{
  Eigen::MatrixXd Coordinates; ///< one row per vertex, NumberOfModes columns, unit RMS norm
  Eigen::VectorXd Eigenvalues; ///< the non-trivial eigenvalues, increasing
  int ClampedTriangles = 0;
  std::string Error;
};

struct SLOClustering
{
  std::vector<int> Labels; ///< raw cluster of every vertex, before the connectivity step
  std::vector<double> Energy;
  int Iterations = 0;
  bool Converged = false;
};

struct SLOSegmentationResult
{
  SLOEmbedding Embedding;
  SLOClustering Clustering;
  std::vector<int> VertexSegments;
  std::vector<int> TriangleSegments;
  int NumberOfSegments = 0;
  double EmbeddingSeconds = 0.0, ClusteringSeconds = 0.0;
  std::string Error;
};

/// Curvature, SLO and eigen solve. On failure Error says why and Coordinates is empty.
SLOEmbedding ComputeSLOEmbedding(const TriangleMesh& mesh, int numberOfModes, double curvatureEpsilon,
  const ProgressCallback& progress = {});

/// Clusters an embedding (rows = vertices) with `parameters.Method`; vertexRings are N_ω for the CVT.
SLOClustering ClusterEmbedding(const Eigen::MatrixXd& embedding, const CompressedRows& vertexRings,
  const SLOSegmentationParameters& parameters, const ProgressCallback& progress = {});

/// All of it.
SLOSegmentationResult SegmentBySLO(
  const TriangleMesh& mesh, const SLOSegmentationParameters& parameters, const ProgressCallback& progress = {});

} // namespace polycubehex

#endif
