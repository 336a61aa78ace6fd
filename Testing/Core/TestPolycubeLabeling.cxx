// The labeling's repair and check. On an icosphere whose triangle normals carry noise, the nearest-axis labels are
// a box speckled with spikes and islands; the repair leaves the box: 6 charts, 8 corners, valid. And the repair
// and the check give the same labels, counts and corners as plain versions of them (every triangle swept every
// time, chart adjacency in ordered maps and sets), on that sphere and on scattered labels of a subdivided box.
// On a cone, the labels that no normal asks for: the stray generator and the apex's cap (TestCone).
#include "Mesh/Curvature.h"
#include "Polycube/PolycubeLabeling.h"
#include "Segmentation/SegmentConnectivity.h"
#include "TestHarness.h"
#include "TestMeshes.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <numeric>
#include <random>
#include <set>

using namespace polycubehex;

namespace
{
bool Opposite(int a, int b)
{
  return a != b && a / 2 == b / 2;
}

// RepairLabeling as written before its incremental rewrite, which must give the same labels (PolycubeLabeling.h
// documents the moves).
int PlainRepair(const MeshTopology& topology, const WeightedGraph& triangles, double minimumChartArea, int maxPasses,
  std::vector<int>& labels)
{
  const double total = std::accumulate(triangles.ElementWeights.begin(), triangles.ElementWeights.end(), 0.0);
  const CompressedRows& edgeNeighbours = topology.GetTriangleEdgeNeighbors();
  int changedPasses = 0;
  for (int pass = 0; pass < maxPasses; ++pass)
  {
    bool changed = false;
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
      const bool small = area[c] < 0.05 * total;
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

// CheckLabeling's chart counts and corners, with sets.
void CheckAgainstPlain(const TriangleMesh& mesh, const MeshTopology& topology, const WeightedGraph& triangles,
  const std::vector<int>& labels, const LabelingCheck& check)
{
  std::vector<int> charts;
  const int count = LabelComponents(triangles, labels, charts);
  CHECK_EQUAL(check.NumberOfCharts, count);
  CHECK(check.Charts == charts);
  std::set<std::pair<int, int>> adjacent;
  for (const auto& e : triangles.Edges)
  {
    const int a = charts[e[0]], b = charts[e[1]];
    if (a != b)
    {
      adjacent.emplace(std::min(a, b), std::max(a, b));
    }
  }
  std::vector<int> neighbours(count, 0);
  int opposite = 0;
  for (const auto& p : adjacent)
  {
    ++neighbours[p.first];
    ++neighbours[p.second];
    opposite += Opposite(labels[std::find(charts.begin(), charts.end(), p.first) - charts.begin()],
                  labels[std::find(charts.begin(), charts.end(), p.second) - charts.begin()])
      ? 1
      : 0;
  }
  CHECK_EQUAL(check.OppositeBoundaries, opposite);
  CHECK_EQUAL(check.ChartsWithFewNeighbours,
    static_cast<int>(std::count_if(neighbours.begin(), neighbours.end(), [](int k) { return k < 4; })));
  const CompressedRows& vertexTriangles = topology.GetVertexTriangles();
  std::vector<char> corner(mesh.NumberOfPoints(), 0);
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    std::set<int> around;
    for (const int* t = vertexTriangles.RowBegin(v); t != vertexTriangles.RowEnd(v); ++t)
    {
      around.insert(charts[*t]);
    }
    corner[v] = around.size() >= 3 ? 1 : 0;
  }
  CHECK(check.IsCorner == corner);
  CHECK_EQUAL(check.NumberOfCorners, static_cast<int>(std::count(corner.begin(), corner.end(), 1)));
}

// The triangles' unit normals, one row each, as the polycube's labeling reads them.
Eigen::MatrixXd NormalRows(const TriangleMesh& mesh)
{
  const std::vector<Vec3> normals = TriangleNormals(mesh);
  Eigen::MatrixXd rows(mesh.NumberOfTriangles(), 3);
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    rows.row(t) = Eigen::RowVector3d(normals[t][0], normals[t][1], normals[t][2]);
  }
  return rows;
}

// A cone pointing +x (radius 0.8, height 2): its side's normals lie atan(0.8 / 2) = 21.8° from the radial direction,
// 68.2° from +x, so no normal is near +x. A +x chart on the side (what the CVT's +x generator does when it strays,
// as on vtkConeSource's tessellation: TestGHBECVTPolycube) is found by StrayLabels; without that generator the CVT
// labels the side ±y, ±z by quadrant and the base −x; the apex is then a tip where all four side labels meet,
// whose cap gives the box of the cone: 6 charts, 8 corners, valid.
void TestCone()
{
  const TriangleMesh cone = testmeshes::Cone(64, 12, 0.8, 2.0);
  const MeshTopology topology(cone);
  const WeightedGraph triangles = TriangleGraph(cone, topology);
  const int nt = cone.NumberOfTriangles();
  const Eigen::MatrixXd normals = NormalRows(cone);
  const CompressedRows& edgeNeighbours = topology.GetTriangleEdgeNeighbors();
  const double pi = std::acos(-1.0);
  auto azimuth = [&](int t) { return std::atan2(normals(t, 2), normals(t, 1)) * 180.0 / pi; };
  std::vector<int> strayed(nt);
  for (int t = 0; t < nt; ++t)
  {
    const bool quadrant = normals(t, 0) > 0.0 && azimuth(t) > 0.0 && azimuth(t) < 90.0;
    strayed[t] = quadrant ? 0 : NearestLabel(normals.row(t).transpose());
  }
  const std::vector<char> stray = StrayLabels(edgeNeighbours, triangles.ElementWeights, normals, strayed);
  CHECK(stray == std::vector<char>({ 1, 0, 0, 0, 0, 0 }));
  // A small chart far from its label is the repair's, not a stray: an eighth of the quadrant is under 5% of the area.
  for (int t = 0; t < nt; ++t)
  {
    strayed[t] = strayed[t] == 0 && azimuth(t) > 11.25 ? NearestLabel(normals.row(t).transpose()) : strayed[t];
  }
  CHECK(StrayLabels(edgeNeighbours, triangles.ElementWeights, normals, strayed) == std::vector<char>(6, 0));

  const CompressedRows rings = topology.TriangleRings(2);
  CVTParameters cvt;
  cvt.Eta = 0.4;
  std::vector<int> labels = LabelByCVT(normals, rings, cvt, {}, stray).Labels;
  CHECK(StrayLabels(edgeNeighbours, triangles.ElementWeights, normals, labels) == std::vector<char>(6, 0));
  int offQuadrant = 0;
  for (int t = 0; t < nt; ++t)
  {
    CHECK(labels[t] != 0);
    // Away from the quadrants' borders (5° of azimuth), every side triangle has its nearest label.
    const double fromBorder = std::abs(std::remainder(azimuth(t) - 45.0, 90.0));
    offQuadrant += normals(t, 0) > 0.0 && fromBorder > 5.0 && labels[t] != NearestLabel(normals.row(t).transpose());
  }
  std::cout << "cone: " << offQuadrant << " side triangles off their quadrant's label\n";
  CHECK_EQUAL(offQuadrant, 0);

  // Ring by ring from the apex: the fan (1/12 of the way to the rim, (1/12)² of the side's area, 0.51% of the
  // whole) is below the cap's 0.8%, the second ring reaches (2/12)² = 2.0%: the cap is the side within 2/12 of
  // the apex, by similar triangles.
  const std::vector<int> beforeCaps = labels;
  const double capFraction = 0.008;
  CHECK_EQUAL(CapTips(cone, topology, triangles.ElementWeights, normals, capFraction, labels), 1);
  double total = 0.0, side = 0.0, capArea = 0.0, capOutside = 0.0;
  for (int t = 0; t < nt; ++t)
  {
    total += triangles.ElementWeights[t];
    side += normals(t, 0) > 0.0 ? triangles.ElementWeights[t] : 0.0;
    bool near = true;
    for (int v : cone.Triangles[t])
    {
      near = near && cone.Points[v][0] >= 2.0 * 10.0 / 12.0 - 1e-12;
    }
    if (labels[t] != beforeCaps[t])
    {
      CHECK_EQUAL(labels[t], 0);
      capArea += triangles.ElementWeights[t];
      capOutside += near ? 0.0 : triangles.ElementWeights[t];
    }
  }
  std::cout << "cone: cap " << capArea / total << " of the area\n";
  CHECK(std::abs(capArea - side * 4.0 / 144.0) < 1e-12 * total);
  CHECK_EQUAL(capOutside, 0.0);
  RepairLabeling(topology, triangles, 0.002, 50, labels);
  const LabelingCheck check = CheckLabeling(cone, topology, triangles, labels);
  CHECK(check.Valid());
  CHECK_EQUAL(check.NumberOfCharts, 6);
  CHECK_EQUAL(check.NumberOfCorners, 8);
  // Once capped, the apex is no tip.
  CHECK_EQUAL(CapTips(cone, topology, triangles.ElementWeights, normals, capFraction, labels), 0);
}

// No stray and no tip where every axis has its normals: the icosphere, and the CVT labels of one whose vertices
// moved radially by uniform noise of RMS 1.5 edge lengths (0.031), where speckles of all four labels of two axes
// meet at many vertices (without CapTips' condition on the charts' size 4 of them were tips).
void TestSphereUntouched()
{
  TriangleMesh rough = testmeshes::Icosphere(4);
  std::mt19937 noise(5);
  std::uniform_real_distribution<double> radial(-0.081, 0.081);
  for (Vec3& p : rough.Points)
  {
    const double scale = 1.0 + radial(noise);
    for (double& c : p)
    {
      c *= scale;
    }
  }
  for (const TriangleMesh& sphere : { testmeshes::Icosphere(3), rough })
  {
    const MeshTopology topology(sphere);
    const WeightedGraph triangles = TriangleGraph(sphere, topology);
    const Eigen::MatrixXd normals = NormalRows(sphere);
    CVTParameters cvt;
    cvt.Eta = 0.4;
    std::vector<int> labels = LabelByCVT(normals, topology.TriangleRings(2), cvt).Labels;
    CHECK(StrayLabels(topology.GetTriangleEdgeNeighbors(), triangles.ElementWeights, normals, labels) ==
      std::vector<char>(6, 0));
    const std::vector<int> before = labels;
    CHECK_EQUAL(CapTips(sphere, topology, triangles.ElementWeights, normals, 0.008, labels), 0);
    CHECK(labels == before);
  }
}

void Compare(const TriangleMesh& mesh, const std::vector<int>& labels, const char* what)
{
  const MeshTopology topology(mesh);
  const WeightedGraph triangles = TriangleGraph(mesh, topology);
  CheckAgainstPlain(mesh, topology, triangles, labels, CheckLabeling(mesh, topology, triangles, labels));
  std::vector<int> repaired = labels, plain = labels;
  const int passes = RepairLabeling(topology, triangles, 0.002, 50, repaired);
  const int plainPasses = PlainRepair(topology, triangles, 0.002, 50, plain);
  std::cout << what << ": " << passes << " repair passes\n";
  CHECK(passes > 2);
  CHECK_EQUAL(passes, plainPasses);
  CHECK(repaired == plain);
  CheckAgainstPlain(mesh, topology, triangles, repaired, CheckLabeling(mesh, topology, triangles, repaired));
}
} // namespace

int main()
{
  const TriangleMesh sphere = testmeshes::Icosphere(4);
  std::mt19937 random(9);
  std::normal_distribution<double> gaussian;
  std::vector<int> speckled(sphere.NumberOfTriangles());
  for (int t = 0; t < sphere.NumberOfTriangles(); ++t)
  {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int v : sphere.Triangles[t])
    {
      centre += Eigen::Vector3d(sphere.Points[v].data());
    }
    const Eigen::Vector3d noise(gaussian(random), gaussian(random), gaussian(random));
    speckled[t] = NearestLabel(centre.normalized() + 0.25 * noise);
  }
  {
    const MeshTopology topology(sphere);
    const WeightedGraph triangles = TriangleGraph(sphere, topology);
    std::vector<int> labels = speckled;
    CHECK(!CheckLabeling(sphere, topology, triangles, labels).Valid());
    RepairLabeling(topology, triangles, 0.002, 50, labels);
    const LabelingCheck check = CheckLabeling(sphere, topology, triangles, labels);
    CHECK(check.Valid());
    CHECK_EQUAL(check.NumberOfCharts, 6);
    CHECK_EQUAL(check.NumberOfCorners, 8);
  }
  Compare(sphere, speckled, "noisy sphere");
  // A subdivided box whose labels are scattered: one triangle in five takes a random label.
  std::vector<int> boxLabels;
  const TriangleMesh box = testmeshes::GridBox(12, 1.0, 2.0, 3.0, boxLabels);
  std::uniform_int_distribution<int> pick(0, 4), label(0, 5);
  for (int& l : boxLabels)
  {
    l = pick(random) == 0 ? label(random) : l;
  }
  Compare(box, boxLabels, "scattered box");
  TestCone();
  TestSphereUntouched();
  return testharness::Finish("TestPolycubeLabeling");
}
