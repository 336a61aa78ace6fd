// The boundary-enhanced CVT, its seeding, PAM and the connectivity step against known answers.
#include "Segmentation/BoundaryEnhancedCVT.h"
#include "Segmentation/KMedoids.h"
#include "Segmentation/SegmentConnectivity.h"
#include "TestHarness.h"
#include "TestMeshes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <random>
#include <set>

using namespace polycubehex;

namespace
{
// Standard normal samples from the raw Mersenne twister (portable, unlike std::normal_distribution).
class Gaussian
{
public:
  explicit Gaussian(unsigned seed)
    : Random(seed)
  {
  }
  double operator()()
  {
    const double u = (static_cast<double>(this->Random()) + 0.5) / 4294967296.0;
    const double v = (static_cast<double>(this->Random()) + 0.5) / 4294967296.0;
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::acos(-1.0) * v);
  }

private:
  std::mt19937 Random;
};

CompressedRows SelfOnly(int n)
{
  CompressedRows rows;
  for (int i = 0; i < n; ++i)
  {
    rows.Indices.push_back(i);
    rows.Offsets.push_back(i + 1);
  }
  return rows;
}

Eigen::MatrixXd Blobs(int perBlob, double sigma, unsigned seed)
{
  const double centres[3][2] = { { 0, 0 }, { 5, 0 }, { 0, 5 } };
  Gaussian g(seed);
  Eigen::MatrixXd data(3 * perBlob, 2);
  for (int b = 0; b < 3; ++b)
  {
    for (int i = 0; i < perBlob; ++i)
    {
      data(b * perBlob + i, 0) = centres[b][0] + sigma * g();
      data(b * perBlob + i, 1) = centres[b][1] + sigma * g();
    }
  }
  return data;
}

void TestRecoversBlobs()
{
  const int per = 100;
  const Eigen::MatrixXd data = Blobs(per, 0.5, 7);
  const std::vector<int> seeds = SeedGenerators(data, 3, SeedingMethod::FarthestPoint, 0);
  CHECK_EQUAL(std::set<int>(seeds.begin(), seeds.end()).size(), size_t(3));
  Eigen::MatrixXd generators(3, 2);
  for (int k = 0; k < 3; ++k)
  {
    generators.row(k) = data.row(seeds[k]);
  }
  CVTParameters parameters;
  const CVTResult result = BoundaryEnhancedCVT(data, SelfOnly(3 * per), generators, parameters);
  CHECK(result.Converged);
  // Every blob is one cluster, and the clusters differ.
  std::set<int> used;
  for (int b = 0; b < 3; ++b)
  {
    for (int i = 1; i < per; ++i)
    {
      CHECK_EQUAL(result.Labels[b * per + i], result.Labels[b * per]);
    }
    used.insert(result.Labels[b * per]);
  }
  CHECK_EQUAL(used.size(), size_t(3));
  // Generators at the blob centres (within a few standard errors of the mean, 0.5 / sqrt(100)).
  const double centres[3][2] = { { 0, 0 }, { 5, 0 }, { 0, 5 } };
  for (int b = 0; b < 3; ++b)
  {
    const int k = result.Labels[b * per];
    CHECK(std::hypot(result.Generators(k, 0) - centres[b][0], result.Generators(k, 1) - centres[b][1]) < 0.2);
  }
  // The harmonic energy does not increase (up to rounding).
  for (size_t i = 1; i < result.Energy.size(); ++i)
  {
    CHECK(result.Energy[i] <= result.Energy[i - 1] * (1.0 + 1e-9));
  }
  // KMeans++ seeding is deterministic for a seed and gives distinct rows.
  const std::vector<int> a = SeedGenerators(data, 5, SeedingMethod::KMeansPlusPlus, 42);
  const std::vector<int> b = SeedGenerators(data, 5, SeedingMethod::KMeansPlusPlus, 42);
  CHECK(a == b);
  CHECK_EQUAL(std::set<int>(a.begin(), a.end()).size(), size_t(5));
}

void TestFarthestPointSeeding()
{
  Eigen::MatrixXd line(10, 1);
  for (int i = 0; i < 10; ++i)
  {
    line(i, 0) = i;
  }
  const std::vector<int> seeds = SeedGenerators(line, 3, SeedingMethod::FarthestPoint, 3);
  CHECK_EQUAL(seeds[0], 3);
  CHECK_EQUAL(seeds[1], 9); // farthest from 3
  CHECK_EQUAL(seeds[2], 0); // farthest from {3, 9}
}

void TestUnitGenerators()
{
  // Unit vectors around +x and +y: with UnitGenerators the generators stay on the unit circle.
  Gaussian g(3);
  Eigen::MatrixXd data(200, 2);
  for (int i = 0; i < 200; ++i)
  {
    const double angle = (i < 100 ? 0.0 : std::acos(-1.0) / 2) + 0.2 * g();
    data.row(i) << std::cos(angle), std::sin(angle);
  }
  Eigen::MatrixXd generators(2, 2);
  generators << 1, 0, 0, 1;
  CVTParameters parameters;
  parameters.UnitGenerators = true;
  const CVTResult result = BoundaryEnhancedCVT(data, SelfOnly(200), generators, parameters);
  for (int k = 0; k < 2; ++k)
  {
    CHECK_NEAR(result.Generators.row(k).norm(), 1.0, 1e-12);
  }
}

void TestBoundaryTermRemovesSpeckles()
{
  // A torus lattice whose vertices carry a step (0 on one half of the rings, 1 on the other) plus noise of
  // standard deviation 0.3: k-means (η = 0) misassigns the vertices whose noise exceeds 0.5 (about 5%), which
  // leaves speckles; the boundary term over 2-ring neighbourhoods removes them.
  const int n = 60, m = 40;
  const TriangleMesh torus = testmeshes::RegularTorus(n, m);
  const MeshTopology topology(torus);
  const CompressedRows rings = topology.VertexRings(2);
  Gaussian g(11);
  Eigen::MatrixXd data(n * m, 1);
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      data(i * m + j, 0) = (i < n / 2 ? 0.0 : 1.0) + 0.3 * g();
    }
  }
  Eigen::MatrixXd generators(2, 1);
  generators << 0.0, 1.0;
  const WeightedGraph graph = VertexGraph(torus, topology);
  auto measure = [&](double eta, double& boundary, int& components) {
    CVTParameters parameters;
    parameters.Eta = eta;
    const CVTResult result = BoundaryEnhancedCVT(data, rings, generators, parameters);
    boundary = BoundaryLength(graph, result.Labels);
    std::vector<int> pieces;
    components = LabelComponents(graph, result.Labels, pieces);
  };
  double kmeansBoundary, cvtBoundary;
  int kmeansComponents, cvtComponents;
  measure(0.0, kmeansBoundary, kmeansComponents);
  measure(2.0, cvtBoundary, cvtComponents);
  // The noise-free step: two bands, two boundary rings.
  std::vector<int> step(n * m);
  for (int v = 0; v < n * m; ++v)
  {
    step[v] = v / m < n / 2 ? 0 : 1;
  }
  const double clean = BoundaryLength(graph, step);
  std::cout << "boundary length: k-means " << kmeansBoundary << " (" << kmeansComponents << " components), CVT "
            << cvtBoundary << " (" << cvtComponents << " components), noise-free step " << clean << "\n";
  CHECK(kmeansComponents > 2);
  CHECK(kmeansBoundary > 2.0 * clean);
  CHECK_EQUAL(cvtComponents, 2);
  CHECK(cvtBoundary <= 1.1 * clean);
}

void TestPAMFindsTheOptimum()
{
  // On three small blobs the medoids PAM finds are the best of all C(15, 3) choices.
  const Eigen::MatrixXd data = Blobs(5, 0.8, 5);
  const MedoidsResult pam = PartitionAroundMedoids(data, 3);
  double best = 1e300;
  const int n = static_cast<int>(data.rows());
  for (int a = 0; a < n; ++a)
  {
    for (int b = a + 1; b < n; ++b)
    {
      for (int c = b + 1; c < n; ++c)
      {
        double cost = 0.0;
        for (int i = 0; i < n; ++i)
        {
          cost += std::min({ (data.row(i) - data.row(a)).norm(), (data.row(i) - data.row(b)).norm(),
            (data.row(i) - data.row(c)).norm() });
        }
        best = std::min(best, cost);
      }
    }
  }
  CHECK_NEAR(pam.Cost, best, 1e-9 * best);
  for (int i = 0; i < n; ++i)
  {
    // Labels point at the nearest medoid.
    double nearest = 1e300;
    for (int medoid : pam.Medoids)
    {
      nearest = std::min(nearest, (data.row(i) - data.row(medoid)).norm());
    }
    CHECK_NEAR((data.row(i) - data.row(pam.Medoids[pam.Labels[i]])).norm(), nearest, 1e-12);
  }
}

void TestConnectivity()
{
  // Torus lattice: label 0 on rings 0..29 and a 2 x 2 island of label 0 inside the label-1 half, and label 1
  // on the rest: the island merges into label 1; then label 0 is one band, label 1 one band.
  const int n = 60, m = 40;
  const TriangleMesh torus = testmeshes::RegularTorus(n, m);
  const MeshTopology topology(torus);
  const WeightedGraph graph = VertexGraph(torus, topology);
  std::vector<int> labels(n * m);
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      labels[i * m + j] = i < 30 ? 0 : 1;
    }
  }
  for (int i = 44; i < 46; ++i)
  {
    for (int j = 10; j < 12; ++j)
    {
      labels[i * m + j] = 0;
    }
  }
  std::vector<int> pieces;
  CHECK_EQUAL(LabelComponents(graph, labels, pieces), 3);
  const std::vector<int> segments = MakeSegmentsConnected(graph, labels, 0.01);
  CHECK_EQUAL(*std::max_element(segments.begin(), segments.end()), 1);
  CHECK_EQUAL(segments[44 * m + 10], segments[40 * m]);
  // A label in two big pieces (two bands with label 0, split by label-1 bands) becomes two segments.
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      labels[i * m + j] = (i / 15) % 2;
    }
  }
  const std::vector<int> bands = MakeSegmentsConnected(graph, labels, 0.01);
  CHECK_EQUAL(*std::max_element(bands.begin(), bands.end()), 3);
}

// The CVT as written before its counts were kept up to date and its distances taken column by column: a full
// recount of every neighbourhood and Eigen's row reductions in each iteration.
CVTResult PlainCVT(const Eigen::MatrixXd& data, const CompressedRows& neighborhoods,
  const Eigen::MatrixXd& initialGenerators, const CVTParameters& parameters)
{
  const Eigen::Index n = data.rows();
  const int clusters = static_cast<int>(initialGenerators.rows());
  CVTResult result;
  result.Generators = initialGenerators;
  result.Labels.assign(n, 0);
  const double spread = (data.rowwise() - data.colwise().mean()).squaredNorm() / std::max<Eigen::Index>(n, 1);
  const double floor = 1e-12 * std::max(spread, 1e-300);
  Eigen::MatrixXd distance2(n, clusters);
  Eigen::MatrixXd outside = Eigen::MatrixXd::Zero(n, clusters);
  auto computeDistances = [&](bool withBoundary) {
    for (int k = 0; k < clusters; ++k)
    {
      distance2.col(k) = (data.rowwise() - result.Generators.row(k)).rowwise().squaredNorm();
    }
    if (withBoundary && parameters.Eta != 0.0)
    {
      distance2 += parameters.Eta * outside;
    }
    distance2 = distance2.cwiseMax(floor);
  };
  auto assign = [&]() {
    for (Eigen::Index i = 0; i < n; ++i)
    {
      Eigen::Index best;
      distance2.row(i).minCoeff(&best);
      result.Labels[i] = static_cast<int>(best);
    }
  };
  auto countOutside = [&]() {
    std::vector<int> count(clusters);
    for (Eigen::Index i = 0; i < n; ++i)
    {
      std::fill(count.begin(), count.end(), 0);
      const int* begin = neighborhoods.RowBegin(static_cast<int>(i));
      const int size = neighborhoods.RowSize(static_cast<int>(i));
      for (int j = 0; j < size; ++j)
      {
        ++count[result.Labels[begin[j]]];
      }
      for (int k = 0; k < clusters; ++k)
      {
        outside(i, k) = 1.0 - static_cast<double>(count[k]) / size;
      }
    }
  };
  computeDistances(false);
  assign();
  double previous = std::numeric_limits<double>::infinity();
  for (int iteration = 1; iteration <= parameters.MaxIterations; ++iteration)
  {
    countOutside();
    computeDistances(true);
    assign();
    const Eigen::VectorXd inverseSum = distance2.cwiseInverse().rowwise().sum();
    const double energy = (clusters / inverseSum.array()).sum();
    result.Energy.push_back(energy);
    result.Iterations = iteration;
    const Eigen::MatrixXd membership =
      (distance2.array().colwise() * inverseSum.array()).square().inverse().matrix();
    for (int k = 0; k < clusters; ++k)
    {
      const double weight = membership.col(k).sum();
      if (weight > 0.0)
      {
        result.Generators.row(k) = membership.col(k).transpose() * data / weight;
      }
      if (parameters.UnitGenerators)
      {
        const double norm = result.Generators.row(k).norm();
        if (norm > 0.0)
        {
          result.Generators.row(k) /= norm;
        }
      }
    }
    const double change = std::isfinite(previous) ? std::fabs(previous - energy) / previous : 1.0;
    if (change < parameters.Tolerance)
    {
      result.Converged = true;
      break;
    }
    previous = energy;
  }
  return result;
}

bool SameBits(const CVTResult& a, const CVTResult& b)
{
  auto same = [](const double* x, const double* y, size_t n) { return n == 0 || std::memcmp(x, y, n * sizeof(double)) == 0; };
  return a.Labels == b.Labels && a.Iterations == b.Iterations && a.Converged == b.Converged &&
    a.Energy.size() == b.Energy.size() && same(a.Energy.data(), b.Energy.data(), a.Energy.size()) &&
    a.Generators.rows() == b.Generators.rows() && a.Generators.cols() == b.Generators.cols() &&
    same(a.Generators.data(), b.Generators.data(), static_cast<size_t>(a.Generators.size()));
}

// The same labels, generators and energies, bit for bit, as the plain iteration: on noisy unit normals of a sphere
// with 2-ring triangle neighbourhoods and six unit generators (the polycube labeling), and on a 4-dimensional
// embedding of a torus's vertices with five generators (the SLO segmentation's use), an odd number of rows each.
void TestAgainstPlainIterations()
{
  const TriangleMesh sphere = testmeshes::Icosphere(3);
  const MeshTopology sphereTopology(sphere);
  const CompressedRows triangleRings = sphereTopology.TriangleRings(2);
  Gaussian g(5);
  Eigen::MatrixXd normals(sphere.NumberOfTriangles() - 1, 3);
  for (Eigen::Index t = 0; t < normals.rows(); ++t)
  {
    const Triangle& tri = sphere.Triangles[t];
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int v : tri)
    {
      centre += Eigen::Vector3d(sphere.Points[v].data());
    }
    const Eigen::Vector3d noisy = centre.normalized() + 0.2 * Eigen::Vector3d(g(), g(), g());
    normals.row(t) = noisy.normalized().transpose();
  }
  // The last triangle is left out (an odd count), so its rows are dropped from the neighbourhoods too.
  CompressedRows rings;
  for (int t = 0; t < normals.rows(); ++t)
  {
    for (const int* u = triangleRings.RowBegin(t); u != triangleRings.RowEnd(t); ++u)
    {
      if (*u < normals.rows())
      {
        rings.Indices.push_back(*u);
      }
    }
    rings.Offsets.push_back(static_cast<int>(rings.Indices.size()));
  }
  Eigen::MatrixXd axes(6, 3);
  axes << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  CVTParameters labeling;
  labeling.Eta = 0.4;
  labeling.UnitGenerators = true;
  const CVTResult a = BoundaryEnhancedCVT(normals, rings, axes, labeling);
  const CVTResult b = PlainCVT(normals, rings, axes, labeling);
  std::cout << "sphere normals: " << a.Iterations << " iterations, " << a.Energy.size() << " energies\n";
  CHECK(a.Iterations > 3);
  CHECK(SameBits(a, b));

  const int n = 31, m = 21; // 651 vertices
  const TriangleMesh torus = testmeshes::RegularTorus(n, m);
  const CompressedRows vertexRings = MeshTopology(torus).VertexRings(2);
  Eigen::MatrixXd embedding(n * m, 4);
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const double u = 2.0 * std::acos(-1.0) * i / n, v = 2.0 * std::acos(-1.0) * j / m;
      embedding.row(i * m + j) << std::cos(u) + 0.1 * g(), std::sin(u) + 0.1 * g(), 0.3 * std::cos(v), 0.3 * std::sin(v);
    }
  }
  Eigen::MatrixXd seeds(5, 4);
  for (int k = 0; k < 5; ++k)
  {
    seeds.row(k) = embedding.row(k * 130);
  }
  CVTParameters segmentation;
  segmentation.Eta = 0.5;
  const CVTResult c = BoundaryEnhancedCVT(embedding, vertexRings, seeds, segmentation);
  const CVTResult d = PlainCVT(embedding, vertexRings, seeds, segmentation);
  std::cout << "torus embedding: " << c.Iterations << " iterations\n";
  CHECK(c.Iterations > 3);
  CHECK(SameBits(c, d));
}
} // namespace

int main()
{
  TestRecoversBlobs();
  TestFarthestPointSeeding();
  TestUnitGenerators();
  TestBoundaryTermRemovesSpeckles();
  TestPAMFindsTheOptimum();
  TestConnectivity();
  TestAgainstPlainIterations();
  return testharness::Finish("TestBoundaryEnhancedCVT");
}
