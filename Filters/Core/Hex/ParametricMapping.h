/**
 * @file ParametricMapping.h
 * @brief Mapping the parametric hex grid back to the shape (the paper's parametric mapping).
 *
 * Boundary grid vertices lie on the quantized polycube surface; each is located in a polycube triangle of the
 * face it lies on (barycentric coordinates, in that face's plane) and placed at the same barycentric point of
 * the input triangle. Interior vertices follow a discrete harmonic map of the grid graph with the boundary
 * fixed (each interior vertex the mean of its edge neighbours; conjugate gradients): the grid is uniform, so
 * this is the harmonic map of the parametric cube complex. It can fold on curved parts; the smoothing untangles.
 *
 * Preconditions: `lattice` is the quantized polycube surface of `input` (same triangles), `grid` fills it.
 */
#ifndef PolycubeHex_ParametricMapping_h
#define PolycubeHex_ParametricMapping_h

#include "Hex/HexMesh.h"

#include <string>
#include <vector>

namespace polycubehex
{

/// Where a point of the shape's surface lies: a triangle of the input and barycentric coordinates in it.
struct SurfacePoint
{
  int Triangle = -1;
  Vec3 Barycentric{ 0.0, 0.0, 0.0 };
};

Vec3 Evaluate(const TriangleMesh& mesh, const SurfacePoint& point);

struct ParametricMap
{
  std::vector<Vec3> Points;          ///< per grid vertex, on the shape
  std::vector<char> OnBoundary;      ///< per grid vertex
  std::vector<SurfacePoint> Surface; ///< per boundary grid vertex, where it maps (Triangle -1 elsewhere)
  std::vector<int> Faces;            ///< per boundary grid vertex, the number of polycube face directions it lies on (1 face, 2 edge, 3 corner)
};

/// @return the map; empty Points with `error` set when a boundary vertex lies on no polycube triangle.
ParametricMap MapToShape(const TriangleMesh& input, const std::vector<Vec3>& lattice, const std::vector<int>& labels,
  const HexMesh& grid, std::string& error);

} // namespace polycubehex

#endif
