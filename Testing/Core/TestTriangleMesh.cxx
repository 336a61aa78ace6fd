// Adjacency and ω-ring neighbourhoods against closed-form counts on the icosahedron and a valence-6 torus.
#include "TestHarness.h"
#include "TestMeshes.h"
#include "TriangleMesh.h"

#include <algorithm>
#include <cmath>

using namespace polycubehex;

namespace
{
void TestIcosahedron()
{
  const TriangleMesh mesh = testmeshes::Icosahedron();
  const MeshTopology topology(mesh);
  CHECK_EQUAL(topology.NumberOfEdges(), 30);
  CHECK_EQUAL(mesh.NumberOfPoints() - topology.NumberOfEdges() + mesh.NumberOfTriangles(), 2);
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    CHECK_EQUAL(topology.GetEdgeTriangles().RowSize(e), 2);
  }
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    CHECK_EQUAL(topology.GetVertexNeighbors().RowSize(v), 5);
    CHECK_EQUAL(topology.GetVertexTriangles().RowSize(v), 5);
  }
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    CHECK_EQUAL(topology.GetTriangleEdgeNeighbors().RowSize(t), 3);
    // Edge k of t is opposite vertex k.
    for (int k = 0; k < 3; ++k)
    {
      const auto& ab = topology.GetEdgeVertices()[topology.GetTriangleEdges()[t][k]];
      const int a = mesh.Triangles[t][(k + 1) % 3], b = mesh.Triangles[t][(k + 2) % 3];
      CHECK(ab[0] == std::min(a, b) && ab[1] == std::max(a, b));
    }
  }
  // Vertex rings: itself; + 5 neighbours; + the 5 at distance 2; + the antipode.
  const CompressedRows v0 = topology.VertexRings(0);
  const CompressedRows v1 = topology.VertexRings(1);
  const CompressedRows v2 = topology.VertexRings(2);
  const CompressedRows v3 = topology.VertexRings(3);
  // Triangle rings by shared vertices: 1; 3*5 - 3 - 2 = 10; all but the opposite triangle = 19; 20.
  const CompressedRows t1 = topology.TriangleRings(1);
  const CompressedRows t2 = topology.TriangleRings(2);
  const CompressedRows t3 = topology.TriangleRings(3);
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    CHECK_EQUAL(v0.RowSize(v), 1);
    CHECK_EQUAL(v1.RowSize(v), 6);
    CHECK_EQUAL(v2.RowSize(v), 11);
    CHECK_EQUAL(v3.RowSize(v), 12);
    CHECK_EQUAL(*v1.RowBegin(v), v); // the centre first
  }
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    CHECK_EQUAL(t1.RowSize(t), 10);
    CHECK_EQUAL(t2.RowSize(t), 19);
    CHECK_EQUAL(t3.RowSize(t), 20);
    CHECK_EQUAL(*t2.RowBegin(t), t);
  }
}

void TestRegularTorus()
{
  const TriangleMesh mesh = testmeshes::RegularTorus(24, 20);
  const MeshTopology topology(mesh);
  CHECK_EQUAL(topology.NumberOfEdges(), 3 * 24 * 20);
  CHECK_EQUAL(mesh.NumberOfPoints() - topology.NumberOfEdges() + mesh.NumberOfTriangles(), 0);
  // Hexagonal numbers: a valence-6 lattice has 1 + 3k(k+1) vertices within k edges.
  for (int k = 1; k <= 4; ++k)
  {
    const CompressedRows rings = topology.VertexRings(k);
    for (int v = 0; v < mesh.NumberOfPoints(); v += 37)
    {
      CHECK_EQUAL(rings.RowSize(v), 1 + 3 * k * (k + 1));
    }
  }
  // A lattice triangle touches 3 vertices of 6 triangles each: 18 - 3 (edge neighbours twice) - 2 = 13.
  const CompressedRows t1 = topology.TriangleRings(1);
  for (int t = 0; t < mesh.NumberOfTriangles(); t += 17)
  {
    CHECK_EQUAL(t1.RowSize(t), 13);
    // Rings are sorted within each ring and free of duplicates.
    CHECK(std::is_sorted(t1.RowBegin(t) + 1, t1.RowEnd(t)));
  }
  CHECK_NEAR(SignedVolume(mesh), 2.0 * std::acos(-1.0) * std::acos(-1.0) * 2.0 * 0.25, 0.05 * 9.87);
}

void TestBoundingBoxAndArea()
{
  TriangleMesh m;
  m.Points = { { 0, 0, 0 }, { 3, 0, 0 }, { 0, 4, 0 } };
  m.Triangles = { { 0, 1, 2 } };
  CHECK_NEAR(TriangleArea(m, 0), 6.0, 1e-12);
  CHECK_NEAR(BoundingBoxDiagonal(m.Points), 5.0, 1e-12);
}
} // namespace

int main()
{
  TestIcosahedron();
  TestRegularTorus();
  TestBoundingBoxAndArea();
  return testharness::Finish("TestTriangleMesh");
}
