#include "Skeleton/SkeletonFrames.h"

#include <algorithm>
#include <cmath>

namespace polycubehex
{

namespace
{
Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
Vec3 Scaled(const Vec3& a, double s)
{
  return { a[0] * s, a[1] * s, a[2] * s };
}
double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}
bool Normalize(Vec3& a)
{
  const double n = Norm(a);
  if (!(n > 1e-300))
  {
    return false;
  }
  a = Scaled(a, 1.0 / n);
  return true;
}

// The global axis least aligned with t, made orthogonal to it.
Vec3 AnyPerpendicular(const Vec3& t)
{
  int axis = 0;
  for (int c = 1; c < 3; ++c)
  {
    if (std::fabs(t[c]) < std::fabs(t[axis]))
    {
      axis = c;
    }
  }
  Vec3 e{ 0.0, 0.0, 0.0 };
  e[axis] = 1.0;
  Vec3 u = Sub(e, Scaled(t, Dot(e, t)));
  Normalize(u);
  return u;
}

// Frame (t, u, t × u) for tangent t, with u the previous u carried by the minimal rotation taking the
// previous tangent to t (then re-orthonormalized, so that rounding does not accumulate along a chain).
void Transport(const Vec3& previousTangent, const Vec3& previousU, const Vec3& t, Vec3& u, Vec3& v)
{
  const Vec3 axis = Cross(previousTangent, t);
  const double s = Norm(axis);
  const double c = Dot(previousTangent, t);
  Vec3 rotated = previousU;
  if (s > 1e-15)
  {
    const Vec3 k = Scaled(axis, 1.0 / s);
    // Rodrigues: u cos + (k × u) sin + k (k·u)(1 − cos).
    const Vec3 kxu = Cross(k, previousU);
    const double ku = Dot(k, previousU);
    for (int i = 0; i < 3; ++i)
    {
      rotated[i] = previousU[i] * c + kxu[i] * s + k[i] * ku * (1.0 - c);
    }
  }
  u = Sub(rotated, Scaled(t, Dot(rotated, t)));
  if (!Normalize(u))
  {
    u = AnyPerpendicular(t);
  }
  v = Cross(t, u);
  Normalize(v);
}
} // namespace

SkeletonFrames ComputeSkeletonFrames(const SkeletonGraph& skeleton, int smoothing)
{
  const int n = skeleton.NumberOfPoints();
  SkeletonFrames frames;
  frames.Tangent.assign(n, { 1.0, 0.0, 0.0 });
  frames.U.assign(n, { 0.0, 1.0, 0.0 });
  frames.V.assign(n, { 0.0, 0.0, 1.0 });
  if (n == 0)
  {
    return frames;
  }
  smoothing = std::max(smoothing, 1);
  const std::vector<int> degree = SkeletonDegrees(skeleton);
  const CompressedRows adjacency = SkeletonAdjacency(skeleton);

  const std::vector<SkeletonChain> chains = DecomposeSkeleton(skeleton);
  std::vector<char> framed(n, 0);
  auto smoothedTangent = [&](const std::vector<int>& chain, int i) {
    const int edges = static_cast<int>(chain.size()) - 1;
    const bool closed = chain.front() == chain.back() && edges > 2;
    Vec3 sum{ 0.0, 0.0, 0.0 };
    // Edge j joins chain[j] and chain[j+1]; point i sits between edges i-1 and i.
    for (int j = i - smoothing; j < i + smoothing; ++j)
    {
      int e = j;
      if (closed)
      {
        e = ((j % edges) + edges) % edges;
      }
      else if (e < 0 || e >= edges)
      {
        continue;
      }
      Vec3 d = Sub(skeleton.Points[chain[e + 1]], skeleton.Points[chain[e]]);
      if (Normalize(d))
      {
        sum = { sum[0] + d[0], sum[1] + d[1], sum[2] + d[2] };
      }
    }
    return sum;
  };
  for (const SkeletonChain& c : chains)
  {
    const std::vector<int>& chain = c.Points;
    if (c.StartsComponent)
    {
      // The root: its frame from the first chain's direction and the global axis least aligned with it.
      Vec3 t{ 1.0, 0.0, 0.0 };
      if (chain.size() > 1)
      {
        t = smoothedTangent(chain, 0);
        if (!Normalize(t))
        {
          t = { 1.0, 0.0, 0.0 };
        }
      }
      frames.Tangent[chain.front()] = t;
      frames.U[chain.front()] = AnyPerpendicular(t);
      frames.V[chain.front()] = Cross(t, frames.U[chain.front()]);
      framed[chain.front()] = 1;
    }
    Vec3 t = frames.Tangent[chain.front()];
    Vec3 u = frames.U[chain.front()];
    for (size_t i = 1; i < chain.size(); ++i)
    {
      const int p = chain[i];
      if (framed[p])
      {
        continue; // a cycle closing on a framed point keeps the frame it has
      }
      Vec3 tangent = smoothedTangent(chain, static_cast<int>(i));
      if (!Normalize(tangent))
      {
        tangent = t;
      }
      Vec3 pu, pv;
      Transport(t, u, tangent, pu, pv);
      frames.Tangent[p] = tangent;
      frames.U[p] = pu;
      frames.V[p] = pv;
      framed[p] = 1;
      t = tangent;
      u = pu;
    }
  }
  return frames;
}

} // namespace polycubehex
