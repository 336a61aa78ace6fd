#include "Polycube/PolycubeLabeling.h"

#include <algorithm>
#include <cmath>
#include <numeric>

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
  const ProgressCallback& progress, const std::vector<char>& excluded)
{
  std::vector<int> kept;
  for (int k = 0; k < 6; ++k)
  {
    if (excluded.empty() || !excluded[k])
    {
      kept.push_back(k);
    }
  }
  Eigen::MatrixXd generators(static_cast<Eigen::Index>(kept.size()), 3);
  for (size_t i = 0; i < kept.size(); ++i)
  {
    generators.row(static_cast<Eigen::Index>(i)) = LabelDirection(kept[i]).transpose();
  }
  CVTParameters unit = parameters;
  unit.UnitGenerators = true;
  CVTResult result = BoundaryEnhancedCVT(normals, rings, generators, unit, progress);
  if (kept.size() < 6)
  {
    for (int& label : result.Labels)
    {
      label = kept[label];
    }
    Eigen::MatrixXd all = Eigen::MatrixXd::Zero(6, 3);
    for (size_t i = 0; i < kept.size(); ++i)
    {
      all.row(kept[i]) = result.Generators.row(static_cast<Eigen::Index>(i));
    }
    result.Generators = all;
  }
  return result;
}

std::vector<char> StrayLabels(const CompressedRows& edgeNeighbours, const std::vector<double>& areas,
  const Eigen::MatrixXd& normals, const std::vector<int>& labels)
{
  const int nt = static_cast<int>(labels.size());
  std::vector<int> charts;
  const int count = LabelComponents(edgeNeighbours, labels, charts);
  std::vector<Eigen::Vector3d> mean(count, Eigen::Vector3d::Zero());
  std::vector<double> area(count, 0.0);
  std::vector<int> chartLabel(count);
  double total = 0.0;
  for (int t = 0; t < nt; ++t)
  {
    area[charts[t]] += areas[t];
    mean[charts[t]] += areas[t] * normals.row(t).transpose();
    chartLabel[charts[t]] = labels[t];
    total += areas[t];
  }
  const double cos60 = 0.5;
  std::vector<char> stray(6, 0);
  for (int c = 0; c < count; ++c)
  {
    const double norm = mean[c].norm();
    if (area[c] >= LargeChartFraction * total && norm > 0.0 &&
      mean[c].dot(LabelDirection(chartLabel[c])) < cos60 * norm && NearestLabel(mean[c]) != chartLabel[c])
    {
      stray[chartLabel[c]] = 1;
    }
  }
  return stray;
}

int CapTips(const TriangleMesh& mesh, const MeshTopology& topology, const std::vector<double>& areas,
  const Eigen::MatrixXd& normals, double capFraction, std::vector<int>& labels)
{
  const int nt = static_cast<int>(labels.size());
  const double total = std::accumulate(areas.begin(), areas.end(), 0.0);
  const CompressedRows& vertexTriangles = topology.GetVertexTriangles();
  // Only charts as large as a cap make a tip: on a noisy surface the labels of small speckles meet anywhere.
  std::vector<int> charts;
  std::vector<double> chartArea(LabelComponents(topology.GetTriangleEdgeNeighbors(), labels, charts), 0.0);
  for (int t = 0; t < nt; ++t)
  {
    chartArea[charts[t]] += areas[t];
  }
  std::vector<char> capped(nt, 0), seen(nt, 0);
  int caps = 0;
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    bool present[6] = { false, false, false, false, false, false };
    bool large[6] = { false, false, false, false, false, false };
    bool nearCap = false;
    Eigen::Vector3d fan = Eigen::Vector3d::Zero();
    for (const int* t = vertexTriangles.RowBegin(v); t != vertexTriangles.RowEnd(v); ++t)
    {
      present[labels[*t]] = true;
      large[labels[*t]] = large[labels[*t]] || chartArea[charts[*t]] >= capFraction * total;
      nearCap = nearCap || capped[*t];
      fan += areas[*t] * normals.row(*t).transpose();
    }
    if (nearCap || !(fan.norm() > 0.0))
    {
      continue;
    }
    const int cap = NearestLabel(fan);
    bool tip = true;
    for (int label = 0; label < 6; ++label)
    {
      tip = tip && (Axis(label) == Axis(cap) ? !present[label] : large[label]);
    }
    if (!tip)
    {
      continue;
    }
    // Ring by ring: the triangles sharing a vertex with the cap so far.
    std::vector<int> front(vertexTriangles.RowBegin(v), vertexTriangles.RowEnd(v)), region;
    for (int t : front)
    {
      seen[t] = 1;
    }
    double area = 0.0;
    while (!front.empty() && area < capFraction * total)
    {
      std::vector<int> next;
      for (int t : front)
      {
        region.push_back(t);
        area += areas[t];
        for (int w : mesh.Triangles[t])
        {
          for (const int* u = vertexTriangles.RowBegin(w); u != vertexTriangles.RowEnd(w); ++u)
          {
            if (!seen[*u])
            {
              seen[*u] = 1;
              next.push_back(*u);
            }
          }
        }
      }
      std::sort(next.begin(), next.end());
      front.swap(next);
    }
    for (int t : region)
    {
      labels[t] = cap;
      capped[t] = 1;
    }
    for (int t : front)
    {
      seen[t] = 0;
    }
    for (int t : region)
    {
      seen[t] = 0;
    }
    ++caps;
  }
  return caps;
}

namespace
{
// The charts that share a boundary with each chart, in increasing order, with the shared length: per chart c,
// Neighbours[Offsets[c] .. Offsets[c + 1]) and Lengths alike. Each length is summed over the graph's edges in their
// order.
struct ChartAdjacency
{
  std::vector<int> Offsets, Neighbours;
  std::vector<double> Lengths;
  int Count(int c) const { return this->Offsets[c + 1] - this->Offsets[c]; }
};

ChartAdjacency AdjacentCharts(const WeightedGraph& triangles, const std::vector<int>& charts, int count)
{
  // Both directions of every boundary edge, bucketed by chart in edge order, then each bucket ordered by neighbour
  // (stably, so that equal neighbours keep the edge order in which their lengths are summed).
  std::vector<int> offsets(count + 1, 0);
  for (const auto& e : triangles.Edges)
  {
    const int a = charts[e[0]], b = charts[e[1]];
    if (a != b)
    {
      ++offsets[a + 1];
      ++offsets[b + 1];
    }
  }
  for (int c = 0; c < count; ++c)
  {
    offsets[c + 1] += offsets[c];
  }
  std::vector<std::pair<int, double>> sides(offsets[count]);
  std::vector<int> fill(offsets.begin(), offsets.end() - 1);
  for (size_t e = 0; e < triangles.Edges.size(); ++e)
  {
    const int a = charts[triangles.Edges[e][0]], b = charts[triangles.Edges[e][1]];
    if (a != b)
    {
      sides[fill[a]++] = { b, triangles.EdgeWeights[e] };
      sides[fill[b]++] = { a, triangles.EdgeWeights[e] };
    }
  }
  ChartAdjacency adjacency;
  adjacency.Offsets.push_back(0);
  for (int c = 0; c < count; ++c)
  {
    const auto begin = sides.begin() + offsets[c], end = sides.begin() + offsets[c + 1];
    std::stable_sort(begin, end, [](const auto& p, const auto& q) { return p.first < q.first; });
    for (auto side = begin; side != end; ++side)
    {
      if (side == begin || side->first != (side - 1)->first)
      {
        adjacency.Neighbours.push_back(side->first);
        adjacency.Lengths.push_back(0.0);
      }
      adjacency.Lengths.back() += side->second;
    }
    adjacency.Offsets.push_back(static_cast<int>(adjacency.Neighbours.size()));
  }
  return adjacency;
}
} // namespace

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
  const ChartAdjacency adjacency = AdjacentCharts(triangles, check.Charts, check.NumberOfCharts);
  for (int c = 0; c < check.NumberOfCharts; ++c)
  {
    check.ChartsWithFewNeighbours += adjacency.Count(c) < 4 ? 1 : 0;
    for (int s = adjacency.Offsets[c]; s < adjacency.Offsets[c + 1]; ++s)
    {
      const int other = adjacency.Neighbours[s];
      check.OppositeBoundaries += other > c && Opposite(chartLabel[c], chartLabel[other]) ? 1 : 0;
    }
  }

  // Corners: walk the triangles around each vertex (a closed fan on a manifold surface) and count the chart
  // boundaries crossed, per axis of the boundary's direction.
  const CompressedRows& vertexTriangles = topology.GetVertexTriangles();
  check.IsCorner.assign(mesh.NumberOfPoints(), 0);
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    int charts[3];
    int distinct = 0;
    for (const int* t = vertexTriangles.RowBegin(v); t != vertexTriangles.RowEnd(v) && distinct < 3; ++t)
    {
      if (std::find(charts, charts + distinct, check.Charts[*t]) == charts + distinct)
      {
        charts[distinct++] = check.Charts[*t];
      }
    }
    if (distinct < 3)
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
  int maxPasses, std::vector<int>& labels, const std::vector<double>& chartAreaFloors)
{
  const int nt = static_cast<int>(labels.size());
  const double total = std::accumulate(triangles.ElementWeights.begin(), triangles.ElementWeights.end(), 0.0);
  const CompressedRows& edgeNeighbours = topology.GetTriangleEdgeNeighbors();
  // A triangle whose edge neighbours kept their labels since it was last looked at cannot turn into a spike
  // (with three neighbours, at most one label has two votes, and it then holds that label already): only the
  // triangles around a change are looked at again.
  std::vector<char> unsettled(nt, 1);
  auto unsettleNeighbours = [&](int t) {
    for (const int* u = edgeNeighbours.RowBegin(t); u != edgeNeighbours.RowEnd(t); ++u)
    {
      unsettled[*u] = 1;
    }
  };
  int changedPasses = 0;
  for (int pass = 0; pass < maxPasses; ++pass)
  {
    bool changed = false;
    // Spikes: a triangle whose edge neighbours agree on another label.
    for (int sweep = 0; sweep < 3; ++sweep)
    {
      bool flipped = false;
      for (int t = 0; t < nt; ++t)
      {
        if (!unsettled[t])
        {
          continue;
        }
        unsettled[t] = 0;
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
            unsettleNeighbours(t);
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
    std::vector<double> area(count, 0.0), floor(count, minimumChartArea * total);
    std::vector<int> chartLabel(count);
    for (int t = 0; t < nt; ++t)
    {
      area[charts[t]] += triangles.ElementWeights[t];
      chartLabel[charts[t]] = labels[t];
      if (!chartAreaFloors.empty())
      {
        floor[charts[t]] = std::min(floor[charts[t]], chartAreaFloors[t]);
      }
    }
    const ChartAdjacency adjacency = AdjacentCharts(triangles, charts, count);
    int worst = -1;
    for (int c = 0; c < count; ++c)
    {
      // Large charts are never merged away: merging lowers the neighbour counts of the charts around, and a
      // cascade of merges can swallow the whole surface. A large violator stays and is reported.
      const bool small = area[c] < LargeChartFraction * total;
      bool bad = area[c] < floor[c] || (small && adjacency.Count(c) < 4);
      for (int s = adjacency.Offsets[c]; s < adjacency.Offsets[c + 1]; ++s)
      {
        const int other = adjacency.Neighbours[s];
        bad = bad || (small && Opposite(chartLabel[c], chartLabel[other]) && area[c] <= area[other]);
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
      for (int s = adjacency.Offsets[worst]; s < adjacency.Offsets[worst + 1]; ++s)
      {
        const int candidate = chartLabel[adjacency.Neighbours[s]];
        bool opposes = false;
        for (int r = adjacency.Offsets[worst]; r < adjacency.Offsets[worst + 1]; ++r)
        {
          opposes = opposes || Opposite(candidate, chartLabel[adjacency.Neighbours[r]]);
        }
        // Prefer labels that oppose no other neighbour; fall back to the longest boundary.
        const double score = adjacency.Lengths[s] + (opposes ? 0.0 : total);
        if (candidate != chartLabel[worst] && score > longest)
        {
          longest = score;
          target = candidate;
        }
      }
      if (target >= 0)
      {
        for (int t = 0; t < nt; ++t)
        {
          if (charts[t] == worst)
          {
            labels[t] = target;
            unsettled[t] = 1; // its own label changed: it may now be a spike
            unsettleNeighbours(t);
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
