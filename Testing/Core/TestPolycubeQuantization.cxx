// PolycubeQuantization: chart planes go to integers in order, distinct planes never share an integer even when
// rounding would merge them (a step of a fifth of a cell), coplanar charts share theirs, and every chart stays
// planar at its integer.
#include "Hex/PolycubeQuantization.h"
#include "TestHarness.h"

#include <cmath>
#include <set>

using namespace polycubehex;

namespace
{
// One small axis-aligned triangle facing `label`, in the plane at `value` of the label's axis.
void AddFace(TriangleMesh& mesh, std::vector<int>& labels, int label, double value, double u, double v)
{
  const int d = label / 2, d1 = (d + 1) % 3, d2 = (d + 2) % 3;
  const int first = mesh.NumberOfPoints();
  for (int k = 0; k < 3; ++k)
  {
    Vec3 p{ 0.0, 0.0, 0.0 };
    p[d] = value;
    p[d1] = u + (k == 1 ? 0.5 : 0.0);
    p[d2] = v + (k == 2 ? 0.5 : 0.0);
    mesh.Points.push_back(p);
  }
  // Counter-clockwise around +d; reversed for −d.
  mesh.Triangles.push_back(label % 2 == 0 ? Triangle{ first, first + 1, first + 2 } : Triangle{ first, first + 2, first + 1 });
  labels.push_back(label);
}
} // namespace

int main()
{
  TriangleMesh mesh;
  std::vector<int> labels;
  // Z planes at 0, 1.0, 1.2 (a step of 0.2 cells: rounding alone would merge it with 1.0), 1.2 again (a coplanar
  // chart elsewhere) and 3.6; X planes at -0.3 and 2.7.
  AddFace(mesh, labels, 5, 0.0, 0.0, 0.0);
  AddFace(mesh, labels, 4, 1.0, 0.0, 0.0);
  AddFace(mesh, labels, 4, 1.2, 1.0, 0.0);
  AddFace(mesh, labels, 4, 1.2, 2.0, 1.0);
  AddFace(mesh, labels, 4, 3.6, 0.0, 2.0);
  AddFace(mesh, labels, 1, -0.3, 0.0, 0.0);
  AddFace(mesh, labels, 0, 2.7, 0.0, 2.2);
  const MeshTopology topology(mesh);
  const QuantizedPolycube q = QuantizePolycube(mesh, topology, labels, 1.0);

  CHECK_EQUAL(q.Planes[2].size(), size_t(4)); // 0, 1.0, 1.2, 3.6: the two charts at 1.2 are one plane
  CHECK_EQUAL(q.Snapped[2].size(), size_t(4));
  for (size_t i = 1; i < q.Snapped[2].size(); ++i)
  {
    CHECK(q.Snapped[2][i] > q.Snapped[2][i - 1]); // order kept, distinct planes distinct
  }
  CHECK_EQUAL(q.Snapped[2][0], 0);
  CHECK_EQUAL(q.Snapped[2][1], 1);
  CHECK_EQUAL(q.Snapped[2][2], 2); // pushed one cell up instead of collapsing onto 1
  CHECK_EQUAL(q.Snapped[2][3], 4); // 3.6 rounds to 4 cells above the lowest plane
  CHECK_EQUAL(q.Snapped[0][0], 0);
  CHECK_EQUAL(q.Snapped[0][1], 3); // 2.7 − (−0.3) = 3 cells
  CHECK_EQUAL(q.Origin[2], 0.0);
  CHECK_EQUAL(q.Origin[0], -0.3);
  CHECK_EQUAL(q.FlippedTriangles, 0);
  // Every chart planar at an integer; the coplanar charts at the same one.
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const int d = labels[t] / 2;
    std::set<double> values;
    for (int v : mesh.Triangles[t])
    {
      values.insert(q.Lattice[v][d]);
    }
    CHECK_EQUAL(values.size(), size_t(1));
    CHECK_EQUAL(*values.begin(), std::round(*values.begin()));
  }
  CHECK_EQUAL(q.Lattice[mesh.Triangles[2][0]][2], q.Lattice[mesh.Triangles[3][0]][2]);
  // Free coordinates follow the piecewise-linear map through the planes: the +X face spans z in [2.2, 2.7],
  // between the Z planes 1.2 → 2 and 3.6 → 4, so z = 2.2 → 2 + 1.0 / 2.4 · 2 and 2.7 → 2 + 1.5 / 2.4 · 2.
  CHECK_NEAR(q.Lattice[mesh.Triangles[6][0]][2], 2.0 + 2.0 * 1.0 / 2.4, 1e-12);
  CHECK_NEAR(q.Lattice[mesh.Triangles[6][2]][2], 2.0 + 2.0 * 1.5 / 2.4, 1e-12);
  return testharness::Finish("TestPolycubeQuantization");
}
