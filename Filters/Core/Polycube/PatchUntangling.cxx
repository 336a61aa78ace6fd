#include "Polycube/PatchUntangling.h"

#include "Common/Parallel.h"
#include "Numerics/LBFGS.h"
#include "Polycube/PolycubeUntangling.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace polycubehex
{

namespace
{
constexpr int PatchRounds = 2;
constexpr int PatchRings = 5;
constexpr int EpsilonStages = 50;
// A patch's outline is fixed, and many outlines admit no unfolded layout: their stages only wait for ε to shrink.
// ε shrinks at least as if every stage had halved the energy (NextEpsilon's minimumGain; the paper's 0.1 took
// about 7% off ε a stage), and the stages stop 8 after the last one that lowered the number of inverted
// triangles. Measured on the 151 patch problems of one filter run (both passes) each of the bunny, the bust, the
// rocker arm and fertility, laid out alone on one core, a layout counted only where it inverts fewer triangles than
// the patch started with: with the paper's 0.1 and 20 stalled stages, 1699 inverted triangles → 946 in 1.26 s;
// with 0.5 and 8, → 901 in 0.40 s (fertility 657 against 643, the other three models fewer).
constexpr double PatchMinimumGain = 0.5;
constexpr int StallStages = 8;
// L-BFGS steps per ε stage. Measured on the six real models: 30 gives the same validity as 100 in a third of
// the time (more steps per stage unfold no more patches: the stages do the work); 10 left fertility invalid.
constexpr int PatchIterations = 30;

// The per-triangle part of PatchProblem::Energy over triangles [begin, end) of the arrays (structure of arrays,
// so that the compiler vectorizes it): each triangle's energy term and determinant, and with `gradient` its
// six corner derivatives. The arithmetic is written out in the order Eigen's 2 × 2 expressions evaluate it,
// and it is compiled without contracting a·b + c into fused multiply-adds (CMakeLists.txt), so that every
// instruction set gives the same bits as the scalar code. Clones for AVX-512 and AVX2 are picked at load time.
struct TriangleArrays
{
  std::vector<int> Slots[6]; // corner k's u and v slots: 2k, 2k + 1
  std::vector<double> Sign, I00, I01, I10, I11, Area;
  std::vector<double> Term, Determinant;
  // Per unknown, the (corner k, triangle t) derivatives that make its gradient, as indices k · n + t into
  // Derivatives, ordered by t then k: summed in that order they give the bits of a scatter over the triangles,
  // without writing the fixed values' gradients or reading back what was just stored.
  std::vector<int> GatherOffsets, GatherIndices;
  std::vector<double> Derivatives; // corner k's derivatives at [k · n, (k + 1) · n), n triangles
  double* Derivative(int k) { return this->Derivatives.data() + k * this->Term.size(); }
};

// Restrict-qualified parameters (not locals) let GCC vectorize the loop, gathers included; inlined into each
// clone of EvaluateTriangles so that it is compiled for that clone's instruction set.
template <bool Gradient>
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline void EvaluateTriangleRange(const double* __restrict e, const int* __restrict s0, const int* __restrict s1,
  const int* __restrict s2, const int* __restrict s3, const int* __restrict s4, const int* __restrict s5,
  const double* __restrict sign, const double* __restrict i00, const double* __restrict i01,
  const double* __restrict i10, const double* __restrict i11, const double* __restrict area,
  double* __restrict term, double* __restrict det, double* __restrict g0, double* __restrict g1,
  double* __restrict g2, double* __restrict g3, double* __restrict g4, double* __restrict g5, double epsilon,
  int begin, int end)
{
  const double epsilon2 = epsilon * epsilon;
  for (int t = begin; t < end; ++t)
  {
    const double p0x = e[s0[t]], p0y = sign[t] * e[s1[t]];
    const double p1x = e[s2[t]], p1y = sign[t] * e[s3[t]];
    const double p2x = e[s4[t]], p2y = sign[t] * e[s5[t]];
    const double e00 = p1x - p0x, e10 = p1y - p0y, e01 = p2x - p0x, e11 = p2y - p0y;
    const double j00 = e00 * i00[t] + e01 * i10[t], j01 = e00 * i01[t] + e01 * i11[t];
    const double j10 = e10 * i00[t] + e11 * i10[t], j11 = e10 * i01[t] + e11 * i11[t];
    const double d = j00 * j11 - j10 * j01;
    const double root = std::sqrt(epsilon2 + d * d);
    const double chi = 0.5 * (d + root);
    const double numerator = ((j00 * j00 + j01 * j01) + (j10 * j10 + j11 * j11)) + d * d + 1.0;
    term[t] = area[t] * numerator / chi;
    det[t] = d;
    if (Gradient)
    {
      const double chiPrime = 0.5 * (1.0 + d / root);
      // The cofactor matrix of J is (j11, −j10; −j01, j00).
      const double twoD = 2.0 * d, q = numerator * chiPrime / (chi * chi);
      const double dj00 = area[t] * ((2.0 * j00 + twoD * j11) / chi - q * j11);
      const double dj01 = area[t] * ((2.0 * j01 + twoD * -j10) / chi - q * -j10);
      const double dj10 = area[t] * ((2.0 * j10 + twoD * -j01) / chi - q * -j01);
      const double dj11 = area[t] * ((2.0 * j11 + twoD * j00) / chi - q * j00);
      const double de00 = dj00 * i00[t] + dj01 * i01[t], de01 = dj00 * i10[t] + dj01 * i11[t];
      const double de10 = dj10 * i00[t] + dj11 * i01[t], de11 = dj10 * i10[t] + dj11 * i11[t];
      g0[t] = -de00 - de01;
      g1[t] = sign[t] * (-de10 - de11);
      g2[t] = de00;
      g3[t] = sign[t] * de10;
      g4[t] = de01;
      g5[t] = sign[t] * de11;
    }
  }
}

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void EvaluateTriangles(TriangleArrays& a, const double* e, double epsilon, bool gradient, int begin, int end)
{
  if (gradient)
  {
    EvaluateTriangleRange<true>(e, a.Slots[0].data(), a.Slots[1].data(), a.Slots[2].data(), a.Slots[3].data(),
      a.Slots[4].data(), a.Slots[5].data(), a.Sign.data(), a.I00.data(), a.I01.data(), a.I10.data(), a.I11.data(),
      a.Area.data(), a.Term.data(), a.Determinant.data(), a.Derivative(0), a.Derivative(1), a.Derivative(2),
      a.Derivative(3), a.Derivative(4), a.Derivative(5), epsilon, begin, end);
  }
  else
  {
    EvaluateTriangleRange<false>(e, a.Slots[0].data(), a.Slots[1].data(), a.Slots[2].data(), a.Slots[3].data(),
      a.Slots[4].data(), a.Slots[5].data(), a.Sign.data(), a.I00.data(), a.I01.data(), a.I10.data(), a.I11.data(),
      a.Area.data(), a.Term.data(), a.Determinant.data(), a.Derivative(0), a.Derivative(1), a.Derivative(2),
      a.Derivative(3), a.Derivative(4), a.Derivative(5), epsilon, begin, end);
  }
}

// Garanzha et al. 2021, "Foldover-free maps in 50 lines of code": per triangle, with J the Jacobian of the map
// from the input triangle (flattened isometrically) to its place in the chart's plane, D = det J and
// χ(D) = (D + sqrt(ε² + D²)) / 2, the energy A (tr JᵀJ + (D² + 1)) / χ(D); minimized while ε shrinks, it
// drives every D positive without fixing the patch's outline. Returns the energy and its gradient with
// respect to the free coordinates.
struct PatchProblem
{
  struct Triangle
  {
    // Per corner, where its in-plane coordinates (u, v) = (x_d1, s x_d2) are read in the extended vector (the
    // unknowns, then the fixed values), so that free and fixed corners read alike.
    int Slot[3][2];
    double Sign; // s, the sign of the triangle's label
    Eigen::Matrix2d Inverse; // of its reference edge matrix
    double Area; // reference area
  };
  std::vector<Triangle> Triangles;
  std::vector<double> FixedValues;
  double Epsilon = 1.0;
  mutable Eigen::VectorXd Extended; // scratch: one problem is evaluated by one thread at a time

  /// The slot of a fixed value.
  int Fix(int unknowns, double value)
  {
    this->FixedValues.push_back(value);
    return unknowns + static_cast<int>(this->FixedValues.size()) - 1;
  }

  /// The unknowns z followed by the fixed values.
  const double* Extend(const Eigen::VectorXd& z) const
  {
    const Eigen::Index n = z.size();
    const Eigen::Index fixed = static_cast<Eigen::Index>(this->FixedValues.size());
    if (this->Extended.size() != n + fixed)
    {
      // The fixed values once: nothing but this function writes the vector, and z only its head.
      this->Extended.resize(n + fixed);
      this->Extended.tail(fixed) = Eigen::Map<const Eigen::VectorXd>(this->FixedValues.data(), fixed);
    }
    this->Extended.head(n) = z;
    return this->Extended.data();
  }

  static Eigen::Vector2d Corner(const double* extended, const Triangle& tri, int k)
  {
    return Eigen::Vector2d(extended[tri.Slot[k][0]], tri.Sign * extended[tri.Slot[k][1]]);
  }

  /// The energy, or, as soon as the partial sum of the triangles' (positive) terms exceeds `bound`, that sum.
  double EnergyAbove(const Eigen::VectorXd& z, double bound) const
  {
    return this->Energy(z, nullptr, nullptr, nullptr, bound);
  }

  mutable TriangleArrays Arrays; // the triangles as arrays (Prepare), and per-triangle scratch

  /// Copies the triangles into the arrays that Energy reads: once, after they are final.
  void Prepare(int unknowns)
  {
    const size_t n = this->Triangles.size();
    TriangleArrays& a = this->Arrays;
    for (int k = 0; k < 6; ++k)
    {
      a.Slots[k].resize(n);
    }
    a.Derivatives.resize(6 * n);
    for (std::vector<double>* v : { &a.Sign, &a.I00, &a.I01, &a.I10, &a.I11, &a.Area, &a.Term, &a.Determinant })
    {
      v->resize(n);
    }
    for (size_t t = 0; t < n; ++t)
    {
      const Triangle& tri = this->Triangles[t];
      for (int k = 0; k < 3; ++k)
      {
        a.Slots[2 * k][t] = tri.Slot[k][0];
        a.Slots[2 * k + 1][t] = tri.Slot[k][1];
      }
      a.Sign[t] = tri.Sign;
      a.I00[t] = tri.Inverse(0, 0);
      a.I01[t] = tri.Inverse(0, 1);
      a.I10[t] = tri.Inverse(1, 0);
      a.I11[t] = tri.Inverse(1, 1);
      a.Area[t] = tri.Area;
    }
    a.GatherOffsets.assign(unknowns + 1, 0);
    for (size_t t = 0; t < n; ++t)
    {
      for (int k = 0; k < 6; ++k)
      {
        if (a.Slots[k][t] < unknowns)
        {
          ++a.GatherOffsets[a.Slots[k][t] + 1];
        }
      }
    }
    for (int i = 0; i < unknowns; ++i)
    {
      a.GatherOffsets[i + 1] += a.GatherOffsets[i];
    }
    a.GatherIndices.resize(a.GatherOffsets[unknowns]);
    std::vector<int> fill(a.GatherOffsets.begin(), a.GatherOffsets.end() - 1);
    for (size_t t = 0; t < n; ++t)
    {
      for (int k = 0; k < 6; ++k)
      {
        const int slot = a.Slots[k][t];
        if (slot < unknowns)
        {
          a.GatherIndices[fill[slot]++] = static_cast<int>(k * n + t);
        }
      }
    }
  }

  /// Precondition: Prepare(z.size()) was called after the last change to Triangles.
  double Energy(const Eigen::VectorXd& z, Eigen::VectorXd* gradient, double* minimumDeterminant = nullptr,
    int* inverted = nullptr, double bound = std::numeric_limits<double>::infinity()) const
  {
    const double* e = this->Extend(z);
    int count = 0;
    double energy = 0.0;
    double worst = std::numeric_limits<double>::infinity();
    const TriangleArrays& a = this->Arrays;
    const int triangles = static_cast<int>(this->Triangles.size());
    // In blocks: the terms of a block at once, then summed (and scattered) in triangle order, so that the bound
    // can stop the sum early.
    constexpr int Block = 256;
    for (int begin = 0; begin < triangles; begin += Block)
    {
      const int end = std::min(triangles, begin + Block);
      EvaluateTriangles(this->Arrays, e, this->Epsilon, gradient != nullptr, begin, end);
      for (int t = begin; t < end; ++t)
      {
        const double d = a.Determinant[t];
        worst = std::min(worst, d);
        count += d <= 0.0 ? 1 : 0;
        energy += a.Term[t];
        if (!gradient && energy > bound)
        {
          return energy;
        }
      }
    }
    if (gradient)
    {
      const Eigen::Index n = z.size();
      gradient->resize(n);
      for (Eigen::Index i = 0; i < n; ++i)
      {
        double sum = 0.0;
        for (int j = a.GatherOffsets[i]; j < a.GatherOffsets[i + 1]; ++j)
        {
          sum += a.Derivatives[a.GatherIndices[j]];
        }
        (*gradient)[i] = sum;
      }
    }
    if (minimumDeterminant)
    {
      *minimumDeterminant = worst;
    }
    if (inverted)
    {
      *inverted = count;
    }
    return energy;
  }
};

// The foldover-free layout of one patch (see UntanglePatches): the unknowns' values after the ε stages.
std::vector<double> LayOutPatch(const TriangleMesh& mesh, const std::vector<int>& labels, const std::vector<int>& patch,
  const std::vector<std::array<int, 3>>& unknown, const std::vector<std::pair<int, int>>& unknowns,
  const std::vector<Vec3>& x)
{
  PatchProblem problem;
  for (int t : patch)
  {
    const Triangle& tri = mesh.Triangles[t];
    const Eigen::Vector3d a(mesh.Points[tri[0]][0], mesh.Points[tri[0]][1], mesh.Points[tri[0]][2]);
    const Eigen::Vector3d e1 =
      Eigen::Vector3d(mesh.Points[tri[1]][0], mesh.Points[tri[1]][1], mesh.Points[tri[1]][2]) - a;
    const Eigen::Vector3d e2 =
      Eigen::Vector3d(mesh.Points[tri[2]][0], mesh.Points[tri[2]][1], mesh.Points[tri[2]][2]) - a;
    const double l1 = e1.norm(), twiceArea = e1.cross(e2).norm();
    if (!(l1 > 0.0) || !(twiceArea > 0.0))
    {
      continue;
    }
    Eigen::Matrix2d reference;
    reference << l1, e1.dot(e2) / l1, 0.0, twiceArea / l1;
    const int d = labels[t] / 2, d1 = (d + 1) % 3, d2 = (d + 2) % 3;
    const double sign = labels[t] % 2 == 0 ? 1.0 : -1.0;
    PatchProblem::Triangle patchTriangle;
    patchTriangle.Sign = sign;
    patchTriangle.Inverse = reference.inverse();
    patchTriangle.Area = 0.5 * twiceArea;
    const int n = static_cast<int>(unknowns.size());
    for (int k = 0; k < 3; ++k)
    {
      const int v = tri[k];
      patchTriangle.Slot[k][0] = unknown[v][d1] >= 0 ? unknown[v][d1] : problem.Fix(n, x[v][d1]);
      patchTriangle.Slot[k][1] = unknown[v][d2] >= 0 ? unknown[v][d2] : problem.Fix(n, x[v][d2]);
    }
    problem.Triangles.push_back(patchTriangle);
  }
  double meanArea = 0.0;
  for (const PatchProblem::Triangle& tri : problem.Triangles)
  {
    meanArea += tri.Area / problem.Triangles.size();
  }
  for (PatchProblem::Triangle& tri : problem.Triangles)
  {
    tri.Area /= meanArea; // relative, so that ε and the energies do not depend on the model's size
  }
  Eigen::VectorXd z(unknowns.size());
  for (size_t i = 0; i < unknowns.size(); ++i)
  {
    z[i] = x[unknowns[i].first][unknowns[i].second];
  }
  // The scale of J (the polycube against the input: they differ by the lattice's cell size, for instance).
  double scale = 0.0;
  const double* start = problem.Extend(z);
  for (const PatchProblem::Triangle& tri : problem.Triangles)
  {
    Eigen::Vector2d p[3];
    for (int k = 0; k < 3; ++k)
    {
      p[k] = PatchProblem::Corner(start, tri, k);
    }
    Eigen::Matrix2d edges;
    edges.col(0) = p[1] - p[0];
    edges.col(1) = p[2] - p[0];
    scale += std::abs((edges * tri.Inverse).determinant()) / problem.Triangles.size();
  }
  scale = std::sqrt(std::max(scale, 1e-300));
  for (PatchProblem::Triangle& tri : problem.Triangles)
  {
    tri.Inverse /= scale;
  }
  problem.Prepare(static_cast<int>(z.size()));
  double minimum = 0.0;
  double energy = problem.Energy(z, nullptr, &minimum);
  problem.Epsilon = std::max(1e-3, 2.0 * std::abs(minimum));
  // Stages go on while they lower the number of inverted triangles now and then; a patch whose outline
  // admits no unfolded layout would otherwise spend all of them.
  int fewestInverted = std::numeric_limits<int>::max(), lastGain = 0;
  for (int stage = 0; stage < EpsilonStages && minimum <= 0.0 && stage - lastGain <= StallStages; ++stage)
  {
    MinimizeLBFGS(problem, z, PatchIterations);
    const double before = energy;
    int inverted = 0;
    energy = problem.Energy(z, nullptr, &minimum, &inverted);
    if (inverted < fewestInverted)
    {
      fewestInverted = inverted;
      lastGain = stage;
    }
    problem.Epsilon = NextEpsilon(problem.Epsilon, minimum, energy, before, PatchMinimumGain);
    energy = problem.Energy(z, nullptr, &minimum);
  }
  return std::vector<double>(z.data(), z.data() + z.size());
}

// The triangles within `rings` vertex rings of a flipped one (depth ≥ 0: their ring), in any chart, split into the
// classes of triangles connected through shared vertices: patches that share no vertex, laid out independently.
std::vector<std::vector<int>> FindPatches(const TriangleMesh& mesh, const MeshTopology& topology,
  const std::vector<char>& flipped, int rings, std::vector<int>& depth)
{
  const int nt = mesh.NumberOfTriangles();
  const CompressedRows& vertexTriangles = topology.GetVertexTriangles();
  depth.assign(nt, -1);
  std::vector<int> frontier;
  for (int t = 0; t < nt; ++t)
  {
    if (flipped[t])
    {
      depth[t] = 0;
      frontier.push_back(t);
    }
  }
  for (int ring = 1; ring <= rings; ++ring)
  {
    std::vector<int> next;
    for (int t : frontier)
    {
      for (int v : mesh.Triangles[t])
      {
        for (const int* u = vertexTriangles.RowBegin(v); u != vertexTriangles.RowEnd(v); ++u)
        {
          if (depth[*u] < 0)
          {
            depth[*u] = ring;
            next.push_back(*u);
          }
        }
      }
    }
    frontier.swap(next);
  }
  std::vector<std::vector<int>> patches;
  std::vector<char> assigned(nt, 0);
  for (int seed = 0; seed < nt; ++seed)
  {
    if (depth[seed] < 0 || assigned[seed])
    {
      continue;
    }
    std::vector<int> patch{ seed };
    assigned[seed] = 1;
    for (size_t i = 0; i < patch.size(); ++i)
    {
      for (int v : mesh.Triangles[patch[i]])
      {
        for (const int* u = vertexTriangles.RowBegin(v); u != vertexTriangles.RowEnd(v); ++u)
        {
          if (depth[*u] >= 0 && !assigned[*u])
          {
            assigned[*u] = 1;
            patch.push_back(*u);
          }
        }
      }
    }
    std::sort(patch.begin(), patch.end());
    patches.push_back(std::move(patch));
  }
  return patches;
}

// A patch's unknowns: the free axes (those no chart fixes) of the vertices all of whose triangles are in a patch
// (depth ≥ 0), as (vertex, axis); `unknown` gets each of its vertices' slots (−1: fixed).
std::vector<std::pair<int, int>> PatchUnknowns(const TriangleMesh& mesh, const MeshTopology& topology,
  const std::vector<int>& patch, const std::vector<int>& depth, const std::vector<int>& fixedAxes,
  std::vector<std::array<int, 3>>& unknown)
{
  const CompressedRows& vertexTriangles = topology.GetVertexTriangles();
  std::vector<std::pair<int, int>> unknowns;
  for (int t : patch)
  {
    for (int v : mesh.Triangles[t])
    {
      unknown[v] = { -2, -2, -2 };
    }
  }
  for (int t : patch)
  {
    for (int v : mesh.Triangles[t])
    {
      if (unknown[v][0] != -2)
      {
        continue;
      }
      bool inside = true;
      for (const int* u = vertexTriangles.RowBegin(v); u != vertexTriangles.RowEnd(v); ++u)
      {
        inside = inside && depth[*u] >= 0;
      }
      for (int axis = 0; axis < 3; ++axis)
      {
        unknown[v][axis] = -1;
        if (inside && !(fixedAxes[v] & (1 << axis)))
        {
          unknown[v][axis] = static_cast<int>(unknowns.size());
          unknowns.emplace_back(v, axis);
        }
      }
    }
  }
  return unknowns;
}

// What a patch's layout depends on: its triangles, their labels and their vertices' coordinates.
std::vector<double> PatchSignature(
  const TriangleMesh& mesh, const std::vector<int>& labels, const std::vector<int>& patch, const std::vector<Vec3>& x)
{
  std::vector<double> signature(patch.begin(), patch.end());
  for (int t : patch)
  {
    signature.push_back(labels[t]);
    for (int v : mesh.Triangles[t])
    {
      signature.insert(signature.end(), x[v].begin(), x[v].end());
    }
  }
  return signature;
}

// Puts a patch's unknowns at `z`, kept when the patch flips less (only its triangles touch the vertices that
// move). @return how many flips fewer.
template <class Flipped>
int ApplyLayout(const std::vector<int>& patch, const std::vector<std::pair<int, int>>& unknowns,
  const std::vector<double>& z, const Flipped& flipped, std::vector<Vec3>& x)
{
  auto patchFlips = [&]() {
    int n = 0;
    for (int t : patch)
    {
      n += flipped(t) ? 1 : 0;
    }
    return n;
  };
  const int before = patchFlips();
  std::vector<double> previous(unknowns.size());
  for (size_t i = 0; i < unknowns.size(); ++i)
  {
    previous[i] = x[unknowns[i].first][unknowns[i].second];
    x[unknowns[i].first][unknowns[i].second] = z[i];
  }
  const int after = patchFlips();
  if (after < before)
  {
    return before - after;
  }
  for (size_t i = 0; i < unknowns.size(); ++i)
  {
    x[unknowns[i].first][unknowns[i].second] = previous[i];
  }
  return 0;
}
} // namespace

int UntanglePatches(const TriangleMesh& mesh, const MeshTopology& topology, const std::vector<int>& labels,
  double flipThreshold, std::vector<Vec3>& x, PatchLayoutCache* cache, int reach)
{
  const int patchRings = PatchRings * std::max(1, reach);
  const int nt = mesh.NumberOfTriangles();
  auto flipped = [&](int t) { return SignedPolycubeArea(mesh, labels, x, t) <= flipThreshold; };
  const std::vector<int> fixedAxes = PolycubeFixedAxes(mesh, labels);
  int remaining = CountFlippedPolycubeTriangles(mesh, labels, x, flipThreshold);
  PatchLayoutCache local;
  if (!cache)
  {
    cache = &local;
  }
  // Per vertex, its unknowns in the patch that holds it: patches share no vertex, so one array serves all.
  std::vector<std::array<int, 3>> unknown(mesh.NumberOfPoints());
  for (int round = 0; round < PatchRounds && remaining > 0; ++round)
  {
    std::vector<char> isFlipped(nt);
    for (int t = 0; t < nt; ++t)
    {
      isFlipped[t] = flipped(t) ? 1 : 0;
    }
    std::vector<int> depth;
    const std::vector<std::vector<int>> patches = FindPatches(mesh, topology, isFlipped, patchRings, depth);
    const int count = static_cast<int>(patches.size());
    std::vector<std::vector<std::pair<int, int>>> unknowns(count); // (vertex, axis)
    std::vector<std::vector<double>> signatures(count);
    std::vector<const std::vector<double>*> layouts(count, nullptr);
    std::vector<int> toSolve;
    for (int p = 0; p < count; ++p)
    {
      unknowns[p] = PatchUnknowns(mesh, topology, patches[p], depth, fixedAxes, unknown);
      if (unknowns[p].empty())
      {
        continue;
      }
      signatures[p] = PatchSignature(mesh, labels, patches[p], x);
      const auto known = cache->Layouts.find(signatures[p]);
      if (known != cache->Layouts.end())
      {
        layouts[p] = &known->second;
      }
      else
      {
        toSolve.push_back(p);
      }
    }
    // The patches share no vertex: their layouts are independent, and each reads only its own part of x. The
    // largest first, so that no thread is left alone with a large one at the end.
    std::stable_sort(toSolve.begin(), toSolve.end(),
      [&](int a, int b) { return patches[a].size() > patches[b].size(); });
    std::vector<std::vector<double>> solved(toSolve.size());
    ParallelFor(static_cast<int>(toSolve.size()), [&](int i) {
      const int p = toSolve[i];
      solved[i] = LayOutPatch(mesh, labels, patches[p], unknown, unknowns[p], x);
    });
    for (size_t i = 0; i < toSolve.size(); ++i)
    {
      const int p = toSolve[i];
      layouts[p] = &cache->Layouts.emplace(std::move(signatures[p]), std::move(solved[i])).first->second;
    }
    bool improved = false;
    for (int p = 0; p < count; ++p)
    {
      if (layouts[p])
      {
        const int fewer = ApplyLayout(patches[p], unknowns[p], *layouts[p], flipped, x);
        remaining -= fewer;
        improved = improved || fewer > 0;
      }
    }
    if (!improved)
    {
      break;
    }
  }
  return remaining;
}

} // namespace polycubehex
