// The skeleton's limbs and branches (PolycubeArms.h) on graphs whose answers follow from their construction.
#include "Polycube/PolycubeArms.h"
#include "TestHarness.h"

using namespace polycubehex;

namespace
{
// A chain of `count` points from `from` in unit steps along `direction`, appended to `g` and joined to point
// `join` (−1: none); each new point gets `radius`. Returns the last point's index.
int AddChain(SkeletonGraph& g, std::vector<double>& radii, int join, const Vec3& from, const Vec3& direction,
  int count, double radius)
{
  int previous = join;
  for (int i = 0; i < count; ++i)
  {
    g.Points.push_back({ from[0] + i * direction[0], from[1] + i * direction[1], from[2] + i * direction[2] });
    radii.push_back(radius);
    const int index = g.NumberOfPoints() - 1;
    if (previous >= 0)
    {
      g.Edges.push_back({ previous, index });
    }
    previous = index;
  }
  return previous;
}

int CountBranches(const std::vector<SkeletonLimb>& limbs)
{
  int count = 0;
  for (const SkeletonLimb& limb : limbs)
  {
    count += limb.IsBranch ? 1 : 0;
  }
  return count;
}

void TestStar()
{
  // A junction with a thick trunk (radius 1, 6 long) and two thin limbs (radius 0.2, 3 long): three limbs, the trunk
  // the body's continuation, the thin ones branches, each measured from the junction.
  SkeletonGraph g;
  std::vector<double> radii;
  AddChain(g, radii, -1, { 0, 0, 0 }, { 1, 0, 0 }, 1, 1.0); // the junction
  AddChain(g, radii, 0, { -1, 0, 0 }, { -1, 0, 0 }, 6, 1.0);
  AddChain(g, radii, 0, { 0, 1, 0 }, { 0, 1, 0 }, 3, 0.2);
  AddChain(g, radii, 0, { 0, -1, 0 }, { 0, -1, 0 }, 3, 0.2);
  const std::vector<SkeletonLimb> limbs = SkeletonLimbs(g, radii);
  CHECK_EQUAL(static_cast<int>(limbs.size()), 3);
  CHECK_EQUAL(CountBranches(limbs), 2);
  for (const SkeletonLimb& limb : limbs)
  {
    CHECK_EQUAL(limb.Points.front(), 0);
    CHECK_NEAR(limb.Base, 1.0, 0.0);
    CHECK_NEAR(limb.ArcLength.back(), static_cast<double>(limb.Points.size() - 1), 1e-12);
    CHECK_EQUAL(limb.IsBranch, limb.Radius < 0.5);
  }
}

void TestEarsOnAPath()
{
  // A path with no junction: an ear (radius 0.1, 4 long), a head (radius 2, 5 points), another ear. Each ear's run
  // stops where the radius more than doubles: two branches, based on the head's first point.
  SkeletonGraph g;
  std::vector<double> radii;
  int last = AddChain(g, radii, -1, { 0, 0, 0 }, { 1, 0, 0 }, 5, 0.1);
  last = AddChain(g, radii, last, { 5, 0, 0 }, { 1, 0, 0 }, 5, 2.0);
  AddChain(g, radii, last, { 10, 0, 0 }, { 1, 0, 0 }, 5, 0.1);
  const std::vector<SkeletonLimb> limbs = SkeletonLimbs(g, radii);
  CHECK_EQUAL(static_cast<int>(limbs.size()), 2);
  CHECK_EQUAL(CountBranches(limbs), 2);
  for (const SkeletonLimb& limb : limbs)
  {
    CHECK_NEAR(limb.Radius, 0.1, 0.0);
    CHECK_NEAR(limb.Base, 2.0, 0.0);
    CHECK_EQUAL(static_cast<int>(limb.Points.size()), 6);
  }
}

void TestTubeAndShortStubs()
{
  // A tube of even radius end to end is no limb (the whole shape); a stub no longer than 2 radii is no branch.
  SkeletonGraph tube;
  std::vector<double> tubeRadii;
  AddChain(tube, tubeRadii, -1, { 0, 0, 0 }, { 1, 0, 0 }, 20, 0.5);
  CHECK(SkeletonLimbs(tube, tubeRadii).empty());

  SkeletonGraph stubs;
  std::vector<double> radii;
  AddChain(stubs, radii, -1, { 0, 0, 0 }, { 1, 0, 0 }, 1, 3.0);
  AddChain(stubs, radii, 0, { -1, 0, 0 }, { -1, 0, 0 }, 10, 3.0);
  AddChain(stubs, radii, 0, { 0, 1, 0 }, { 0, 1, 0 }, 2, 1.0); // 2 long, radius 1: not longer than 2 radii
  AddChain(stubs, radii, 0, { 0, -1, 0 }, { 0, -1, 0 }, 3, 1.0);
  const std::vector<SkeletonLimb> limbs = SkeletonLimbs(stubs, radii);
  CHECK_EQUAL(static_cast<int>(limbs.size()), 3);
  CHECK_EQUAL(CountBranches(limbs), 1);
}

void TestRepeatedEdges()
{
  // Two points joined twice, then a tail: degree 3 and 2 from repeated edges, walked without end before.
  SkeletonGraph g;
  g.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } };
  g.Edges = { { 0, 1 }, { 0, 1 }, { 1, 2 } };
  const std::vector<double> radii{ 1.0, 1.0, 1.0 };
  const std::vector<SkeletonLimb> limbs = SkeletonLimbs(g, radii);
  CHECK(limbs.size() <= 1);
}
} // namespace

int main()
{
  TestStar();
  TestEarsOnAPath();
  TestTubeAndShortStubs();
  TestRepeatedEdges();
  return testharness::Finish("TestPolycubeArms");
}
