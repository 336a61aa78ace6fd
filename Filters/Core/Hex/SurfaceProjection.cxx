#include "Hex/SurfaceProjection.h"

#include <Eigen/Dense>

#include <algorithm>
#include <limits>

namespace polycubehex
{

Vec3 ClosestPointOnTriangle(const TriangleMesh& mesh, int t, const Vec3& point)
{
  // Ericson, Real-Time Collision Detection, §5.1.5: by Voronoi regions of the vertices, edges and face.
  const Triangle& tri = mesh.Triangles[t];
  auto v = [&](int k) {
    const Vec3& q = mesh.Points[tri[k]];
    return Eigen::Vector3d(q[0], q[1], q[2]);
  };
  const Eigen::Vector3d a = v(0), b = v(1), c = v(2), p(point[0], point[1], point[2]);
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return { 1.0, 0.0, 0.0 };
  }
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return { 0.0, 1.0, 0.0 };
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double w = d1 / (d1 - d3);
    return { 1.0 - w, w, 0.0 };
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return { 0.0, 0.0, 1.0 };
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double w = d2 / (d2 - d6);
    return { 1.0 - w, 0.0, w };
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return { 0.0, 1.0 - w, w };
  }
  const double denominator = 1.0 / (va + vb + vc);
  const double wb = vb * denominator, wc = vc * denominator;
  return { 1.0 - wb - wc, wb, wc };
}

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
