#include "Hex/Pillowing.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace polycubehex
{

namespace
{
Eigen::Vector3d V(const Vec3& p)
{
  return Eigen::Vector3d(p[0], p[1], p[2]);
}
} // namespace

void Pillow(HexMesh& mesh, std::vector<Vec3>& parametric, ParametricMap& map, double depth)
{
  const std::vector<Quad> quads = BoundaryQuads(mesh);
  const int np = mesh.NumberOfPoints();
  // Per boundary vertex: the physical normal of each parametric face direction it lies on, and edge lengths.
  std::vector<std::map<int, Eigen::Vector3d>> normals(np);
  std::vector<double> length(np, 0.0);
  std::vector<int> edges(np, 0);
  for (const Quad& quad : quads)
  {
    const Eigen::Vector3d pn = (V(parametric[quad[1]]) - V(parametric[quad[0]]))
                                 .cross(V(parametric[quad[3]]) - V(parametric[quad[0]]));
    int axis = 0;
    pn.cwiseAbs().maxCoeff(&axis);
    const int direction = 2 * axis + (pn[axis] > 0 ? 0 : 1);
    const Eigen::Vector3d n = (V(mesh.Points[quad[2]]) - V(mesh.Points[quad[0]]))
                                .cross(V(mesh.Points[quad[3]]) - V(mesh.Points[quad[1]]));
    for (int k = 0; k < 4; ++k)
    {
      const int v = quad[k];
      auto inserted = normals[v].emplace(direction, Eigen::Vector3d::Zero());
      inserted.first->second += n;
      length[v] += (V(mesh.Points[quad[(k + 1) % 4]]) - V(mesh.Points[v])).norm();
      ++edges[v];
    }
  }
  // The inward depth available at each boundary vertex: its shortest hex edge that is not on the boundary
  // surface. In a part one cell thick that edge crosses to the other side, and both sides moving by a
  // fraction of it cannot meet (moving by the boundary edge length folded the thin parts of the rocker arm).
  std::set<std::pair<int, int>> onSurface;
  for (const Quad& quad : quads)
  {
    for (int k = 0; k < 4; ++k)
    {
      onSurface.emplace(std::min(quad[k], quad[(k + 1) % 4]), std::max(quad[k], quad[(k + 1) % 4]));
    }
  }
  std::vector<double> inward(np, std::numeric_limits<double>::infinity());
  const CompressedRows neighbours = HexVertexNeighbors(mesh);
  for (int v = 0; v < np; ++v)
  {
    if (normals[v].empty())
    {
      continue;
    }
    for (const int* w = neighbours.RowBegin(v); w != neighbours.RowEnd(v); ++w)
    {
      if (!onSurface.count({ std::min(v, *w), std::max(v, *w) }))
      {
        inward[v] = std::min(inward[v], (V(mesh.Points[*w]) - V(mesh.Points[v])).norm());
      }
    }
  }
  std::vector<int> copy(np, -1);
  for (int v = 0; v < np; ++v)
  {
    if (normals[v].empty())
    {
      continue;
    }
    copy[v] = mesh.NumberOfPoints();
    mesh.Points.push_back(mesh.Points[v]);
    parametric.push_back(parametric[v]);
    map.Points.push_back(map.Points[v]);
    map.OnBoundary.push_back(1);
    map.Surface.push_back(map.Surface[v]);
    map.Faces.push_back(map.Faces[v]);
    map.OnBoundary[v] = 0;
    map.Surface[v] = SurfacePoint();
    map.Faces[v] = 0;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero(), parametricOffset = Eigen::Vector3d::Zero();
    for (const auto& face : normals[v])
    {
      if (face.second.norm() > 0.0)
      {
        offset += face.second.normalized();
      }
      parametricOffset[face.first / 2] += face.first % 2 == 0 ? 1.0 : -1.0;
    }
    const double step = depth * std::min(length[v] / std::max(edges[v], 1), inward[v]);
    for (int c = 0; c < 3; ++c)
    {
      mesh.Points[v][c] -= step * offset[c];
      map.Points[v][c] = mesh.Points[v][c];
      parametric[v][c] -= depth * parametricOffset[c];
    }
  }
  for (const Quad& quad : quads)
  {
    mesh.Hexes.push_back({ quad[0], quad[1], quad[2], quad[3], copy[quad[0]], copy[quad[1]], copy[quad[2]],
      copy[quad[3]] });
  }
}

} // namespace polycubehex
