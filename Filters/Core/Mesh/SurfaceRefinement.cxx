#include "Mesh/SurfaceRefinement.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>

namespace polycubehex
{

namespace
{
// Per triangle, the fraction of the area that it and its `rings` rings cover.
std::vector<double> RingAreaFractions(const TriangleMesh& mesh, const MeshTopology& topology, int rings)
{
  const int nt = mesh.NumberOfTriangles();
  std::vector<double> area(nt);
  double total = 0.0;
  for (int t = 0; t < nt; ++t)
  {
    area[t] = TriangleArea(mesh, t);
    total += area[t];
  }
  const CompressedRows neighbourhoods = topology.TriangleRings(rings);
  std::vector<double> fraction(nt, 0.0);
  for (int t = 0; t < nt && total > 0.0; ++t)
  {
    double sum = 0.0;
    for (const int* u = neighbourhoods.RowBegin(t); u != neighbourhoods.RowEnd(t); ++u)
    {
      sum += area[*u];
    }
    fraction[t] = sum / total;
  }
  return fraction;
}

// Where the midpoint of points p and q lies: half of each one's combination, equal input points merged.
std::vector<std::pair<int, double>> MidpointSource(const RefinedSurface& s, int p, int q)
{
  std::vector<std::pair<int, double>> terms;
  for (int end : { p, q })
  {
    for (const std::pair<int, double>& term : s.Sources[end])
    {
      terms.emplace_back(term.first, 0.5 * term.second);
    }
  }
  std::sort(terms.begin(), terms.end());
  std::vector<std::pair<int, double>> merged;
  for (const std::pair<int, double>& term : terms)
  {
    if (!merged.empty() && merged.back().first == term.first)
    {
      merged.back().second += term.second;
    }
    else
    {
      merged.push_back(term);
    }
  }
  return merged;
}

Eigen::Vector3d At(const Vec3& p)
{
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

// The angle at p of the triangle p, q, r.
double Angle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r)
{
  const Eigen::Vector3d u = q - p, v = r - p;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}
} // namespace

int FlipCoplanarEdges(TriangleMesh& mesh)
{
  constexpr double Coplanar = 1e-12;     // 1 − cos of the largest angle between the two triangles' normals
  constexpr double NotCocircular = 1e-9; // radians above π that the opposite angles must sum to
  int flips = 0;
  for (bool flipped = true; flipped;)
  {
    flipped = false;
    const MeshTopology topology(mesh);
    const CompressedRows& neighbours = topology.GetVertexNeighbors();
    const std::vector<std::array<int, 3>>& triangleEdges = topology.GetTriangleEdges();
    const CompressedRows& edgeTriangles = topology.GetEdgeTriangles();
    // A pass flips each triangle at most once, edges in index order; the next pass sees the new edges.
    std::vector<char> touched(mesh.NumberOfTriangles(), 0);
    std::set<std::pair<int, int>> created;
    for (int e = 0; e < topology.NumberOfEdges(); ++e)
    {
      if (edgeTriangles.RowSize(e) != 2)
      {
        continue;
      }
      const int t1 = edgeTriangles.RowBegin(e)[0], t2 = edgeTriangles.RowBegin(e)[1];
      if (touched[t1] || touched[t2])
      {
        continue;
      }
      const int k1 = static_cast<int>(std::find(triangleEdges[t1].begin(), triangleEdges[t1].end(), e) - triangleEdges[t1].begin());
      const int k2 = static_cast<int>(std::find(triangleEdges[t2].begin(), triangleEdges[t2].end(), e) - triangleEdges[t2].begin());
      // t1 = (a, x, y) counter-clockwise, with x–y the shared edge; t2 = (b, y, x).
      const int a = mesh.Triangles[t1][k1], x = mesh.Triangles[t1][(k1 + 1) % 3], y = mesh.Triangles[t1][(k1 + 2) % 3];
      const int b = mesh.Triangles[t2][k2];
      if (a == b || std::binary_search(neighbours.RowBegin(a), neighbours.RowEnd(a), b) ||
        created.count({ std::min(a, b), std::max(a, b) }))
      {
        continue;
      }
      const Eigen::Vector3d pa = At(mesh.Points[a]), pb = At(mesh.Points[b]);
      const Eigen::Vector3d px = At(mesh.Points[x]), py = At(mesh.Points[y]);
      const Eigen::Vector3d n1 = (px - pa).cross(py - pa).normalized();
      const Eigen::Vector3d n2 = (py - pb).cross(px - pb).normalized();
      if (n1.dot(n2) < 1.0 - Coplanar || Angle(pa, px, py) + Angle(pb, py, px) <= std::acos(-1.0) + NotCocircular)
      {
        continue;
      }
      // The quad a, x, b, y must be convex for the new triangles (a, x, b) and (a, b, y) to keep the orientation.
      if ((px - pa).cross(pb - pa).dot(n1) <= 0.0 || (pb - pa).cross(py - pa).dot(n1) <= 0.0)
      {
        continue;
      }
      mesh.Triangles[t1] = { a, x, b };
      mesh.Triangles[t2] = { a, b, y };
      touched[t1] = touched[t2] = 1;
      created.insert({ std::min(a, b), std::max(a, b) });
      ++flips;
      flipped = true;
    }
  }
  return flips;
}

double LargestRingAreaFraction(const TriangleMesh& mesh, const MeshTopology& topology, int rings)
{
  const std::vector<double> fraction = RingAreaFractions(mesh, topology, rings);
  return fraction.empty() ? 0.0 : *std::max_element(fraction.begin(), fraction.end());
}

bool RingsAreLocal(const TriangleMesh& mesh, const MeshTopology& topology, double maximumFraction)
{
  static_assert(RefinementRings == 2, "the bound below is that of two rings");
  std::vector<double> star(mesh.NumberOfPoints(), 0.0);
  double total = 0.0;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const double area = TriangleArea(mesh, t);
    total += area;
    for (int v : mesh.Triangles[t])
    {
      star[v] += area;
    }
  }
  // Per vertex, the area of the stars of it and its neighbours; a triangle's two-ring is within its corners' sum.
  const CompressedRows& neighbours = topology.GetVertexNeighbors();
  std::vector<double> around(mesh.NumberOfPoints(), 0.0);
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    around[v] = star[v];
    for (const int* w = neighbours.RowBegin(v); w != neighbours.RowEnd(v); ++w)
    {
      around[v] += star[*w];
    }
  }
  bool bounded = true;
  for (int t = 0; t < mesh.NumberOfTriangles() && bounded; ++t)
  {
    const Triangle& c = mesh.Triangles[t];
    bounded = around[c[0]] + around[c[1]] + around[c[2]] <= maximumFraction * total;
  }
  return bounded || LargestRingAreaFraction(mesh, topology) <= maximumFraction;
}

RefinedSurface RefineToLocalRings(const TriangleMesh& mesh, const MeshTopology& topology, double maximumFraction,
  int maxRounds, int maxTriangles)
{
  RefinedSurface s;
  s.Mesh = mesh;
  s.Sources.resize(mesh.NumberOfPoints());
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    s.Sources[v] = { { v, 1.0 } };
  }
  s.SourceTriangle.resize(mesh.NumberOfTriangles());
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    s.SourceTriangle[t] = t;
  }
  std::unique_ptr<MeshTopology> own;
  const MeshTopology* current = &topology;
  for (int round = 0;; ++round)
  {
    const std::vector<double> fraction = RingAreaFractions(s.Mesh, *current, RefinementRings);
    const double largest = fraction.empty() ? 0.0 : *std::max_element(fraction.begin(), fraction.end());
    if (round == 0)
    {
      s.LargestFractionBefore = largest;
    }
    s.LargestFractionAfter = largest;
    // A fraction of 1 or more never refines, though rounding may put a whole-surface ring a little above 1.
    if (largest <= maximumFraction || maximumFraction >= 1.0 || round == maxRounds)
    {
      break;
    }
    const int nt = s.Mesh.NumberOfTriangles();
    const std::vector<std::array<int, 3>>& triangleEdges = current->GetTriangleEdges();
    const std::vector<std::array<int, 2>>& edgeVertices = current->GetEdgeVertices();
    // Every edge of a triangle whose rings cover too much is split; its neighbours follow conformingly.
    std::vector<int> midpoint(current->NumberOfEdges(), -1);
    for (int t = 0; t < nt; ++t)
    {
      if (fraction[t] > maximumFraction)
      {
        for (int e : triangleEdges[t])
        {
          midpoint[e] = 0;
        }
      }
    }
    long long children = 0;
    for (int t = 0; t < nt; ++t)
    {
      int split = 0;
      for (int e : triangleEdges[t])
      {
        split += midpoint[e] >= 0 ? 1 : 0;
      }
      children += 1 + split;
    }
    if (children > maxTriangles)
    {
      break;
    }
    RefinedSurface next;
    next.Mesh.Points = s.Mesh.Points;
    next.Sources = s.Sources;
    for (int e = 0; e < current->NumberOfEdges(); ++e)
    {
      if (midpoint[e] < 0)
      {
        continue;
      }
      const int p = edgeVertices[e][0], q = edgeVertices[e][1];
      midpoint[e] = next.Mesh.NumberOfPoints();
      const Vec3& a = s.Mesh.Points[p];
      const Vec3& b = s.Mesh.Points[q];
      next.Mesh.Points.push_back({ 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) });
      next.Sources.push_back(MidpointSource(s, p, q));
    }
    next.Mesh.Triangles.reserve(static_cast<size_t>(children));
    next.SourceTriangle.reserve(static_cast<size_t>(children));
    for (int t = 0; t < nt; ++t)
    {
      const Triangle& v = s.Mesh.Triangles[t];
      // m[k]: the midpoint of edge k, opposite corner k (MeshTopology), or −1.
      int m[3], split = 0;
      for (int k = 0; k < 3; ++k)
      {
        m[k] = midpoint[triangleEdges[t][k]];
        split += m[k] >= 0 ? 1 : 0;
      }
      auto emit = [&](int a, int b, int c) {
        next.Mesh.Triangles.push_back({ a, b, c });
        next.SourceTriangle.push_back(s.SourceTriangle[t]);
      };
      if (split == 0)
      {
        emit(v[0], v[1], v[2]);
      }
      else if (split == 3)
      {
        emit(v[0], m[2], m[1]);
        emit(m[2], v[1], m[0]);
        emit(m[1], m[0], v[2]);
        emit(m[2], m[0], m[1]);
      }
      else if (split == 1)
      {
        const int k = m[0] >= 0 ? 0 : m[1] >= 0 ? 1 : 2; // the split edge joins corners k + 1 and k + 2
        emit(v[k], v[(k + 1) % 3], m[k]);
        emit(v[k], m[k], v[(k + 2) % 3]);
      }
      else
      {
        const int k = m[0] < 0 ? 0 : m[1] < 0 ? 1 : 2; // the edge left whole joins b and c
        const int a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3];
        const int mb = m[(k + 1) % 3], mc = m[(k + 2) % 3]; // on c–a and on a–b
        emit(a, mc, mb);
        // The quad mc, b, c, mb along its shorter diagonal.
        if (Distance(next.Mesh.Points[mc], next.Mesh.Points[c]) <= Distance(next.Mesh.Points[b], next.Mesh.Points[mb]))
        {
          emit(mc, b, c);
          emit(mc, c, mb);
        }
        else
        {
          emit(mc, b, mb);
          emit(b, c, mb);
        }
      }
    }
    next.Flips = s.Flips + FlipCoplanarEdges(next.Mesh);
    next.Rounds = round + 1;
    next.LargestFractionBefore = s.LargestFractionBefore;
    s = std::move(next);
    own = std::make_unique<MeshTopology>(s.Mesh);
    current = own.get();
  }
  return s;
}

} // namespace polycubehex
