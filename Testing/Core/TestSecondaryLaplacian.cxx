// Curvature tensors, the Secondary Laplace Operator and its eigen solve against closed-form answers.
#include "Mesh/Curvature.h"
#include "Segmentation/SecondaryLaplacian.h"
#include "Segmentation/SpectralEmbedding.h"
#include "TestHarness.h"
#include "TestMeshes.h"

#include <cmath>

using namespace polycubehex;

namespace
{
void TestSphereCurvature()
{
  for (double r : { 1.0, 0.01, 250.0 })
  {
    const TriangleMesh sphere = testmeshes::Icosphere(4, r);
    const std::vector<Tensor2> forms = SecondFundamentalForms(sphere, VertexNormals(sphere));
    double worst = 0.0;
    for (const Tensor2& form : forms)
    {
      const PrincipalCurvatures k = Principal(form);
      worst = std::max({ worst, std::fabs(k.K1 * r - 1.0), std::fabs(k.K2 * r - 1.0) });
    }
    std::cout << "sphere r = " << r << ": largest relative error of a principal curvature " << worst << "\n";
    CHECK(worst <= 0.02);
  }
}

void TestCylinderCurvature()
{
  const double r = 0.5;
  const TriangleMesh cylinder = testmeshes::Cylinder(64, 40, r, 2.0);
  const std::vector<Tensor2> forms = SecondFundamentalForms(cylinder, VertexNormals(cylinder));
  double worst1 = 0.0, worst2 = 0.0;
  // Rows away from the open ends, where vertex normals are one-sided.
  for (int t = 2 * 64 * 2; t < static_cast<int>(forms.size()) - 2 * 64 * 2; ++t)
  {
    const PrincipalCurvatures k = Principal(forms[t]);
    worst1 = std::max(worst1, std::fabs(k.K1 * r - 1.0));
    worst2 = std::max(worst2, std::fabs(k.K2 * r));
  }
  std::cout << "cylinder: largest error of k1 r " << worst1 << ", of k2 r " << worst2 << "\n";
  CHECK(worst1 <= 0.02);
  CHECK(worst2 <= 0.02);
}

void TestTorusCurvature()
{
  // Torus R = 2, r = 0.5 (RegularTorus): k_tube = 1/r, k_ring = cos v / (R + r cos v) at tube angle v; no
  // weighting is exact here, so this measures the estimator. Errors relative to 1/r.
  const TriangleMesh torus = testmeshes::RegularTorus(160, 60);
  const std::vector<Tensor2> forms = SecondFundamentalForms(torus, VertexNormals(torus));
  double worst = 0.0;
  for (int t = 0; t < torus.NumberOfTriangles(); ++t)
  {
    double c[3] = { 0, 0, 0 };
    for (int v : torus.Triangles[t])
    {
      for (int k = 0; k < 3; ++k)
      {
        c[k] += torus.Points[v][k] / 3.0;
      }
    }
    const double v = std::atan2(c[2], std::hypot(c[0], c[1]) - 2.0);
    const double ring = std::cos(v) / (2.0 + 0.5 * std::cos(v));
    const PrincipalCurvatures k = Principal(forms[t]);
    worst = std::max({ worst, std::fabs(k.K1 - 2.0) / 2.0, std::fabs(k.K2 - ring) / 2.0 });
  }
  std::cout << "torus: largest curvature error " << worst << " of 1/r\n";
  CHECK(worst <= 0.02);
}

void TestUnitSphereSpectrum()
{
  // On the unit sphere B = I: the SLO is the Laplace–Beltrami operator, eigenvalues l(l+1).
  const TriangleMesh sphere = testmeshes::Icosphere(4, 1.0);
  const std::vector<Tensor2> forms = SecondFundamentalForms(sphere, VertexNormals(sphere));
  const SecondaryLaplacian slo = AssembleSecondaryLaplacian(sphere, forms, 1e-3);
  CHECK_EQUAL(slo.ClampedTriangles, 0);
  const EigenPairs pairs = SmallestEigenPairs(slo.Stiffness, slo.Mass, 16);
  CHECK(pairs.Converged);
  if (!pairs.Converged)
  {
    std::cout << pairs.Error << "\n";
    return;
  }
  const double expected[16] = { 0, 2, 2, 2, 6, 6, 6, 6, 6, 12, 12, 12, 12, 12, 12, 12 };
  CHECK_NEAR(pairs.Values[0], 0.0, 1e-8);
  for (int k = 1; k < 16; ++k)
  {
    std::cout << "lambda_" << k << " = " << pairs.Values[k] << " (expected " << expected[k] << ")\n";
    CHECK_NEAR(pairs.Values[k], expected[k], 0.03 * expected[k]);
  }
  // The constant mode, then the residual of every non-trivial pair (the ones the filter returns).
  CHECK_NEAR(pairs.Vectors.col(0).minCoeff() / pairs.Vectors.col(0).maxCoeff(), 1.0, 1e-8);
  for (int k = 1; k < 16; ++k)
  {
    const double residual = RelativeResidual(slo.Stiffness, slo.Mass, pairs, k);
    if (!(residual < 1e-6))
    {
      std::cout << "residual of pair " << k << ": " << residual << "\n";
    }
    CHECK(residual < 1e-6);
  }
  for (int k = 0; k < 16; ++k)
  {
    // M-orthonormal.
    CHECK_NEAR(pairs.Vectors.col(k).dot(slo.Mass.cwiseProduct(pairs.Vectors.col(k))), 1.0, 1e-8);
  }
  // The same as the first fundamental form's Laplace–Beltrami operator on this sphere.
  const SecondaryLaplacian lb = AssembleLaplaceBeltrami(sphere);
  const EigenPairs reference = SmallestEigenPairs(lb.Stiffness, lb.Mass, 10);
  for (int k = 1; k < 10; ++k)
  {
    CHECK_NEAR(pairs.Values[k], reference.Values[k], 0.02 * reference.Values[k]);
  }
}

void TestScaling()
{
  // Sphere of radius r: B = I / r, the II-metric is r times the round metric, eigenvalues l(l+1) / r.
  const TriangleMesh unit = testmeshes::Icosphere(3, 1.0);
  const SecondaryLaplacian s1 = AssembleSecondaryLaplacian(unit, SecondFundamentalForms(unit, VertexNormals(unit)), 1e-3);
  const EigenPairs p1 = SmallestEigenPairs(s1.Stiffness, s1.Mass, 5);
  for (double r : { 0.1, 7.0 })
  {
    const TriangleMesh sphere = testmeshes::Icosphere(3, r);
    const SecondaryLaplacian s = AssembleSecondaryLaplacian(
      sphere, SecondFundamentalForms(sphere, VertexNormals(sphere)), 1e-3 / r);
    const EigenPairs p = SmallestEigenPairs(s.Stiffness, s.Mass, 5);
    for (int k = 1; k < 5; ++k)
    {
      CHECK_NEAR(p.Values[k] * r, p1.Values[k], 1e-6 * p1.Values[k]);
    }
  }
}
} // namespace

int main()
{
  TestSphereCurvature();
  TestCylinderCurvature();
  TestTorusCurvature();
  TestUnitSphereSpectrum();
  TestScaling();
  return testharness::Finish("TestSecondaryLaplacian");
}
