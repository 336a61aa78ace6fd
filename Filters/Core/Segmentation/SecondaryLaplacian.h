/**
 * @file SecondaryLaplacian.h
 * @brief The Secondary Laplace Operator (SLO) by linear finite elements on triangles.
 *
 * The SLO is the Laplace–Beltrami operator of the metric given by the second fundamental form B instead of
 * the first fundamental form:
 *
 *     Δ_II u = (det B)^(-1/2) div( (det B)^(1/2) B^(-1) ∇u ),
 *
 * written in an orthonormal frame of the tangent plane (where the first form is the identity). Its weak form
 * with piecewise-linear hat functions φ_i and B constant on each triangle f (area A_f, see Curvature.h) gives
 * the generalized eigenproblem S u = λ M u with
 *
 *     S_ij = Σ_f  A_f · √det B̂_f · ∇φ_iᵀ B̂_f⁻¹ ∇φ_j            (stiffness)
 *     M_ii = Σ_{f ∋ i} √det B̂_f · A_f / 3,   M_ij = 0 (i ≠ j)   (lumped mass, the II-area of the vertex)
 *
 * B is a metric only where it is positive definite; on saddles and flat parts it is not. We use
 * B̂ = R diag(max(|κ1|, ε), max(|κ2|, ε)) Rᵀ, where R holds the principal directions and ε is a curvature floor
 * (ε = CurvatureEpsilon / bounding-box diagonal, so that the operator does not depend on the model's scale
 * beyond the expected 1/r). Then S is symmetric positive semi-definite with the constants as null space, and M
 * is diagonal and positive. Checks that hold (Testing/Core/TestSecondaryLaplacian): on a unit sphere B = I, S is
 * the cotangent Laplacian and the eigenvalues are l(l+1) = 0, 2 (×3), 6 (×5), ...; on a sphere of radius r,
 * B = I/r and they become l(l+1)/r.
 *
 * The paper discretizes the SLO on a quad mesh obtained by a cross-field parameterization; on triangles, with
 * the tensor per triangle, no such step is needed.
 */
#ifndef PolycubeHex_SecondaryLaplacian_h
#define PolycubeHex_SecondaryLaplacian_h

#include "Mesh/Curvature.h"
#include "Mesh/TriangleMesh.h"

#include <Eigen/SparseCore>

#include <vector>

namespace polycubehex
{

struct SecondaryLaplacian
{
  Eigen::SparseMatrix<double> Stiffness; ///< S, symmetric positive semi-definite
  Eigen::VectorXd Mass;                  ///< diagonal of M, positive
  int ClampedTriangles = 0;              ///< triangles where at least one |κ| was raised to ε
};

/**
 * Assembles S and M from the triangles' second fundamental forms.
 * @param curvatureFloor ε in 1/length (absolute); must be > 0.
 * @pre forms.size() == mesh.NumberOfTriangles(), triangles of non-zero area.
 */
SecondaryLaplacian AssembleSecondaryLaplacian(
  const TriangleMesh& mesh, const std::vector<Tensor2>& forms, double curvatureFloor);

/**
 * The same assembly with B̂ = I on every triangle: the ordinary cotangent Laplacian and lumped mass
 * (the first fundamental form's Laplace–Beltrami operator), as a reference for tests.
 */
SecondaryLaplacian AssembleLaplaceBeltrami(const TriangleMesh& mesh);

} // namespace polycubehex

#endif
