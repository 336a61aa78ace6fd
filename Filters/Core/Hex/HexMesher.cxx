#include "Hex/HexMesher.h"

#include "Hex/Pillowing.h"
#include "Hex/PolycubeGrid.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace polycubehex
{

namespace
{
/// Sets result's error and EstimatedCells when a grid of `cells` cells is past the maximum.
bool RefuseTooManyCells(double cells, const HexMesherParameters& parameters, HexMesherResult& result)
{
  if (cells <= parameters.MaximumCells)
  {
    return false;
  }
  result.EstimatedCells = cells;
  result.Error = "grid: it would hold about " + std::to_string(static_cast<long long>(cells)) +
    " cells, more than the maximum of " + std::to_string(static_cast<long long>(parameters.MaximumCells));
  return true;
}

HexMesherResult MeshPolycubeOnce(const TriangleMesh& input, const std::vector<Vec3>& polycube,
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
  const TriangleMesh surface{ polycube, input.Triangles };
  // Before anything that grows with the grid: its cells are about the polycube's volume in cells.
  if (RefuseTooManyCells(std::abs(SignedVolume(surface)) / std::pow(parameters.CellSize, 3), parameters, result))
  {
    return result;
  }
  const MeshTopology topology(input);
  result.Quantized = QuantizePolycube(surface, topology, labels, parameters.CellSize);
  if (result.Quantized.FlippedTriangles > 0)
  {
    result.Error = "quantization: " + std::to_string(result.Quantized.FlippedTriangles) +
      " triangle(s) of the polycube fold on the lattice; try a smaller cell size";
    return result;
  }
  const TriangleMesh lattice{ result.Quantized.Lattice, input.Triangles };
  // Snapping gives every interval between two planes at least one cell: the lattice's volume is the exact count.
  if (RefuseTooManyCells(std::abs(SignedVolume(lattice)), parameters, result))
  {
    return result;
  }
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
    [&](double f) { ReportProgress(progress, 0.25 + 0.75 * f); }, &result.SmoothingSteps);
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

} // namespace

HexMesherResult MeshPolycube(const TriangleMesh& input, const std::vector<Vec3>& polycube,
  const std::vector<int>& labels, const HexMesherParameters& parameters, const ProgressCallback& progress)
{
  // A grid that leaves an inverted hex is tried again with smaller cells (the fold usually sits where a part is
  // one or two cells thick); the first without one is kept, else the one with the fewest, then the best. So is a
  // polycube whose surface folds on the lattice (a short polycube edge rounded away): smaller cells keep it. And
  // so is a grid whose worst hex is nearly flat (fertility at 30° about z: 0.05 at the default cell size, 0.33 at
  // 0.6 times it).
  constexpr double Factors[] = { 1.0, 0.85, 0.7, 0.6, 0.5 };
  HexMesherResult best;
  int bestInverted = -1;
  double bestMinimum = -2.0;
  bool failed = false;
  int attempt = 0;
  for (double factor : Factors)
  {
    HexMesherParameters scaled = parameters;
    scaled.CellSize = parameters.CellSize * factor;
    // With a grid free of inverted hexes in hand (retrying for a better worst hex), a grid whose folds survive
    // the untangling is discarded anyway.
    scaled.Smoothing.StopWhenInverted = bestInverted == 0;
    // The first grid takes the progress bar to 0.9, the four retries a fortieth each after it.
    const double from = attempt == 0 ? 0.0 : 0.9 + 0.025 * (attempt - 1), span = attempt == 0 ? 0.9 : 0.025;
    HexMesherResult result = MeshPolycubeOnce(
      input, polycube, labels, scaled, [&](double f) { ReportProgress(progress, from + span * f); });
    ++attempt;
    if (!result.Error.empty() && result.EstimatedCells > 0.0 && attempt > 1)
    {
      --attempt; // not made; and smaller cells would only make larger grids
      break;
    }
    if (!result.Error.empty())
    {
      // Only a fold on the lattice gets smaller cells; when no grid is made, the first error is reported.
      const bool folds = result.Quantized.FlippedTriangles > 0;
      if (bestInverted < 0 && !failed)
      {
        best = std::move(result);
        failed = true;
      }
      if (folds && bestInverted < 0)
      {
        continue;
      }
      break;
    }
    double minimum = 0.0;
    const int inverted = CountInvertedHexes(result.Mesh, &minimum);
    if (bestInverted < 0 || inverted < bestInverted || (inverted == bestInverted && minimum > bestMinimum))
    {
      best = std::move(result);
      best.CellSize = scaled.CellSize;
      bestInverted = inverted;
      bestMinimum = minimum;
    }
    if (inverted == 0 && minimum >= parameters.AcceptableScaledJacobian)
    {
      break;
    }
  }
  // Every grid made, whichever was kept: a retry that finds nothing better still cost its time.
  best.Attempts = attempt;
  ReportProgress(progress, 1.0);
  return best;
}

} // namespace polycubehex
