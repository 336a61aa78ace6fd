#include "Hex/PolycubeQuantization.h"

#include "Polycube/PatchUntangling.h"
#include "Polycube/PolycubeUntangling.h"

#include <algorithm>
#include <cmath>

namespace polycubehex
{

QuantizedPolycube QuantizePolycube(const TriangleMesh& polycube, const MeshTopology& topology,
  const std::vector<int>& labels, double cellSize)
{
  QuantizedPolycube result;
  result.CellSize = cellSize;
  result.Lattice = polycube.Points;
  const double diagonal = BoundingBoxDiagonal(polycube.Points);
  const double same = 1e-9 * diagonal; // plane values closer than this are one plane
  for (int d = 0; d < 3; ++d)
  {
    std::vector<double> values;
    for (int t = 0; t < polycube.NumberOfTriangles(); ++t)
    {
      if (labels[t] / 2 == d)
      {
        values.push_back(polycube.Points[polycube.Triangles[t][0]][d]);
      }
    }
    std::sort(values.begin(), values.end());
    std::vector<double>& planes = result.Planes[d];
    for (double v : values)
    {
      if (planes.empty() || v - planes.back() > same)
      {
        planes.push_back(v);
      }
    }
    if (planes.empty())
    {
      continue; // not a polycube; the caller checked validity
    }
    std::vector<int>& snapped = result.Snapped[d];
    for (size_t i = 0; i < planes.size(); ++i)
    {
      const int rounded = static_cast<int>(std::lround((planes[i] - planes[0]) / cellSize));
      snapped.push_back(i == 0 ? 0 : std::max(snapped.back() + 1, rounded));
    }
    result.Origin[d] = planes[0];
    for (Vec3& p : result.Lattice)
    {
      // The breakpoint interval holding p[d] (clamped to the outer planes, which bound a polycube).
      const double x = std::min(std::max(p[d], planes.front()), planes.back());
      const size_t i = std::min<size_t>(
        std::upper_bound(planes.begin(), planes.end(), x) - planes.begin(), planes.size() - 1);
      if (i == 0)
      {
        p[d] = 0.0;
        continue;
      }
      const double f = (x - planes[i - 1]) / (planes[i] - planes[i - 1]);
      p[d] = snapped[i - 1] + f * (snapped[i] - snapped[i - 1]);
    }
    // Plane vertices exactly on their integer (the map is exact there up to rounding).
    for (int t = 0; t < polycube.NumberOfTriangles(); ++t)
    {
      if (labels[t] / 2 == d)
      {
        for (int v : polycube.Triangles[t])
        {
          result.Lattice[v][d] = std::round(result.Lattice[v][d]);
        }
      }
    }
  }
  TriangleMesh lattice{ result.Lattice, polycube.Triangles };
  const double latticeDiagonal = BoundingBoxDiagonal(lattice.Points);
  const double flipThreshold = 1e-12 * latticeDiagonal * latticeDiagonal;
  result.FlippedTriangles = UntanglePolycube(lattice, topology, labels, flipThreshold, 50, lattice.Points);
  if (result.FlippedTriangles > 0)
  {
    // What single vertex moves leave (a fan squeezed between planes the lattice moved closer) is laid out again
    // as a patch, as in the polycube's own construction.
    result.FlippedTriangles = UntanglePatches(lattice, topology, labels, flipThreshold, lattice.Points);
  }
  result.Lattice = lattice.Points;
  return result;
}

} // namespace polycubehex
