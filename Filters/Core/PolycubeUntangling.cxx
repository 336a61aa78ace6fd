#include "PolycubeUntangling.h"

#include "LBFGS.h"
#include "Parallel.h"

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
// Below this many active vertices a sweep of the single-vertex untangling (about 2 µs a move) costs less than
// starting a thread.
constexpr size_t MinimumParallelSweep = 256;

// The triples i < j < k of n constraints in the enumeration's order, for every n up to MaxTabulatedConstraints.
constexpr int MaxTabulatedConstraints = 32;
// Up to this many constraints (a vertex of valence 12 and its box), the feasibility of every vertex of the
// arrangement is computed at once, without the scan's unpredictable branches.
constexpr int MaxCheckedAtOnce = 16;
struct TripleTable
{
  std::vector<int> I, J, K;
};
const TripleTable& Triples(int n)
{
  static const std::vector<TripleTable> tables = [] {
    std::vector<TripleTable> all(MaxTabulatedConstraints + 1);
    for (int size = 3; size <= MaxTabulatedConstraints; ++size)
    {
      for (int i = 0; i < size; ++i)
      {
        for (int j = i + 1; j < size; ++j)
        {
          for (int k = j + 1; k < size; ++k)
          {
            all[size].I.push_back(i);
            all[size].J.push_back(j);
            all[size].K.push_back(k);
          }
        }
      }
    }
    return all;
  }();
  return tables[n];
}

// Per triple q of constraints (rows a, b, c of the 3 × 3 system in the unknowns (x, y, r)), its determinant and the
// solution z, written out as Eigen 3.4 evaluates Matrix3d::determinant() and inverse() * b (the cofactor formulas
// and the order of every sum), so that it gives their bits; structure of arrays, vectorized, with clones for AVX-512
// and AVX2 (compiled without fused multiply-adds, CMakeLists.txt).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void TripleVertices(const double* __restrict c0s, const double* __restrict c1s, const double* __restrict heights,
  const double* __restrict bounds, const int* __restrict is, const int* __restrict js, const int* __restrict ks,
  int count, double* __restrict determinants, double* __restrict xs, double* __restrict ys, double* __restrict rs)
{
  for (int q = 0; q < count; ++q)
  {
    const int i = is[q], j = js[q], k = ks[q];
    const double a0 = c0s[i], a1 = c1s[i], ah = heights[i], ab = bounds[i];
    const double b0 = c0s[j], b1 = c1s[j], bh = heights[j], bb = bounds[j];
    const double c0 = c0s[k], c1 = c1s[k], ch = heights[k], cb = bounds[k];
    determinants[q] = (a0 * (b1 * ch - bh * c1) - a1 * (b0 * ch - bh * c0)) + ah * (b0 * c1 - b1 * c0);
    const double cofactor00 = b1 * ch - bh * c1, cofactor10 = c1 * ah - ch * a1, cofactor20 = a1 * bh - ah * b1;
    const double inverseDeterminant = 1.0 / ((cofactor00 * a0 + cofactor10 * b0) + cofactor20 * c0);
    const double i00 = cofactor00 * inverseDeterminant, i01 = cofactor10 * inverseDeterminant,
                 i02 = cofactor20 * inverseDeterminant;
    const double i10 = (bh * c0 - b0 * ch) * inverseDeterminant, i11 = (ch * a0 - c0 * ah) * inverseDeterminant,
                 i12 = (ah * b0 - a0 * bh) * inverseDeterminant;
    const double i20 = (b0 * c1 - b1 * c0) * inverseDeterminant, i21 = (c0 * a1 - c1 * a0) * inverseDeterminant,
                 i22 = (a0 * b1 - a1 * b0) * inverseDeterminant;
    xs[q] = (i00 * ab + i01 * bb) + i02 * cb;
    ys[q] = (i10 * ab + i11 * bb) + i12 * cb;
    rs[q] = i20 * ab + (i21 * bb + i22 * cb);
  }
}

// Per vertex q of the arrangement (TripleVertices), its r where it is a candidate of the scan in ChebyshevCentre
// (its system not singular, and no constraint violated by more than `tolerance`: StarConstraint::Value's sum in
// its order), else −infinity; for all vertices at once. `candidateRs` is also the scratch of the violations.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void CandidateVertices(const double* __restrict c0s, const double* __restrict c1s, const double* __restrict heights,
  const double* __restrict bounds, int n, const double* __restrict determinants, const double* __restrict xs,
  const double* __restrict ys, const double* __restrict rs, int count, double tolerance,
  double* __restrict candidateRs)
{
  for (int q = 0; q < count; ++q)
  {
    candidateRs[q] = std::abs(determinants[q]) > 1e-12 ? 0.0 : 1.0;
  }
  for (int c = 0; c < n; ++c)
  {
    const double h = heights[c], a0 = c0s[c], a1 = c1s[c], b = bounds[c];
    for (int q = 0; q < count; ++q)
    {
      const double value = ((h * rs[q] + a0 * xs[q]) + a1 * ys[q]) - b;
      candidateRs[q] = value < -tolerance ? 1.0 : candidateRs[q];
    }
  }
  for (int q = 0; q < count; ++q)
  {
    candidateRs[q] = candidateRs[q] == 0.0 ? rs[q] : -std::numeric_limits<double>::infinity();
  }
}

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

} // namespace

double detail::ChebyshevCentre(const std::vector<StarConstraint>& constraints, int m, double tolerance, double* best,
  std::vector<double>& scratch, bool vectorized)
{
  const int n = static_cast<int>(constraints.size());
  if (vectorized && m == 2 && n <= MaxTabulatedConstraints)
  {
    // The same vertices in the same order, all solved at once (TripleVertices). Up to MaxCheckedAtOnce
    // constraints they are all checked at once too (CandidateVertices); beyond, that would cost more than the scan
    // below, where about 60% of them still reach the feasibility test, so the constraint that failed last is tried
    // first.
    const TripleTable& triples = Triples(n);
    const int count = static_cast<int>(triples.I.size());
    scratch.resize(4 * static_cast<size_t>(n) + 5 * static_cast<size_t>(count));
    double* c0s = scratch.data();
    double* c1s = c0s + n;
    double* heights = c1s + n;
    double* bounds = heights + n;
    double* determinants = bounds + n;
    double* xs = determinants + count;
    double* ys = xs + count;
    double* rs = ys + count;
    double* candidateRs = rs + count;
    for (int i = 0; i < n; ++i)
    {
      c0s[i] = constraints[i].Coefficients[0];
      c1s[i] = constraints[i].Coefficients[1];
      heights[i] = constraints[i].Height;
      bounds[i] = constraints[i].Bound;
    }
    TripleVertices(c0s, c1s, heights, bounds, triples.I.data(), triples.J.data(), triples.K.data(), count,
      determinants, xs, ys, rs);
    double bestR = -std::numeric_limits<double>::infinity();
    if (n <= MaxCheckedAtOnce)
    {
      // Every vertex checked against every constraint at once costs less than the branches of the scan below; the
      // first vertex of the largest feasible r is the same.
      CandidateVertices(c0s, c1s, heights, bounds, n, determinants, xs, ys, rs, count, tolerance, candidateRs);
      for (int q = 0; q < count; ++q)
      {
        if (candidateRs[q] > bestR)
        {
          bestR = candidateRs[q];
          best[0] = xs[q];
          best[1] = ys[q];
        }
      }
      return bestR;
    }
    int lastViolated = 0;
    for (int q = 0; q < count; ++q)
    {
      const double r = rs[q];
      if (!(std::abs(determinants[q]) > 1e-12) || !(r > bestR))
      {
        continue;
      }
      const double z[2] = { xs[q], ys[q] };
      auto violated = [&](int c) { return constraints[c].Value(z, r, m) < -tolerance; };
      bool feasible = !violated(lastViolated);
      for (int c = 0; c < n && feasible; ++c)
      {
        if (violated(c))
        {
          lastViolated = c;
          feasible = false;
        }
      }
      if (feasible)
      {
        bestR = r;
        best[0] = z[0];
        best[1] = z[1];
      }
    }
    return bestR;
  }
  double bestR = -std::numeric_limits<double>::infinity();
  auto consider = [&](const double* z) {
    const double r = z[m];
    if (!(r > bestR))
    {
      return;
    }
    for (const StarConstraint& c : constraints)
    {
      if (c.Value(z, r, m) < -tolerance)
      {
        return;
      }
    }
    bestR = r;
    for (int j = 0; j < m; ++j)
    {
      best[j] = z[j];
    }
  };
  // Fixed-size Cramer solves: this is the untangler's inner loop.
  for (int i = 0; i < n; ++i)
  {
    const StarConstraint& a = constraints[i];
    for (int j = i + 1; j < n; ++j)
    {
      const StarConstraint& b = constraints[j];
      if (m == 1)
      {
        const double det = a.Coefficients[0] * b.Height - a.Height * b.Coefficients[0];
        if (std::abs(det) > 1e-12)
        {
          const double z[2] = { (a.Bound * b.Height - a.Height * b.Bound) / det,
            (a.Coefficients[0] * b.Bound - a.Bound * b.Coefficients[0]) / det };
          consider(z);
        }
        continue;
      }
      for (int k = j + 1; k < n; ++k)
      {
        const StarConstraint& c = constraints[k];
        const Eigen::Matrix3d matrix{ { a.Coefficients[0], a.Coefficients[1], a.Height },
          { b.Coefficients[0], b.Coefficients[1], b.Height }, { c.Coefficients[0], c.Coefficients[1], c.Height } };
        const double det = matrix.determinant();
        if (std::abs(det) > 1e-12)
        {
          const Eigen::Vector3d z = matrix.inverse() * Eigen::Vector3d(a.Bound, b.Bound, c.Bound);
          consider(z.data());
        }
      }
    }
  }
  return bestR;
}

double SignedPolycubeArea(const TriangleMesh& mesh, const std::vector<int>& labels, const std::vector<Vec3>& x, int t)
{
  // The label's component of (b − a) × (c − a), as Eigen's cross product computes it; its dot product with the
  // label's direction, ±1 on that axis and 0 on the others, adds only zeros to it (the coordinates are finite).
  const Triangle& tri = mesh.Triangles[t];
  const int d = labels[t] / 2, d1 = (d + 1) % 3, d2 = (d + 2) % 3;
  const Vec3 &a = x[tri[0]], &b = x[tri[1]], &c = x[tri[2]];
  const double component = (b[d1] - a[d1]) * (c[d2] - a[d2]) - (b[d2] - a[d2]) * (c[d1] - a[d1]);
  return labels[t] % 2 == 0 ? component : -component;
}

namespace
{
// Per vertex, bit d set when a ±d chart fixes its d-coordinate.
std::vector<int> FixedAxes(const TriangleMesh& mesh, const std::vector<int>& labels)
{
  std::vector<int> fixed(mesh.NumberOfPoints(), 0);
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    for (int v : mesh.Triangles[t])
    {
      fixed[v] |= 1 << (labels[t] / 2);
    }
  }
  return fixed;
}

int CountFlipped(const TriangleMesh& mesh, const std::vector<int>& labels, const std::vector<Vec3>& x, double threshold)
{
  int n = 0;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    n += SignedPolycubeArea(mesh, labels, x, t) <= threshold ? 1 : 0;
  }
  return n;
}
} // namespace

int UntanglePolycube(const TriangleMesh& mesh, const MeshTopology& topology, const std::vector<int>& labels,
  double flipThreshold, int maxSweeps, std::vector<Vec3>& x, const std::vector<char>* movable)
{
  const int nt = mesh.NumberOfTriangles();
  const CompressedRows& vertexTriangles = topology.GetVertexTriangles();
  const CompressedRows& neighbours = topology.GetVertexNeighbors();
  const std::vector<int> fixedAxes = FixedAxes(mesh, labels);
  const double tolerance = 1e-12 * std::max(BoundingBoxDiagonal(x), 1e-300);
  auto flipped = [&](int t) { return SignedPolycubeArea(mesh, labels, x, t) <= flipThreshold; };
  // Per triangle, flipped(t) for the current x: a move of v changes only v's star, which is updated with it.
  std::vector<char> isFlipped(nt);
  for (int t = 0; t < nt; ++t)
  {
    isFlipped[t] = flipped(t) ? 1 : 0;
  }

  // The flipped triangles, counted, and the vertices of their stars and their neighbours, to move next (each once,
  // in increasing order).
  std::vector<int> active;
  std::vector<char> listed(mesh.NumberOfPoints(), 0);
  auto scan = [&]() {
    active.clear();
    int count = 0;
    auto list = [&](int v) {
      if (!listed[v])
      {
        listed[v] = 1;
        active.push_back(v);
      }
    };
    for (int t = 0; t < nt; ++t)
    {
      if (isFlipped[t])
      {
        ++count;
        for (int v : mesh.Triangles[t])
        {
          list(v);
          std::for_each(neighbours.RowBegin(v), neighbours.RowEnd(v), list);
        }
      }
    }
    for (int v : active)
    {
      listed[v] = 0;
    }
    std::sort(active.begin(), active.end());
    return count;
  };
  int remaining = scan();
  // One vertex's move, when it unfolds: it reads the positions of the vertex and its neighbours and the flags of its
  // star, and writes the vertex's position and its star's flags.
  auto move = [&](int v, std::vector<detail::StarConstraint>& constraints, std::vector<char>& starFlipped,
                  std::vector<double>& scratch) {
    int free[2];
    int m = 0;
    for (int d = 0; d < 3; ++d)
    {
      if (!(fixedAxes[v] & (1 << d)))
      {
        free[m++] = d;
      }
    }
    if (m == 0 || m == 3 || (movable && !(*movable)[v]))
    {
      return false;
    }
    int flippedBefore = 0;
    for (const int* t = vertexTriangles.RowBegin(v); t != vertexTriangles.RowEnd(v); ++t)
    {
      flippedBefore += isFlipped[*t];
    }
    if (flippedBefore == 0)
    {
      return false; // nothing to unfold around v
    }
    // Triangle (v, a, b) with label axis d and sign s: s·((a − v) × (b − v))_d = s·(a × b)_d + s·((b − a) × v)_d,
    // linear in v; divided by the projected |b − a| it is v's distance to the line ab.
    constraints.clear();
    double worstBefore = std::numeric_limits<double>::infinity();
    for (const int* t = vertexTriangles.RowBegin(v); t != vertexTriangles.RowEnd(v); ++t)
    {
      const Triangle& tri = mesh.Triangles[*t];
      const int k = tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
      const Vec3& a = x[tri[(k + 1) % 3]];
      const Vec3& b = x[tri[(k + 2) % 3]];
      const int d = labels[*t] / 2, d1 = (d + 1) % 3, d2 = (d + 2) % 3;
      const double s = labels[*t] % 2 == 0 ? 1.0 : -1.0;
      const double e1 = b[d1] - a[d1], e2 = b[d2] - a[d2];
      const double length = std::hypot(e1, e2);
      const double area = SignedPolycubeArea(mesh, labels, x, *t);
      if (!(length > tolerance))
      {
        continue; // an edge of zero projected length: v cannot change this triangle's area
      }
      worstBefore = std::min(worstBefore, area / length);
      double coefficient[3] = { 0.0, 0.0, 0.0 };
      coefficient[d1] = -s * e2 / length;
      coefficient[d2] = s * e1 / length;
      detail::StarConstraint c;
      c.Height = -1.0;
      c.Bound = -s * (a[d1] * b[d2] - a[d2] * b[d1]) / length;
      for (int axis = 0; axis < 3; ++axis)
      {
        if (fixedAxes[v] & (1 << axis))
        {
          c.Bound -= coefficient[axis] * x[v][axis];
        }
      }
      for (int j = 0; j < m; ++j)
      {
        c.Coefficients[j] = coefficient[free[j]];
      }
      constraints.push_back(c);
    }
    if (constraints.empty())
    {
      return false;
    }
    // Stay within the bounding box of the neighbours: it bounds the program and keeps the move local.
    for (int j = 0; j < m; ++j)
    {
      double lo = x[v][free[j]], hi = lo;
      for (const int* w = neighbours.RowBegin(v); w != neighbours.RowEnd(v); ++w)
      {
        lo = std::min(lo, x[*w][free[j]]);
        hi = std::max(hi, x[*w][free[j]]);
      }
      detail::StarConstraint low, high;
      low.Coefficients[j] = 1.0;
      low.Bound = lo;
      high.Coefficients[j] = -1.0;
      high.Bound = -hi;
      constraints.push_back(low);
      constraints.push_back(high);
    }
    double centre[2];
    const double r = detail::ChebyshevCentre(constraints, m, tolerance, centre, scratch);
    if (!(r > worstBefore + tolerance))
    {
      return false;
    }
    const Vec3 previous = x[v];
    for (int j = 0; j < m; ++j)
    {
      x[v][free[j]] = centre[j];
    }
    const int* star = vertexTriangles.RowBegin(v);
    starFlipped.assign(vertexTriangles.RowSize(v), 0);
    int flippedAfter = 0;
    for (size_t i = 0; i < starFlipped.size(); ++i)
    {
      starFlipped[i] = flipped(star[i]) ? 1 : 0;
      flippedAfter += starFlipped[i];
    }
    if (flippedAfter > flippedBefore)
    {
      x[v] = previous;
      return false;
    }
    for (size_t i = 0; i < starFlipped.size(); ++i)
    {
      isFlipped[star[i]] = starFlipped[i];
    }
    return true;
  };
  std::vector<char> isActive(mesh.NumberOfPoints(), 0);
  for (int sweep = 0; sweep < maxSweeps && remaining > 0; ++sweep)
  {
    // A move reads nothing that the move of an active vertex which is not its neighbour writes: the classes of
    // active vertices linked through neighbours are swept in parallel, each in the increasing order of one sweep
    // over all (a small sweep stays one class, not worth the threads).
    std::vector<std::vector<int>> classes;
    if (active.size() < MinimumParallelSweep)
    {
      classes.push_back(active);
    }
    else
    {
      for (int v : active)
      {
        isActive[v] = 1;
      }
      for (int seed : active)
      {
        if (isActive[seed] != 1)
        {
          continue;
        }
        std::vector<int> members{ seed };
        isActive[seed] = 2;
        for (size_t i = 0; i < members.size(); ++i)
        {
          for (const int* w = neighbours.RowBegin(members[i]); w != neighbours.RowEnd(members[i]); ++w)
          {
            if (isActive[*w] == 1)
            {
              isActive[*w] = 2;
              members.push_back(*w);
            }
          }
        }
        std::sort(members.begin(), members.end());
        classes.push_back(std::move(members));
      }
      for (int v : active)
      {
        isActive[v] = 0;
      }
    }
    std::vector<char> movedIn(classes.size(), 0);
    ParallelFor(static_cast<int>(classes.size()), [&](int c) {
      std::vector<detail::StarConstraint> constraints;
      std::vector<char> starFlipped;
      std::vector<double> scratch;
      for (int v : classes[c])
      {
        movedIn[c] = move(v, constraints, starFlipped, scratch) || movedIn[c];
      }
    });
    const bool moved = std::find(movedIn.begin(), movedIn.end(), 1) != movedIn.end();
    const int before = remaining;
    remaining = scan();
    if (!moved || before - remaining < std::max(1, before / 100))
    {
      break;
    }
  }
  return remaining;
}

namespace
{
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
} // namespace

int UntanglePatches(const TriangleMesh& mesh, const MeshTopology& topology, const std::vector<int>& labels,
  double flipThreshold, std::vector<Vec3>& x, PatchLayoutCache* cache, int reach)
{
  const int patchRings = PatchRings * std::max(1, reach);
  const int nt = mesh.NumberOfTriangles();
  const CompressedRows& vertexTriangles = topology.GetVertexTriangles();
  auto flipped = [&](int t) { return SignedPolycubeArea(mesh, labels, x, t) <= flipThreshold; };
  const std::vector<int> fixedAxes = FixedAxes(mesh, labels);
  int remaining = CountFlipped(mesh, labels, x, flipThreshold);
  PatchLayoutCache local;
  if (!cache)
  {
    cache = &local;
  }
  // Per vertex, its unknowns in the patch that holds it: patches share no vertex, so one array serves all.
  std::vector<std::array<int, 3>> unknown(mesh.NumberOfPoints());
  for (int round = 0; round < PatchRounds && remaining > 0; ++round)
  {
    // The triangles within patchRings vertex rings of a flipped one, in any chart, split into the classes of
    // triangles connected through shared vertices: patches that share no vertex, laid out independently.
    std::vector<int> depth(nt, -1), frontier;
    for (int t = 0; t < nt; ++t)
    {
      if (flipped(t))
      {
        depth[t] = 0;
        frontier.push_back(t);
      }
    }
    for (int ring = 1; ring <= patchRings; ++ring)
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
    // Unknowns: the free axes (those no chart fixes) of the vertices all of whose triangles are in the patch.
    const int count = static_cast<int>(patches.size());
    std::vector<std::vector<std::pair<int, int>>> unknowns(count); // (vertex, axis)
    std::vector<std::vector<double>> signatures(count);
    std::vector<const std::vector<double>*> layouts(count, nullptr);
    std::vector<int> toSolve;
    for (int p = 0; p < count; ++p)
    {
      const std::vector<int>& patch = patches[p];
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
              unknown[v][axis] = static_cast<int>(unknowns[p].size());
              unknowns[p].emplace_back(v, axis);
            }
          }
        }
      }
      if (unknowns[p].empty())
      {
        continue;
      }
      std::vector<double>& signature = signatures[p];
      signature.assign(patch.begin(), patch.end());
      for (int t : patch)
      {
        signature.push_back(labels[t]);
        for (int v : mesh.Triangles[t])
        {
          signature.insert(signature.end(), x[v].begin(), x[v].end());
        }
      }
      const auto known = cache->Layouts.find(signature);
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
      if (!layouts[p])
      {
        continue;
      }
      // Kept when the patch flips less: only its triangles touch the vertices that move.
      auto patchFlips = [&]() {
        int n = 0;
        for (int t : patches[p])
        {
          n += flipped(t) ? 1 : 0;
        }
        return n;
      };
      const int before = patchFlips();
      const std::vector<double>& z = *layouts[p];
      std::vector<double> previous(unknowns[p].size());
      for (size_t i = 0; i < unknowns[p].size(); ++i)
      {
        previous[i] = x[unknowns[p][i].first][unknowns[p][i].second];
        x[unknowns[p][i].first][unknowns[p][i].second] = z[i];
      }
      const int after = patchFlips();
      if (after < before)
      {
        remaining -= before - after;
        improved = true;
      }
      else
      {
        for (size_t i = 0; i < unknowns[p].size(); ++i)
        {
          x[unknowns[p][i].first][unknowns[p][i].second] = previous[i];
        }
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
