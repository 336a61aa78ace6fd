#include "LabelSpace.h"

#include "Curvature.h"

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

std::vector<Eigen::Matrix3d> SkeletonLabelSpace(const TriangleMesh& mesh,
  const std::vector<int>& triangleSkeletonPoint, const SkeletonGraph& skeleton, const SkeletonFrames& frames,
  const std::vector<double>& radius)
{
  const int n = skeleton.NumberOfPoints();
  const std::vector<SkeletonChain> chains = DecomposeSkeleton(skeleton);
  // The chain that owns each point: the first chain in which it is not the starting point (the root: its chain).
  std::vector<int> owner(n, -1);
  for (size_t c = 0; c < chains.size(); ++c)
  {
    const std::vector<int>& points = chains[c].Points;
    for (size_t i = chains[c].StartsComponent ? 0 : 1; i < points.size(); ++i)
    {
      if (owner[points[i]] < 0)
      {
        owner[points[i]] = static_cast<int>(c);
      }
    }
  }

  // Alignment angle of every chain from its triangles' normals.
  const std::vector<Vec3> normals = TriangleNormals(mesh);
  std::vector<double> sine(chains.size(), 0.0), cosine(chains.size(), 0.0), weight(chains.size(), 0.0);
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
  // (below), or a 45° ambiguity would let two arms of one tube snap to different orientations.
  std::vector<double> angle(chains.size(), 0.0);
  std::vector<char> aligned(chains.size(), 0);
  for (size_t c = 0; c < chains.size(); ++c)
  {
    aligned[c] = std::hypot(sine[c], cosine[c]) > 0.3 * weight[c] ? 1 : 0;
    angle[c] = aligned[c] ? 0.25 * std::atan2(sine[c], cosine[c]) : 0.0;
  }
  auto alignedFrame = [&](int s, int chain) {
    const double theta = chain >= 0 ? angle[chain] : 0.0;
    const Eigen::Vector3d t = V3(frames.Tangent[s]), u = V3(frames.U[s]), v = V3(frames.V[s]);
    Eigen::Matrix3d q;
    q.row(0) = t.transpose();
    q.row(1) = (std::cos(theta) * u + std::sin(theta) * v).transpose();
    q.row(2) = (-std::sin(theta) * u + std::cos(theta) * v).transpose();
    return q;
  };

  std::vector<Eigen::Matrix3d> labelSpace(n, Eigen::Matrix3d::Identity());
  std::vector<char> done(n, 0);
  for (size_t c = 0; c < chains.size(); ++c)
  {
    const std::vector<int>& points = chains[c].Points;
    const int chain = static_cast<int>(c);
    Eigen::Matrix3d orientation;
    Eigen::Matrix3d first;
    if (chains[c].StartsComponent)
    {
      first = alignedFrame(points.front(), chain);
      orientation = NearestCubeRotation(first.transpose());
      labelSpace[points.front()] = orientation * first;
      done[points.front()] = 1;
    }
    if (points.size() < 2)
    {
      continue;
    }
    first = alignedFrame(points[1], chain);
    orientation = NearestCubeRotation(labelSpace[points.front()] * first.transpose());
    if (!aligned[c])
    {
      // Turn the normal-plane axes so that the chain starts with the label space it leaves from.
      const Eigen::Matrix3d wanted = orientation.transpose() * labelSpace[points.front()];
      const Eigen::Vector3d t = V3(frames.Tangent[points[1]]);
      Eigen::Vector3d u = wanted.row(1).transpose();
      u -= u.dot(t) * t;
      if (u.norm() > 1e-9)
      {
        angle[c] = std::atan2(u.dot(V3(frames.V[points[1]])), u.dot(V3(frames.U[points[1]])));
        first = alignedFrame(points[1], chain);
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
    const double settled = std::cos(15.0 / 180.0 * 3.14159265358979323846);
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
      if (!chains[c].OnCycle && i > 1 && tangent(i).dot(tangent(window)) < sharp)
      {
        // A sharp turn from `window`: find where it settles (the tangent turns less than 15° over the next two
        // radii), keep the label space of its start through it, and go on from there with the orientation
        // that maps the far side the same way (the full turn, snapped to quarter turns).
        size_t end = i;
        for (; end + 1 < points.size(); ++end)
        {
          size_t ahead = end;
          while (ahead + 1 < points.size() && arcTo[ahead + 1] - arcTo[end] <= 2.0 * radius[points[end]])
          {
            ++ahead;
          }
          if (tangent(end).dot(tangent(ahead)) > settled)
          {
            break;
          }
        }
        const Eigen::Matrix3d before = labelSpace[points[window]];
        for (size_t k = window + 1; k <= end; ++k)
        {
          labelSpace[points[k]] = before;
          done[points[k]] = 1;
        }
        first = alignedFrame(points[end], chain);
        orientation = NearestCubeRotation(before * first.transpose());
        i = end;
        window = end;
        continue;
      }
      labelSpace[s] = chains[c].OnCycle ? Eigen::Matrix3d(orientation * first)
                                        : Eigen::Matrix3d(orientation * alignedFrame(s, chain));
      done[s] = 1;
    }
  }
  // Near a junction the chains leaving it straighten from orientations snapped independently: blend each
  // chain's label space from the junction's over two junction radii, so that neighbouring triangles do not get
  // target edges rotated apart (they fold in the deformation).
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

} // namespace polycubehex
