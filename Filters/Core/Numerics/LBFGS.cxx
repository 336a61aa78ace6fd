#include "Numerics/LBFGS.h"

namespace polycubehex
{
namespace detail
{

namespace
{
// Σ term(i) for i < n, summed as Eigen 3.4's vectorized reduction sums over SSE2 packets of two: entry i goes to
// partial sum i mod 4 (two packets, unrolled), the packets are added, then an odd last pair packet-wise, then the
// two lanes, then a last single entry. `term` may also update entry i of the caller's vectors: each entry's update
// depends on that entry alone, so the order of the calls does not matter. Inlined into each clone below.
template <typename Term>
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline double OrderedSum(Eigen::Index n, Term term)
{
  if (n < 2)
  {
    return n == 1 ? term(0) : 0.0;
  }
  const Eigen::Index whole = n / 4 * 4;
  double first = 0.0, second = 0.0;
  Eigen::Index tail = 2;
  if (n >= 4)
  {
    double s0 = term(0), s1 = term(1), s2 = term(2), s3 = term(3);
    for (Eigen::Index i = 4; i < whole; i += 4)
    {
      s0 += term(i);
      s1 += term(i + 1);
      s2 += term(i + 2);
      s3 += term(i + 3);
    }
    first = s0 + s2;
    second = s1 + s3;
    tail = whole;
    if (n - whole >= 2)
    {
      first += term(whole);
      second += term(whole + 1);
      tail = whole + 2;
    }
  }
  else
  {
    first = term(0);
    second = term(1);
  }
  double sum = first + second;
  for (Eigen::Index i = tail; i < n; ++i)
  {
    sum += term(i);
  }
  return sum;
}
} // namespace

// AVX2 and AVX-512 clones move more entries per instruction; without contraction into fused multiply-adds
// (CMakeLists.txt) every clone gives the same bits.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define POLYCUBEHEX_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define POLYCUBEHEX_VECTOR_CLONES
#endif

POLYCUBEHEX_VECTOR_CLONES
double Dot(const double* __restrict a, const double* __restrict b, Eigen::Index n)
{
  return OrderedSum(n, [&](Eigen::Index i) { return a[i] * b[i]; });
}

POLYCUBEHEX_VECTOR_CLONES
double SubtractAndDot(double* __restrict q, const double* __restrict y, double alpha, const double* __restrict w,
  Eigen::Index n)
{
  return OrderedSum(n, [&](Eigen::Index i) {
    q[i] = q[i] - alpha * y[i];
    return w[i] * q[i];
  });
}

POLYCUBEHEX_VECTOR_CLONES
double SubtractScaleAndDot(double* __restrict q, const double* __restrict y, double alpha, double gamma, Eigen::Index n)
{
  return OrderedSum(n, [&](Eigen::Index i) {
    q[i] = (q[i] - alpha * y[i]) * gamma;
    return y[i] * q[i];
  });
}

POLYCUBEHEX_VECTOR_CLONES
double AddAndDot(double* __restrict q, const double* __restrict s, double c, const double* __restrict w, Eigen::Index n)
{
  return OrderedSum(n, [&](Eigen::Index i) {
    q[i] = q[i] + s[i] * c;
    return w[i] * q[i];
  });
}

POLYCUBEHEX_VECTOR_CLONES
double AddNegateAndDot(double* __restrict q, const double* __restrict s, double c, double* __restrict direction,
  const double* __restrict g, Eigen::Index n)
{
  return OrderedSum(n, [&](Eigen::Index i) {
    q[i] = q[i] + s[i] * c;
    direction[i] = -q[i];
    return direction[i] * g[i];
  });
}

POLYCUBEHEX_VECTOR_CLONES
double DifferencesAndDot(const double* __restrict x1, const double* __restrict x0, const double* __restrict g1,
  const double* __restrict g0, double* __restrict s, double* __restrict y, Eigen::Index n)
{
  return OrderedSum(n, [&](Eigen::Index i) {
    s[i] = x1[i] - x0[i];
    y[i] = g1[i] - g0[i];
    return s[i] * y[i];
  });
}

} // namespace detail
} // namespace polycubehex
