/**
 * @file TriangleLocator.h
 * @brief Closest point on a triangle mesh to any point: a uniform grid of buckets searched ring by ring.
 *
 * Each triangle is in every bucket its bounding box overlaps; a query visits the rings of buckets around the
 * point's bucket until no unvisited bucket can hold a nearer point. Built once for a set of positions (the points
 * are copied), queried many times; what vtkStaticCellLocator::FindClosestPoint does, without VTK.
 *
 * Preconditions: every triangle has three valid point indices; the mesh has at least one triangle.
 * Queries are const and may run from several threads at once.
 */
#ifndef PolycubeHex_TriangleLocator_h
#define PolycubeHex_TriangleLocator_h

#include "Mesh/TriangleMesh.h"

namespace polycubehex
{

/// Closest point of triangle t to p, as barycentric coordinates.
Vec3 ClosestPointOnTriangle(const TriangleMesh& mesh, int t, const Vec3& p);

class TriangleLocator
{
public:
  explicit TriangleLocator(const TriangleMesh& mesh);

  struct Closest
  {
    int Triangle = -1;
    Vec3 Barycentric{ 0.0, 0.0, 0.0 };
    Vec3 Point{ 0.0, 0.0, 0.0 };
    double Distance = 0.0;
  };

  Closest FindClosest(const Vec3& p) const;

private:
  std::array<int, 3> BucketOf(const Vec3& p) const;

  TriangleMesh Mesh;
  Vec3 Origin{ 0.0, 0.0, 0.0 };
  double Size = 1.0;           ///< a bucket's edge
  std::array<int, 3> Dimensions{ 1, 1, 1 };
  CompressedRows Buckets;      ///< per bucket (x fastest), its triangles
};

} // namespace polycubehex

#endif
