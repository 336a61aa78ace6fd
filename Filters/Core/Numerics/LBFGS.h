/**
 * @file LBFGS.h
 * @brief A small L-BFGS minimizer and the ε schedule for the foldover-free untangling energies (polycube
 * patches, hex meshes).
 *
 * Problem: `double Energy(const Eigen::VectorXd& z, Eigen::VectorXd* gradient) const`, the gradient written
 * when asked; an infinite or NaN energy is a barrier the line search backs away from. Optionally
 * `double EnergyAbove(const Eigen::VectorXd& z, double bound) const`: the energy, or any value above `bound` as
 * soon as it is known to exceed it (a rejected trial point needs no more). Either way the iterates are the same.
 */
#ifndef PolycubeHex_LBFGS_h
#define PolycubeHex_LBFGS_h

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

namespace polycubehex
{

namespace detail
{
// The energy at a trial point where only the comparison with `bound` matters: EnergyAbove when the problem
// has it (overload resolution prefers the int parameter), Energy without the gradient otherwise.
template <typename Problem>
auto TrialEnergy(const Problem& problem, const Eigen::VectorXd& z, double bound, int)
  -> decltype(problem.EnergyAbove(z, bound))
{
  return problem.EnergyAbove(z, bound);
}
template <typename Problem>
double TrialEnergy(const Problem& problem, const Eigen::VectorXd& z, double, long)
{
  return problem.Energy(z, nullptr);
}

// The two-loop recursion's vector operations, each fused with the dot product that follows it, so that a step
// reads its vectors about half as often. Every dot product is summed in the order of Eigen 3.4's SSE2 reduction
// (LBFGS.cxx), so that they give the bits of the unfused Eigen expressions named beside them.
double Dot(const double* a, const double* b, Eigen::Index n); ///< a.dot(b)
/// q −= α y; then w.dot(q).
double SubtractAndDot(double* q, const double* y, double alpha, const double* w, Eigen::Index n);
/// q −= α y; q *= γ; then y.dot(q) (the last pair of the first loop, the scaling and the first dot of the second).
double SubtractScaleAndDot(double* q, const double* y, double alpha, double gamma, Eigen::Index n);
/// q += s c; then w.dot(q).
double AddAndDot(double* q, const double* s, double c, const double* w, Eigen::Index n);
/// q += s c; direction = −q; then direction.dot(g).
double AddNegateAndDot(double* q, const double* s, double c, double* direction, const double* g, Eigen::Index n);
/// s = x1 − x0; y = g1 − g0; then s.dot(y).
double DifferencesAndDot(const double* x1, const double* x0, const double* g1, const double* g0, double* s,
  double* y, Eigen::Index n);
} // namespace detail

/// L-BFGS (two-loop recursion, memory 8) with a backtracking Armijo line search, at most `iterations` steps;
/// stops early when a step no longer lowers the energy. A steepest-descent step (no curvature pairs yet) is
/// tried from length 1 in z, or, with `unitSteepestStep`, from a step of unit length: where a stiff barrier (1/D
/// with D tiny) makes the gradient huge, a full step overshoots further than the backtracking reaches.
template <typename Problem>
void MinimizeLBFGS(const Problem& problem, Eigen::VectorXd& z, int iterations, bool unitSteepestStep = false)
{
  constexpr int memory = 8;
  // The curvature pairs in a ring, oldest first from `oldest`: the vectors are allocated once per call.
  std::vector<Eigen::VectorXd> s(memory + 1), y(memory + 1);
  double rho[memory + 1], curvature[memory + 1], alpha[memory + 1];
  int oldest = 0, pairs = 0;
  auto slot = [&](int k) { return (oldest + k) % (memory + 1); };
  Eigen::VectorXd gradient, q, direction, next, nextGradient;
  double energy = problem.Energy(z, &gradient);
  const Eigen::Index n = z.size();
  direction.resize(n);
  for (int iteration = 0; iteration < iterations; ++iteration)
  {
    double slope = 0.0;
    if (pairs > 0)
    {
      q = gradient;
      double dot = detail::Dot(s[slot(pairs - 1)].data(), q.data(), n);
      for (int k = pairs - 1; k > 0; --k)
      {
        alpha[k] = rho[slot(k)] * dot;
        dot = detail::SubtractAndDot(q.data(), y[slot(k)].data(), alpha[k], s[slot(k - 1)].data(), n);
      }
      alpha[0] = rho[slot(0)] * dot;
      const Eigen::VectorXd& newest = y[slot(pairs - 1)];
      const double gamma = curvature[slot(pairs - 1)] / detail::Dot(newest.data(), newest.data(), n);
      dot = detail::SubtractScaleAndDot(q.data(), y[slot(0)].data(), alpha[0], gamma, n);
      for (int k = 0; k < pairs; ++k)
      {
        const double c = alpha[k] - rho[slot(k)] * dot;
        if (k + 1 < pairs)
        {
          dot = detail::AddAndDot(q.data(), s[slot(k)].data(), c, y[slot(k + 1)].data(), n);
        }
        else
        {
          slope = detail::AddNegateAndDot(q.data(), s[slot(k)].data(), c, direction.data(), gradient.data(), n);
        }
      }
    }
    if (pairs == 0 || slope >= 0.0)
    {
      direction = -gradient;
      pairs = 0;
      slope = detail::Dot(direction.data(), gradient.data(), n);
    }
    double step = unitSteepestStep && pairs == 0 ? 1.0 / std::max(gradient.norm(), 1e-300) : 1.0;
    double nextEnergy = energy;
    bool accepted = false;
    int trial = 0;
    // The gradient only where it is needed: at the first trial point (usually accepted), else at the accepted one.
    for (; trial < 40; ++trial, step *= 0.5)
    {
      next = z + step * direction;
      const double bound = energy + 1e-4 * step * slope;
      nextEnergy = trial == 0 ? problem.Energy(next, &nextGradient) : detail::TrialEnergy(problem, next, bound, 0);
      if (std::isfinite(nextEnergy) && nextEnergy <= bound)
      {
        accepted = true;
        break;
      }
    }
    if (!accepted)
    {
      return;
    }
    if (trial > 0)
    {
      nextEnergy = problem.Energy(next, &nextGradient);
    }
    const int free = slot(pairs);
    s[free].resize(n);
    y[free].resize(n);
    curvature[free] = detail::DifferencesAndDot(
      next.data(), z.data(), nextGradient.data(), gradient.data(), s[free].data(), y[free].data(), n);
    if (curvature[free] > 1e-16)
    {
      rho[free] = 1.0 / curvature[free];
      if (pairs == memory)
      {
        oldest = (oldest + 1) % (memory + 1);
      }
      else
      {
        ++pairs;
      }
    }
    const double change = energy - nextEnergy;
    z.swap(next);
    gradient.swap(nextGradient);
    energy = nextEnergy;
    if (change <= 1e-12 * std::abs(energy))
    {
      return;
    }
  }
}
/// Garanzha et al. 2021's update of ε after a stage that took the energy from `previousEnergy` to `energy` and
/// left `minimum` as the smallest Jacobian determinant: ε shrinks faster the less the stage gained, and at least
/// as if the stage had gained `minimumGain` (the paper's 0.1).
inline double NextEpsilon(
  double epsilon, double minimum, double energy, double previousEnergy, double minimumGain = 0.1)
{
  const double sigma = std::max(1.0 - energy / previousEnergy, minimumGain);
  const double mu = (1.0 - sigma) * 0.5 * (minimum + std::sqrt(epsilon * epsilon + minimum * minimum));
  return minimum < mu ? 2.0 * std::sqrt(mu * (mu - minimum)) : 1e-10;
}

} // namespace polycubehex

#endif
