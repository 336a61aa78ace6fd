#include "Numerics/SymmetricSystem.h"

#include <algorithm>
#include <numeric>
#include <utility>

namespace polycubehex
{

LowerTriangleAssembler::LowerTriangleAssembler(int size, size_t maximumBelow)
  : Diagonal(size, 0.0)
  , HasDiagonal(size, 0)
  , Below(new Contribution[maximumBelow])
{
}

void LowerTriangleAssembler::Build(Eigen::SparseMatrix<double>& matrix) const
{
  const int n = static_cast<int>(this->Diagonal.size());
  // The contributions by column, each column's in the order they were added.
  std::vector<int> start(n + 1, 0);
  const Contribution* const below = this->Below.get();
  const Contribution* const belowEnd = below + this->BelowCount;
  for (const Contribution* c = below; c != belowEnd; ++c)
  {
    ++start[c->Column + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int> fill(start.begin(), start.end() - 1);
  std::vector<std::pair<int, double>> byColumn(this->BelowCount);
  for (const Contribution* c = below; c != belowEnd; ++c)
  {
    byColumn[fill[c->Column]++] = { c->Row, c->Value };
  }
  // Per column, the diagonal, then its rows' sums in increasing row order.
  std::vector<int> outer(n + 1, 0);
  std::vector<int> inner;
  std::vector<double> values;
  inner.reserve(this->BelowCount / 2 + n);
  values.reserve(this->BelowCount / 2 + n);
  std::vector<int> slotOfRow(n, -1), columnOfRow(n, -1);
  std::vector<std::pair<int, double>> column;
  for (int j = 0; j < n; ++j)
  {
    column.clear();
    for (int k = start[j]; k < start[j + 1]; ++k)
    {
      const int row = byColumn[k].first;
      if (columnOfRow[row] != j)
      {
        columnOfRow[row] = j;
        slotOfRow[row] = static_cast<int>(column.size());
        column.push_back(byColumn[k]);
      }
      else
      {
        column[slotOfRow[row]].second += byColumn[k].second;
      }
    }
    std::sort(column.begin(), column.end(),
      [](const std::pair<int, double>& a, const std::pair<int, double>& b) { return a.first < b.first; });
    if (this->HasDiagonal[j])
    {
      inner.push_back(j);
      values.push_back(this->Diagonal[j]);
    }
    for (const std::pair<int, double>& entry : column)
    {
      inner.push_back(entry.first);
      values.push_back(entry.second);
    }
    outer[j + 1] = static_cast<int>(inner.size());
  }
  matrix = Eigen::Map<const Eigen::SparseMatrix<double>>(
    n, n, static_cast<Eigen::Index>(inner.size()), outer.data(), inner.data(), values.data());
}

} // namespace polycubehex
