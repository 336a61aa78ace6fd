// The shared input check on deliberately broken meshes: each finds exactly its defect, with the right count,
// and the lossless repairs do what they say; a valid surface's topology is handed out as built from the output.
#include "Mesh/SurfaceCheck.h"
#include "TestHarness.h"
#include "TestMeshes.h"

#include <algorithm>
#include <limits>
#include <memory>
#include <string>

using namespace polycubehex;

namespace
{
SurfaceReport Check(const TriangleMesh& mesh, int nonTriangleCells = 0)
{
  TriangleMesh output;
  std::vector<int> source;
  SurfaceReport report;
  PrepareSurface(mesh, nonTriangleCells, output, source, report);
  return report;
}

// Only the named count may be non-zero (Components is 1 on a connected mesh).
void ExpectOnly(const SurfaceDefects& d, const std::string& defect, int count)
{
  auto expect = [&](const char* name, int value, int otherwise) {
    const int expected = defect == name ? count : otherwise;
    if (value != expected)
    {
      std::cout << "  defect " << name << " = " << value << ", expected " << expected << " (case " << defect
                << ")\n";
    }
    CHECK_EQUAL(value, expected);
  };
  expect("Empty", d.Empty ? 1 : 0, 0);
  expect("NonTriangleCells", d.NonTriangleCells, 0);
  expect("NonFinitePoints", d.NonFinitePoints, 0);
  expect("DegenerateTriangles", d.DegenerateTriangles, 0);
  expect("BoundaryEdges", d.BoundaryEdges, 0);
  expect("NonManifoldEdges", d.NonManifoldEdges, 0);
  expect("NonManifoldVertices", d.NonManifoldVertices, 0);
  expect("Components", d.Components, 1);
  expect("InconsistentEdges", d.InconsistentEdges, 0);
}

bool Mentions(const SurfaceReport& report, const std::string& text)
{
  for (const std::string& e : report.Errors())
  {
    if (e.find(text) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

TriangleMesh TwoTetrahedra(bool shareEdge)
{
  TriangleMesh m;
  m.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  testmeshes::AddTetrahedron(m, 0, 1, 2, 3);
  if (shareEdge)
  {
    // A second tetrahedron on edge (0, 1), on the other side: points 4 = (0,-1,0), 5 = (0,0,-1).
    m.Points.push_back({ 0, -1, 0 });
    m.Points.push_back({ 0, 0, -1 });
    testmeshes::AddTetrahedron(m, 0, 1, 5, 4);
  }
  else
  {
    // A second tetrahedron touching only at point 0.
    m.Points.push_back({ -1, 0, 0 });
    m.Points.push_back({ 0, -1, 0 });
    m.Points.push_back({ 0, 0, -1 });
    testmeshes::AddTetrahedron(m, 0, 4, 5, 6);
  }
  return m;
}

void TestValid()
{
  const SurfaceReport r = Check(testmeshes::Icosahedron());
  ExpectOnly(r.Defects, "", 0);
  CHECK(r.Defects.IsValid());
  CHECK(r.Errors().empty());
  CHECK(r.Warnings().empty());
  CHECK(r.SignedVolume > 0.0);
}

void TestEmpty()
{
  const SurfaceReport r = Check(TriangleMesh());
  CHECK(r.Defects.Empty);
  CHECK(Mentions(r, "empty"));
}

void TestNonTriangleCells()
{
  const SurfaceReport r = Check(testmeshes::Icosahedron(), 3);
  ExpectOnly(r.Defects, "NonTriangleCells", 3);
  CHECK(Mentions(r, "3 cells are not a surface cell"));
  CHECK(Mentions(r, "vtkExtractCellsByType"));
}

void TestOpen()
{
  TriangleMesh m = testmeshes::Icosahedron();
  m.Triangles.pop_back();
  const SurfaceReport r = Check(m);
  ExpectOnly(r.Defects, "BoundaryEdges", 3);
  CHECK(Mentions(r, "open: 3 boundary edges"));
  CHECK(Mentions(r, "vtkFillHolesFilter"));
}

void TestNonManifoldEdge()
{
  const SurfaceReport r = Check(TwoTetrahedra(true));
  ExpectOnly(r.Defects, "NonManifoldEdges", 1);
  CHECK(Mentions(r, "1 non-manifold edge"));
}

void TestNonManifoldVertex()
{
  const SurfaceReport r = Check(TwoTetrahedra(false));
  ExpectOnly(r.Defects, "NonManifoldVertices", 1);
  CHECK(Mentions(r, "1 non-manifold vertex"));
}

void TestComponents()
{
  TriangleMesh m = testmeshes::Icosahedron();
  const TriangleMesh other = testmeshes::Icosahedron();
  const int offset = m.NumberOfPoints();
  for (auto p : other.Points)
  {
    p[0] += 5.0;
    m.Points.push_back(p);
  }
  for (auto t : other.Triangles)
  {
    m.Triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  }
  const SurfaceReport r = Check(m);
  ExpectOnly(r.Defects, "Components", 2);
  CHECK(Mentions(r, "2 connected components"));
  CHECK(Mentions(r, "vtkPolyDataConnectivityFilter"));
}

bool Warns(const SurfaceReport& report, const std::string& text)
{
  const std::vector<std::string> warnings = report.Warnings();
  return std::any_of(warnings.begin(), warnings.end(),
    [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

// Triangles turned over against their neighbours on a closed, orientable surface are turned back (lossless): the
// fewer of the two classes, whichever was turned, then outward by the enclosed volume.
void TestInconsistentOrientation()
{
  const TriangleMesh outward = testmeshes::Icosahedron();
  for (int turned : { 1, 15 })
  {
    TriangleMesh m = outward;
    for (int t = 0; t < turned; ++t)
    {
      std::swap(m.Triangles[4 + t % 16][1], m.Triangles[4 + t % 16][2]);
    }
    TriangleMesh fixed;
    std::vector<int> source;
    SurfaceReport r;
    CHECK(PrepareSurface(m, 0, fixed, source, r));
    ExpectOnly(r.Defects, "none", 0);
    CHECK_EQUAL(r.ReorientedTriangles, std::min(turned, 20 - turned));
    CHECK_EQUAL(r.FlippedInward, turned > 10); // the majority's winding was inward
    CHECK(fixed.Triangles == outward.Triangles);
    CHECK(Warns(r, "turned over " + std::to_string(std::min(turned, 20 - turned)) + " triangle"));
  }
}

// A Klein bottle has no consistent orientation: the defect is named as such, with the seam's m edges.
void TestNonOrientable()
{
  const TriangleMesh klein = testmeshes::KleinBottle(12, 7);
  const SurfaceReport r = Check(klein);
  ExpectOnly(r.Defects, "InconsistentEdges", 7);
  CHECK(r.Defects.NonOrientable);
  CHECK_EQUAL(r.ReorientedTriangles, 0);
  CHECK(Mentions(r, "not orientable"));
  CHECK(!Mentions(r, "vtkPolyDataNormals"));
  // With another defect as well, orientation is not attempted: the plain count and its remedy.
  TriangleMesh open = klein;
  open.Triangles.pop_back();
  const SurfaceReport o = Check(open);
  CHECK(!o.Defects.NonOrientable);
  CHECK(o.Defects.InconsistentEdges > 0);
  CHECK(Mentions(o, "inconsistent orientation"));
}

void TestDegenerate()
{
  // Split edge (a, b) of triangle (a, b, c) at its midpoint m on one side only and close the slit with the
  // zero-area triangle (a, b, m): a closed, manifold, consistently oriented mesh with one degenerate triangle.
  TriangleMesh mesh = testmeshes::Icosahedron();
  const Triangle abc = mesh.Triangles[0];
  const int a = abc[0], b = abc[1], c = abc[2];
  const int m = mesh.NumberOfPoints();
  Vec3 mid;
  for (int k = 0; k < 3; ++k)
  {
    mid[k] = 0.5 * (mesh.Points[a][k] + mesh.Points[b][k]);
  }
  mesh.Points.push_back(mid);
  mesh.Triangles[0] = { a, m, c };
  mesh.Triangles.push_back({ m, b, c });
  mesh.Triangles.push_back({ a, b, m });
  const SurfaceReport r = Check(mesh);
  ExpectOnly(r.Defects, "DegenerateTriangles", 1);
  CHECK(Mentions(r, "1 degenerate (zero-area) triangle"));
}

void TestNonFinite()
{
  TriangleMesh m = testmeshes::Icosahedron();
  m.Points[3][1] = std::numeric_limits<double>::quiet_NaN();
  const SurfaceReport r = Check(m);
  ExpectOnly(r.Defects, "NonFinitePoints", 1);
  CHECK(Mentions(r, "1 point has a non-finite"));
  m.Points[3][1] = std::numeric_limits<double>::infinity();
  ExpectOnly(Check(m).Defects, "NonFinitePoints", 1);
}

void TestInwardIsFlipped()
{
  const TriangleMesh outward = testmeshes::Icosahedron();
  TriangleMesh inward = outward;
  for (Triangle& t : inward.Triangles)
  {
    std::swap(t[1], t[2]);
  }
  TriangleMesh fixed;
  std::vector<int> source;
  SurfaceReport r;
  CHECK(PrepareSurface(inward, 0, fixed, source, r));
  CHECK(r.FlippedInward);
  CHECK(r.SignedVolume > 0.0);
  CHECK_NEAR(SignedVolume(fixed), SignedVolume(outward), 1e-12);
  CHECK(fixed.Triangles == outward.Triangles);
  CHECK_EQUAL(r.Warnings().size(), size_t(1));
}

void TestDuplicateAndUnusedPoints()
{
  TriangleMesh m = testmeshes::Icosahedron();
  // Point 12 duplicates point 0 and replaces it in two triangles; point 13 is used by nothing.
  m.Points.push_back(m.Points[0]);
  m.Points.push_back({ 9, 9, 9 });
  m.Triangles[0][0] = 12;
  m.Triangles[1][0] = 12;
  TriangleMesh fixed;
  std::vector<int> source;
  SurfaceReport r;
  CHECK(PrepareSurface(m, 0, fixed, source, r));
  CHECK_EQUAL(r.MergedPoints, 1);
  CHECK_EQUAL(r.UnusedPoints, 1);
  CHECK_EQUAL(fixed.NumberOfPoints(), 12);
  CHECK(fixed.Triangles == testmeshes::Icosahedron().Triangles);
  CHECK_EQUAL(source.size(), size_t(12));
  CHECK_EQUAL(source[0], 0);
}

// The topology handed out is the output's, the same as one built from it, also after an inward surface was
// flipped; an invalid surface hands out none.
void TestTopologyHandedOut()
{
  auto same = [](const MeshTopology& a, const MeshTopology& b) {
    auto rows = [](const CompressedRows& x, const CompressedRows& y) {
      return x.Offsets == y.Offsets && x.Indices == y.Indices;
    };
    return a.GetEdgeVertices() == b.GetEdgeVertices() && a.GetTriangleEdges() == b.GetTriangleEdges() &&
      rows(a.GetEdgeTriangles(), b.GetEdgeTriangles()) && rows(a.GetVertexTriangles(), b.GetVertexTriangles()) &&
      rows(a.GetVertexNeighbors(), b.GetVertexNeighbors()) &&
      rows(a.GetTriangleEdgeNeighbors(), b.GetTriangleEdgeNeighbors());
  };
  TriangleMesh sphere = testmeshes::Icosphere(2);
  TriangleMesh inward = sphere;
  for (Triangle& t : inward.Triangles)
  {
    std::swap(t[1], t[2]);
  }
  for (const TriangleMesh* input : { &sphere, &inward })
  {
    TriangleMesh fixed;
    std::vector<int> source;
    SurfaceReport r;
    std::unique_ptr<MeshTopology> topology;
    CHECK(PrepareSurface(*input, 0, fixed, source, r, &topology));
    CHECK(topology != nullptr);
    CHECK(topology && same(*topology, MeshTopology(fixed)));
  }
  TriangleMesh open = sphere;
  open.Triangles.pop_back();
  TriangleMesh fixed;
  std::vector<int> source;
  SurfaceReport r;
  std::unique_ptr<MeshTopology> topology = std::make_unique<MeshTopology>(sphere);
  CHECK(!PrepareSurface(open, 0, fixed, source, r, &topology));
  CHECK(topology == nullptr);
}
} // namespace

int main()
{
  TestValid();
  TestEmpty();
  TestNonTriangleCells();
  TestOpen();
  TestNonManifoldEdge();
  TestNonManifoldVertex();
  TestComponents();
  TestInconsistentOrientation();
  TestNonOrientable();
  TestDegenerate();
  TestNonFinite();
  TestInwardIsFlipped();
  TestDuplicateAndUnusedPoints();
  TestTopologyHandedOut();
  return testharness::Finish("TestSurfaceCheck");
}
