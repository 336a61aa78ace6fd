// SymmetricSystem: on random systems shaped like the polycube fit's (edges of a random graph, each contributed
// twice with other weights, a few "plane" unknowns that gather many contributions, duplicates in any order, values
// of both signs, a -0), LowerTriangleAssembler gives the matrix of Eigen's setFromTriplets on the same
// contributions byte for byte, structure and values; SymmetricAMDOrdering gives AMDOrdering's permutation, and
// SimplicialLDLT with it the same solution bits.
#include "Numerics/SymmetricSystem.h"
#include "TestHarness.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

using namespace polycubehex;

namespace
{
bool SameBits(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b)
{
  return a.rows() == b.rows() && a.cols() == b.cols() && a.isCompressed() && b.isCompressed() &&
    a.nonZeros() == b.nonZeros() &&
    std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.cols() + 1, b.outerIndexPtr()) &&
    std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr()) &&
    std::memcmp(a.valuePtr(), b.valuePtr(), sizeof(double) * static_cast<size_t>(a.nonZeros())) == 0;
}
} // namespace

int main()
{
  std::mt19937 random(25);
  int sameMatrices = 0, samePermutations = 0, sameSolutions = 0, solved = 0;
  const int systems = 200;
  for (int system = 0; system < systems; ++system)
  {
    const int n = 20 + system * 7;
    const int planes = 1 + system % 4; // unknowns 0..planes-1 couple to many others
    std::uniform_int_distribution<int> unknown(0, n - 1), plane(0, planes - 1);
    std::uniform_real_distribution<double> weight(0.1, 10.0);
    // The edges of a random graph, with the planes' many couplings; each edge contributes twice.
    std::vector<std::pair<int, int>> edges;
    for (int k = 0; k < 3 * n; ++k)
    {
      const int a = unknown(random), b = k % 5 == 0 ? plane(random) : unknown(random);
      if (a != b)
      {
        edges.emplace_back(a, b);
        edges.emplace_back(b, a);
      }
    }
    std::shuffle(edges.begin(), edges.end(), random);
    LowerTriangleAssembler assembler(n, edges.size());
    std::vector<Eigen::Triplet<double>> triplets;
    for (const auto& edge : edges)
    {
      const double w = weight(random);
      assembler.AddDiagonal(edge.first, w);
      assembler.AddDiagonal(edge.second, w);
      assembler.AddBelow(std::max(edge.first, edge.second), std::min(edge.first, edge.second), -w);
      triplets.emplace_back(edge.first, edge.first, w);
      triplets.emplace_back(edge.second, edge.second, w);
      triplets.emplace_back(std::max(edge.first, edge.second), std::min(edge.first, edge.second), -w);
    }
    // Every unknown gets a diagonal (a graph vertex may have no edge), one of them only a -0, which a sum
    // started from +0 would turn into +0.
    for (int i = 0; i < n; ++i)
    {
      if (i == n / 2)
      {
        continue;
      }
      const double extra = 1e-3 * weight(random);
      assembler.AddDiagonal(i, extra);
      triplets.emplace_back(i, i, extra);
    }
    const int lonely = n; // an unknown beyond the graph's, coupled to nothing, its diagonal -0 then -0
    LowerTriangleAssembler wider(n + 1, 0);
    wider.AddDiagonal(lonely, -0.0);
    wider.AddDiagonal(lonely, -0.0);
    Eigen::SparseMatrix<double> lonelyMatrix;
    wider.Build(lonelyMatrix);
    CHECK_EQUAL(lonelyMatrix.nonZeros(), 1);
    CHECK(std::signbit(lonelyMatrix.coeff(lonely, lonely)));
    Eigen::SparseMatrix<double> built, reference(n, n);
    assembler.Build(built);
    reference.setFromTriplets(triplets.begin(), triplets.end());
    sameMatrices += SameBits(built, reference) ? 1 : 0;

    const Eigen::SparseMatrix<double> full = reference.selfadjointView<Eigen::Lower>();
    Eigen::AMDOrdering<int>::PermutationType eigenPermutation;
    SymmetricAMDOrdering::PermutationType ourPermutation;
    Eigen::AMDOrdering<int>()(full, eigenPermutation);
    SymmetricAMDOrdering()(full, ourPermutation);
    samePermutations += eigenPermutation.indices() == ourPermutation.indices() ? 1 : 0;

    const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> eigenSolver(reference);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, SymmetricAMDOrdering> ourSolver(reference);
    if (eigenSolver.info() == Eigen::Success && ourSolver.info() == Eigen::Success)
    {
      ++solved;
      const Eigen::VectorXd x = eigenSolver.solve(rhs), y = ourSolver.solve(rhs);
      sameSolutions += std::memcmp(x.data(), y.data(), sizeof(double) * static_cast<size_t>(n)) == 0 ? 1 : 0;
    }
  }
  CHECK_EQUAL(sameMatrices, systems);
  CHECK_EQUAL(samePermutations, systems);
  CHECK(solved > systems / 2);
  CHECK_EQUAL(sameSolutions, solved);
  return testharness::Finish("TestSymmetricSystem");
}
