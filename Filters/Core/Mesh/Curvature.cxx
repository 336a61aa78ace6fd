#include "Mesh/Curvature.h"

#include "Common/UnionFind.h"

#include <Eigen/Dense>

#include <cmath>

namespace polycubehex
{

namespace
{
Eigen::Vector3d V3(const Vec3& a)
{
  return Eigen::Vector3d(a[0], a[1], a[2]);
}
Vec3 ToVec3(const Eigen::Vector3d& a)
{
  return { a[0], a[1], a[2] };
}
} // namespace

std::vector<Vec3> TriangleNormals(const TriangleMesh& mesh)
{
  std::vector<Vec3> normals(mesh.NumberOfTriangles());
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const Triangle& tri = mesh.Triangles[t];
    const Eigen::Vector3d n =
      (V3(mesh.Points[tri[1]]) - V3(mesh.Points[tri[0]])).cross(V3(mesh.Points[tri[2]]) - V3(mesh.Points[tri[0]]));
    normals[t] = ToVec3(n.normalized());
  }
  return normals;
}

std::vector<Vec3> VertexNormals(const TriangleMesh& mesh)
{
  // Max's weights (1999, "Weights for computing vertex normals from facet normals"): each corner adds
  // (a × b) / (|a|² |b|²) for its edges a, b. They are exact when the vertex and its neighbours lie on a sphere,
  // which is what makes the fitted tensors exact there (see the header).
  std::vector<Eigen::Vector3d> sum(mesh.NumberOfPoints(), Eigen::Vector3d::Zero());
  for (const Triangle& tri : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector3d p = V3(mesh.Points[tri[k]]);
      const Eigen::Vector3d a = V3(mesh.Points[tri[(k + 1) % 3]]) - p;
      const Eigen::Vector3d b = V3(mesh.Points[tri[(k + 2) % 3]]) - p;
      sum[tri[k]] += a.cross(b) / (a.squaredNorm() * b.squaredNorm());
    }
  }
  std::vector<Vec3> normals(mesh.NumberOfPoints());
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    normals[v] = ToVec3(sum[v].normalized());
  }
  return normals;
}

TriangleFrame ComputeTriangleFrame(const TriangleMesh& mesh, int t)
{
  const Triangle& tri = mesh.Triangles[t];
  const Eigen::Vector3d p0 = V3(mesh.Points[tri[0]]);
  const Eigen::Vector3d e01 = V3(mesh.Points[tri[1]]) - p0;
  const Eigen::Vector3d n = e01.cross(V3(mesh.Points[tri[2]]) - p0).normalized();
  const Eigen::Vector3d u = e01.normalized();
  TriangleFrame frame;
  frame.U = ToVec3(u);
  frame.N = ToVec3(n);
  frame.V = ToVec3(n.cross(u));
  return frame;
}

PrincipalCurvatures Principal(const Tensor2& s)
{
  const double mean = 0.5 * (s.A + s.C);
  const double radius = std::sqrt(0.25 * (s.A - s.C) * (s.A - s.C) + s.B * s.B);
  PrincipalCurvatures k;
  k.K1 = mean + radius;
  k.K2 = mean - radius;
  k.Angle = 0.5 * std::atan2(2.0 * s.B, s.A - s.C);
  return k;
}

std::vector<Tensor2> SecondFundamentalForms(const TriangleMesh& mesh, const std::vector<Vec3>& vertexNormals)
{
  std::vector<Tensor2> forms(mesh.NumberOfTriangles());
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const Triangle& tri = mesh.Triangles[t];
    const TriangleFrame frame = ComputeTriangleFrame(mesh, t);
    const Eigen::Vector3d u = V3(frame.U), v = V3(frame.V);
    // Unknowns (A, B, C); per edge two equations: A eu + B ev = dnu, B eu + C ev = dnv.
    Eigen::Matrix<double, 6, 3> system = Eigen::Matrix<double, 6, 3>::Zero();
    Eigen::Matrix<double, 6, 1> rhs;
    for (int k = 0; k < 3; ++k)
    {
      const int a = tri[(k + 1) % 3], b = tri[(k + 2) % 3];
      const Eigen::Vector3d e = V3(mesh.Points[b]) - V3(mesh.Points[a]);
      const Eigen::Vector3d dn = V3(vertexNormals[b]) - V3(vertexNormals[a]);
      const double eu = e.dot(u), ev = e.dot(v);
      system.row(2 * k) << eu, ev, 0.0;
      system.row(2 * k + 1) << 0.0, eu, ev;
      rhs(2 * k) = dn.dot(u);
      rhs(2 * k + 1) = dn.dot(v);
    }
    const Eigen::Vector3d x = (system.transpose() * system).ldlt().solve(system.transpose() * rhs);
    forms[t] = { x[0], x[1], x[2] };
  }
  return forms;
}

namespace
{
constexpr double DegreesToRadians = 3.14159265358979323846 / 180.0;

// Per edge, the cosine of the angle between its two triangles' normals (1 where it has not exactly two).
std::vector<double> EdgeTurnCosines(const TriangleMesh& mesh, const MeshTopology& topology)
{
  const std::vector<Vec3> normals = TriangleNormals(mesh);
  const CompressedRows& edgeTriangles = topology.GetEdgeTriangles();
  std::vector<double> cosines(topology.NumberOfEdges(), 1.0);
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (edgeTriangles.RowSize(e) == 2)
    {
      const Vec3& n1 = normals[edgeTriangles.RowBegin(e)[0]];
      const Vec3& n2 = normals[edgeTriangles.RowBegin(e)[1]];
      cosines[e] = n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2];
    }
  }
  return cosines;
}

std::vector<int> EdgesTurningBeyond(const std::vector<double>& cosines, double degrees)
{
  const double cosine = std::cos(degrees * DegreesToRadians);
  std::vector<int> creases;
  for (int e = 0; e < static_cast<int>(cosines.size()); ++e)
  {
    if (cosines[e] < cosine)
    {
      creases.push_back(e);
    }
  }
  return creases;
}
} // namespace

std::vector<int> CreaseEdges(const TriangleMesh& mesh, const MeshTopology& topology, double degrees)
{
  return EdgesTurningBeyond(EdgeTurnCosines(mesh, topology), degrees);
}

std::vector<int> FeatureCreases(
  const TriangleMesh& mesh, const MeshTopology& topology, double degrees, double minimumLength)
{
  const std::vector<double> cosines = EdgeTurnCosines(mesh, topology);
  const std::vector<int> creaseEdges = EdgesTurningBeyond(cosines, degrees);
  UnionFind sets(mesh.NumberOfPoints());
  for (int e : creaseEdges)
  {
    sets.Join(topology.GetEdgeVertices()[e][0], topology.GetEdgeVertices()[e][1]);
  }
  // Triangles coplanar with one of their edge neighbours.
  const double coplanar = std::cos(1.0 * DegreesToRadians);
  const CompressedRows& edgeTriangles = topology.GetEdgeTriangles();
  std::vector<char> planar(mesh.NumberOfTriangles(), 0);
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (edgeTriangles.RowSize(e) == 2 && cosines[e] > coplanar)
    {
      planar[edgeTriangles.RowBegin(e)[0]] = planar[edgeTriangles.RowBegin(e)[1]] = 1;
    }
  }
  std::vector<double> length(mesh.NumberOfPoints(), 0.0);
  std::vector<int> edges(mesh.NumberOfPoints(), 0), beside(mesh.NumberOfPoints(), 0);
  for (int e : creaseEdges)
  {
    const std::array<int, 2>& ends = topology.GetEdgeVertices()[e];
    const int set = sets.Find(ends[0]);
    length[set] += Distance(mesh.Points[ends[0]], mesh.Points[ends[1]]);
    ++edges[set];
    bool planarBeside = false;
    for (const int* t = edgeTriangles.RowBegin(e); t != edgeTriangles.RowEnd(e); ++t)
    {
      planarBeside = planarBeside || planar[*t];
    }
    beside[set] += planarBeside;
  }
  std::vector<int> features;
  for (int e : creaseEdges)
  {
    const int set = sets.Find(topology.GetEdgeVertices()[e][0]);
    if (length[set] >= minimumLength && 2 * beside[set] >= edges[set])
    {
      features.push_back(e);
    }
  }
  return features;
}

} // namespace polycubehex
