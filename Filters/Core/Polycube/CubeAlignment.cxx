#include "Polycube/CubeAlignment.h"

#include "Mesh/Curvature.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace polycubehex
{

namespace
{
constexpr double Pi = 3.14159265358979323846;

// Σ_T A_T n⊗n⊗n⊗n over the unit normals, and Σ_T A_T.
struct NormalMoments
{
  double M[3][3][3][3] = {};
  double Area = 0.0;

  explicit NormalMoments(const TriangleMesh& mesh)
  {
    const std::vector<Vec3> normals = TriangleNormals(mesh);
    for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
    {
      const double area = TriangleArea(mesh, t);
      if (!(area > 0.0))
      {
        continue;
      }
      const Vec3& n = normals[t];
      this->Area += area;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k)
            for (int l = 0; l < 3; ++l)
              this->M[i][j][k][l] += area * n[i] * n[j] * n[k] * n[l];
    }
  }

  // Σ_T A_T (p·n)(q·n)³.
  double Contract(const Eigen::Vector3d& p, const Eigen::Vector3d& q) const
  {
    double sum = 0.0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < 3; ++l)
            sum += this->M[i][j][k][l] * p[i] * q[j] * q[k] * q[l];
    return sum;
  }

  double Energy(const Eigen::Matrix3d& r) const
  {
    double e = 0.0;
    for (int d = 0; d < 3; ++d)
    {
      e += this->Contract(r.row(d).transpose(), r.row(d).transpose());
    }
    return e / this->Area;
  }

  // dE/dw for the rotation exp([w]×) R: with m = R n and g_d = 4 m_d³, Σ A (m × g), from K_ij = Σ A m_i m_j³.
  Eigen::Vector3d Gradient(const Eigen::Matrix3d& r) const
  {
    Eigen::Matrix3d k;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        k(i, j) = this->Contract(r.row(i).transpose(), r.row(j).transpose());
      }
    }
    return 4.0 / this->Area * Eigen::Vector3d(k(1, 2) - k(2, 1), k(2, 0) - k(0, 2), k(0, 1) - k(1, 0));
  }
};

// Gradient ascent on the rotation, the step growing after a gain and halving after a loss.
Eigen::Matrix3d Climb(const NormalMoments& moments, Eigen::Matrix3d r)
{
  double energy = moments.Energy(r);
  double step = 0.1;
  for (int iteration = 0; iteration < 500 && step > 1e-9; ++iteration)
  {
    const Eigen::Vector3d g = moments.Gradient(r);
    const double norm = g.norm();
    if (!(norm > 1e-14))
    {
      break;
    }
    const Eigen::Matrix3d next = Eigen::AngleAxisd(step, g / norm).toRotationMatrix() * r;
    const double nextEnergy = moments.Energy(next);
    if (nextEnergy > energy)
    {
      r = next;
      energy = nextEnergy;
      step *= 1.2;
    }
    else
    {
      step *= 0.5;
    }
  }
  return r;
}
} // namespace

double CubeAlignmentEnergy(const TriangleMesh& mesh, const Eigen::Matrix3d& rotation)
{
  const NormalMoments moments(mesh);
  return moments.Area > 0.0 ? moments.Energy(rotation) : 0.0;
}

Eigen::Matrix3d CubeAlignedFrame(const TriangleMesh& mesh)
{
  const NormalMoments moments(mesh);
  if (!(moments.Area > 0.0))
  {
    return Eigen::Matrix3d::Identity();
  }
  // Starts: Euler angles (z, y, z) on a 30° grid; the cube's symmetries make 90° a full turn for the first and
  // last angle, and the best of the climbs is kept (the first on a tie).
  Eigen::Matrix3d best = Eigen::Matrix3d::Identity();
  double bestEnergy = -1.0;
  for (int a = 0; a < 3; ++a)
  {
    for (int b = 0; b < 3; ++b)
    {
      for (int c = 0; c < 3; ++c)
      {
        const Eigen::Matrix3d start = (Eigen::AngleAxisd(a * Pi / 6, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(b * Pi / 6, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(c * Pi / 6, Eigen::Vector3d::UnitZ()))
                                        .toRotationMatrix();
        const Eigen::Matrix3d r = Climb(moments, start);
        const double e = moments.Energy(r);
        if (e > bestEnergy + 1e-12)
        {
          best = r;
          bestEnergy = e;
        }
      }
    }
  }
  // The canonical one of the 24 equivalent frames: axes by decreasing extent of the vertices, the first two
  // towards their positive third moment, the third completing a right-handed frame.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Vec3& p : mesh.Points)
  {
    centroid += Eigen::Vector3d(p.data()) / static_cast<double>(mesh.Points.size());
  }
  std::array<double, 3> second{}, third{};
  for (const Vec3& p : mesh.Points)
  {
    const Eigen::Vector3d q = best * (Eigen::Vector3d(p.data()) - centroid);
    for (int d = 0; d < 3; ++d)
    {
      second[d] += q[d] * q[d];
      third[d] += q[d] * q[d] * q[d];
    }
  }
  std::array<int, 3> order{ 0, 1, 2 };
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return second[x] > second[y]; });
  Eigen::Matrix3d frame;
  for (int k = 0; k < 2; ++k)
  {
    frame.row(k) = (third[order[k]] < 0.0 ? -1.0 : 1.0) * best.row(order[k]);
  }
  frame.row(2) = frame.row(0).cross(frame.row(1));
  return frame;
}

} // namespace polycubehex
