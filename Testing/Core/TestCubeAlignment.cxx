// CubeAlignment: a box of extents 3 × 2 × 1, rotated, gets back its own axes — the energy 1 (every normal along
// an axis; 1 is the maximum), the frame times the rotation a diagonal of signs (the axes in the order of the
// extents, x longest) — while the identity scores below 1 on the rotated box; an axis-aligned box keeps the world's
// axes.
#include "Polycube/CubeAlignment.h"
#include "TestHarness.h"

#include <cmath>

using namespace polycubehex;

namespace
{
// A closed box [0, a] × [0, b] × [0, c], two outward triangles per face, its points turned by `rotation`.
TriangleMesh Box(double a, double b, double c, const Eigen::Matrix3d& rotation)
{
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i)
  {
    const Eigen::Vector3d p = rotation * Eigen::Vector3d((i & 1) ? a : 0.0, (i & 2) ? b : 0.0, (i & 4) ? c : 0.0);
    mesh.Points.push_back({ p[0], p[1], p[2] });
  }
  const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 },
    { 1, 3, 7, 5 } };
  for (const auto& q : quads)
  {
    mesh.Triangles.push_back({ q[0], q[1], q[2] });
    mesh.Triangles.push_back({ q[0], q[2], q[3] });
  }
  return mesh;
}
} // namespace

int main()
{
  const Eigen::Matrix3d none = Eigen::Matrix3d::Identity();
  {
    const TriangleMesh box = Box(3.0, 2.0, 1.0, none);
    CHECK(SignedVolume(box) > 0.0); // outward
    CHECK_NEAR(CubeAlignmentEnergy(box, none), 1.0, 1e-12);
    const Eigen::Matrix3d frame = CubeAlignedFrame(box);
    CHECK_NEAR(frame.cwiseAbs().diagonal().sum(), 3.0, 1e-9);
  }
  const Eigen::Matrix3d rotations[] = {
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix(),
    Eigen::AngleAxisd(2.9, Eigen::Vector3d(-0.4, 0.1, 0.9).normalized()).toRotationMatrix(),
    Eigen::AngleAxisd(0.2, Eigen::Vector3d(0.0, 1.0, 0.0)).toRotationMatrix(),
  };
  for (const Eigen::Matrix3d& rotation : rotations)
  {
    const TriangleMesh box = Box(3.0, 2.0, 1.0, rotation);
    CHECK(CubeAlignmentEnergy(box, none) < 0.99);
    const Eigen::Matrix3d frame = CubeAlignedFrame(box);
    CHECK_NEAR((frame * frame.transpose() - none).norm(), 0.0, 1e-9);
    CHECK_NEAR(frame.determinant(), 1.0, 1e-9);
    CHECK_NEAR(CubeAlignmentEnergy(box, frame), 1.0, 1e-9);
    // frame · rotation takes the box's own axes to the world's in the order of their extents: a diagonal of ±1.
    const Eigen::Matrix3d back = frame * rotation;
    CHECK_NEAR(back.cwiseAbs().diagonal().sum(), 3.0, 1e-6);
  }
  return testharness::Finish("TestCubeAlignment");
}
