/**
 * @file SkeletonGraph.h
 * @brief A curve skeleton as a plain graph, with its correspondence to the surface vertices.
 */
#ifndef PolycubeHex_SkeletonGraph_h
#define PolycubeHex_SkeletonGraph_h

#include "Mesh/TriangleMesh.h"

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

/**
 * A chain: a maximal path through points of degree 2 (or a whole cycle of them, first point repeated last).
 * StartsComponent: the first chain of its component, starting at the component's root (the lowest-index end
 * point, else the lowest-index junction, else the lowest index). OnCycle: its edges lie on a cycle of the graph
 * (they are not bridges).
 */
struct SkeletonChain
{
  std::vector<int> Points;
  bool StartsComponent = false;
  bool OnCycle = false;
};

/**
 * The chains in breadth-first order from each component's root, each oriented so that its first point is the
 * root or an end of an earlier chain. Deterministic.
 */
std::vector<SkeletonChain> DecomposeSkeleton(const SkeletonGraph& skeleton);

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
 * Moves each surface vertex's skeleton point along the skeleton graph to a neighbour that is closer to the
 * vertex, until none is: a descent to the nearest point of the branch CGAL chose. CGAL's correspondence
 * follows vertices through the contraction, in which they also drift along the skeleton (by up to a third of
 * a capsule's length on irregular meshes); the descent keeps CGAL's branch and removes the drift.
 */
void RefineSurfaceCorrespondence(const std::vector<Vec3>& surfacePoints, SkeletonGraph& skeleton);

/**
 * Radius of each skeleton point: the mean distance to the surface vertices assigned to it. Points with no
 * vertex take the mean radius of their graph neighbours that have one (repeated until all are set).
 */
std::vector<double> SkeletonRadii(const SkeletonGraph& skeleton, const std::vector<Vec3>& surfacePoints);

/**
 * Removes spurs: terminal chains (from an end point to a junction) shorter than `factor` times the radius at
 * their junction, shortest relative length first, one at a time (so that of two short twigs at the end of a
 * tube only one goes and the other becomes the tube's end). Surface vertices of a removed point move to the
 * junction. Points are renumbered compactly, in their old order. CGAL's skeleton of a rounded end or of an
 * irregular mesh often has such twigs; they are not parts of the shape.
 * @return the number of chains removed.
 */
int PruneShortBranches(SkeletonGraph& skeleton, const std::vector<double>& radius, double factor);


} // namespace polycubehex

#endif
