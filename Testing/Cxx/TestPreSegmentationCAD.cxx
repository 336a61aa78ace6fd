// The paper's pre-segmentation path on CAD parts of higher genus: flange-like plates (a disc or a square with 3 to
// 8 bolt holes, and a bore, extruded; a CAD export's few large triangles), run as the polycubehex command's
// fallback runs them: vtkSLOSegmentation into 8 segments, then vtkGHBECVTPolycube with UsePreSegmentation, and
// the polycube without pre-segmentation too. Neither may crash (a CAD flange of genus 4 once ended in SIGSEGV
// right after the segmentation); each must end with PolycubeValid set and, when it is 0, the reasons named. On the
// first flange, both valid polycubes give vtkPolycubeHexMesher a mesh without an inverted hex. Run under the
// sanitizers too (`./setup.sh asan`).
#include "FilterTesting.h"
#include "vtkCurveSkeleton.h"
#include "vtkGHBECVTPolycube.h"
#include "vtkPolycubeHexMesher.h"
#include "vtkSLOSegmentation.h"

#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkDelaunay2D.h>
#include <vtkFieldData.h>
#include <vtkLinearExtrusionFilter.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkTriangleFilter.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>
#include <string>
#include <vector>

namespace
{
using Loop = std::vector<std::array<double, 2>>;

Loop Circle(double cx, double cy, double r, int n, bool clockwise)
{
  Loop loop;
  for (int i = 0; i < n; ++i)
  {
    const double a = 2.0 * M_PI * (clockwise ? n - i : i) / n;
    loop.push_back({ cx + r * std::cos(a), cy + r * std::sin(a) });
  }
  return loop;
}

/// A plate bounded by `outer` with the holes `holes` (clockwise), extruded by `height`: a closed surface of genus
/// holes.size().
vtkSmartPointer<vtkPolyData> Plate(const Loop& outer, const std::vector<Loop>& holes, double height)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> loops;
  std::vector<Loop> all{ outer };
  all.insert(all.end(), holes.begin(), holes.end());
  for (const Loop& loop : all)
  {
    std::vector<vtkIdType> ids;
    for (const auto& p : loop)
    {
      ids.push_back(points->InsertNextPoint(p[0], p[1], 0.0));
    }
    loops->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  vtkNew<vtkPolyData> cloud, constraints;
  cloud->SetPoints(points);
  constraints->SetPoints(points);
  constraints->SetPolys(loops);
  vtkNew<vtkDelaunay2D> delaunay;
  delaunay->SetInputData(cloud);
  delaunay->SetSourceData(constraints);
  vtkNew<vtkLinearExtrusionFilter> extrude;
  extrude->SetInputConnection(delaunay->GetOutputPort());
  extrude->SetExtrusionTypeToVectorExtrusion();
  extrude->SetVector(0.0, 0.0, height);
  extrude->CappingOn();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(extrude->GetOutputPort());
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(triangles->GetOutputPort());
  clean->Update();
  return filtertesting::DeepCopyOf(clean->GetOutput());
}

/// A disc of radius 1 with `bolts` holes on a circle of radius 0.7 (and a bore of radius 0.35 when asked).
vtkSmartPointer<vtkPolyData> Flange(int sides, int bolts, bool bore, double height)
{
  std::vector<Loop> holes;
  if (bore)
  {
    holes.push_back(Circle(0.0, 0.0, 0.35, 24, true));
  }
  for (int k = 0; k < bolts; ++k)
  {
    const double a = 2.0 * M_PI * k / bolts;
    holes.push_back(Circle(0.7 * std::cos(a), 0.7 * std::sin(a), 0.12, 12, true));
  }
  return Plate(Circle(0.0, 0.0, 1.0, sides, false), holes, height);
}

/// A square plate with a g by g grid of holes.
vtkSmartPointer<vtkPolyData> HolePlate(int g)
{
  std::vector<Loop> holes;
  for (int i = 0; i < g; ++i)
  {
    for (int j = 0; j < g; ++j)
    {
      holes.push_back(Circle(-1.0 + 2.0 * (i + 0.5) / g, -1.0 + 2.0 * (j + 0.5) / g, 0.5 / g, 12, true));
    }
  }
  return Plate({ { -1.2, -1.2 }, { 1.2, -1.2 }, { 1.2, 1.2 }, { -1.2, 1.2 } }, holes, 0.3);
}

/// Updates `polycube` and checks that it ended as it must: success, PolycubeValid set, the reasons when invalid.
/// Returns whether the polycube is valid.
bool EndsWithAVerdict(vtkGHBECVTPolycube* polycube, const std::string& name)
{
  const bool updated = polycube->GetExecutive()->Update() == 1;
  CHECK(updated);
  vtkFieldData* field = polycube->GetOutput(0)->GetFieldData();
  vtkDataArray* valid = field->GetArray("PolycubeValid");
  CHECK(valid != nullptr);
  if (!updated || !valid)
  {
    std::cout << name << ": no verdict\n";
    return false;
  }
  const bool isValid = valid->GetTuple1(0) == 1.0;
  auto* reasons = vtkStringArray::SafeDownCast(field->GetAbstractArray("InvalidReasons"));
  CHECK(isValid || (reasons && reasons->GetNumberOfValues() > 0));
  std::cout << name << ": " << (isValid ? "valid" : "not valid: " + reasons->GetValue(0)) << "\n";
  return isValid;
}

void MeshWithoutInvertedHexes(vtkGHBECVTPolycube* polycube, const std::string& name)
{
  vtkNew<vtkPolycubeHexMesher> mesher;
  mesher->SetInputConnection(polycube->GetOutputPort(0));
  mesher->Update();
  vtkDataArray* inverted = mesher->GetOutput()->GetFieldData()->GetArray("NumberOfInvertedCells");
  CHECK(mesher->GetOutput()->GetNumberOfCells() > 0 && inverted && inverted->GetTuple1(0) == 0);
  std::cout << name << ": " << mesher->GetOutput()->GetNumberOfCells() << " hexes\n";
}

void Run(vtkPolyData* surface, const std::string& name, bool mesh)
{
  vtkNew<vtkCurveSkeleton> skeleton;
  skeleton->SetInputData(surface);
  vtkNew<vtkGHBECVTPolycube> plain;
  plain->SetInputConnection(0, skeleton->GetOutputPort(1));
  plain->SetInputConnection(1, skeleton->GetOutputPort(0));
  if (EndsWithAVerdict(plain, name + ", without pre-segmentation") && mesh)
  {
    MeshWithoutInvertedHexes(plain, name);
  }
  vtkNew<vtkSLOSegmentation> segmentation;
  segmentation->SetInputConnection(skeleton->GetOutputPort(1));
  segmentation->SetNumberOfSegments(8);
  vtkNew<vtkGHBECVTPolycube> presegmented;
  presegmented->SetInputConnection(0, segmentation->GetOutputPort());
  presegmented->SetInputConnection(1, skeleton->GetOutputPort(0));
  presegmented->SetUsePreSegmentation(true);
  if (EndsWithAVerdict(presegmented, name + ", pre-segmented") && mesh)
  {
    MeshWithoutInvertedHexes(presegmented, name + ", pre-segmented");
  }
}
} // namespace

int main()
{
  // The hex meshes of valid polycubes take most of the time: one model is meshed, the others stop at the polycube.
  Run(Flange(48, 4, false, 0.25), "flange, 4 bolt holes", true);
  Run(Flange(48, 4, true, 0.3), "flange, bore and 4 bolt holes", false);
  Run(Flange(36, 3, false, 0.4), "flange, 3 bolt holes", false);
  Run(Flange(64, 8, false, 0.25), "flange, 8 bolt holes", false);
  Run(HolePlate(2), "plate, 2 by 2 holes", false);
  return testharness::Finish("TestPreSegmentationCAD");
}
