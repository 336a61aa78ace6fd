#include "Hex/HexUntangling.h"

#include "Numerics/LBFGS.h"
#include "Common/Parallel.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace polycubehex
{

namespace
{
constexpr int EpsilonStages = 50;
constexpr int StallStages = 20;
constexpr int IterationsPerStage = 100;

// Each Jacobian sample of a hex is three edge vectors: at a corner the three edges leaving it (right-handed,
// HexCornerEdges), at the centre the principal axes over 4 (Verdict's), the weighted sums of the 8 vertices below.
// Written out rather than read from a table of terms, because this is the energy's inner loop.
constexpr double CentreAxes[3][8] = { { -0.25, 0.25, 0.25, -0.25, -0.25, 0.25, 0.25, -0.25 },
  { -0.25, -0.25, 0.25, 0.25, -0.25, -0.25, 0.25, 0.25 }, { -0.25, -0.25, -0.25, -0.25, 0.25, 0.25, 0.25, 0.25 } };

Eigen::Matrix3d SampleEdges(const Eigen::Vector3d p[8], int sample)
{
  Eigen::Matrix3d j;
  for (int k = 0; k < 3; ++k)
  {
    if (sample < 8)
    {
      j.col(k) = p[HexCornerEdges[sample][k]] - p[sample];
    }
    else
    {
      j.col(k).setZero();
      for (int v = 0; v < 8; ++v)
      {
        j.col(k) += CentreAxes[k][v] * p[v];
      }
    }
  }
  return j;
}

// The gradient of a sample with respect to the vertices, from its derivative `dj` by the edge vectors.
void ScatterSampleGradient(const Eigen::Matrix3d& dj, int sample, Eigen::Vector3d corner[8])
{
  for (int k = 0; k < 3; ++k)
  {
    if (sample < 8)
    {
      corner[sample] -= dj.col(k);
      corner[HexCornerEdges[sample][k]] += dj.col(k);
    }
    else
    {
      for (int v = 0; v < 8; ++v)
      {
        corner[v] += CentreAxes[k][v] * dj.col(k);
      }
    }
  }
}

struct HexProblem
{
  const HexMesh* Mesh = nullptr;
  std::vector<int> Hexes;           // of the region
  std::vector<double> InverseScale; // per region hex
  std::vector<int> Unknown;         // per point: index of its first coordinate in z, or -1
  std::vector<int> Free;            // the points with unknowns
  std::vector<int> FreeIndex;       // per point: its index in Free, or -1
  const std::vector<SlidingPlane>* Planes = nullptr; // per point, when some vertices slide
  const SurfaceProjector* Projector = nullptr;
  double Epsilon = 1.0;

  bool Slides(int v) const { return this->Planes && (*this->Planes)[v].Slides; }

  Eigen::Vector3d Position(int v) const
  {
    return Eigen::Vector3d(this->Mesh->Points[v][0], this->Mesh->Points[v][1], this->Mesh->Points[v][2]);
  }

  // A sliding vertex has two unknowns, its offsets along the plane's two tangents from where it started, and
  // sits where the projector puts that point.
  Eigen::Vector3d Point(const Eigen::VectorXd& z, int v) const
  {
    const int u = this->Unknown[v];
    if (u < 0)
    {
      return this->Position(v);
    }
    if (this->Slides(v))
    {
      const SlidingPlane& plane = (*this->Planes)[v];
      const Eigen::Vector3d p = this->Position(v) + z[u] * Eigen::Vector3d(plane.Tangents[0].data()) +
        z[u + 1] * Eigen::Vector3d(plane.Tangents[1].data());
      if (!this->Projector || !*this->Projector)
      {
        return p;
      }
      const Vec3 q = (*this->Projector)(v, { p[0], p[1], p[2] });
      return Eigen::Vector3d(q[0], q[1], q[2]);
    }
    return Eigen::Vector3d(z[u], z[u + 1], z[u + 2]);
  }

  // Per free point, the (region hex, corner) pairs where it appears, in hex order: the gradient is gathered
  // per point from per-hex parts, so that hexes can be evaluated in parallel with sums in a fixed order.
  std::vector<int> IncidenceOffsets;
  std::vector<int> Incidences; // 8 * region hex + corner

  void BuildIncidences()
  {
    std::vector<int> count(this->Free.size() + 1, 0);
    for (size_t i = 0; i < this->Hexes.size(); ++i)
    {
      for (int v : this->Mesh->Hexes[this->Hexes[i]])
      {
        if (this->FreeIndex[v] >= 0)
        {
          ++count[this->FreeIndex[v] + 1];
        }
      }
    }
    for (size_t k = 0; k < this->Free.size(); ++k)
    {
      count[k + 1] += count[k];
    }
    this->IncidenceOffsets = count;
    this->Incidences.assign(count.back(), -1);
    for (size_t i = 0; i < this->Hexes.size(); ++i)
    {
      const Hex& hex = this->Mesh->Hexes[this->Hexes[i]];
      for (int c = 0; c < 8; ++c)
      {
        if (this->FreeIndex[hex[c]] >= 0)
        {
          this->Incidences[count[this->FreeIndex[hex[c]]]++] = 8 * static_cast<int>(i) + c;
        }
      }
    }
  }

  double Energy(const Eigen::VectorXd& z, Eigen::VectorXd* gradient, double* minimumDeterminant = nullptr) const
  {
    const int nh = static_cast<int>(this->Hexes.size());
    const int nf = static_cast<int>(this->Free.size());
    // Each free point once (a projection costs more than a look-up).
    std::vector<Eigen::Vector3d> moved(nf);
    ParallelForChunks(nf, ChunkSize, [&](int k) { moved[k] = this->Point(z, this->Free[k]); });
    // Per hex, its energy and the gradient at its 8 corners; chunks of hexes in parallel.
    std::vector<double> energies(nh), worsts(nh);
    std::vector<Eigen::Vector3d> parts(gradient ? 8 * static_cast<size_t>(nh) : 0);
    ParallelForChunks(nh, ChunkSize, [&](int i) {
      const Hex& hex = this->Mesh->Hexes[this->Hexes[i]];
      Eigen::Vector3d p[8];
      for (int v = 0; v < 8; ++v)
      {
        const int u = this->Unknown[hex[v]];
        p[v] = u >= 0 ? moved[this->FreeIndex[hex[v]]] : this->Position(hex[v]);
      }
      Eigen::Vector3d* corner = gradient ? &parts[8 * static_cast<size_t>(i)] : nullptr;
      if (corner)
      {
        for (int v = 0; v < 8; ++v)
        {
          corner[v].setZero();
        }
      }
      double energy = 0.0, worst = std::numeric_limits<double>::infinity();
      for (int s = 0; s < HexJacobianSamples; ++s)
      {
        Eigen::Matrix3d j = SampleEdges(p, s);
        j *= this->InverseScale[i];
        const double d = j.determinant();
        worst = std::min(worst, d);
        const double root = std::sqrt(this->Epsilon * this->Epsilon + d * d);
        const double chi = 0.5 * (d + root);
        const double chiPrime = 0.5 * (1.0 + d / root);
        const double trace = j.squaredNorm();
        const double chiTwoThirds = std::cbrt(chi * chi);
        const double shape = trace / chiTwoThirds;
        const double volume = (d * d + 1.0) / chi;
        energy += shape + volume;
        if (!corner)
        {
          continue;
        }
        Eigen::Matrix3d cofactor;
        cofactor.col(0) = j.col(1).cross(j.col(2));
        cofactor.col(1) = j.col(2).cross(j.col(0));
        cofactor.col(2) = j.col(0).cross(j.col(1));
        const Eigen::Matrix3d dj = (2.0 * j / chiTwoThirds -
          (2.0 / 3.0) * shape / chi * chiPrime * cofactor + (2.0 * d / chi - volume / chi * chiPrime) * cofactor) *
          this->InverseScale[i];
        ScatterSampleGradient(dj, s, corner);
      }
      energies[i] = energy;
      worsts[i] = worst;
    });
    double energy = 0.0, worst = std::numeric_limits<double>::infinity();
    for (int i = 0; i < nh; ++i)
    {
      energy += energies[i];
      worst = std::min(worst, worsts[i]);
    }
    if (gradient)
    {
      gradient->setZero(z.size());
      ParallelForChunks(nf, ChunkSize, [&](int k) {
        Eigen::Vector3d g = Eigen::Vector3d::Zero();
        for (int n = this->IncidenceOffsets[k]; n < this->IncidenceOffsets[k + 1]; ++n)
        {
          g += parts[this->Incidences[n]];
        }
        const int v = this->Free[k], u = this->Unknown[v];
        if (this->Slides(v))
        {
          const SlidingPlane& plane = (*this->Planes)[v];
          (*gradient)[u] = g.dot(Eigen::Vector3d(plane.Tangents[0].data()));
          (*gradient)[u + 1] = g.dot(Eigen::Vector3d(plane.Tangents[1].data()));
        }
        else
        {
          for (int c = 0; c < 3; ++c)
          {
            (*gradient)[u + c] = g[c];
          }
        }
      });
    }
    if (minimumDeterminant)
    {
      *minimumDeterminant = worst;
    }
    return energy;
  }

  // Work split into fixed-size chunks (ParallelForChunks), so that the result does not depend on the cores.
  static constexpr int ChunkSize = 512;
};

// The region: `rings` rings of hexes around the seeds; its free vertices are the non-fixed ones all of whose
// hexes are in it. Minimizes the energy over them, ε shrinking until no sample is folded, then `polishStages`
// more stages; writes the result into the mesh. Returns the number of free vertices.
int MinimizeAround(HexMesh& mesh, const std::vector<char>& seeds, const std::vector<char>& fixed,
  const std::vector<SlidingPlane>* planes, const SurfaceProjector* projector, int rings, int polishStages)
{
  const int np = mesh.NumberOfPoints();
  const CompressedRows hexes = VertexHexes(mesh);
  std::vector<char> inRegion = seeds;
  std::vector<int> frontier;
  for (int h = 0; h < mesh.NumberOfHexes(); ++h)
  {
    if (inRegion[h])
    {
      frontier.push_back(h);
    }
  }
  for (int ring = 0; ring < rings; ++ring)
  {
    std::vector<int> next;
    for (int h : frontier)
    {
      for (int v : mesh.Hexes[h])
      {
        for (const int* g = hexes.RowBegin(v); g != hexes.RowEnd(v); ++g)
        {
          if (!inRegion[*g])
          {
            inRegion[*g] = 1;
            next.push_back(*g);
          }
        }
      }
    }
    frontier.swap(next);
  }
  HexProblem problem;
  problem.Mesh = &mesh;
  problem.Planes = planes;
  problem.Projector = projector;
  problem.Unknown.assign(np, -1);
  problem.FreeIndex.assign(np, -1);
  int unknowns = 0, free = 0;
  for (int h = 0; h < mesh.NumberOfHexes(); ++h)
  {
    if (!inRegion[h])
    {
      continue;
    }
    problem.Hexes.push_back(h);
    problem.InverseScale.push_back(1.0 / std::max(MeanHexEdgeLength(mesh, h), 1e-300));
    for (int v : mesh.Hexes[h])
    {
      if (fixed[v] || problem.Unknown[v] >= 0)
      {
        continue;
      }
      bool inside = true;
      for (const int* g = hexes.RowBegin(v); g != hexes.RowEnd(v); ++g)
      {
        inside = inside && inRegion[*g];
      }
      if (inside)
      {
        problem.Unknown[v] = unknowns;
        unknowns += problem.Slides(v) ? 2 : 3;
        problem.FreeIndex[v] = free++;
        problem.Free.push_back(v);
      }
    }
  }
  if (unknowns == 0)
  {
    return 0;
  }
  problem.BuildIncidences();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(unknowns);
  for (int v = 0; v < np; ++v)
  {
    if (problem.Unknown[v] >= 0 && !problem.Slides(v))
    {
      for (int c = 0; c < 3; ++c)
      {
        z[problem.Unknown[v] + c] = mesh.Points[v][c];
      }
    }
  }
  double minimum = 0.0;
  double energy = problem.Energy(z, nullptr, &minimum);
  // Unfolded already: ε so small that χ(D) = D to rounding, a true barrier (a larger ε lets a sample fold
  // when that relaxes many others).
  problem.Epsilon = minimum > 0.0 ? 1e-10 : std::max(1e-3, 2.0 * std::abs(minimum));
  energy = problem.Energy(z, nullptr, &minimum);
  double best = minimum;
  int lastGain = 0, polished = 0;
  for (int stage = 0; stage < EpsilonStages && stage - lastGain <= StallStages && polished <= polishStages; ++stage)
  {
    polished += minimum > 0.0 ? 1 : 0;
    if (polished > polishStages)
    {
      break;
    }
    MinimizeLBFGS(problem, z, IterationsPerStage, true);
    const double previous = energy;
    energy = problem.Energy(z, nullptr, &minimum);
    if (minimum > best)
    {
      best = minimum;
      lastGain = stage;
    }
    problem.Epsilon = NextEpsilon(problem.Epsilon, minimum, energy, previous);
    energy = problem.Energy(z, nullptr, &minimum);
  }
  std::vector<Vec3> moved = mesh.Points;
  for (int v = 0; v < np; ++v)
  {
    if (problem.Unknown[v] >= 0)
    {
      const Eigen::Vector3d p = problem.Point(z, v);
      moved[v] = { p[0], p[1], p[2] };
    }
  }
  mesh.Points.swap(moved);
  return free;
}

} // namespace

int UntangleHexes(HexMesh& mesh, const std::vector<char>& fixed, int rings)
{
  const int before = CountInvertedHexes(mesh);
  if (before == 0)
  {
    return 0;
  }
  std::vector<char> seeds(mesh.NumberOfHexes(), 0);
  for (int h = 0; h < mesh.NumberOfHexes(); ++h)
  {
    seeds[h] = HexScaledJacobian(mesh, h) <= 0.0 ? 1 : 0;
  }
  const std::vector<Vec3> original = mesh.Points;
  MinimizeAround(mesh, seeds, fixed, nullptr, nullptr, rings, 0);
  const int after = CountInvertedHexes(mesh);
  if (after >= before)
  {
    mesh.Points = original;
    return before;
  }
  return after;
}

int RelaxHexes(HexMesh& mesh, const std::vector<char>& seeds, const std::vector<char>& fixed,
  const std::vector<SlidingPlane>& planes, const SurfaceProjector& projector, int rings, int stages)
{
  return std::find(seeds.begin(), seeds.end(), 1) != seeds.end()
    ? MinimizeAround(mesh, seeds, fixed, &planes, &projector, rings, stages)
    : 0;
}

} // namespace polycubehex
