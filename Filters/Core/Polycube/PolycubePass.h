/**
 * @file PolycubePass.h
 * @brief One pass of the polycube construction (Polycube.h): label, repair, deform and unfold, on one surface in
 * one label space.
 *
 * ConstructPolycube runs one pass; ConstructPolycubeWithFallback runs several (label spaces, poses, reaches,
 * smoothed copies) on the same triangles, which share the SurfaceConnectivity built once.
 */
#ifndef PolycubeHex_PolycubePass_h
#define PolycubeHex_PolycubePass_h

#include "Polycube/Polycube.h"

#include <memory>

namespace polycubehex
{

// What a pass needs of the surface besides its points: its connectivity and the CVT's triangle neighbourhoods
// depend on the triangles only, and are shared by every pass, posed or not.
struct SurfaceConnectivity
{
  /// `given`, when not null, is MeshTopology(mesh) and must outlive this; otherwise it is built here.
  SurfaceConnectivity(const TriangleMesh& mesh, int ringSize, const MeshTopology* given = nullptr)
    : Built(given ? nullptr : std::make_unique<MeshTopology>(mesh))
    , Topology(given ? *given : *Built)
    , Rings(Topology.TriangleRings(ringSize))
  {
  }
  std::unique_ptr<MeshTopology> Built;
  const MeshTopology& Topology;
  CompressedRows Rings;
};

/// One pass (Polycube.h, "Steps"). Preconditions: `connectivity` was built from `mesh`'s triangles.
PolycubeResult ConstructPolycubeOn(const TriangleMesh& mesh, const SurfaceConnectivity& connectivity,
  const std::vector<Eigen::Matrix3d>& labelSpace, const std::vector<int>& segments,
  const PolycubeParameters& parameters, const ProgressCallback& progress);

} // namespace polycubehex

#endif
