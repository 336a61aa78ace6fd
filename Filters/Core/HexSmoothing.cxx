#include "HexSmoothing.h"

#include "Curvature.h"
#include "HexUntangling.h"
#include "SurfaceProjection.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace polycubehex
{

namespace
{
// A polycube edge on a crease of the input sharper than this stays where the mapping put it, so that the
// shape's sharp edges stay sharp; on a smooth part its vertices slide on the surface like the others.
constexpr double CreaseAngle = 30.0;
// Sharpness k of the soft minimum −log Σ exp(−k J) / k that the optimization climbs.
constexpr double SoftMinimumSharpness = 20.0;
// The scaled Jacobian does not see an edge's length, so a max-min climb can shrink a hex edge to nothing (a
// corner at 0 beats one at −0.5) and leave a hex no later move can open. A move may not shorten an edge below
// this fraction of its length before the smoothing, unless the edge was shorter still.
constexpr double CollapseFraction = 0.2;
// Relaxation rounds at most (each stops the next when it did not raise the minimum).
constexpr int MaxRelaxRounds = 8;
// They relax the hexes below the QualityThreshold, the hexes on the boundary and BoundaryRelaxRings rings around
// both, boundary vertices sliding: the boundary layers are where the mapping distorts, deeper hexes are the
// grid's cubes. Measured against the hexes below 0.6 and two rings (session 4): fertility's mean 0.783 → 0.805,
// the rocker arm's 0.784 → 0.790, hepta's 0.912 → 0.929. With 2 rings instead of 4: 0.805, 0.780, 0.932; with
// every hex of the mesh, what 4 rings give on those meshes, but the torus at 63k hexes took 52 s (4 rings: 42 s;
// session 4: 16 s) and at 435k hexes more than 20 minutes.
constexpr int BoundaryRelaxRings = 4;
// A round that raised the minimum by less than this is the last (kept): at scale the rounds go on for thousandths
// (the torus at 63k hexes: 38 → 30 s, the same minimum and mean; the real models stop before it anyway).
constexpr double MinRelaxGain = 0.01;
// Before that, for the mean (when no hex is inverted): the hexes below MeanRelaxQuality, interior vertices
// only, kept if the mean rises; the minimum may fall, the rounds above raise it again. (Measured: sliding the
// boundary for the mean took the L-block's Hausdorff distance past 1%; the max-min climb after the round
// tripled the time for little; after the minimum's rounds, no round kept the minimum; three rounds instead of
// one gained 0.001 on the means and took the torus at 63k hexes from 7 to 34 s.)
constexpr double MeanRelaxQuality = 0.8;
constexpr int MaxMeanRelaxRounds = 1;
constexpr int MeanRelaxStages = 1;
// Last, the mean itself: sweeps of single-vertex climbs on the sum of the scaled Jacobians around each vertex,
// the global minimum a floor, over the vertices of the hexes below MeanClimbQuality and then of those around
// the moves of the sweep before, until a sweep raises the mean by less than MinMeanClimbGain. The relaxation
// energy above measures distortion from the grid's cubes, not the scaled Jacobian: on the rocker arm this
// climb took the mean from 0.790 to 0.870, fertility's from 0.805 to 0.871, hepta's from 0.937 to 0.954.
constexpr int MaxMeanClimbSweeps = 20;
constexpr double MeanClimbQuality = 0.999;
constexpr double MinMeanClimbGain = 1e-3;

// The Jacobian samples of the hexes around one vertex while only that vertex moves (its climb evaluates them
// many times): per hex, HexJacobianSamples values, the hexes in the order of `hexes`' row.
class StarJacobians
{
public:
  StarJacobians(const HexMesh& mesh, const CompressedRows& hexes, int v)
    : Values(HexJacobianSamples * static_cast<size_t>(hexes.RowSize(v)))
  {
    double* values = this->Values.data();
    for (const int* h = hexes.RowBegin(v); h != hexes.RowEnd(v); ++h, values += HexJacobianSamples)
    {
      const Hex& hex = mesh.Hexes[*h];
      this->Hexes.emplace_back(
        mesh, *h, static_cast<int>(std::find(hex.begin(), hex.end(), v) - hex.begin()), values);
    }
  }

  /// The samples of the last evaluation, or of the construction.
  const std::vector<double>& Samples() const { return this->Values; }

  const std::vector<double>& Evaluate(const HexMesh& mesh)
  {
    for (size_t k = 0; k < this->Hexes.size(); ++k)
    {
      this->Hexes[k].Evaluate(mesh, this->Values.data() + HexJacobianSamples * k);
    }
    return this->Values;
  }

private:
  std::vector<MovingCornerJacobians> Hexes;
  std::vector<double> Values;
};

// From a star's samples: the worst hex's scaled Jacobian (as the minimum of HexScaledJacobian over the hexes).
double WorstOf(const std::vector<double>& samples)
{
  double worst = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < samples.size(); k += HexJacobianSamples)
  {
    worst = std::min(worst, *std::min_element(samples.data() + k, samples.data() + k + HexJacobianSamples));
  }
  return worst;
}

// The sum of the hexes' scaled Jacobians.
double SumOf(const std::vector<double>& samples)
{
  double sum = 0.0;
  for (size_t k = 0; k < samples.size(); k += HexJacobianSamples)
  {
    sum += *std::min_element(samples.data() + k, samples.data() + k + HexJacobianSamples);
  }
  return sum;
}

// A soft minimum over every sample: smooth where a hex's own minimum switches samples.
double SoftMinimumOf(const std::vector<double>& samples)
{
  double worst = std::numeric_limits<double>::infinity();
  for (double c : samples)
  {
    worst = std::min(worst, c);
  }
  double sum = 0.0;
  for (double c : samples)
  {
    sum += std::exp(-SoftMinimumSharpness * (c - worst));
  }
  return worst - std::log(sum) / SoftMinimumSharpness;
}
} // namespace

int SmoothHexMesh(HexMesh& mesh, ParametricMap& map, const TriangleMesh& input, const MeshTopology& topology,
  const HexSmoothingParameters& parameters, const ProgressCallback& callerProgress)
{
  // The optimization of the worst hexes runs again inside each relaxation round, whose share of the bar comes
  // after its own: the bar shows the furthest point reached, so that it never moves back.
  double furthest = 0.0;
  const ProgressCallback progress = [&](double f) {
    furthest = std::max(furthest, f);
    ReportProgress(callerProgress, furthest);
  };
  const int np = mesh.NumberOfPoints();
  const CompressedRows hexes = VertexHexes(mesh);
  const CompressedRows neighbours = HexVertexNeighbors(mesh);
  auto worstAround = [&](int v) {
    double worst = std::numeric_limits<double>::infinity();
    for (const int* h = hexes.RowBegin(v); h != hexes.RowEnd(v); ++h)
    {
      worst = std::min(worst, HexScaledJacobian(mesh, *h));
    }
    return worst;
  };
  std::vector<double> startLength(neighbours.Indices.size());
  for (int v = 0; v < np; ++v)
  {
    for (int k = neighbours.Offsets[v]; k < neighbours.Offsets[v + 1]; ++k)
    {
      startLength[k] = Distance(mesh.Points[v], mesh.Points[neighbours.Indices[k]]);
    }
  }
  // The shortest edge at v relative to its length at the start, capped at CollapseFraction.
  auto shortestAround = [&](int v) {
    double shortest = CollapseFraction;
    for (int k = neighbours.Offsets[v]; k < neighbours.Offsets[v + 1]; ++k)
    {
      if (startLength[k] > 0.0)
      {
        shortest = std::min(shortest, Distance(mesh.Points[v], mesh.Points[neighbours.Indices[k]]) / startLength[k]);
      }
    }
    return shortest;
  };
  // Input triangles at a crease: the normal of a triangle sharing a vertex turns by more than CreaseAngle.
  const std::vector<Vec3> normals = TriangleNormals(input);
  const CompressedRows& vertexTriangles = topology.GetVertexTriangles();
  std::vector<char> crease(input.NumberOfTriangles(), 0);
  const double creaseCosine = std::cos(CreaseAngle * 3.14159265358979323846 / 180.0);
  for (int t = 0; t < input.NumberOfTriangles(); ++t)
  {
    for (int corner : input.Triangles[t])
    {
      for (const int* u = vertexTriangles.RowBegin(corner); u != vertexTriangles.RowEnd(corner); ++u)
      {
        const double c =
          normals[t][0] * normals[*u][0] + normals[t][1] * normals[*u][1] + normals[t][2] * normals[*u][2];
        crease[t] = crease[t] || c < creaseCosine;
      }
    }
  }
  // Vertices of inverted hexes: validity comes before keeping a crease sharp.
  std::vector<char> unlocked(np, 0);
  auto movable = [&](int v) {
    if (unlocked[v] && map.OnBoundary[v] && parameters.ProjectToSurface && map.Surface[v].Triangle >= 0)
    {
      return true;
    }
    if (!map.OnBoundary[v])
    {
      return true;
    }
    if (!parameters.ProjectToSurface || map.Surface[v].Triangle < 0)
    {
      return false;
    }
    return map.Faces[v] == 1 || !crease[map.Surface[v].Triangle];
  };
  // A polycube-edge vertex on a crease of the input moves only along the line through its two neighbours on
  // that polycube edge, so that the crease stays covered (moved off it, even a vertex whose hexes must unfold
  // cuts the shape's edge).
  std::vector<std::array<int, 2>> creaseLine(np, { -1, -1 });
  for (int v = 0; v < np; ++v)
  {
    if (!map.OnBoundary[v] || map.Faces[v] != 2 || map.Surface[v].Triangle < 0 || !crease[map.Surface[v].Triangle])
    {
      continue;
    }
    std::vector<int> along;
    for (const int* w = neighbours.RowBegin(v); w != neighbours.RowEnd(v); ++w)
    {
      if (map.OnBoundary[*w] && map.Faces[*w] >= 2)
      {
        along.push_back(*w);
      }
    }
    if (along.size() == 2)
    {
      creaseLine[v] = { along[0], along[1] };
    }
  }
  auto ontoCreaseLine = [&](int v, const Vec3& p) {
    const Eigen::Vector3d a(mesh.Points[creaseLine[v][0]].data()), b(mesh.Points[creaseLine[v][1]].data());
    const double length = (b - a).norm();
    if (!(length > 0.0))
    {
      return p;
    }
    const Eigen::Vector3d d = (b - a) / length;
    const Eigen::Vector3d q = a + (Eigen::Vector3d(p.data()) - a).dot(d) * d;
    return Vec3{ q[0], q[1], q[2] };
  };
  // Puts v at p, projected onto the input when it is a boundary vertex.
  auto place = [&](int v, const Vec3& target) {
    if (map.OnBoundary[v])
    {
      const Vec3 p = creaseLine[v][0] >= 0 ? ontoCreaseLine(v, target) : target;
      map.Surface[v] = ProjectNear(input, topology, p, map.Surface[v].Triangle);
      mesh.Points[v] = Evaluate(input, map.Surface[v]);
    }
    else
    {
      mesh.Points[v] = target;
    }
  };
  // Moves v to p (projected when on the boundary); keeps it when the worst Jacobian around v is not worse
  // than `before` (strictly better when `strict`).
  auto tryMove = [&](int v, const Vec3& p, double before, bool strict) {
    const Vec3 previous = mesh.Points[v];
    const SurfacePoint previousSurface = map.Surface[v];
    const double shortestBefore = shortestAround(v);
    place(v, p);
    const double after = worstAround(v);
    if ((strict ? after > before : after >= before) && shortestAround(v) >= shortestBefore)
    {
      return after;
    }
    mesh.Points[v] = previous;
    map.Surface[v] = previousSurface;
    return -std::numeric_limits<double>::infinity();
  };
  std::vector<char> boundary(np, 0);
  for (int v = 0; v < np; ++v)
  {
    boundary[v] = map.OnBoundary[v] ? 1 : 0;
  }
  const int total =
    std::max(1, parameters.SmoothingIterations + parameters.OptimizationIterations + MaxMeanRelaxRounds + MaxRelaxRounds +
                  MaxMeanClimbSweeps);
  int kept = 0;
  for (int sweep = 0; sweep < parameters.SmoothingIterations; ++sweep)
  {
    for (int v = 0; v < np; ++v)
    {
      if (!movable(v))
      {
        continue;
      }
      Vec3 mean{ 0.0, 0.0, 0.0 };
      int n = 0;
      for (const int* w = neighbours.RowBegin(v); w != neighbours.RowEnd(v); ++w)
      {
        if (map.OnBoundary[v] && !map.OnBoundary[*w])
        {
          continue;
        }
        for (int c = 0; c < 3; ++c)
        {
          mean[c] += mesh.Points[*w][c];
        }
        ++n;
      }
      if (n == 0)
      {
        continue;
      }
      for (double& x : mean)
      {
        x /= n;
      }
      kept += tryMove(v, mean, worstAround(v), false) > -std::numeric_limits<double>::infinity() ? 1 : 0;
    }
    ReportProgress(progress, double(sweep + 1) / total);
  }

  // One climb of v: along the gradient of `objective` (central differences), steps from a fifth of the mean edge
  // length at v halving down to a thousandth, the first that `accept` takes kept; else v stays.
  auto climb = [&](int v, const auto& objective, const auto& accept) {
    double size = 0.0;
    for (const int* w = neighbours.RowBegin(v); w != neighbours.RowEnd(v); ++w)
    {
      size += Distance(mesh.Points[*w], mesh.Points[v]) / neighbours.RowSize(v);
    }
    const double h = 1e-4 * size;
    Vec3 gradient{ 0.0, 0.0, 0.0 };
    const Vec3 p = mesh.Points[v];
    for (int c = 0; c < 3; ++c)
    {
      mesh.Points[v][c] = p[c] + h;
      const double plus = objective();
      mesh.Points[v][c] = p[c] - h;
      const double minus = objective();
      mesh.Points[v][c] = p[c];
      gradient[c] = (plus - minus) / (2.0 * h);
    }
    const double norm = std::sqrt(gradient[0] * gradient[0] + gradient[1] * gradient[1] + gradient[2] * gradient[2]);
    if (!(norm > 0.0))
    {
      return false;
    }
    const SurfacePoint surfaceBefore = map.Surface[v];
    for (double step = 0.2 * size; step > 1e-3 * size; step *= 0.5)
    {
      place(v, { p[0] + step * gradient[0] / norm, p[1] + step * gradient[1] / norm, p[2] + step * gradient[2] / norm });
      if (accept())
      {
        return true;
      }
      mesh.Points[v] = p;
      map.Surface[v] = surfaceBefore;
    }
    return false;
  };
  // Climbs the soft minimum at the vertices of the hexes below the quality threshold.
  auto optimize = [&](bool report) {
    // A climb of v reads only the vertices of the hexes around v: one that failed fails again, the same way,
    // until one of them moves, so it is not tried again before (the same mesh, sooner).
    std::vector<char> failed(np, 0);
    for (int iteration = 0; iteration < parameters.OptimizationIterations; ++iteration)
    {
      std::vector<int> active;
      for (int h = 0; h < mesh.NumberOfHexes(); ++h)
      {
        const double quality = HexScaledJacobian(mesh, h);
        if (quality < parameters.QualityThreshold)
        {
          active.insert(active.end(), mesh.Hexes[h].begin(), mesh.Hexes[h].end());
        }
      }
      std::sort(active.begin(), active.end());
      active.erase(std::unique(active.begin(), active.end()), active.end());
      int moved = 0;
      for (int v : active)
      {
        if (failed[v] || !movable(v))
        {
          continue;
        }
        // Climb a soft minimum of the hexes around v (the plain minimum has no useful gradient where two hexes
        // tie); a step is kept when it raises the soft minimum without lowering the true one.
        StarJacobians star(mesh, hexes, v);
        const std::vector<double>& samples = star.Samples();
        const double before = WorstOf(samples), softBefore = SoftMinimumOf(samples), shortestBefore = shortestAround(v);
        if (climb(v, [&]() { return SoftMinimumOf(star.Evaluate(mesh)); }, [&]() {
              const std::vector<double>& after = star.Evaluate(mesh);
              return WorstOf(after) >= before && SoftMinimumOf(after) > softBefore &&
                shortestAround(v) >= shortestBefore;
            }))
        {
          ++kept;
          ++moved;
          for (const int* h = hexes.RowBegin(v); h != hexes.RowEnd(v); ++h)
          {
            for (int w : mesh.Hexes[*h])
            {
              failed[w] = 0;
            }
          }
        }
        else
        {
          failed[v] = 1;
        }
      }
      if (report)
      {
        ReportProgress(progress, double(parameters.SmoothingIterations + iteration + 1) / total);
      }
      if (moved == 0)
      {
        break;
      }
    }
  };
  auto unlockAroundInverted = [&]() {
    bool inverted = false;
    for (int h = 0; h < mesh.NumberOfHexes(); ++h)
    {
      if (HexScaledJacobian(mesh, h) <= 0.0)
      {
        inverted = true;
        for (int v : mesh.Hexes[h])
        {
          for (const int* around = hexes.RowBegin(v); around != hexes.RowEnd(v); ++around)
          {
            for (int w : mesh.Hexes[*around])
            {
              unlocked[w] = 1; // the hexes around it too: room to move
            }
          }
        }
      }
    }
    return inverted;
  };
  // Hexes relaxed together (HexUntangling.h: an energy of every hex's distortion, where the max-min climb sees
  // one hex at a time). For the minimum: the boundary layers and the bad hexes (BoundaryRelaxRings), then
  // climbed again and kept while the minimum rises (MinRelaxGain) with no more hexes inverted; boundary vertices
  // slide on the input in their tangent plane, crease ones too and off their crease line (measured: held on it,
  // the fertility's minimum fell from 0.14 to 0.003, the rocker arm's from 0.47 to 0.22), but for the polycube
  // corners on a crease, which hold the shape's sharp corners. For the mean (`forMean`): the hexes below MeanRelaxQuality and two
  // rings around them, interior vertices only, kept while the mean rises.
  auto meanQuality = [&]() {
    double sum = 0.0;
    for (int h = 0; h < mesh.NumberOfHexes(); ++h)
    {
      sum += HexScaledJacobian(mesh, h);
    }
    return sum / std::max(1, mesh.NumberOfHexes());
  };
  auto relax = [&](bool forMean, int rounds, int progressOffset) {
    for (int round = 0; round < rounds; ++round)
    {
      double minimumBefore = 0.0;
      const int invertedBefore = CountInvertedHexes(mesh, &minimumBefore);
      const double meanBefore = forMean ? meanQuality() : 0.0;
      if (forMean && invertedBefore > 0)
      {
        break;
      }
      std::vector<SlidingPlane> planes(np);
      std::vector<char> fixed = boundary;
      for (int v = 0; v < np; ++v)
      {
        if (!forMean && parameters.ProjectToSurface && map.OnBoundary[v] && map.Surface[v].Triangle >= 0 &&
          (movable(v) || map.Faces[v] < 3))
        {
          const Eigen::Vector3d n(normals[map.Surface[v].Triangle].data());
          const Eigen::Vector3d t0 =
            n.cross(std::abs(n[0]) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).normalized();
          const Eigen::Vector3d t1 = n.cross(t0);
          planes[v].Slides = true;
          planes[v].Tangents[0] = { t0[0], t0[1], t0[2] };
          planes[v].Tangents[1] = { t1[0], t1[1], t1[2] };
          fixed[v] = 0;
        }
      }
      const std::vector<Vec3> points = mesh.Points;
      const std::vector<SurfacePoint> surface = map.Surface;
      const SurfaceProjector projector = [&](int v, const Vec3& p) {
        return Evaluate(input, ProjectNear(input, topology, p, surface[v].Triangle));
      };
      std::vector<char> seeds(mesh.NumberOfHexes(), 0);
      for (int h = 0; h < mesh.NumberOfHexes(); ++h)
      {
        const double quality = HexScaledJacobian(mesh, h);
        seeds[h] = quality < (forMean ? MeanRelaxQuality : parameters.QualityThreshold) ? 1 : 0;
        for (int k = 0; !forMean && k < 8 && !seeds[h]; ++k)
        {
          seeds[h] = boundary[mesh.Hexes[h][k]];
        }
      }
      if (RelaxHexes(mesh, seeds, fixed, planes, projector, forMean ? 2 : BoundaryRelaxRings,
            forMean ? MeanRelaxStages : 2) == 0)
      {
        break;
      }
      for (int v = 0; v < np; ++v)
      {
        if (planes[v].Slides)
        {
          // Where the projector put it (and the energy saw it), without place()'s crease line.
          map.Surface[v] = ProjectNear(input, topology, mesh.Points[v], surface[v].Triangle);
          mesh.Points[v] = Evaluate(input, map.Surface[v]);
        }
      }
      if (!forMean)
      {
        optimize(false);
      }
      double minimumAfter = 0.0;
      const int invertedAfter = CountInvertedHexes(mesh, &minimumAfter);
      ReportProgress(progress,
        double(parameters.SmoothingIterations + parameters.OptimizationIterations + progressOffset + round + 1) / total);
      const bool better = forMean ? meanQuality() > meanBefore : minimumAfter > minimumBefore;
      if (invertedAfter > invertedBefore || (invertedAfter == invertedBefore && !better))
      {
        mesh.Points = points;
        map.Surface = surface;
        break;
      }
      if (!forMean && invertedAfter == 0 && minimumAfter - minimumBefore < MinRelaxGain)
      {
        break; // kept, but another round would gain less still
      }
    }
  };
  auto climbMean = [&]() {
    double floor = 0.0;
    if (CountInvertedHexes(mesh, &floor) > 0)
    {
      return;
    }
    std::vector<char> active(np, 0);
    for (int h = 0; h < mesh.NumberOfHexes(); ++h)
    {
      if (HexScaledJacobian(mesh, h) < MeanClimbQuality)
      {
        for (int v : mesh.Hexes[h])
        {
          active[v] = 1;
        }
      }
    }
    double mean = meanQuality();
    for (int sweep = 0; sweep < MaxMeanClimbSweeps; ++sweep)
    {
      std::vector<char> next(np, 0);
      for (int v = 0; v < np; ++v)
      {
        if (!active[v] || !movable(v))
        {
          continue;
        }
        StarJacobians star(mesh, hexes, v);
        const double sumBefore = SumOf(star.Samples()), shortestBefore = shortestAround(v);
        if (climb(v, [&]() { return SumOf(star.Evaluate(mesh)); }, [&]() {
              const std::vector<double>& after = star.Evaluate(mesh);
              return WorstOf(after) >= floor && SumOf(after) > sumBefore && shortestAround(v) >= shortestBefore;
            }))
        {
          ++kept;
          next[v] = 1;
          for (const int* w = neighbours.RowBegin(v); w != neighbours.RowEnd(v); ++w)
          {
            next[*w] = 1;
          }
        }
      }
      ReportProgress(progress, double(total - MaxMeanClimbSweeps + sweep + 1) / total);
      const double after = meanQuality();
      if (after - mean < MinMeanClimbGain)
      {
        break;
      }
      mean = after;
      active.swap(next);
    }
  };
  // Two passes, each first unlocking the crease vertices around the hexes still inverted (validity first); the
  // second only if some still are. A fold that single moves cannot undo is then untangled as a whole
  // (HexUntangling.h), boundary fixed, and the optimization climbs once more.
  unlockAroundInverted();
  optimize(true);
  if (unlockAroundInverted())
  {
    optimize(true);
  }
  if (unlockAroundInverted())
  {
    UntangleHexes(mesh, boundary);
    optimize(true);
    if (parameters.StopWhenInverted && CountInvertedHexes(mesh) > 0)
    {
      ReportProgress(progress, 1.0);
      return kept;
    }
  }
  relax(true, MaxMeanRelaxRounds, 0);
  relax(false, MaxRelaxRounds, MaxMeanRelaxRounds);
  climbMean();
  ReportProgress(progress, 1.0);
  return kept;
}

} // namespace polycubehex
