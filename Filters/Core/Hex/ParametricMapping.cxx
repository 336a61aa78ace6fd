#include "Hex/ParametricMapping.h"

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace polycubehex
{

Vec3 Evaluate(const TriangleMesh& mesh, const SurfacePoint& point)
{
  Vec3 p{ 0.0, 0.0, 0.0 };
  for (int k = 0; k < 3; ++k)
  {
    const Vec3& q = mesh.Points[mesh.Triangles[point.Triangle][k]];
    for (int c = 0; c < 3; ++c)
    {
      p[c] += point.Barycentric[k] * q[c];
    }
  }
  return p;
}

namespace
{
using PolycubeFace = std::pair<int, int>; // (label, plane)

// The faces each boundary vertex of the grid lies on, from the outward boundary quads; marks map.OnBoundary.
std::vector<std::vector<PolycubeFace>> BoundaryFaces(const HexMesh& grid, ParametricMap& map)
{
  std::vector<int> hexOfQuad;
  const std::vector<Quad> quads = BoundaryQuads(grid, &hexOfQuad);
  std::vector<std::vector<PolycubeFace>> faces(grid.NumberOfPoints());
  for (const Quad& quad : quads)
  {
    const Vec3& a = grid.Points[quad[0]];
    const Vec3& b = grid.Points[quad[1]];
    const Vec3& c = grid.Points[quad[2]];
    const Eigen::Vector3d normal =
      Eigen::Vector3d(b[0] - a[0], b[1] - a[1], b[2] - a[2]).cross(Eigen::Vector3d(c[0] - a[0], c[1] - a[1], c[2] - a[2]));
    int axis = 0;
    normal.cwiseAbs().maxCoeff(&axis);
    const int label = 2 * axis + (normal[axis] > 0 ? 0 : 1);
    const int plane = static_cast<int>(std::lround(a[axis]));
    for (int v : quad)
    {
      map.OnBoundary[v] = 1;
      if (std::find(faces[v].begin(), faces[v].end(), std::make_pair(label, plane)) == faces[v].end())
      {
        faces[v].emplace_back(label, plane);
      }
    }
  }
  return faces;
}

// The triangle of the polycube that holds grid point p best: the largest smallest barycentric coordinate over the
// faces p lies on. @return that coordinate (−infinity when no triangle of those faces has an area).
double LocateOnFaces(const TriangleMesh& input, const std::vector<Vec3>& lattice,
  const std::map<PolycubeFace, std::vector<int>>& byFace, const std::vector<PolycubeFace>& faces, const Vec3& p,
  SurfacePoint& located)
{
  double best = -std::numeric_limits<double>::infinity();
  for (const auto& face : faces)
  {
    auto found = byFace.find(face);
    if (found == byFace.end())
    {
      continue;
    }
    const int d = face.first / 2, d1 = (d + 1) % 3, d2 = (d + 2) % 3;
    for (int t : found->second)
    {
      const Vec3& a = lattice[input.Triangles[t][0]];
      const Vec3& b = lattice[input.Triangles[t][1]];
      const Vec3& c = lattice[input.Triangles[t][2]];
      const double area = (b[d1] - a[d1]) * (c[d2] - a[d2]) - (b[d2] - a[d2]) * (c[d1] - a[d1]);
      if (area == 0.0)
      {
        continue;
      }
      const double wa = ((b[d1] - p[d1]) * (c[d2] - p[d2]) - (b[d2] - p[d2]) * (c[d1] - p[d1])) / area;
      const double wb = ((c[d1] - p[d1]) * (a[d2] - p[d2]) - (c[d2] - p[d2]) * (a[d1] - p[d1])) / area;
      const double wc = 1.0 - wa - wb;
      const double worst = std::min({ wa, wb, wc });
      if (worst > best)
      {
        best = worst;
        located.Triangle = t;
        located.Barycentric = { wa, wb, wc };
      }
    }
  }
  return best;
}

// Harmonic interior: L_ii x_i = Σ_j x_j over grid edges, boundary values moved to the right-hand side.
bool MapInteriorHarmonically(const HexMesh& grid, ParametricMap& map)
{
  const int np = grid.NumberOfPoints();
  std::vector<int> unknown(np, -1);
  int count = 0;
  for (int v = 0; v < np; ++v)
  {
    if (!map.OnBoundary[v])
    {
      unknown[v] = count++;
    }
  }
  if (count == 0)
  {
    return true;
  }
  const CompressedRows neighbours = HexVertexNeighbors(grid);
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(count, 3);
  for (int v = 0; v < np; ++v)
  {
    if (unknown[v] < 0)
    {
      continue;
    }
    triplets.emplace_back(unknown[v], unknown[v], neighbours.RowSize(v));
    for (const int* w = neighbours.RowBegin(v); w != neighbours.RowEnd(v); ++w)
    {
      if (unknown[*w] >= 0)
      {
        triplets.emplace_back(unknown[v], unknown[*w], -1.0);
      }
      else
      {
        for (int c = 0; c < 3; ++c)
        {
          rhs(unknown[v], c) += map.Points[*w][c];
        }
      }
    }
  }
  Eigen::SparseMatrix<double> system(count, count);
  system.setFromTriplets(triplets.begin(), triplets.end());
  // Conjugate gradients: a direct factorization of a 3D grid Laplacian fills in (minutes and gigabytes at half a
  // million hexes); CG needs about as many iterations as the grid is wide, each linear in its size.
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> solver;
  solver.setTolerance(1e-10);
  solver.setMaxIterations(std::max(1000, 10 * static_cast<int>(std::cbrt(static_cast<double>(count))) * 10));
  solver.compute(system);
  Eigen::MatrixXd x(count, 3);
  for (int c = 0; c < 3 && solver.info() == Eigen::Success; ++c)
  {
    x.col(c) = solver.solve(rhs.col(c));
  }
  if (solver.info() != Eigen::Success)
  {
    return false;
  }
  for (int v = 0; v < np; ++v)
  {
    if (unknown[v] >= 0)
    {
      map.Points[v] = { x(unknown[v], 0), x(unknown[v], 1), x(unknown[v], 2) };
    }
  }
  return true;
}
} // namespace

ParametricMap MapToShape(const TriangleMesh& input, const std::vector<Vec3>& lattice, const std::vector<int>& labels,
  const HexMesh& grid, std::string& error)
{
  const int np = grid.NumberOfPoints();
  ParametricMap map;
  map.OnBoundary.assign(np, 0);
  map.Surface.assign(np, SurfacePoint());
  map.Faces.assign(np, 0);
  const std::vector<std::vector<PolycubeFace>> faces = BoundaryFaces(grid, map);
  std::map<PolycubeFace, std::vector<int>> byFace; // polycube triangles by (label, plane)
  for (int t = 0; t < input.NumberOfTriangles(); ++t)
  {
    const int axis = labels[t] / 2;
    byFace[{ labels[t], static_cast<int>(std::lround(lattice[input.Triangles[t][0]][axis])) }].push_back(t);
  }
  map.Points.assign(np, { 0.0, 0.0, 0.0 });
  for (int v = 0; v < np; ++v)
  {
    if (!map.OnBoundary[v])
    {
      continue;
    }
    std::vector<int> axes;
    for (const auto& face : faces[v])
    {
      if (std::find(axes.begin(), axes.end(), face.first / 2) == axes.end())
      {
        axes.push_back(face.first / 2);
      }
    }
    map.Faces[v] = static_cast<int>(axes.size());
    const double best = LocateOnFaces(input, lattice, byFace, faces[v], grid.Points[v], map.Surface[v]);
    if (map.Surface[v].Triangle < 0 || best < -1e-6)
    {
      error = "a boundary vertex of the grid lies on no polycube triangle (at lattice point " +
        std::to_string(grid.Points[v][0]) + ", " + std::to_string(grid.Points[v][1]) + ", " +
        std::to_string(grid.Points[v][2]) + ")";
      map.Points.clear();
      return map;
    }
    // Clamp the rounding error of points on triangle edges.
    Vec3& w = map.Surface[v].Barycentric;
    for (double& x : w)
    {
      x = std::max(x, 0.0);
    }
    const double sum = w[0] + w[1] + w[2];
    for (double& x : w)
    {
      x /= sum;
    }
    map.Points[v] = Evaluate(input, map.Surface[v]);
  }
  if (!MapInteriorHarmonically(grid, map))
  {
    error = "the harmonic map of the grid interior did not converge";
    map.Points.clear();
  }
  return map;
}

} // namespace polycubehex
