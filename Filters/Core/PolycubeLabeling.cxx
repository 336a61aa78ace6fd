#include "PolycubeLabeling.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

namespace polycubehex
{

namespace
{
constexpr double LargeChartFraction = 0.05;

int Axis(int label)
{
  return label / 2;
}
bool Opposite(int a, int b)
{
  return a != b && Axis(a) == Axis(b);
}
} // namespace

Eigen::Vector3d LabelDirection(int label)
{
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  d[Axis(label)] = label % 2 == 0 ? 1.0 : -1.0;
  return d;
}

int NearestLabel(const Eigen::Vector3d& direction)
{
  Eigen::Index axis;
  direction.cwiseAbs().maxCoeff(&axis);
  return 2 * static_cast<int>(axis) + (direction[axis] >= 0.0 ? 0 : 1);
}

CVTResult LabelByCVT(const Eigen::MatrixXd& normals, const CompressedRows& rings, const CVTParameters& parameters,
  const ProgressCallback& progress)
{
  Eigen::MatrixXd generators(6, 3);
  for (int k = 0; k < 6; ++k)
  {
    generators.row(k) = LabelDirection(k).transpose();
  }
  CVTParameters unit = parameters;
  unit.UnitGenerators = true;
  return BoundaryEnhancedCVT(normals, rings, generators, unit, progress);
}

LabelingCheck CheckLabeling(const TriangleMesh& mesh, const MeshTopology& topology, const WeightedGraph& triangles,
  const std::vector<int>& labels)
{
  LabelingCheck check;
  check.NumberOfCharts = LabelComponents(triangles, labels, check.Charts);
  std::vector<int> chartLabel(check.NumberOfCharts);
  for (size_t t = 0; t < labels.size(); ++t)
  {
    chartLabel[check.Charts[t]] = labels[t];
  }
  // Chart adjacency.
  std::set<std::pair<int, int>> adjacent;
  for (const auto& e : triangles.Edges)
  {
    const int a = check.Charts[e[0]], b = check.Charts[e[1]];
    if (a != b)
    {
      adjacent.emplace(std::min(a, b), std::max(a, b));
    }
  }
  std::vector<int> neighbours(check.NumberOfCharts, 0);
  for (const auto& p : adjacent)
  {
    ++neighbours[p.first];
    ++neighbours[p.second];
    check.OppositeBoundaries += Opposite(chartLabel[p.first], chartLabel[p.second]) ? 1 : 0;
  }
  for (int c = 0; c < check.NumberOfCharts; ++c)
  {
    check.ChartsWithFewNeighbours += neighbours[c] < 4 ? 1 : 0;
  }

  // Corners: walk the triangles around each vertex (a closed fan on a manifold surface) and count the chart
  // boundaries crossed, per axis of the boundary's direction.
  const CompressedRows& vertexTriangles = topology.GetVertexTriangles();
  check.IsCorner.assign(mesh.NumberOfPoints(), 0);
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    std::set<int> charts;
    for (const int* t = vertexTriangles.RowBegin(v); t != vertexTriangles.RowEnd(v); ++t)
    {
      charts.insert(check.Charts[*t]);
    }
    if (charts.size() < 3)
    {
      continue;
    }
    check.IsCorner[v] = 1;
    ++check.NumberOfCorners;
    int count[3] = { 0, 0, 0 };
    bool opposite = false;
    for (const int* t = vertexTriangles.RowBegin(v); t != vertexTriangles.RowEnd(v); ++t)
    {
      for (const int* u = t + 1; u != vertexTriangles.RowEnd(v); ++u)
      {
        // Neighbours in the fan share an edge at v: two common vertices.
        int common = 0;
        for (int a : mesh.Triangles[*t])
        {
          for (int b : mesh.Triangles[*u])
          {
            common += a == b ? 1 : 0;
          }
        }
        const int la = labels[*t], lb = labels[*u];
        if (common == 2 && check.Charts[*t] != check.Charts[*u])
        {
          if (Axis(la) == Axis(lb))
          {
            opposite = true;
          }
          else
          {
            ++count[3 - Axis(la) - Axis(lb)];
          }
        }
      }
    }
    const int parity = count[0] % 2;
    if (opposite || count[1] % 2 != parity || count[2] % 2 != parity)
    {
      ++check.InvalidCorners;
    }
  }
  if (check.OppositeBoundaries > 0)
  {
    check.Reasons.push_back(std::to_string(check.OppositeBoundaries) +
      " pair(s) of adjacent charts have opposite labels");
  }
  if (check.ChartsWithFewNeighbours > 0)
  {
    check.Reasons.push_back(std::to_string(check.ChartsWithFewNeighbours) + " chart(s) have fewer than 4 neighbours");
  }
  if (check.InvalidCorners > 0)
  {
    check.Reasons.push_back(std::to_string(check.InvalidCorners) + " corner(s) are not valid polycube corners");
  }
  return check;
}

int RepairLabeling(const MeshTopology& topology, const WeightedGraph& triangles, double minimumChartArea,
  int maxPasses, std::vector<int>& labels)
{
  const double total = std::accumulate(triangles.ElementWeights.begin(), triangles.ElementWeights.end(), 0.0);
  const CompressedRows& edgeNeighbours = topology.GetTriangleEdgeNeighbors();
  int changedPasses = 0;
  for (int pass = 0; pass < maxPasses; ++pass)
  {
    bool changed = false;
    // Spikes: a triangle whose edge neighbours agree on another label.
    for (int sweep = 0; sweep < 3; ++sweep)
    {
      bool flipped = false;
      for (int t = 0; t < static_cast<int>(labels.size()); ++t)
      {
        int votes[6] = { 0, 0, 0, 0, 0, 0 };
        for (const int* u = edgeNeighbours.RowBegin(t); u != edgeNeighbours.RowEnd(t); ++u)
        {
          ++votes[labels[*u]];
        }
        for (int label = 0; label < 6; ++label)
        {
          if (label != labels[t] && votes[label] >= 2)
          {
            labels[t] = label;
            flipped = true;
            break;
          }
        }
      }
      changed = changed || flipped;
      if (!flipped)
      {
        break;
      }
    }

    // The worst chart (tiny, isolated, or the smaller of an opposite pair) takes a neighbour's label.
    std::vector<int> charts;
    const int count = LabelComponents(triangles, labels, charts);
    std::vector<double> area(count, 0.0);
    std::vector<int> chartLabel(count);
    for (size_t t = 0; t < labels.size(); ++t)
    {
      area[charts[t]] += triangles.ElementWeights[t];
      chartLabel[charts[t]] = labels[t];
    }
    std::vector<std::map<int, double>> shared(count);
    for (size_t e = 0; e < triangles.Edges.size(); ++e)
    {
      const int a = charts[triangles.Edges[e][0]], b = charts[triangles.Edges[e][1]];
      if (a != b)
      {
        shared[a][b] += triangles.EdgeWeights[e];
        shared[b][a] += triangles.EdgeWeights[e];
      }
    }
    int worst = -1;
    for (int c = 0; c < count; ++c)
    {
      // Large charts are never merged away: merging lowers the neighbour counts of the charts around, and a
      // cascade of merges can swallow the whole surface. A large violator stays and is reported.
      const bool small = area[c] < LargeChartFraction * total;
      bool bad = area[c] < minimumChartArea * total || (small && shared[c].size() < 4);
      for (const auto& s : shared[c])
      {
        bad = bad || (small && Opposite(chartLabel[c], chartLabel[s.first]) && area[c] <= area[s.first]);
      }
      if (bad && (worst < 0 || area[c] < area[worst]))
      {
        worst = c;
      }
    }
    if (worst >= 0 && count > 1)
    {
      int target = -1;
      double longest = -1.0;
      for (const auto& s : shared[worst])
      {
        const int candidate = chartLabel[s.first];
        bool opposes = false;
        for (const auto& r : shared[worst])
        {
          opposes = opposes || Opposite(candidate, chartLabel[r.first]);
        }
        // Prefer labels that oppose no other neighbour; fall back to the longest boundary.
        const double score = s.second + (opposes ? 0.0 : total);
        if (candidate != chartLabel[worst] && score > longest)
        {
          longest = score;
          target = candidate;
        }
      }
      if (target >= 0)
      {
        for (size_t t = 0; t < labels.size(); ++t)
        {
          if (charts[t] == worst)
          {
            labels[t] = target;
          }
        }
        changed = true;
      }
    }
    if (!changed)
    {
      break;
    }
    ++changedPasses;
  }
  return changedPasses;
}

} // namespace polycubehex
