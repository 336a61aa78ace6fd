#include "Polycube.h"

#include "Curvature.h"
#include "PolycubeDeformation.h"
#include "PolycubeLabeling.h"
#include "SegmentConnectivity.h"

#include <algorithm>
#include <chrono>
#include <map>

namespace polycubehex
{

namespace
{
// Rows of `rings` restricted to one pre-segment and renumbered within it.
CompressedRows RestrictRings(const CompressedRows& rings, const std::vector<int>& members, const std::vector<int>& local)
{
  CompressedRows restricted;
  for (int t : members)
  {
    for (const int* u = rings.RowBegin(t); u != rings.RowEnd(t); ++u)
    {
      if (local[*u] >= 0)
      {
        restricted.Indices.push_back(local[*u]);
      }
    }
    restricted.Offsets.push_back(static_cast<int>(restricted.Indices.size()));
  }
  return restricted;
}
} // namespace

PolycubeResult ConstructPolycube(const TriangleMesh& mesh, const std::vector<Eigen::Matrix3d>& labelSpace,
  const std::vector<int>& segments, const PolycubeParameters& parameters, const ProgressCallback& progress)
{
  const int nt = mesh.NumberOfTriangles();
  const MeshTopology topology(mesh);
  const WeightedGraph triangles = TriangleGraph(mesh, topology);
  const std::vector<Vec3> worldNormals = TriangleNormals(mesh);
  Eigen::MatrixXd normals(nt, 3);
  for (int t = 0; t < nt; ++t)
  {
    const Eigen::Vector3d n(worldNormals[t][0], worldNormals[t][1], worldNormals[t][2]);
    normals.row(t) = (labelSpace.empty() ? n : Eigen::Vector3d(labelSpace[t] * n)).transpose();
  }
  const CompressedRows rings = topology.TriangleRings(parameters.RingSize);
  CVTParameters cvt;
  cvt.Eta = parameters.Lambda;
  cvt.Tolerance = parameters.Tolerance;
  cvt.MaxIterations = parameters.MaxIterations;

  PolycubeResult result;
  result.Labels.assign(nt, 0);
  auto since = [](std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  auto start = std::chrono::steady_clock::now();
  if (segments.empty())
  {
    const CVTResult labeling = LabelByCVT(normals, rings, cvt, [&](double f) { ReportProgress(progress, 0.5 * f); });
    result.Labels = labeling.Labels;
    result.CVTIterations = labeling.Iterations;
  }
  else
  {
    std::map<int, std::vector<int>> members;
    for (int t = 0; t < nt; ++t)
    {
      members[segments[t]].push_back(t);
    }
    int done = 0;
    for (const auto& segment : members)
    {
      std::vector<int> local(nt, -1);
      Eigen::MatrixXd part(static_cast<Eigen::Index>(segment.second.size()), 3);
      for (size_t i = 0; i < segment.second.size(); ++i)
      {
        local[segment.second[i]] = static_cast<int>(i);
        part.row(static_cast<Eigen::Index>(i)) = normals.row(segment.second[i]);
      }
      const CVTResult labeling = LabelByCVT(part, RestrictRings(rings, segment.second, local), cvt);
      for (size_t i = 0; i < segment.second.size(); ++i)
      {
        result.Labels[segment.second[i]] = labeling.Labels[i];
      }
      result.CVTIterations = std::max(result.CVTIterations, labeling.Iterations);
      ReportProgress(progress, 0.5 * (++done) / members.size());
    }
  }

  result.LabelingSeconds = since(start);
  LabelingCheck check = CheckLabeling(mesh, topology, triangles, result.Labels);
  result.CVTCharts = check.NumberOfCharts;
  result.CVTCorners = check.NumberOfCorners;
  // Repair until the conditions hold or a pass changes nothing (each call runs up to 50 passes), then deform
  // once: the deformation is the check, and the most expensive step.
  start = std::chrono::steady_clock::now();
  for (int iteration = 1; iteration <= std::max(1, parameters.MaxRepairIterations); ++iteration)
  {
    result.Iterations = iteration;
    const int changed =
      RepairLabeling(topology, triangles, parameters.MinimumChartArea, 50, result.Labels);
    check = CheckLabeling(mesh, topology, triangles, result.Labels);
    ReportProgress(progress, 0.5 + 0.3 * iteration / std::max(1, parameters.MaxRepairIterations));
    if (check.Valid() || changed == 0)
    {
      break;
    }
  }
  result.RepairSeconds = since(start);
  start = std::chrono::steady_clock::now();
  PolycubeSurface surface = DeformToPolycube(mesh, topology, result.Labels, labelSpace);
  // A fold means the labeling cuts across the mesh there: a flipped triangle with a vertex on another chart
  // takes that chart's label (the one among its edge neighbours that fits its normal best), and the repair and
  // deformation run again, while that lowers the number of flips.
  const CompressedRows& edgeNeighbours = topology.GetTriangleEdgeNeighbors();
  for (int round = 0; round < parameters.MaxRepairIterations && surface.FlippedTriangles > 0; ++round)
  {
    std::vector<int> labels = result.Labels;
    for (int t = 0; t < nt; ++t)
    {
      if (!surface.Flipped[t])
      {
        continue;
      }
      int best = -1;
      double bestFit = -2.0;
      for (const int* u = edgeNeighbours.RowBegin(t); u != edgeNeighbours.RowEnd(t); ++u)
      {
        const int candidate = result.Labels[*u];
        const double fit = normals.row(t).dot(LabelDirection(candidate).transpose());
        if (candidate != result.Labels[t] && fit > bestFit)
        {
          bestFit = fit;
          best = candidate;
        }
      }
      if (best >= 0)
      {
        labels[t] = best;
      }
    }
    RepairLabeling(topology, triangles, parameters.MinimumChartArea, 50, labels);
    const LabelingCheck candidateCheck = CheckLabeling(mesh, topology, triangles, labels);
    PolycubeSurface candidate = DeformToPolycube(mesh, topology, labels, labelSpace);
    if (!candidateCheck.Valid() || candidate.FlippedTriangles >= surface.FlippedTriangles)
    {
      break;
    }
    result.Labels = labels;
    check = candidateCheck;
    surface = std::move(candidate);
  }
  result.DeformationSeconds = since(start);
  result.Charts = check.Charts;
  result.NumberOfCharts = check.NumberOfCharts;
  result.IsCorner = check.IsCorner;
  result.NumberOfCorners = check.NumberOfCorners;
  result.Coordinates = surface.Coordinates;
  result.FlippedTriangles = surface.FlippedTriangles;
  result.InvalidReasons = check.Reasons;
  if (!surface.Solved)
  {
    result.InvalidReasons.push_back("the polycube deformation could not be solved");
  }
  if (surface.FlippedTriangles > 0)
  {
    result.InvalidReasons.push_back(std::to_string(surface.FlippedTriangles) +
      " triangle(s) flipped against their label in the polycube deformation");
  }
  result.Valid = result.InvalidReasons.empty();
  ReportProgress(progress, 1.0);
  return result;
}

} // namespace polycubehex
