/**
 * @file HexMesher.h
 * @brief From a valid polycube to an all-hex mesh of the shape (the end of the paper's §3): quantization,
 * the grid filling the polycube, the parametric mapping back, pillowing, and smoothing.
 *
 * Preconditions: `input` is the closed surface, `polycube` its vertices on a valid polycube (same triangles,
 * PolycubeDeformation / vtkGHBECVTPolycube), `labels` the polycube labels, CellSize > 0 in polycube units.
 */
#ifndef PolycubeHex_HexMesher_h
#define PolycubeHex_HexMesher_h

#include "Hex/HexSmoothing.h"
#include "Hex/PolycubeQuantization.h"

#include <string>

namespace polycubehex
{

struct HexMesherParameters
{
  double CellSize = 0.0;
  bool Pillowing = true;
  double PillowDepth = 0.3; ///< of the mean boundary edge length
  /// A grid without an inverted hex but with a hex whose scaled Jacobian is below this is also tried again.
  double AcceptableScaledJacobian = 0.1;
  /// A grid of more cells than this is not made (its memory grows with the cube of 1 / CellSize).
  double MaximumCells = 20e6;
  HexSmoothingParameters Smoothing;
};

struct HexMesherResult
{
  HexMesh Mesh;                    ///< on the shape
  std::vector<Vec3> Parametric;    ///< per vertex, in polycube coordinates
  std::vector<char> OnBoundary;    ///< per vertex
  QuantizedPolycube Quantized;
  int GridHexes = 0;               ///< before pillowing
  double CellSize = 0.0;           ///< the cell size used (smaller than asked when the first grid left an inverted hex)
  int Attempts = 1;                ///< grids made, the kept one among them
  /// The cells the grid at CellSize would have: the polycube's volume in cells, before snapping (and after it,
  /// once the lattice exists). Set when the grid was refused for more than MaximumCells.
  double EstimatedCells = 0.0;
  std::string Error;               ///< names the stage and the reason; empty on success
  double Seconds[4] = { 0, 0, 0, 0 }; ///< quantization + grid, mapping, pillowing, smoothing
  SmoothingSeconds SmoothingSteps{};  ///< the smoothing's steps (SmoothingStepNames)
};

/**
 * When a grid leaves an inverted hex or one below AcceptableScaledJacobian, or the polycube surface folds on the
 * lattice (a short polycube edge rounded away), grids of 0.85, 0.7, 0.6 and 0.5 times the cell size are tried in
 * turn; the first without an inverted hex whose minimum scaled Jacobian is acceptable is kept (else the one with
 * the fewest inverted hexes, then the best minimum; with no grid at all, the first error). A grid estimated to hold
 * more than MaximumCells cells is not made: as the first grid, an error (with EstimatedCells); as a retry, the
 * retries stop there.
 */
HexMesherResult MeshPolycube(const TriangleMesh& input, const std::vector<Vec3>& polycube,
  const std::vector<int>& labels, const HexMesherParameters& parameters, const ProgressCallback& progress = {});

} // namespace polycubehex

#endif
