/**
 * @file SpectralEmbedding.h
 * @brief Smallest eigenpairs of a generalized symmetric problem S u = λ M u (M diagonal), by Spectra's
 * shift-invert Lanczos on a sparse LDLᵀ factorization of S − σM.
 *
 * S must be symmetric positive semi-definite and M diagonal positive (SecondaryLaplacian): then with the
 * small negative shift σ, S − σM is positive definite and Eigen's SimplicialLDLT factors it. Eigenvectors are
 * M-orthonormal (uᵀ M u = 1) and sorted by increasing eigenvalue; the first is the constant mode.
 */
#ifndef PolycubeHex_SpectralEmbedding_h
#define PolycubeHex_SpectralEmbedding_h

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <string>

namespace polycubehex
{

struct EigenPairs
{
  Eigen::VectorXd Values;  ///< increasing
  Eigen::MatrixXd Vectors; ///< one column per value, M-orthonormal
  bool Converged = false;
  std::string Error;       ///< why it failed, when it did
};

/**
 * The `count` smallest eigenpairs of S u = λ M u.
 * @param shift σ < 0; a small multiple of the smallest non-zero eigenvalue's scale is best (default chosen
 *        from the traces of S and M when 0 is given).
 */
EigenPairs SmallestEigenPairs(
  const Eigen::SparseMatrix<double>& stiffness, const Eigen::VectorXd& mass, int count, double shift = 0.0);

/// ‖S u − λ M u‖ / ‖S u‖ for pair k (‖S u‖ replaced by ‖λ M u‖ when S u vanishes, i.e. the constant mode).
double RelativeResidual(
  const Eigen::SparseMatrix<double>& stiffness, const Eigen::VectorXd& mass, const EigenPairs& pairs, int k);

} // namespace polycubehex

#endif
