#include "Mesh/SurfaceCheck.h"

#include "Common/UnionFind.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <tuple>

namespace polycubehex
{

namespace
{
std::string Counted(int n, const char* singular, const char* plural)
{
  std::ostringstream s;
  s << n << ' ' << (n == 1 ? singular : plural);
  return s.str();
}

// Edge direction of edge (a,b) inside triangle t: +1 when t traverses a->b, -1 when b->a.
int Direction(const Triangle& t, int a, int b)
{
  for (int k = 0; k < 3; ++k)
  {
    if (t[k] == a && t[(k + 1) % 3] == b)
    {
      return 1;
    }
    if (t[k] == b && t[(k + 1) % 3] == a)
    {
      return -1;
    }
  }
  return 0;
}

// Turns triangles over so that every edge is traversed once each way, breadth-first from triangle 0, turning
// the smaller of the two classes, so that the majority keeps its winding (which way is outward is settled after,
// by the enclosed volume); `turned` says how many. Precondition: closed, manifold, one component, `topology`
// built on `triangles`. Returns false, leaving `triangles` as they were, when the surface is not orientable (an
// edge would have to be traversed twice the same way).
bool OrientConsistently(const MeshTopology& topology, std::vector<Triangle>& triangles, int& turned)
{
  const int nt = static_cast<int>(triangles.size());
  const CompressedRows& edgeTriangles = topology.GetEdgeTriangles();
  std::vector<signed char> turn(nt, 0); // +1 keeps its winding, −1 is turned over; 0 not reached yet
  std::vector<int> queue{ 0 };
  turn[0] = 1;
  for (size_t head = 0; head < queue.size(); ++head)
  {
    const int t = queue[head];
    for (int e : topology.GetTriangleEdges()[t])
    {
      const int* pair = edgeTriangles.RowBegin(e);
      const int other = pair[0] == t ? pair[1] : pair[0];
      const auto& ab = topology.GetEdgeVertices()[e];
      const bool same = Direction(triangles[t], ab[0], ab[1]) == Direction(triangles[other], ab[0], ab[1]);
      const signed char wanted = static_cast<signed char>(same ? -turn[t] : turn[t]);
      if (turn[other] == 0)
      {
        turn[other] = wanted;
        queue.push_back(other);
      }
      else if (turn[other] != wanted)
      {
        return false;
      }
    }
  }
  turned = static_cast<int>(std::count(turn.begin(), turn.end(), -1));
  const signed char flip = turned * 2 > nt ? 1 : -1;
  for (int t = 0; t < nt; ++t)
  {
    if (turn[t] == flip)
    {
      std::swap(triangles[t][1], triangles[t][2]);
    }
  }
  turned = std::min(turned, nt - turned);
  return true;
}
} // namespace

bool SurfaceDefects::IsValid() const
{
  return !this->Empty && this->NonTriangleCells == 0 && this->NonFinitePoints == 0 &&
    this->DegenerateTriangles == 0 && this->BoundaryEdges == 0 && this->NonManifoldEdges == 0 &&
    this->NonManifoldVertices == 0 && this->Components == 1 && this->InconsistentEdges == 0;
}

std::vector<std::string> SurfaceReport::Errors() const
{
  const SurfaceDefects& d = this->Defects;
  std::vector<std::string> errors;
  if (d.Empty)
  {
    errors.push_back("the input is empty (no points or no triangles); connect a closed triangle surface");
  }
  if (d.NonTriangleCells > 0)
  {
    errors.push_back(Counted(d.NonTriangleCells, "cell is", "cells are") +
      " not a surface cell (vertex or line); keep only the polygons, e.g. with vtkExtractCellsByType");
  }
  if (d.NonFinitePoints > 0)
  {
    errors.push_back(Counted(d.NonFinitePoints, "point has", "points have") +
      " a non-finite (NaN or infinite) coordinate; fix the source of the surface");
  }
  if (d.DegenerateTriangles > 0)
  {
    errors.push_back(Counted(d.DegenerateTriangles, "degenerate (zero-area) triangle", "degenerate (zero-area) triangles") +
      "; remove them, e.g. with vtkCleanPolyData followed by a remesher");
  }
  if (d.BoundaryEdges > 0)
  {
    errors.push_back("the surface is open: " +
      Counted(d.BoundaryEdges, "boundary edge", "boundary edges") +
      "; close it, e.g. with vtkFillHolesFilter");
  }
  if (d.NonManifoldEdges > 0)
  {
    errors.push_back(Counted(d.NonManifoldEdges, "non-manifold edge (shared by more than two triangles)",
                       "non-manifold edges (shared by more than two triangles)") +
      "; locate them with vtkFeatureEdges (NonManifoldEdgesOn) and repair the surface");
  }
  if (d.NonManifoldVertices > 0)
  {
    errors.push_back(Counted(d.NonManifoldVertices, "non-manifold vertex (its triangles form several fans)",
                       "non-manifold vertices (their triangles form several fans)") +
      "; split or repair them before meshing");
  }
  if (d.Components > 1)
  {
    errors.push_back("the surface has " + std::to_string(d.Components) +
      " connected components; keep one, e.g. with vtkPolyDataConnectivityFilter "
      "(SetExtractionModeToLargestRegion)");
  }
  if (d.NonOrientable)
  {
    errors.push_back("the surface is not orientable (like a Klein bottle): " +
      Counted(d.InconsistentEdges, "edge is", "edges are") +
      " traversed in the same direction by both triangles, and no orientation of the triangles fixes that; "
      "it cannot bound a volume");
  }
  else if (d.InconsistentEdges > 0)
  {
    errors.push_back("inconsistent orientation: " +
      Counted(d.InconsistentEdges, "edge is", "edges are") +
      " traversed in the same direction by both triangles; orient the surface, e.g. with "
      "vtkPolyDataNormals (ConsistencyOn, AutoOrientNormalsOn)");
  }
  return errors;
}

std::vector<std::string> SurfaceReport::Warnings() const
{
  std::vector<std::string> warnings;
  if (this->TriangulatedCells > 0)
  {
    warnings.push_back("triangulated " + Counted(this->TriangulatedCells, "polygon", "polygons or strips"));
  }
  if (this->MergedPoints > 0)
  {
    warnings.push_back("merged " + Counted(this->MergedPoints, "duplicate point", "duplicate points"));
  }
  if (this->UnusedPoints > 0)
  {
    warnings.push_back("dropped " + Counted(this->UnusedPoints, "point", "points") + " used by no triangle");
  }
  if (this->ReorientedTriangles > 0)
  {
    warnings.push_back("turned over " + Counted(this->ReorientedTriangles, "triangle", "triangles") +
      " oriented against their neighbours");
  }
  if (this->FlippedInward)
  {
    warnings.push_back("the surface was oriented inward (negative enclosed volume); flipped it outward");
  }
  return warnings;
}

namespace
{
// Per point, whether a triangle uses it; the used points that are not finite are counted in `d`.
std::vector<char> UsedPoints(const TriangleMesh& input, SurfaceDefects& d)
{
  const int np = input.NumberOfPoints();
  std::vector<char> used(np, 0);
  for (const Triangle& t : input.Triangles)
  {
    for (int v : t)
    {
      if (v >= 0 && v < np)
      {
        used[v] = 1;
      }
    }
  }
  for (int i = 0; i < np; ++i)
  {
    const Vec3& p = input.Points[i];
    if (used[i] && !(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
    {
      ++d.NonFinitePoints;
    }
  }
  return used;
}

// Merges exact duplicates among the used points: lossless, deterministic (sorted by coordinates, then by index).
// The kept points go to output.Points in the order of the input, so that a clean input keeps its numbering; the
// result maps every input point to its output index (−1: unused).
std::vector<int> MergeDuplicatePoints(const TriangleMesh& input, const std::vector<char>& used, TriangleMesh& output,
  std::vector<int>& sourcePoint, SurfaceReport& report)
{
  const int np = input.NumberOfPoints();
  const bool finite = report.Defects.NonFinitePoints == 0;
  std::vector<int> order;
  order.reserve(np);
  for (int i = 0; i < np; ++i)
  {
    if (used[i])
    {
      order.push_back(i);
    }
    else
    {
      ++report.UnusedPoints;
    }
  }
  if (finite) // NaN breaks the ordering, and nothing is merged on such input anyway
  {
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return std::tie(input.Points[a], a) < std::tie(input.Points[b], b);
    });
  }
  std::vector<int> representative(np, -1);
  for (size_t k = 0; k < order.size(); ++k)
  {
    const int i = order[k];
    if (k > 0 && input.Points[order[k - 1]] == input.Points[i] && finite)
    {
      representative[i] = representative[order[k - 1]];
      ++report.MergedPoints;
    }
    else
    {
      representative[i] = i;
    }
  }
  std::vector<int> newIndex(np, -1);
  for (int i = 0; i < np; ++i)
  {
    if (used[i] && representative[i] == i)
    {
      newIndex[i] = static_cast<int>(sourcePoint.size());
      sourcePoint.push_back(i);
      output.Points.push_back(input.Points[i]);
    }
  }
  std::vector<int> merged(np, -1);
  for (int i = 0; i < np; ++i)
  {
    merged[i] = representative[i] >= 0 ? newIndex[representative[i]] : -1;
  }
  return merged;
}

// The input's triangles in the output's numbering (−1 for an index out of range), into output.Triangles; the
// degenerate ones (a repeated or missing vertex, or no area) are counted in `d`. @return those with three distinct
// vertices.
std::vector<Triangle> ReindexTriangles(const TriangleMesh& input, const std::vector<int>& merged, TriangleMesh& output,
  SurfaceReport& report)
{
  const int np = input.NumberOfPoints();
  const int nt = input.NumberOfTriangles();
  SurfaceDefects& d = report.Defects;
  const double diagonal = report.BoundingBoxDiagonal;
  // Below this, an area is rounding noise of the coordinates, not geometry.
  const double areaFloor = 1e-14 * diagonal * diagonal;
  output.Triangles.reserve(nt);
  std::vector<Triangle> valid;
  for (const Triangle& t : input.Triangles)
  {
    Triangle r{ -1, -1, -1 };
    bool inRange = true;
    for (int k = 0; k < 3; ++k)
    {
      inRange = inRange && t[k] >= 0 && t[k] < np;
      r[k] = inRange ? merged[t[k]] : -1;
    }
    output.Triangles.push_back(r);
  }
  for (int t = 0; t < nt; ++t)
  {
    const Triangle& r = output.Triangles[t];
    const bool repeated = r[0] < 0 || r[1] < 0 || r[2] < 0 || r[0] == r[1] || r[1] == r[2] || r[0] == r[2];
    if (repeated || (d.NonFinitePoints == 0 && !(TriangleArea(output, t) > areaFloor)))
    {
      ++d.DegenerateTriangles;
    }
    if (!repeated)
    {
      valid.push_back(r);
    }
  }
  return valid;
}

// Boundary, non-manifold and inconsistently oriented edges of `valid` (whose topology `topology` is).
void CountEdgeDefects(const MeshTopology& topology, const std::vector<Triangle>& valid, SurfaceDefects& d)
{
  const CompressedRows& edgeTriangles = topology.GetEdgeTriangles();
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    const int uses = edgeTriangles.RowSize(e);
    if (uses == 1)
    {
      ++d.BoundaryEdges;
    }
    else if (uses > 2)
    {
      ++d.NonManifoldEdges;
    }
    else
    {
      const auto& ab = topology.GetEdgeVertices()[e];
      const int* t = edgeTriangles.RowBegin(e);
      if (Direction(valid[t[0]], ab[0], ab[1]) == Direction(valid[t[1]], ab[0], ab[1]))
      {
        ++d.InconsistentEdges;
      }
    }
  }
}

// A vertex is manifold when its triangles, joined through the edges at that vertex, form one fan.
int CountNonManifoldVertices(const MeshTopology& topology, const std::vector<Triangle>& valid)
{
  int count = 0;
  const CompressedRows& vertexTriangles = topology.GetVertexTriangles();
  for (int v = 0; v < topology.NumberOfPoints(); ++v)
  {
    const int* begin = vertexTriangles.RowBegin(v);
    const int n = vertexTriangles.RowSize(v);
    if (n < 2)
    {
      continue;
    }
    UnionFind fans(n);
    for (int i = 0; i < n; ++i)
    {
      for (int j = i + 1; j < n; ++j)
      {
        // Two triangles at v share an edge at v when they share a second vertex.
        const Triangle& a = valid[begin[i]];
        const Triangle& b = valid[begin[j]];
        int shared = 0;
        for (int x : a)
        {
          shared += (x != v && (x == b[0] || x == b[1] || x == b[2])) ? 1 : 0;
        }
        if (shared > 0)
        {
          fans.Join(i, j);
        }
      }
    }
    int roots = 0;
    for (int i = 0; i < n; ++i)
    {
      roots += fans.Find(i) == i ? 1 : 0;
    }
    count += roots > 1 ? 1 : 0;
  }
  return count;
}

// Connected components of `points` points joined by the triangles (an isolated point counts as one).
int CountComponents(int points, const std::vector<Triangle>& valid)
{
  UnionFind components(points);
  for (const Triangle& t : valid)
  {
    components.Join(t[0], t[1]);
    components.Join(t[1], t[2]);
  }
  int count = 0;
  for (int i = 0; i < points; ++i)
  {
    count += components.Find(i) == i ? 1 : 0;
  }
  return count;
}
} // namespace

bool PrepareSurface(const TriangleMesh& input, int nonTriangleCells, TriangleMesh& output,
  std::vector<int>& sourcePoint, SurfaceReport& report, std::unique_ptr<MeshTopology>* topologyOut)
{
  if (topologyOut)
  {
    topologyOut->reset();
  }
  const int triangulated = report.TriangulatedCells;
  report = SurfaceReport();
  report.TriangulatedCells = triangulated;
  SurfaceDefects& d = report.Defects;
  d.NonTriangleCells = nonTriangleCells;
  output = TriangleMesh();
  sourcePoint.clear();
  if (input.NumberOfPoints() == 0 || input.NumberOfTriangles() == 0)
  {
    d.Empty = true;
    return false;
  }

  const std::vector<char> used = UsedPoints(input, d);
  const std::vector<int> merged = MergeDuplicatePoints(input, used, output, sourcePoint, report);
  report.BoundingBoxDiagonal = BoundingBoxDiagonal(output.Points);
  const std::vector<Triangle> valid = ReindexTriangles(input, merged, output, report);

  // Topology on the triangles that have three distinct vertices.
  TriangleMesh topologyMesh;
  topologyMesh.Points = output.Points;
  topologyMesh.Triangles = valid;
  MeshTopology topology(topologyMesh);
  CountEdgeDefects(topology, valid, d);
  d.NonManifoldVertices = CountNonManifoldVertices(topology, valid);
  d.Components = CountComponents(output.NumberOfPoints(), valid);

  // Consistent orientation is only defined, and only fixable losslessly, on an otherwise valid closed surface.
  SurfaceDefects otherwise = d;
  otherwise.InconsistentEdges = 0;
  if (d.InconsistentEdges > 0 && otherwise.IsValid())
  {
    d.NonOrientable = !OrientConsistently(topology, output.Triangles, report.ReorientedTriangles);
    d.InconsistentEdges = d.NonOrientable ? d.InconsistentEdges : 0;
  }
  // Inward orientation is only defined, and only fixable losslessly, on an otherwise valid closed surface.
  // Triangles with an out-of-range index are in `output` still (counted as degenerate): only `valid` is read then.
  report.SignedVolume = SignedVolume(d.IsValid() ? output : topologyMesh);
  if (d.IsValid() && report.SignedVolume < 0.0)
  {
    for (Triangle& t : output.Triangles)
    {
      std::swap(t[1], t[2]);
    }
    report.FlippedInward = true;
    report.SignedVolume = -report.SignedVolume;
  }
  if (topologyOut && d.IsValid())
  {
    // Valid, every triangle was kept: the checks' topology is the output's, unless triangles were turned over
    // (a triangle's edge k is the one opposite its corner k).
    const bool turned = report.FlippedInward || report.ReorientedTriangles > 0;
    *topologyOut = std::make_unique<MeshTopology>(turned ? MeshTopology(output) : std::move(topology));
  }
  return d.IsValid();
}

} // namespace polycubehex
