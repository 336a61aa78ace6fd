#include "Segmentation/SegmentConnectivity.h"

#include "Common/UnionFind.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace polycubehex
{

namespace
{
// Renumbers ids in [0, bound) to 0.. in the order of first appearance.
int Renumber(std::vector<int>& ids, int bound)
{
  std::vector<int> number(bound, -1);
  int count = 0;
  for (int& id : ids)
  {
    if (number[id] < 0)
    {
      number[id] = count++;
    }
    id = number[id];
  }
  return count;
}

// The sets of `sets` as component numbers, numbered by smallest element. @return the number of components.
int NumberedComponents(UnionFind& sets, int n, std::vector<int>& components)
{
  components.resize(n);
  for (int i = 0; i < n; ++i)
  {
    components[i] = sets.Find(i);
  }
  return Renumber(components, n);
}
} // namespace

WeightedGraph VertexGraph(const TriangleMesh& mesh, const MeshTopology& topology)
{
  WeightedGraph graph;
  graph.Edges = topology.GetEdgeVertices();
  for (const auto& e : graph.Edges)
  {
    graph.EdgeWeights.push_back(Distance(mesh.Points[e[0]], mesh.Points[e[1]]));
  }
  graph.ElementWeights.assign(mesh.NumberOfPoints(), 0.0);
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const double third = TriangleArea(mesh, t) / 3.0;
    for (int v : mesh.Triangles[t])
    {
      graph.ElementWeights[v] += third;
    }
  }
  return graph;
}

WeightedGraph TriangleGraph(const TriangleMesh& mesh, const MeshTopology& topology)
{
  WeightedGraph graph;
  const CompressedRows& edgeTriangles = topology.GetEdgeTriangles();
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (edgeTriangles.RowSize(e) == 2)
    {
      const int* t = edgeTriangles.RowBegin(e);
      graph.Edges.push_back({ t[0], t[1] });
      const auto& ab = topology.GetEdgeVertices()[e];
      graph.EdgeWeights.push_back(Distance(mesh.Points[ab[0]], mesh.Points[ab[1]]));
    }
  }
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    graph.ElementWeights.push_back(TriangleArea(mesh, t));
  }
  return graph;
}

int LabelComponents(const WeightedGraph& graph, const std::vector<int>& labels, std::vector<int>& components)
{
  const int n = static_cast<int>(labels.size());
  UnionFind sets(n);
  for (const auto& e : graph.Edges)
  {
    if (labels[e[0]] == labels[e[1]])
    {
      sets.Join(e[0], e[1]);
    }
  }
  return NumberedComponents(sets, n, components);
}

int LabelComponents(const CompressedRows& neighbours, const std::vector<int>& labels, std::vector<int>& components)
{
  const int n = static_cast<int>(labels.size());
  UnionFind sets(n);
  for (int i = 0; i < n; ++i)
  {
    for (const int* j = neighbours.RowBegin(i); j != neighbours.RowEnd(i); ++j)
    {
      if (*j > i && labels[*j] == labels[i])
      {
        sets.Join(i, *j);
      }
    }
  }
  return NumberedComponents(sets, n, components);
}

double BoundaryLength(const WeightedGraph& graph, const std::vector<int>& labels)
{
  double length = 0.0;
  for (size_t e = 0; e < graph.Edges.size(); ++e)
  {
    if (labels[graph.Edges[e][0]] != labels[graph.Edges[e][1]])
    {
      length += graph.EdgeWeights[e];
    }
  }
  return length;
}

std::vector<int> MakeSegmentsConnected(
  const WeightedGraph& graph, const std::vector<int>& labels, double minimumFraction)
{
  std::vector<int> segment;
  int count = LabelComponents(graph, labels, segment);
  const double total = std::accumulate(graph.ElementWeights.begin(), graph.ElementWeights.end(), 0.0);
  const double threshold = minimumFraction * total;
  while (count > 1)
  {
    std::vector<double> weight(count, 0.0);
    for (size_t i = 0; i < segment.size(); ++i)
    {
      weight[segment[i]] += graph.ElementWeights[i];
    }
    const int smallest = static_cast<int>(std::min_element(weight.begin(), weight.end()) - weight.begin());
    if (!(weight[smallest] < threshold))
    {
      break;
    }
    // The neighbour with the longest shared boundary (the smaller id on a tie).
    std::map<int, double> shared;
    for (size_t e = 0; e < graph.Edges.size(); ++e)
    {
      const int a = segment[graph.Edges[e][0]], b = segment[graph.Edges[e][1]];
      if (a != b && (a == smallest || b == smallest))
      {
        shared[a == smallest ? b : a] += graph.EdgeWeights[e];
      }
    }
    if (shared.empty())
    {
      break; // an isolated component (cannot happen on a connected surface)
    }
    int target = shared.begin()->first;
    for (const auto& s : shared)
    {
      if (s.second > shared[target])
      {
        target = s.first;
      }
    }
    for (int& s : segment)
    {
      s = s == smallest ? target : s;
    }
    // Merging may join the target with nothing new; renumbering keeps ids dense and ordered.
    count = Renumber(segment, count);
  }
  // Merged pieces of one label stay one segment only if connected: recompute components.
  std::vector<int> result;
  LabelComponents(graph, segment, result);
  return result;
}

} // namespace polycubehex
