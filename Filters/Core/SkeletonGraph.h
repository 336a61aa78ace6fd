/**
 * @file SkeletonGraph.h
 * @brief A curve skeleton as a plain graph, with its correspondence to the surface vertices.
 */
#ifndef PolycubeHex_SkeletonGraph_h
#define PolycubeHex_SkeletonGraph_h

#include "TriangleMesh.h"

#include <array>
#include <vector>

namespace polycubehex
{

struct SkeletonGraph
{
  std::vector<Vec3> Points;
  std::vector<std::array<int, 2>> Edges;
  /// Skeleton point of each surface vertex (-1 where none was assigned yet).
  std::vector<int> SurfaceToSkeleton;

  int NumberOfPoints() const { return static_cast<int>(this->Points.size()); }
  int NumberOfEdges() const { return static_cast<int>(this->Edges.size()); }
};

/// Number of edges at each skeleton point.
std::vector<int> SkeletonDegrees(const SkeletonGraph& skeleton);

/// Skeleton points joined to each skeleton point, sorted.
CompressedRows SkeletonAdjacency(const SkeletonGraph& skeleton);

/// Independent cycles of the graph: edges - points + connected components.
int SkeletonCycleCount(const SkeletonGraph& skeleton);

/**
 * Gives every surface vertex a skeleton point: unassigned vertices take the point of the nearest assigned
 * vertex along the surface (multi-source breadth-first search, ties to the smaller skeleton index), so that
 * the correspondence stays coherent on the surface. A surface without any assigned vertex gets the skeleton
 * point nearest to each vertex.
 */
void CompleteSurfaceCorrespondence(const MeshTopology& topology, const std::vector<Vec3>& surfacePoints,
  SkeletonGraph& skeleton);

/**
 * Radius of each skeleton point: the mean distance to the surface vertices assigned to it. Points with no
 * vertex take the mean radius of their graph neighbours that have one (repeated until all are set).
 */
std::vector<double> SkeletonRadii(const SkeletonGraph& skeleton, const std::vector<Vec3>& surfacePoints);

/// Skeleton point of each triangle: the point at least two of its vertices belong to, else the smallest of the three.
std::vector<int> TriangleSkeletonPoints(const TriangleMesh& mesh, const std::vector<int>& surfaceToSkeleton);

} // namespace polycubehex

#endif
