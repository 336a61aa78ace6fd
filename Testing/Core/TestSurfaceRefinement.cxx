// SurfaceRefinement: the lossless refinement of CAD tessellations, whose ring neighbourhoods are not local.
//
// A cube of 12 triangles: every triangle's 2-ring is the whole cube (fraction 1). A capped cylinder as a CAD
// export makes it (48 sides, each a quad of two slivers the full height; each cap a fan from one rim vertex; no
// vertex off the rims): its 2-rings cover far more than 10% of the area. Refined to 10%:
// - lossless: every point is the convex combination of input points that Sources says, every triangle lies in
//   the plane of its source triangle, the area and the enclosed volume are the input's to 1e-12;
// - still a closed, manifold, outward surface (PrepareSurface) with the Euler characteristic 2;
// - every 2-ring at most 10% (recomputed), and, within planes, Delaunay: the opposite angles of every edge
//   between coplanar triangles sum to at most π;
// - deterministic, and a no-op (Rounds 0, the same mesh) where the rings are local already (an icosphere);
// - RingsAreLocal, the filter's quick check, agrees with the rings on five meshes and four fractions.
// The polycube of the raw cylinder, in world axes, gives 20 cap triangles the side's labels and maps one to 1.5%
// of its area. That of the refined one labels every cap triangle ±z, the cylinder's axis, and keeps every
// triangle above a tenth of its area (0.54), more than ten times the raw one's smallest ratio.
#include "Mesh/Curvature.h"
#include "Polycube/Polycube.h"
#include "Mesh/SurfaceCheck.h"
#include "Mesh/SurfaceRefinement.h"
#include "TestHarness.h"
#include "TestMeshes.h"

#include <cmath>
#include <cstdio>

using namespace polycubehex;

namespace
{
// A capped cylinder along z, n sides, as CAD exports tessellate it.
TriangleMesh CADCylinder(int n, double radius, double height)
{
  TriangleMesh mesh;
  const double pi = std::acos(-1.0);
  for (int j = 0; j < 2; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      mesh.Points.push_back({ radius * std::cos(2 * pi * i / n), radius * std::sin(2 * pi * i / n), height * j });
    }
  }
  for (int i = 0; i < n; ++i)
  {
    const int a = i, b = (i + 1) % n, c = n + (i + 1) % n, d = n + i;
    mesh.Triangles.push_back({ a, b, c });
    mesh.Triangles.push_back({ a, c, d });
  }
  for (int i = 1; i + 1 < n; ++i)
  {
    mesh.Triangles.push_back({ 0, i + 1, i });             // bottom, facing −z
    mesh.Triangles.push_back({ n, n + i, n + i + 1 });     // top, facing +z
  }
  return mesh;
}

double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double TotalArea(const TriangleMesh& mesh)
{
  double sum = 0.0;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    sum += TriangleArea(mesh, t);
  }
  return sum;
}

double Angle(const Vec3& p, const Vec3& q, const Vec3& r)
{
  const Vec3 u{ q[0] - p[0], q[1] - p[1], q[2] - p[2] }, v{ r[0] - p[0], r[1] - p[1], r[2] - p[2] };
  const Vec3 n{ u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
  return std::atan2(std::sqrt(Dot(n, n)), Dot(u, v));
}

// The smallest ratio of a triangle's area on the polycube to its area on the surface.
double SmallestAreaRatio(const TriangleMesh& mesh, const std::vector<Vec3>& polycube)
{
  TriangleMesh image = mesh;
  image.Points = polycube;
  double smallest = 1e300;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    smallest = std::min(smallest, TriangleArea(image, t) / TriangleArea(mesh, t));
  }
  return smallest;
}
} // namespace

int main()
{
  std::vector<int> boxLabels;
  const TriangleMesh cube = testmeshes::GridBox(1, 1.0, 1.0, 1.0, boxLabels);
  CHECK_EQUAL(cube.NumberOfTriangles(), 12);
  CHECK_NEAR(LargestRingAreaFraction(cube, MeshTopology(cube)), 1.0, 1e-12);

  const TriangleMesh cylinder = CADCylinder(48, 0.5, 3.0);
  const MeshTopology topology(cylinder);
  CHECK(LargestRingAreaFraction(cylinder, topology) > 0.3);
  const RefinedSurface refined = RefineToLocalRings(cylinder, topology, 0.1);
  const TriangleMesh& mesh = refined.Mesh;
  CHECK(refined.Rounds >= 1);
  CHECK(refined.Flips > 0);
  CHECK(mesh.NumberOfTriangles() > cylinder.NumberOfTriangles());
  CHECK(refined.LargestFractionAfter <= 0.1);
  CHECK_NEAR(LargestRingAreaFraction(mesh, MeshTopology(mesh)), refined.LargestFractionAfter, 1e-15);
  CHECK_NEAR(refined.LargestFractionBefore, LargestRingAreaFraction(cylinder, topology), 1e-15);

  // Lossless.
  double worstPoint = 0.0, worstWeight = 0.0, worstPlane = 0.0;
  bool convex = true;
  for (int p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    Vec3 combined{ 0.0, 0.0, 0.0 };
    double sum = 0.0;
    for (const auto& term : refined.Sources[p])
    {
      convex = convex && term.second > 0.0 && term.first >= 0 && term.first < cylinder.NumberOfPoints();
      sum += term.second;
      for (int c = 0; c < 3; ++c)
      {
        combined[c] += term.second * cylinder.Points[term.first][c];
      }
    }
    worstWeight = std::max(worstWeight, std::abs(sum - 1.0));
    worstPoint = std::max(worstPoint, Distance(combined, mesh.Points[p]));
  }
  const std::vector<Vec3> inputNormals = TriangleNormals(cylinder), normals = TriangleNormals(mesh);
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const int source = refined.SourceTriangle[t];
    const Vec3& n = inputNormals[source];
    const Vec3& origin = cylinder.Points[cylinder.Triangles[source][0]];
    for (int v : mesh.Triangles[t])
    {
      const Vec3& q = mesh.Points[v];
      worstPlane = std::max(worstPlane, std::abs(Dot(n, { q[0] - origin[0], q[1] - origin[1], q[2] - origin[2] })));
    }
  }
  CHECK(convex);
  CHECK(worstWeight < 1e-14);
  CHECK(worstPoint < 1e-14);
  CHECK(worstPlane < 1e-14);
  CHECK_NEAR(TotalArea(mesh), TotalArea(cylinder), 1e-12 * TotalArea(cylinder));
  CHECK_NEAR(SignedVolume(mesh), SignedVolume(cylinder), 1e-12 * SignedVolume(cylinder));

  // A closed, manifold, outward surface of the same topology.
  TriangleMesh checked;
  std::vector<int> sourcePoint;
  SurfaceReport report;
  CHECK(PrepareSurface(mesh, 0, checked, sourcePoint, report));
  CHECK(!report.FlippedInward);
  CHECK_EQUAL(report.MergedPoints, 0);
  const MeshTopology refinedTopology(mesh);
  CHECK_EQUAL(mesh.NumberOfPoints() - refinedTopology.NumberOfEdges() + mesh.NumberOfTriangles(), 2);

  // Delaunay within planes.
  double worstSum = 0.0;
  const CompressedRows& edgeTriangles = refinedTopology.GetEdgeTriangles();
  for (int e = 0; e < refinedTopology.NumberOfEdges(); ++e)
  {
    const int t1 = edgeTriangles.RowBegin(e)[0], t2 = edgeTriangles.RowBegin(e)[1];
    if (Dot(normals[t1], normals[t2]) < 1.0 - 1e-12)
    {
      continue;
    }
    const std::array<int, 2>& ends = refinedTopology.GetEdgeVertices()[e];
    double sum = 0.0;
    for (int t : { t1, t2 })
    {
      for (int v : mesh.Triangles[t])
      {
        if (v != ends[0] && v != ends[1])
        {
          sum += Angle(mesh.Points[v], mesh.Points[ends[0]], mesh.Points[ends[1]]);
        }
      }
    }
    worstSum = std::max(worstSum, sum);
  }
  CHECK(worstSum <= std::acos(-1.0) + 1e-9);

  // Deterministic; a no-op where the rings are local.
  const RefinedSurface again = RefineToLocalRings(cylinder, topology, 0.1);
  CHECK(again.Mesh.Points == mesh.Points);
  CHECK(again.Mesh.Triangles == mesh.Triangles);
  const TriangleMesh sphere = testmeshes::Icosphere(3);
  const MeshTopology sphereTopology(sphere);
  CHECK(LargestRingAreaFraction(sphere, sphereTopology) < 0.1);
  const RefinedSurface unchanged = RefineToLocalRings(sphere, sphereTopology, 0.1);
  CHECK_EQUAL(unchanged.Rounds, 0);
  CHECK_EQUAL(unchanged.Flips, 0);
  CHECK(unchanged.Mesh.Points == sphere.Points);
  CHECK(unchanged.Mesh.Triangles == sphere.Triangles);
  // RingsAreLocal answers as the rings do, by its bound (the icosphere) or by the rings (the others).
  std::vector<int> gridLabels;
  const TriangleMesh grid = testmeshes::GridBox(4, 1.0, 1.0, 1.0, gridLabels);
  for (const TriangleMesh* m : { &sphere, &grid, &cube, &cylinder, &mesh })
  {
    const MeshTopology t(*m);
    for (double fraction : { 0.02, 0.05, 0.1, 0.5 })
    {
      CHECK_EQUAL(RingsAreLocal(*m, t, fraction), LargestRingAreaFraction(*m, t) <= fraction);
    }
  }
  // The cube's rings cover all of it, a fraction of 1 up to rounding: 1 still means never.
  CHECK_EQUAL(RefineToLocalRings(cube, MeshTopology(cube), 1.0).Rounds, 0);
  CHECK(RefineToLocalRings(cube, MeshTopology(cube), 0.1).Rounds > 0);
  TriangleMesh curved = sphere;
  CHECK_EQUAL(FlipCoplanarEdges(curved), 0);

  // The polycube map, world axes.
  const PolycubeResult raw = ConstructPolycube(cylinder, {}, {}, PolycubeParameters());
  const PolycubeResult fine = ConstructPolycube(mesh, {}, {}, PolycubeParameters());
  CHECK(fine.Valid);
  CHECK_EQUAL(fine.NumberOfCharts, 6);
  CHECK_EQUAL(fine.NumberOfCorners, 8);
  const double rawRatio = raw.Valid ? SmallestAreaRatio(cylinder, raw.Coordinates) : 0.0;
  const double fineRatio = SmallestAreaRatio(mesh, fine.Coordinates);
  CHECK(fineRatio > 0.1);
  CHECK(rawRatio < 0.1 * fineRatio);
  // Cap triangles labelled with a side's label.
  auto offAxisCaps = [](const TriangleMesh& m, const PolycubeResult& r) {
    const std::vector<Vec3> n = TriangleNormals(m);
    int count = 0;
    for (int t = 0; t < m.NumberOfTriangles(); ++t)
    {
      count += std::abs(n[t][2]) > 0.999 && r.Labels[t] / 2 != 2 ? 1 : 0;
    }
    return count;
  };
  const int rawOffAxis = offAxisCaps(cylinder, raw), fineOffAxis = offAxisCaps(mesh, fine);
  CHECK(rawOffAxis > 0);
  CHECK_EQUAL(fineOffAxis, 0);
  std::printf("CAD cylinder: %d triangles, 2-rings up to %.3f; refined in %d rounds and %d flips to %d triangles, "
              "up to %.3f; smallest polycube area ratio %.2g raw (valid %d, %d cap triangles off the axis), %.3f "
              "refined\n",
    cylinder.NumberOfTriangles(), refined.LargestFractionBefore, refined.Rounds, refined.Flips,
    mesh.NumberOfTriangles(), refined.LargestFractionAfter, rawRatio, raw.Valid ? 1 : 0, rawOffAxis, fineRatio);
  return testharness::Finish("TestSurfaceRefinement");
}
