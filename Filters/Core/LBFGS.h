/**
 * @file LBFGS.h
 * @brief A small L-BFGS minimizer and the ε schedule for the foldover-free untangling energies (polycube
 * patches, hex meshes).
 *
 * Problem: `double Energy(const Eigen::VectorXd& z, Eigen::VectorXd* gradient) const`, the gradient written
 * when asked; an infinite or NaN energy is a barrier the line search backs away from.
 */
#ifndef PolycubeHex_LBFGS_h
#define PolycubeHex_LBFGS_h

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

namespace polycubehex
{

/// L-BFGS (two-loop recursion, memory 8) with a backtracking Armijo line search, at most `iterations` steps;
/// stops early when a step no longer lowers the energy. A steepest-descent step (no curvature pairs yet) is
/// tried from length 1 in z, or, with `unitSteepestStep`, from a step of unit length: where a stiff barrier (1/D
/// with D tiny) makes the gradient huge, a full step overshoots further than the backtracking reaches.
template <typename Problem>
void MinimizeLBFGS(const Problem& problem, Eigen::VectorXd& z, int iterations, bool unitSteepestStep = false)
{
  constexpr int memory = 8;
  std::vector<Eigen::VectorXd> s, y;
  std::vector<double> rho;
  Eigen::VectorXd gradient;
  double energy = problem.Energy(z, &gradient);
  for (int iteration = 0; iteration < iterations; ++iteration)
  {
    Eigen::VectorXd q = gradient;
    std::vector<double> alpha(s.size());
    for (int k = static_cast<int>(s.size()) - 1; k >= 0; --k)
    {
      alpha[k] = rho[k] * s[k].dot(q);
      q -= alpha[k] * y[k];
    }
    if (!s.empty())
    {
      q *= s.back().dot(y.back()) / y.back().squaredNorm();
    }
    for (size_t k = 0; k < s.size(); ++k)
    {
      q += s[k] * (alpha[k] - rho[k] * y[k].dot(q));
    }
    Eigen::VectorXd direction = -q;
    if (direction.dot(gradient) >= 0.0)
    {
      direction = -gradient;
      s.clear();
      y.clear();
      rho.clear();
    }
    double step = unitSteepestStep && s.empty() ? 1.0 / std::max(gradient.norm(), 1e-300) : 1.0;
    Eigen::VectorXd next, nextGradient;
    double nextEnergy = energy;
    bool accepted = false;
    for (int trial = 0; trial < 40; ++trial, step *= 0.5)
    {
      next = z + step * direction;
      nextEnergy = problem.Energy(next, &nextGradient);
      if (std::isfinite(nextEnergy) && nextEnergy <= energy + 1e-4 * step * direction.dot(gradient))
      {
        accepted = true;
        break;
      }
    }
    if (!accepted)
    {
      return;
    }
    const Eigen::VectorXd ds = next - z, dy = nextGradient - gradient;
    if (ds.dot(dy) > 1e-16)
    {
      s.push_back(ds);
      y.push_back(dy);
      rho.push_back(1.0 / ds.dot(dy));
      if (static_cast<int>(s.size()) > memory)
      {
        s.erase(s.begin());
        y.erase(y.begin());
        rho.erase(rho.begin());
      }
    }
    const double change = energy - nextEnergy;
    z = next;
    gradient = nextGradient;
    energy = nextEnergy;
    if (change <= 1e-12 * std::abs(energy))
    {
      return;
    }
  }
}
/// Garanzha et al. 2021's update of ε after a stage that took the energy from `previousEnergy` to `energy` and
/// left `minimum` as the smallest Jacobian determinant: ε shrinks faster the less the stage gained.
inline double NextEpsilon(double epsilon, double minimum, double energy, double previousEnergy)
{
  const double sigma = std::max(1.0 - energy / previousEnergy, 0.1);
  const double mu = (1.0 - sigma) * 0.5 * (minimum + std::sqrt(epsilon * epsilon + minimum * minimum));
  return minimum < mu ? 2.0 * std::sqrt(mu * (mu - minimum)) : 1e-10;
}

} // namespace polycubehex

#endif
