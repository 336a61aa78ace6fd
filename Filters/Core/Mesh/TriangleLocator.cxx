#include "Mesh/TriangleLocator.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdlib>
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
/// Buckets per triangle at most: the grid's memory stays linear in the mesh whatever its shape.
constexpr double MaxBucketsPerTriangle = 4.0;

double MeanEdgeLength(const TriangleMesh& mesh)
{
  double sum = 0.0;
  for (const Triangle& t : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      sum += Distance(mesh.Points[t[k]], mesh.Points[t[(k + 1) % 3]]);
    }
  }
  return sum / (3.0 * mesh.NumberOfTriangles());
}
} // namespace

TriangleLocator::TriangleLocator(const TriangleMesh& mesh)
  : Mesh(mesh)
{
  Vec3 low = mesh.Points[mesh.Triangles[0][0]], high = low;
  for (const Triangle& t : mesh.Triangles)
  {
    for (int v : t)
    {
      for (int c = 0; c < 3; ++c)
      {
        low[c] = std::min(low[c], mesh.Points[v][c]);
        high[c] = std::max(high[c], mesh.Points[v][c]);
      }
    }
  }
  // Buckets about the size of an edge (a few triangles each on a surface), larger when that would make too many.
  const double extent = std::max({ high[0] - low[0], high[1] - low[1], high[2] - low[2] });
  this->Size = std::max(MeanEdgeLength(mesh), extent * 1e-6);
  if (!(this->Size > 0.0))
  {
    this->Size = 1.0;
  }
  auto count = [&]() {
    double n = 1.0;
    for (int c = 0; c < 3; ++c)
    {
      n *= std::floor((high[c] - low[c]) / this->Size) + 1.0;
    }
    return n;
  };
  while (count() > MaxBucketsPerTriangle * mesh.NumberOfTriangles() + 1.0)
  {
    this->Size *= 1.25;
  }
  this->Origin = low;
  for (int c = 0; c < 3; ++c)
  {
    this->Dimensions[c] = static_cast<int>(std::floor((high[c] - low[c]) / this->Size)) + 1;
  }
  std::vector<std::pair<int, int>> pairs;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    Vec3 a = mesh.Points[mesh.Triangles[t][0]], b = a;
    for (int v : mesh.Triangles[t])
    {
      for (int c = 0; c < 3; ++c)
      {
        a[c] = std::min(a[c], mesh.Points[v][c]);
        b[c] = std::max(b[c], mesh.Points[v][c]);
      }
    }
    const std::array<int, 3> from = this->BucketOf(a), to = this->BucketOf(b);
    for (int k = from[2]; k <= to[2]; ++k)
    {
      for (int j = from[1]; j <= to[1]; ++j)
      {
        for (int i = from[0]; i <= to[0]; ++i)
        {
          pairs.emplace_back(i + this->Dimensions[0] * (j + this->Dimensions[1] * k), t);
        }
      }
    }
  }
  this->Buckets = CompressedRowsFromPairs(this->Dimensions[0] * this->Dimensions[1] * this->Dimensions[2], pairs, true);
}

std::array<int, 3> TriangleLocator::BucketOf(const Vec3& p) const
{
  std::array<int, 3> b{};
  for (int c = 0; c < 3; ++c)
  {
    const double x = std::floor((p[c] - this->Origin[c]) / this->Size);
    b[c] = static_cast<int>(std::clamp(x, 0.0, double(this->Dimensions[c] - 1)));
  }
  return b;
}

TriangleLocator::Closest TriangleLocator::FindClosest(const Vec3& p) const
{
  // Every point of a bucket k + 1 rings out from p's (clamped) bucket is at least k bucket edges from p: after
  // ring k, a best distance within k edges cannot be beaten further out.
  Closest best;
  double bestSquared = std::numeric_limits<double>::infinity();
  const std::array<int, 3> centre = this->BucketOf(p);
  const int rings = std::max({ this->Dimensions[0], this->Dimensions[1], this->Dimensions[2] });
  for (int ring = 0; ring <= rings; ++ring)
  {
    for (int k = centre[2] - ring; k <= centre[2] + ring; ++k)
    {
      for (int j = centre[1] - ring; j <= centre[1] + ring; ++j)
      {
        for (int i = centre[0] - ring; i <= centre[0] + ring; ++i)
        {
          const bool onRing = std::abs(i - centre[0]) == ring || std::abs(j - centre[1]) == ring ||
            std::abs(k - centre[2]) == ring;
          if (!onRing || i < 0 || j < 0 || k < 0 || i >= this->Dimensions[0] || j >= this->Dimensions[1] ||
            k >= this->Dimensions[2])
          {
            continue;
          }
          const int bucket = i + this->Dimensions[0] * (j + this->Dimensions[1] * k);
          for (const int* t = this->Buckets.RowBegin(bucket); t != this->Buckets.RowEnd(bucket); ++t)
          {
            const Vec3 w = ClosestPointOnTriangle(this->Mesh, *t, p);
            Vec3 q{ 0.0, 0.0, 0.0 };
            for (int v = 0; v < 3; ++v)
            {
              for (int c = 0; c < 3; ++c)
              {
                q[c] += w[v] * this->Mesh.Points[this->Mesh.Triangles[*t][v]][c];
              }
            }
            const double squared =
              (q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) + (q[2] - p[2]) * (q[2] - p[2]);
            if (squared < bestSquared)
            {
              bestSquared = squared;
              best.Triangle = *t;
              best.Barycentric = w;
              best.Point = q;
            }
          }
        }
      }
    }
    const double reach = ring * this->Size;
    if (best.Triangle >= 0 && bestSquared <= reach * reach)
    {
      break;
    }
  }
  best.Distance = std::sqrt(bestSquared);
  return best;
}

} // namespace polycubehex
