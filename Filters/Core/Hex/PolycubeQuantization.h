/**
 * @file PolycubeQuantization.h
 * @brief Snapping a polycube's chart planes to an integer lattice of cell size h (the paper's axis-aligned grid).
 *
 * Per axis, the distinct plane values of the ±d charts, in increasing order, go to integers: the first to 0,
 * each next one to its rounded offset from the first in cells, but at least one more than the previous — so the
 * planes keep their order and distinct planes never collapse (ALGORITHMS.md §4's trap). Every coordinate on that
 * axis then follows the piecewise-linear monotone map through those breakpoints, which puts the planes exactly
 * on the lattice and keeps each chart planar. A separable monotone map can still flip a thin triangle, so the
 * result is untangled: single vertex moves (PolycubeUntangling.h), then patches for what they leave
 * (PatchUntangling.h).
 *
 * Preconditions: `polycube` is a valid polycube surface (vtkGHBECVTPolycube's PolycubeValid = 1) and h > 0.
 */
#ifndef PolycubeHex_PolycubeQuantization_h
#define PolycubeHex_PolycubeQuantization_h

#include "Mesh/TriangleMesh.h"

#include <vector>

namespace polycubehex
{

struct QuantizedPolycube
{
  std::vector<Vec3> Lattice; ///< per vertex, in cells (chart planes at integers), origin at the lowest planes
  Vec3 Origin{ 0.0, 0.0, 0.0 }; ///< polycube coordinates of lattice point 0
  double CellSize = 0.0;
  std::vector<double> Planes[3];  ///< the distinct plane values per axis, before snapping
  std::vector<int> Snapped[3];    ///< their lattice values
  int FlippedTriangles = 0;       ///< left after untangling (0 for a usable result)
};

/// @param polycube the triangles at their polycube coordinates; @param labels 0..5 per triangle.
QuantizedPolycube QuantizePolycube(const TriangleMesh& polycube, const MeshTopology& topology,
  const std::vector<int>& labels, double cellSize);

} // namespace polycubehex

#endif
