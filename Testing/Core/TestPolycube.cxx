// Polycube: a pass whose first fit folds a large part of the surface stops there. On an icosphere whose triangles
// each get a label-space frame of their own at random, labels and edge targets fit together nowhere, and the first
// fit flips about half the triangles (2650 of 5120): the result is invalid, and its reasons say that the fit was
// beyond repair, with a count above twelve times what the patch stage takes. The same sphere in its own frame
// gives a valid polycube: a box, 6 charts and 8 corners, at the stages' reach 1 and 3. A pass stopped after its
// first fit says nothing of the reach (Folds not applicable): more reach cannot change a first fit.
#include "Polycube/Polycube.h"
#include "TestHarness.h"
#include "TestMeshes.h"

#include <algorithm>
#include <random>
#include <string>

using namespace polycubehex;
using testmeshes::Icosphere;

int main()
{
  const TriangleMesh sphere = Icosphere(4);
  const int nt = sphere.NumberOfTriangles();
  const PolycubeResult plain = ConstructPolycube(sphere, {}, {}, PolycubeParameters());
  CHECK(plain.Valid);
  CHECK_EQUAL(plain.NumberOfCharts, 6);
  CHECK_EQUAL(plain.NumberOfCorners, 8);
  CHECK_EQUAL(plain.SearchReach, 1);
  CHECK(plain.Folds == PolycubeResult::FoldReach::NotApplicable);
  PolycubeParameters reaching;
  reaching.SearchReach = 3;
  const PolycubeResult far = ConstructPolycube(sphere, {}, {}, reaching);
  CHECK(far.Valid);
  CHECK_EQUAL(far.NumberOfCorners, 8);
  CHECK_EQUAL(far.SearchReach, 3);

  // Every triangle in a frame of its own, at random: label space no longer fits together anywhere.
  std::mt19937 random(3);
  std::normal_distribution<double> gaussian;
  std::vector<Eigen::Matrix3d> labelSpace(nt);
  for (Eigen::Matrix3d& frame : labelSpace)
  {
    frame = Eigen::Quaterniond(gaussian(random), gaussian(random), gaussian(random), gaussian(random))
              .normalized()
              .toRotationMatrix();
  }
  const PolycubeResult folded = ConstructPolycube(sphere, labelSpace, {}, PolycubeParameters());
  CHECK(!folded.Valid);
  const int hopeless = 12 * std::max(static_cast<int>(0.02 * nt), 100);
  CHECK(folded.FlippedTriangles > hopeless);
  CHECK(folded.FlippedTriangles > nt / 4);
  bool named = false;
  for (const std::string& reason : folded.InvalidReasons)
  {
    named = named || reason.find("the first polycube fit flipped " + std::to_string(folded.FlippedTriangles)) == 0;
  }
  CHECK(named);
  CHECK(folded.Folds == PolycubeResult::FoldReach::NotApplicable);
  return testharness::Finish("TestPolycube");
}
