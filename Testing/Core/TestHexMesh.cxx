// HexMesh: the corner scaled Jacobian and the volume in closed form (cube 1; parallelepiped with angle θ:
// sin θ and sin θ; mirrored: -1), the boundary quads of two hexes (10, outward, none between them), and the
// moving-corner samples: the bits of HexCornerJacobians at construction and after each move, for every corner of
// randomly distorted hexes, each moved many times, some moves inverting the hex.
#include "Hex/HexMesh.h"
#include "TestHarness.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

using namespace polycubehex;

namespace
{
HexMesh Parallelepiped(double theta)
{
  HexMesh mesh;
  const double c = std::cos(theta), s = std::sin(theta);
  for (int z = 0; z < 2; ++z)
  {
    mesh.Points.push_back({ 0.0, 0.0, double(z) });
    mesh.Points.push_back({ 1.0, 0.0, double(z) });
    mesh.Points.push_back({ 1.0 + c, s, double(z) });
    mesh.Points.push_back({ c, s, double(z) });
  }
  mesh.Hexes.push_back({ 0, 1, 2, 3, 4, 5, 6, 7 });
  return mesh;
}
} // namespace

int main()
{
  const double pi = 3.14159265358979323846;
  CHECK_NEAR(HexScaledJacobian(Parallelepiped(pi / 2), 0), 1.0, 1e-14);
  CHECK_NEAR(HexVolume(Parallelepiped(pi / 2), 0), 1.0, 1e-14);
  for (double theta : { pi / 3, pi / 6, 2 * pi / 3 })
  {
    CHECK_NEAR(HexScaledJacobian(Parallelepiped(theta), 0), std::sin(theta), 1e-14);
    CHECK_NEAR(HexVolume(Parallelepiped(theta), 0), std::sin(theta), 1e-14);
  }
  HexMesh mirrored = Parallelepiped(pi / 2);
  for (Vec3& p : mirrored.Points)
  {
    p[2] = -p[2];
  }
  CHECK_NEAR(HexScaledJacobian(mirrored, 0), -1.0, 1e-14);
  CHECK_NEAR(HexVolume(mirrored, 0), -1.0, 1e-14);

  // Two unit cubes side by side along x.
  HexMesh two;
  for (int z = 0; z < 2; ++z)
  {
    for (int y = 0; y < 2; ++y)
    {
      for (int x = 0; x < 3; ++x)
      {
        two.Points.push_back({ double(x), double(y), double(z) });
      }
    }
  }
  auto id = [](int x, int y, int z) { return x + 3 * (y + 2 * z); };
  for (int x = 0; x < 2; ++x)
  {
    two.Hexes.push_back({ id(x, 0, 0), id(x + 1, 0, 0), id(x + 1, 1, 0), id(x, 1, 0), id(x, 0, 1), id(x + 1, 0, 1),
      id(x + 1, 1, 1), id(x, 1, 1) });
  }
  std::vector<int> hexOfQuad;
  const std::vector<Quad> quads = BoundaryQuads(two, &hexOfQuad);
  CHECK_EQUAL(quads.size(), size_t(10));
  CHECK_EQUAL(hexOfQuad.size(), size_t(10));
  const Eigen::Vector3d centre(1.0, 0.5, 0.5);
  for (const Quad& q : quads)
  {
    auto p = [&](int k) { return Eigen::Vector3d(two.Points[q[k]][0], two.Points[q[k]][1], two.Points[q[k]][2]); };
    const Eigen::Vector3d normal = (p(1) - p(0)).cross(p(3) - p(0));
    const Eigen::Vector3d middle = (p(0) + p(1) + p(2) + p(3)) / 4.0;
    CHECK(normal.dot(middle - centre) > 0.0); // outward
    CHECK(!(middle[0] == 1.0)); // the shared face x = 1 is not a boundary quad
  }
  CHECK_EQUAL(VertexHexes(two).RowSize(id(1, 0, 0)), 2);
  CHECK_EQUAL(HexVertexNeighbors(two).RowSize(id(1, 0, 0)), 4);

  // MovingCornerJacobians against HexCornerJacobians, compared bit for bit (memcmp: -0.0 and 0.0 differ too).
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), far(-1.5, 1.5);
  int compared = 0, mismatches = 0, negative = 0;
  for (int trial = 0; trial < 50; ++trial)
  {
    HexMesh hex = Parallelepiped(pi / 2);
    for (Vec3& p : hex.Points)
    {
      for (double& x : p)
      {
        x += jitter(random);
      }
    }
    for (int corner = 0; corner < 8; ++corner)
    {
      double atStart[HexJacobianSamples], expectedAtStart[HexJacobianSamples];
      MovingCornerJacobians moving(hex, 0, corner, atStart);
      HexCornerJacobians(hex, 0, expectedAtStart);
      mismatches += std::memcmp(expectedAtStart, atStart, sizeof(atStart)) != 0 ? 1 : 0;
      ++compared;
      const Vec3 start = hex.Points[corner];
      for (int move = 0; move < 20; ++move)
      {
        for (int c = 0; c < 3; ++c)
        {
          hex.Points[corner][c] = start[c] + (move % 4 == 3 ? far(random) : jitter(random));
        }
        double expected[HexJacobianSamples], actual[HexJacobianSamples];
        HexCornerJacobians(hex, 0, expected);
        moving.Evaluate(hex, actual);
        mismatches += std::memcmp(expected, actual, sizeof(expected)) != 0 ? 1 : 0;
        negative += *std::min_element(expected, expected + HexJacobianSamples) <= 0.0 ? 1 : 0;
        ++compared;
      }
      hex.Points[corner] = start;
    }
  }
  CHECK_EQUAL(compared, 50 * 8 * 21);
  CHECK_EQUAL(mismatches, 0);
  CHECK(negative > 0); // inverted samples were among those compared
  return testharness::Finish("TestHexMesh");
}
