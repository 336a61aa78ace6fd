#include "Polycube/PolycubeDeformation.h"

#include "Common/Parallel.h"
#include "Polycube/PolycubeLabeling.h"
#include "Polycube/PolycubeUntangling.h"
#include "Segmentation/SegmentConnectivity.h"
#include "Numerics/SymmetricSystem.h"
#include "Common/UnionFind.h"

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

namespace
{
// Every edge equation scaled by 1 / |e|², so that each edge asks to keep its relative shape whatever its size.
double EdgeWeight(const TriangleMesh& mesh, int i, int j)
{
  double l2 = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    l2 += (mesh.Points[j][c] - mesh.Points[i][c]) * (mesh.Points[j][c] - mesh.Points[i][c]);
  }
  return 1.0 / std::max(l2, 1e-300);
}

Eigen::Vector3d EdgeVector(const TriangleMesh& mesh, int i, int j)
{
  return Eigen::Vector3d(mesh.Points[j][0] - mesh.Points[i][0], mesh.Points[j][1] - mesh.Points[i][1],
    mesh.Points[j][2] - mesh.Points[i][2]);
}

// The fit's equations, shared by the three axes: each triangle's three edges (3 t + k from corner k to k + 1)
// with weight and label-space target, the pin of vertex 0 when nothing anchors the surface, and the stiff edges.
struct EdgeFit
{
  const TriangleMesh& Mesh;
  const std::vector<int>& Labels;
  const std::vector<EdgeLengthTarget>& Targets;
  const DeformationAnchor* Anchor;
  bool Anchored;
  std::vector<double> Weight;
  std::vector<Eigen::Vector3d> Target;
  double Pin = 0.0;
  Eigen::Vector3d Pinned;
};

EdgeFit MakeEdgeFit(const TriangleMesh& mesh, const MeshTopology& topology, const std::vector<int>& labels,
  const std::vector<Eigen::Matrix3d>& labelSpace, const std::vector<EdgeLengthTarget>& targets,
  const DeformationAnchor* anchor)
{
  const int nt = mesh.NumberOfTriangles();
  auto rotation = [&](int t) { return labelSpace.empty() ? Eigen::Matrix3d::Identity() : labelSpace[t]; };
  const bool anchored = anchor && anchor->Coordinates &&
    std::find(anchor->Free.begin(), anchor->Free.end(), 0) != anchor->Free.end();
  EdgeFit fit{ mesh, labels, targets, anchor, anchored, {}, {}, 0.0, {} };
  // Without an anchor, vertex 0 is pinned with a tiny fraction of the typical edge weight: it only fixes the
  // translation.
  for (int t = 0; t < nt && !anchored; ++t)
  {
    fit.Pin += EdgeWeight(mesh, mesh.Triangles[t][0], mesh.Triangles[t][1]);
  }
  fit.Pin *= 1e-6 / std::max(nt, 1);
  const Eigen::Vector3d p0(mesh.Points[0][0], mesh.Points[0][1], mesh.Points[0][2]);
  fit.Pinned = rotation(topology.GetVertexTriangles().RowBegin(0)[0]) * p0;
  fit.Weight.resize(3 * static_cast<size_t>(nt));
  fit.Target.resize(3 * static_cast<size_t>(nt));
  for (int t = 0; t < nt; ++t)
  {
    const Triangle& tri = mesh.Triangles[t];
    const Eigen::Matrix3d r = rotation(t);
    for (int k = 0; k < 3; ++k)
    {
      const int i = tri[k], j = tri[(k + 1) % 3];
      fit.Weight[3 * t + k] = EdgeWeight(mesh, i, j);
      fit.Target[3 * t + k] = r * EdgeVector(mesh, i, j);
    }
  }
  return fit;
}

// One axis d of the fit: one unknown per chart plane (union-find over the vertices of ±d triangles) or free
// vertex, unless the anchor holds it; the normal equations of the edge fit, the anchored values moved to the
// right.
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

// Numbers the unknowns of axis d: joins the planes, marks the ones the anchor holds. @return their count.
int NumberAxisUnknowns(const EdgeFit& fit, int d, AxisSystem& axis)
{
  const TriangleMesh& mesh = fit.Mesh;
  const int np = mesh.NumberOfPoints();
  UnionFind& planes = axis.Planes;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    if (fit.Labels[t] / 2 == d)
    {
      const Triangle& tri = mesh.Triangles[t];
      planes.Join(tri[0], tri[1]);
      planes.Join(tri[0], tri[2]);
    }
  }
  constexpr int Unset = -1, Held = -2, Merged = -3;
  std::vector<int> ofRoot(np, Unset);
  std::vector<double>& heldValue = axis.HeldValue;
  heldValue.assign(np, 0.0);
  if (fit.Anchored)
  {
    const DeformationAnchor& anchor = *fit.Anchor;
    const double tolerance = 1e-9 * std::max(BoundingBoxDiagonal(*anchor.Coordinates), 1e-300);
    for (int v = 0; v < np; ++v)
    {
      if (anchor.Free[v])
      {
        continue;
      }
      const int root = planes.Find(v);
      const double value = (*anchor.Coordinates)[v][d];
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
  axis.Unknown.resize(np);
  for (int v = 0; v < np; ++v)
  {
    const int root = planes.Find(v);
    if (ofRoot[root] == Unset)
    {
      ofRoot[root] = count++;
    }
    axis.Unknown[v] = ofRoot[root];
  }
  return count;
}

void AssembleAxis(const EdgeFit& fit, int d, AxisSystem& axis)
{
  const TriangleMesh& mesh = fit.Mesh;
  const int nt = mesh.NumberOfTriangles();
  const int count = NumberAxisUnknowns(fit, d, axis);
  const std::vector<int>& unknown = axis.Unknown;
  auto value = [&](int v) { return axis.HeldValue[axis.Planes.Find(v)]; };
  Eigen::VectorXd& rhs = axis.Rhs;
  rhs = Eigen::VectorXd::Zero(count);
  // The lower triangle of the normal equations only, which is all that SimplicialLDLT reads: three entries per
  // edge equation (two on the diagonal), three equations per triangle.
  LowerTriangleAssembler system(count, 3 * static_cast<size_t>(nt) + fit.Targets.size());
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
      equation(tri[k], tri[(k + 1) % 3], fit.Weight[3 * t + k], fit.Target[3 * t + k][d]);
    }
  }
  if (!fit.Anchored)
  {
    system.AddDiagonal(unknown[0], fit.Pin);
    rhs[unknown[0]] += fit.Pin * fit.Pinned[d];
  }
  for (const EdgeLengthTarget& target : fit.Targets)
  {
    if (target.Axis == d && target.Length != 0.0)
    {
      equation(target.Start, target.End, StiffFactor / (target.Length * target.Length), target.Length);
    }
  }
  system.Build(axis.System);
}

// Factorizes and solves axis d's system and writes its coordinate of every vertex.
void SolveAxis(int d, AxisSystem& axis, std::vector<Vec3>& coordinates)
{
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
  for (size_t v = 0; v < coordinates.size(); ++v)
  {
    const int k = axis.Unknown[v];
    coordinates[v][d] = k >= 0 ? x[k] : axis.HeldValue[axis.Planes.Find(static_cast<int>(v))];
  }
}

// Inside a chart the two in-plane coordinates of its interior vertices are not pinned by any plane. Relaxing them
// towards the mean of their neighbours (Tutte-like sweeps, the chart's boundary fixed) unfolds what the fit left
// folded beside a boundary or corner of a convex-enough chart, but folds non-convex ones: each chart keeps its
// relaxed vertices only if the triangles around them then flip less. A chart's relaxation reads only its own
// vertices and writes only its interior ones, which no other chart touches: the charts run in parallel, with the
// result of one after the other.
template <class Flipped>
void RelaxChartInteriors(const TriangleMesh& mesh, const MeshTopology& topology, const std::vector<int>& labels,
  const DeformationAnchor* anchor, const Flipped& flipped, std::vector<Vec3>& coordinates)
{
  const int np = mesh.NumberOfPoints();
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
  std::vector<Vec3> relaxed = coordinates;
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
    const int before = flips(coordinates);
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
        // (u, w) as one pair: each lane sums its quotients in the neighbours' order, as two scalar sums would,
        // with half the divisions.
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
        coordinates[v] = relaxed[v];
      }
    }
  });
}
} // namespace

PolycubeSurface DeformToPolycube(const TriangleMesh& mesh, const MeshTopology& topology,
  const std::vector<int>& labels, const std::vector<Eigen::Matrix3d>& labelSpace,
  const std::vector<EdgeLengthTarget>& targets, const DeformationAnchor* anchor, int hopelessFlips)
{
  const int np = mesh.NumberOfPoints();
  const int nt = mesh.NumberOfTriangles();
  PolycubeSurface result;
  result.Coordinates.assign(np, { 0.0, 0.0, 0.0 });
  result.Solved = true;

  // The three axes are independent, each writing its own coordinate: they run in parallel, as two steps each
  // (the equations; the factorization and solve), which keep two cores busy with three axes.
  const EdgeFit fit = MakeEdgeFit(mesh, topology, labels, labelSpace, targets, anchor);
  std::vector<AxisSystem> axes(3, AxisSystem(np));
  ParallelChains(3, 2, [&](int step, int d) {
    step == 0 ? AssembleAxis(fit, d, axes[d]) : SolveAxis(d, axes[d], result.Coordinates);
  });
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
  RelaxChartInteriors(mesh, topology, labels, anchor, flipped, result.Coordinates);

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
