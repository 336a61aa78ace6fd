// The labeling's repair and check. On an icosphere whose triangle normals carry noise, the nearest-axis labels are
// a box speckled with spikes and islands; the repair leaves the box: 6 charts, 8 corners, valid. And the repair
// and the check give the same labels, counts and corners as plain versions of them (every triangle swept every
// time, chart adjacency in ordered maps and sets), on that sphere and on scattered labels of a subdivided box.
#include "PolycubeLabeling.h"
#include "SegmentConnectivity.h"
#include "TestHarness.h"
#include "TestMeshes.h"

#include <algorithm>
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

// RepairLabeling as written before session 16 (PolycubeLabeling.h documents the moves).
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
  return testharness::Finish("TestPolycubeLabeling");
}
