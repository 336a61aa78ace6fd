/**
 * @file HexSmoothing.h
 * @brief Optimization-based smoothing of a hex mesh that keeps it on the shape (the paper's last step).
 *
 * Smoothing sweeps (ALGORITHMS.md §4, as the authors' pipeline): an interior vertex moves to the mean of its
 * edge neighbours, a boundary vertex inside a polycube face to the mean of its boundary neighbours and then
 * back onto the input surface (SurfaceProjection.h); a move is kept only if the worst scaled Jacobian of the
 * hexes around the vertex does not get worse. Boundary vertices on polycube edges and corners at a crease of the
 * input (a normal turning by more than 30° nearby) stay, so that sharp features stay, unless a hex around them
 * is inverted. Then optimization of the worst elements: every vertex of a hex below the quality threshold
 * climbs the gradient (central differences) of a soft minimum of the corner scaled Jacobians around it, with a halving
 * line search, boundary moves projected, each step kept only if it improves. Then relaxation rounds of the
 * boundary layers and the bad hexes together (HexUntangling.h), and last a climb of the mean: each vertex up the
 * sum of the scaled Jacobians around it, the mesh's minimum a floor. Last the boundary fitting (BoundaryFitting.h):
 * rounds in which the input samples farther than 0.3 boundary edges from the boundary (0.05 edges for samples on the
 * creases of a CAD tessellation, FeatureCreases) pull the vertices of the nearest boundary faces, each move kept when
 * no hex around it falls below min(its worst, max(0.4, the mesh's minimum)); then the interior climbs the mean
 * again. Measured (default cell size): the Hausdorff distance of the hepta from 4.30% to 1.78% of the diagonal, the
 * bunny's from 2.65% to 1.94%, the engine mount's from 1.24% to 0.69%, Data/cad_block.vtp's crease deviation from
 * 1.52% to 0.27%; mean scaled Jacobians within 0.02, minima never lower.
 *
 * Preconditions: `map` describes `mesh` (same vertices); the surface points are on `input`.
 */
#ifndef PolycubeHex_HexSmoothing_h
#define PolycubeHex_HexSmoothing_h

#include "Hex/ParametricMapping.h"
#include "Common/Progress.h"

#include <array>

namespace polycubehex
{

/// Degrees above which the normals of neighbouring input triangles make a crease. A polycube edge on a crease
/// stays where the mapping put it, so that the shape's sharp edges stay sharp (on a smooth part its vertices slide
/// on the surface like the others); vtkPolycubeHexMesher's CreaseDeviation measures creases by the same angle.
constexpr double CreaseAngle = 30.0;

struct HexSmoothingParameters
{
  int SmoothingIterations = 30;
  int OptimizationIterations = 100;
  bool ProjectToSurface = true; ///< off: boundary vertices stay where the mapping put them
  /// Last, boundary vertices slide towards the parts of the input that the boundary misses (BoundaryFitting.h).
  bool FitBoundary = true;
  double QualityThreshold = 0.6; ///< hexes below this scaled Jacobian are optimized
  /// Stop after the untangling when a hex is still inverted, without the relaxation and the mean's climb: for a
  /// caller that will discard such a mesh (its relaxation can grind for a minute on the folds).
  bool StopWhenInverted = false;
};

/// The smoothing's steps, in order, as SmoothHexMesh times them.
constexpr int NumberOfSmoothingSteps = 6;
constexpr const char* SmoothingStepNames[NumberOfSmoothingSteps] = { "laplacian", "optimization",
  "mean_relaxation", "minimum_relaxation", "mean_climb", "boundary_fitting" };
using SmoothingSeconds = std::array<double, NumberOfSmoothingSteps>;

/// @param seconds when given, gets each step's wall seconds (SmoothingStepNames; the optimization includes the
///   untangling).
/// @return the number of vertex moves kept.
int SmoothHexMesh(HexMesh& mesh, ParametricMap& map, const TriangleMesh& input, const MeshTopology& topology,
  const HexSmoothingParameters& parameters, const ProgressCallback& progress = {}, SmoothingSeconds* seconds = nullptr);

} // namespace polycubehex

#endif
