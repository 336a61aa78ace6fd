/**
 * @file PolycubeDeformation.h
 * @brief The polycube surface: the labeled surface deformed so that every chart becomes an axis-aligned plane.
 *
 * Per axis d separately (Gregson et al. 2011; Evocube's fast check): the vertices of all triangles labelled ±d
 * are grouped by union-find, one unknown per group (the chart's plane d = const); every other vertex keeps
 * its own unknown; the d-coordinates are the sparse least-squares fit of every triangle's edges to target
 * edge vectors L_T e, the triangle's edges rotated into label space (LabelSpace.h; the identity for HBECVT,
 * which straightens nothing), each edge's equation weighted by 1/|e|² so that small triangles keep their shape
 * as much as large ones (it cut the T tubes' folds from 111 to 12), solved by SimplicialLDLT on the normal
 * equations, with vertex 0 pinned softly to fix the translation. (As-rigid-as-possible iterations on top were tried: they made the U-shaped HBECVT
 * polycube of the parabola fold and helped nowhere else.)
 *
 * Check (Evocube's): a deformed triangle is flipped when its normal does not point along its label; zero area
 * counts as flipped. Zero flips means every chart keeps its orientation, so that the planes are in a usable
 * order.
 */
#ifndef PolycubeHex_PolycubeDeformation_h
#define PolycubeHex_PolycubeDeformation_h

#include "Mesh/TriangleMesh.h"

#include <Eigen/Dense>

#include <limits>
#include <vector>

namespace polycubehex
{

struct PolycubeSurface
{
  std::vector<Vec3> Coordinates; ///< every vertex on the polycube
  int FlippedTriangles = 0;
  std::vector<char> Flipped; ///< per triangle
  bool Solved = false;
};

/// A polycube edge: a curve of chart boundary between two corners, running along Axis on the polycube.
struct PolycubeEdgeCurve
{
  int Start = -1, End = -1; ///< its corners
  int Axis = -1;
  double Length = 0.0; ///< signed length of the curve's label-space edges along Axis, first to last vertex
};

/// The polycube edges of a labeling with charts `charts` (closed chart boundaries without corners are skipped).
std::vector<PolycubeEdgeCurve> PolycubeEdgeCurves(const TriangleMesh& mesh, const MeshTopology& topology,
  const std::vector<int>& labels, const std::vector<int>& charts, const std::vector<Eigen::Matrix3d>& labelSpace);

/// A stiff extra equation of the fit: x_Axis(End) − x_Axis(Start) = Length.
struct EdgeLengthTarget
{
  int Start = -1, End = -1, Axis = -1;
  double Length = 0.0;
};

/// A deformation that only re-solves a region: the vertices with Free[v] == 0 keep Coordinates[v].
struct DeformationAnchor
{
  const std::vector<Vec3>* Coordinates = nullptr; ///< a polycube surface of the same mesh
  std::vector<char> Free;                         ///< per vertex
};

/**
 * @param labelSpace rotation of each triangle into label space (empty: identity everywhere).
 * @param targets stiff lengths for some polycube edges (the fit alone can shrink a short edge to nothing).
 * @param anchor when given, only the free vertices move (in the fit, the chart relaxation and the single-vertex
 *   untangling alike, so that the anchored part stays exactly as it was), except on a chart plane whose anchored
 *   vertices disagree on its coordinate (the labels merged two planes of the anchor): that plane is solved for, and
 *   its vertices move along its axis only.
 * @param hopelessFlips when the fit (after the chart relaxation) flips more triangles than this, the single-vertex
 *   untangling is skipped and the surface returned as fitted: for a caller that will reject such a surface
 *   whatever the untangling does to it.
 */
PolycubeSurface DeformToPolycube(const TriangleMesh& mesh, const MeshTopology& topology,
  const std::vector<int>& labels, const std::vector<Eigen::Matrix3d>& labelSpace,
  const std::vector<EdgeLengthTarget>& targets = {}, const DeformationAnchor* anchor = nullptr,
  int hopelessFlips = std::numeric_limits<int>::max());

} // namespace polycubehex

#endif
