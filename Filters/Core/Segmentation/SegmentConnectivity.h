/**
 * @file SegmentConnectivity.h
 * @brief Labels on a graph (mesh vertices or triangles) made into connected segments.
 *
 * Every label is split into its connected components; a component whose weight (area) is below a fraction
 * of the total merges into the neighbouring component with which it shares the longest boundary, smallest
 * first, until none is left below the threshold. Segments are then numbered 0.. in the order of their
 * smallest element, so that the same labels always give the same numbers.
 */
#ifndef PolycubeHex_SegmentConnectivity_h
#define PolycubeHex_SegmentConnectivity_h

#include "Mesh/TriangleMesh.h"

#include <array>
#include <vector>

namespace polycubehex
{

/// An undirected graph with a weight (boundary length) per edge and a weight (area) per element.
struct WeightedGraph
{
  std::vector<std::array<int, 2>> Edges;
  std::vector<double> EdgeWeights;
  std::vector<double> ElementWeights;
};

/// Mesh vertices joined by edges, edge weight = edge length, vertex weight = a third of its triangles' area.
WeightedGraph VertexGraph(const TriangleMesh& mesh, const MeshTopology& topology);

/// Triangles joined across edges, edge weight = edge length, triangle weight = its area.
WeightedGraph TriangleGraph(const TriangleMesh& mesh, const MeshTopology& topology);

/// Connected components of equal labels, numbered by smallest element. @return the number of components.
int LabelComponents(const WeightedGraph& graph, const std::vector<int>& labels, std::vector<int>& components);
/// The same with the elements joined by the rows of `neighbours` (MeshTopology::GetTriangleEdgeNeighbors(), say).
int LabelComponents(const CompressedRows& neighbours, const std::vector<int>& labels, std::vector<int>& components);

/// Total weight of the graph edges whose ends have different labels (the length of the segment boundaries).
double BoundaryLength(const WeightedGraph& graph, const std::vector<int>& labels);

/**
 * Connected segments from `labels`: split, merge components lighter than minimumFraction of the total weight,
 * renumber. @return the segment of every element.
 */
std::vector<int> MakeSegmentsConnected(
  const WeightedGraph& graph, const std::vector<int>& labels, double minimumFraction);

} // namespace polycubehex

#endif
