// Bad input to vtkCurveSkeleton: each defect gives an error naming it with its count, empty outputs, a failed
// update, and no crash (CGAL itself segfaults on most of these); lossless repairs give a warning and a result.
#include "FilterTesting.h"
#include "vtkCurveSkeleton.h"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkExecutive.h>
#include <vtkPoints.h>
#include <vtkReverseSense.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>

#include <cmath>
#include <functional>
#include <limits>

namespace
{
vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  sphere->Update();
  return filtertesting::DeepCopyOf(sphere->GetOutput());
}

vtkSmartPointer<vtkPolyData> FromArrays(
  const std::vector<std::array<double, 3>>& points, const std::vector<std::array<vtkIdType, 3>>& triangles)
{
  vtkNew<vtkPoints> p;
  for (const auto& x : points)
  {
    p->InsertNextPoint(x.data());
  }
  vtkNew<vtkCellArray> cells;
  for (const auto& t : triangles)
  {
    cells->InsertNextCell(3, t.data());
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(p);
  poly->SetPolys(cells);
  return poly;
}

// Rebuilds `poly` with its triangles transformed by `edit` (a list of triangles to change in place).
vtkSmartPointer<vtkPolyData> EditTriangles(
  vtkPolyData* poly, const std::function<void(std::vector<std::array<vtkIdType, 3>>&)>& edit)
{
  std::vector<std::array<double, 3>> points(poly->GetNumberOfPoints());
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
  {
    poly->GetPoint(i, points[i].data());
  }
  std::vector<std::array<vtkIdType, 3>> triangles;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c)
  {
    poly->GetCellPoints(c, ids);
    triangles.push_back({ ids->GetId(0), ids->GetId(1), ids->GetId(2) });
  }
  edit(triangles);
  return FromArrays(points, triangles);
}

struct Outcome
{
  bool Succeeded;
  vtkIdType SkeletonPoints, SurfacePoints;
  vtkSmartPointer<filtertesting::MessageCatcher> Messages;
};

Outcome Apply(vtkPolyData* input)
{
  vtkNew<vtkCurveSkeleton> filter;
  Outcome outcome;
  outcome.Messages = vtkSmartPointer<filtertesting::MessageCatcher>::New();
  outcome.Messages->Watch(filter);
  filter->SetInputData(input);
  outcome.Succeeded = filter->GetExecutive()->Update() == 1;
  outcome.SkeletonPoints = filter->GetOutput(0)->GetNumberOfPoints();
  outcome.SurfacePoints = filter->GetOutput(1)->GetNumberOfPoints();
  return outcome;
}

void ExpectError(vtkPolyData* input, const std::string& text)
{
  vtkNew<vtkCurveSkeleton> filter;
  filter->SetInputData(input);
  CHECK(filtertesting::FailsWith(filter, text));
}

void ExpectRepaired(vtkPolyData* input, const std::string& warning)
{
  const Outcome o = Apply(input);
  if (!o.Messages->WarningMentions(warning))
  {
    std::cout << "expected a warning mentioning \"" << warning << "\"\n";
  }
  CHECK(o.Messages->WarningMentions(warning));
  CHECK(o.Messages->Errors.empty());
  CHECK(o.Succeeded);
  CHECK(o.SkeletonPoints > 0);
}
} // namespace

int main()
{
  ExpectError(vtkNew<vtkPolyData>(), "the input is empty");

  // Open: one triangle removed leaves its three edges on the boundary.
  ExpectError(EditTriangles(Sphere(), [](auto& t) { t.erase(t.begin() + 20); }),
    "the surface is open: 3 boundary edges");

  // Two closed spheres.
  {
    auto a = Sphere();
    auto b = Sphere();
    for (vtkIdType i = 0; i < b->GetNumberOfPoints(); ++i)
    {
      double p[3];
      b->GetPoint(i, p);
      p[0] += 3.0;
      b->GetPoints()->SetPoint(i, p);
    }
    vtkNew<vtkAppendPolyData> both;
    both->AddInputData(a);
    both->AddInputData(b);
    both->Update();
    ExpectError(both->GetOutput(), "the surface has 2 connected components");
  }

  // Two tetrahedra sharing an edge: that edge has four triangles.
  ExpectError(FromArrays({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0, -1, 0 }, { 0, 0, -1 } },
                { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 }, { 0, 5, 1 }, { 0, 1, 4 }, { 1, 5, 4 },
                  { 5, 0, 4 } }),
    "1 non-manifold edge");

  // Two tetrahedra sharing a vertex.
  ExpectError(FromArrays({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { -1, 0, 0 }, { 0, -1, 0 },
                           { 0, 0, -1 } },
                { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 }, { 0, 5, 4 }, { 0, 4, 6 }, { 4, 5, 6 },
                  { 5, 0, 6 } }),
    "1 non-manifold vertex");

  // One triangle turned over: turned back (lossless), as are vtkLinearExtrusionFilter's caps, which face
  // against its sides.
  ExpectRepaired(EditTriangles(Sphere(), [](auto& t) { std::swap(t[30][1], t[30][2]); }),
    "turned over 1 triangle oriented against their neighbours");
  ExpectRepaired(filtertesting::ExtrudedLBracket(), "oriented against their neighbours");

  // A zero-area triangle closing a slit (see TestSurfaceCheck): tetrahedron with edge (0, 1) split at m = 4.
  ExpectError(FromArrays({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0.5, 0, 0 } },
                { { 1, 4, 2 }, { 4, 0, 2 }, { 1, 0, 4 }, { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 } }),
    "1 degenerate (zero-area) triangle");
  // A polygon of two points is degenerate too.
  {
    auto sphere = Sphere();
    const vtkIdType pair[2] = { 0, 1 };
    sphere->GetPolys()->InsertNextCell(2, pair);
    ExpectError(sphere, "degenerate (zero-area) triangle");
  }

  // NaN and infinity.
  {
    auto sphere = Sphere();
    sphere->GetPoints()->SetPoint(5, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
    ExpectError(sphere, "1 point has a non-finite");
    sphere->GetPoints()->SetPoint(6, 0.0, std::numeric_limits<double>::infinity(), 0.0);
    ExpectError(sphere, "2 points have a non-finite");
  }

  // Vertices and lines are not surface cells.
  {
    auto sphere = Sphere();
    vtkNew<vtkCellArray> verts, lines;
    const vtkIdType v = 0, l[2] = { 0, 1 };
    verts->InsertNextCell(1, &v);
    lines->InsertNextCell(2, l);
    sphere->SetVerts(verts);
    sphere->SetLines(lines);
    ExpectError(sphere, "2 cells are not a surface cell");
  }

  // Lossless repairs: inward orientation, quads with duplicated corner points.
  {
    vtkNew<vtkReverseSense> reverse;
    reverse->SetInputData(Sphere());
    reverse->ReverseCellsOn();
    reverse->Update();
    ExpectRepaired(reverse->GetOutput(), "flipped it outward");
  }
  {
    vtkNew<vtkCubeSource> cube;
    cube->Update();
    ExpectRepaired(cube->GetOutput(), "triangulated 6 polygons");
    ExpectRepaired(cube->GetOutput(), "merged 16 duplicate points");
  }
  return testharness::Finish("TestCurveSkeletonBadInput");
}
