/**
 * @file SymmetricSystem.h
 * @brief Sparse symmetric systems for SimplicialLDLT, built and ordered with the bits of Eigen's own routines
 * at less cost: the assembly of the lower triangle from its entries' contributions, and the AMD ordering of a
 * matrix that is already symmetric.
 */
#ifndef PolycubeHex_SymmetricSystem_h
#define PolycubeHex_SymmetricSystem_h

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>

#include <memory>
#include <vector>

namespace polycubehex
{

/**
 * The lower triangle of a symmetric sparse matrix from its entries' contributions: each entry is the sum of its
 * contributions in the order they were added, the first one taken as it is, then the next ones added. That is
 * what Eigen's setFromTriplets computes from the same contributions as triplets, so the matrix is the same bit
 * for bit; but the diagonal is summed in place, and only the off-diagonal contributions are sorted into columns.
 * An entry exists where a contribution was added (one that sums to zero stays, as with setFromTriplets).
 */
class LowerTriangleAssembler
{
public:
  /// A size × size matrix that will receive at most `maximumBelow` off-diagonal contributions.
  LowerTriangleAssembler(int size, size_t maximumBelow);

  /// Precondition: 0 <= i < size.
  void AddDiagonal(int i, double value)
  {
    if (this->HasDiagonal[i])
    {
      this->Diagonal[i] += value;
    }
    else
    {
      this->Diagonal[i] = value;
      this->HasDiagonal[i] = 1;
    }
  }

  /// Precondition: 0 <= column < row < size, and fewer than `maximumBelow` contributions added so far.
  void AddBelow(int row, int column, double value) { this->Below[this->BelowCount++] = { row, column, value }; }

  /// The lower triangle, compressed, each column's rows in increasing order.
  void Build(Eigen::SparseMatrix<double>& matrix) const;

private:
  struct Contribution
  {
    int Row, Column;
    double Value;
  };
  std::vector<double> Diagonal;
  std::vector<char> HasDiagonal;
  std::unique_ptr<Contribution[]> Below; // left uninitialized: only what was added is read
  size_t BelowCount = 0;
};

/**
 * Eigen's AMDOrdering without its symmetrization, as the ordering of a SimplicialLDLT (its third template
 * argument): SimplicialLDLT hands its ordering the whole symmetric matrix, whose pattern is already that of
 * A + Aᵀ, which AMDOrdering would build again. The permutation is the same.
 */
struct SymmetricAMDOrdering
{
  using PermutationType = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;
  /// Precondition: `symmetric` is a column-major matrix with a symmetric pattern, both triangles stored.
  template <typename Symmetric>
  void operator()(const Symmetric& symmetric, PermutationType& permutation) const
  {
    Eigen::SparseMatrix<double, Eigen::ColMajor, int> workspace = symmetric; // the AMD routine works in place
    Eigen::internal::minimum_degree_ordering(workspace, permutation);
  }
};

} // namespace polycubehex

#endif
