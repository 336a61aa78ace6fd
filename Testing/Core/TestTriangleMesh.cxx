// Adjacency and ω-ring neighbourhoods against closed-form counts on the icosahedron and a valence-6 torus, and
// against plain versions (breadth-first search, sorting all pairs) on an icosphere.
#include "TestHarness.h"
#include "TestMeshes.h"
#include "Mesh/TriangleMesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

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

// The rings of a mesh large enough to be computed in several blocks of rows, against a plain breadth-first search
// (each ring sorted, after the element itself); and compressed rows against the sorted, deduplicated pairs.
void TestAgainstPlainVersions()
{
  const TriangleMesh mesh = testmeshes::Icosphere(4); // 5120 triangles
  const MeshTopology topology(mesh);
  // Rows of ω rings by a plain breadth-first search over `neighbours(r)`.
  auto plainRings = [](int n, int omega, const std::function<std::vector<int>(int)>& neighbours) {
    std::vector<std::vector<int>> rows(n);
    for (int r = 0; r < n; ++r)
    {
      std::vector<int> ring{ r }, seen{ r };
      rows[r] = { r };
      for (int k = 1; k <= omega; ++k)
      {
        std::vector<int> next;
        for (int x : ring)
        {
          for (int y : neighbours(x))
          {
            if (std::find(seen.begin(), seen.end(), y) == seen.end())
            {
              seen.push_back(y);
              next.push_back(y);
            }
          }
        }
        std::sort(next.begin(), next.end());
        rows[r].insert(rows[r].end(), next.begin(), next.end());
        ring = next;
      }
    }
    return rows;
  };
  auto sameRows = [](const CompressedRows& rows, const std::vector<std::vector<int>>& expected) {
    bool same = rows.NumberOfRows() == static_cast<int>(expected.size());
    for (int r = 0; r < rows.NumberOfRows() && same; ++r)
    {
      same = std::vector<int>(rows.RowBegin(r), rows.RowEnd(r)) == expected[r];
    }
    return same;
  };
  const CompressedRows& edgeNeighbours = topology.GetTriangleEdgeNeighbors();
  const int nt = mesh.NumberOfTriangles();
  CHECK(sameRows(RingNeighborhoods(edgeNeighbours, 3), plainRings(nt, 3, [&](int t) {
    return std::vector<int>(edgeNeighbours.RowBegin(t), edgeNeighbours.RowEnd(t));
  })));
  // Triangle rings grow through shared vertices.
  std::vector<std::vector<int>> trianglesAt(mesh.NumberOfPoints());
  for (int t = 0; t < nt; ++t)
  {
    for (int v : mesh.Triangles[t])
    {
      trianglesAt[v].push_back(t);
    }
  }
  for (int omega : { 0, 1, 2, 3 })
  {
    CHECK(sameRows(topology.TriangleRings(omega), plainRings(nt, omega, [&](int t) {
      std::vector<int> around;
      for (int v : mesh.Triangles[t])
      {
        for (int u : trianglesAt[v])
        {
          if (u != t && std::find(around.begin(), around.end(), u) == around.end())
          {
            around.push_back(u);
          }
        }
      }
      return around;
    })));
  }

  std::vector<std::pair<int, int>> pairs;
  std::uint32_t state = 7u;
  for (int i = 0; i < 20000; ++i)
  {
    state = state * 1664525u + 1013904223u;
    pairs.emplace_back(static_cast<int>((state >> 8) % 500), static_cast<int>((state >> 20) % 40));
  }
  for (bool unique : { false, true })
  {
    std::vector<std::pair<int, int>> sorted = pairs;
    std::sort(sorted.begin(), sorted.end());
    if (unique)
    {
      sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    }
    const CompressedRows rows = CompressedRowsFromPairs(600, pairs, unique);
    std::vector<std::pair<int, int>> back;
    for (int r = 0; r < rows.NumberOfRows(); ++r)
    {
      for (const int* v = rows.RowBegin(r); v != rows.RowEnd(r); ++v)
      {
        back.emplace_back(r, *v);
      }
    }
    CHECK_EQUAL(rows.NumberOfRows(), 600);
    CHECK(back == sorted);
  }
  // The transpose keeps repeated entries: the rows of the swapped pairs.
  std::vector<std::pair<int, int>> swapped;
  for (const auto& p : pairs)
  {
    swapped.emplace_back(p.second, p.first);
  }
  const CompressedRows transposed = TransposedRows(CompressedRowsFromPairs(600, pairs, false), 40);
  const CompressedRows expected = CompressedRowsFromPairs(40, swapped, false);
  CHECK(transposed.Offsets == expected.Offsets);
  CHECK(transposed.Indices == expected.Indices);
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
  TestAgainstPlainVersions();
  TestBoundingBoxAndArea();
  return testharness::Finish("TestTriangleMesh");
}
