// vtkGHBECVTPolycube on the Data models: charts, corners and validity with known answers, the paper's
// HBECVT / gHBECVT comparison on the parabola (also after rigid motions and scalings), λ, a finer mesh that needs
// more reach, a noisy surface that needs smoothing, a CAD
// tessellation that needs refining, determinism, errors.
#include "FilterTesting.h"
#include "vtkCurveSkeleton.h"
#include "vtkGHBECVTPolycube.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkLoopSubdivisionFilter.h>
#include <vtkMath.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTriangle.h>

#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <set>

namespace
{
struct Polycube
{
  int Charts = -1, Corners = -1, Valid = -1, Flipped = -1, CVTCorners = -1;
  std::vector<int> Labels;
  vtkSmartPointer<vtkPolyData> Labeled, Surface;
};

int Field(vtkPolyData* data, const char* name)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a ? static_cast<int>(a->GetTuple1(0)) : -1;
}

Polycube Build(vtkPolyData* input, bool skeleton, double lambda = 0.4, int searchReach = 1)
{
  vtkNew<vtkGHBECVTPolycube> filter;
  filter->SetInputData(input);
  filter->SetUseCurveSkeleton(skeleton);
  filter->SetLambda(lambda);
  filter->SetSearchReach(searchReach);
  filter->Update();
  Polycube p;
  p.Labeled = filter->GetOutput(0);
  p.Surface = filter->GetOutput(1);
  p.Charts = Field(p.Labeled, "NumberOfCharts");
  p.Corners = Field(p.Labeled, "NumberOfCorners");
  p.Valid = Field(p.Labeled, "PolycubeValid");
  p.Flipped = Field(p.Labeled, "FlippedTriangles");
  p.CVTCorners = Field(p.Labeled, "CVTNumberOfCorners");
  if (vtkDataArray* labels = p.Labeled->GetCellData()->GetArray("PolycubeLabel"))
  {
    for (vtkIdType t = 0; t < labels->GetNumberOfTuples(); ++t)
    {
      p.Labels.push_back(static_cast<int>(labels->GetTuple1(t)));
    }
  }
  return p;
}

vtkSmartPointer<vtkPolyData> Transformed(vtkPolyData* input, const std::function<void(vtkTransform*)>& make)
{
  vtkNew<vtkTransform> transform;
  make(transform);
  vtkNew<vtkTransformPolyDataFilter> filter;
  filter->SetInputData(input);
  filter->SetTransform(transform);
  filter->Update();
  return filter->GetOutput();
}

// Deterministic random rotations (raw mt19937 output).
void RandomRotation(std::mt19937& random, vtkTransform* transform)
{
  const double u = random() / 4294967296.0, v = random() / 4294967296.0, w = random() / 4294967296.0;
  transform->RotateWXYZ(360.0 * u, std::cos(2 * vtkMath::Pi() * v), std::sin(2 * vtkMath::Pi() * v), 2.0 * w - 1.0);
}

// Every polycube vertex on one of the six faces of its bounding box: the polycube is a single box.
bool IsSingleBox(vtkPolyData* surface)
{
  double b[6];
  surface->GetBounds(b);
  const double tolerance = 1e-6 * std::sqrt(surface->GetLength() * surface->GetLength());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    bool onFace = false;
    for (int c = 0; c < 3; ++c)
    {
      onFace = onFace || std::fabs(p[c] - b[2 * c]) < tolerance || std::fabs(p[c] - b[2 * c + 1]) < tolerance;
    }
    if (!onFace)
    {
      return false;
    }
  }
  return true;
}

// The same points, to the bit.
bool SamePoints(vtkPolyData* a, vtkPolyData* b)
{
  bool same = a->GetNumberOfPoints() == b->GetNumberOfPoints();
  for (vtkIdType p = 0; same && p < a->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    a->GetPoint(p, x);
    b->GetPoint(p, y);
    same = x[0] == y[0] && x[1] == y[1] && x[2] == y[2];
  }
  return same;
}

void Expect(const Polycube& p, const std::string& what, int charts, int corners)
{
  std::cout << what << ": " << p.Charts << " charts, " << p.Corners << " corners, valid " << p.Valid << ", "
            << p.Flipped << " flipped\n";
  CHECK_EQUAL(p.Charts, charts);
  CHECK_EQUAL(p.Corners, corners);
  CHECK_EQUAL(p.Valid, 1);
  CHECK_EQUAL(p.Flipped, 0);
}

void TestBoxes(const std::string& data)
{
  std::mt19937 random(2026);
  auto box = filtertesting::ReadSurface(data + "/box.vtp");
  auto lBlock = filtertesting::ReadSurface(data + "/l_block.vtp");
  Expect(Build(box, true), "box", 6, 8);
  Expect(Build(box, false), "box, HBECVT", 6, 8);
  Expect(Build(lBlock, true), "l_block", 8, 12);
  Expect(Build(lBlock, false), "l_block, HBECVT", 8, 12);
  for (int k = 0; k < 2; ++k)
  {
    Expect(Build(Transformed(box, [&](vtkTransform* t) { RandomRotation(random, t); }), true), "rotated box", 6, 8);
    Expect(Build(Transformed(lBlock, [&](vtkTransform* t) { RandomRotation(random, t); }), true), "rotated l_block", 8, 12);
  }
}

void TestParabola(const std::string& data)
{
  auto parabola = filtertesting::ReadSurface(data + "/parabola.vtp");
  // HBECVT labels in world axes: the bent tube becomes a U-shaped prism, 16 corners or more.
  const Polycube hbecvt = Build(parabola, false);
  std::cout << "parabola, HBECVT: " << hbecvt.CVTCorners << " corners of the CVT labeling, " << hbecvt.Corners
            << " after repair\n";
  CHECK(hbecvt.CVTCorners >= 16);
  CHECK(hbecvt.Corners >= 16);
  CHECK_EQUAL(hbecvt.Valid, 1); // a valid U-shaped polycube, just not the compact one
  // gHBECVT straightens it: one box.
  const Polycube ghbecvt = Build(parabola, true);
  Expect(ghbecvt, "parabola, gHBECVT", 6, 8);
  CHECK(IsSingleBox(ghbecvt.Surface));
  // Insensitive to pose and scale.
  std::mt19937 random(7);
  for (int k = 0; k < 5; ++k)
  {
    auto moved = Transformed(parabola, [&](vtkTransform* t) {
      t->Translate(10.0 * (random() / 4294967296.0 - 0.5), 3.0, -2.0);
      RandomRotation(random, t);
    });
    const Polycube p = Build(moved, true);
    Expect(p, "parabola, gHBECVT, rigid motion " + std::to_string(k + 1), 6, 8);
    CHECK(IsSingleBox(p.Surface));
  }
  for (double scale : { 1e-3, 1e3 })
  {
    const Polycube p = Build(Transformed(parabola, [&](vtkTransform* t) { t->Scale(scale, scale, scale); }), true);
    Expect(p, "parabola, gHBECVT, scaled by " + std::to_string(scale), 6, 8);
  }
}

void TestTorus(const std::string& data)
{
  // A polycube of a torus is a square ring: 4 outer and 4 inner walls, top and bottom; its skeleton is a cycle,
  // around which the labeling must turn by quarter turns.
  auto torus = filtertesting::ReadSurface(data + "/torus.vtp");
  Expect(Build(torus, true), "torus", 10, 16);
}

void TestJunctions(const std::string& data)
{
  // Three arms in a plane: the simplest polycube is a T-shaped prism, 2 T-shaped faces and 8 walls, 16 corners.
  // Its faces are not convex: the fit folds triangles at the concave corners until the untangling unfolds them.
  Expect(Build(filtertesting::ReadSurface(data + "/t_junction.vtp"), true), "t_junction", 10, 16);
  Expect(Build(filtertesting::ReadSurface(data + "/y_tubes.vtp"), true), "y_tubes", 10, 16);
}

void TestArms(const std::string& data)
{
  // Protrusions and their arms (PolycubeArms.h). Branches by construction: the T and the Y have a stem and two arms
  // beside the body's continuation, the eared sphere two ears on a skeleton without a junction, the quadruped four
  // legs (radii 0.12 down to 0.045) under its body. Each of the T's, the Y's and the sphere's branches has a
  // polycube arm: the chart at its tip lies on it. Without the skeleton neither is measured (−1).
  struct Case
  {
    const char* Name;
    int Branches;
    bool AllArms;
  };
  for (const Case& c : { Case{ "t_junction", 2, true }, Case{ "y_tubes", 2, true }, Case{ "eared_sphere", 2, true },
         Case{ "quadruped", 4, false }, Case{ "parabola", 0, true }, Case{ "torus", 0, true } })
  {
    const Polycube p = Build(filtertesting::ReadSurface(data + "/" + c.Name + ".vtp"), true);
    const int branches = Field(p.Labeled, "NumberOfBranches"), arms = Field(p.Labeled, "NumberOfArms");
    std::cout << c.Name << ": " << arms << " arms of " << branches << " branches, valid " << p.Valid << "\n";
    CHECK_EQUAL(p.Valid, 1);
    CHECK_EQUAL(branches, c.Branches);
    CHECK(arms >= 0 && arms <= branches);
    if (c.AllArms)
    {
      CHECK_EQUAL(arms, branches);
    }
  }
  const Polycube world = Build(filtertesting::ReadSurface(data + "/t_junction.vtp"), false);
  CHECK_EQUAL(Field(world.Labeled, "NumberOfBranches"), -1);
  CHECK_EQUAL(Field(world.Labeled, "NumberOfArms"), -1);
}

void TestFineMesh(const std::string& data)
{
  // The Y tubes Loop-subdivided twice (64,000 triangles), in world axes. The stages count in vertex rings, and the
  // same folds now span twice the rings and four times the triangles: at the first reach the patch stage leaves
  // more than the trials take on, and the surface's own poses would not change that. With twice the reach the
  // first pass is valid, in the input's axes. Starting at reach 2 gives the same polycube to the bit.
  auto tubes = filtertesting::ReadSurface(data + "/y_tubes.vtp");
  const Polycube coarse = Build(tubes, false);
  CHECK_EQUAL(coarse.Valid, 1);
  CHECK_EQUAL(Field(coarse.Labeled, "SearchReach"), 1);
  vtkNew<vtkLoopSubdivisionFilter> subdivision;
  subdivision->SetInputData(tubes);
  subdivision->SetNumberOfSubdivisions(2);
  subdivision->Update();
  vtkPolyData* fine = subdivision->GetOutput();
  CHECK_EQUAL(fine->GetNumberOfCells(), 16 * tubes->GetNumberOfCells());
  Polycube results[2];
  for (int start : { 1, 2 })
  {
    const Polycube& p = results[start - 1] = Build(fine, false, 0.4, start);
    Expect(p, "y_tubes Loop-subdivided twice, HBECVT, starting at reach " + std::to_string(start), 8, 12);
    CHECK_EQUAL(Field(p.Labeled, "SearchReach"), 2);
    vtkDataArray* frame = p.Labeled->GetFieldData()->GetArray("PolycubeFrame");
    CHECK(frame->GetTuple1(0) == 1.0 && frame->GetTuple1(4) == 1.0 && frame->GetTuple1(8) == 1.0);
  }
  CHECK(results[0].Labels == results[1].Labels);
  CHECK(SamePoints(results[0].Surface, results[1].Surface));
}

void TestNoise(const std::string& data)
{
  // The parabola with every vertex moved along its normal by uniform noise of RMS half its mean edge length. Its
  // normals are then too noisy for any pass, pose or reach: the polycube comes from the copy smoothed by 10 λ|μ
  // iterations, the first of the fallback's, valid with no flipped triangle. The outputs keep the noisy input's
  // points. (Its charts and corners depend on the noise drawn: 8 and 12 here, the clean parabola's 6 and 8 with
  // another draw.)
  auto parabola = filtertesting::ReadSurface(data + "/parabola.vtp");
  vtkSmartPointer<vtkPolyData> noisy = filtertesting::NoisyAlongNormals(parabola, 0.5, 7);
  const Polycube p = Build(noisy, true);
  std::cout << "parabola with noise of half an edge: " << p.Charts << " charts, " << p.Corners << " corners, valid "
            << p.Valid << ", smoothed by " << Field(p.Labeled, "SmoothingIterations") << "\n";
  CHECK_EQUAL(p.Valid, 1);
  CHECK_EQUAL(p.Flipped, 0);
  CHECK_EQUAL(Field(p.Labeled, "SmoothingIterations"), 10);
  CHECK(SamePoints(p.Labeled, noisy));
  CHECK_EQUAL(Field(Build(parabola, true).Labeled, "SmoothingIterations"), 0);
}

void TestCADCone()
{
  // vtkConeSource (32 sides): no normal is near the apex's direction, +x (the side's lie 68° from it). The CVT's +x
  // generator strays onto the side, so the filter labels again without it, and the apex gets its cap: a valid
  // box whose +x face is at the apex and whose −x face is the base.
  vtkSmartPointer<vtkPolyData> cone = filtertesting::CADCone(32);
  vtkNew<vtkGHBECVTPolycube> filter;
  filter->SetInputData(cone);
  filter->Update();
  vtkPolyData* labeled = filter->GetOutput(0);
  std::cout << "CAD cone: " << Field(labeled, "NumberOfCharts") << " charts, " << Field(labeled, "NumberOfCorners")
            << " corners, valid " << Field(labeled, "PolycubeValid") << "\n";
  CHECK_EQUAL(Field(labeled, "PolycubeValid"), 1);
  CHECK_EQUAL(Field(labeled, "NumberOfCharts"), 6);
  CHECK_EQUAL(Field(labeled, "NumberOfCorners"), 8);
  vtkDataArray* labels = labeled->GetCellData()->GetArray("PolycubeLabel");
  CHECK(labels != nullptr);
  if (!labels)
  {
    return;
  }
  vtkNew<vtkIdList> ids;
  int apexCells = 0, apexCap = 0, baseCells = 0, baseLabel = 0;
  for (vtkIdType c = 0; c < labeled->GetNumberOfCells(); ++c)
  {
    labeled->GetCellPoints(c, ids);
    bool apex = false, base = true;
    for (vtkIdType k = 0; k < 3; ++k)
    {
      const double x = labeled->GetPoint(ids->GetId(k))[0];
      apex = apex || x == 1.0;
      base = base && x == -1.0;
    }
    const int label = static_cast<int>(labels->GetTuple1(c));
    apexCells += apex;
    apexCap += apex && label == 0;
    baseCells += base;
    baseLabel += base && label == 1;
  }
  CHECK(apexCells > 0);
  CHECK_EQUAL(apexCap, apexCells);
  CHECK(baseCells > 0);
  CHECK_EQUAL(baseLabel, baseCells);
}

void TestExtrudedLBracket()
{
  // An L profile extruded by vtkLinearExtrusionFilter: its caps face against its sides, which the input check turns
  // back without loss (a warning); the polycube is the L prism's, 8 charts and 12 corners.
  vtkNew<vtkGHBECVTPolycube> filter;
  filter->SetInputData(filtertesting::ExtrudedLBracket());
  vtkNew<filtertesting::MessageCatcher> messages;
  messages->Watch(filter);
  filter->Update();
  vtkPolyData* labeled = filter->GetOutput(0);
  std::cout << "extruded L: " << Field(labeled, "NumberOfCharts") << " charts, " << Field(labeled, "NumberOfCorners")
            << " corners, valid " << Field(labeled, "PolycubeValid") << "\n";
  CHECK(messages->WarningMentions("oriented against their neighbours"));
  CHECK(messages->Errors.empty());
  CHECK_EQUAL(Field(labeled, "PolycubeValid"), 1);
  CHECK_EQUAL(Field(labeled, "NumberOfCharts"), 8);
  CHECK_EQUAL(Field(labeled, "NumberOfCorners"), 12);
}

void TestCADTessellation()
{
  // vtkCylinderSource (48 sides, capped, triangulated: 188 triangles, every vertex on a rim): one triangle's
  // two-ring covers 54% of the area, above MaximumRingArea (10%), so the filter refines it without loss and
  // warns. The refined surface carries the input's arrays: a linear point field (x) is interpolated exactly, an
  // integer one (the point's index) is copied from an input point (the input's points keep their indices), and
  // cell data from
  // the input triangle each new one lies in, in that triangle's plane. The polycube is a valid box. With
  // MaximumRingArea 1 the input's triangles are kept.
  vtkSmartPointer<vtkPolyData> cylinder = filtertesting::CADCylinder(48);
  const vtkIdType inputPoints = cylinder->GetNumberOfPoints(), inputCells = cylinder->GetNumberOfCells();
  vtkNew<vtkDoubleArray> x;
  x->SetName("X");
  vtkNew<vtkIntArray> pointIndex;
  pointIndex->SetName("PointIndex");
  for (vtkIdType i = 0; i < inputPoints; ++i)
  {
    x->InsertNextValue(cylinder->GetPoint(i)[0]);
    pointIndex->InsertNextValue(static_cast<int>(i));
  }
  cylinder->GetPointData()->AddArray(x);
  cylinder->GetPointData()->AddArray(pointIndex);
  vtkNew<vtkIntArray> cellIndex;
  cellIndex->SetName("CellIndex");
  for (vtkIdType c = 0; c < inputCells; ++c)
  {
    cellIndex->InsertNextValue(static_cast<int>(c));
  }
  cylinder->GetCellData()->AddArray(cellIndex);

  vtkNew<vtkGHBECVTPolycube> filter;
  filter->SetInputData(cylinder);
  vtkNew<filtertesting::MessageCatcher> messages;
  messages->Watch(filter);
  filter->Update();
  vtkPolyData* labeled = filter->GetOutput(0);
  std::cout << "CAD cylinder: " << inputCells << " triangles refined in " << Field(labeled, "RefinementRounds")
            << " rounds to " << labeled->GetNumberOfCells() << "; " << Field(labeled, "NumberOfCharts")
            << " charts, " << Field(labeled, "NumberOfCorners") << " corners, valid "
            << Field(labeled, "PolycubeValid") << "\n";
  CHECK(Field(labeled, "RefinementRounds") >= 1);
  CHECK(messages->WarningMentions("Refined the input without loss"));
  CHECK(messages->Errors.empty());
  CHECK(labeled->GetNumberOfCells() > inputCells);
  CHECK_EQUAL(filter->GetOutput(1)->GetNumberOfCells(), labeled->GetNumberOfCells());
  CHECK_EQUAL(Field(labeled, "PolycubeValid"), 1);
  CHECK_EQUAL(Field(labeled, "NumberOfCharts"), 6);
  CHECK_EQUAL(Field(labeled, "NumberOfCorners"), 8);
  vtkDataArray* outX = labeled->GetPointData()->GetArray("X");
  vtkDataArray* outIndex = labeled->GetPointData()->GetArray("PointIndex");
  vtkDataArray* outCell = labeled->GetCellData()->GetArray("CellIndex");
  CHECK(outX && outIndex && outCell);
  if (!outX || !outIndex || !outCell)
  {
    return;
  }
  double worstX = 0.0, worstPlane = 0.0;
  bool inputPointsKept = true, indicesValid = true;
  for (vtkIdType i = 0; i < labeled->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    labeled->GetPoint(i, p);
    worstX = std::max(worstX, std::abs(outX->GetTuple1(i) - p[0]));
    const vtkIdType from = static_cast<vtkIdType>(outIndex->GetTuple1(i));
    indicesValid = indicesValid && from >= 0 && from < inputPoints;
    if (i < inputPoints)
    {
      cylinder->GetPoint(i, q);
      inputPointsKept = inputPointsKept && from == i && p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
    }
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < labeled->GetNumberOfCells(); ++c)
  {
    double a[3], b[3], d[3], normal[3];
    cylinder->GetCellPoints(static_cast<vtkIdType>(outCell->GetTuple1(c)), ids);
    cylinder->GetPoint(ids->GetId(0), a);
    cylinder->GetPoint(ids->GetId(1), b);
    cylinder->GetPoint(ids->GetId(2), d);
    vtkTriangle::ComputeNormal(a, b, d, normal);
    labeled->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < 3; ++k)
    {
      double p[3];
      labeled->GetPoint(ids->GetId(k), p);
      const double offset[3] = { p[0] - a[0], p[1] - a[1], p[2] - a[2] };
      worstPlane = std::max(worstPlane, std::abs(vtkMath::Dot(offset, normal)));
    }
  }
  CHECK(worstX < 1e-14);
  CHECK(inputPointsKept);
  CHECK(indicesValid);
  CHECK(worstPlane < 1e-14);

  filter->SetMaximumRingArea(1.0);
  filter->Update();
  CHECK_EQUAL(Field(filter->GetOutput(0), "RefinementRounds"), 0);
  CHECK_EQUAL(filter->GetOutput(0)->GetNumberOfCells(), inputCells);
  filter->SetMaximumRingArea(0.0);
  CHECK_EQUAL(filter->GetMaximumRingArea(), 0.001);
}

double LabelBoundaryLength(const Polycube& p)
{
  double length = 0.0;
  std::map<std::pair<vtkIdType, vtkIdType>, int> first;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < p.Labeled->GetNumberOfCells(); ++c)
  {
    p.Labeled->GetCellPoints(c, ids);
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = std::min(ids->GetId(k), ids->GetId((k + 1) % 3));
      const vtkIdType b = std::max(ids->GetId(k), ids->GetId((k + 1) % 3));
      auto found = first.find({ a, b });
      if (found == first.end())
      {
        first[{ a, b }] = p.Labels[c];
      }
      else if (found->second != p.Labels[c])
      {
        double x[3], y[3];
        p.Labeled->GetPoint(a, x);
        p.Labeled->GetPoint(b, y);
        length += std::sqrt(vtkMath::Distance2BetweenPoints(x, y));
      }
    }
  }
  return length;
}

void TestLambda()
{
  // A sphere with radial noise: the boundary term shortens the chart boundaries as λ grows from 0.
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(80);
  source->SetPhiResolution(60);
  source->Update();
  vtkNew<vtkPolyData> noisy;
  noisy->DeepCopy(source->GetOutput());
  std::mt19937 random(3);
  for (vtkIdType i = 0; i < noisy->GetNumberOfPoints(); ++i)
  {
    double p[3];
    noisy->GetPoint(i, p);
    const double s = 1.0 + 0.02 * (random() / 4294967296.0 - 0.5);
    noisy->GetPoints()->SetPoint(i, p[0] * s, p[1] * s, p[2] * s);
  }
  double previous = 1e300;
  const double lambdas[] = { 0.0, 0.2, 0.4, 0.8 };
  double first = 0.0, last = 0.0;
  for (double lambda : lambdas)
  {
    const double length = LabelBoundaryLength(Build(noisy, false, lambda));
    std::cout << "noisy sphere, lambda " << lambda << ": chart boundary length " << length << "\n";
    CHECK(length <= previous * 1.001);
    previous = length;
    (lambda == 0.0 ? first : last) = length;
  }
  CHECK(last < first);
}

void TestDeterminismAndErrors(const std::string& data)
{
  auto lBlock = filtertesting::ReadSurface(data + "/l_block.vtp");
  CHECK(Build(lBlock, true).Labels == Build(lBlock, true).Labels);
  // The T goes through the untangling stages: the same polycube surface to the bit.
  auto tJunction = filtertesting::ReadSurface(data + "/t_junction.vtp");
  const Polycube once = Build(tJunction, true), again = Build(tJunction, true);
  CHECK(once.Labels == again.Labels);
  CHECK(SamePoints(once.Surface, again.Surface));

  // A surface on input port 1 is not a skeleton.
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkGHBECVTPolycube> filter;
  filter->SetInputData(lBlock);
  filter->SetSkeletonConnection(sphere->GetOutputPort());
  CHECK(filtertesting::FailsWith(filter, "Input port 1 is not a curve skeleton"));

  // A skeleton on port 1 with a surface that lacks SkeletonPointId.
  vtkNew<vtkCurveSkeleton> skeleton;
  skeleton->SetInputData(lBlock);
  vtkNew<vtkGHBECVTPolycube> second;
  second->SetInputData(lBlock);
  second->SetSkeletonConnection(skeleton->GetOutputPort(0));
  CHECK(filtertesting::FailsWith(second, "needs the cell data SkeletonPointId"));

  // Skeleton and surface from the same vtkCurveSkeleton: the same result as the internal skeleton.
  vtkNew<vtkGHBECVTPolycube> third;
  third->SetInputConnection(0, skeleton->GetOutputPort(1));
  third->SetSkeletonConnection(skeleton->GetOutputPort(0));
  third->Update();
  CHECK_EQUAL(Field(third->GetOutput(0), "NumberOfCorners"), 12);

  // Pre-segmentation: a single segment labels exactly like no segmentation; a missing SegmentId is an error.
  vtkNew<vtkPolyData> oneSegment;
  oneSegment->DeepCopy(lBlock);
  vtkNew<vtkIntArray> segment;
  segment->SetName("SegmentId");
  segment->SetNumberOfTuples(oneSegment->GetNumberOfCells());
  segment->FillValue(0);
  oneSegment->GetCellData()->AddArray(segment);
  vtkNew<vtkGHBECVTPolycube> segmented;
  segmented->SetInputData(oneSegment);
  segmented->UsePreSegmentationOn();
  segmented->Update();
  std::vector<int> labels;
  vtkDataArray* segmentedLabels = segmented->GetOutput(0)->GetCellData()->GetArray("PolycubeLabel");
  for (vtkIdType t = 0; segmentedLabels && t < segmentedLabels->GetNumberOfTuples(); ++t)
  {
    labels.push_back(static_cast<int>(segmentedLabels->GetTuple1(t)));
  }
  CHECK(labels == Build(lBlock, true).Labels);
  vtkNew<vtkGHBECVTPolycube> unsegmented;
  unsegmented->SetInputData(lBlock);
  unsegmented->UsePreSegmentationOn();
  CHECK(filtertesting::FailsWith(unsegmented, "has no cell data SegmentId"));

  // The shared input check.
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkGHBECVTPolycube> fourth;
  fourth->SetInputData(empty);
  CHECK(filtertesting::FailsWith(fourth, "the input is empty"));
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    return 1;
  }
  const std::string data = argv[1];
  TestBoxes(data);
  TestParabola(data);
  TestTorus(data);
  TestJunctions(data);
  TestArms(data);
  TestLambda();
  TestFineMesh(data);
  TestNoise(data);
  TestCADTessellation();
  TestCADCone();
  TestExtrudedLBracket();
  TestDeterminismAndErrors(data);
  return testharness::Finish("TestGHBECVTPolycube");
}
