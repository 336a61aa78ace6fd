/**
 * @file Curvature.h
 * @brief Vertex normals and the per-triangle second fundamental form (curvature tensor).
 *
 * The tensor of each triangle is fitted, by least squares over its three edges, to the change of the vertex
 * normals along the edges (Rusinkiewicz 2004, "Estimating curvatures and their derivatives on triangle
 * meshes"): for an edge vector e and normal difference Δn, II(e) = Δn, i.e. B [e·u, e·v]ᵀ = [Δn·u, Δn·v]ᵀ in an
 * orthonormal frame (u, v) of the triangle's plane. With outward normals a sphere of radius r has B = I / r
 * (convex is positive); with exact normals the fit is exact there, since Δn = e / r for every edge. A tensor constant per triangle is what linear finite elements need (SecondaryLaplacian).
 *
 * Precondition: triangles with non-zero area (SurfaceCheck); vertex normals from a consistently oriented mesh.
 */
#ifndef PolycubeHex_Curvature_h
#define PolycubeHex_Curvature_h

#include "Mesh/TriangleMesh.h"

#include <array>
#include <vector>

namespace polycubehex
{

/// Unit normal of each triangle (counter-clockwise orientation).
std::vector<Vec3> TriangleNormals(const TriangleMesh& mesh);

/// Unit normal of each vertex, with Max's weights (exact on a sphere).
std::vector<Vec3> VertexNormals(const TriangleMesh& mesh);

/// The edges (MeshTopology's ids) whose two triangles' normals turn by more than `degrees`: the creases.
std::vector<int> CreaseEdges(const TriangleMesh& mesh, const MeshTopology& topology, double degrees);

/**
 * The crease edges (CreaseEdges at `degrees`) that belong to sharp features of a CAD tessellation: connected sets of
 * crease edges (sharing vertices) at least `minimumLength` long in all, at least half of whose edges have a triangle
 * beside them that is coplanar (within 1°) with another of its neighbours: a CAD part's faces are tessellated in planar
 * pieces (flat faces, and the planar quads of cylinders and fillets), where an organic or scanned surface's sharp edges
 * are noise between triangles that are all bent (measured: 22% of the bunny's, 35% of cheburashka's crease edges have
 * such a triangle, 96% of the engine mount's, all of the hepta's and of Data/cad_block.vtp's).
 */
std::vector<int> FeatureCreases(
  const TriangleMesh& mesh, const MeshTopology& topology, double degrees, double minimumLength);

/// A triangle's orthonormal frame: U along the edge from vertex 0 to vertex 1, V = N × U.
struct TriangleFrame
{
  Vec3 U, V, N;
};
TriangleFrame ComputeTriangleFrame(const TriangleMesh& mesh, int t);

/// Symmetric 2 × 2 tensor [[A, B], [B, C]] in its triangle's frame (U, V).
struct Tensor2
{
  double A = 0.0, B = 0.0, C = 0.0;
};

/// Principal curvatures (K1 ≥ K2) and the unit direction of K1 as an angle from U.
struct PrincipalCurvatures
{
  double K1 = 0.0, K2 = 0.0, Angle = 0.0;
};
PrincipalCurvatures Principal(const Tensor2& tensor);

/// Second fundamental form of every triangle, fitted to `vertexNormals`.
std::vector<Tensor2> SecondFundamentalForms(const TriangleMesh& mesh, const std::vector<Vec3>& vertexNormals);

} // namespace polycubehex

#endif
