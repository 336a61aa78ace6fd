/**
 * @file TriangleMesh.h
 * @brief Plain-array triangle mesh and its adjacency: the data every PolycubeHex algorithm works on.
 *
 * No VTK type appears here (the Topology ToolKit's split): the VTK filters convert a vtkPolyData into a
 * TriangleMesh, call the algorithms of Filters/Core, and wrap the results.
 *
 * Preconditions of MeshTopology: every triangle has three valid, pairwise distinct point indices. Everything
 * else (boundaries, non-manifold edges, several components) is allowed here and is what SurfaceCheck reports.
 */
#ifndef PolycubeHex_TriangleMesh_h
#define PolycubeHex_TriangleMesh_h

#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace polycubehex
{

using Vec3 = std::array<double, 3>;
using Triangle = std::array<int, 3>;

/// Points and counter-clockwise (outward, once checked) triangles.
struct TriangleMesh
{
  std::vector<Vec3> Points;
  std::vector<Triangle> Triangles;

  int NumberOfPoints() const { return static_cast<int>(this->Points.size()); }
  int NumberOfTriangles() const { return static_cast<int>(this->Triangles.size()); }
};

/// Compressed rows: row r holds Indices[Offsets[r] .. Offsets[r+1]).
struct CompressedRows
{
  std::vector<int> Offsets{ 0 };
  std::vector<int> Indices;

  int NumberOfRows() const { return static_cast<int>(this->Offsets.size()) - 1; }
  int RowSize(int r) const { return this->Offsets[r + 1] - this->Offsets[r]; }
  const int* RowBegin(int r) const { return this->Indices.data() + this->Offsets[r]; }
  const int* RowEnd(int r) const { return this->Indices.data() + this->Offsets[r + 1]; }
};

/// Compressed rows from (row, value) pairs: row r holds the values of its pairs in increasing order (once each when
/// `unique`).
CompressedRows CompressedRowsFromPairs(int numberOfRows, const std::vector<std::pair<int, int>>& pairs, bool unique);

/// The transpose of `rows`, whose indices are in [0, numberOfColumns): row c holds every r whose row holds c, in
/// increasing order, as often as r's row holds c.
CompressedRows TransposedRows(const CompressedRows& rows, int numberOfColumns);

/**
 * Edges and incidences of a triangle mesh. Edge e joins EdgeVertices[e][0] < EdgeVertices[e][1];
 * triangle t's edge k is opposite to its vertex k, i.e. it joins vertices (k+1)%3 and (k+2)%3.
 * Every list is sorted, so that the same mesh always gives the same topology.
 */
class MeshTopology
{
public:
  explicit MeshTopology(const TriangleMesh& mesh);

  int NumberOfPoints() const { return this->NumPoints; }
  int NumberOfEdges() const { return static_cast<int>(this->EdgeVertices.size()); }
  int NumberOfTriangles() const { return static_cast<int>(this->TriangleEdgeIds.size()); }

  const std::vector<std::array<int, 2>>& GetEdgeVertices() const { return this->EdgeVertices; }
  const std::vector<std::array<int, 3>>& GetTriangleEdges() const { return this->TriangleEdgeIds; }
  /// Triangles using each edge (one on a boundary, two on a manifold edge, more on a non-manifold one).
  const CompressedRows& GetEdgeTriangles() const { return this->EdgeTriangles; }
  /// Triangles using each vertex, sorted.
  const CompressedRows& GetVertexTriangles() const { return this->VertexTriangles; }
  /// Vertices joined to each vertex by an edge, sorted.
  const CompressedRows& GetVertexNeighbors() const { return this->VertexNeighbors; }
  /// Triangles sharing an edge with each triangle, sorted (three on a closed manifold).
  const CompressedRows& GetTriangleEdgeNeighbors() const { return this->TriangleEdgeNeighbors; }

  /**
   * ω-ring vertex neighbourhoods N_ω(v): the vertex itself, then every vertex reachable by at most ω edges.
   * Each row lists ring 0 (the vertex), then ring 1, ..., ring ω, each ring sorted by index.
   * Used by the boundary-enhanced terms of the CVT (paper Eq. 1-2), which normalize by the row size.
   */
  CompressedRows VertexRings(int omega) const;

  /**
   * ω-ring triangle neighbourhoods N_ω(T): the triangle itself, then ring by ring the triangles sharing a
   * vertex with the previous ring (the authors' definition, ALGORITHMS.md §3), each ring sorted by index.
   */
  CompressedRows TriangleRings(int omega) const;

private:
  int NumPoints = 0;
  std::vector<std::array<int, 2>> EdgeVertices;
  std::vector<std::array<int, 3>> TriangleEdgeIds;
  CompressedRows EdgeTriangles;
  CompressedRows VertexTriangles;
  CompressedRows VertexNeighbors;
  CompressedRows TriangleEdgeNeighbors;
};

/// Breadth-first rings over any adjacency: row r of the result lists r, then its rings 1..omega.
CompressedRows RingNeighborhoods(const CompressedRows& adjacency, int omega);

/// Euclidean distance between two points.
inline double Distance(const Vec3& a, const Vec3& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/// Axis-aligned bounding-box diagonal of the points (0 for fewer than two distinct points).
double BoundingBoxDiagonal(const std::vector<Vec3>& points);

/// Area of triangle t.
double TriangleArea(const TriangleMesh& mesh, int t);

/// Label of each triangle from its vertices' labels: the one at least two share, else the smallest.
std::vector<int> TriangleMajority(const TriangleMesh& mesh, const std::vector<int>& vertexLabels);

/// Signed enclosed volume (divergence theorem); positive for a closed outward-oriented surface.
double SignedVolume(const TriangleMesh& mesh);

} // namespace polycubehex

#endif
