#include "Segmentation/KMedoids.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace polycubehex
{

namespace
{
// Nearest and second-nearest medoid distance of every row.
void NearestTwo(const Eigen::MatrixXd& data, const std::vector<int>& medoids, Eigen::VectorXd& first,
  Eigen::VectorXd& second, std::vector<int>& label)
{
  const Eigen::Index n = data.rows();
  first.setConstant(n, std::numeric_limits<double>::infinity());
  second.setConstant(n, std::numeric_limits<double>::infinity());
  label.assign(n, 0);
  for (size_t m = 0; m < medoids.size(); ++m)
  {
    const Eigen::VectorXd d = (data.rowwise() - data.row(medoids[m])).rowwise().norm();
    for (Eigen::Index i = 0; i < n; ++i)
    {
      if (d[i] < first[i])
      {
        second[i] = first[i];
        first[i] = d[i];
        label[i] = static_cast<int>(m);
      }
      else if (d[i] < second[i])
      {
        second[i] = d[i];
      }
    }
  }
}
} // namespace

MedoidsResult PartitionAroundMedoids(
  const Eigen::MatrixXd& data, int k, int maxSwaps, const ProgressCallback& progress)
{
  const Eigen::Index n = data.rows();
  MedoidsResult result;
  k = static_cast<int>(std::min<Eigen::Index>(std::max(k, 1), n));
  std::vector<char> isMedoid(n, 0);
  Eigen::VectorXd nearest = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());

  // BUILD.
  for (int step = 0; step < k; ++step)
  {
    double bestGain = -std::numeric_limits<double>::infinity();
    Eigen::Index best = -1;
    for (Eigen::Index h = 0; h < n; ++h)
    {
      if (isMedoid[h])
      {
        continue;
      }
      const Eigen::VectorXd d = (data.rowwise() - data.row(h)).rowwise().norm();
      // Gain = decrease of the total cost; on the first step the total is infinite, so minimize Σ d.
      const double gain = step == 0 ? -d.sum() : (nearest - nearest.cwiseMin(d)).sum();
      if (gain > bestGain)
      {
        bestGain = gain;
        best = h;
      }
    }
    isMedoid[best] = 1;
    result.Medoids.push_back(static_cast<int>(best));
    nearest = nearest.cwiseMin((data.rowwise() - data.row(best)).rowwise().norm());
    ReportProgress(progress, 0.5 * (step + 1) / k);
  }

  // SWAP.
  Eigen::VectorXd first, second;
  std::vector<int> label;
  NearestTwo(data, result.Medoids, first, second, label);
  Eigen::VectorXd distanceToH(n);
  for (; result.Swaps < maxSwaps; ++result.Swaps)
  {
    double bestDelta = 0.0;
    int bestMedoid = -1;
    Eigen::Index bestH = -1;
    std::vector<double> delta(k);
    for (Eigen::Index h = 0; h < n; ++h)
    {
      if (isMedoid[h])
      {
        continue;
      }
      distanceToH = (data.rowwise() - data.row(h)).rowwise().norm();
      std::fill(delta.begin(), delta.end(), 0.0);
      for (Eigen::Index j = 0; j < n; ++j)
      {
        const double dh = distanceToH[j];
        // Removing medoid m and adding h: j moves to h or to its second medoid if m was its nearest;
        // otherwise it moves to h only if h is nearer than its nearest.
        const double improvement = std::min(dh - first[j], 0.0);
        for (int m = 0; m < k; ++m)
        {
          delta[m] += label[j] == m ? std::min(dh, second[j]) - first[j] : improvement;
        }
      }
      for (int m = 0; m < k; ++m)
      {
        if (delta[m] < bestDelta - 1e-12 * std::fabs(first.sum()))
        {
          bestDelta = delta[m];
          bestMedoid = m;
          bestH = h;
        }
      }
    }
    if (bestMedoid < 0)
    {
      break;
    }
    isMedoid[result.Medoids[bestMedoid]] = 0;
    isMedoid[bestH] = 1;
    result.Medoids[bestMedoid] = static_cast<int>(bestH);
    NearestTwo(data, result.Medoids, first, second, label);
    ReportProgress(progress, 0.5 + 0.5 * std::min(1.0, (result.Swaps + 1) / 20.0));
  }
  result.Labels = label;
  result.Cost = first.sum();
  ReportProgress(progress, 1.0);
  return result;
}

} // namespace polycubehex
