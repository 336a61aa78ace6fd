#include "Hex/SurfaceProjection.h"

#include <Eigen/Dense>

#include <algorithm>
#include <limits>

namespace polycubehex
{

namespace
{
// Scratch of ProjectNear, one per thread (the hex relaxation projects in parallel): a call per vertex move
// would otherwise allocate.
std::vector<int>& SeenTriangles()
{
  thread_local std::vector<int> seen;
  return seen;
}
} // namespace

SurfacePoint ProjectNear(const TriangleMesh& mesh, const MeshTopology& topology, const Vec3& p, int start)
{
  const CompressedRows& vertexTriangles = topology.GetVertexTriangles();
  SurfacePoint best;
  best.Triangle = start;
  best.Barycentric = ClosestPointOnTriangle(mesh, start, p);
  auto distance = [&](const SurfacePoint& s) {
    const Vec3 q = Evaluate(mesh, s);
    return (q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) + (q[2] - p[2]) * (q[2] - p[2]);
  };
  double bestDistance = distance(best);
  // A triangle seen before cannot win again (only a strictly nearer point replaces the best, and the best only
  // gets nearer): each is measured once, though the one-rings of a triangle's corners overlap, and so do those
  // of consecutive steps.
  std::vector<int>& seen = SeenTriangles();
  seen.assign(1, start);
  for (int step = 0; step < 64; ++step)
  {
    const int current = best.Triangle;
    for (int v : mesh.Triangles[current])
    {
      for (const int* t = vertexTriangles.RowBegin(v); t != vertexTriangles.RowEnd(v); ++t)
      {
        if (std::find(seen.begin(), seen.end(), *t) != seen.end())
        {
          continue;
        }
        seen.push_back(*t);
        SurfacePoint candidate;
        candidate.Triangle = *t;
        candidate.Barycentric = ClosestPointOnTriangle(mesh, *t, p);
        const double d = distance(candidate);
        if (d < bestDistance)
        {
          bestDistance = d;
          best = candidate;
        }
      }
    }
    if (best.Triangle == current)
    {
      break;
    }
  }
  return best;
}

} // namespace polycubehex
