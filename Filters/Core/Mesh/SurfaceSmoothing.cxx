#include "Mesh/SurfaceSmoothing.h"

namespace polycubehex
{

namespace
{
constexpr double PassFactor = 0.5;     // λ
constexpr double InflateFactor = -0.53; // μ

void UmbrellaStep(const CompressedRows& neighbours, double factor, const std::vector<Vec3>& from, std::vector<Vec3>& to)
{
  const int np = static_cast<int>(from.size());
  for (int v = 0; v < np; ++v)
  {
    const int degree = neighbours.RowSize(v);
    to[v] = from[v];
    if (degree == 0)
    {
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      double mean = 0.0;
      for (const int* w = neighbours.RowBegin(v); w != neighbours.RowEnd(v); ++w)
      {
        mean += from[*w][c];
      }
      to[v][c] += factor * (mean / degree - from[v][c]);
    }
  }
}
} // namespace

std::vector<Vec3> TaubinSmoothedPoints(const TriangleMesh& mesh, const MeshTopology& topology, int iterations)
{
  const CompressedRows& neighbours = topology.GetVertexNeighbors();
  std::vector<Vec3> points = mesh.Points;
  std::vector<Vec3> scratch(points.size());
  for (int iteration = 0; iteration < iterations; ++iteration)
  {
    UmbrellaStep(neighbours, PassFactor, points, scratch);
    UmbrellaStep(neighbours, InflateFactor, scratch, points);
  }
  return points;
}

} // namespace polycubehex
