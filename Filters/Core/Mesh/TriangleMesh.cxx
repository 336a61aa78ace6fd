#include "Mesh/TriangleMesh.h"

#include "Common/Parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

namespace polycubehex
{

CompressedRows CompressedRowsFromPairs(int numberOfRows, const std::vector<std::pair<int, int>>& pairs, bool unique)
{
  // Bucketed by row, then each (short) row sorted: the pairs' sorted order, without sorting them all.
  CompressedRows rows;
  rows.Offsets.assign(numberOfRows + 1, 0);
  for (const auto& p : pairs)
  {
    ++rows.Offsets[p.first + 1];
  }
  for (int r = 0; r < numberOfRows; ++r)
  {
    rows.Offsets[r + 1] += rows.Offsets[r];
  }
  rows.Indices.resize(pairs.size());
  std::vector<int> fill(rows.Offsets.begin(), rows.Offsets.end() - 1);
  for (const auto& p : pairs)
  {
    rows.Indices[fill[p.first]++] = p.second;
  }
  int kept = 0;
  for (int r = 0; r < numberOfRows; ++r)
  {
    int* begin = rows.Indices.data() + rows.Offsets[r];
    int* end = rows.Indices.data() + rows.Offsets[r + 1];
    std::sort(begin, end);
    if (unique)
    {
      end = std::unique(begin, end);
    }
    rows.Offsets[r] = kept;
    int* to = rows.Indices.data() + kept;
    if (to != begin) // rows only move towards the front, after duplicates removed before them
    {
      std::copy(begin, end, to);
    }
    kept += static_cast<int>(end - begin);
  }
  rows.Offsets[numberOfRows] = kept;
  rows.Indices.resize(kept);
  return rows;
}

CompressedRows TransposedRows(const CompressedRows& rows, int numberOfColumns)
{
  CompressedRows transposed;
  transposed.Offsets.assign(numberOfColumns + 1, 0);
  for (int c : rows.Indices)
  {
    ++transposed.Offsets[c + 1];
  }
  for (int c = 0; c < numberOfColumns; ++c)
  {
    transposed.Offsets[c + 1] += transposed.Offsets[c];
  }
  transposed.Indices.resize(rows.Indices.size());
  std::vector<int> fill(transposed.Offsets.begin(), transposed.Offsets.end() - 1);
  for (int r = 0; r < rows.NumberOfRows(); ++r)
  {
    for (const int* c = rows.RowBegin(r); c != rows.RowEnd(r); ++c)
    {
      transposed.Indices[fill[*c]++] = r;
    }
  }
  return transposed;
}

MeshTopology::MeshTopology(const TriangleMesh& mesh)
  : NumPoints(mesh.NumberOfPoints())
{
  const int nt = mesh.NumberOfTriangles();

  // (smaller vertex, larger vertex, triangle, local edge) sorted: equal edges become neighbours.
  struct HalfEdge
  {
    int A, B, T, K;
    bool operator<(const HalfEdge& o) const
    {
      return std::tie(A, B, T, K) < std::tie(o.A, o.B, o.T, o.K);
    }
  };
  std::vector<HalfEdge> halfEdges;
  halfEdges.reserve(3 * static_cast<size_t>(nt));
  for (int t = 0; t < nt; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      int a = mesh.Triangles[t][(k + 1) % 3];
      int b = mesh.Triangles[t][(k + 2) % 3];
      halfEdges.push_back({ std::min(a, b), std::max(a, b), t, k });
    }
  }
  std::sort(halfEdges.begin(), halfEdges.end());

  this->TriangleEdgeIds.assign(nt, { -1, -1, -1 });
  std::vector<std::pair<int, int>> edgeTriangle;
  edgeTriangle.reserve(halfEdges.size());
  for (size_t i = 0; i < halfEdges.size(); ++i)
  {
    const HalfEdge& h = halfEdges[i];
    if (i == 0 || h.A != halfEdges[i - 1].A || h.B != halfEdges[i - 1].B)
    {
      this->EdgeVertices.push_back({ h.A, h.B });
    }
    const int e = this->NumberOfEdges() - 1;
    this->TriangleEdgeIds[h.T][h.K] = e;
    edgeTriangle.emplace_back(e, h.T);
  }
  this->EdgeTriangles = CompressedRowsFromPairs(this->NumberOfEdges(), edgeTriangle, false);

  std::vector<std::pair<int, int>> vertexTriangle;
  vertexTriangle.reserve(3 * static_cast<size_t>(nt));
  for (int t = 0; t < nt; ++t)
  {
    for (int v : mesh.Triangles[t])
    {
      vertexTriangle.emplace_back(v, t);
    }
  }
  this->VertexTriangles = CompressedRowsFromPairs(this->NumPoints, vertexTriangle, true);

  std::vector<std::pair<int, int>> vertexVertex;
  vertexVertex.reserve(2 * this->EdgeVertices.size());
  for (const auto& e : this->EdgeVertices)
  {
    vertexVertex.emplace_back(e[0], e[1]);
    vertexVertex.emplace_back(e[1], e[0]);
  }
  this->VertexNeighbors = CompressedRowsFromPairs(this->NumPoints, vertexVertex, true);

  std::vector<std::pair<int, int>> triangleTriangle;
  triangleTriangle.reserve(3 * static_cast<size_t>(nt));
  for (int e = 0; e < this->NumberOfEdges(); ++e)
  {
    for (const int* a = this->EdgeTriangles.RowBegin(e); a != this->EdgeTriangles.RowEnd(e); ++a)
    {
      for (const int* b = this->EdgeTriangles.RowBegin(e); b != this->EdgeTriangles.RowEnd(e); ++b)
      {
        if (*a != *b)
        {
          triangleTriangle.emplace_back(*a, *b);
        }
      }
    }
  }
  this->TriangleEdgeNeighbors = CompressedRowsFromPairs(nt, triangleTriangle, true);
}

namespace
{
// Rows 0..n−1, built in parallel blocks of rows and laid end to end in block order: the same rows on any number
// of threads. appendRow(r, scratch, indices) appends row r to `indices`; each block has its own `scratch`, a copy
// of `initial`.
template <typename Scratch, typename AppendRow>
CompressedRows RowsInBlocks(int n, const Scratch& initial, const AppendRow& appendRow)
{
  constexpr int BlockRows = 4096;
  const int blocks = (n + BlockRows - 1) / BlockRows;
  std::vector<CompressedRows> parts(blocks);
  ParallelFor(blocks, [&](int block) {
    Scratch scratch = initial;
    CompressedRows& part = parts[block];
    for (int r = block * BlockRows; r < std::min(n, (block + 1) * BlockRows); ++r)
    {
      appendRow(r, scratch, part.Indices);
      part.Offsets.push_back(static_cast<int>(part.Indices.size()));
    }
  });
  CompressedRows rows;
  rows.Offsets.reserve(n + 1);
  for (const CompressedRows& part : parts)
  {
    const int base = static_cast<int>(rows.Indices.size());
    for (int r = 0; r < part.NumberOfRows(); ++r)
    {
      rows.Offsets.push_back(base + part.Offsets[r + 1]);
    }
    rows.Indices.insert(rows.Indices.end(), part.Indices.begin(), part.Indices.end());
  }
  return rows;
}
} // namespace

CompressedRows RingNeighborhoods(const CompressedRows& adjacency, int omega)
{
  const int n = adjacency.NumberOfRows();
  // A stamp per element avoids clearing a visited array for every row.
  struct Scratch
  {
    std::vector<int> Stamp, Ring, Next;
  };
  return RowsInBlocks(n, Scratch{ std::vector<int>(n, -1), {}, {} },
    [&](int r, Scratch& scratch, std::vector<int>& indices) {
      std::vector<int>& ring = scratch.Ring;
      std::vector<int>& next = scratch.Next;
      ring.assign(1, r);
      scratch.Stamp[r] = r;
      indices.push_back(r);
      for (int k = 1; k <= omega && !ring.empty(); ++k)
      {
        next.clear();
        for (int x : ring)
        {
          for (const int* y = adjacency.RowBegin(x); y != adjacency.RowEnd(x); ++y)
          {
            if (scratch.Stamp[*y] != r)
            {
              scratch.Stamp[*y] = r;
              next.push_back(*y);
            }
          }
        }
        std::sort(next.begin(), next.end());
        indices.insert(indices.end(), next.begin(), next.end());
        ring.swap(next);
      }
    });
}

CompressedRows MeshTopology::VertexRings(int omega) const
{
  return RingNeighborhoods(this->VertexNeighbors, omega);
}

CompressedRows MeshTopology::TriangleRings(int omega) const
{
  // Triangle u is k vertex-sharing steps from t exactly when the nearest of their corners are k − 1 edges apart (a
  // step crosses a triangle, whose corners are joined by edges): a breadth-first search over the vertices from t's
  // corners, ω − 1 edges deep, puts each triangle around a vertex of depth j at ring j + 1 or nearer.
  const int nt = this->NumberOfTriangles();
  struct Scratch
  {
    std::vector<int> VertexStamp, TriangleStamp, Frontier, Next, Ring;
  };
  Scratch initial;
  initial.VertexStamp.assign(this->NumPoints, -1);
  initial.TriangleStamp.assign(nt, -1);
  return RowsInBlocks(nt, initial, [&](int t, Scratch& scratch, std::vector<int>& indices) {
    // Its corners: the ends of one of its edges and the end of a second edge that is not on the first.
    const std::array<int, 2>& a = this->EdgeVertices[this->TriangleEdgeIds[t][0]];
    const std::array<int, 2>& b = this->EdgeVertices[this->TriangleEdgeIds[t][1]];
    const int third = b[0] != a[0] && b[0] != a[1] ? b[0] : b[1];
    scratch.Frontier.clear();
    for (int v : { a[0], a[1], third })
    {
      scratch.VertexStamp[v] = t;
      scratch.Frontier.push_back(v);
    }
    scratch.TriangleStamp[t] = t;
    indices.push_back(t);
    // Appends to `out` the entries of the frontier vertices' rows that `stamp` has not seen for t.
    auto gather = [&](const CompressedRows& rows, std::vector<int>& stamp, std::vector<int>& out) {
      out.clear();
      for (int v : scratch.Frontier)
      {
        for (const int* x = rows.RowBegin(v); x != rows.RowEnd(v); ++x)
        {
          if (stamp[*x] != t)
          {
            stamp[*x] = t;
            out.push_back(*x);
          }
        }
      }
    };
    for (int ring = 1; ring <= omega && !scratch.Frontier.empty(); ++ring)
    {
      gather(this->VertexTriangles, scratch.TriangleStamp, scratch.Ring);
      std::sort(scratch.Ring.begin(), scratch.Ring.end());
      indices.insert(indices.end(), scratch.Ring.begin(), scratch.Ring.end());
      if (ring < omega)
      {
        gather(this->VertexNeighbors, scratch.VertexStamp, scratch.Next);
        scratch.Frontier.swap(scratch.Next);
      }
    }
  });
}

double BoundingBoxDiagonal(const std::vector<Vec3>& points)
{
  if (points.empty())
  {
    return 0.0;
  }
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points)
  {
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = std::min(lo[c], p[c]);
      hi[c] = std::max(hi[c], p[c]);
    }
  }
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
    (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

double TriangleArea(const TriangleMesh& mesh, int t)
{
  const Vec3& a = mesh.Points[mesh.Triangles[t][0]];
  const Vec3& b = mesh.Points[mesh.Triangles[t][1]];
  const Vec3& c = mesh.Points[mesh.Triangles[t][2]];
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
    u[0] * v[1] - u[1] * v[0] };
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

std::vector<int> TriangleMajority(const TriangleMesh& mesh, const std::vector<int>& vertexLabels)
{
  std::vector<int> result(mesh.NumberOfTriangles());
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const int a = vertexLabels[mesh.Triangles[t][0]];
    const int b = vertexLabels[mesh.Triangles[t][1]];
    const int c = vertexLabels[mesh.Triangles[t][2]];
    result[t] = (a == b || a == c) ? a : (b == c ? b : std::min({ a, b, c }));
  }
  return result;
}

double SignedVolume(const TriangleMesh& mesh)
{
  // Relative to the first point, so that far-from-origin models keep their precision.
  if (mesh.Points.empty())
  {
    return 0.0;
  }
  const Vec3& o = mesh.Points[0];
  double volume = 0.0;
  for (const Triangle& t : mesh.Triangles)
  {
    const Vec3& a = mesh.Points[t[0]];
    const Vec3& b = mesh.Points[t[1]];
    const Vec3& c = mesh.Points[t[2]];
    const double u[3] = { a[0] - o[0], a[1] - o[1], a[2] - o[2] };
    const double v[3] = { b[0] - o[0], b[1] - o[1], b[2] - o[2] };
    const double w[3] = { c[0] - o[0], c[1] - o[1], c[2] - o[2] };
    volume += u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
      u[2] * (v[0] * w[1] - v[1] * w[0]);
  }
  return volume / 6.0;
}

} // namespace polycubehex
