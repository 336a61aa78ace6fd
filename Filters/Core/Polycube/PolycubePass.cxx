#include "Polycube/PolycubePass.h"

#include "Mesh/Curvature.h"
#include "Polycube/PatchUntangling.h"
#include "Polycube/PolycubeDeformation.h"
#include "Polycube/PolycubeLabeling.h"
#include "Polycube/PolycubeUntangling.h"
#include "Segmentation/SegmentConnectivity.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>

namespace polycubehex
{

namespace
{
// Above this fraction of folded triangles the labeling is wrong at large, and the patch untangling would
// only spend time.
constexpr double MaxPatchFlippedFraction = 0.02;
// On a small mesh 2% is a handful of triangles, while its patches cost little: the refined cones of VTK's
// vtkConeSource (1074 and 1934 triangles) fold 29–43 and 97 after the relabel rounds, and the patch stage
// unfolds them.
constexpr int MinPatchableFlips = 100;
constexpr int LengthRounds = 3;
constexpr int MaxRelabelFlipped = 120;
constexpr int MaxRelabelTrials = 16;
// Measured on the six shared models (88 deformations, filter defaults): of a fit that flipped more than 100
// triangles, the single-vertex untangling removed at most 68%; so a fit that flips four times more than a candidate
// may keep, and more than four times that range's 100, is beyond its reach (HopelessFlips).
constexpr int HopelessFlipFactor = 4;
constexpr int MeasuredFlips = 100;
// A pass's first fit that flips this many times what the patch stage takes cannot end valid: the single-vertex
// untangling removes at most 68% of a fit's flips (above), and the ten relabel rounds at most 74% of what it leaves
// (measured on the six shared models' passes: fertility's world pass 565 → 146); together a twelfth
// is left, still beyond the patch stage. Such a pass stops after its fit (the bust's skeleton pass: 31% of its
// triangles flipped, which held a core for 0.8 s beside the world pass).
constexpr int HopelessFirstFitFactor = 12;
// How far around a relabelled region the polycube surface is solved again (vertex rings).
constexpr int RelabelRings = 4;
// A tip's cap (CapTips) covers this many times MinimumChartArea, so that the repair never merges it away.
constexpr double CapAreaFactor = 4.0;

// The most folded triangles that the patch stage takes on.
int PatchableFlips(int triangles)
{
  return std::max(MinPatchableFlips, static_cast<int>(MaxPatchFlippedFraction * triangles));
}

// Holds the polycube surface `x` except within `rings` vertex rings of the triangles whose label changed.
DeformationAnchor AnchorAwayFrom(const TriangleMesh& mesh, const MeshTopology& topology,
  const std::vector<int>& before, const std::vector<int>& after, const std::vector<Vec3>& x, int rings)
{
  DeformationAnchor anchor;
  anchor.Coordinates = &x;
  anchor.Free.assign(mesh.NumberOfPoints(), 0);
  std::vector<int> frontier;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    for (int v : mesh.Triangles[t])
    {
      if (before[t] != after[t] && !anchor.Free[v])
      {
        anchor.Free[v] = 1;
        frontier.push_back(v);
      }
    }
  }
  const CompressedRows& neighbours = topology.GetVertexNeighbors();
  for (int ring = 0; ring < rings; ++ring)
  {
    std::vector<int> next;
    for (int v : frontier)
    {
      for (const int* w = neighbours.RowBegin(v); w != neighbours.RowEnd(v); ++w)
      {
        if (!anchor.Free[*w])
        {
          anchor.Free[*w] = 1;
          next.push_back(*w);
        }
      }
    }
    frontier.swap(next);
  }
  return anchor;
}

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
  return ConstructPolycubeOn(mesh, SurfaceConnectivity(mesh, parameters.RingSize), labelSpace, segments,
    parameters, progress);
}

namespace
{
// What every stage of a pass reads.
struct PassInput
{
  const TriangleMesh& Mesh;
  const MeshTopology& Topology;
  const WeightedGraph& Triangles;
  const Eigen::MatrixXd& Normals; ///< per triangle, in label space
  const std::vector<Eigen::Matrix3d>& LabelSpace;
  const PolycubeParameters& Parameters;
  const ProgressCallback& Progress;
  int Reach() const { return std::max(1, this->Parameters.SearchReach); }
};

// A pass's labeling as its stages refine it: the labels, their check and the polycube surface they give.
struct PassState
{
  std::vector<int> Labels;
  LabelingCheck Check;
  PolycubeSurface Surface;
};

// The CVT labeling of `normals`, run again without the generators that strayed (StrayLabels) while some do.
std::vector<int> LabelWithoutStrays(const Eigen::MatrixXd& normals, const CompressedRows& rings,
  const CompressedRows& edgeNeighbours, const std::vector<double>& areas, const CVTParameters& cvt,
  const ProgressCallback& progress, int& iterations)
{
  std::vector<char> excluded(6, 0);
  CVTResult labeling = LabelByCVT(normals, rings, cvt, progress);
  iterations = labeling.Iterations;
  // An excluded label holds no triangle, so every run that finds a stray excludes one more: at most five runs.
  for (int run = 0; run < 5; ++run)
  {
    const std::vector<char> stray = StrayLabels(edgeNeighbours, areas, normals, labeling.Labels);
    if (std::find(stray.begin(), stray.end(), 1) == stray.end())
    {
      break;
    }
    std::vector<char> more = excluded;
    for (int label = 0; label < 6; ++label)
    {
      more[label] = more[label] || stray[label];
    }
    if (std::find(more.begin(), more.end(), 0) == more.end())
    {
      break; // every label strays (a part with no face along any axis): a CVT needs one generator at least
    }
    excluded = more;
    labeling = LabelByCVT(normals, rings, cvt, {}, excluded);
    iterations += labeling.Iterations;
  }
  return labeling.Labels;
}

// The CVT labeling of every triangle, or, with pre-segments, of each segment on its own (the paper's §4); then the
// caps of tips (CapTips).
std::vector<int> LabelTriangles(const TriangleMesh& mesh, const MeshTopology& topology,
  const std::vector<double>& areas, const Eigen::MatrixXd& normals, const CompressedRows& rings,
  const std::vector<int>& segments, const CVTParameters& cvt, double capFraction, const ProgressCallback& progress,
  int& iterations)
{
  const int nt = static_cast<int>(normals.rows());
  const CompressedRows& edgeNeighbours = topology.GetTriangleEdgeNeighbors();
  std::vector<int> labels;
  if (segments.empty())
  {
    labels = LabelWithoutStrays(normals, rings, edgeNeighbours, areas, cvt,
      [&](double f) { ReportProgress(progress, 0.5 * f); }, iterations);
  }
  else
  {
    labels.assign(nt, 0);
    std::map<int, std::vector<int>> members;
    for (int t = 0; t < nt; ++t)
    {
      members[segments[t]].push_back(t);
    }
    int done = 0;
    iterations = 0;
    for (const auto& segment : members)
    {
      std::vector<int> local(nt, -1);
      Eigen::MatrixXd part(static_cast<Eigen::Index>(segment.second.size()), 3);
      std::vector<double> partAreas(segment.second.size());
      for (size_t i = 0; i < segment.second.size(); ++i)
      {
        local[segment.second[i]] = static_cast<int>(i);
        part.row(static_cast<Eigen::Index>(i)) = normals.row(segment.second[i]);
        partAreas[i] = areas[segment.second[i]];
      }
      int partIterations = 0;
      const std::vector<int> partLabels = LabelWithoutStrays(part, RestrictRings(rings, segment.second, local),
        RestrictRings(edgeNeighbours, segment.second, local), partAreas, cvt, {}, partIterations);
      for (size_t i = 0; i < segment.second.size(); ++i)
      {
        labels[segment.second[i]] = partLabels[i];
      }
      iterations = std::max(iterations, partIterations);
      ReportProgress(progress, 0.5 * (++done) / members.size());
    }
  }
  CapTips(mesh, topology, areas, normals, capFraction, labels);
  return labels;
}

// The labels one relabel round proposes: each flipped triangle takes the label, among its edge neighbours' other
// labels, that fits its normal best; then, reach − 1 times, a flipped triangle that kept its label takes the
// best-fitting label of its edge neighbours that changed. The fold front moves up to `reach` rings a round.
std::vector<int> RelabelRoundLabels(const PassInput& in, const PassState& state)
{
  const int nt = in.Mesh.NumberOfTriangles();
  const CompressedRows& edgeNeighbours = in.Topology.GetTriangleEdgeNeighbors();
  std::vector<int> labels = state.Labels;
  for (int step = 0; step < in.Reach(); ++step)
  {
    std::vector<int> next = labels;
    for (int t = 0; t < nt; ++t)
    {
      if (!state.Surface.Flipped[t] || labels[t] != state.Labels[t])
      {
        continue;
      }
      int best = -1;
      double bestFit = -2.0;
      for (const int* u = edgeNeighbours.RowBegin(t); u != edgeNeighbours.RowEnd(t); ++u)
      {
        const int candidate = labels[*u];
        const double fit = in.Normals.row(t).dot(LabelDirection(candidate).transpose());
        if (candidate != labels[t] && (step == 0 || candidate != state.Labels[*u]) && fit > bestFit)
        {
          bestFit = fit;
          best = candidate;
        }
      }
      if (best >= 0)
      {
        next[t] = best;
      }
    }
    labels.swap(next);
  }
  return labels;
}

// A fold means the labeling cuts across the mesh there: a flipped triangle with a vertex on another chart takes
// that chart's label (RelabelRoundLabels), and the repair and deformation run again, while that lowers the number
// of flips.
void RelabelFlippedTriangles(const PassInput& in, PassState& state)
{
  const int rounds = in.Parameters.MaxRepairIterations;
  for (int round = 0; round < rounds && state.Surface.FlippedTriangles > 0; ++round)
  {
    ReportProgress(in.Progress, 0.8 + 0.05 * round / rounds);
    std::vector<int> labels = RelabelRoundLabels(in, state);
    RepairLabeling(
      in.Topology, in.Triangles, in.Parameters.MinimumChartArea, 50, labels, in.Parameters.ChartAreaFloors);
    LabelingCheck check = CheckLabeling(in.Mesh, in.Topology, in.Triangles, labels);
    if (!check.Valid())
    {
      break;
    }
    PolycubeSurface candidate = DeformToPolycube(in.Mesh, in.Topology, labels, in.LabelSpace);
    if (candidate.FlippedTriangles >= state.Surface.FlippedTriangles)
    {
      break;
    }
    state = { std::move(labels), std::move(check), std::move(candidate) };
  }
}

// The patch untangling (PatchUntangling.h) of a surface that single vertex moves left folded, but not too
// much. The relabel trials change the labels only locally: patches away from the change keep their earlier
// layouts, through the cache.
void UntangleFewFolds(const PassInput& in, const std::vector<int>& labels, PatchLayoutCache& layouts, PolycubeSurface& surface)
{
  if (surface.FlippedTriangles > 0 && surface.FlippedTriangles <= PatchableFlips(in.Mesh.NumberOfTriangles()))
  {
    const double diagonal = BoundingBoxDiagonal(surface.Coordinates);
    surface.FlippedTriangles = UntanglePatches(
      in.Mesh, in.Topology, labels, 1e-12 * diagonal * diagonal, surface.Coordinates, &layouts, in.Reach());
  }
}

// A candidate surface that the stretch or a relabel trial keeps must end with fewer flips than `state`, after the
// single-vertex untangling and (if few enough are left) the patch stage. Since the single-vertex untangling removes
// at most about two thirds of a fit's flips (HopelessFlipFactor), a fit that flips more than this is rejected as it
// is.
int HopelessFlips(const PassInput& in, const PassState& state)
{
  return HopelessFlipFactor *
    std::max({ state.Surface.FlippedTriangles, PatchableFlips(in.Mesh.NumberOfTriangles()), MeasuredFlips });
}

// What the patch stage leaves sits on polycube edges that the fit shrank to almost nothing: those shorter than a
// quarter of their label-space length get a stiff equation for half of it, and the fit and untangling run again.
void StretchShortEdges(const PassInput& in, PatchLayoutCache& layouts, PassState& state)
{
  const std::vector<PolycubeEdgeCurve> curves =
    PolycubeEdgeCurves(in.Mesh, in.Topology, state.Labels, state.Check.Charts, in.LabelSpace);
  std::vector<EdgeLengthTarget> targets;
  for (int round = 0; round < LengthRounds && state.Surface.FlippedTriangles > 0; ++round)
  {
    const size_t before = targets.size();
    for (const PolycubeEdgeCurve& curve : curves)
    {
      const int a = curve.Start, b = curve.End;
      const double length = state.Surface.Coordinates[b][curve.Axis] - state.Surface.Coordinates[a][curve.Axis];
      if (length * curve.Length < 0.25 * curve.Length * curve.Length)
      {
        targets.push_back({ a, b, curve.Axis, 0.5 * curve.Length });
      }
    }
    if (targets.size() == before)
    {
      break;
    }
    PolycubeSurface candidate =
      DeformToPolycube(in.Mesh, in.Topology, state.Labels, in.LabelSpace, targets, nullptr, HopelessFlips(in, state));
    UntangleFewFolds(in, state.Labels, layouts, candidate);
    if (candidate.FlippedTriangles >= state.Surface.FlippedTriangles)
    {
      break;
    }
    state.Surface = std::move(candidate);
  }
}

// The most folds the relabel trials take on: a fold region at `reach` times the resolution holds about reach²
// times the triangles.
int RelabelableFlips(const PassInput& in)
{
  return MaxRelabelFlipped * in.Reach() * in.Reach();
}

// The last few folds: the folded triangles and the triangles around them take, as a whole, one label of their
// neighbourhood (best normal fit first); kept when the labeling stays valid and folds less.
void RelabelFoldRegions(const PassInput& in, PatchLayoutCache& layouts, PassState& state)
{
  const int nt = in.Mesh.NumberOfTriangles();
  const CompressedRows& vertexTriangles = in.Topology.GetVertexTriangles();
  for (int trial = 0; trial < MaxRelabelTrials && state.Surface.FlippedTriangles > 0 &&
       state.Surface.FlippedTriangles <= RelabelableFlips(in);)
  {
    std::vector<int> region;
    for (int t = 0; t < nt; ++t)
    {
      if (SignedPolycubeArea(in.Mesh, state.Labels, state.Surface.Coordinates, t) <= 0.0)
      {
        for (int v : in.Mesh.Triangles[t])
        {
          region.insert(region.end(), vertexTriangles.RowBegin(v), vertexTriangles.RowEnd(v));
        }
      }
    }
    std::sort(region.begin(), region.end());
    region.erase(std::unique(region.begin(), region.end()), region.end());
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    std::vector<int> around;
    for (int t : region)
    {
      mean += in.Normals.row(t).transpose();
      around.push_back(state.Labels[t]);
    }
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    std::sort(around.begin(), around.end(),
      [&](int a, int b) { return mean.dot(LabelDirection(a)) > mean.dot(LabelDirection(b)); });
    bool improved = false;
    for (int label : around)
    {
      if (trial++ >= MaxRelabelTrials)
      {
        break;
      }
      ReportProgress(in.Progress, 0.9 + 0.1 * trial / MaxRelabelTrials);
      std::vector<int> labels = state.Labels;
      for (int t : region)
      {
        labels[t] = label;
      }
      RepairLabeling(
        in.Topology, in.Triangles, in.Parameters.MinimumChartArea, 50, labels, in.Parameters.ChartAreaFloors);
      LabelingCheck check = CheckLabeling(in.Mesh, in.Topology, in.Triangles, labels);
      if (!check.Valid())
      {
        continue;
      }
      // Only around the region: elsewhere the surface is already unfolded, and solving it again would only
      // fold there what the patch stage unfolded before.
      const DeformationAnchor anchor = AnchorAwayFrom(
        in.Mesh, in.Topology, state.Labels, labels, state.Surface.Coordinates, RelabelRings * in.Reach());
      const int hopeless = HopelessFlips(in, state);
      PolycubeSurface candidate =
        DeformToPolycube(in.Mesh, in.Topology, labels, in.LabelSpace, {}, &anchor, hopeless);
      if (!candidate.Solved)
      {
        candidate = DeformToPolycube(in.Mesh, in.Topology, labels, in.LabelSpace, {}, nullptr, hopeless);
      }
      UntangleFewFolds(in, labels, layouts, candidate);
      if (candidate.FlippedTriangles < state.Surface.FlippedTriangles)
      {
        state = { std::move(labels), std::move(check), std::move(candidate) };
        improved = true;
        break;
      }
    }
    if (!improved)
    {
      break;
    }
  }
}
} // namespace

PolycubeResult ConstructPolycubeOn(const TriangleMesh& mesh, const SurfaceConnectivity& connectivity,
  const std::vector<Eigen::Matrix3d>& labelSpace, const std::vector<int>& segments,
  const PolycubeParameters& parameters, const ProgressCallback& progress)
{
  const int nt = mesh.NumberOfTriangles();
  const MeshTopology& topology = connectivity.Topology;
  const WeightedGraph triangles = TriangleGraph(mesh, topology);
  const std::vector<Vec3> worldNormals = TriangleNormals(mesh);
  Eigen::MatrixXd normals(nt, 3);
  for (int t = 0; t < nt; ++t)
  {
    const Eigen::Vector3d n(worldNormals[t][0], worldNormals[t][1], worldNormals[t][2]);
    normals.row(t) = (labelSpace.empty() ? n : Eigen::Vector3d(labelSpace[t] * n)).transpose();
  }
  const PassInput in{ mesh, topology, triangles, normals, labelSpace, parameters, progress };
  CVTParameters cvt;
  cvt.Eta = parameters.Lambda;
  cvt.Tolerance = parameters.Tolerance;
  cvt.MaxIterations = parameters.MaxIterations;

  PolycubeResult result;
  auto since = [](std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  auto start = std::chrono::steady_clock::now();
  PassState state;
  state.Labels = LabelTriangles(mesh, topology, triangles.ElementWeights, normals, connectivity.Rings, segments, cvt,
    CapAreaFactor * parameters.MinimumChartArea, progress, result.CVTIterations);
  result.LabelingSeconds = since(start);
  state.Check = CheckLabeling(mesh, topology, triangles, state.Labels);
  result.CVTCharts = state.Check.NumberOfCharts;
  result.CVTCorners = state.Check.NumberOfCorners;
  // Repair until the conditions hold or a pass changes nothing (each call runs up to 50 passes), then deform
  // once: the deformation is the check, and the most expensive step.
  start = std::chrono::steady_clock::now();
  for (int iteration = 1; iteration <= std::max(1, parameters.MaxRepairIterations); ++iteration)
  {
    result.Iterations = iteration;
    const int changed = RepairLabeling(
      topology, triangles, parameters.MinimumChartArea, 50, state.Labels, parameters.ChartAreaFloors);
    state.Check = CheckLabeling(mesh, topology, triangles, state.Labels);
    ReportProgress(progress, 0.5 + 0.3 * iteration / std::max(1, parameters.MaxRepairIterations));
    if (state.Check.Valid() || changed == 0)
    {
      break;
    }
  }
  result.RepairSeconds = since(start);
  start = std::chrono::steady_clock::now();
  const int patchable = PatchableFlips(nt);
  const int hopelessFit = HopelessFirstFitFactor * std::max(patchable, MeasuredFlips);
  state.Surface = DeformToPolycube(mesh, topology, state.Labels, labelSpace, {}, nullptr, hopelessFit);
  const bool hopeless = state.Surface.FlippedTriangles > hopelessFit;
  if (hopeless)
  {
    result.InvalidReasons.push_back("the first polycube fit flipped " +
      std::to_string(state.Surface.FlippedTriangles) + " of " + std::to_string(nt) +
      " triangles, more than relabelling and untangling can repair: the labeling is wrong at large");
  }
  else
  {
    RelabelFlippedTriangles(in, state);
  }
  // The patch untangling unfolds what single vertex moves cannot, at a higher cost: it runs on a valid labeling
  // with few triangles left folded.
  if (!hopeless && state.Surface.FlippedTriangles > 0 && state.Surface.FlippedTriangles <= patchable &&
    state.Check.Valid())
  {
    PatchLayoutCache layouts;
    ReportProgress(progress, 0.85);
    UntangleFewFolds(in, state.Labels, layouts, state.Surface);
    ReportProgress(progress, 0.9);
    StretchShortEdges(in, layouts, state);
    RelabelFoldRegions(in, layouts, state);
  }
  result.DeformationSeconds = since(start);
  result.Labels = std::move(state.Labels);
  result.Charts = state.Check.Charts;
  result.NumberOfCharts = state.Check.NumberOfCharts;
  result.IsCorner = state.Check.IsCorner;
  result.NumberOfCorners = state.Check.NumberOfCorners;
  result.Coordinates = state.Surface.Coordinates;
  result.FlippedTriangles = state.Surface.FlippedTriangles;
  result.InvalidReasons.insert(result.InvalidReasons.begin(), state.Check.Reasons.begin(), state.Check.Reasons.end());
  if (!state.Surface.Solved)
  {
    result.InvalidReasons.push_back("the polycube deformation could not be solved");
  }
  if (state.Surface.FlippedTriangles > 0)
  {
    result.InvalidReasons.push_back(std::to_string(state.Surface.FlippedTriangles) +
      " triangle(s) flipped against their label in the polycube deformation");
  }
  result.Valid = result.InvalidReasons.empty();
  result.SearchReach = in.Reach();
  if (!result.Valid && !hopeless && state.Check.Valid() && state.Surface.Solved)
  {
    result.Folds = state.Surface.FlippedTriangles > std::min(patchable, RelabelableFlips(in))
      ? PolycubeResult::FoldReach::Beyond
      : PolycubeResult::FoldReach::Within;
  }
  ReportProgress(progress, 1.0);
  return result;
}

} // namespace polycubehex
