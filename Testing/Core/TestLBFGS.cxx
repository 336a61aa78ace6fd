// LBFGS: the fused vector operations of the two-loop recursion give exactly the bits of the unfused operations they
// replace, for every length from 0 to 41 (the four partial sums, an odd last pair and a last single entry all
// occur); the dot product gives the bits of Eigen's when Eigen reduces over packets of two doubles (SSE2, this
// project's build). And MinimizeLBFGS reaches the minima of Rosenbrock's function, (1, 1), and of a convex
// quadratic, A⁻¹b.
#include "Numerics/LBFGS.h"
#include "TestHarness.h"

#include <Eigen/Dense>

#include <cmath>
#include <cstring>
#include <random>

using namespace polycubehex;

namespace
{
bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

bool SameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
{
  return a.size() == b.size() &&
    (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0); // no data() when empty
}

Eigen::VectorXd Random(std::mt19937& generator, Eigen::Index n)
{
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    v[i] = uniform(generator) * std::pow(10.0, 3.0 * uniform(generator)); // mixed magnitudes: rounding matters
  }
  return v;
}

struct Rosenbrock
{
  double Energy(const Eigen::VectorXd& z, Eigen::VectorXd* gradient) const
  {
    const double a = 1.0 - z[0], b = z[1] - z[0] * z[0];
    if (gradient)
    {
      gradient->resize(2);
      (*gradient)[0] = -2.0 * a - 400.0 * z[0] * b;
      (*gradient)[1] = 200.0 * b;
    }
    return a * a + 100.0 * b * b;
  }
};

// ½ zᵀ A z − bᵀ z with A symmetric positive definite: the minimizer solves A z = b.
struct Quadratic
{
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
  double Energy(const Eigen::VectorXd& z, Eigen::VectorXd* gradient) const
  {
    const Eigen::VectorXd az = this->A * z;
    if (gradient)
    {
      *gradient = az - this->B;
    }
    return 0.5 * z.dot(az) - this->B.dot(z);
  }
};
} // namespace

int main()
{
  std::mt19937 generator(7);
  const bool eigenPairs = Eigen::internal::packet_traits<double>::size == 2;
  if (!eigenPairs)
  {
    std::cout << "Eigen reduces doubles in packets of " << Eigen::internal::packet_traits<double>::size
              << ", not 2: the dot product is not compared with Eigen's\n";
  }
  for (Eigen::Index n = 0; n <= 41; ++n)
  {
    const Eigen::VectorXd a = Random(generator, n), b = Random(generator, n), c = Random(generator, n);
    const double alpha = 0.37, gamma = -1.9;
    const double dot = detail::Dot(a.data(), b.data(), n);
    if (eigenPairs)
    {
      CHECK(SameBits(dot, a.dot(b)));
    }
    {
      Eigen::VectorXd q = a, expected = a;
      const double fused = detail::SubtractAndDot(q.data(), b.data(), alpha, c.data(), n);
      expected -= alpha * b;
      CHECK(SameBits(q, expected));
      CHECK(SameBits(fused, detail::Dot(c.data(), expected.data(), n)));
    }
    {
      Eigen::VectorXd q = a, expected = a;
      const double fused = detail::SubtractScaleAndDot(q.data(), b.data(), alpha, gamma, n);
      expected -= alpha * b;
      expected *= gamma;
      CHECK(SameBits(q, expected));
      CHECK(SameBits(fused, detail::Dot(b.data(), expected.data(), n)));
    }
    {
      Eigen::VectorXd q = a, expected = a;
      const double fused = detail::AddAndDot(q.data(), b.data(), alpha, c.data(), n);
      expected += b * alpha;
      CHECK(SameBits(q, expected));
      CHECK(SameBits(fused, detail::Dot(c.data(), expected.data(), n)));
    }
    {
      Eigen::VectorXd q = a, expected = a, direction(n);
      const double fused = detail::AddNegateAndDot(q.data(), b.data(), alpha, direction.data(), c.data(), n);
      expected += b * alpha;
      const Eigen::VectorXd negated = -expected;
      CHECK(SameBits(q, expected));
      CHECK(SameBits(direction, negated));
      CHECK(SameBits(fused, detail::Dot(negated.data(), c.data(), n)));
    }
    {
      const Eigen::VectorXd g = Random(generator, n);
      Eigen::VectorXd s(n), y(n);
      const double fused = detail::DifferencesAndDot(a.data(), b.data(), c.data(), g.data(), s.data(), y.data(), n);
      const Eigen::VectorXd expectedS = a - b, expectedY = c - g;
      CHECK(SameBits(s, expectedS));
      CHECK(SameBits(y, expectedY));
      CHECK(SameBits(fused, detail::Dot(expectedS.data(), expectedY.data(), n)));
    }
  }

  Eigen::VectorXd z(2);
  z << -1.2, 1.0; // the classic start, in the curved valley
  // Its gradient at the start is about 200 long: a steepest step of length 1 in z would need forty halvings and end
  // as a step too small to count, so the steepest steps start at unit length.
  MinimizeLBFGS(Rosenbrock(), z, 500, true);
  CHECK_NEAR(z[0], 1.0, 1e-5);
  CHECK_NEAR(z[1], 1.0, 1e-5);

  Quadratic quadratic;
  const Eigen::MatrixXd m = Eigen::MatrixXd::NullaryExpr(30, 30, [&]() { return std::uniform_real_distribution<double>(-1.0, 1.0)(generator); });
  quadratic.A = m * m.transpose() + 30.0 * Eigen::MatrixXd::Identity(30, 30);
  quadratic.B = Random(generator, 30);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(30);
  MinimizeLBFGS(quadratic, x, 200);
  const Eigen::VectorXd minimizer = quadratic.A.ldlt().solve(quadratic.B);
  // It stops when a step lowers the energy by less than 1e-12 of it: the energy's gap is at that scale, and the
  // distance, ‖x − x*‖²_A = 2 (E − E*), at about its square root.
  const double least = quadratic.Energy(minimizer, nullptr);
  CHECK_NEAR((quadratic.Energy(x, nullptr) - least) / std::abs(least), 0.0, 1e-12);
  CHECK_NEAR((x - minimizer).norm() / minimizer.norm(), 0.0, 1e-6);
  return testharness::Finish("TestLBFGS");
}
