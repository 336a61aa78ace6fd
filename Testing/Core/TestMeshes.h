// Small meshes with known answers for the core tests.
#ifndef PolycubeHex_TestMeshes_h
#define PolycubeHex_TestMeshes_h

#include "Mesh/TriangleMesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace testmeshes
{
using polycubehex::TriangleMesh;

/// Regular icosahedron (12 vertices of valence 5, 30 edges, 20 triangles), outward, circumradius 1.
inline TriangleMesh Icosahedron()
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const double s = 1.0 / std::sqrt(1.0 + t * t);
  TriangleMesh m;
  m.Points = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t }, { 0, 1, t },
    { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
  for (auto& p : m.Points)
  {
    for (double& c : p)
    {
      c *= s;
    }
  }
  m.Triangles = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 },
    { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 },
    { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  return m;
}

/// Icosahedron subdivided `levels` times (each triangle into four), projected onto the sphere of `radius`:
/// 10 * 4^levels + 2 vertices.
inline TriangleMesh Icosphere(int levels, double radius = 1.0)
{
  TriangleMesh m = Icosahedron();
  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<int, int>, int> midpoint;
    auto middle = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto found = midpoint.find(key);
      if (found != midpoint.end())
      {
        return found->second;
      }
      polycubehex::Vec3 p;
      for (int c = 0; c < 3; ++c)
      {
        p[c] = 0.5 * (m.Points[a][c] + m.Points[b][c]);
      }
      m.Points.push_back(p);
      midpoint[key] = m.NumberOfPoints() - 1;
      return m.NumberOfPoints() - 1;
    };
    std::vector<polycubehex::Triangle> finer;
    for (const auto& t : m.Triangles)
    {
      const int ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
      finer.push_back({ t[0], ab, ca });
      finer.push_back({ t[1], bc, ab });
      finer.push_back({ t[2], ca, bc });
      finer.push_back({ ab, bc, ca });
    }
    m.Triangles = finer;
  }
  for (auto& p : m.Points)
  {
    const double norm = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (double& c : p)
    {
      c *= radius / norm;
    }
  }
  return m;
}

/// Open cylinder of `radius` along z, n around by m along, height h: a grid of quads cut along one diagonal,
/// so that every inner vertex's neighbourhood is symmetric under the half turn about its normal.
inline TriangleMesh Cylinder(int n, int m, double radius, double height)
{
  TriangleMesh mesh;
  const double pi = std::acos(-1.0);
  for (int j = 0; j <= m; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double u = 2 * pi * i / n;
      mesh.Points.push_back({ radius * std::cos(u), radius * std::sin(u), height * j / m });
    }
  }
  for (int j = 0; j < m; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const int a = j * n + i, b = j * n + (i + 1) % n, c = (j + 1) * n + (i + 1) % n, d = (j + 1) * n + i;
      mesh.Triangles.push_back({ a, b, c });
      mesh.Triangles.push_back({ a, c, d });
    }
  }
  return mesh;
}

/// Closed cone along +x: the base, a disc of `radius` at x = 0, and the side up to the apex at x = height, each
/// with m rings of n vertices (the base's centre and the apex besides), outward. With `warp` > 0 the vertices
/// crowd towards azimuth 0 (u + warp · sin u for u evenly spaced), as on a tessellation that is not symmetric.
inline TriangleMesh Cone(int n, int m, double radius, double height, double warp = 0.0)
{
  TriangleMesh mesh;
  const double pi = std::acos(-1.0);
  auto ring = [&](double x, double r) {
    const int first = static_cast<int>(mesh.Points.size());
    for (int i = 0; i < n; ++i)
    {
      const double even = 2 * pi * i / n, u = even - warp * std::sin(even);
      mesh.Points.push_back({ x, r * std::cos(u), r * std::sin(u) });
    }
    return first;
  };
  // Rings from the rim inwards, side (towards the apex) or base (towards the centre); then their tip.
  auto sheet = [&](bool side) {
    std::vector<int> rings{ 0 };
    for (int j = 1; j < m; ++j)
    {
      rings.push_back(ring(side ? height * j / m : 0.0, radius * (m - j) / m));
    }
    const int tip = static_cast<int>(mesh.Points.size());
    mesh.Points.push_back({ side ? height : 0.0, 0.0, 0.0 });
    for (int j = 0; j < m; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const int a = rings[j] + i, b = rings[j] + (i + 1) % n;
        if (j + 1 == m)
        {
          mesh.Triangles.push_back(side ? polycubehex::Triangle{ a, b, tip } : polycubehex::Triangle{ a, tip, b });
          continue;
        }
        const int c = rings[j + 1] + (i + 1) % n, d = rings[j + 1] + i;
        mesh.Triangles.push_back(side ? polycubehex::Triangle{ a, b, c } : polycubehex::Triangle{ a, c, b });
        mesh.Triangles.push_back(side ? polycubehex::Triangle{ a, c, d } : polycubehex::Triangle{ a, d, c });
      }
    }
  };
  ring(0.0, radius);
  sheet(true);
  sheet(false);
  return mesh;
}

/// An n x m grid of `point(u, v)` at u = 2πi/n, v = 2πj/m, periodic in both directions, every quad cut along the
/// same diagonal. With `twisted`, the rows wrap round with v reversed (row n is row 0 read as −v).
template <class Point>
TriangleMesh PeriodicGrid(int n, int m, bool twisted, const Point& point)
{
  TriangleMesh mesh;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      mesh.Points.push_back(point(2 * pi * i / n, 2 * pi * j / m));
    }
  }
  auto index = [&](int i, int j) {
    return i < n ? i * m + j % m : (twisted ? (m - j % m) % m : j % m);
  };
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const int a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
      mesh.Triangles.push_back({ a, b, c });
      mesh.Triangles.push_back({ a, c, d });
    }
  }
  return mesh;
}

/// A Klein bottle (closed, manifold, not orientable): the figure-8 immersion, n steps of v around by m of u
/// across (m odd, so that no two vertices fall on the circle where the immersion meets itself), the grid glued to
/// itself with u reversed where v wraps round ((u, v + 2π) is the point (−u, v)): m edges along that seam are
/// traversed twice the same way, whatever the triangles' windings.
inline TriangleMesh KleinBottle(int n, int m)
{
  return PeriodicGrid(n, m, true, [](double v, double u) {
    const double r = 3.0 + std::cos(v / 2) * std::sin(u) - std::sin(v / 2) * std::sin(2 * u);
    return polycubehex::Vec3{ r * std::cos(v), r * std::sin(v),
      std::sin(v / 2) * std::sin(u) + std::cos(v / 2) * std::sin(2 * u) };
  });
}

/// Torus as an n x m periodic grid, every quad cut along the same diagonal: every vertex has valence 6.
inline TriangleMesh RegularTorus(int n, int m)
{
  return PeriodicGrid(n, m, false, [](double u, double v) {
    return polycubehex::Vec3{ (2 + 0.5 * std::cos(v)) * std::cos(u), (2 + 0.5 * std::cos(v)) * std::sin(u),
      0.5 * std::sin(v) };
  });
}

/// The surface of the box [0, a] x [0, b] x [0, c], every face an n x n grid of quads cut along one diagonal,
/// outward; `labels` gets each triangle's face (0..5 = +X, -X, +Y, -Y, +Z, -Z).
inline TriangleMesh GridBox(int n, double a, double b, double c, std::vector<int>& labels)
{
  TriangleMesh mesh;
  std::map<std::array<int, 3>, int> index; // lattice point -> vertex, so that the faces share their edges
  auto vertex = [&](std::array<int, 3> p) {
    const auto found = index.find(p);
    if (found != index.end())
    {
      return found->second;
    }
    mesh.Points.push_back({ a * p[0] / n, b * p[1] / n, c * p[2] / n });
    return index[p] = static_cast<int>(mesh.Points.size()) - 1;
  };
  labels.clear();
  for (int label = 0; label < 6; ++label)
  {
    const int d = label / 2, d1 = (d + 1) % 3, d2 = (d + 2) % 3;
    const bool positive = label % 2 == 0;
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < n; ++j)
      {
        auto at = [&](int u, int v) {
          std::array<int, 3> p{};
          p[d] = positive ? n : 0;
          p[d1] = u;
          p[d2] = v;
          return vertex(p);
        };
        // (d1, d2, d) is right-handed: counter-clockwise in (d1, d2) faces +d.
        const int q[4] = { at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1) };
        if (positive)
        {
          mesh.Triangles.push_back({ q[0], q[1], q[2] });
          mesh.Triangles.push_back({ q[0], q[2], q[3] });
        }
        else
        {
          mesh.Triangles.push_back({ q[0], q[2], q[1] });
          mesh.Triangles.push_back({ q[0], q[3], q[2] });
        }
        labels.push_back(label);
        labels.push_back(label);
      }
    }
  }
  return mesh;
}

/// Tetrahedron on points (a, b, c, d) of `m`, outward when d lies on the positive side of (a, b, c)'s
/// clockwise order, i.e. for the standard corner tetrahedron below.
inline void AddTetrahedron(TriangleMesh& m, int a, int b, int c, int d)
{
  m.Triangles.push_back({ a, c, b });
  m.Triangles.push_back({ a, b, d });
  m.Triangles.push_back({ b, c, d });
  m.Triangles.push_back({ c, a, d });
}
} // namespace testmeshes

#endif
