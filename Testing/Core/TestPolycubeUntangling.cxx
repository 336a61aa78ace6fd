// PolycubeUntangling: a vertex dragged out of its star's kernel comes back inside it along its free axes only,
// inside a chart (two free axes) and on a polycube edge (one), and a corner (no free axis) never moves. The
// patch layouts unfold two folds far apart as two patches, in the chart's plane, the same with or without a
// cache, and a second call reuses the cached layouts. ParallelFor runs every task once and passes exceptions on;
// ParallelChains runs each chain's steps in order. The stars' Chebyshev centres come out the same, bit for bit, from
// the vectorized enumeration and from the vertex-by-vertex one, ties included.
#include "Common/Parallel.h"
#include "Polycube/PatchUntangling.h"
#include "Polycube/PolycubeUntangling.h"
#include "TestHarness.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>

using namespace polycubehex;

namespace
{
// A strip of n × n quads (two triangles each) bent over the edge x = 2, z = 1: columns s ≤ 2 lie on the +Z face
// z = 1, columns s ≥ 2 on the +X face x = 2, both oriented along their label.
void BentStrip(int n, TriangleMesh& mesh, std::vector<int>& labels)
{
  auto id = [n](int s, int y) { return s * (n + 1) + y; };
  for (int s = 0; s <= n; ++s)
  {
    for (int y = 0; y <= n; ++y)
    {
      mesh.Points.push_back(s <= 2 ? Vec3{ double(s), double(y), 1.0 } : Vec3{ 2.0, double(y), 1.0 - (s - 2) });
    }
  }
  for (int s = 0; s < n; ++s)
  {
    for (int y = 0; y < n; ++y)
    {
      const int label = s < 2 ? 4 : 0;
      mesh.Triangles.push_back({ id(s, y), id(s + 1, y), id(s + 1, y + 1) });
      mesh.Triangles.push_back({ id(s, y), id(s + 1, y + 1), id(s, y + 1) });
      labels.push_back(label);
      labels.push_back(label);
    }
  }
}

int Flipped(const TriangleMesh& mesh, const std::vector<int>& labels, const std::vector<Vec3>& x)
{
  int n = 0;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    n += SignedPolycubeArea(mesh, labels, x, t) <= 0.0 ? 1 : 0;
  }
  return n;
}
} // namespace

// An n × n grid of unit quads on the +Z face z = 0.
void FlatChart(int n, TriangleMesh& mesh, std::vector<int>& labels)
{
  auto id = [n](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n; ++j)
    {
      mesh.Points.push_back({ double(i), double(j), 0.0 });
    }
  }
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      mesh.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      mesh.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
      labels.push_back(4);
      labels.push_back(4);
    }
  }
}

void TestPatches()
{
  const int n = 30;
  TriangleMesh mesh;
  std::vector<int> labels;
  FlatChart(n, mesh, labels);
  const MeshTopology topology(mesh);
  // Two folds 17 vertex rings apart, each a vertex dragged over two of its neighbours.
  std::vector<Vec3> folded = mesh.Points;
  folded[6 * (n + 1) + 6] = { 8.4, 7.3, 0.0 };
  folded[23 * (n + 1) + 23] = { 21.2, 21.6, 0.0 };
  const int before = Flipped(mesh, labels, folded);
  CHECK(before > 0);

  std::vector<Vec3> plain = folded;
  CHECK_EQUAL(UntanglePatches(mesh, topology, labels, 0.0, plain), 0);
  CHECK_EQUAL(Flipped(mesh, labels, plain), 0);
  bool inPlane = true;
  for (const Vec3& p : plain)
  {
    inPlane = inPlane && p[2] == 0.0;
  }
  CHECK(inPlane);
  // The outline of each patch stays: the grid's border is far from both folds.
  CHECK(plain[0] == folded[0] && plain[n] == folded[n] && plain[n * (n + 1) + n] == folded[n * (n + 1) + n]);

  PatchLayoutCache cache;
  std::vector<Vec3> cached = folded;
  CHECK_EQUAL(UntanglePatches(mesh, topology, labels, 0.0, cached, &cache), 0);
  CHECK_EQUAL(static_cast<int>(cache.Layouts.size()), 2); // one patch per fold
  CHECK(cached == plain);
  std::vector<Vec3> again = folded;
  CHECK_EQUAL(UntanglePatches(mesh, topology, labels, 0.0, again, &cache), 0);
  CHECK_EQUAL(static_cast<int>(cache.Layouts.size()), 2); // nothing laid out anew
  CHECK(again == plain);
}

void TestParallelFor()
{
  std::vector<int> runs(1000, 0);
  polycubehex::ParallelFor(1000, [&](int i) { ++runs[i]; });
  CHECK(std::all_of(runs.begin(), runs.end(), [](int r) { return r == 1; }));
  bool thrown = false;
  try
  {
    polycubehex::ParallelFor(100, [](int i) {
      if (i == 37)
      {
        throw std::runtime_error("task 37");
      }
    });
  }
  catch (const std::runtime_error& e)
  {
    thrown = std::string(e.what()) == "task 37";
  }
  CHECK(thrown);
}

// Every step of every chain runs once, after the chain's step before it; an exception passes on without leaving a
// thread waiting for the step that threw.
void TestParallelChains()
{
  constexpr int chains = 7, steps = 5;
  std::vector<std::vector<int>> done(chains);
  polycubehex::ParallelChains(chains, steps, [&](int step, int chain) { done[chain].push_back(step); });
  bool inOrder = true;
  for (const std::vector<int>& chain : done)
  {
    inOrder = inOrder && chain == std::vector<int>{ 0, 1, 2, 3, 4 };
  }
  CHECK(inOrder);
  bool thrown = false;
  try
  {
    polycubehex::ParallelChains(chains, steps, [](int step, int chain) {
      if (step == 1 && chain == 3)
      {
        throw std::runtime_error("step 1 of chain 3");
      }
    });
  }
  catch (const std::runtime_error& e)
  {
    thrown = std::string(e.what()) == "step 1 of chain 3";
  }
  CHECK(thrown);
}


// Star programs like the untangling's (unit in-plane normals, r's coefficient -1, the neighbours' box), some with
// repeated and parallel constraints so that vertices tie, solved by both enumerations: the vectorized one checks
// the vertices of up to 16 constraints all at once and scans those of 17 to 32.
void TestChebyshevCentres()
{
  std::mt19937 random(17);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  int solved = 0, same = 0;
  for (int program = 0; program < 20000; ++program)
  {
    const int triangles = 3 + program % 26; // with the box: 7 to 32 constraints
    std::vector<detail::StarConstraint> constraints;
    for (int t = 0; t < triangles; ++t)
    {
      detail::StarConstraint c;
      if (t > 0 && program % 5 == 0 && t % 3 == 0)
      {
        c = constraints[t - 1]; // a repeated edge
        c.Bound = program % 10 == 0 ? c.Bound : c.Bound + 0.1; // or a parallel one
      }
      else
      {
        const double angle = 3.14159265358979 * uniform(random);
        c.Coefficients[0] = std::cos(angle);
        c.Coefficients[1] = std::sin(angle);
        c.Height = -1.0;
        c.Bound = 0.3 * uniform(random) - 0.4;
      }
      constraints.push_back(c);
    }
    for (int j = 0; j < 2; ++j)
    {
      detail::StarConstraint low, high;
      low.Coefficients[j] = 1.0;
      low.Bound = -1.0;
      high.Coefficients[j] = -1.0;
      high.Bound = -1.0;
      constraints.push_back(low);
      constraints.push_back(high);
    }
    std::vector<double> scratch;
    double fast[2] = { 0.0, 0.0 }, plain[2] = { 0.0, 0.0 };
    const double a = detail::ChebyshevCentre(constraints, 2, 1e-12, fast, scratch, true);
    const double b = detail::ChebyshevCentre(constraints, 2, 1e-12, plain, scratch, false);
    solved += std::isfinite(a) ? 1 : 0;
    same += std::memcmp(&a, &b, sizeof a) == 0 && std::memcmp(fast, plain, sizeof fast) == 0 ? 1 : 0;
  }
  CHECK(solved > 15000);
  CHECK_EQUAL(same, 20000);
}

int main()
{
  TestChebyshevCentres();
  TestPatches();
  TestParallelFor();
  TestParallelChains();
  TriangleMesh mesh;
  std::vector<int> labels;
  BentStrip(4, mesh, labels);
  const MeshTopology topology(mesh);
  CHECK_EQUAL(Flipped(mesh, labels, mesh.Points), 0);

  // Inside the +Z face: vertex (s = 1, y = 2) dragged across its neighbours.
  {
    std::vector<Vec3> x = mesh.Points;
    const int v = 1 * 5 + 2;
    x[v] = { 2.4, 1.6, 1.0 };
    CHECK(Flipped(mesh, labels, x) > 0);
    CHECK_EQUAL(UntanglePolycube(mesh, topology, labels, 0.0, 10, x), 0);
    CHECK_EQUAL(Flipped(mesh, labels, x), 0);
    CHECK_EQUAL(x[v][2], 1.0); // the plane coordinate is fixed
  }
  // On the polycube edge x = 2, z = 1: vertex (s = 2, y = 2) dragged past its neighbour along y.
  {
    std::vector<Vec3> x = mesh.Points;
    const int v = 2 * 5 + 2;
    x[v][1] = 2.9;
    x[2 * 5 + 3][1] = 2.8;
    const int before = Flipped(mesh, labels, x);
    CHECK(before > 0);
    CHECK_EQUAL(UntanglePolycube(mesh, topology, labels, 0.0, 10, x), 0);
    CHECK_EQUAL(x[v][0], 2.0);
    CHECK_EQUAL(x[v][2], 1.0);
    CHECK(x[2 * 5 + 1][1] < x[v][1] && x[v][1] < x[2 * 5 + 3][1]); // back in order along the edge
  }
  // A vertex fixed on all three axes (labels of all three axes around it) is never moved.
  {
    std::vector<int> corner = labels;
    std::vector<Vec3> x = mesh.Points;
    const int v = 2 * 5 + 2;
    for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
    {
      for (int w : mesh.Triangles[t])
      {
        if (w == v && corner[t] == 4 && mesh.Triangles[t][0] == 1 * 5 + 1)
        {
          corner[t] = 2; // a +Y triangle at the vertex: every axis is now fixed there
        }
      }
    }
    x[v][1] = 2.9;
    const Vec3 before = x[v];
    UntanglePolycube(mesh, topology, corner, 0.0, 10, x);
    CHECK(x[v] == before);
  }
  return testharness::Finish("TestPolycubeUntangling");
}
