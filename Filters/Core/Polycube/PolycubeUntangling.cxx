#include "Polycube/PolycubeUntangling.h"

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

std::vector<int> PolycubeFixedAxes(const TriangleMesh& mesh, const std::vector<int>& labels)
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

int CountFlippedPolycubeTriangles(
  const TriangleMesh& mesh, const std::vector<int>& labels, const std::vector<Vec3>& x, double threshold)
{
  int n = 0;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    n += SignedPolycubeArea(mesh, labels, x, t) <= threshold ? 1 : 0;
  }
  return n;
}

namespace
{
// The single-vertex untangling's state (UntanglePolycube): the coordinates, which triangles are flipped, and the
// vertices to move next.
class VertexUntangler
{
public:
  VertexUntangler(const TriangleMesh& mesh, const MeshTopology& topology, const std::vector<int>& labels,
    double flipThreshold, std::vector<Vec3>& x, const std::vector<char>* movable)
    : Mesh(mesh)
    , Labels(labels)
    , VertexTriangles(topology.GetVertexTriangles())
    , Neighbours(topology.GetVertexNeighbors())
    , FlipThreshold(flipThreshold)
    , X(x)
    , Movable(movable)
    , FixedAxes(PolycubeFixedAxes(mesh, labels))
    , Tolerance(1e-12 * std::max(BoundingBoxDiagonal(x), 1e-300))
    , IsFlipped(mesh.NumberOfTriangles())
    , Listed(mesh.NumberOfPoints(), 0)
  {
    for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
    {
      this->IsFlipped[t] = this->Flipped(t) ? 1 : 0;
    }
  }

  int Run(int maxSweeps);

private:
  bool Flipped(int t) const { return SignedPolycubeArea(this->Mesh, this->Labels, this->X, t) <= this->FlipThreshold; }
  int Scan();
  bool StarConstraints(int v, const int* free, int m, std::vector<detail::StarConstraint>& constraints,
    double& worstBefore) const;
  bool Move(int v, std::vector<detail::StarConstraint>& constraints, std::vector<char>& starFlipped,
    std::vector<double>& scratch);
  std::vector<std::vector<int>> SweepClasses();

  const TriangleMesh& Mesh;
  const std::vector<int>& Labels;
  const CompressedRows& VertexTriangles;
  const CompressedRows& Neighbours;
  const double FlipThreshold;
  std::vector<Vec3>& X;
  const std::vector<char>* Movable;
  const std::vector<int> FixedAxes;
  const double Tolerance;
  // Per triangle, Flipped(t) for the current X: a move of v changes only v's star, which is updated with it.
  std::vector<char> IsFlipped;
  std::vector<int> Active; ///< the vertices to move in the next sweep, in increasing order
  std::vector<char> Listed;
  std::vector<char> IsActive;
};

// The flipped triangles, counted, and the vertices of their stars and their neighbours, to move next (each once,
// in increasing order).
int VertexUntangler::Scan()
{
  this->Active.clear();
  int count = 0;
  auto list = [&](int v) {
    if (!this->Listed[v])
    {
      this->Listed[v] = 1;
      this->Active.push_back(v);
    }
  };
  for (int t = 0; t < this->Mesh.NumberOfTriangles(); ++t)
  {
    if (this->IsFlipped[t])
    {
      ++count;
      for (int v : this->Mesh.Triangles[t])
      {
        list(v);
        std::for_each(this->Neighbours.RowBegin(v), this->Neighbours.RowEnd(v), list);
      }
    }
  }
  for (int v : this->Active)
  {
    this->Listed[v] = 0;
  }
  std::sort(this->Active.begin(), this->Active.end());
  return count;
}

// The linear program of v's star in its m free coordinates `free`: per triangle, v's distance to the opposite
// edge at least r, and v within the bounding box of its neighbours. `worstBefore` gets the smallest distance now.
// @return false when no triangle's area depends on v.
bool VertexUntangler::StarConstraints(int v, const int* free, int m, std::vector<detail::StarConstraint>& constraints,
  double& worstBefore) const
{
  const std::vector<Vec3>& x = this->X;
  // Triangle (v, a, b) with label axis d and sign s: s·((a − v) × (b − v))_d = s·(a × b)_d + s·((b − a) × v)_d,
  // linear in v; divided by the projected |b − a| it is v's distance to the line ab.
  constraints.clear();
  worstBefore = std::numeric_limits<double>::infinity();
  for (const int* t = this->VertexTriangles.RowBegin(v); t != this->VertexTriangles.RowEnd(v); ++t)
  {
    const Triangle& tri = this->Mesh.Triangles[*t];
    const int k = tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
    const Vec3& a = x[tri[(k + 1) % 3]];
    const Vec3& b = x[tri[(k + 2) % 3]];
    const int d = this->Labels[*t] / 2, d1 = (d + 1) % 3, d2 = (d + 2) % 3;
    const double s = this->Labels[*t] % 2 == 0 ? 1.0 : -1.0;
    const double e1 = b[d1] - a[d1], e2 = b[d2] - a[d2];
    const double length = std::hypot(e1, e2);
    const double area = SignedPolycubeArea(this->Mesh, this->Labels, x, *t);
    if (!(length > this->Tolerance))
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
      if (this->FixedAxes[v] & (1 << axis))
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
    for (const int* w = this->Neighbours.RowBegin(v); w != this->Neighbours.RowEnd(v); ++w)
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
  return true;
}

// One vertex's move, when it unfolds: it reads the positions of the vertex and its neighbours and the flags of its
// star, and writes the vertex's position and its star's flags.
bool VertexUntangler::Move(
  int v, std::vector<detail::StarConstraint>& constraints, std::vector<char>& starFlipped, std::vector<double>& scratch)
{
  int free[2];
  int m = 0;
  for (int d = 0; d < 3; ++d)
  {
    if (!(this->FixedAxes[v] & (1 << d)))
    {
      free[m++] = d;
    }
  }
  if (m == 0 || m == 3 || (this->Movable && !(*this->Movable)[v]))
  {
    return false;
  }
  const int* star = this->VertexTriangles.RowBegin(v);
  const int starSize = this->VertexTriangles.RowSize(v);
  int flippedBefore = 0;
  for (int i = 0; i < starSize; ++i)
  {
    flippedBefore += this->IsFlipped[star[i]];
  }
  if (flippedBefore == 0)
  {
    return false; // nothing to unfold around v
  }
  double worstBefore;
  if (!this->StarConstraints(v, free, m, constraints, worstBefore))
  {
    return false;
  }
  double centre[2];
  const double r = detail::ChebyshevCentre(constraints, m, this->Tolerance, centre, scratch);
  if (!(r > worstBefore + this->Tolerance))
  {
    return false;
  }
  const Vec3 previous = this->X[v];
  for (int j = 0; j < m; ++j)
  {
    this->X[v][free[j]] = centre[j];
  }
  starFlipped.assign(starSize, 0);
  int flippedAfter = 0;
  for (size_t i = 0; i < starFlipped.size(); ++i)
  {
    starFlipped[i] = this->Flipped(star[i]) ? 1 : 0;
    flippedAfter += starFlipped[i];
  }
  if (flippedAfter > flippedBefore)
  {
    this->X[v] = previous;
    return false;
  }
  for (size_t i = 0; i < starFlipped.size(); ++i)
  {
    this->IsFlipped[star[i]] = starFlipped[i];
  }
  return true;
}

// A move reads nothing that the move of an active vertex which is not its neighbour writes: the classes of active
// vertices linked through neighbours can be swept in parallel, each in the increasing order of one sweep over all
// (a small sweep stays one class, not worth the threads).
std::vector<std::vector<int>> VertexUntangler::SweepClasses()
{
  std::vector<std::vector<int>> classes;
  if (this->Active.size() < MinimumParallelSweep)
  {
    classes.push_back(this->Active);
    return classes;
  }
  std::vector<char>& isActive = this->IsActive;
  isActive.resize(this->Mesh.NumberOfPoints(), 0);
  for (int v : this->Active)
  {
    isActive[v] = 1;
  }
  for (int seed : this->Active)
  {
    if (isActive[seed] != 1)
    {
      continue;
    }
    std::vector<int> members{ seed };
    isActive[seed] = 2;
    for (size_t i = 0; i < members.size(); ++i)
    {
      for (const int* w = this->Neighbours.RowBegin(members[i]); w != this->Neighbours.RowEnd(members[i]); ++w)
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
  for (int v : this->Active)
  {
    isActive[v] = 0;
  }
  return classes;
}

int VertexUntangler::Run(int maxSweeps)
{
  int remaining = this->Scan();
  for (int sweep = 0; sweep < maxSweeps && remaining > 0; ++sweep)
  {
    const std::vector<std::vector<int>> classes = this->SweepClasses();
    std::vector<char> movedIn(classes.size(), 0);
    ParallelFor(static_cast<int>(classes.size()), [&](int c) {
      std::vector<detail::StarConstraint> constraints;
      std::vector<char> starFlipped;
      std::vector<double> scratch;
      for (int v : classes[c])
      {
        movedIn[c] = this->Move(v, constraints, starFlipped, scratch) || movedIn[c];
      }
    });
    const bool moved = std::find(movedIn.begin(), movedIn.end(), 1) != movedIn.end();
    const int before = remaining;
    remaining = this->Scan();
    if (!moved || before - remaining < std::max(1, before / 100))
    {
      break;
    }
  }
  return remaining;
}
} // namespace

int UntanglePolycube(const TriangleMesh& mesh, const MeshTopology& topology, const std::vector<int>& labels,
  double flipThreshold, int maxSweeps, std::vector<Vec3>& x, const std::vector<char>* movable)
{
  return VertexUntangler(mesh, topology, labels, flipThreshold, x, movable).Run(maxSweeps);
}

} // namespace polycubehex
