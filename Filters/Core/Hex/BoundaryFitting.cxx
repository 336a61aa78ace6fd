#include "Hex/BoundaryFitting.h"

#include "Mesh/TriangleLocator.h"

#include <algorithm>
#include <cmath>

namespace polycubehex
{

TriangleMesh BoundaryTriangles(const HexMesh& mesh, const std::vector<Quad>& quads)
{
  TriangleMesh boundary;
  boundary.Points = mesh.Points;
  boundary.Triangles.reserve(2 * quads.size());
  for (const Quad& q : quads)
  {
    boundary.Triangles.push_back({ q[0], q[1], q[2] });
    boundary.Triangles.push_back({ q[0], q[2], q[3] });
  }
  return boundary;
}

double MeanQuadEdgeLength(const HexMesh& mesh, const std::vector<Quad>& quads)
{
  double sum = 0.0;
  for (const Quad& q : quads)
  {
    for (int k = 0; k < 4; ++k)
    {
      sum += Distance(mesh.Points[q[k]], mesh.Points[q[(k + 1) % 4]]);
    }
  }
  return quads.empty() ? 0.0 : sum / (4.0 * quads.size());
}

namespace
{
// Points of the segment ab at most `spacing` apart: the inner ones, and its ends when `ends`.
void AppendSegmentSamples(const Vec3& a, const Vec3& b, double spacing, bool ends, std::vector<Vec3>& samples)
{
  const int pieces = std::max(1, static_cast<int>(std::ceil(Distance(a, b) / spacing)));
  for (int k = ends ? 0 : 1; k <= (ends ? pieces : pieces - 1); ++k)
  {
    const double t = double(k) / pieces;
    samples.push_back({ a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) });
  }
}
} // namespace

std::vector<Vec3> SurfaceSamples(const TriangleMesh& input, const MeshTopology& topology, double spacing)
{
  std::vector<Vec3> samples = input.Points;
  for (const std::array<int, 2>& e : topology.GetEdgeVertices())
  {
    AppendSegmentSamples(input.Points[e[0]], input.Points[e[1]], spacing, false, samples);
  }
  return samples;
}

std::vector<Vec3> EdgeSamples(
  const TriangleMesh& input, const MeshTopology& topology, const std::vector<int>& edges, double spacing)
{
  std::vector<Vec3> samples;
  for (int e : edges)
  {
    const std::array<int, 2>& ends = topology.GetEdgeVertices()[e];
    AppendSegmentSamples(input.Points[ends[0]], input.Points[ends[1]], spacing, true, samples);
  }
  return samples;
}

BoundaryPulls FindBoundaryPulls(const HexMesh& mesh, const std::vector<Quad>& quads, const std::vector<Vec3>& samples,
  const std::vector<double>& tolerances)
{
  BoundaryPulls pulls;
  pulls.Pull.assign(mesh.NumberOfPoints(), Vec3{ 0.0, 0.0, 0.0 });
  pulls.Weight.assign(mesh.NumberOfPoints(), 0.0);
  if (quads.empty())
  {
    return pulls;
  }
  const TriangleMesh boundary = BoundaryTriangles(mesh, quads);
  const TriangleLocator locator(boundary);
  for (std::size_t i = 0; i < samples.size(); ++i)
  {
    const Vec3& s = samples[i];
    const TriangleLocator::Closest closest = locator.FindClosest(s);
    pulls.Largest = std::max(pulls.Largest, closest.Distance);
    if (!(closest.Distance > tolerances[i]))
    {
      continue;
    }
    ++pulls.Misses;
    for (int k = 0; k < 3; ++k)
    {
      const int v = boundary.Triangles[closest.Triangle][k];
      const double w = closest.Barycentric[k];
      for (int c = 0; c < 3; ++c)
      {
        pulls.Pull[v][c] += w * (s[c] - closest.Point[c]);
      }
      pulls.Weight[v] += w;
    }
  }
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (pulls.Weight[v] > 0.0)
    {
      for (double& x : pulls.Pull[v])
      {
        x /= pulls.Weight[v];
      }
    }
  }
  return pulls;
}

} // namespace polycubehex
