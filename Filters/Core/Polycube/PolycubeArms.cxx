#include "Polycube/PolycubeArms.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace polycubehex
{

namespace
{
constexpr double BranchLengthInRadii = 2.0;
constexpr double ArmChartShare = 0.9;
constexpr double BranchFaceFloor = 0.5; // of the branch's radius squared

// The radius above which a run from an end has entered the body: twice the run's median radius so far.
constexpr double BodyRadiusFactor = 2.0;

double Median(std::vector<double> values)
{
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// The limb along `points` (its base first), its arc lengths and radii.
SkeletonLimb MakeLimb(const SkeletonGraph& skeleton, const std::vector<double>& radius, std::vector<int> points)
{
  SkeletonLimb limb;
  limb.ArcLength.assign(points.size(), 0.0);
  std::vector<double> radii;
  for (size_t i = 1; i < points.size(); ++i)
  {
    limb.ArcLength[i] = limb.ArcLength[i - 1] + Distance(skeleton.Points[points[i]], skeleton.Points[points[i - 1]]);
    radii.push_back(radius[points[i]]);
  }
  limb.Radius = Median(radii);
  limb.Base = radius[points.front()];
  limb.IsBranch = limb.ArcLength.back() > BranchLengthInRadii * limb.Radius;
  limb.Points = std::move(points);
  return limb;
}

// From end point `end` inward, while the points continue the run: up to a junction, or to the first point whose
// radius is more than BodyRadiusFactor times the run's median (the body), that point included as the base. Empty
// when the run reaches another end: the whole skeleton is one tube, no limb.
std::vector<int> RunFromEnd(const CompressedRows& adjacency, const std::vector<int>& degree,
  const std::vector<double>& radius, int end)
{
  std::vector<int> run{ end };
  std::vector<double> radii{ radius[end] };
  int previous = -1, current = end;
  for (;;)
  {
    const int* neighbour = adjacency.RowBegin(current);
    const int next = neighbour[0] != previous || adjacency.RowSize(current) == 1 ? neighbour[0] : neighbour[1];
    run.push_back(next);
    if (degree[next] >= 3 || radius[next] > BodyRadiusFactor * Median(radii))
    {
      break;
    }
    if (degree[next] == 1 || run.size() > degree.size())
    {
      return {}; // another end; or a skeleton of repeated edges, walked back and forth
    }
    radii.push_back(radius[next]);
    previous = current;
    current = next;
  }
  std::reverse(run.begin(), run.end());
  return run;
}

Vec3 Centroid(const TriangleMesh& mesh, int t)
{
  Vec3 c{ 0.0, 0.0, 0.0 };
  for (int v : mesh.Triangles[t])
  {
    for (int k = 0; k < 3; ++k)
    {
      c[k] += mesh.Points[v][k] / 3.0;
    }
  }
  return c;
}

double LimbVolume(const SkeletonLimb& limb, const std::vector<double>& radius)
{
  double volume = 0.0;
  for (size_t i = 1; i < limb.Points.size(); ++i)
  {
    const double r = radius[limb.Points[i]];
    volume += r * r * (limb.ArcLength[i] - limb.ArcLength[i - 1]);
  }
  return volume;
}

// At a junction where only limbs meet, the largest (by volume; the first on a tie) is the body's continuation. A
// limb that stopped at a thicker point needs no such rule: the body is that point's side.
void UnmarkBodies(const std::vector<int>& degree, const std::vector<double>& radius, std::vector<SkeletonLimb>& limbs)
{
  std::map<int, std::vector<size_t>> atJunction;
  for (size_t c = 0; c < limbs.size(); ++c)
  {
    if (degree[limbs[c].Points.front()] >= 3)
    {
      atJunction[limbs[c].Points.front()].push_back(c);
    }
  }
  for (const auto& [junction, members] : atJunction)
  {
    if (static_cast<int>(members.size()) < degree[junction])
    {
      continue; // the body goes on through a chain that is no limb
    }
    size_t body = members.front();
    for (size_t c : members)
    {
      body = LimbVolume(limbs[c], radius) > LimbVolume(limbs[body], radius) ? c : body;
    }
    limbs[body].IsBranch = false;
  }
}
} // namespace

std::vector<SkeletonLimb> SkeletonLimbs(const SkeletonGraph& skeleton, const std::vector<double>& radius)
{
  const std::vector<int> degree = SkeletonDegrees(skeleton);
  const CompressedRows adjacency = SkeletonAdjacency(skeleton);
  std::vector<SkeletonLimb> limbs;
  for (int end = 0; end < skeleton.NumberOfPoints(); ++end)
  {
    if (degree[end] == 1)
    {
      std::vector<int> run = RunFromEnd(adjacency, degree, radius, end);
      if (run.size() >= 2)
      {
        limbs.push_back(MakeLimb(skeleton, radius, std::move(run)));
      }
    }
  }
  UnmarkBodies(degree, radius, limbs);
  return limbs;
}

bool HasBranch(const std::vector<SkeletonLimb>& limbs)
{
  return std::any_of(limbs.begin(), limbs.end(), [](const SkeletonLimb& limb) { return limb.IsBranch; });
}

ArmCount CountArms(const TriangleMesh& mesh, const std::vector<int>& triangleSkeletonPoint,
  const SkeletonGraph& skeleton, const std::vector<SkeletonLimb>& limbs, const std::vector<int>& charts)
{
  ArmCount count;
  const int nt = mesh.NumberOfTriangles();
  std::vector<double> area(nt);
  std::map<int, double> chartArea;
  for (int t = 0; t < nt; ++t)
  {
    area[t] = TriangleArea(mesh, t);
    chartArea[charts[t]] += area[t];
  }
  for (const SkeletonLimb& limb : limbs)
  {
    if (!limb.IsBranch)
    {
      continue;
    }
    ++count.Branches;
    std::vector<char> onBranch(skeleton.NumberOfPoints(), 0);
    for (size_t i = 0; i < limb.Points.size(); ++i)
    {
      onBranch[limb.Points[i]] = limb.ArcLength[i] >= limb.Base ? 1 : 0;
    }
    // The tip: the branch's triangle farthest from its base.
    const Vec3& base = skeleton.Points[limb.Points.front()];
    int tip = -1;
    double farthest = -1.0;
    std::map<int, double> chartOnBranch;
    for (int t = 0; t < nt; ++t)
    {
      if (!onBranch[triangleSkeletonPoint[t]])
      {
        continue;
      }
      chartOnBranch[charts[t]] += area[t];
      const double d = Distance(Centroid(mesh, t), base);
      if (d > farthest)
      {
        farthest = d;
        tip = t;
      }
    }
    count.Arms += tip >= 0 && chartOnBranch[charts[tip]] >= ArmChartShare * chartArea[charts[tip]] ? 1 : 0;
  }
  return count;
}

std::vector<double> ChartAreaFloors(const TriangleMesh& mesh, const std::vector<int>& triangleSkeletonPoint,
  const SkeletonGraph& skeleton, const std::vector<SkeletonLimb>& limbs, double minimumChartArea)
{
  double total = 0.0;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    total += TriangleArea(mesh, t);
  }
  std::vector<double> pointFloor(skeleton.NumberOfPoints(), minimumChartArea * total);
  for (const SkeletonLimb& limb : limbs)
  {
    for (size_t i = 0; limb.IsBranch && i < limb.Points.size(); ++i)
    {
      if (limb.ArcLength[i] >= limb.Base)
      {
        double& floor = pointFloor[limb.Points[i]];
        floor = std::min(floor, BranchFaceFloor * limb.Radius * limb.Radius);
      }
    }
  }
  std::vector<double> floors(mesh.NumberOfTriangles());
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    floors[t] = pointFloor[triangleSkeletonPoint[t]];
  }
  return floors;
}

} // namespace polycubehex
