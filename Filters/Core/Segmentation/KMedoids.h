/**
 * @file KMedoids.h
 * @brief Partitioning Around Medoids (PAM; Kaufman & Rousseeuw 1990): k-medoids by BUILD and SWAP, the
 * clustering of the original SLO segmentation, kept as the paper's baseline.
 *
 * Dissimilarity: Euclidean distance between rows. BUILD picks the medoid that minimizes the total distance,
 * then greedily the one that lowers it most; SWAP repeatedly makes the best (medoid, non-medoid) exchange while
 * it lowers the total, using each point's nearest and second-nearest medoid distances. A SWAP pass costs
 * O(k n²) distance evaluations: this is what the CVT's O(k n) per iteration is compared with.
 */
#ifndef PolycubeHex_KMedoids_h
#define PolycubeHex_KMedoids_h

#include "Common/Progress.h"

#include <Eigen/Dense>

#include <vector>

namespace polycubehex
{

struct MedoidsResult
{
  std::vector<int> Medoids; ///< row indices, in the order BUILD chose them (labels refer to this order)
  std::vector<int> Labels;  ///< index into Medoids of each row's nearest medoid
  double Cost = 0.0;        ///< Σ_i distance to the nearest medoid
  int Swaps = 0;
};

/// PAM with at most `maxSwaps` exchanges. @pre 1 <= k <= data.rows().
MedoidsResult PartitionAroundMedoids(const Eigen::MatrixXd& data, int k, int maxSwaps = 1000,
  const ProgressCallback& progress = {});

} // namespace polycubehex

#endif
