/**
 * @file SurfaceCheck.h
 * @brief The one input check of every PolycubeHex filter: is this a closed, manifold, single-component,
 * outward-oriented triangle surface, and if not, what exactly is wrong with it?
 *
 * Every PolycubeHex algorithm (and CGAL's skeletonization, which segfaults otherwise) requires
 * a triangulated surface mesh without borders, edge- and vertex-manifold, with one connected component,
 * consistently and outward oriented, with finite coordinates and no zero-area triangle.
 *
 * PrepareSurface applies only lossless repairs (merging points with identical coordinates, dropping points
 * that no triangle uses, turning triangles over to agree with their neighbours on an orientable surface,
 * flipping an inward surface outward) and reports every remaining defect with its count. Triangulating polygons
 * is done before, by the VTK layer (vtkTriangleFilter), which also counts the cells that are not surfaces at all.
 */
#ifndef PolycubeHex_SurfaceCheck_h
#define PolycubeHex_SurfaceCheck_h

#include "Mesh/TriangleMesh.h"

#include <memory>
#include <string>
#include <vector>

namespace polycubehex
{

/// Counts of everything PrepareSurface looks at. Zero everywhere (and Empty false) means a valid surface.
struct SurfaceDefects
{
  bool Empty = false;
  int NonTriangleCells = 0;    ///< vertices, lines and other cells that are not surface cells
  int NonFinitePoints = 0;     ///< points with a NaN or infinite coordinate
  int DegenerateTriangles = 0; ///< zero area, including triangles with a repeated vertex
  int BoundaryEdges = 0;       ///< edges used by one triangle only
  int NonManifoldEdges = 0;    ///< edges used by more than two triangles
  int NonManifoldVertices = 0; ///< vertices whose triangles form more than one fan
  int Components = 0;          ///< connected components (1 for a valid surface)
  /// Manifold edges whose two triangles traverse it in the same direction, left after the orientation repair:
  /// nonzero only when the surface is not orientable or has other defects.
  int InconsistentEdges = 0;
  bool NonOrientable = false; ///< closed and manifold, but no orientation of its triangles is consistent

  bool IsValid() const;
};

/// What PrepareSurface did and found.
struct SurfaceReport
{
  SurfaceDefects Defects;
  int MergedPoints = 0;      ///< duplicates merged (lossless)
  int UnusedPoints = 0;      ///< points no triangle uses, dropped (lossless)
  int TriangulatedCells = 0; ///< polygons and strips split into triangles, set by the caller (lossless)
  /// Triangles turned over to agree with their neighbours (lossless: the smaller of the two classes of a closed,
  /// manifold, orientable surface whose triangles disagreed, as vtkLinearExtrusionFilter's caps and sides do).
  int ReorientedTriangles = 0;
  bool FlippedInward = false; ///< the surface enclosed a negative volume and was re-oriented (lossless)
  double SignedVolume = 0.0;   ///< after the fix
  double BoundingBoxDiagonal = 0.0;

  /// One sentence per defect, each naming the problem, its count and the VTK filter that would fix it.
  std::vector<std::string> Errors() const;
  /// One sentence per lossless repair that was applied.
  std::vector<std::string> Warnings() const;
};

/**
 * Checks `input` and writes the repaired mesh to `output`.
 * `sourcePoint[i]` is the index in `input.Points` of output point i (the first of a merged group), so that
 * point data can be carried over. Triangles keep their order and count (flipped in place when inward).
 * Triangles with an out-of-range index count as degenerate.
 * @param topology when not null and the output is valid, receives the output's topology (the checks build it
 * anyway), so that callers need not build it again; left empty otherwise.
 * @return true when the output is a valid surface (report.Defects.IsValid()).
 */
bool PrepareSurface(const TriangleMesh& input, int nonTriangleCells, TriangleMesh& output,
  std::vector<int>& sourcePoint, SurfaceReport& report, std::unique_ptr<MeshTopology>* topology = nullptr);

} // namespace polycubehex

#endif
