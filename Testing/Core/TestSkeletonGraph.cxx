// Skeleton graph utilities and local frames on graphs whose answers are known in closed form.
#include "Skeleton/SkeletonFrames.h"
#include "Skeleton/SkeletonGraph.h"
#include "TestHarness.h"

#include <cmath>

using namespace polycubehex;

namespace
{
const double Pi = std::acos(-1.0);

double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void CheckOrthonormal(const SkeletonFrames& f)
{
  for (size_t i = 0; i < f.Tangent.size(); ++i)
  {
    CHECK_NEAR(Dot(f.Tangent[i], f.Tangent[i]), 1.0, 1e-12);
    CHECK_NEAR(Dot(f.U[i], f.U[i]), 1.0, 1e-12);
    CHECK_NEAR(Dot(f.V[i], f.V[i]), 1.0, 1e-12);
    CHECK_NEAR(Dot(f.Tangent[i], f.U[i]), 0.0, 1e-12);
    CHECK_NEAR(Dot(f.Tangent[i], f.V[i]), 0.0, 1e-12);
    CHECK_NEAR(Dot(f.U[i], f.V[i]), 0.0, 1e-12);
    // Right-handed: V = T x U.
    const Vec3& t = f.Tangent[i];
    const Vec3& u = f.U[i];
    const Vec3 txu{ t[1] * u[2] - t[2] * u[1], t[2] * u[0] - t[0] * u[2], t[0] * u[1] - t[1] * u[0] };
    CHECK_NEAR(Dot(txu, f.V[i]), 1.0, 1e-12);
  }
}

SkeletonGraph Path(const std::vector<Vec3>& points)
{
  SkeletonGraph g;
  g.Points = points;
  for (int i = 0; i + 1 < g.NumberOfPoints(); ++i)
  {
    g.Edges.push_back({ i, i + 1 });
  }
  return g;
}

void TestStraightLine()
{
  std::vector<Vec3> points;
  for (int i = 0; i < 10; ++i)
  {
    points.push_back({ 0.0, 0.0, 0.5 * i });
  }
  const SkeletonGraph g = Path(points);
  CHECK_EQUAL(SkeletonCycleCount(g), 0);
  const SkeletonFrames f = ComputeSkeletonFrames(g);
  CheckOrthonormal(f);
  for (int i = 0; i < 10; ++i)
  {
    CHECK_NEAR(f.Tangent[i][2], 1.0, 1e-12); // root is point 0: tangent points along the walk
    CHECK_NEAR(Dot(f.U[i], f.U[0]), 1.0, 1e-12); // no twist on a straight line
  }
}

void TestPlanarCircle()
{
  // Parallel transport around a planar closed curve has no holonomy. The root's U is the global axis least
  // aligned with its tangent (z, the plane's normal here); transported, it must stay z all the way round,
  // including the step that closes the cycle.
  const int n = 60;
  SkeletonGraph g;
  for (int i = 0; i < n; ++i)
  {
    g.Points.push_back({ std::cos(2 * Pi * i / n), std::sin(2 * Pi * i / n), 0.0 });
    g.Edges.push_back({ i, (i + 1) % n });
  }
  CHECK_EQUAL(SkeletonCycleCount(g), 1);
  const SkeletonFrames f = ComputeSkeletonFrames(g);
  CheckOrthonormal(f);
  double maxStep = 0.0;
  for (int i = 0; i < n; ++i)
  {
    const int j = (i + 1) % n;
    maxStep = std::max(maxStep, std::acos(std::min(1.0, Dot(f.U[i], f.U[j]))));
    CHECK_NEAR(std::fabs(f.U[i][2]), 1.0, 1e-12);
    // The tangent of a circle is perpendicular to the radius.
    CHECK_NEAR(Dot(f.Tangent[i], g.Points[i]), 0.0, 1e-9);
  }
  if (!(maxStep < 1e-6))
  {
    std::cout << "largest step of U around the circle: " << maxStep << "\n";
  }
  CHECK(maxStep < 1e-6);
}

void TestHelixTwistsLittle()
{
  std::vector<Vec3> points;
  for (int i = 0; i < 200; ++i)
  {
    const double s = 0.05 * i;
    points.push_back({ std::cos(s), std::sin(s), 0.3 * s });
  }
  const SkeletonFrames f = ComputeSkeletonFrames(Path(points));
  CheckOrthonormal(f);
  // Consecutive frames turn by about the tangent's turning angle (0.05 * cos(atan(0.3)) rad), never more
  // than twice that: parallel transport adds no spin about the tangent.
  const double turn = 0.05 / std::sqrt(1.0 + 0.09);
  for (size_t i = 3; i + 3 < points.size(); ++i)
  {
    const double angleU = std::acos(std::min(1.0, Dot(f.U[i], f.U[i + 1])));
    CHECK(angleU < 2.0 * turn);
  }
}

void TestJunction()
{
  // A Y: arms from point 0 along +x, +y and +z, 5 points each.
  SkeletonGraph g;
  g.Points.push_back({ 0, 0, 0 });
  for (int arm = 0; arm < 3; ++arm)
  {
    int previous = 0;
    for (int k = 1; k <= 5; ++k)
    {
      Vec3 p{ 0, 0, 0 };
      p[arm] = k;
      g.Points.push_back(p);
      g.Edges.push_back({ previous, g.NumberOfPoints() - 1 });
      previous = g.NumberOfPoints() - 1;
    }
  }
  const std::vector<int> degree = SkeletonDegrees(g);
  CHECK_EQUAL(degree[0], 3);
  CHECK_EQUAL(SkeletonCycleCount(g), 0);
  const SkeletonFrames f = ComputeSkeletonFrames(g, 1);
  CheckOrthonormal(f);
  // Root: the first end point (point 5, tip of the x arm); its arm walks towards the junction along -x.
  CHECK_NEAR(f.Tangent[3][0], -1.0, 1e-12);
  // The y and z arms start from the junction's frame and walk away from it.
  CHECK_NEAR(f.Tangent[8][1], 1.0, 1e-12);
  CHECK_NEAR(f.Tangent[13][2], 1.0, 1e-12);
}

void TestPruneAndRefine()
{
  // A path of 11 points along x with radius 1, and a twig of length 0.5 at point 5 (shorter than 1.5 r).
  std::vector<Vec3> points;
  for (int i = 0; i <= 10; ++i)
  {
    points.push_back({ double(i), 0, 0 });
  }
  SkeletonGraph g = Path(points);
  g.Points.push_back({ 5, 0.5, 0 });
  g.Edges.push_back({ 5, 11 });
  // Surface vertices: one above each point at distance 1; the twig's vertex above the twig.
  std::vector<Vec3> surface;
  for (int i = 0; i <= 10; ++i)
  {
    surface.push_back({ double(i), 0, 1 });
    g.SurfaceToSkeleton.push_back(i == 3 ? 9 : i); // vertex 3 drifted to point 9
  }
  surface.push_back({ 5, 1.5, 0 });
  g.SurfaceToSkeleton.push_back(11);
  const std::vector<double> radius(g.NumberOfPoints(), 1.0);
  CHECK_EQUAL(PruneShortBranches(g, radius, 1.5), 1);
  CHECK_EQUAL(g.NumberOfPoints(), 11);
  CHECK_EQUAL(g.NumberOfEdges(), 10);
  CHECK_EQUAL(g.SurfaceToSkeleton[11], 5); // the twig's vertex went to the junction
  RefineSurfaceCorrespondence(surface, g);
  CHECK_EQUAL(g.SurfaceToSkeleton[3], 3); // descended back along the path
  const std::vector<double> r = SkeletonRadii(g, surface);
  CHECK_NEAR(r[0], 1.0, 1e-12);
  CHECK_NEAR(r[5], 0.5 * (1.0 + std::sqrt(1.5 * 1.5)), 1e-12);
  // A long branch is kept.
  SkeletonGraph h = Path(points);
  h.Points.push_back({ 5, 3, 0 });
  h.Edges.push_back({ 5, 11 });
  CHECK_EQUAL(PruneShortBranches(h, std::vector<double>(12, 1.0), 1.5), 0);
}

void TestTriangleMajority()
{
  TriangleMesh m;
  m.Points.resize(4);
  m.Triangles = { { 0, 1, 2 }, { 1, 2, 3 } };
  const std::vector<int> owner{ 7, 7, 4, 2 };
  const std::vector<int> t = TriangleMajority(m, owner);
  CHECK_EQUAL(t[0], 7);
  CHECK_EQUAL(t[1], 2); // all different: the smallest
}
} // namespace

int main()
{
  TestStraightLine();
  TestPlanarCircle();
  TestHelixTwistsLittle();
  TestJunction();
  TestPruneAndRefine();
  TestTriangleMajority();
  return testharness::Finish("TestSkeletonGraph");
}
