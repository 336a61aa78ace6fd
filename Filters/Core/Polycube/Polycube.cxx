#include "Polycube/Polycube.h"

#include "Common/Parallel.h"
#include "Mesh/SurfaceSmoothing.h"
#include "Polycube/CubeAlignment.h"
#include "Polycube/LabelSpace.h"
#include "Polycube/PolycubePass.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <future>
#include <limits>
#include <memory>

namespace polycubehex
{

namespace
{
// The fallback doubles the stages' reach (Polycube.h) up to this many times the given one: enough for the bunny
// Loop-subdivided twice (111,456 triangles, valid at reach 4).
constexpr int MaxReachFactor = 4;
// When no reach gives a valid polycube, the surface smoothed by these many λ|μ iterations (those above the
// given SmoothingIterations), in this order, each three times the one before. Measured on the six shared models
// with their vertices moved along their normals by noise of RMS half an edge length: no pass, pose or reach
// makes four or five of them valid as they are, and the fallback makes all six valid, most at 10 iterations;
// fertility, whose validity hangs on its pose and λ even without noise, needed 30 or 270 (two draws of the noise).
constexpr int FallbackSmoothingIterations[] = { 10, 30, 90, 270 };
// The turn of the nearby poses (ConstructPolycubeWithFallback), and how near a cube rotation of the world the
// aligned frame must be to count as the world's pose.
constexpr double PoseJitterDegrees = 2.0;
constexpr double SamePoseDegrees = 0.5;
constexpr double RadiansPerDegree = 3.14159265358979323846 / 180.0;

// Thrown by a progress callback to stop a pass whose result is no longer wanted.
struct PassCancelled
{
};

using Pass = std::function<PolycubeResult(const ProgressCallback&)>;

// `first` on this thread, with the progress, and `second` on another, cancelled (its result then empty and
// invalid) as soon as `first` turns out valid: whichever is preferred, no wall time is lost waiting for both.
std::pair<PolycubeResult, PolycubeResult> SideBySide(const Pass& first, const Pass& second, const ProgressCallback& progress)
{
  std::atomic<bool> cancelled(false);
  std::future<PolycubeResult> other = std::async(std::launch::async, [&]() {
    const CoreShare share;
    try
    {
      return second([&](double) {
        if (cancelled)
        {
          throw PassCancelled();
        }
      });
    }
    catch (const PassCancelled&)
    {
      return PolycubeResult();
    }
  });
  PolycubeResult result;
  try
  {
    const CoreShare share;
    result = first(progress);
  }
  catch (...)
  {
    cancelled = true;
    other.wait();
    throw;
  }
  cancelled = result.Valid;
  PolycubeResult later = other.get();
  return { std::move(result), std::move(later) };
}

double RotationAngleDegrees(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b)
{
  const double cosine = std::max(-1.0, std::min(1.0, 0.5 * ((a * b.transpose()).trace() - 1.0)));
  return std::acos(cosine) / RadiansPerDegree;
}

// Hands out what is left of the progress range: each call takes a share of the rest, so that attempts whose
// number is not known beforehand still report monotonically.
class ProgressShares
{
public:
  explicit ProgressShares(const ProgressCallback& progress)
    : Progress(progress)
  {
  }
  ProgressCallback Take(double share)
  {
    const double begin = this->Done, end = this->Done + share * (1.0 - this->Done);
    this->Done = end;
    return [this, begin, end](double f) { ReportProgress(this->Progress, begin + f * (end - begin)); };
  }

private:
  const ProgressCallback& Progress;
  double Done = 0.0;
};

// What a reach's invalid attempts say of it: whether the one that came closest (the fewest folds) had its folds
// beyond the reach, and whether the first passes' world-axes pass did.
struct ReachOutcome
{
  int FewestFolds = std::numeric_limits<int>::max();
  bool ClosestBeyond = false;
  bool WorldAxesBeyond = false;
  void Add(const PolycubeResult& attempt)
  {
    if (attempt.Folds != PolycubeResult::FoldReach::NotApplicable && attempt.FlippedTriangles < this->FewestFolds)
    {
      this->FewestFolds = attempt.FlippedTriangles;
      this->ClosestBeyond = attempt.Folds == PolycubeResult::FoldReach::Beyond;
    }
  }
};

// The first passes: the skeleton's frames and world axes side by side (the skeleton's kept when both or neither
// are valid), or world axes alone.
PolycubeResult FirstPasses(const TriangleMesh& mesh, const SurfaceConnectivity& connectivity,
  const std::vector<Eigen::Matrix3d>& labelSpace, const std::vector<int>& segments,
  const PolycubeParameters& parameters, const ProgressCallback& progress, bool& usedLabelSpace, ReachOutcome& outcome)
{
  usedLabelSpace = !labelSpace.empty();
  if (labelSpace.empty())
  {
    PolycubeResult result = ConstructPolycubeOn(mesh, connectivity, labelSpace, segments, parameters, progress);
    outcome.Add(result);
    outcome.WorldAxesBeyond = result.Folds == PolycubeResult::FoldReach::Beyond;
    return result;
  }
  auto passes = SideBySide(
    [&](const ProgressCallback& r) { return ConstructPolycubeOn(mesh, connectivity, labelSpace, segments, parameters, r); },
    [&](const ProgressCallback& r) { return ConstructPolycubeOn(mesh, connectivity, {}, segments, parameters, r); },
    progress);
  outcome.Add(passes.first);
  outcome.Add(passes.second);
  outcome.WorldAxesBeyond = passes.second.Folds == PolycubeResult::FoldReach::Beyond;
  if (!passes.first.Valid && passes.second.Valid)
  {
    usedLabelSpace = false;
    return std::move(passes.second);
  }
  if (!passes.first.Valid && !parameters.AlternativeLabelSpace.empty())
  {
    PolycubeResult alternative =
      ConstructPolycubeOn(mesh, connectivity, parameters.AlternativeLabelSpace, segments, parameters, {});
    outcome.Add(alternative);
    if (alternative.Valid)
    {
      return alternative;
    }
  }
  return std::move(passes.first);
}

// HBECVT in the surface's own poses (`poses`, rotations of the input), two at a time (SideBySide): the first
// valid one in the list's order is kept, as if they ran one after the other.
PolycubeResult InPoses(const TriangleMesh& mesh, const SurfaceConnectivity& connectivity,
  const std::vector<Eigen::Matrix3d>& poses, const std::vector<int>& segments, const PolycubeParameters& parameters,
  const ProgressCallback& progress, ReachOutcome& outcome)
{
  auto inPose = [&](size_t k, const ProgressCallback& report) {
    TriangleMesh posed = mesh;
    for (Vec3& p : posed.Points)
    {
      const Eigen::Vector3d q = poses[k] * Eigen::Vector3d(p.data());
      p = { q[0], q[1], q[2] };
    }
    PolycubeResult attempt = ConstructPolycubeOn(posed, connectivity, {}, segments, parameters, report);
    attempt.Frame = poses[k];
    return attempt;
  };
  for (size_t k = 0; k < poses.size(); k += 2)
  {
    const ProgressCallback report = [&](double f) { ReportProgress(progress, (k + 2 * f) / poses.size()); };
    auto attempts = k + 1 < poses.size()
      ? SideBySide([&](const ProgressCallback& r) { return inPose(k, r); },
          [&](const ProgressCallback& r) { return inPose(k + 1, r); }, report)
      : std::make_pair(inPose(k, report), PolycubeResult());
    for (PolycubeResult* candidate : { &attempts.first, &attempts.second })
    {
      outcome.Add(*candidate);
      if (candidate->Valid)
      {
        return std::move(*candidate);
      }
    }
  }
  return PolycubeResult();
}
} // namespace

namespace
{
// One level of smoothing's attempts (ConstructPolycubeWithFallback): the first passes, then the poses, at
// reaches from the given one up. The first valid result, or else the first passes' result at the given reach.
PolycubeResult AtEveryReach(const TriangleMesh& mesh, const SurfaceConnectivity& connectivity,
  const std::vector<Eigen::Matrix3d>& labelSpace, const std::vector<int>& segments,
  const PolycubeParameters& parameters, ProgressShares& shares, bool& usedLabelSpace)
{
  std::vector<Eigen::Matrix3d> poses;
  auto ensurePoses = [&]() {
    if (!poses.empty())
    {
      return;
    }
    const Eigen::Matrix3d aligned = CubeAlignedFrame(mesh);
    if (RotationAngleDegrees(aligned, NearestCubeRotation(aligned)) > SamePoseDegrees)
    {
      poses.push_back(aligned);
    }
    // Both ways about each axis: fertility, in the poses where its first passes fail, is valid in none of the
    // aligned frame and its three turns one way, but turned the other way about y.
    for (const double turn : { PoseJitterDegrees, -PoseJitterDegrees })
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        poses.push_back(Eigen::AngleAxisd(turn * RadiansPerDegree, Eigen::Vector3d::Unit(axis)) * aligned);
      }
    }
  };
  const int firstReach = std::max(1, parameters.SearchReach);
  PolycubeResult first;
  bool firstUsedLabelSpace = !labelSpace.empty();
  for (int reach = firstReach; reach <= MaxReachFactor * firstReach; reach *= 2)
  {
    PolycubeParameters reaching = parameters;
    reaching.SearchReach = reach;
    const bool last = 2 * reach > MaxReachFactor * firstReach;
    ReachOutcome outcome;
    bool used = false;
    PolycubeResult result =
      FirstPasses(mesh, connectivity, labelSpace, segments, reaching, shares.Take(0.5), used, outcome);
    if (result.Valid)
    {
      usedLabelSpace = used;
      return result;
    }
    if (reach == firstReach)
    {
      first = std::move(result);
      firstUsedLabelSpace = used;
    }
    // The poses are world-axes passes too: at a larger reach they are tried only when the world-axes pass was
    // within it, or at the last reach. At the first they always are: a pass can run out of reach for its pose's
    // labeling as well as for the mesh's resolution (fertility turned by 117°: 375 folds left at every reach in
    // world axes, valid in a fallback pose).
    if (reach == firstReach || !outcome.WorldAxesBeyond || last)
    {
      ensurePoses();
      result = InPoses(mesh, connectivity, poses, segments, reaching, shares.Take(0.5), outcome);
      if (result.Valid)
      {
        usedLabelSpace = false;
        return result;
      }
    }
    // More reach only where the reach was what stopped the attempt that came closest: fertility decimated to
    // 6616 triangles comes within 49 folds in a pose, all of them within the trials' reach, and fails the same
    // way at any reach.
    if (!outcome.ClosestBeyond)
    {
      break;
    }
  }
  usedLabelSpace = firstUsedLabelSpace;
  return first;
}
} // namespace

PolycubeResult ConstructPolycubeWithFallback(const TriangleMesh& mesh, const std::vector<Eigen::Matrix3d>& labelSpace,
  const std::vector<int>& segments, const PolycubeParameters& parameters, bool& usedLabelSpace,
  const ProgressCallback& progress, const MeshTopology* topology)
{
  const SurfaceConnectivity connectivity(mesh, parameters.RingSize, topology);
  ProgressShares shares(progress);
  const int firstSmoothing = std::max(0, parameters.SmoothingIterations);
  std::vector<int> levels{ firstSmoothing };
  for (const int iterations : FallbackSmoothingIterations)
  {
    if (iterations > firstSmoothing)
    {
      levels.push_back(iterations);
    }
  }
  PolycubeResult first;
  bool firstUsedLabelSpace = !labelSpace.empty();
  // Each copy goes on smoothing the one before (the same iterations as from the input, bit for bit).
  TriangleMesh smoothed;
  smoothed.Triangles = mesh.Triangles;
  smoothed.Points = mesh.Points;
  int smoothedIterations = 0;
  for (const int iterations : levels)
  {
    smoothed.Points = TaubinSmoothedPoints(smoothed, connectivity.Topology, iterations - smoothedIterations);
    smoothedIterations = iterations;
    bool used = false;
    PolycubeResult result = AtEveryReach(smoothed, connectivity, labelSpace, segments, parameters, shares, used);
    result.SmoothingIterations = iterations;
    if (result.Valid)
    {
      usedLabelSpace = used;
      ReportProgress(progress, 1.0);
      return result;
    }
    if (iterations == firstSmoothing)
    {
      first = std::move(result);
      firstUsedLabelSpace = used;
    }
  }
  if (levels.size() > 1)
  {
    first.InvalidReasons.push_back("no copy of the surface smoothed by up to " + std::to_string(levels.back()) +
      " lambda|mu iterations gave a valid polycube either");
  }
  usedLabelSpace = firstUsedLabelSpace;
  ReportProgress(progress, 1.0);
  return first;
}

} // namespace polycubehex
