#include "Segmentation/BoundaryEnhancedCVT.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace polycubehex
{

CVTResult BoundaryEnhancedCVT(const Eigen::MatrixXd& data, const CompressedRows& neighborhoods,
  const Eigen::MatrixXd& initialGenerators, const CVTParameters& parameters, const ProgressCallback& progress)
{
  const Eigen::Index n = data.rows();
  const int clusters = static_cast<int>(initialGenerators.rows());
  CVTResult result;
  result.Generators = initialGenerators;
  result.Labels.assign(n, 0);
  if (n == 0 || clusters == 0)
  {
    return result;
  }
  // Squared distances are clamped at this fraction of the data's spread.
  const double spread = (data.rowwise() - data.colwise().mean()).squaredNorm() / std::max<Eigen::Index>(n, 1);
  const double floor = 1e-12 * std::max(spread, 1e-300);

  Eigen::MatrixXd distance2(n, clusters);
  Eigen::MatrixXd outside = Eigen::MatrixXd::Zero(n, clusters); // ñ_k(i)
  auto computeDistances = [&](bool withBoundary) {
    // Column by column, in the storage order, each sum of squares taken over the coordinates in their order (as
    // Eigen's row reduction of the difference takes it: the same bits).
    for (int k = 0; k < clusters; ++k)
    {
      auto d2 = distance2.col(k).array();
      d2 = (data.col(0).array() - result.Generators(k, 0)).square();
      for (Eigen::Index j = 1; j < data.cols(); ++j)
      {
        d2 += (data.col(j).array() - result.Generators(k, j)).square();
      }
    }
    if (withBoundary && parameters.Eta != 0.0)
    {
      distance2 += parameters.Eta * outside;
    }
    distance2 = distance2.cwiseMax(floor);
  };
  auto assign = [&]() {
    for (Eigen::Index i = 0; i < n; ++i)
    {
      Eigen::Index best;
      distance2.row(i).minCoeff(&best); // the first minimum: ties go to the smaller label
      result.Labels[i] = static_cast<int>(best);
    }
  };
  // Per row i and cluster k, how many rows of i's neighbourhood are in k. Few labels change from one iteration to
  // the next, so the counts follow the changes (through the transposed neighbourhoods: the rows whose
  // neighbourhood holds the changed row) instead of being taken again, and only the rows whose counts changed get
  // their ñ_k again.
  const CompressedRows holders = TransposedRows(neighborhoods, static_cast<int>(n));
  std::vector<int> count(static_cast<size_t>(n) * clusters, 0);
  std::vector<int> countedLabels; // the labels that `count` holds
  std::vector<char> stale(n, 1);
  auto countOutside = [&]() {
    if (countedLabels.empty())
    {
      for (Eigen::Index i = 0; i < n; ++i)
      {
        int* row = count.data() + i * clusters;
        const int* begin = neighborhoods.RowBegin(static_cast<int>(i));
        const int size = neighborhoods.RowSize(static_cast<int>(i));
        for (int j = 0; j < size; ++j)
        {
          ++row[result.Labels[begin[j]]];
        }
      }
      countedLabels = result.Labels;
    }
    else
    {
      for (int u = 0; u < static_cast<int>(n); ++u)
      {
        const int before = countedLabels[u], after = result.Labels[u];
        if (before == after)
        {
          continue;
        }
        for (const int* i = holders.RowBegin(u); i != holders.RowEnd(u); ++i)
        {
          --count[static_cast<size_t>(*i) * clusters + before];
          ++count[static_cast<size_t>(*i) * clusters + after];
          stale[*i] = 1;
        }
        countedLabels[u] = after;
      }
    }
    for (Eigen::Index i = 0; i < n; ++i)
    {
      if (!stale[i])
      {
        continue;
      }
      stale[i] = 0;
      const int size = neighborhoods.RowSize(static_cast<int>(i));
      for (int k = 0; k < clusters; ++k)
      {
        outside(i, k) = 1.0 - static_cast<double>(count[i * clusters + k]) / size;
      }
    }
  };

  computeDistances(false);
  assign();
  double previous = std::numeric_limits<double>::infinity();
  for (int iteration = 1; iteration <= parameters.MaxIterations; ++iteration)
  {
    countOutside();
    computeDistances(true);
    assign();
    const Eigen::VectorXd inverseSum = distance2.cwiseInverse().rowwise().sum();
    const double energy = (clusters / inverseSum.array()).sum();
    result.Energy.push_back(energy);
    result.Iterations = iteration;

    // μ_ik = (d²_ik Σ_l 1/d²_il)⁻²
    const Eigen::MatrixXd membership =
      (distance2.array().colwise() * inverseSum.array()).square().inverse().matrix();
    for (int k = 0; k < clusters; ++k)
    {
      const double weight = membership.col(k).sum();
      if (weight > 0.0)
      {
        result.Generators.row(k) = membership.col(k).transpose() * data / weight;
      }
      if (parameters.UnitGenerators)
      {
        const double norm = result.Generators.row(k).norm();
        if (norm > 0.0)
        {
          result.Generators.row(k) /= norm;
        }
      }
    }
    const double change = std::isfinite(previous) ? std::fabs(previous - energy) / previous : 1.0;
    ReportProgress(progress, std::max(static_cast<double>(iteration) / parameters.MaxIterations,
                               change > 0.0 ? std::log(change) / std::log(parameters.Tolerance) : 1.0));
    if (change < parameters.Tolerance)
    {
      result.Converged = true;
      break;
    }
    previous = energy;
  }
  ReportProgress(progress, 1.0);
  return result;
}

std::vector<int> SeedGenerators(const Eigen::MatrixXd& data, int count, SeedingMethod method, std::uint32_t seed)
{
  const Eigen::Index n = data.rows();
  std::vector<int> chosen;
  if (n == 0 || count <= 0)
  {
    return chosen;
  }
  count = static_cast<int>(std::min<Eigen::Index>(count, n));
  std::mt19937 random(seed);
  Eigen::VectorXd nearest = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  int next = static_cast<int>(seed % static_cast<std::uint32_t>(n));
  if (method == SeedingMethod::KMeansPlusPlus)
  {
    next = static_cast<int>(random() % static_cast<std::uint32_t>(n));
  }
  while (true)
  {
    chosen.push_back(next);
    if (static_cast<int>(chosen.size()) == count)
    {
      break;
    }
    nearest = nearest.cwiseMin((data.rowwise() - data.row(next)).rowwise().squaredNorm());
    for (int c : chosen)
    {
      nearest[c] = 0.0; // never chosen twice, even among duplicates
    }
    if (method == SeedingMethod::FarthestPoint)
    {
      Eigen::Index best;
      nearest.maxCoeff(&best);
      next = static_cast<int>(best);
    }
    else
    {
      // D² sampling. The draw is made from the raw generator output, whose sequence the standard fixes
      // (the standard distributions' algorithms are left to each library).
      const double total = nearest.sum();
      const double target = static_cast<double>(random()) / 4294967296.0 * total;
      double running = 0.0;
      next = -1;
      for (Eigen::Index i = 0; i < n; ++i)
      {
        running += nearest[i];
        if (nearest[i] > 0.0 && running >= target)
        {
          next = static_cast<int>(i);
          break;
        }
      }
      if (next < 0)
      {
        Eigen::Index best;
        nearest.maxCoeff(&best);
        next = static_cast<int>(best);
      }
    }
  }
  return chosen;
}

} // namespace polycubehex
