// TriangleLocator against a brute-force search (points near, inside and far outside a sphere, and on a cone's
// long thin triangles); FindBoundaryPulls on one unit hex: a sample 0.3 above the top face's centre pulls the top
// face's four vertices by (0, 0, 0.3) and nothing else, one within the tolerance pulls nothing, one beyond a corner
// pulls that corner alone; SurfaceSamples and EdgeSamples: a long edge is cut into pieces no longer than the spacing;
// FeatureCreases: a box's 12 edges are creases between planar faces, an icosphere's (its edges turn by 41.8° at level
// 0) are creases but no feature, and a box's creases shorter than asked are dropped.
#include "TestHarness.h"
#include "TestMeshes.h"

#include "Hex/BoundaryFitting.h"
#include "Mesh/Curvature.h"
#include "Mesh/TriangleLocator.h"

#include <limits>
#include <random>

using namespace polycubehex;
using testmeshes::Cone;
using testmeshes::Icosphere;

namespace
{
double BruteForceDistance(const TriangleMesh& mesh, const Vec3& p)
{
  double best = std::numeric_limits<double>::infinity();
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const Vec3 w = ClosestPointOnTriangle(mesh, t, p);
    Vec3 q{ 0.0, 0.0, 0.0 };
    for (int k = 0; k < 3; ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        q[c] += w[k] * mesh.Points[mesh.Triangles[t][k]][c];
      }
    }
    best = std::min(best, Distance(p, q));
  }
  return best;
}

void TestLocator(const TriangleMesh& mesh, double scale, const char* name)
{
  const TriangleLocator locator(mesh);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-scale, scale);
  int wrong = 0;
  for (int i = 0; i < 300; ++i)
  {
    const Vec3 p{ uniform(random), uniform(random), uniform(random) };
    const TriangleLocator::Closest closest = locator.FindClosest(p);
    const double expected = BruteForceDistance(mesh, p);
    wrong += std::fabs(closest.Distance - expected) > 1e-12 * std::max(1.0, expected);
    wrong += std::fabs(Distance(p, closest.Point) - closest.Distance) > 1e-12;
  }
  std::cout << name << ": " << wrong << " of 300 closest points differ from the brute force\n";
  CHECK_EQUAL(wrong, 0);
}

HexMesh UnitHex()
{
  HexMesh mesh;
  mesh.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 },
    { 0, 1, 1 } };
  mesh.Hexes = { { 0, 1, 2, 3, 4, 5, 6, 7 } };
  return mesh;
}

void TestPulls()
{
  const HexMesh hex = UnitHex();
  const std::vector<Quad> quads = BoundaryQuads(hex);
  CHECK_EQUAL(quads.size(), std::size_t(6));
  CHECK_NEAR(MeanQuadEdgeLength(hex, quads), 1.0, 1e-15);

  const BoundaryPulls above = FindBoundaryPulls(hex, quads, { { 0.5, 0.5, 1.3 } }, { 0.1 });
  CHECK_EQUAL(above.Misses, 1);
  CHECK_NEAR(above.Largest, 0.3, 1e-12);
  for (int v = 0; v < 8; ++v)
  {
    // The centre lies on the top quad's diagonal 4-6: the two triangles' corners 4 and 6 share the weight.
    const bool top = v >= 4;
    CHECK_EQUAL(above.Weight[v] > 0.0, top && (v == 4 || v == 6));
    if (above.Weight[v] > 0.0)
    {
      CHECK_NEAR(above.Pull[v][0], 0.0, 1e-12);
      CHECK_NEAR(above.Pull[v][1], 0.0, 1e-12);
      CHECK_NEAR(above.Pull[v][2], 0.3, 1e-12);
    }
  }

  const BoundaryPulls within = FindBoundaryPulls(hex, quads, { { 0.5, 0.5, 1.05 } }, { 0.1 });
  CHECK_EQUAL(within.Misses, 0);
  CHECK_NEAR(within.Largest, 0.05, 1e-12);
  for (double w : within.Weight)
  {
    CHECK_EQUAL(w, 0.0);
  }

  const BoundaryPulls corner = FindBoundaryPulls(hex, quads, { { 1.2, 1.2, 1.2 } }, { 0.1 });
  CHECK_EQUAL(corner.Misses, 1);
  CHECK_NEAR(corner.Largest, std::sqrt(3.0) * 0.2, 1e-12);
  for (int v = 0; v < 8; ++v)
  {
    CHECK_EQUAL(corner.Weight[v] > 0.0, v == 6);
  }
  CHECK_NEAR(corner.Pull[6][0], 0.2, 1e-12);
}

void TestSamples()
{
  TriangleMesh triangle;
  triangle.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 0.25, 0 } };
  triangle.Triangles = { { 0, 1, 2 } };
  const MeshTopology topology(triangle);
  const std::vector<Vec3> samples = SurfaceSamples(triangle, topology, 0.3);
  // Edge 0-1 (length 1) in 4 pieces, 1-2 (1.03) in 4, 0-2 (0.25) whole: 3 + 3 + 3 + 0 points.
  CHECK_EQUAL(samples.size(), std::size_t(9));
  for (std::size_t i = 3; i < samples.size(); ++i)
  {
    CHECK_NEAR(samples[i][2], 0.0, 0.0);
  }
}
void TestFeatureCreases()
{
  std::vector<int> labels;
  const TriangleMesh box = testmeshes::GridBox(4, 1.0, 2.0, 3.0, labels);
  const MeshTopology boxTopology(box);
  const std::vector<int> boxCreases = CreaseEdges(box, boxTopology, 30.0);
  // 4 cells along each of the 12 edges.
  CHECK_EQUAL(boxCreases.size(), std::size_t(48));
  CHECK_EQUAL(FeatureCreases(box, boxTopology, 30.0, 0.5).size(), std::size_t(48));
  // The 12 edges are one connected set of crease edges, 24 long: all of it or nothing.
  CHECK_EQUAL(FeatureCreases(box, boxTopology, 30.0, 24.0).size(), std::size_t(48));
  CHECK_EQUAL(FeatureCreases(box, boxTopology, 30.0, 24.5).size(), std::size_t(0));
  const std::vector<Vec3> samples = EdgeSamples(box, boxTopology, boxCreases, 0.2);
  // Edges of 0.25, 0.5 and 0.75 in 2, 3 and 4 pieces: 16 of each, ends included.
  CHECK_EQUAL(samples.size(), std::size_t(16 * (3 + 4 + 5)));

  const TriangleMesh sphere = Icosphere(0);
  const MeshTopology sphereTopology(sphere);
  const std::vector<int> sphereCreases = CreaseEdges(sphere, sphereTopology, 30.0);
  CHECK_EQUAL(sphereCreases.size(), std::size_t(30));
  CHECK_EQUAL(FeatureCreases(sphere, sphereTopology, 30.0, 0.0).size(), std::size_t(0));
}
} // namespace

int main()
{
  TestLocator(Icosphere(3), 1.5, "icosphere");
  TestLocator(Icosphere(3), 40.0, "icosphere, queries far outside");
  TestLocator(Cone(24, 3, 1.0, 6.0), 4.0, "cone of long triangles");
  TestPulls();
  TestSamples();
  TestFeatureCreases();
  return testharness::Finish("TestBoundaryFitting");
}
