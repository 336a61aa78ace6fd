// The smoothing's scaled Jacobian (Filters/Core/Hex/HexMesh.h) against Verdict's, which the filter reports: on
// random distortions of a cube, from mild to inverted, the two agree; and on a hex from a real mesh (the
// rocker arm's, rescaled: two top edges collapsed to a wedge) every corner is positive and only the centre
// sample sees the fold.
#include "Hex/HexMesh.h"

#include <vtkHexahedron.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkPoints.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

int main()
{
  std::mt19937 random(20261213);
  int failures = 0, inverted = 0;
  const int cases = 2000;
  for (int i = 0; i < cases; ++i)
  {
    const double amplitude = 0.05 + 0.6 * i / cases;
    std::uniform_real_distribution<double> noise(-amplitude, amplitude);
    polycubehex::HexMesh mesh;
    vtkNew<vtkHexahedron> hex;
    for (int c = 0; c < 8; ++c)
    {
      const double unit[3] = { double((c == 1 || c == 2 || c == 5 || c == 6) ? 1 : 0),
        double((c == 2 || c == 3 || c == 6 || c == 7) ? 1 : 0), double(c >= 4 ? 1 : 0) };
      polycubehex::Vec3 p{ unit[0] + noise(random), unit[1] + noise(random), unit[2] + noise(random) };
      mesh.Points.push_back(p);
      hex->GetPointIds()->SetId(c, c);
      hex->GetPoints()->SetPoint(c, p.data());
    }
    mesh.Hexes.push_back({ 0, 1, 2, 3, 4, 5, 6, 7 });
    const double ours = polycubehex::HexScaledJacobian(mesh, 0);
    const double verdict = vtkMeshQuality::HexScaledJacobian(hex);
    inverted += verdict <= 0.0 ? 1 : 0;
    if (!(std::abs(ours - verdict) <= 1e-12))
    {
      std::printf("case %d: ours %.15g, Verdict %.15g\n", i, ours, verdict);
      ++failures;
    }
  }
  std::printf("%d random cases, %d inverted, %d mismatches\n", cases, inverted, failures);
  if (inverted == 0)
  {
    std::printf("the random cases missed inversion\n");
    ++failures;
  }

  const double wedge[8][3] = { { 0.0, 0.0, 0.0 }, { 0.273, -0.012, -0.962 }, { -0.185, 1.259, -0.427 },
    { -0.565, 2.619, -0.792 }, { 0.508, 0.121, 0.587 }, { 0.517, 0.124, 0.581 }, { -1.043, 1.394, 0.478 },
    { -1.053, 1.39, 0.474 } };
  polycubehex::HexMesh mesh;
  vtkNew<vtkHexahedron> hex;
  for (int c = 0; c < 8; ++c)
  {
    mesh.Points.push_back({ wedge[c][0], wedge[c][1], wedge[c][2] });
    hex->GetPointIds()->SetId(c, c);
    hex->GetPoints()->SetPoint(c, wedge[c]);
  }
  mesh.Hexes.push_back({ 0, 1, 2, 3, 4, 5, 6, 7 });
  double samples[polycubehex::HexJacobianSamples];
  polycubehex::HexCornerJacobians(mesh, 0, samples);
  const double corners = *std::min_element(samples, samples + 8);
  const double ours = polycubehex::HexScaledJacobian(mesh, 0), verdict = vtkMeshQuality::HexScaledJacobian(hex);
  std::printf("wedge: corners >= %.4f, centre %.4f, ours %.6f, Verdict %.6f\n", corners, samples[8], ours, verdict);
  if (!(corners > 0.0 && samples[8] < 0.0 && std::abs(ours - verdict) <= 1e-12))
  {
    ++failures;
  }
  return failures == 0 ? 0 : 1;
}
