#include "Segmentation/SecondaryLaplacian.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace polycubehex
{

namespace
{
// The metric B̂ of triangle t in its frame: clamped absolute principal curvatures, same principal directions.
Eigen::Matrix2d ClampedMetric(const Tensor2& form, double floor, bool& clamped)
{
  const PrincipalCurvatures k = Principal(form);
  const double k1 = std::max(std::fabs(k.K1), floor);
  const double k2 = std::max(std::fabs(k.K2), floor);
  clamped = std::fabs(k.K1) < floor || std::fabs(k.K2) < floor;
  Eigen::Matrix2d rotation;
  rotation << std::cos(k.Angle), -std::sin(k.Angle), std::sin(k.Angle), std::cos(k.Angle);
  return rotation * Eigen::Vector2d(k1, k2).asDiagonal() * rotation.transpose();
}

template <class MetricOfTriangle>
SecondaryLaplacian Assemble(const TriangleMesh& mesh, MetricOfTriangle metricOf)
{
  const int n = mesh.NumberOfPoints();
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(9 * static_cast<size_t>(mesh.NumberOfTriangles()));
  SecondaryLaplacian result;
  result.Mass = Eigen::VectorXd::Zero(n);
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const Triangle& tri = mesh.Triangles[t];
    const TriangleFrame frame = ComputeTriangleFrame(mesh, t);
    // 2D coordinates of the corners in the frame (U, V).
    Eigen::Vector2d q[3];
    for (int k = 0; k < 3; ++k)
    {
      double d[3];
      for (int c = 0; c < 3; ++c)
      {
        d[c] = mesh.Points[tri[k]][c] - mesh.Points[tri[0]][c];
      }
      q[k] = Eigen::Vector2d(d[0] * frame.U[0] + d[1] * frame.U[1] + d[2] * frame.U[2],
        d[0] * frame.V[0] + d[1] * frame.V[1] + d[2] * frame.V[2]);
    }
    const double twiceArea = (q[1] - q[0]).x() * (q[2] - q[0]).y() - (q[1] - q[0]).y() * (q[2] - q[0]).x();
    const double area = 0.5 * twiceArea;
    // ∇φ_k is the edge opposite k turned by +90°, over twice the area.
    Eigen::Vector2d gradient[3];
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector2d e = q[(k + 2) % 3] - q[(k + 1) % 3];
      gradient[k] = Eigen::Vector2d(-e.y(), e.x()) / twiceArea;
    }
    bool clamped = false;
    const Eigen::Matrix2d metric = metricOf(t, clamped);
    result.ClampedTriangles += clamped ? 1 : 0;
    const double volume = std::sqrt(metric.determinant());
    const Eigen::Matrix2d inverse = metric.inverse();
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        triplets.emplace_back(tri[i], tri[j], area * volume * gradient[i].dot(inverse * gradient[j]));
      }
      result.Mass[tri[i]] += volume * area / 3.0;
    }
  }
  result.Stiffness.resize(n, n);
  result.Stiffness.setFromTriplets(triplets.begin(), triplets.end());
  return result;
}
} // namespace

SecondaryLaplacian AssembleSecondaryLaplacian(
  const TriangleMesh& mesh, const std::vector<Tensor2>& forms, double curvatureFloor)
{
  return Assemble(mesh, [&](int t, bool& clamped) { return ClampedMetric(forms[t], curvatureFloor, clamped); });
}

SecondaryLaplacian AssembleLaplaceBeltrami(const TriangleMesh& mesh)
{
  return Assemble(mesh, [](int, bool& clamped) {
    clamped = false;
    return Eigen::Matrix2d::Identity().eval();
  });
}

} // namespace polycubehex
