#include "Segmentation/SpectralEmbedding.h"

#include <Eigen/SparseCholesky>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>

namespace polycubehex
{

namespace
{
// y = (S − σM)⁻¹ x through one sparse LDLᵀ factorization (Spectra's SymShiftInvert would use SparseLU).
class ShiftInvertOperator
{
public:
  using Scalar = double;

  ShiftInvertOperator(const Eigen::SparseMatrix<double>& stiffness, const Eigen::VectorXd& mass)
    : Stiffness(stiffness)
    , Mass(mass)
  {
  }
  Eigen::Index rows() const { return this->Stiffness.rows(); }
  Eigen::Index cols() const { return this->Stiffness.cols(); }
  void set_shift(double sigma)
  {
    Eigen::SparseMatrix<double> shifted = this->Stiffness;
    for (Eigen::Index i = 0; i < shifted.rows(); ++i)
    {
      shifted.coeffRef(i, i) -= sigma * this->Mass[i];
    }
    this->Factorization.compute(shifted);
    this->Ok = this->Factorization.info() == Eigen::Success;
  }
  void perform_op(const double* x, double* y) const
  {
    Eigen::Map<const Eigen::VectorXd> in(x, this->rows());
    Eigen::Map<Eigen::VectorXd> out(y, this->rows());
    out = this->Factorization.solve(in);
  }
  bool Ok = false;

private:
  const Eigen::SparseMatrix<double>& Stiffness;
  const Eigen::VectorXd& Mass;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> Factorization;
};

// Bx for diagonal B.
class DiagonalProduct
{
public:
  using Scalar = double;
  explicit DiagonalProduct(const Eigen::VectorXd& diagonal)
    : Diagonal(diagonal)
  {
  }
  Eigen::Index rows() const { return this->Diagonal.size(); }
  Eigen::Index cols() const { return this->Diagonal.size(); }
  void perform_op(const double* x, double* y) const
  {
    Eigen::Map<const Eigen::VectorXd> in(x, this->rows());
    Eigen::Map<Eigen::VectorXd>(y, this->rows()) = this->Diagonal.cwiseProduct(in);
  }

private:
  const Eigen::VectorXd& Diagonal;
};
} // namespace

EigenPairs SmallestEigenPairs(
  const Eigen::SparseMatrix<double>& stiffness, const Eigen::VectorXd& mass, int count, double shift)
{
  EigenPairs pairs;
  const int n = static_cast<int>(stiffness.rows());
  if (count < 1 || count >= n)
  {
    pairs.Error = "the number of eigenpairs must be between 1 and the number of vertices - 1";
    return pairs;
  }
  if (shift == 0.0)
  {
    // λ_1 of a closed surface is of the order of 1 / (II-area); a shift far below that keeps S − σM
    // positive definite and well conditioned.
    shift = -1e-3 / mass.sum();
  }
  ShiftInvertOperator op(stiffness, mass);
  DiagonalProduct bop(mass);
  // Symmetric shapes have exactly repeated eigenvalues, of which a single Krylov sequence only finds the
  // copies that rounding brings in: ask for a few more pairs than needed, with a generous subspace, so that
  // whole multiplets below the cut are found (checked on the icosphere's l(l+1) multiplets).
  const int wanted = std::min(n - 1, count + 4);
  const int ncv = std::min(n, std::max(3 * wanted, 30));
  Spectra::SymGEigsShiftSolver<ShiftInvertOperator, DiagonalProduct, Spectra::GEigsMode::ShiftInvert> solver(
    op, bop, wanted, ncv, shift);
  if (!op.Ok)
  {
    pairs.Error = "the shifted operator S - sigma M could not be factorized";
    return pairs;
  }
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10, Spectra::SortRule::SmallestAlge);
  if (solver.info() != Spectra::CompInfo::Successful)
  {
    pairs.Error = "the Lanczos iteration did not converge";
    return pairs;
  }
  pairs.Values = solver.eigenvalues().head(count);
  pairs.Vectors = solver.eigenvectors().leftCols(count);
  pairs.Converged = true;
  return pairs;
}

double RelativeResidual(
  const Eigen::SparseMatrix<double>& stiffness, const Eigen::VectorXd& mass, const EigenPairs& pairs, int k)
{
  const Eigen::VectorXd u = pairs.Vectors.col(k);
  const Eigen::VectorXd su = stiffness * u;
  const Eigen::VectorXd lmu = pairs.Values[k] * mass.cwiseProduct(u);
  const double scale = std::max(su.norm(), lmu.norm());
  return scale > 0.0 ? (su - lmu).norm() / scale : 0.0;
}

} // namespace polycubehex
