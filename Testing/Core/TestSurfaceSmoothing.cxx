// SurfaceSmoothing: Taubin's λ|μ filter. It is linear and acts on each coordinate alone, through the umbrella
// operator K = I − W (W: the mean over a vertex's neighbours), so an eigenvector e of K with eigenvalue k comes
// out of N iterations as f(k)^N e, f(k) = (1 − λk)(1 − μk), λ = 0.5, μ = −0.53: checked for every mode of an
// icosphere with 162 vertices, to 1e-9 (the modes from the symmetric D^½ K D^-½). So the gain is at least 1 below
// the pass band's end k = 1/λ + 1/μ ≈ 0.113 and below 1 above it, and the highest modes (k near 1.5, the noise at
// the scale of the edges) fall by more than half an iteration. On a unit icosphere (5120 triangles) with radial noise
// of RMS 0.5 mean edge lengths the RMS deviation falls with the iterations (10, then 30) while the mean radius
// stays within 1% of 1. No iteration gives the points back bit for bit; numbering the vertices backwards gives the
// same points up to rounding (the vertices move all at once).
//
// The polycube fallback (Polycube.h, "Noise"): on that sphere with noise of RMS 1.5 edge lengths the construction
// without smoothing gives no valid polycube, and no pass, pose or reach does; ConstructPolycubeWithFallback gives
// a valid one from a smoothed copy — a box, 6 charts and 8 corners, at 10 iterations — on the input's triangles.
#include "Polycube/Polycube.h"
#include "Mesh/SurfaceSmoothing.h"
#include "TestHarness.h"
#include "TestMeshes.h"

#include <cmath>
#include <cstdint>
#include <Eigen/Eigenvalues>

using namespace polycubehex;
using testmeshes::Icosphere;

namespace
{
double MeanEdgeLength(const TriangleMesh& mesh)
{
  double sum = 0.0;
  for (const Triangle& t : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Vec3& a = mesh.Points[t[k]];
      const Vec3& b = mesh.Points[t[(k + 1) % 3]];
      sum += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    }
  }
  return sum / (3.0 * mesh.NumberOfTriangles());
}

double Radius(const Vec3& p)
{
  return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
}

// The unit icosphere with each vertex moved along its radius by uniform noise of RMS `rms` mean edge lengths
// (a fixed-seed 64-bit linear congruential generator: the same noise on every platform).
TriangleMesh NoisySphere(double rms)
{
  TriangleMesh mesh = Icosphere(4);
  const double amplitude = std::sqrt(3.0) * rms * MeanEdgeLength(mesh);
  std::uint64_t state = 12345;
  for (Vec3& p : mesh.Points)
  {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(state >> 11) / 9007199254740992.0; // [0, 1)
    const double scale = 1.0 + amplitude * (2.0 * u - 1.0) / Radius(p);
    for (double& c : p)
    {
      c *= scale;
    }
  }
  return mesh;
}

double RMSDeviation(const std::vector<Vec3>& points)
{
  double sum = 0.0;
  for (const Vec3& p : points)
  {
    sum += (Radius(p) - 1.0) * (Radius(p) - 1.0);
  }
  return std::sqrt(sum / points.size());
}

double MeanRadius(const std::vector<Vec3>& points)
{
  double sum = 0.0;
  for (const Vec3& p : points)
  {
    sum += Radius(p);
  }
  return sum / points.size();
}
} // namespace

int main()
{
  // The transfer function, mode by mode.
  {
    const TriangleMesh small = Icosphere(2);
    const MeshTopology topology(small);
    const int np = small.NumberOfPoints();
    const CompressedRows& neighbours = topology.GetVertexNeighbors();
    Eigen::MatrixXd symmetric = Eigen::MatrixXd::Identity(np, np); // D^½ K D^-½
    for (int v = 0; v < np; ++v)
    {
      for (const int* w = neighbours.RowBegin(v); w != neighbours.RowEnd(v); ++w)
      {
        symmetric(v, *w) -= 1.0 / std::sqrt(double(neighbours.RowSize(v)) * neighbours.RowSize(*w));
      }
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> modes(symmetric);
    CHECK(modes.info() == Eigen::Success);
    constexpr int Iterations = 3;
    double worst = 0.0, highest = 0.0;
    for (int i = 0; i < np; ++i)
    {
      const double k = modes.eigenvalues()[i];
      const double gain = std::pow((1.0 - 0.5 * k) * (1.0 + 0.53 * k), Iterations);
      TriangleMesh mode = small;
      for (int v = 0; v < np; ++v)
      {
        // e = D^-½ u, an eigenvector of K
        mode.Points[v] = { modes.eigenvectors()(v, i) / std::sqrt(double(neighbours.RowSize(v))), 0.0, 0.0 };
      }
      const std::vector<Vec3> out = TaubinSmoothedPoints(mode, topology, Iterations);
      for (int v = 0; v < np; ++v)
      {
        worst = std::max(worst, std::abs(out[v][0] - gain * mode.Points[v][0]));
      }
      if (k > highest)
      {
        highest = k;
      }
      CHECK(k < 1.0 / 0.5 - 1.0 / 0.53 ? gain >= 1.0 - 1e-12 : gain < 1.0); // k = 0 (the constant) to rounding
    }
    CHECK(worst < 1e-9);
    CHECK(highest > 1.4);
    CHECK(std::abs((1.0 - 0.5 * highest) * (1.0 + 0.53 * highest)) < 0.5);
  }

  const TriangleMesh noisy = NoisySphere(0.5);
  const MeshTopology topology(noisy);
  const double noise = RMSDeviation(noisy.Points);
  CHECK_NEAR(noise, 0.5 * MeanEdgeLength(Icosphere(4)), 0.05 * noise);
  const std::vector<Vec3> ten = TaubinSmoothedPoints(noisy, topology, 10);
  const std::vector<Vec3> thirty = TaubinSmoothedPoints(noisy, topology, 30);
  CHECK(RMSDeviation(ten) < 0.5 * noise);
  CHECK(RMSDeviation(thirty) < RMSDeviation(ten));
  CHECK_NEAR(MeanRadius(ten), 1.0, 0.01);
  CHECK_NEAR(MeanRadius(thirty), 1.0, 0.01);
  CHECK(TaubinSmoothedPoints(noisy, topology, 0) == noisy.Points);

  // The same surface with its vertices numbered backwards.
  TriangleMesh reversed = noisy;
  const int np = noisy.NumberOfPoints();
  for (int v = 0; v < np; ++v)
  {
    reversed.Points[np - 1 - v] = noisy.Points[v];
  }
  for (Triangle& t : reversed.Triangles)
  {
    for (int& v : t)
    {
      v = np - 1 - v;
    }
  }
  const std::vector<Vec3> tenReversed = TaubinSmoothedPoints(reversed, MeshTopology(reversed), 10);
  double apart = 0.0;
  for (int v = 0; v < np; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      apart = std::max(apart, std::abs(tenReversed[np - 1 - v][c] - ten[v][c]));
    }
  }
  CHECK(apart < 1e-12);

  const TriangleMesh sphere = NoisySphere(1.5);
  const PolycubeResult raw = ConstructPolycube(sphere, {}, {}, PolycubeParameters());
  CHECK(!raw.Valid);
  bool usedLabelSpace = true;
  const PolycubeResult fallback = ConstructPolycubeWithFallback(sphere, {}, {}, PolycubeParameters(), usedLabelSpace);
  CHECK(fallback.Valid);
  CHECK(!usedLabelSpace);
  CHECK_EQUAL(fallback.SmoothingIterations, 10);
  CHECK_EQUAL(fallback.NumberOfCharts, 6);
  CHECK_EQUAL(fallback.NumberOfCorners, 8);
  CHECK_EQUAL(static_cast<int>(fallback.Coordinates.size()), sphere.NumberOfPoints());
  CHECK_EQUAL(fallback.FlippedTriangles, 0);
  // Started at 10 iterations it is the same polycube, with no attempt on the raw surface.
  PolycubeParameters smoothing;
  smoothing.SmoothingIterations = 10;
  const PolycubeResult started = ConstructPolycubeWithFallback(sphere, {}, {}, smoothing, usedLabelSpace);
  CHECK(started.Labels == fallback.Labels);
  CHECK(started.Coordinates == fallback.Coordinates);
  return testharness::Finish("TestSurfaceSmoothing");
}
