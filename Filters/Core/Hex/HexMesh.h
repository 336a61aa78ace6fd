/**
 * @file HexMesh.h
 * @brief Plain-array all-hex mesh: points, hexahedra in VTK_HEXAHEDRON order, boundary quads, scaled Jacobian.
 *
 * Vertex order (VTK's): 0..3 the bottom face, counter-clockwise seen from the top, 4..7 the top face, 4 above 0.
 * The scaled Jacobian here is Verdict's (vtkMeshQuality's HexScaledJacobian): the minimum of
 * det[e1 e2 e3] / (|e1| |e2| |e3|) over the 8 corners (ALGORITHMS.md §4) and over the centre, where the e_i are
 * the hex's principal axes; it is what the smoothing guards, the reported figure being vtkMeshQuality's own.
 */
#ifndef PolycubeHex_HexMesh_h
#define PolycubeHex_HexMesh_h

#include "Mesh/TriangleMesh.h"

#include <array>
#include <vector>

namespace polycubehex
{

using Hex = std::array<int, 8>;
using Quad = std::array<int, 4>;

struct HexMesh
{
  std::vector<Vec3> Points;
  std::vector<Hex> Hexes;

  int NumberOfPoints() const { return static_cast<int>(this->Points.size()); }
  int NumberOfHexes() const { return static_cast<int>(this->Hexes.size()); }
};

/// Where the scaled Jacobian is sampled: the 8 corners, then the centre.
constexpr int HexJacobianSamples = 9;
/// The three edges leaving each corner, in right-handed order (the corner samples' edge vectors).
constexpr int HexCornerEdges[8][3] = { { 1, 3, 4 }, { 2, 0, 5 }, { 3, 1, 6 }, { 0, 2, 7 }, { 7, 5, 0 }, { 4, 6, 1 },
  { 5, 7, 2 }, { 6, 4, 3 } };

/// Scaled Jacobian of one hex from its 8 corner positions (1 for a cube, ≤ 0 when inverted somewhere).
double HexScaledJacobian(const std::array<Vec3, 8>& corners);
double HexScaledJacobian(const HexMesh& mesh, int hex);

/// The scaled Jacobian at each sample: the 8 corners, then the centre (HexScaledJacobian is their minimum).
void HexCornerJacobians(const HexMesh& mesh, int hex, double values[HexJacobianSamples]);

/**
 * The samples of HexCornerJacobians for one hex while only one of its corners moves (a vertex's climb in the
 * smoothing evaluates the hexes around it many times): the nine edge lengths and the four corner samples that
 * the moving corner does not enter are computed once, at construction; Evaluate recomputes the rest.
 * Postcondition: Evaluate gives the bits of HexCornerJacobians, as long as no other corner of the hex has moved
 * since construction.
 */
class MovingCornerJacobians
{
public:
  /// @param moving the moving corner's index in the hex (0..7).
  /// @param values when given, receives the samples at the current positions (those of HexCornerJacobians).
  MovingCornerJacobians(const HexMesh& mesh, int hex, int moving, double* values = nullptr);
  void Evaluate(const HexMesh& mesh, double values[HexJacobianSamples]);

private:
  int Hex;
  int Moving;
  double Length[8][8]; ///< the 12 edge lengths, both orders
  double Fixed[8];     ///< the corner samples at construction (those not touching Moving stay valid)
};

/// The number of hexes with a scaled Jacobian ≤ 0; `minimum`, when given, gets the smallest scaled Jacobian.
int CountInvertedHexes(const HexMesh& mesh, double* minimum = nullptr);

/// Signed volume of one hex (the mean of its corner tetrahedra; positive for a well-oriented hex).
double HexVolume(const HexMesh& mesh, int hex);

/// The mean length of a hex's 12 edges.
double MeanHexEdgeLength(const HexMesh& mesh, int hex);

/**
 * Faces used by exactly one hex, ordered so that their normal points out of the mesh.
 * @param hexOfQuad when given, receives the hex of each quad.
 */
std::vector<Quad> BoundaryQuads(const HexMesh& mesh, std::vector<int>* hexOfQuad = nullptr);

/// Hexes around each vertex.
CompressedRows VertexHexes(const HexMesh& mesh);

/// Vertices joined to each vertex by a hex edge, sorted.
CompressedRows HexVertexNeighbors(const HexMesh& mesh);

} // namespace polycubehex

#endif
