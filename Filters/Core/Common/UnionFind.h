/**
 * @file UnionFind.h
 * @brief Disjoint sets over 0..n-1 with path halving; the root of a set is its smallest element, so that
 * components come out numbered the same way every time.
 */
#ifndef PolycubeHex_UnionFind_h
#define PolycubeHex_UnionFind_h

#include <algorithm>
#include <numeric>
#include <vector>

namespace polycubehex
{

class UnionFind
{
public:
  explicit UnionFind(int n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }
  int Find(int x)
  {
    while (this->Parent[x] != x)
    {
      x = this->Parent[x] = this->Parent[this->Parent[x]];
    }
    return x;
  }
  /// Joins the sets of a and b; returns false when they were already one.
  bool Join(int a, int b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a == b)
    {
      return false;
    }
    this->Parent[std::max(a, b)] = std::min(a, b);
    return true;
  }

private:
  std::vector<int> Parent;
};

} // namespace polycubehex

#endif
