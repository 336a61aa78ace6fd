#include "Hex/HexSmoothing.h"

#include "Mesh/Curvature.h"
#include "Hex/HexUntangling.h"
#include "Hex/StarQuality.h"
#include "Hex/BoundaryFitting.h"
#include "Hex/SurfaceProjection.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace polycubehex
{

namespace
{
// The scaled Jacobian does not see an edge's length, so a max-min climb can shrink a hex edge to nothing (a
// corner at 0 beats one at −0.5) and leave a hex no later move can open. A move may not shorten an edge below
// this fraction of its length before the smoothing, unless the edge was shorter still.
constexpr double CollapseFraction = 0.2;
// Relaxation rounds at most (each stops the next when it did not raise the minimum).
constexpr int MaxRelaxRounds = 8;
// They relax the hexes below the QualityThreshold, the hexes on the boundary and BoundaryRelaxRings rings around
// both, boundary vertices sliding: the boundary layers are where the mapping distorts, deeper hexes are the
// grid's cubes. Measured against relaxing only the hexes below 0.6 and two rings around them: fertility's mean
// 0.783 → 0.805, the rocker arm's 0.784 → 0.790, hepta's 0.912 → 0.929. With 2 rings instead of 4: 0.805, 0.780,
// 0.932; with every hex of the mesh, what 4 rings give on those meshes, but the torus at 63k hexes took 52 s
// (4 rings: 42 s; the hexes below 0.6 alone: 16 s) and at 435k hexes more than 20 minutes.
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
// The boundary fitting (BoundaryFitting.h; the figures below were measured without the crease samples, the bunny's on
// its polycube from before the branches' blend over one radius, LabelSpace.cxx): rounds at most; an input sample
// farther than FitTolerance times the mean boundary edge pulls (closer, the gap is mostly the chord of a bilinear face
// on a curved surface: pulling from 0.05 edges gave the bunny a Hausdorff distance of 1.68% instead of 1.74% of the
// diagonal, for a mean scaled Jacobian of 0.883 instead of 0.904); interior neighbours follow a boundary vertex by
// FitDrag of its move (without: the hepta at 2.03% instead of 1.72%, the bunny at 2.09%); a move is kept when the worst
// hex around every moved vertex stays at least min(before, max(FitQuality, the mesh's minimum)): the fitting never
// lowers the minimum.
constexpr int MaxFitRounds = 20;
constexpr double FitTolerance = 0.3;
constexpr double FitDrag = 0.6;
constexpr double FitQuality = 0.4;
// The input's creases (edges where the normal turns by more than CreaseAngle) are sampled every CreaseSpacing
// boundary edges and pull from CreaseFitTolerance edges: a crease inside a polycube face (a chamfer) lies on no
// polycube edge, and pulled from this close the boundary vertices nearest to it go onto it, so that hex edges run
// along it (Data/cad_block.vtp: CreaseDeviation 1.52% -> 0.27% of the diagonal, Hausdorff 0.68% -> 0.13%; at 0.15
// edges, 1.01% and 0.43%).
// Only the creases of a CAD tessellation are sampled so (FeatureCreases, chains at least MinimumCreaseLength
// boundary edges long): an organic surface's sharp noise is not (sampling every crease, the bunny's Hausdorff
// distance rose from 1.74% to 2.05% and its mean scaled Jacobian fell by 0.015; every feature crease, however short,
// 1.92%).
constexpr double MinimumCreaseLength = 2.0;
constexpr double CreaseSpacing = 0.5;
constexpr double CreaseFitTolerance = 0.05;

// Input triangles at a crease: the normal of a triangle sharing a vertex turns by more than CreaseAngle.
std::vector<char> CreaseTriangles(const TriangleMesh& input, const MeshTopology& topology, const std::vector<Vec3>& normals)
{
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
  return crease;
}

double MeanQuality(const HexMesh& mesh)
{
  double sum = 0.0;
  for (int h = 0; h < mesh.NumberOfHexes(); ++h)
  {
    sum += HexScaledJacobian(mesh, h);
  }
  return sum / std::max(1, mesh.NumberOfHexes());
}

// The smoothing's state and its steps (SmoothHexMesh runs them in order): the mesh, its map onto the input, the
// incidences, which vertices may move and how.
class HexSmoother
{
public:
  HexSmoother(HexMesh& mesh, ParametricMap& map, const TriangleMesh& input, const MeshTopology& topology,
    const HexSmoothingParameters& parameters, const ProgressCallback& progress);

  void LaplacianSweeps();
  bool UnlockAroundInverted();
  void Optimize(bool report);
  void Untangle() { UntangleHexes(this->Mesh, this->Boundary); }
  void Relax(bool forMean, int rounds, int progressOffset);
  void ClimbMean(bool interiorOnly);
  void FitBoundary();
  bool FitMove(int v, const Vec3& pull, double quality);
  void Report(double f)
  {
    // The optimization of the worst hexes runs again inside each relaxation round, whose share of the bar comes
    // after its own: the bar shows the furthest point reached, so that it never moves back.
    this->Furthest = std::max(this->Furthest, f);
    ReportProgress(this->Progress, this->Furthest);
  }
  int Kept = 0; ///< vertex moves kept

private:
  double WorstAround(int v) const;
  double ShortestAround(int v) const;
  bool Movable(int v) const;
  void FindCreaseLines();
  Vec3 OntoCreaseLine(int v, const Vec3& p) const;
  void Place(int v, const Vec3& target);
  double TryMove(int v, const Vec3& p, double before, bool strict);
  template <class Objective, class Accept>
  bool Climb(int v, const Objective& objective, const Accept& accept);
  std::vector<SlidingPlane> SlidingPlanes(bool forMean, std::vector<char>& fixed) const;
  std::vector<char> RelaxSeeds(bool forMean) const;

  HexMesh& Mesh;
  ParametricMap& Map;
  const TriangleMesh& Input;
  const MeshTopology& Topology;
  const HexSmoothingParameters& Parameters;
  const ProgressCallback& Progress;
  double Furthest = 0.0;
  int NumberOfPoints;
  int Total; ///< the progress bar's steps
  CompressedRows Hexes;      ///< per vertex, its hexes
  CompressedRows Neighbours; ///< per vertex, its edge neighbours
  std::vector<double> StartLength; ///< per entry of Neighbours, the edge's length before the smoothing
  std::vector<Vec3> Normals;       ///< of the input's triangles
  std::vector<char> Crease;        ///< per input triangle
  std::vector<char> Unlocked;      ///< vertices of inverted hexes: validity comes before keeping a crease sharp
  std::vector<std::array<int, 2>> CreaseLine;
  std::vector<char> Boundary;
};

HexSmoother::HexSmoother(HexMesh& mesh, ParametricMap& map, const TriangleMesh& input, const MeshTopology& topology,
  const HexSmoothingParameters& parameters, const ProgressCallback& progress)
  : Mesh(mesh)
  , Map(map)
  , Input(input)
  , Topology(topology)
  , Parameters(parameters)
  , Progress(progress)
  , NumberOfPoints(mesh.NumberOfPoints())
  , Total(std::max(1,
      parameters.SmoothingIterations + parameters.OptimizationIterations + MaxMeanRelaxRounds + MaxRelaxRounds +
        2 * MaxMeanClimbSweeps + MaxFitRounds))
  , Hexes(VertexHexes(mesh))
  , Neighbours(HexVertexNeighbors(mesh))
{
  const int np = this->NumberOfPoints;
  this->StartLength.resize(this->Neighbours.Indices.size());
  for (int v = 0; v < np; ++v)
  {
    for (int k = this->Neighbours.Offsets[v]; k < this->Neighbours.Offsets[v + 1]; ++k)
    {
      this->StartLength[k] = Distance(mesh.Points[v], mesh.Points[this->Neighbours.Indices[k]]);
    }
  }
  this->Normals = TriangleNormals(input);
  this->Crease = CreaseTriangles(input, topology, this->Normals);
  this->Unlocked.assign(np, 0);
  this->FindCreaseLines();
  this->Boundary.assign(np, 0);
  for (int v = 0; v < np; ++v)
  {
    this->Boundary[v] = map.OnBoundary[v] ? 1 : 0;
  }
}

double HexSmoother::WorstAround(int v) const
{
  double worst = std::numeric_limits<double>::infinity();
  for (const int* h = this->Hexes.RowBegin(v); h != this->Hexes.RowEnd(v); ++h)
  {
    worst = std::min(worst, HexScaledJacobian(this->Mesh, *h));
  }
  return worst;
}

// The shortest edge at v relative to its length at the start, capped at CollapseFraction.
double HexSmoother::ShortestAround(int v) const
{
  double shortest = CollapseFraction;
  for (int k = this->Neighbours.Offsets[v]; k < this->Neighbours.Offsets[v + 1]; ++k)
  {
    if (this->StartLength[k] > 0.0)
    {
      shortest = std::min(shortest,
        Distance(this->Mesh.Points[v], this->Mesh.Points[this->Neighbours.Indices[k]]) / this->StartLength[k]);
    }
  }
  return shortest;
}

bool HexSmoother::Movable(int v) const
{
  const ParametricMap& map = this->Map;
  const bool projects = this->Parameters.ProjectToSurface;
  if (this->Unlocked[v] && map.OnBoundary[v] && projects && map.Surface[v].Triangle >= 0)
  {
    return true;
  }
  if (!map.OnBoundary[v])
  {
    return true;
  }
  if (!projects || map.Surface[v].Triangle < 0)
  {
    return false;
  }
  return map.Faces[v] == 1 || !this->Crease[map.Surface[v].Triangle];
}

// A polycube-edge vertex on a crease of the input moves only along the line through its two neighbours on that
// polycube edge, so that the crease stays covered (moved off it, even a vertex whose hexes must unfold cuts the
// shape's edge).
void HexSmoother::FindCreaseLines()
{
  const ParametricMap& map = this->Map;
  this->CreaseLine.assign(this->NumberOfPoints, { -1, -1 });
  for (int v = 0; v < this->NumberOfPoints; ++v)
  {
    if (!map.OnBoundary[v] || map.Faces[v] != 2 || map.Surface[v].Triangle < 0 ||
      !this->Crease[map.Surface[v].Triangle])
    {
      continue;
    }
    std::vector<int> along;
    for (const int* w = this->Neighbours.RowBegin(v); w != this->Neighbours.RowEnd(v); ++w)
    {
      if (map.OnBoundary[*w] && map.Faces[*w] >= 2)
      {
        along.push_back(*w);
      }
    }
    if (along.size() == 2)
    {
      this->CreaseLine[v] = { along[0], along[1] };
    }
  }
}

Vec3 HexSmoother::OntoCreaseLine(int v, const Vec3& p) const
{
  const Eigen::Vector3d a(this->Mesh.Points[this->CreaseLine[v][0]].data()),
    b(this->Mesh.Points[this->CreaseLine[v][1]].data());
  const double length = (b - a).norm();
  if (!(length > 0.0))
  {
    return p;
  }
  const Eigen::Vector3d d = (b - a) / length;
  const Eigen::Vector3d q = a + (Eigen::Vector3d(p.data()) - a).dot(d) * d;
  return Vec3{ q[0], q[1], q[2] };
}

// Puts v at p, projected onto the input when it is a boundary vertex.
void HexSmoother::Place(int v, const Vec3& target)
{
  if (this->Map.OnBoundary[v])
  {
    const Vec3 p = this->CreaseLine[v][0] >= 0 ? this->OntoCreaseLine(v, target) : target;
    this->Map.Surface[v] = ProjectNear(this->Input, this->Topology, p, this->Map.Surface[v].Triangle);
    this->Mesh.Points[v] = Evaluate(this->Input, this->Map.Surface[v]);
  }
  else
  {
    this->Mesh.Points[v] = target;
  }
}

// Moves v to p (projected when on the boundary); keeps it when the worst Jacobian around v is not worse than
// `before` (strictly better when `strict`).
double HexSmoother::TryMove(int v, const Vec3& p, double before, bool strict)
{
  const Vec3 previous = this->Mesh.Points[v];
  const SurfacePoint previousSurface = this->Map.Surface[v];
  const double shortestBefore = this->ShortestAround(v);
  this->Place(v, p);
  const double after = this->WorstAround(v);
  if ((strict ? after > before : after >= before) && this->ShortestAround(v) >= shortestBefore)
  {
    return after;
  }
  this->Mesh.Points[v] = previous;
  this->Map.Surface[v] = previousSurface;
  return -std::numeric_limits<double>::infinity();
}

// Each movable vertex towards the mean of its neighbours (a boundary vertex: of its boundary neighbours), kept
// when the worst hex around it does not get worse.
void HexSmoother::LaplacianSweeps()
{
  const std::vector<char>& onBoundary = this->Map.OnBoundary;
  for (int sweep = 0; sweep < this->Parameters.SmoothingIterations; ++sweep)
  {
    for (int v = 0; v < this->NumberOfPoints; ++v)
    {
      if (!this->Movable(v))
      {
        continue;
      }
      Vec3 mean{ 0.0, 0.0, 0.0 };
      int n = 0;
      for (const int* w = this->Neighbours.RowBegin(v); w != this->Neighbours.RowEnd(v); ++w)
      {
        if (onBoundary[v] && !onBoundary[*w])
        {
          continue;
        }
        for (int c = 0; c < 3; ++c)
        {
          mean[c] += this->Mesh.Points[*w][c];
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
      this->Kept += this->TryMove(v, mean, this->WorstAround(v), false) > -std::numeric_limits<double>::infinity();
    }
    this->Report(double(sweep + 1) / this->Total);
  }
}

// One climb of v: along the gradient of `objective` (central differences), steps from a fifth of the mean edge
// length at v halving down to a thousandth, the first that `accept` takes kept; else v stays.
template <class Objective, class Accept>
bool HexSmoother::Climb(int v, const Objective& objective, const Accept& accept)
{
  std::vector<Vec3>& points = this->Mesh.Points;
  double size = 0.0;
  for (const int* w = this->Neighbours.RowBegin(v); w != this->Neighbours.RowEnd(v); ++w)
  {
    size += Distance(points[*w], points[v]) / this->Neighbours.RowSize(v);
  }
  const double h = 1e-4 * size;
  Vec3 gradient{ 0.0, 0.0, 0.0 };
  const Vec3 p = points[v];
  for (int c = 0; c < 3; ++c)
  {
    points[v][c] = p[c] + h;
    const double plus = objective();
    points[v][c] = p[c] - h;
    const double minus = objective();
    points[v][c] = p[c];
    gradient[c] = (plus - minus) / (2.0 * h);
  }
  const double norm = std::sqrt(gradient[0] * gradient[0] + gradient[1] * gradient[1] + gradient[2] * gradient[2]);
  if (!(norm > 0.0))
  {
    return false;
  }
  const SurfacePoint surfaceBefore = this->Map.Surface[v];
  for (double step = 0.2 * size; step > 1e-3 * size; step *= 0.5)
  {
    this->Place(v, { p[0] + step * gradient[0] / norm, p[1] + step * gradient[1] / norm, p[2] + step * gradient[2] / norm });
    if (accept())
    {
      return true;
    }
    points[v] = p;
    this->Map.Surface[v] = surfaceBefore;
  }
  return false;
}

// Climbs the soft minimum at the vertices of the hexes below the quality threshold.
void HexSmoother::Optimize(bool report)
{
  HexMesh& mesh = this->Mesh;
  // A climb of v reads only the vertices of the hexes around v: one that failed fails again, the same way, until
  // one of them moves, so it is not tried again before (the same mesh, sooner).
  std::vector<char> failed(this->NumberOfPoints, 0);
  for (int iteration = 0; iteration < this->Parameters.OptimizationIterations; ++iteration)
  {
    std::vector<int> active;
    for (int h = 0; h < mesh.NumberOfHexes(); ++h)
    {
      const double quality = HexScaledJacobian(mesh, h);
      if (quality < this->Parameters.QualityThreshold)
      {
        active.insert(active.end(), mesh.Hexes[h].begin(), mesh.Hexes[h].end());
      }
    }
    std::sort(active.begin(), active.end());
    active.erase(std::unique(active.begin(), active.end()), active.end());
    int moved = 0;
    for (int v : active)
    {
      if (failed[v] || !this->Movable(v))
      {
        continue;
      }
      // Climb a soft minimum of the hexes around v (the plain minimum has no useful gradient where two hexes
      // tie); a step is kept when it raises the soft minimum without lowering the true one.
      StarJacobians star(mesh, this->Hexes, v);
      const std::vector<double>& samples = star.Samples();
      const double before = WorstOf(samples), softBefore = SoftMinimumOf(samples),
                   shortestBefore = this->ShortestAround(v);
      if (this->Climb(v, [&]() { return SoftMinimumOf(star.Evaluate(mesh)); }, [&]() {
            const std::vector<double>& after = star.Evaluate(mesh);
            return WorstOf(after) >= before && SoftMinimumOf(after) > softBefore &&
              this->ShortestAround(v) >= shortestBefore;
          }))
      {
        ++this->Kept;
        ++moved;
        for (const int* h = this->Hexes.RowBegin(v); h != this->Hexes.RowEnd(v); ++h)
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
      this->Report(double(this->Parameters.SmoothingIterations + iteration + 1) / this->Total);
    }
    if (moved == 0)
    {
      break;
    }
  }
}

// Unlocks the vertices of the inverted hexes and of the hexes around them (room to move); false when none is
// inverted.
bool HexSmoother::UnlockAroundInverted()
{
  bool inverted = false;
  for (int h = 0; h < this->Mesh.NumberOfHexes(); ++h)
  {
    if (HexScaledJacobian(this->Mesh, h) <= 0.0)
    {
      inverted = true;
      for (int v : this->Mesh.Hexes[h])
      {
        for (const int* around = this->Hexes.RowBegin(v); around != this->Hexes.RowEnd(v); ++around)
        {
          for (int w : this->Mesh.Hexes[*around])
          {
            this->Unlocked[w] = 1;
          }
        }
      }
    }
  }
  return inverted;
}

// The tangent planes of the boundary vertices that slide in a relaxation round (none for the mean's), each
// such vertex cleared in `fixed`.
std::vector<SlidingPlane> HexSmoother::SlidingPlanes(bool forMean, std::vector<char>& fixed) const
{
  const ParametricMap& map = this->Map;
  std::vector<SlidingPlane> planes(this->NumberOfPoints);
  for (int v = 0; v < this->NumberOfPoints; ++v)
  {
    if (!forMean && this->Parameters.ProjectToSurface && map.OnBoundary[v] && map.Surface[v].Triangle >= 0 &&
      (this->Movable(v) || map.Faces[v] < 3))
    {
      const Eigen::Vector3d n(this->Normals[map.Surface[v].Triangle].data());
      const Eigen::Vector3d t0 =
        n.cross(std::abs(n[0]) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).normalized();
      const Eigen::Vector3d t1 = n.cross(t0);
      planes[v].Slides = true;
      planes[v].Tangents[0] = { t0[0], t0[1], t0[2] };
      planes[v].Tangents[1] = { t1[0], t1[1], t1[2] };
      fixed[v] = 0;
    }
  }
  return planes;
}

// The hexes a relaxation round starts from: those below its quality, and for the minimum's rounds those on the
// boundary.
std::vector<char> HexSmoother::RelaxSeeds(bool forMean) const
{
  std::vector<char> seeds(this->Mesh.NumberOfHexes(), 0);
  for (int h = 0; h < this->Mesh.NumberOfHexes(); ++h)
  {
    const double quality = HexScaledJacobian(this->Mesh, h);
    seeds[h] = quality < (forMean ? MeanRelaxQuality : this->Parameters.QualityThreshold) ? 1 : 0;
    for (int k = 0; !forMean && k < 8 && !seeds[h]; ++k)
    {
      seeds[h] = this->Boundary[this->Mesh.Hexes[h][k]];
    }
  }
  return seeds;
}

// Hexes relaxed together (HexUntangling.h: an energy of every hex's distortion, where the max-min climb sees one
// hex at a time). For the minimum: the boundary layers and the bad hexes (BoundaryRelaxRings), then climbed again
// and kept while the minimum rises (MinRelaxGain) with no more hexes inverted; boundary vertices slide on the
// input in their tangent plane, crease ones too and off their crease line (measured: held on it, the fertility's
// minimum fell from 0.14 to 0.003, the rocker arm's from 0.47 to 0.22), but for the polycube corners on a crease,
// which hold the shape's sharp corners. For the mean (`forMean`): the hexes below MeanRelaxQuality and two rings
// around them, interior vertices only, kept while the mean rises.
void HexSmoother::Relax(bool forMean, int rounds, int progressOffset)
{
  HexMesh& mesh = this->Mesh;
  ParametricMap& map = this->Map;
  for (int round = 0; round < rounds; ++round)
  {
    double minimumBefore = 0.0;
    const int invertedBefore = CountInvertedHexes(mesh, &minimumBefore);
    const double meanBefore = forMean ? MeanQuality(mesh) : 0.0;
    if (forMean && invertedBefore > 0)
    {
      break;
    }
    std::vector<char> fixed = this->Boundary;
    const std::vector<SlidingPlane> planes = this->SlidingPlanes(forMean, fixed);
    const std::vector<Vec3> points = mesh.Points;
    const std::vector<SurfacePoint> surface = map.Surface;
    const SurfaceProjector projector = [&](int v, const Vec3& p) {
      return Evaluate(this->Input, ProjectNear(this->Input, this->Topology, p, surface[v].Triangle));
    };
    if (RelaxHexes(mesh, this->RelaxSeeds(forMean), fixed, planes, projector, forMean ? 2 : BoundaryRelaxRings,
          forMean ? MeanRelaxStages : 2) == 0)
    {
      break;
    }
    for (int v = 0; v < this->NumberOfPoints; ++v)
    {
      if (planes[v].Slides)
      {
        // Where the projector put it (and the energy saw it), without Place()'s crease line.
        map.Surface[v] = ProjectNear(this->Input, this->Topology, mesh.Points[v], surface[v].Triangle);
        mesh.Points[v] = Evaluate(this->Input, map.Surface[v]);
      }
    }
    if (!forMean)
    {
      this->Optimize(false);
    }
    double minimumAfter = 0.0;
    const int invertedAfter = CountInvertedHexes(mesh, &minimumAfter);
    this->Report(double(this->Parameters.SmoothingIterations + this->Parameters.OptimizationIterations +
                   progressOffset + round + 1) /
      this->Total);
    const bool better = forMean ? MeanQuality(mesh) > meanBefore : minimumAfter > minimumBefore;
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
}

// Sweeps of single-vertex climbs on the sum of the scaled Jacobians around each vertex (MeanClimbQuality); of the
// interior vertices only after the boundary fitting, which the boundary's climbs would undo.
void HexSmoother::ClimbMean(bool interiorOnly)
{
  HexMesh& mesh = this->Mesh;
  double floor = 0.0;
  if (CountInvertedHexes(mesh, &floor) > 0)
  {
    return;
  }
  std::vector<char> active(this->NumberOfPoints, 0);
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
  double mean = MeanQuality(mesh);
  for (int sweep = 0; sweep < MaxMeanClimbSweeps; ++sweep)
  {
    std::vector<char> next(this->NumberOfPoints, 0);
    for (int v = 0; v < this->NumberOfPoints; ++v)
    {
      if (!active[v] || !this->Movable(v) || (interiorOnly && this->Map.OnBoundary[v]))
      {
        continue;
      }
      StarJacobians star(mesh, this->Hexes, v);
      const double sumBefore = SumOf(star.Samples()), shortestBefore = this->ShortestAround(v);
      if (this->Climb(v, [&]() { return SumOf(star.Evaluate(mesh)); }, [&]() {
            const std::vector<double>& after = star.Evaluate(mesh);
            return WorstOf(after) >= floor && SumOf(after) > sumBefore && this->ShortestAround(v) >= shortestBefore;
          }))
      {
        ++this->Kept;
        next[v] = 1;
        for (const int* w = this->Neighbours.RowBegin(v); w != this->Neighbours.RowEnd(v); ++w)
        {
          next[*w] = 1;
        }
      }
    }
    const int offset =
      interiorOnly ? this->Total - MaxMeanClimbSweeps : this->Total - 2 * MaxMeanClimbSweeps - MaxFitRounds;
    this->Report(double(offset + sweep + 1) / this->Total);
    const double after = MeanQuality(mesh);
    if (after - mean < MinMeanClimbGain)
    {
      break;
    }
    mean = after;
    active.swap(next);
  }
}

// Boundary vertex v by its pull, projected onto the input, its interior neighbours dragged by FitDrag of its move;
// kept at the first of halving steps after which the worst hex around each moved vertex is at least
// min(before, quality). A vertex on a polycube edge or corner slides too: the fitting is what puts one on a
// crease or a tip that the mapping missed.
bool HexSmoother::FitMove(int v, const Vec3& pull, double quality)
{
  std::vector<int> moved{ v };
  for (const int* w = this->Neighbours.RowBegin(v); w != this->Neighbours.RowEnd(v); ++w)
  {
    if (!this->Map.OnBoundary[*w])
    {
      moved.push_back(*w);
    }
  }
  std::vector<Vec3> previous;
  double floor = quality;
  for (int u : moved)
  {
    previous.push_back(this->Mesh.Points[u]);
    floor = std::min(floor, this->WorstAround(u));
  }
  const SurfacePoint previousSurface = this->Map.Surface[v];
  for (double step = 1.0; step > 0.1; step *= 0.5)
  {
    Vec3 target = previous[0];
    for (int c = 0; c < 3; ++c)
    {
      target[c] += step * pull[c];
    }
    this->Map.Surface[v] = ProjectNear(this->Input, this->Topology, target, previousSurface.Triangle);
    this->Mesh.Points[v] = Evaluate(this->Input, this->Map.Surface[v]);
    for (std::size_t k = 1; k < moved.size(); ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        this->Mesh.Points[moved[k]][c] = previous[k][c] + FitDrag * (this->Mesh.Points[v][c] - previous[0][c]);
      }
    }
    bool kept = true;
    for (std::size_t k = 0; k < moved.size() && kept; ++k)
    {
      kept = this->WorstAround(moved[k]) >= floor;
    }
    if (kept)
    {
      return true;
    }
    for (std::size_t k = 0; k < moved.size(); ++k)
    {
      this->Mesh.Points[moved[k]] = previous[k];
    }
    this->Map.Surface[v] = previousSurface;
  }
  return false;
}

// Rounds of pulls (BoundaryFitting.h) until no pulled vertex can move; then the interior climbs the mean again
// around the boundary that moved.
void HexSmoother::FitBoundary()
{
  double minimum = 0.0;
  if (!this->Parameters.FitBoundary || !this->Parameters.ProjectToSurface ||
    CountInvertedHexes(this->Mesh, &minimum) > 0)
  {
    return;
  }
  // A hex may fall to FitQuality for the shape's sake, but not below the mesh's worst.
  const double quality = std::max(FitQuality, minimum);
  const std::vector<Quad> quads = BoundaryQuads(this->Mesh);
  const double edge = MeanQuadEdgeLength(this->Mesh, quads);
  if (!(edge > 0.0))
  {
    return;
  }
  std::vector<Vec3> samples = SurfaceSamples(this->Input, this->Topology, edge);
  std::vector<double> tolerances(samples.size(), FitTolerance * edge);
  const std::vector<int> creaseEdges =
    FeatureCreases(this->Input, this->Topology, CreaseAngle, MinimumCreaseLength * edge);
  const std::vector<Vec3> creases = EdgeSamples(this->Input, this->Topology, creaseEdges, CreaseSpacing * edge);
  samples.insert(samples.end(), creases.begin(), creases.end());
  tolerances.resize(samples.size(), CreaseFitTolerance * edge);
  for (int round = 0; round < MaxFitRounds; ++round)
  {
    const BoundaryPulls pulls = FindBoundaryPulls(this->Mesh, quads, samples, tolerances);
    int moved = 0;
    for (int v = 0; v < this->NumberOfPoints; ++v)
    {
      if (pulls.Weight[v] > 0.0 && this->Map.OnBoundary[v] && this->Map.Surface[v].Triangle >= 0)
      {
        moved += this->FitMove(v, pulls.Pull[v], quality);
      }
    }
    this->Kept += moved;
    this->Report(double(this->Total - MaxFitRounds - MaxMeanClimbSweeps + round + 1) / this->Total);
    if (moved == 0)
    {
      break;
    }
  }
  this->ClimbMean(true);
}
} // namespace

int SmoothHexMesh(HexMesh& mesh, ParametricMap& map, const TriangleMesh& input, const MeshTopology& topology,
  const HexSmoothingParameters& parameters, const ProgressCallback& progress, SmoothingSeconds* seconds)
{
  SmoothingSeconds steps{};
  auto start = std::chrono::steady_clock::now();
  auto lap = [&](int step) {
    const auto now = std::chrono::steady_clock::now();
    steps[step] = std::chrono::duration<double>(now - start).count();
    start = now;
  };
  HexSmoother smoother(mesh, map, input, topology, parameters, progress);
  smoother.LaplacianSweeps();
  lap(0);
  // Two passes, each first unlocking the crease vertices around the hexes still inverted (validity first); the
  // second only if some still are. A fold that single moves cannot undo is then untangled as a whole
  // (HexUntangling.h), boundary fixed, and the optimization climbs once more.
  smoother.UnlockAroundInverted();
  smoother.Optimize(true);
  if (smoother.UnlockAroundInverted())
  {
    smoother.Optimize(true);
  }
  if (smoother.UnlockAroundInverted())
  {
    smoother.Untangle();
    smoother.Optimize(true);
    if (parameters.StopWhenInverted && CountInvertedHexes(mesh) > 0)
    {
      lap(1);
      smoother.Report(1.0);
      if (seconds)
      {
        *seconds = steps;
      }
      return smoother.Kept;
    }
  }
  lap(1);
  smoother.Relax(true, MaxMeanRelaxRounds, 0);
  lap(2);
  smoother.Relax(false, MaxRelaxRounds, MaxMeanRelaxRounds);
  lap(3);
  smoother.ClimbMean(false);
  lap(4);
  smoother.FitBoundary();
  lap(5);
  smoother.Report(1.0);
  if (seconds)
  {
    *seconds = steps;
  }
  return smoother.Kept;
}

} // namespace polycubehex
