#include "PolycubeDeformation.h"

#include "Parallel.h"
#include "PolycubeLabeling.h"
#include "PolycubeUntangling.h"
#include "SegmentConnectivity.h"
#include "SymmetricSystem.h"
#include "UnionFind.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <numeric>

namespace polycubehex
{

namespace
{
constexpr int RelaxationSweeps = 30;
constexpr int UntanglingSweeps = 50;
// Weight of an edge-length target against one edge equation of the same length (both are relative).
constexpr double StiffFactor = 1000.0;
}

std::vector<PolycubeEdgeCurve> PolycubeEdgeCurves(const TriangleMesh& mesh, const MeshTopology& topology,
  const std::vector<int>& labels, const std::vector<int>& charts, const std::vector<Eigen::Matrix3d>& labelSpace)
{
  const int np = mesh.NumberOfPoints();
  const std::vector<std::array<int, 2>>& edgeVertices = topology.GetEdgeVertices();
  const CompressedRows& edgeTriangles = topology.GetEdgeTriangles();
  const CompressedRows& vertexTriangles = topology.GetVertexTriangles();
  std::vector<char> corner(np, 0);
  for (int v = 0; v < np; ++v)
  {
    std::vector<int> around;
    for (const int* t = vertexTriangles.RowBegin(v); t != vertexTriangles.RowEnd(v); ++t)
    {
      around.push_back(charts[*t]);
    }
    std::sort(around.begin(), around.end());
    corner[v] = std::unique(around.begin(), around.end()) - around.begin() >= 3 ? 1 : 0;
  }
  // Chart-boundary edges between charts of different axes, by vertex.
  std::vector<std::pair<int, int>> incidence;
  std::vector<std::pair<int, int>> pair(topology.NumberOfEdges(), { -1, -1 });
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (edgeTriangles.RowSize(e) != 2)
    {
      continue;
    }
    const int t1 = edgeTriangles.RowBegin(e)[0], t2 = edgeTriangles.RowBegin(e)[1];
    if (charts[t1] == charts[t2] || labels[t1] / 2 == labels[t2] / 2)
    {
      continue;
    }
    pair[e] = { std::min(charts[t1], charts[t2]), std::max(charts[t1], charts[t2]) };
    incidence.emplace_back(edgeVertices[e][0], e);
    incidence.emplace_back(edgeVertices[e][1], e);
  }
  const CompressedRows boundaryEdges = CompressedRowsFromPairs(np, incidence, true);
  std::vector<char> visited(topology.NumberOfEdges(), 0);
  std::vector<PolycubeEdgeCurve> curves;
  for (int v = 0; v < np; ++v)
  {
    if (!corner[v])
    {
      continue;
    }
    for (const int* first = boundaryEdges.RowBegin(v); first != boundaryEdges.RowEnd(v); ++first)
    {
      if (visited[*first])
      {
        continue;
      }
      const int t1 = edgeTriangles.RowBegin(*first)[0], t2 = edgeTriangles.RowBegin(*first)[1];
      PolycubeEdgeCurve curve;
      curve.Start = v;
      curve.Axis = 3 - labels[t1] / 2 - labels[t2] / 2;
      int previous = v, e = *first;
      for (;;)
      {
        visited[e] = 1;
        const int t = edgeTriangles.RowBegin(e)[0];
        const int next = edgeVertices[e][0] == previous ? edgeVertices[e][1] : edgeVertices[e][0];
        Eigen::Vector3d step(mesh.Points[next][0] - mesh.Points[previous][0],
          mesh.Points[next][1] - mesh.Points[previous][1], mesh.Points[next][2] - mesh.Points[previous][2]);
        if (!labelSpace.empty())
        {
          step = labelSpace[t] * step;
        }
        curve.Length += step[curve.Axis];
        previous = next;
        if (corner[next])
        {
          break;
        }
        int following = -1;
        for (const int* f = boundaryEdges.RowBegin(next); f != boundaryEdges.RowEnd(next); ++f)
        {
          if (!visited[*f] && pair[*f] == pair[*first])
          {
            following = *f;
            break;
          }
        }
        if (following < 0)
        {
          break;
        }
        e = following;
      }
      if (corner[previous] && previous != v)
      {
        curve.End = previous;
        curves.push_back(curve);
      }
    }
  }
  return curves;
}

PolycubeSurface DeformToPolycube(const TriangleMesh& mesh, const MeshTopology& topology,
  const std::vector<int>& labels, const std::vector<Eigen::Matrix3d>& labelSpace,
  const std::vector<EdgeLengthTarget>& targets, const DeformationAnchor* anchor, int hopelessFlips)
{
  const int np = mesh.NumberOfPoints();
  const int nt = mesh.NumberOfTriangles();
  PolycubeSurface result;
  result.Coordinates.assign(np, { 0.0, 0.0, 0.0 });
  auto rotation = [&](int t) { return labelSpace.empty() ? Eigen::Matrix3d::Identity() : labelSpace[t]; };
  result.Solved = true;
  const bool anchored = anchor && anchor->Coordinates &&
    std::find(anchor->Free.begin(), anchor->Free.end(), 0) != anchor->Free.end();

  // Every edge equation scaled by 1 / |e|², so that each edge asks to keep its relative shape whatever its size.
  auto weight = [&](int i, int j) {
    double l2 = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      l2 += (mesh.Points[j][c] - mesh.Points[i][c]) * (mesh.Points[j][c] - mesh.Points[i][c]);
    }
    return 1.0 / std::max(l2, 1e-300);
  };
  auto edge = [&](int i, int j) {
    return Eigen::Vector3d(mesh.Points[j][0] - mesh.Points[i][0], mesh.Points[j][1] - mesh.Points[i][1],
      mesh.Points[j][2] - mesh.Points[i][2]);
  };
  // Without an anchor, vertex 0 is pinned with a tiny fraction of the typical edge weight: it only fixes the
  // translation.
  double pin = 0.0;
  for (int t = 0; t < nt && !anchored; ++t)
  {
    pin += weight(mesh.Triangles[t][0], mesh.Triangles[t][1]);
  }
  pin *= 1e-6 / std::max(nt, 1);
  const Eigen::Vector3d p0(mesh.Points[0][0], mesh.Points[0][1], mesh.Points[0][2]);
  const Eigen::Vector3d pinned = rotation(topology.GetVertexTriangles().RowBegin(0)[0]) * p0;

  // Each triangle's three edge equations, shared by the three axes: weight and label-space target.
  std::vector<double> edgeWeight(3 * static_cast<size_t>(nt));
  std::vector<Eigen::Vector3d> edgeTarget(3 * static_cast<size_t>(nt));
  for (int t = 0; t < nt; ++t)
  {
    const Triangle& tri = mesh.Triangles[t];
    const Eigen::Matrix3d r = rotation(t);
    for (int k = 0; k < 3; ++k)
    {
      const int i = tri[k], j = tri[(k + 1) % 3];
      edgeWeight[3 * t + k] = weight(i, j);
      edgeTarget[3 * t + k] = r * edge(i, j);
    }
  }

  // Per axis: one unknown per chart plane (union-find over the vertices of ±d triangles) or free vertex, unless
  // the anchor holds it; then the normal equations of the edge fit, the anchored values moved to the right. The
  // three axes are independent, each writing its own coordinate: they run in parallel, as two steps each (the
  // equations; the factorization and solve), which keep two cores busy with three axes.
  struct AxisSystem
  {
    explicit AxisSystem(int points)
      : Planes(points)
    {
    }
    UnionFind Planes;
    std::vector<double> HeldValue; ///< per plane root
    std::vector<int> Unknown;      ///< per vertex; negative where the anchor holds it
    Eigen::SparseMatrix<double> System;
    Eigen::VectorXd Rhs;
    bool Solved = true;
  };
  std::vector<AxisSystem> axes(3, AxisSystem(np));
  auto assemble = [&](int d) {
    UnionFind& planes = axes[d].Planes;
    for (int t = 0; t < nt; ++t)
    {
      if (labels[t] / 2 == d)
      {
        const Triangle& tri = mesh.Triangles[t];
        planes.Join(tri[0], tri[1]);
        planes.Join(tri[0], tri[2]);
      }
    }
    constexpr int Unset = -1, Held = -2, Merged = -3;
    std::vector<int> ofRoot(np, Unset);
    std::vector<double>& heldValue = axes[d].HeldValue;
    heldValue.assign(np, 0.0);
    if (anchored)
    {
      const double tolerance = 1e-9 * std::max(BoundingBoxDiagonal(*anchor->Coordinates), 1e-300);
      for (int v = 0; v < np; ++v)
      {
        if (anchor->Free[v])
        {
          continue;
        }
        const int root = planes.Find(v);
        const double value = (*anchor->Coordinates)[v][d];
        if (ofRoot[root] == Held && std::abs(heldValue[root] - value) > tolerance)
        {
          ofRoot[root] = Merged;
        }
        else if (ofRoot[root] != Merged)
        {
          ofRoot[root] = Held;
          heldValue[root] = value;
        }
      }
      // Two anchored planes that the labels merged into one chart: that plane is solved for (its vertices move
      // along d only), rather than the whole surface.
      std::replace(ofRoot.begin(), ofRoot.end(), static_cast<int>(Merged), static_cast<int>(Unset));
    }
    int count = 0;
    std::vector<int>& unknown = axes[d].Unknown;
    unknown.resize(np);
    for (int v = 0; v < np; ++v)
    {
      const int root = planes.Find(v);
      if (ofRoot[root] == Unset)
      {
        ofRoot[root] = count++;
      }
      unknown[v] = ofRoot[root];
    }
    auto value = [&](int v) { return heldValue[planes.Find(v)]; };
    Eigen::VectorXd& rhs = axes[d].Rhs;
    rhs = Eigen::VectorXd::Zero(count);
    // The lower triangle of the normal equations only, which is all that SimplicialLDLT reads: three entries per
    // edge equation (two on the diagonal), three equations per triangle.
    LowerTriangleAssembler system(count, 3 * static_cast<size_t>(nt) + targets.size());
    // One equation x_b − x_a = target, weighted.
    auto equation = [&](int i, int j, double w, double target) {
      const int a = unknown[i], b = unknown[j];
      if (a == b || (a < 0 && b < 0))
      {
        return;
      }
      if (a >= 0)
      {
        system.AddDiagonal(a, w);
        rhs[a] -= w * target;
      }
      if (b >= 0)
      {
        system.AddDiagonal(b, w);
        rhs[b] += w * target;
      }
      if (a >= 0 && b >= 0)
      {
        system.AddBelow(std::max(a, b), std::min(a, b), -w);
      }
      else if (a >= 0)
      {
        rhs[a] += w * value(j);
      }
      else
      {
        rhs[b] += w * value(i);
      }
    };
    for (int t = 0; t < nt; ++t)
    {
      const Triangle& tri = mesh.Triangles[t];
      for (int k = 0; k < 3; ++k)
      {
        equation(tri[k], tri[(k + 1) % 3], edgeWeight[3 * t + k], edgeTarget[3 * t + k][d]);
      }
    }
    if (!anchored)
    {
      system.AddDiagonal(unknown[0], pin);
      rhs[unknown[0]] += pin * pinned[d];
    }
    for (const EdgeLengthTarget& target : targets)
    {
      if (target.Axis == d && target.Length != 0.0)
      {
        equation(target.Start, target.End, StiffFactor / (target.Length * target.Length), target.Length);
      }
    }
    system.Build(axes[d].System);
  };
  auto solve = [&](int d) {
    AxisSystem& axis = axes[d];
    Eigen::VectorXd x;
    if (axis.System.rows() > 0)
    {
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, SymmetricAMDOrdering> solver(axis.System);
      if (solver.info() != Eigen::Success)
      {
        axis.Solved = false;
        return;
      }
      x = solver.solve(axis.Rhs);
    }
    for (int v = 0; v < np; ++v)
    {
      const int k = axis.Unknown[v];
      result.Coordinates[v][d] = k >= 0 ? x[k] : axis.HeldValue[axis.Planes.Find(v)];
    }
  };
  ParallelChains(3, 2, [&](int step, int d) { step == 0 ? assemble(d) : solve(d); });
  if (!axes[0].Solved || !axes[1].Solved || !axes[2].Solved)
  {
    result.Solved = false;
    return result;
  }

  const double diagonal = BoundingBoxDiagonal(result.Coordinates);
  const double flipThreshold = 1e-12 * diagonal * diagonal;
  auto flipped = [&](const std::vector<Vec3>& x, int t) {
    return !(SignedPolycubeArea(mesh, labels, x, t) > flipThreshold);
  };

  // Inside a chart the two in-plane coordinates of its interior vertices are not pinned by any plane. Relaxing
  // them towards the mean of their neighbours (Tutte-like sweeps, the chart's boundary fixed) unfolds what the
  // fit left folded beside a boundary or corner of a convex-enough chart, but folds non-convex ones: each
  // chart keeps its relaxed vertices only if the triangles around them then flip less. A chart's relaxation
  // reads only its own vertices and writes only its interior ones, which no other chart touches: the charts
  // run in parallel, with the result of one after the other.
  {
    const CompressedRows& vertexTriangles = topology.GetVertexTriangles();
    const CompressedRows& neighbours = topology.GetVertexNeighbors();
    std::vector<int> chart;
    const int charts = LabelComponents(topology.GetTriangleEdgeNeighbors(), labels, chart);
    std::vector<std::vector<int>> interior(charts);
    for (int v = 0; v < np; ++v)
    {
      const int* begin = vertexTriangles.RowBegin(v);
      bool one = vertexTriangles.RowSize(v) > 0;
      for (const int* t = begin; t != vertexTriangles.RowEnd(v); ++t)
      {
        one = one && chart[*t] == chart[*begin];
      }
      if (one && (!anchor || anchor->Free[v]))
      {
        interior[chart[*begin]].push_back(v);
      }
    }
    // Outside the interior being relaxed, `relaxed` equals the fit's coordinates.
    std::vector<Vec3> relaxed = result.Coordinates;
    // The triangles around a chart's interior vertices are that chart's, so each chart marks its own.
    std::vector<char> seen(mesh.NumberOfTriangles(), 0);
    ParallelFor(charts, [&](int c) {
      if (interior[c].empty())
      {
        return;
      }
      std::vector<int> around; // the triangles whose flips the relaxation of this chart can change
      for (int v : interior[c])
      {
        for (const int* t = vertexTriangles.RowBegin(v); t != vertexTriangles.RowEnd(v); ++t)
        {
          if (!seen[*t])
          {
            seen[*t] = 1;
            around.push_back(*t);
          }
        }
      }
      auto flips = [&](const std::vector<Vec3>& x) {
        int n = 0;
        for (int t : around)
        {
          n += flipped(x, t) ? 1 : 0;
        }
        return n;
      };
      const int before = flips(result.Coordinates);
      if (before == 0)
      {
        return;
      }
      const int axis = labels[vertexTriangles.RowBegin(interior[c][0])[0]] / 2;
      const int u = (axis + 1) % 3, w = (axis + 2) % 3; // the in-plane axes: the chart's plane holds `axis`
      for (int sweep = 0; sweep < RelaxationSweeps; ++sweep)
      {
        for (int v : interior[c])
        {
          // (u, w) as one pair: each lane sums its quotients in the neighbours' order, as two scalar sums
          // would, with half the divisions.
          const Eigen::Array2d degree = Eigen::Array2d::Constant(neighbours.RowSize(v));
          Eigen::Array2d mean = Eigen::Array2d::Zero();
          for (const int* n = neighbours.RowBegin(v); n != neighbours.RowEnd(v); ++n)
          {
            mean += Eigen::Array2d(relaxed[*n][u], relaxed[*n][w]) / degree;
          }
          relaxed[v][u] = mean[0];
          relaxed[v][w] = mean[1];
        }
      }
      if (flips(relaxed) < before)
      {
        for (int v : interior[c])
        {
          result.Coordinates[v] = relaxed[v];
        }
      }
    });
  }

  // The fit's flips, counted only when there is a bound, and only as far as it.
  int fitFlips = 0;
  if (hopelessFlips < std::numeric_limits<int>::max())
  {
    for (int t = 0; t < nt && fitFlips <= hopelessFlips; ++t)
    {
      fitFlips += flipped(result.Coordinates, t) ? 1 : 0;
    }
  }
  if (fitFlips <= hopelessFlips)
  {
    UntanglePolycube(
      mesh, topology, labels, flipThreshold, UntanglingSweeps, result.Coordinates, anchor ? &anchor->Free : nullptr);
  }
  for (int t = 0; t < nt; ++t)
  {
    result.Flipped.push_back(flipped(result.Coordinates, t) ? 1 : 0);
    result.FlippedTriangles += result.Flipped.back();
  }
  return result;
}

} // namespace polycubehex
