// Small meshes with known answers for the core tests.
#ifndef PolycubeHex_TestMeshes_h
#define PolycubeHex_TestMeshes_h

#include "TriangleMesh.h"

#include <cmath>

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

/// Torus as an n x m periodic grid, every quad cut along the same diagonal: every vertex has valence 6.
inline TriangleMesh RegularTorus(int n, int m)
{
  TriangleMesh mesh;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const double u = 2 * pi * i / n, v = 2 * pi * j / m;
      mesh.Points.push_back(
        { (2 + 0.5 * std::cos(v)) * std::cos(u), (2 + 0.5 * std::cos(v)) * std::sin(u), 0.5 * std::sin(v) });
    }
  }
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const int a = i * m + j, b = ((i + 1) % n) * m + j;
      const int c = ((i + 1) % n) * m + (j + 1) % m, d = i * m + (j + 1) % m;
      mesh.Triangles.push_back({ a, b, c });
      mesh.Triangles.push_back({ a, c, d });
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
