#include "Polycube/LabelSpace.h"

#include "Mesh/Curvature.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>

namespace polycubehex
{

namespace
{
Eigen::Vector3d V3(const Vec3& a)
{
  return Eigen::Vector3d(a[0], a[1], a[2]);
}
} // namespace

Eigen::Matrix3d NearestCubeRotation(const Eigen::Matrix3d& r)
{
  std::array<int, 3> permutation{ 0, 1, 2 };
  Eigen::Matrix3d best = Eigen::Matrix3d::Identity();
  double bestScore = -1e300;
  do
  {
    for (int signs = 0; signs < 8; ++signs)
    {
      Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
      for (int row = 0; row < 3; ++row)
      {
        p(row, permutation[row]) = (signs >> row) & 1 ? -1.0 : 1.0;
      }
      if (p.determinant() < 0.0)
      {
        continue;
      }
      const double score = (p.array() * r.array()).sum();
      if (score > bestScore + 1e-12)
      {
        bestScore = score;
        best = p;
      }
    }
  } while (std::next_permutation(permutation.begin(), permutation.end()));
  return best;
}

namespace
{
// The chain that owns each point: the first chain in which it is not the starting point (the root: its chain).
std::vector<int> ChainOwners(const std::vector<SkeletonChain>& chains, int points)
{
  std::vector<int> owner(points, -1);
  for (size_t c = 0; c < chains.size(); ++c)
  {
    const std::vector<int>& chain = chains[c].Points;
    for (size_t i = chains[c].StartsComponent ? 0 : 1; i < chain.size(); ++i)
    {
      if (owner[chain[i]] < 0)
      {
        owner[chain[i]] = static_cast<int>(c);
      }
    }
  }
  return owner;
}

// Per chain, the angle that turns its normal-plane axes to face the tube's flat sides (the 4-fold mean of its
// triangles' normals' angles), and whether the section has flat sides at all.
struct ChainAlignment
{
  std::vector<double> Angle;
  std::vector<char> Aligned;
};

ChainAlignment AlignChains(const TriangleMesh& mesh, const std::vector<int>& triangleSkeletonPoint,
  const SkeletonFrames& frames, size_t chains, const std::vector<int>& owner)
{
  const int n = static_cast<int>(owner.size());
  const std::vector<Vec3> normals = TriangleNormals(mesh);
  std::vector<double> sine(chains, 0.0), cosine(chains, 0.0), weight(chains, 0.0);
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const int s = triangleSkeletonPoint[t];
    if (s < 0 || s >= n || owner[s] < 0)
    {
      continue;
    }
    const Eigen::Vector3d normal = V3(normals[t]);
    const double along = normal.dot(V3(frames.Tangent[s]));
    const double w = TriangleArea(mesh, t) * std::pow(1.0 - along * along, 2);
    const double phi = std::atan2(normal.dot(V3(frames.V[s])), normal.dot(V3(frames.U[s])));
    sine[owner[s]] += w * std::sin(4.0 * phi);
    cosine[owner[s]] += w * std::cos(4.0 * phi);
    weight[owner[s]] += w;
  }
  // A round section has no flat sides to face: its angle then follows the label space the chain starts from
  // (LabelChain), or a 45° ambiguity would let two arms of one tube snap to different orientations.
  ChainAlignment alignment{ std::vector<double>(chains, 0.0), std::vector<char>(chains, 0) };
  for (size_t c = 0; c < chains; ++c)
  {
    alignment.Aligned[c] = std::hypot(sine[c], cosine[c]) > 0.3 * weight[c] ? 1 : 0;
    alignment.Angle[c] = alignment.Aligned[c] ? 0.25 * std::atan2(sine[c], cosine[c]) : 0.0;
  }
  return alignment;
}

// The frame of skeleton point s with its normal-plane axes turned by theta.
Eigen::Matrix3d AlignedFrame(const SkeletonFrames& frames, int s, double theta)
{
  const Eigen::Vector3d t = V3(frames.Tangent[s]), u = V3(frames.U[s]), v = V3(frames.V[s]);
  Eigen::Matrix3d q;
  q.row(0) = t.transpose();
  q.row(1) = (std::cos(theta) * u + std::sin(theta) * v).transpose();
  q.row(2) = (-std::sin(theta) * u + std::cos(theta) * v).transpose();
  return q;
}

// Where a sharp turn that starts at point i settles: the first point from which the tangent turns less than 15°
// over the next two radii.
size_t TurnEnd(const std::vector<int>& points, const std::vector<double>& arcTo, const SkeletonFrames& frames,
  const std::vector<double>& radius, size_t i)
{
  const double settled = std::cos(15.0 / 180.0 * 3.14159265358979323846);
  size_t end = i;
  for (; end + 1 < points.size(); ++end)
  {
    size_t ahead = end;
    while (ahead + 1 < points.size() && arcTo[ahead + 1] - arcTo[end] <= 2.0 * radius[points[end]])
    {
      ++ahead;
    }
    if (V3(frames.Tangent[points[end]]).dot(V3(frames.Tangent[points[ahead]])) > settled)
    {
      break;
    }
  }
  return end;
}

// The label space of chain c's points not yet `done`: its aligned frames, turned by the orientation among the 24
// cube rotations snapped from where the chain leaves its parent; a chain on a cycle keeps its start's; a sharp
// turn keeps the label space of its start through it and snaps anew after it.
void LabelChain(const SkeletonChain& chain, int c, const SkeletonGraph& skeleton, const SkeletonFrames& frames,
  const std::vector<double>& radius, ChainAlignment& alignment, std::vector<Eigen::Matrix3d>& labelSpace,
  std::vector<char>& done)
{
  const std::vector<int>& points = chain.Points;
  double& angle = alignment.Angle[c];
  Eigen::Matrix3d orientation;
  Eigen::Matrix3d first;
  if (chain.StartsComponent)
  {
    first = AlignedFrame(frames, points.front(), angle);
    orientation = NearestCubeRotation(first.transpose());
    labelSpace[points.front()] = orientation * first;
    done[points.front()] = 1;
  }
  if (points.size() < 2)
  {
    return;
  }
  first = AlignedFrame(frames, points[1], angle);
  orientation = NearestCubeRotation(labelSpace[points.front()] * first.transpose());
  if (!alignment.Aligned[c])
  {
    // Turn the normal-plane axes so that the chain starts with the label space it leaves from.
    const Eigen::Matrix3d wanted = orientation.transpose() * labelSpace[points.front()];
    const Eigen::Vector3d t = V3(frames.Tangent[points[1]]);
    Eigen::Vector3d u = wanted.row(1).transpose();
    u -= u.dot(t) * t;
    if (u.norm() > 1e-9)
    {
      angle = std::atan2(u.dot(V3(frames.V[points[1]])), u.dot(V3(frames.U[points[1]])));
      first = AlignedFrame(frames, points[1], angle);
      orientation = NearestCubeRotation(labelSpace[points.front()] * first.transpose());
    }
  }
  // Arc length between chain points a <= b.
  std::vector<double> arcTo(points.size(), 0.0);
  for (size_t i = 1; i < points.size(); ++i)
  {
    arcTo[i] = arcTo[i - 1] + (V3(skeleton.Points[points[i]]) - V3(skeleton.Points[points[i - 1]])).norm();
  }
  auto tangent = [&](size_t i) { return V3(frames.Tangent[points[i]]); };
  const double sharp = std::cos(0.25 * 3.14159265358979323846);
  size_t window = 1; // the earliest point within two radii behind the current one
  for (size_t i = 1; i < points.size(); ++i)
  {
    const int s = points[i];
    while (window < i && arcTo[i] - arcTo[window] > 2.0 * radius[s])
    {
      ++window;
    }
    if (done[s])
    {
      continue;
    }
    if (!chain.OnCycle && i > 1 && tangent(i).dot(tangent(window)) < sharp)
    {
      // A sharp turn from `window`: keep the label space of its start through it, and go on from where it settles
      // with the orientation that maps the far side the same way (the full turn, snapped to quarter turns).
      const size_t end = TurnEnd(points, arcTo, frames, radius, i);
      const Eigen::Matrix3d before = labelSpace[points[window]];
      for (size_t k = window + 1; k <= end; ++k)
      {
        labelSpace[points[k]] = before;
        done[points[k]] = 1;
      }
      first = AlignedFrame(frames, points[end], angle);
      orientation = NearestCubeRotation(before * first.transpose());
      i = end;
      window = end;
      continue;
    }
    labelSpace[s] = chain.OnCycle ? Eigen::Matrix3d(orientation * first)
                                  : Eigen::Matrix3d(orientation * AlignedFrame(frames, s, angle));
    done[s] = 1;
  }
}

// Near a junction the chains leaving it straighten from orientations snapped independently: blend each chain's
// label space from the junction's over two junction radii, so that neighbouring triangles do not get target edges
// rotated apart (they fold in the deformation).
std::vector<Eigen::Matrix3d> BlendAtJunctions(const SkeletonGraph& skeleton, const std::vector<SkeletonChain>& chains,
  const std::vector<double>& radius, const std::vector<Eigen::Matrix3d>& labelSpace)
{
  const std::vector<int> degree = SkeletonDegrees(skeleton);
  std::vector<Eigen::Matrix3d> blended = labelSpace;
  for (const SkeletonChain& chain : chains)
  {
    const std::vector<int>& points = chain.Points;
    const int junction = points.front();
    if (points.size() < 2 || degree[junction] < 3)
    {
      continue;
    }
    const Eigen::Quaterniond from(labelSpace[junction]);
    const double reach = 2.0 * radius[junction];
    double arc = 0.0;
    for (size_t i = 1; i < points.size() && reach > 0.0; ++i)
    {
      arc += (V3(skeleton.Points[points[i]]) - V3(skeleton.Points[points[i - 1]])).norm();
      if (arc >= reach)
      {
        break;
      }
      const Eigen::Quaterniond to(labelSpace[points[i]]);
      blended[points[i]] = from.slerp(arc / reach, to).toRotationMatrix();
    }
  }
  return blended;
}
} // namespace

std::vector<Eigen::Matrix3d> SkeletonLabelSpace(const TriangleMesh& mesh,
  const std::vector<int>& triangleSkeletonPoint, const SkeletonGraph& skeleton, const SkeletonFrames& frames,
  const std::vector<double>& radius)
{
  const int n = skeleton.NumberOfPoints();
  const std::vector<SkeletonChain> chains = DecomposeSkeleton(skeleton);
  const std::vector<int> owner = ChainOwners(chains, n);
  ChainAlignment alignment = AlignChains(mesh, triangleSkeletonPoint, frames, chains.size(), owner);
  std::vector<Eigen::Matrix3d> labelSpace(n, Eigen::Matrix3d::Identity());
  std::vector<char> done(n, 0);
  for (size_t c = 0; c < chains.size(); ++c)
  {
    LabelChain(chains[c], static_cast<int>(c), skeleton, frames, radius, alignment, labelSpace, done);
  }
  return BlendAtJunctions(skeleton, chains, radius, labelSpace);
}

// A branch's label space turns from the body's to its own over this many of its radii beyond where it leaves the
// body. One, not the two of a bridge chain's turn: a stubby limb (cheburashka's arms, 2.1 radii long) blended over
// two radii kept the body's label space nearly to its tip, and cheburashka's own surface had no valid polycube (only
// a copy smoothed by 30 λ|μ iterations did); blended over one it does, in the skeleton's frames, and the other models
// with branches keep their validity and arms (random poses 0–8 of homer and cheburashka: the same 7 of 9 valid). A
// narrow window, measured: over 0.75 radii too, over 0.5 or 1.5 only the smoothed copy again; homer's given pose
// needs its fallback at each.
constexpr double BranchBlendRadii = 1.0;

std::vector<Eigen::Matrix3d> BodyAndBranchesLabelSpace(const TriangleMesh& mesh,
  const std::vector<int>& triangleSkeletonPoint, const SkeletonGraph& skeleton, const SkeletonFrames& frames,
  const std::vector<SkeletonLimb>& limbs, const Eigen::Matrix3d& body)
{
  const int n = skeleton.NumberOfPoints();
  std::vector<SkeletonLimb> branches = limbs;
  branches.erase(std::remove_if(branches.begin(), branches.end(), [](const SkeletonLimb& l) { return !l.IsBranch; }),
    branches.end());
  std::vector<Eigen::Matrix3d> labelSpace(n, body);
  std::vector<int> owner(n, -1);
  for (size_t c = 0; c < branches.size(); ++c)
  {
    for (size_t i = 1; i < branches[c].Points.size(); ++i)
    {
      owner[branches[c].Points[i]] = static_cast<int>(c);
    }
  }
  const ChainAlignment alignment = AlignChains(mesh, triangleSkeletonPoint, frames, branches.size(), owner);
  for (size_t c = 0; c < branches.size(); ++c)
  {
    const SkeletonLimb& branch = branches[c];
    const std::vector<int>& points = branch.Points;
    // Where the branch leaves the body: its first point beyond the base's radius.
    size_t start = 1;
    while (start + 1 < points.size() && branch.ArcLength[start] < branch.Base)
    {
      ++start;
    }
    const double angle = alignment.Angle[c];
    const Eigen::Matrix3d orientation =
      NearestCubeRotation(body * AlignedFrame(frames, points[start], angle).transpose());
    const Eigen::Quaterniond from(body);
    const double blend = BranchBlendRadii * branch.Radius;
    for (size_t i = start; i < points.size(); ++i)
    {
      const Eigen::Matrix3d arm = orientation * AlignedFrame(frames, points[i], angle);
      const double t = blend > 0.0 ? (branch.ArcLength[i] - branch.ArcLength[start]) / blend : 1.0;
      labelSpace[points[i]] = t >= 1.0 ? arm : from.slerp(t, Eigen::Quaterniond(arm)).toRotationMatrix();
    }
  }
  return labelSpace;
}

SkeletonLabelSpaces LabelSpacesOf(const TriangleMesh& mesh, const std::vector<int>& triangleSkeletonPoint,
  const SkeletonGraph& skeleton, const SkeletonFrames& frames, const std::vector<double>& radius,
  const std::vector<SkeletonLimb>& limbs)
{
  SkeletonLabelSpaces spaces;
  spaces.First = SkeletonLabelSpace(mesh, triangleSkeletonPoint, skeleton, frames, radius);
  if (HasBranch(limbs))
  {
    spaces.Alternative = std::move(spaces.First);
    spaces.First =
      BodyAndBranchesLabelSpace(mesh, triangleSkeletonPoint, skeleton, frames, limbs, Eigen::Matrix3d::Identity());
  }
  return spaces;
}

} // namespace polycubehex
