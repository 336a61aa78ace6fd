// Bad input to every PolycubeHex filter, as ParaView or a script would hand it over: each case must give a failed
// update, an error naming the problem, empty outputs, and no crash (see TestCurveSkeletonBadInput for the surface
// defects in detail). The surface defects are run through each of the five filters, which share one input check;
// then what only one filter reads: the skeleton on vtkGHBECVTPolycube's port 1, the polycube arrays and the grid
// size of vtkPolycubeHexMesher, the parameters of vtkSLOSegmentation.
#include "FilterTesting.h"
#include "vtkCurveSkeleton.h"
#include "vtkGHBECVTPolycube.h"
#include "vtkPolycubeHexMesher.h"
#include "vtkPolycubeHexPipeline.h"
#include "vtkSLOSegmentation.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>

#include <functional>
#include <limits>
#include <string>

namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(sphere->GetOutputPort());
  triangles->Update();
  return filtertesting::DeepCopyOf(triangles->GetOutput());
}

using filtertesting::DeepCopyOf;

/// A filter of each kind, made fresh for each case.
using Factory = std::function<vtkSmartPointer<vtkAlgorithm>()>;

template <class Filter>
Factory Make()
{
  return [] { return vtkSmartPointer<vtkAlgorithm>(vtkSmartPointer<Filter>::New()); };
}

int cases = 0;

void ExpectError(vtkAlgorithm* filter, const std::string& text, const std::string& name)
{
  ++cases;
  const bool ok = filtertesting::FailsWith(filter, text);
  if (!ok)
  {
    std::cout << "  in case: " << name << "\n";
  }
  CHECK(ok);
}

void ExpectError(const Factory& make, vtkPolyData* input, const std::string& text, const std::string& name)
{
  vtkSmartPointer<vtkAlgorithm> filter = make();
  filter->SetInputDataObject(0, input);
  ExpectError(filter, text, name + " (" + filter->GetClassName() + ")");
}

/// The surface defects every filter's input check names.
void SurfaceDefects(const Factory& make)
{
  ExpectError(make, vtkNew<vtkPolyData>(), "the input is empty", "empty");
  {
    auto points = vtkSmartPointer<vtkPolyData>::New();
    points->SetPoints(Sphere()->GetPoints());
    ExpectError(make, points, "the input is empty", "points and no cells");
  }
  {
    auto s = Sphere();
    s->GetPoints()->SetPoint(3, NaN, 0.0, 0.0);
    ExpectError(make, s, "1 point has a non-finite", "a NaN coordinate");
  }
  {
    auto s = Sphere();
    s->GetPoints()->SetPoint(3, 0.0, std::numeric_limits<double>::infinity(), 0.0);
    ExpectError(make, s, "1 point has a non-finite", "an infinite coordinate");
  }
  {
    // A triangle naming a point past the last: counted as degenerate, never read.
    auto s = Sphere();
    const vtkIdType far[3] = { 0, 1, s->GetNumberOfPoints() + 1000 };
    s->GetPolys()->ReplaceCellAtId(7, 3, far);
    ExpectError(make, s, "degenerate", "a point index out of range");
  }
  {
    auto s = Sphere();
    const vtkIdType negative[3] = { 0, -5, 2 };
    s->GetPolys()->ReplaceCellAtId(7, 3, negative);
    ExpectError(make, s, "degenerate", "a negative point index");
  }
  {
    auto lines = vtkSmartPointer<vtkPolyData>::New();
    lines->SetPoints(Sphere()->GetPoints());
    vtkNew<vtkCellArray> cells;
    const vtkIdType line[2] = { 0, 1 };
    cells->InsertNextCell(2, line);
    lines->SetLines(cells);
    ExpectError(make, lines, "not a surface cell", "lines only");
  }
  {
    auto s = Sphere();
    s->GetPolys()->Initialize();
    vtkSmartPointer<vtkPolyData> whole = Sphere();
    for (vtkIdType c = 1; c < whole->GetNumberOfCells(); ++c)
    {
      vtkNew<vtkIdList> ids;
      whole->GetCellPoints(c, ids);
      s->GetPolys()->InsertNextCell(ids);
    }
    ExpectError(make, s, "the surface is open: 3 boundary edges", "one triangle missing");
  }
}

vtkSmartPointer<vtkPolyData> BoxPolycube(const std::string& data)
{
  vtkNew<vtkGHBECVTPolycube> polycube;
  polycube->SetInputData(filtertesting::ReadSurface(data + "/box.vtp"));
  polycube->Update();
  CHECK(polycube->GetOutput()->GetFieldData()->GetArray("PolycubeValid")->GetTuple1(0) == 1.0);
  return DeepCopyOf(polycube->GetOutput());
}

/// What vtkPolycubeHexMesher reads besides the surface: the polycube's arrays, and the grid's size.
void MesherInput(const std::string& data)
{
  const vtkSmartPointer<vtkPolyData> good = BoxPolycube(data);
  const Factory mesher = Make<vtkPolycubeHexMesher>();
  const std::string notPolycube = "The input is not a polycube";
  ExpectError(mesher, Sphere(), notPolycube, "a surface without polycube arrays");
  {
    auto p = DeepCopyOf(good);
    p->GetPointData()->RemoveArray("PolycubeCoordinates");
    ExpectError(mesher, p, notPolycube, "no PolycubeCoordinates");
  }
  {
    auto p = DeepCopyOf(good);
    vtkNew<vtkDoubleArray> two;
    two->SetName("PolycubeCoordinates");
    two->SetNumberOfComponents(2);
    two->SetNumberOfTuples(p->GetNumberOfPoints());
    two->Fill(0.0);
    p->GetPointData()->AddArray(two);
    ExpectError(mesher, p, notPolycube, "2-component PolycubeCoordinates");
  }
  {
    auto p = DeepCopyOf(good);
    p->GetPointData()->GetArray("PolycubeCoordinates")->SetNumberOfTuples(p->GetNumberOfPoints() / 2);
    ExpectError(mesher, p, notPolycube, "PolycubeCoordinates shorter than the points");
  }
  {
    auto p = DeepCopyOf(good);
    vtkNew<vtkIntArray> empty;
    empty->SetName("PolycubeValid");
    p->GetFieldData()->AddArray(empty);
    ExpectError(mesher, p, notPolycube, "an empty PolycubeValid");
  }
  {
    auto p = DeepCopyOf(good);
    p->GetFieldData()->GetArray("PolycubeValid")->SetTuple1(0, 0.0);
    ExpectError(mesher, p, "is not valid", "PolycubeValid 0");
  }
  {
    auto p = DeepCopyOf(good);
    p->GetPointData()->GetArray("PolycubeCoordinates")->SetComponent(4, 1, NaN);
    ExpectError(mesher, p, "are not finite", "a NaN polycube coordinate");
  }
  {
    auto p = DeepCopyOf(good);
    p->GetCellData()->GetArray("PolycubeLabel")->SetTuple1(3, 9.0);
    ExpectError(mesher, p, "is not in 0..5", "a label past 5");
  }
  {
    // Labels that disagree with the coordinates, declared valid: the chart planes are not planes.
    auto p = DeepCopyOf(good);
    vtkDataArray* labels = p->GetCellData()->GetArray("PolycubeLabel");
    for (vtkIdType t = 0; t < labels->GetNumberOfTuples(); ++t)
    {
      labels->SetTuple1(t, (t * 7) % 6);
    }
    ExpectError(mesher, p, "Hex meshing failed", "labels that disagree with the coordinates");
  }
  {
    vtkNew<vtkPolycubeHexMesher> small;
    small->SetInputData(good);
    small->SetMaximumNumberOfCells(50);
    ExpectError(small, "more than MaximumNumberOfCells (50); a CellSize of", "a grid past MaximumNumberOfCells");
  }
  {
    vtkNew<vtkPolycubeHexMesher> fine;
    fine->SetInputData(good);
    fine->SetCellSize(0.0); // clamped to 1e-4: about 1e11 cells for the box
    ExpectError(fine, "more than MaximumNumberOfCells (20000000)", "CellSize 0, clamped");
    CHECK(fine->GetCellSize() == 1e-4);
  }
  {
    vtkNew<vtkPolycubeHexMesher> many;
    many->SetInputData(good);
    many->SetTargetNumberOfCells(VTK_INT_MAX);
    ExpectError(many, "more than MaximumNumberOfCells", "TargetNumberOfCells past the maximum");
  }
}

/// What vtkGHBECVTPolycube reads on port 1 and in the surface's SkeletonPointId.
void SkeletonInput(const std::string& data)
{
  vtkNew<vtkCurveSkeleton> skeleton;
  skeleton->SetInputData(filtertesting::ReadSurface(data + "/capsule.vtp"));
  skeleton->Update();
  const vtkSmartPointer<vtkPolyData> graph = DeepCopyOf(skeleton->GetOutput(0));
  const vtkSmartPointer<vtkPolyData> surface = DeepCopyOf(skeleton->GetOutput(1));
  auto run = [&](vtkPolyData* s, vtkPolyData* g, const std::string& text, const std::string& name) {
    vtkNew<vtkGHBECVTPolycube> polycube;
    polycube->SetInputData(0, s);
    polycube->SetInputData(1, g);
    ExpectError(polycube, text, name);
  };
  const std::string notSkeleton = "Input port 1 is not a curve skeleton";
  run(surface, Sphere(), notSkeleton, "a surface on the skeleton port");
  run(surface, vtkNew<vtkPolyData>(), notSkeleton, "an empty skeleton");
  {
    auto g = DeepCopyOf(graph);
    g->GetPointData()->RemoveArray("FrameU");
    run(surface, g, notSkeleton, "a skeleton without frames");
  }
  {
    auto g = DeepCopyOf(graph);
    g->GetPointData()->GetArray("Radius")->SetNumberOfTuples(1);
    run(surface, g, "has 1 tuples", "a Radius array shorter than the points");
  }
  {
    auto g = DeepCopyOf(graph);
    g->GetPointData()->GetArray("Tangent")->SetComponent(0, 0, NaN);
    run(surface, g, "non-finite", "a NaN tangent");
  }
  {
    auto g = DeepCopyOf(graph);
    const vtkIdType far[2] = { 0, g->GetNumberOfPoints() + 10 };
    g->GetLines()->InsertNextCell(2, far);
    run(surface, g, "refers to point", "a skeleton line past the last point");
  }
  {
    auto s = DeepCopyOf(surface);
    s->GetCellData()->GetArray("SkeletonPointId")->SetTuple1(2, graph->GetNumberOfPoints() + 3);
    run(s, graph, "refers to no point of the skeleton", "a SkeletonPointId past the skeleton");
  }
  {
    auto s = DeepCopyOf(surface);
    s->GetCellData()->RemoveArray("SkeletonPointId");
    run(s, graph, "needs the cell data SkeletonPointId", "no SkeletonPointId");
  }
  {
    vtkNew<vtkGHBECVTPolycube> polycube;
    polycube->SetInputData(0, surface);
    polycube->SetUsePreSegmentation(true);
    ExpectError(polycube, "no cell data SegmentId", "UsePreSegmentation without segments");
  }
}

/// vtkSLOSegmentation's parameters without clamps are refused with a message.
void SegmentationParameters(const std::string& data)
{
  const vtkSmartPointer<vtkPolyData> surface = filtertesting::ReadSurface(data + "/y_tubes.vtp");
  auto run = [&](const std::function<void(vtkSLOSegmentation*)>& set, const std::string& text,
               const std::string& name) {
    vtkNew<vtkSLOSegmentation> slo;
    slo->SetInputData(surface);
    set(slo);
    ExpectError(slo, text, name);
  };
  run([](vtkSLOSegmentation* s) { s->SetNumberOfSegments(0); }, "NumberOfSegments", "NumberOfSegments 0");
  run([](vtkSLOSegmentation* s) { s->SetNumberOfSegments(1 << 30); }, "NumberOfSegments", "NumberOfSegments 2^30");
  run([](vtkSLOSegmentation* s) { s->SetNumberOfModes(-3); }, "NumberOfModes", "NumberOfModes -3");
  run([](vtkSLOSegmentation* s) { s->SetNumberOfModes(100000000); }, "NumberOfModes", "NumberOfModes 1e8");
  run([](vtkSLOSegmentation* s) { s->SetEta(-1.0); }, "Eta", "Eta -1");
  run([](vtkSLOSegmentation* s) { s->SetEta(NaN); }, "Eta", "Eta NaN");
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : ".";
  for (const Factory& make : { Make<vtkCurveSkeleton>(), Make<vtkSLOSegmentation>(), Make<vtkGHBECVTPolycube>(),
         Make<vtkPolycubeHexMesher>(), Make<vtkPolycubeHexPipeline>() })
  {
    SurfaceDefects(make);
  }
  MesherInput(data);
  SkeletonInput(data);
  SegmentationParameters(data);
  std::cout << cases << " bad-input cases\n";
  CHECK(cases >= 40);
  return testharness::Finish("TestFiltersBadInput");
}
