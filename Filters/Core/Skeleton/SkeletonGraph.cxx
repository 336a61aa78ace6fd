#include "Skeleton/SkeletonGraph.h"

#include "Common/UnionFind.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

namespace polycubehex
{

std::vector<int> SkeletonDegrees(const SkeletonGraph& skeleton)
{
  std::vector<int> degree(skeleton.NumberOfPoints(), 0);
  for (const auto& e : skeleton.Edges)
  {
    ++degree[e[0]];
    ++degree[e[1]];
  }
  return degree;
}

CompressedRows SkeletonAdjacency(const SkeletonGraph& skeleton)
{
  std::vector<std::pair<int, int>> pairs;
  for (const auto& e : skeleton.Edges)
  {
    pairs.emplace_back(e[0], e[1]);
    pairs.emplace_back(e[1], e[0]);
  }
  return CompressedRowsFromPairs(skeleton.NumberOfPoints(), pairs, false);
}

std::vector<SkeletonChain> DecomposeSkeleton(const SkeletonGraph& skeleton)
{
  const int n = skeleton.NumberOfPoints();
  const std::vector<int> degree = SkeletonDegrees(skeleton);
  const CompressedRows adjacency = SkeletonAdjacency(skeleton);

  // Chains: from every non-degree-2 point along each incident edge; then the pure cycles that remain.
  std::vector<std::vector<int>> chains;
  std::vector<std::pair<int, int>> usedEdges;
  auto edgeKey = [](int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  auto edgeUsed = [&](int a, int b) { return std::binary_search(usedEdges.begin(), usedEdges.end(), edgeKey(a, b)); };
  auto useEdge = [&](int a, int b) {
    const auto key = edgeKey(a, b);
    usedEdges.insert(std::lower_bound(usedEdges.begin(), usedEdges.end(), key), key);
  };
  auto walk = [&](int start, int second) {
    std::vector<int> chain{ start, second };
    useEdge(start, second);
    int previous = start, current = second;
    while (degree[current] == 2 && current != start)
    {
      const int* nb = adjacency.RowBegin(current);
      const int next = nb[0] == previous ? nb[1] : nb[0];
      if (edgeUsed(current, next))
      {
        break;
      }
      useEdge(current, next);
      chain.push_back(next);
      previous = current;
      current = next;
    }
    return chain;
  };
  for (int pass = 0; pass < 2; ++pass)
  {
    for (int s = 0; s < n; ++s)
    {
      if (pass == 0 && degree[s] == 2)
      {
        continue;
      }
      for (const int* t = adjacency.RowBegin(s); t != adjacency.RowEnd(s); ++t)
      {
        if (!edgeUsed(s, *t))
        {
          chains.push_back(walk(s, *t));
        }
      }
    }
  }

  std::vector<std::vector<int>> chainsAt(n);
  for (size_t c = 0; c < chains.size(); ++c)
  {
    chainsAt[chains[c].front()].push_back(static_cast<int>(c));
    if (chains[c].back() != chains[c].front())
    {
      chainsAt[chains[c].back()].push_back(static_cast<int>(c));
    }
  }

  // A chain is on a cycle when its ends stay connected without it.
  auto onCycle = [&](size_t c) {
    const std::vector<int>& chain = chains[c];
    if (chain.front() == chain.back())
    {
      return true;
    }
    std::vector<char> seen(n, 0);
    std::vector<int> stack{ chain.front() };
    seen[chain.front()] = 1;
    while (!stack.empty())
    {
      const int p = stack.back();
      stack.pop_back();
      for (int d : chainsAt[p])
      {
        if (static_cast<size_t>(d) == c)
        {
          continue;
        }
        for (int q : { chains[d].front(), chains[d].back() })
        {
          if (!seen[q])
          {
            seen[q] = 1;
            stack.push_back(q);
          }
        }
      }
    }
    return seen[chain.back()] != 0;
  };

  std::vector<SkeletonChain> ordered;
  std::vector<char> reached(n, 0), chainDone(chains.size(), 0);
  for (int pass = 0; pass < 3; ++pass)
  {
    for (int s = 0; s < n; ++s)
    {
      const bool eligible = pass == 0 ? degree[s] == 1 : (pass == 1 ? degree[s] > 2 : true);
      if (reached[s] || !eligible)
      {
        continue;
      }
      reached[s] = 1;
      bool first = true;
      if (chainsAt[s].empty())
      {
        ordered.push_back({ { s }, true, false }); // an isolated point
        continue;
      }
      std::vector<int> queue{ s };
      for (size_t head = 0; head < queue.size(); ++head)
      {
        const int p = queue[head];
        for (int c : chainsAt[p])
        {
          if (chainDone[c])
          {
            continue;
          }
          chainDone[c] = 1;
          SkeletonChain chain{ chains[c], first, onCycle(c) };
          first = false;
          if (chain.Points.front() != p)
          {
            std::reverse(chain.Points.begin(), chain.Points.end());
          }
          const int end = chain.Points.back();
          if (!reached[end])
          {
            reached[end] = 1;
            queue.push_back(end);
          }
          for (int q : chain.Points)
          {
            reached[q] = 1;
          }
          ordered.push_back(std::move(chain));
        }
      }
    }
  }
  return ordered;
}

int SkeletonCycleCount(const SkeletonGraph& skeleton)
{
  UnionFind components(skeleton.NumberOfPoints());
  int count = skeleton.NumberOfPoints();
  for (const auto& e : skeleton.Edges)
  {
    count -= components.Join(e[0], e[1]) ? 1 : 0;
  }
  return skeleton.NumberOfEdges() - skeleton.NumberOfPoints() + count;
}

void CompleteSurfaceCorrespondence(const MeshTopology& topology, const std::vector<Vec3>& surfacePoints,
  SkeletonGraph& skeleton)
{
  std::vector<int>& owner = skeleton.SurfaceToSkeleton;
  owner.resize(surfacePoints.size(), -1);
  if (skeleton.NumberOfPoints() == 0)
  {
    return;
  }
  std::vector<int> frontier;
  for (size_t v = 0; v < owner.size(); ++v)
  {
    if (owner[v] >= 0)
    {
      frontier.push_back(static_cast<int>(v));
    }
  }
  if (frontier.empty())
  {
    for (size_t v = 0; v < owner.size(); ++v)
    {
      double best = std::numeric_limits<double>::infinity();
      for (int s = 0; s < skeleton.NumberOfPoints(); ++s)
      {
        double d = 0.0;
        for (int c = 0; c < 3; ++c)
        {
          d += (surfacePoints[v][c] - skeleton.Points[s][c]) * (surfacePoints[v][c] - skeleton.Points[s][c]);
        }
        if (d < best)
        {
          best = d;
          owner[v] = s;
        }
      }
    }
    return;
  }
  // Level by level, so that a vertex reached at once from two owners takes the smaller one.
  const CompressedRows& neighbors = topology.GetVertexNeighbors();
  std::vector<int> next;
  while (!frontier.empty())
  {
    next.clear();
    std::vector<int> candidate;
    for (int v : frontier)
    {
      for (const int* w = neighbors.RowBegin(v); w != neighbors.RowEnd(v); ++w)
      {
        if (owner[*w] < 0)
        {
          next.push_back(*w);
        }
      }
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    candidate.assign(next.size(), std::numeric_limits<int>::max());
    for (size_t i = 0; i < next.size(); ++i)
    {
      for (const int* w = neighbors.RowBegin(next[i]); w != neighbors.RowEnd(next[i]); ++w)
      {
        if (owner[*w] >= 0)
        {
          candidate[i] = std::min(candidate[i], owner[*w]);
        }
      }
    }
    for (size_t i = 0; i < next.size(); ++i)
    {
      owner[next[i]] = candidate[i];
    }
    frontier.swap(next);
  }
}

void RefineSurfaceCorrespondence(const std::vector<Vec3>& surfacePoints, SkeletonGraph& skeleton)
{
  const CompressedRows adjacency = SkeletonAdjacency(skeleton);
  auto distance2 = [&](size_t v, int s) {
    double d = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      d += (surfacePoints[v][c] - skeleton.Points[s][c]) * (surfacePoints[v][c] - skeleton.Points[s][c]);
    }
    return d;
  };
  for (size_t v = 0; v < skeleton.SurfaceToSkeleton.size(); ++v)
  {
    int s = skeleton.SurfaceToSkeleton[v];
    if (s < 0)
    {
      continue;
    }
    double best = distance2(v, s);
    // Strict decrease: terminates, and ties keep the current point (deterministic).
    for (bool moved = true; moved;)
    {
      moved = false;
      int next = s;
      for (const int* t = adjacency.RowBegin(s); t != adjacency.RowEnd(s); ++t)
      {
        const double d = distance2(v, *t);
        if (d < best)
        {
          best = d;
          next = *t;
          moved = true;
        }
      }
      s = next;
    }
    skeleton.SurfaceToSkeleton[v] = s;
  }
}

std::vector<double> SkeletonRadii(const SkeletonGraph& skeleton, const std::vector<Vec3>& surfacePoints)
{
  const int n = skeleton.NumberOfPoints();
  std::vector<double> sum(n, 0.0);
  std::vector<int> count(n, 0);
  for (size_t v = 0; v < skeleton.SurfaceToSkeleton.size(); ++v)
  {
    const int s = skeleton.SurfaceToSkeleton[v];
    if (s < 0)
    {
      continue;
    }
    double d = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      d += (surfacePoints[v][c] - skeleton.Points[s][c]) * (surfacePoints[v][c] - skeleton.Points[s][c]);
    }
    sum[s] += std::sqrt(d);
    ++count[s];
  }
  std::vector<double> radius(n, 0.0);
  std::vector<char> known(n, 0);
  for (int s = 0; s < n; ++s)
  {
    if (count[s] > 0)
    {
      radius[s] = sum[s] / count[s];
      known[s] = 1;
    }
  }
  const CompressedRows adjacency = SkeletonAdjacency(skeleton);
  for (bool changed = true; changed;)
  {
    changed = false;
    std::vector<char> nowKnown = known;
    for (int s = 0; s < n; ++s)
    {
      if (known[s])
      {
        continue;
      }
      double total = 0.0;
      int m = 0;
      for (const int* t = adjacency.RowBegin(s); t != adjacency.RowEnd(s); ++t)
      {
        if (known[*t])
        {
          total += radius[*t];
          ++m;
        }
      }
      if (m > 0)
      {
        radius[s] = total / m;
        nowKnown[s] = 1;
        changed = true;
      }
    }
    known.swap(nowKnown);
  }
  return radius;
}

int PruneShortBranches(SkeletonGraph& skeleton, const std::vector<double>& radius, double factor)
{
  const int n = skeleton.NumberOfPoints();
  std::vector<char> removed(n, 0);
  std::vector<int> moveTo(n, -1);
  std::vector<std::array<int, 2>> edges = skeleton.Edges;
  int pruned = 0;
  while (true)
  {
    SkeletonGraph current;
    current.Points = skeleton.Points;
    current.Edges = edges;
    const std::vector<int> degree = SkeletonDegrees(current);
    const CompressedRows adjacency = SkeletonAdjacency(current);
    // The shortest spur relative to its junction's radius.
    double bestRatio = factor;
    std::vector<int> bestChain;
    for (int s = 0; s < n; ++s)
    {
      if (removed[s] || degree[s] != 1)
      {
        continue;
      }
      std::vector<int> chain{ s };
      int previous = -1, p = s;
      double length = 0.0;
      while (degree[p] <= 2)
      {
        const int* nb = adjacency.RowBegin(p);
        const int next = (degree[p] == 1 || nb[0] != previous) ? nb[0] : nb[1];
        if (next == previous)
        {
          break;
        }
        double d = 0.0;
        for (int c = 0; c < 3; ++c)
        {
          d += (skeleton.Points[next][c] - skeleton.Points[p][c]) * (skeleton.Points[next][c] - skeleton.Points[p][c]);
        }
        length += std::sqrt(d);
        previous = p;
        p = next;
        chain.push_back(p);
        if (degree[p] == 1)
        {
          break;
        }
      }
      if (degree[p] < 3)
      {
        continue; // the whole component is a path: nothing to prune
      }
      const double ratio = radius[p] > 0.0 ? length / radius[p] : std::numeric_limits<double>::infinity();
      if (ratio < bestRatio)
      {
        bestRatio = ratio;
        bestChain = chain;
      }
    }
    if (bestChain.empty())
    {
      break;
    }
    const int junction = bestChain.back();
    for (size_t i = 0; i + 1 < bestChain.size(); ++i)
    {
      removed[bestChain[i]] = 1;
      moveTo[bestChain[i]] = junction;
    }
    edges.erase(std::remove_if(edges.begin(), edges.end(),
                  [&](const std::array<int, 2>& e) { return removed[e[0]] || removed[e[1]]; }),
      edges.end());
    ++pruned;
  }
  if (pruned == 0)
  {
    return 0;
  }
  // A removed point's vertices go to its junction, which may itself have been removed later.
  auto finalPoint = [&](int s) {
    while (s >= 0 && removed[s])
    {
      s = moveTo[s];
    }
    return s;
  };
  std::vector<int> newIndex(n, -1);
  SkeletonGraph result;
  for (int s = 0; s < n; ++s)
  {
    if (!removed[s])
    {
      newIndex[s] = result.NumberOfPoints();
      result.Points.push_back(skeleton.Points[s]);
    }
  }
  for (const auto& e : edges)
  {
    result.Edges.push_back({ newIndex[e[0]], newIndex[e[1]] });
  }
  result.SurfaceToSkeleton = skeleton.SurfaceToSkeleton;
  for (int& s : result.SurfaceToSkeleton)
  {
    s = s >= 0 ? newIndex[finalPoint(s)] : -1;
  }
  skeleton = std::move(result);
  return pruned;
}

} // namespace polycubehex
