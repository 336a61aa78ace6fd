#include "HexMesher.h"

#include "Pillowing.h"
#include "PolycubeGrid.h"

#include <chrono>

namespace polycubehex
{

HexMesherResult MeshPolycube(const TriangleMesh& input, const std::vector<Vec3>& polycube,
  const std::vector<int>& labels, const HexMesherParameters& parameters, const ProgressCallback& progress)
{
  HexMesherResult result;
  auto clock = std::chrono::steady_clock::now();
  auto lap = [&clock]() {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - clock).count();
    clock = now;
    return seconds;
  };
  if (!(parameters.CellSize > 0.0))
  {
    result.Error = "quantization: the cell size must be positive";
    return result;
  }
  const MeshTopology topology(input);
  const TriangleMesh surface{ polycube, input.Triangles };
  result.Quantized = QuantizePolycube(surface, topology, labels, parameters.CellSize);
  if (result.Quantized.FlippedTriangles > 0)
  {
    result.Error = "quantization: " + std::to_string(result.Quantized.FlippedTriangles) +
      " triangle(s) of the polycube fold on the lattice; try a smaller cell size";
    return result;
  }
  const TriangleMesh lattice{ result.Quantized.Lattice, input.Triangles };
  std::string error;
  HexMesh grid = FillPolycube(lattice, labels, error);
  if (!error.empty())
  {
    result.Error = "grid: " + error;
    return result;
  }
  result.GridHexes = grid.NumberOfHexes();
  result.Seconds[0] = lap();
  ReportProgress(progress, 0.1);

  ParametricMap map = MapToShape(input, lattice.Points, labels, grid, error);
  if (!error.empty())
  {
    result.Error = "mapping: " + error;
    return result;
  }
  std::vector<Vec3> parametric = grid.Points;
  grid.Points = map.Points;
  result.Seconds[1] = lap();
  ReportProgress(progress, 0.2);

  if (parameters.Pillowing)
  {
    Pillow(grid, parametric, map, parameters.PillowDepth);
  }
  result.Seconds[2] = lap();
  ReportProgress(progress, 0.25);

  SmoothHexMesh(grid, map, input, topology, parameters.Smoothing,
    [&](double f) { ReportProgress(progress, 0.25 + 0.75 * f); });
  result.Seconds[3] = lap();

  for (Vec3& p : parametric)
  {
    for (int c = 0; c < 3; ++c)
    {
      p[c] = result.Quantized.Origin[c] + parameters.CellSize * p[c];
    }
  }
  result.Mesh = std::move(grid);
  result.Parametric = std::move(parametric);
  result.OnBoundary = map.OnBoundary;
  ReportProgress(progress, 1.0);
  return result;
}

} // namespace polycubehex
