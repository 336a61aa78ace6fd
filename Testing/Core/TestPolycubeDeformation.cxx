// PolycubeDeformation: a box whose points are jittered deforms back to a box, every chart on one plane, the
// planes in order and no triangle flipped. An anchored re-solve holds the anchored vertices exactly, and when its
// anchor splits one chart plane in two (as a relabelling that merges two charts leaves it), that plane is solved
// for, and the fit puts it back where the edges ask. A fit that flips more than the caller's hopeless bound is
// returned without the single-vertex untangling. The fit of a sphere with scattered wrong labels (solves, chart
// relaxation and single-vertex untangling, each in parallel) gives the same coordinates bit for bit on one thread
// and on all.
#include "Mesh/Curvature.h"
#include "Common/Parallel.h"
#include "Polycube/PolycubeDeformation.h"
#include "TestHarness.h"
#include "TestMeshes.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <thread>

using namespace polycubehex;

namespace
{
// The spread of the d-coordinates of the vertices of the triangles labelled `label`.
double PlaneSpread(const TriangleMesh& mesh, const std::vector<int>& labels, const std::vector<Vec3>& x, int label,
  double* mean = nullptr)
{
  const int d = label / 2;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0.0;
  int count = 0;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    if (labels[t] == label)
    {
      for (int v : mesh.Triangles[t])
      {
        lo = std::min(lo, x[v][d]);
        hi = std::max(hi, x[v][d]);
        sum += x[v][d];
        ++count;
      }
    }
  }
  if (mean)
  {
    *mean = sum / count;
  }
  return hi - lo;
}

// Every triangle labelled by its normal's nearest axis direction, but about one in eight by a random label: the fit
// folds around those, so that the single-vertex untangling sweeps hundreds of vertices.
void OneThreadAndAll()
{
  const TriangleMesh sphere = testmeshes::Icosphere(4);
  const MeshTopology topology(sphere);
  const std::vector<Vec3> normals = TriangleNormals(sphere);
  std::vector<int> labels(sphere.NumberOfTriangles());
  std::uint32_t state = 2024u;
  for (int t = 0; t < sphere.NumberOfTriangles(); ++t)
  {
    int best = 0;
    for (int label = 1; label < 6; ++label)
    {
      const double sign = label % 2 == 0 ? 1.0 : -1.0, bestSign = best % 2 == 0 ? 1.0 : -1.0;
      best = sign * normals[t][label / 2] > bestSign * normals[t][best / 2] ? label : best;
    }
    state = state * 1664525u + 1013904223u;
    labels[t] = (state >> 29) == 0 ? static_cast<int>((state >> 8) % 6) : best;
  }
  const PolycubeSurface fitted = DeformToPolycube(sphere, topology, labels, {}, {}, nullptr, 0);
  CHECK(fitted.FlippedTriangles >= 100);
  const PolycubeSurface all = DeformToPolycube(sphere, topology, labels, {});
  CHECK(all.Solved && all.FlippedTriangles < fitted.FlippedTriangles);
  // Enough shares of the cores that every parallel loop of this thread runs on one thread.
  std::vector<std::unique_ptr<CoreShare>> shares;
  for (unsigned k = 0; k < std::max(1u, std::thread::hardware_concurrency()); ++k)
  {
    shares.push_back(std::make_unique<CoreShare>());
  }
  const PolycubeSurface one = DeformToPolycube(sphere, topology, labels, {});
  CHECK(one.Coordinates == all.Coordinates);
  CHECK_EQUAL(one.FlippedTriangles, all.FlippedTriangles);
}
} // namespace

int main()
{
  OneThreadAndAll();
  constexpr int n = 8;
  std::vector<int> labels;
  TriangleMesh mesh = testmeshes::GridBox(n, 2.0, 1.0, 1.5, labels);
  // A deterministic jitter of a fifth of the grid spacing, in every direction.
  std::uint32_t state = 12345u;
  auto jitter = [&]() {
    state = state * 1664525u + 1013904223u;
    return 0.2 * (static_cast<double>(state >> 8) / (1u << 24) - 0.5) / n;
  };
  for (Vec3& p : mesh.Points)
  {
    for (double& c : p)
    {
      c += jitter();
    }
  }
  const MeshTopology topology(mesh);

  const PolycubeSurface box = DeformToPolycube(mesh, topology, labels, {});
  CHECK(box.Solved);
  CHECK_EQUAL(box.FlippedTriangles, 0);
  double planes[6];
  for (int label = 0; label < 6; ++label)
  {
    CHECK(PlaneSpread(mesh, labels, box.Coordinates, label, &planes[label]) < 1e-9);
  }
  // The fit keeps the box's extents up to the jitter.
  CHECK_NEAR(planes[0] - planes[1], 2.0, 0.1);
  CHECK_NEAR(planes[2] - planes[3], 1.0, 0.1);
  CHECK_NEAR(planes[4] - planes[5], 1.5, 0.1);

  // Anchored on the box itself, with the vertices of the +Z face near its middle (x within one grid step of
  // 1) free: the anchored vertices do not move at all.
  DeformationAnchor anchor;
  anchor.Coordinates = &box.Coordinates;
  anchor.Free.assign(mesh.NumberOfPoints(), 0);
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    for (int v : mesh.Triangles[t])
    {
      if (labels[t] == 4 && std::abs(mesh.Points[v][0] - 1.0) < 1.5 * 2.0 / n)
      {
        anchor.Free[v] = 1;
      }
    }
  }
  const int free = static_cast<int>(std::count(anchor.Free.begin(), anchor.Free.end(), 1));
  CHECK(free > 0 && free < mesh.NumberOfPoints() / 4);
  const PolycubeSurface held = DeformToPolycube(mesh, topology, labels, {}, {}, &anchor);
  CHECK(held.Solved);
  CHECK_EQUAL(held.FlippedTriangles, 0);
  bool exact = true;
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    exact = exact && (anchor.Free[v] || held.Coordinates[v] == box.Coordinates[v]);
  }
  CHECK(exact);

  // The same anchor with the +Z face's half x < 1 raised by a tenth: the anchor holds two +Z planes, which the
  // labels make one. That plane is solved for: the +Z face is flat again, at the height its side edges ask
  // (the box's), and every anchored vertex off that face, and every anchored coordinate but z on it, stays.
  std::vector<Vec3> split = box.Coordinates;
  std::vector<char> onTop(mesh.NumberOfPoints(), 0);
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    for (int v : mesh.Triangles[t])
    {
      onTop[v] = onTop[v] || labels[t] == 4;
    }
  }
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (onTop[v] && mesh.Points[v][0] < 1.0)
    {
      split[v][2] += 0.1;
    }
  }
  anchor.Coordinates = &split;
  const PolycubeSurface merged = DeformToPolycube(mesh, topology, labels, {}, {}, &anchor);
  CHECK(merged.Solved);
  CHECK_EQUAL(merged.FlippedTriangles, 0);
  double top = 0.0;
  CHECK(PlaneSpread(mesh, labels, merged.Coordinates, 4, &top) < 1e-9);
  CHECK_NEAR(top, planes[4], 1e-9);
  bool kept = true;
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (anchor.Free[v])
    {
      continue;
    }
    for (int d = 0; d < 3; ++d)
    {
      kept = kept && ((onTop[v] && d == 2) || merged.Coordinates[v][d] == split[v][d]);
    }
  }
  CHECK(kept);

  // A vertex of the polycube edge between the +Z and +X faces (and its neighbours' triangles on those faces only)
  // dragged two and a half grid steps along the edge: the fit follows the dragged edges and folds the triangles
  // around it, which the chart relaxation cannot reach (it moves chart interiors only) and the single-vertex
  // untangling unfolds, unless the fit flips more than `hopelessFlips` (then the surface comes back as fitted);
  // a bound the fit stays within changes nothing.
  TriangleMesh dragged = mesh;
  int onEdge = -1;
  const CompressedRows& vertexTriangles = topology.GetVertexTriangles();
  for (int v = 0; v < mesh.NumberOfPoints() && onEdge < 0; ++v)
  {
    bool top = false, side = false, others = false;
    for (const int* t = vertexTriangles.RowBegin(v); t != vertexTriangles.RowEnd(v); ++t)
    {
      top = top || labels[*t] == 4;
      side = side || labels[*t] == 0;
      for (int w : mesh.Triangles[*t])
      {
        for (const int* u = vertexTriangles.RowBegin(w); u != vertexTriangles.RowEnd(w); ++u)
        {
          others = others || (labels[*u] != 4 && labels[*u] != 0);
        }
      }
    }
    onEdge = top && side && !others ? v : -1;
  }
  CHECK(onEdge >= 0);
  dragged.Points[onEdge][1] += 2.5 * 1.0 / n;
  const PolycubeSurface untangled = DeformToPolycube(dragged, topology, labels, {});
  const PolycubeSurface fitted = DeformToPolycube(dragged, topology, labels, {}, {}, nullptr, 0);
  CHECK(untangled.Solved && fitted.Solved);
  CHECK(fitted.FlippedTriangles > 0);
  CHECK_EQUAL(untangled.FlippedTriangles, 0);
  const PolycubeSurface within = DeformToPolycube(dragged, topology, labels, {}, {}, nullptr, fitted.FlippedTriangles);
  CHECK(within.Coordinates == untangled.Coordinates);
  return testharness::Finish("TestPolycubeDeformation");
}
