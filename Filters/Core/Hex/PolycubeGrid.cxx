#include "Hex/PolycubeGrid.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace polycubehex
{

HexMesh FillPolycube(const TriangleMesh& lattice, const std::vector<int>& labels, std::string& error)
{
  HexMesh grid;
  error.clear();
  int lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 };
  for (int d = 0; d < 3; ++d)
  {
    double a = lattice.Points.empty() ? 0.0 : lattice.Points[0][d], b = a;
    for (const Vec3& p : lattice.Points)
    {
      a = std::min(a, p[d]);
      b = std::max(b, p[d]);
    }
    lo[d] = static_cast<int>(std::floor(a + 1e-9));
    hi[d] = static_cast<int>(std::ceil(b - 1e-9));
  }
  const int n[3] = { hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] };
  if (n[0] <= 0 || n[1] <= 0 || n[2] <= 0)
  {
    error = "the quantized polycube is flat";
    return grid;
  }
  // Crossings of each (y, z) column by the ±X triangles: x and +1 (leaving, a +X face) or -1 (entering).
  const double nudgeY = 0.5 + 1e-7 * std::sqrt(2.0), nudgeZ = 0.5 + 1e-7 * std::sqrt(3.0);
  std::vector<std::vector<std::pair<double, int>>> columns(static_cast<size_t>(n[1]) * n[2]);
  for (int t = 0; t < lattice.NumberOfTriangles(); ++t)
  {
    if (labels[t] / 2 != 0)
    {
      continue;
    }
    const Vec3& a = lattice.Points[lattice.Triangles[t][0]];
    const Vec3& b = lattice.Points[lattice.Triangles[t][1]];
    const Vec3& c = lattice.Points[lattice.Triangles[t][2]];
    const int j0 = std::max(lo[1], static_cast<int>(std::floor(std::min({ a[1], b[1], c[1] }) - nudgeY)));
    const int j1 = std::min(hi[1] - 1, static_cast<int>(std::ceil(std::max({ a[1], b[1], c[1] }) - nudgeY)));
    const int k0 = std::max(lo[2], static_cast<int>(std::floor(std::min({ a[2], b[2], c[2] }) - nudgeZ)));
    const int k1 = std::min(hi[2] - 1, static_cast<int>(std::ceil(std::max({ a[2], b[2], c[2] }) - nudgeZ)));
    for (int j = j0; j <= j1; ++j)
    {
      for (int k = k0; k <= k1; ++k)
      {
        const double y = j + nudgeY, z = k + nudgeZ;
        // Signed areas in the (y, z) plane: all of one sign when the point is inside.
        auto side = [&](const Vec3& p, const Vec3& q) { return (q[1] - p[1]) * (z - p[2]) - (q[2] - p[2]) * (y - p[1]); };
        const double s1 = side(a, b), s2 = side(b, c), s3 = side(c, a);
        if ((s1 > 0 && s2 > 0 && s3 > 0) || (s1 < 0 && s2 < 0 && s3 < 0))
        {
          columns[static_cast<size_t>(j - lo[1]) * n[2] + (k - lo[2])].emplace_back(
            std::round(a[0]), labels[t] == 0 ? 1 : -1);
        }
      }
    }
  }
  std::map<std::array<int, 3>, int> ids; // ordered: the same input always numbers the vertices the same way
  std::vector<std::array<int, 3>> cells;
  for (int j = 0; j < n[1]; ++j)
  {
    for (int k = 0; k < n[2]; ++k)
    {
      auto& crossings = columns[static_cast<size_t>(j) * n[2] + k];
      std::sort(crossings.begin(), crossings.end());
      int depth = 0;
      size_t next = 0;
      for (int i = 0; i < n[0]; ++i)
      {
        const double x = lo[0] + i + 0.5;
        while (next < crossings.size() && crossings[next].first < x)
        {
          depth -= crossings[next++].second;
        }
        if (depth < 0 || depth > 1)
        {
          error = "the quantized polycube surface overlaps itself (ray parity " + std::to_string(depth) + ")";
          return HexMesh();
        }
        if (depth == 1)
        {
          cells.push_back({ lo[0] + i, lo[1] + j, lo[2] + k });
        }
      }
      while (next < crossings.size())
      {
        depth -= crossings[next++].second;
      }
      if (depth != 0)
      {
        error = "the quantized polycube surface is not closed along a grid column";
        return HexMesh();
      }
    }
  }
  if (cells.empty())
  {
    error = "no grid cell lies inside the quantized polycube";
    return grid;
  }
  for (const auto& cell : cells)
  {
    for (int c = 0; c < 8; ++c)
    {
      ids.emplace(std::array<int, 3>{ cell[0] + ((c == 1 || c == 2 || c == 5 || c == 6) ? 1 : 0),
                    cell[1] + ((c == 2 || c == 3 || c == 6 || c == 7) ? 1 : 0), cell[2] + (c >= 4 ? 1 : 0) },
        0);
    }
  }
  for (auto& id : ids)
  {
    id.second = grid.NumberOfPoints();
    grid.Points.push_back({ double(id.first[0]), double(id.first[1]), double(id.first[2]) });
  }
  for (const auto& cell : cells)
  {
    Hex hex;
    for (int c = 0; c < 8; ++c)
    {
      hex[c] = ids.at({ cell[0] + ((c == 1 || c == 2 || c == 5 || c == 6) ? 1 : 0),
        cell[1] + ((c == 2 || c == 3 || c == 6 || c == 7) ? 1 : 0), cell[2] + (c >= 4 ? 1 : 0) });
    }
    grid.Hexes.push_back(hex);
  }
  return grid;
}

} // namespace polycubehex
