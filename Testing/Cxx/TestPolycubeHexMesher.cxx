// vtkPolycubeHexMesher on the Data models (among them the eared sphere, thin-featured, at the default cell size):
// all-hex, conforming meshes with no inverted hex, a closed manifold boundary of the input's genus, scaled Jacobian ≥ 0.5, Hausdorff ≤ 1% of the diagonal, volume within 2%;
// a CAD tessellation (a cylinder whose triangles span it); pillowing; ProjectToSurface off keeps the boundary where the mapping put it;
// BoundaryFitting brings the boundary closer to a thin fin and a dumbbell without lowering the worst hex; field data against the cell data;
// the retry for a poor worst hex; determinism; progress; errors on what is not a valid polycube.
#include "FilterTesting.h"
#include "vtkGHBECVTPolycube.h"
#include "vtkPolycubeHexMesher.h"

#include <vtkCellData.h>
#include <vtkCellLocator.h>
#include <vtkFeatureEdges.h>
#include <vtkIdList.h>
#include <vtkLine.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkPolyData.h>
#include <vtkCellTypes.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkMassProperties.h>
#include <vtkMath.h>
#include <vtkMeshQuality.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSphereSource.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace
{
constexpr int Faces[6][4] = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 1, 2, 6, 5 }, { 2, 3, 7, 6 },
  { 3, 0, 4, 7 } };

double Field(vtkDataObject* data, const char* name)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : std::nan("");
}

struct Measured
{
  vtkSmartPointer<vtkUnstructuredGrid> Mesh;
  bool AllHexes = true;
  int BoundaryFaces = 0;
  int FacesUsedMoreThanTwice = 0;
  int BoundaryEdgesNotShared = 0; ///< boundary-quad edges not used by exactly two boundary quads
  int BoundaryEuler = 0;
  int HexesWithTwoBoundaryFaces = 0;
  double Volume = 0.0;
  std::set<vtkIdType> BoundaryVertices;
};

Measured Measure(vtkUnstructuredGrid* mesh)
{
  Measured m;
  m.Mesh = mesh;
  std::map<std::array<vtkIdType, 4>, std::vector<std::pair<vtkIdType, int>>> faces;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    m.AllHexes = m.AllHexes && mesh->GetCellType(c) == VTK_HEXAHEDRON;
    const vtkIdType* ids;
    vtkIdType n;
    mesh->GetCellPoints(c, n, ids);
    for (int f = 0; f < 6; ++f)
    {
      std::array<vtkIdType, 4> key{ ids[Faces[f][0]], ids[Faces[f][1]], ids[Faces[f][2]], ids[Faces[f][3]] };
      std::sort(key.begin(), key.end());
      faces[key].emplace_back(c, f);
    }
  }
  std::map<std::pair<vtkIdType, vtkIdType>, int> edges;
  std::set<vtkIdType> vertices;
  std::map<vtkIdType, int> boundaryFacesOfHex;
  for (const auto& face : faces)
  {
    if (face.second.size() > 2)
    {
      ++m.FacesUsedMoreThanTwice;
    }
    if (face.second.size() != 1)
    {
      continue;
    }
    ++m.BoundaryFaces;
    ++boundaryFacesOfHex[face.second[0].first];
    const vtkIdType* ids;
    vtkIdType n;
    mesh->GetCellPoints(face.second[0].first, n, ids);
    for (int k = 0; k < 4; ++k)
    {
      const vtkIdType a = ids[Faces[face.second[0].second][k]], b = ids[Faces[face.second[0].second][(k + 1) % 4]];
      ++edges[{ std::min(a, b), std::max(a, b) }];
      vertices.insert(a);
    }
  }
  for (const auto& e : edges)
  {
    m.BoundaryEdgesNotShared += e.second == 2 ? 0 : 1;
  }
  for (const auto& h : boundaryFacesOfHex)
  {
    m.HexesWithTwoBoundaryFaces += h.second >= 2 ? 1 : 0;
  }
  m.BoundaryEuler = static_cast<int>(vertices.size()) - static_cast<int>(edges.size()) + m.BoundaryFaces;
  m.BoundaryVertices = vertices;
  vtkNew<vtkMeshQuality> quality;
  quality->SetInputData(mesh);
  quality->SetHexQualityMeasureToVolume();
  quality->Update();
  vtkDataArray* volumes = quality->GetOutput()->GetCellData()->GetArray("Quality");
  for (vtkIdType c = 0; c < volumes->GetNumberOfTuples(); ++c)
  {
    m.Volume += volumes->GetTuple1(c);
  }
  return m;
}

double SurfaceVolume(vtkPolyData* surface)
{
  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(surface);
  mass->Update();
  return mass->GetVolume();
}

vtkSmartPointer<vtkUnstructuredGrid> HexMesh(vtkPolyData* input, const std::function<void(vtkPolycubeHexMesher*)>& set = {})
{
  vtkNew<vtkGHBECVTPolycube> polycube;
  polycube->SetInputData(input);
  vtkNew<vtkPolycubeHexMesher> mesher;
  mesher->SetInputConnection(polycube->GetOutputPort(0));
  if (set)
  {
    set(mesher);
  }
  mesher->Update();
  return mesher->GetOutput(0);
}

void TestModel(const std::string& data, const std::string& name, int genus, double cellSize)
{
  auto input = filtertesting::ReadSurface(data + "/" + name + ".vtp");
  const Measured m = Measure(HexMesh(input, [cellSize](vtkPolycubeHexMesher* m) { m->SetCellSize(cellSize); }));
  vtkUnstructuredGrid* mesh = m.Mesh;
  const double volume = SurfaceVolume(input);
  std::cout << name << ": " << mesh->GetNumberOfCells() << " hexes, scaled Jacobian min "
            << Field(mesh, "MinScaledJacobian") << " mean " << Field(mesh, "MeanScaledJacobian") << ", inverted "
            << Field(mesh, "NumberOfInvertedCells") << ", Hausdorff " << Field(mesh, "RelativeHausdorffDistance")
            << " of the diagonal, volume " << m.Volume << " vs " << volume << ", boundary Euler " << m.BoundaryEuler
            << "\n";
  CHECK(mesh->GetNumberOfCells() > 0);
  CHECK(m.AllHexes);
  CHECK_EQUAL(Field(mesh, "NumberOfInvertedCells"), 0.0);
  CHECK(Field(mesh, "MinScaledJacobian") >= 0.5);
  CHECK(Field(mesh, "RelativeHausdorffDistance") <= 0.01);
  CHECK(std::abs(m.Volume - volume) <= 0.02 * volume);
  // Conforming: every face is shared by two hexes or on the boundary, and the boundary is a closed manifold
  // quad surface with the input's Euler characteristic (an unmatched face inside would break both).
  CHECK_EQUAL(m.FacesUsedMoreThanTwice, 0);
  CHECK_EQUAL(m.BoundaryEdgesNotShared, 0);
  CHECK_EQUAL(m.BoundaryEuler, 2 - 2 * genus);
  CHECK_EQUAL(m.HexesWithTwoBoundaryFaces, 0); // pillowing is on by default
  // The field data are the cell data's own figures.
  vtkDataArray* sj = mesh->GetCellData()->GetArray("ScaledJacobian");
  CHECK(sj != nullptr);
  double minimum = 1.0, mean = 0.0;
  for (vtkIdType c = 0; sj && c < sj->GetNumberOfTuples(); ++c)
  {
    minimum = std::min(minimum, sj->GetTuple1(c));
    mean += sj->GetTuple1(c) / sj->GetNumberOfTuples();
  }
  CHECK_NEAR(Field(mesh, "MinScaledJacobian"), minimum, 1e-12);
  CHECK_NEAR(Field(mesh, "MeanScaledJacobian"), mean, 1e-9);
  vtkDataArray* parametric = mesh->GetPointData()->GetArray("ParametricCoordinates");
  CHECK(parametric && parametric->GetNumberOfComponents() == 3 && parametric->GetNumberOfTuples() == mesh->GetNumberOfPoints());
}

// A CAD source's hex mesh: conforming, from the first grid, acceptable as it is (AcceptableScaledJacobian, 0.1),
// none inverted, within `hausdorff` of the diagonal and 5% of the volume.
void CheckCADMesh(const char* name, vtkPolyData* input, const Measured& m, double hausdorff)
{
  vtkUnstructuredGrid* mesh = m.Mesh;
  const double volume = SurfaceVolume(input);
  std::cout << name << ": " << mesh->GetNumberOfCells() << " hexes, scaled Jacobian min "
            << Field(mesh, "MinScaledJacobian") << " mean " << Field(mesh, "MeanScaledJacobian") << ", inverted "
            << Field(mesh, "NumberOfInvertedCells") << ", grids " << Field(mesh, "GridAttempts") << ", Hausdorff "
            << Field(mesh, "RelativeHausdorffDistance") << " of the diagonal, volume " << m.Volume << " vs " << volume
            << "\n";
  CHECK(mesh->GetNumberOfCells() > 0);
  CHECK(m.AllHexes);
  CHECK_EQUAL(Field(mesh, "NumberOfInvertedCells"), 0.0);
  CHECK_EQUAL(Field(mesh, "GridAttempts"), 1.0);
  CHECK(Field(mesh, "MinScaledJacobian") >= 0.1);
  CHECK(Field(mesh, "RelativeHausdorffDistance") <= hausdorff);
  CHECK(std::abs(m.Volume - volume) <= 0.05 * volume);
  CHECK_EQUAL(m.FacesUsedMoreThanTwice, 0);
  CHECK_EQUAL(m.BoundaryEdgesNotShared, 0);
  CHECK_EQUAL(m.BoundaryEuler, 2);
}

// The largest distance from the ends and midpoints of the input's feature edges (vtkFeatureEdges at 30°) to the
// hex mesh's boundary edges, by brute force: what the mesher's CreaseDeviation measures.
double BruteForceCreaseDeviation(vtkPolyData* input, vtkUnstructuredGrid* mesh)
{
  vtkNew<vtkFeatureEdges> features;
  features->SetInputData(input);
  features->BoundaryEdgesOff();
  features->NonManifoldEdgesOff();
  features->ManifoldEdgesOff();
  features->FeatureEdgesOn();
  features->SetFeatureAngle(30.0);
  features->Update();
  vtkNew<vtkDataSetSurfaceFilter> boundary;
  boundary->SetInputData(mesh);
  boundary->Update();
  vtkPolyData* quads = boundary->GetOutput();
  vtkPolyData* creases = features->GetOutput();
  double deviation = 0.0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType e = 0; e < creases->GetNumberOfCells(); ++e)
  {
    creases->GetCellPoints(e, ids);
    double a[3], b[3];
    creases->GetPoint(ids->GetId(0), a);
    creases->GetPoint(ids->GetId(1), b);
    for (double t : { 0.0, 0.5, 1.0 })
    {
      const double p[3] = { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) };
      double nearest = VTK_DOUBLE_MAX;
      vtkNew<vtkIdList> quad;
      for (vtkIdType c = 0; c < quads->GetNumberOfCells(); ++c)
      {
        quads->GetCellPoints(c, quad);
        for (vtkIdType k = 0; k < quad->GetNumberOfIds(); ++k)
        {
          double u[3], v[3], closest[3], parameter;
          quads->GetPoint(quad->GetId(k), u);
          quads->GetPoint(quad->GetId((k + 1) % quad->GetNumberOfIds()), v);
          nearest = std::min(nearest, std::sqrt(vtkLine::DistanceToLine(p, u, v, parameter, closest)));
        }
      }
      deviation = std::max(deviation, nearest);
    }
  }
  return deviation;
}

void TestCreaseDeviation(const std::string& data)
{
  // Creases (dihedral angle above 30°) should lie on hex edges. The box's and the L-block's creases are polycube
  // edges, and lie on hex edges (deviation 0). The CAD block's chamfer is a crease inside a polycube face: without
  // the boundary fitting the mesh smooths over it (1.5% of the diagonal); the fitting's crease samples put a row of
  // boundary vertices on it, and the deviation falls below a third of that. Each figure is what a brute-force
  // measure finds.
  for (const char* name : { "box", "l_block", "cad_block" })
  {
    auto input = filtertesting::ReadSurface(data + "/" + name + ".vtp");
    const double diagonal = input->GetLength();
    double deviations[2] = { 0.0, 0.0 };
    for (const bool fitting : { true, false })
    {
      vtkSmartPointer<vtkUnstructuredGrid> mesh =
        HexMesh(input, [fitting](vtkPolycubeHexMesher* m) { m->SetBoundaryFitting(fitting); });
      const double deviation = Field(mesh, "CreaseDeviation");
      std::cout << name << (fitting ? "" : ", boundary fitting off") << ": crease deviation " << deviation / diagonal
                << " of the diagonal\n";
      CHECK_NEAR(deviation, BruteForceCreaseDeviation(input, mesh), 1e-9 * diagonal);
      CHECK_NEAR(Field(mesh, "RelativeCreaseDeviation") * diagonal, deviation, 1e-9 * diagonal);
      deviations[fitting ? 0 : 1] = deviation;
    }
    if (std::string(name) == "cad_block")
    {
      CHECK(deviations[1] > 1e-2 * diagonal);
      CHECK(deviations[0] < deviations[1] / 3.0);
    }
    else
    {
      CHECK(deviations[0] <= 1e-9 * diagonal && deviations[1] <= 1e-9 * diagonal);
    }
  }
}

void TestSurfaceDistance(const std::string& data)
{
  // Output 2: each input point's distance to the hex mesh's boundary, checked against a cell locator on the
  // boundary; its largest value is the input's side of the Hausdorff distance, so at most HausdorffDistance; the
  // mean distance lies between 0 and it. The box's mesh reproduces the box: every distance 0.
  for (const char* name : { "box", "parabola", "torus" })
  {
    vtkNew<vtkGHBECVTPolycube> polycube;
    polycube->SetInputData(filtertesting::ReadSurface(data + "/" + name + ".vtp"));
    vtkNew<vtkPolycubeHexMesher> mesher;
    mesher->SetInputConnection(polycube->GetOutputPort(0));
    mesher->Update();
    vtkPolyData* distances = vtkPolyData::SafeDownCast(mesher->GetOutputDataObject(2));
    CHECK(distances != nullptr);
    vtkDataArray* values = distances->GetPointData()->GetArray("SurfaceDistance");
    CHECK(values != nullptr && values->GetNumberOfTuples() == polycube->GetOutput(0)->GetNumberOfPoints());
    vtkFieldData* field = mesher->GetOutput(0)->GetFieldData();
    const double hausdorff = field->GetArray("HausdorffDistance")->GetTuple1(0);
    const double mean = field->GetArray("MeanDistance")->GetTuple1(0);
    const double diagonal = distances->GetLength();
    vtkNew<vtkDataSetSurfaceFilter> boundary;
    boundary->SetInputData(mesher->GetOutput(0));
    boundary->Update();
    vtkNew<vtkCellLocator> locator;
    locator->SetDataSet(boundary->GetOutput());
    locator->BuildLocator();
    double largest = 0.0, worstDifference = 0.0;
    for (vtkIdType v = 0; v < distances->GetNumberOfPoints(); ++v)
    {
      double point[3], closest[3], squared;
      vtkIdType cell;
      int sub;
      distances->GetPoint(v, point);
      locator->FindClosestPoint(point, closest, cell, sub, squared);
      worstDifference = std::max(worstDifference, std::abs(std::sqrt(squared) - values->GetTuple1(v)));
      largest = std::max(largest, values->GetTuple1(v));
    }
    std::cout << name << ": surface distance at most " << largest << ", mean distance " << mean << ", Hausdorff "
              << hausdorff << "\n";
    CHECK(worstDifference <= 1e-9 * diagonal);
    CHECK(largest <= hausdorff + 1e-12 * diagonal);
    CHECK(mean >= 0.0 && mean <= hausdorff + 1e-12 * diagonal);
    CHECK(std::abs(field->GetArray("RelativeMeanDistance")->GetTuple1(0) * distances->GetLength() - mean) <=
      1e-3 * mean + 1e-15);
    if (std::string(name) == "box")
    {
      CHECK(largest <= 1e-9 * diagonal);
    }
    else
    {
      CHECK(mean > 0.0);
    }
  }
}

void TestCADCylinder()
{
  // vtkCylinderSource (48 sides, capped, triangulated: 188 triangles, every vertex on a rim) as a CAD export
  // tessellates it. Before the polycube filter refined such surfaces, the mesher took 950 s on it and kept a mesh
  // with 10 inverted hexes (min scaled Jacobian −0.06) from its fifth grid. Now: a conforming mesh of the
  // cylinder from the first grid (min scaled Jacobian measured 0.20), none inverted, within 3% of the diagonal
  // (the rims are rounded at the cells' scale) and 5% of the volume (measured 2.4% and 1.5%).
  vtkSmartPointer<vtkPolyData> input = filtertesting::CADCylinder(48);
  vtkNew<filtertesting::ProgressRecorder> progress;
  const Measured m = Measure(HexMesh(input, [&](vtkPolycubeHexMesher* mesher) {
    mesher->AddObserver(vtkCommand::ProgressEvent, progress);
  }));
  // The progress bar never moves back, though the smoothing's optimization runs again in its relaxation rounds.
  CHECK(std::is_sorted(progress->Values.begin(), progress->Values.end()));
  CHECK(!progress->Values.empty() && progress->Values.back() == 1.0);
  CheckCADMesh("CAD cylinder", input, m, 0.03);
}

void TestCADCone()
{
  // vtkConeSource (32 sides), whose polycube needs a face at the apex that no normal asks for (CapTips). The hexes
  // do not reach into the sharp tip: the apex is the surface's farthest point from the mesh, 7.9% of the diagonal
  // (measured), against 2.6% for the cylinder's rims; the tip it cuts off holds a few thousandths of the volume.
  vtkSmartPointer<vtkPolyData> input = filtertesting::CADCone(32);
  CheckCADMesh("CAD cone", input, Measure(HexMesh(input)), 0.1);
}

void TestPillowing(const std::string& data)
{
  auto box = filtertesting::ReadSurface(data + "/box.vtp");
  const Measured with = Measure(HexMesh(box));
  const Measured without = Measure(HexMesh(box, [](vtkPolycubeHexMesher* m) { m->PillowingOff(); }));
  std::cout << "box: hexes with two or more boundary faces: " << with.HexesWithTwoBoundaryFaces << " with pillowing, "
            << without.HexesWithTwoBoundaryFaces << " without\n";
  CHECK_EQUAL(with.HexesWithTwoBoundaryFaces, 0);
  // Without pillowing every grid hex along the box's 12 edges has two or three boundary faces.
  CHECK(without.HexesWithTwoBoundaryFaces >= 12);
  CHECK(without.AllHexes);
  CHECK_EQUAL(Field(without.Mesh, "NumberOfInvertedCells"), 0.0);
  // The pillow layer: one hex per boundary quad of the grid.
  CHECK_EQUAL(with.Mesh->GetNumberOfCells(), without.Mesh->GetNumberOfCells() + without.BoundaryFaces);
}

// ProjectToSurface off: no smoothing stage moves a boundary vertex (the relaxation included), so the boundary
// is exactly where the mapping put it, as with no smoothing at all.
void TestProjectToSurfaceOff(const std::string& data)
{
  auto torus = filtertesting::ReadSurface(data + "/torus.vtp");
  const Measured mapped = Measure(HexMesh(torus, [](vtkPolycubeHexMesher* m) {
    m->ProjectToSurfaceOff();
    m->SetSmoothingIterations(0);
    m->SetOptimizationIterations(0);
  }));
  const Measured smoothed = Measure(HexMesh(torus, [](vtkPolycubeHexMesher* m) { m->ProjectToSurfaceOff(); }));
  CHECK(mapped.BoundaryVertices == smoothed.BoundaryVertices && !mapped.BoundaryVertices.empty());
  double moved = 0.0, interiorMoved = 0.0;
  for (vtkIdType v = 0; v < mapped.Mesh->GetNumberOfPoints() && v < smoothed.Mesh->GetNumberOfPoints(); ++v)
  {
    double a[3], b[3];
    mapped.Mesh->GetPoint(v, a);
    smoothed.Mesh->GetPoint(v, b);
    const double d = std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
    (mapped.BoundaryVertices.count(v) ? moved : interiorMoved) += d;
  }
  std::cout << "torus, ProjectToSurface off: boundary vertices moved by " << moved << " in all, interior by "
            << interiorMoved << "\n";
  CHECK_EQUAL(moved, 0.0);
  CHECK(interiorMoved > 0.0);
}

// BoundaryFitting: on a block with a fin thinner than the cells and on the dumbbell, the boundary follows the input
// more closely with it than without (Hausdorff and mean distance), and the mesh's worst hex is no worse: the
// fitting never lowers the minimum scaled Jacobian (HexSmoothing.h). Both on the first grid (no retry for a poor
// worst hex): the fin's first grid is near AcceptableScaledJacobian, and which side of it each mesh falls on would
// compare different grids.
void TestBoundaryFitting(const std::string& data)
{
  for (const char* name : { "finned_block", "dumbbell" })
  {
    auto input = filtertesting::ReadSurface(data + "/" + name + ".vtp");
    const Measured fitted = Measure(HexMesh(input, [](vtkPolycubeHexMesher* m) { m->SetAcceptableScaledJacobian(0.0); }));
    const Measured unfitted = Measure(HexMesh(input, [](vtkPolycubeHexMesher* m) {
      m->SetAcceptableScaledJacobian(0.0);
      m->BoundaryFittingOff();
    }));
    auto field = [](const Measured& m, const char* f) { return Field(m.Mesh, f); };
    std::printf("%s, boundary fitting on / off: Hausdorff %.4f / %.4f, mean distance %.5f / %.5f of the diagonal, "
                "scaled Jacobian min %.3f / %.3f, mean %.3f / %.3f\n",
      name, field(fitted, "RelativeHausdorffDistance"), field(unfitted, "RelativeHausdorffDistance"),
      field(fitted, "RelativeMeanDistance"), field(unfitted, "RelativeMeanDistance"),
      field(fitted, "MinScaledJacobian"), field(unfitted, "MinScaledJacobian"), field(fitted, "MeanScaledJacobian"),
      field(unfitted, "MeanScaledJacobian"));
    CHECK_EQUAL(field(fitted, "NumberOfInvertedCells"), 0.0);
    CHECK(field(fitted, "RelativeHausdorffDistance") < field(unfitted, "RelativeHausdorffDistance"));
    CHECK(field(fitted, "RelativeMeanDistance") < field(unfitted, "RelativeMeanDistance"));
    CHECK(field(fitted, "MinScaledJacobian") >= field(unfitted, "MinScaledJacobian"));
    CHECK(fitted.Mesh->GetNumberOfCells() == unfitted.Mesh->GetNumberOfCells());
  }
}

void TestCellSize(const std::string& data)
{
  auto lBlock = filtertesting::ReadSurface(data + "/l_block.vtp");
  auto coarse = HexMesh(lBlock, [](vtkPolycubeHexMesher* m) { m->SetCellSize(0.06); });
  auto fine = HexMesh(lBlock, [](vtkPolycubeHexMesher* m) { m->SetCellSize(0.03); });
  // Halving h multiplies the grid cells by about 8.
  const double ratio = Field(fine, "GridCells") / Field(coarse, "GridCells");
  std::cout << "l_block grid cells: " << Field(coarse, "GridCells") << " at h = 0.06, " << Field(fine, "GridCells")
            << " at 0.03 (ratio " << ratio << ")\n";
  CHECK(ratio > 5.0 && ratio < 11.0);
  auto target = HexMesh(lBlock, [](vtkPolycubeHexMesher* m) { m->SetTargetNumberOfCells(2000); });
  std::cout << "l_block with TargetNumberOfCells 2000: " << Field(target, "GridCells") << " grid cells\n";
  CHECK(Field(target, "GridCells") > 1000 && Field(target, "GridCells") < 3000);
}

// The quality retry: a grid whose worst hex is below AcceptableScaledJacobian is tried again with smaller cells and
// the best kept. No grid of the L-block reaches 1, so all five are tried, and the one kept is at least as good as
// the first; with 0, or the default 0.1 (its first grid's worst hex is far above), the first grid is kept. No grid
// of the box reaches 1 either, and none is better than its first, which is kept: GridAttempts still counts the five
// grids made, not the kept one's place.
void TestAcceptableScaledJacobian(const std::string& data)
{
  // At h = 0.06; a negative threshold leaves the filter's default.
  vtkNew<filtertesting::ProgressRecorder> progress;
  auto mesh = [&progress](vtkPolyData* surface, double acceptable = -1.0) {
    progress->Values.clear();
    return HexMesh(surface, [acceptable, &progress](vtkPolycubeHexMesher* m) {
      m->SetCellSize(0.06);
      if (acceptable >= 0.0)
      {
        m->SetAcceptableScaledJacobian(acceptable);
      }
      m->AddObserver(vtkCommand::ProgressEvent, progress);
    });
  };
  auto lBlock = filtertesting::ReadSurface(data + "/l_block.vtp");
  auto first = mesh(lBlock);
  auto onlyInverted = mesh(lBlock, 0.0);
  auto unreachable = mesh(lBlock, 1.0);
  // Five grids, and the progress bar never moves back.
  CHECK(std::is_sorted(progress->Values.begin(), progress->Values.end()));
  CHECK(!progress->Values.empty() && progress->Values.back() == 1.0);
  std::cout << "l_block at h = 0.06: worst hex " << Field(first, "MinScaledJacobian") << " in 1 grid; asking for 1: "
            << Field(unreachable, "MinScaledJacobian") << " after " << Field(unreachable, "GridAttempts")
            << " grids (cell " << Field(unreachable, "CellSize") << " against " << Field(first, "CellSize") << ")\n";
  CHECK_EQUAL(Field(first, "GridAttempts"), 1.0);
  CHECK(Field(first, "MinScaledJacobian") >= 0.1);
  CHECK_EQUAL(Field(onlyInverted, "GridAttempts"), 1.0);
  CHECK_EQUAL(Field(onlyInverted, "MinScaledJacobian"), Field(first, "MinScaledJacobian"));
  CHECK_EQUAL(Field(unreachable, "GridAttempts"), 5.0);
  CHECK_EQUAL(Field(unreachable, "NumberOfInvertedCells"), 0.0);
  CHECK(Field(unreachable, "MinScaledJacobian") >= Field(first, "MinScaledJacobian"));
  CHECK(Field(unreachable, "CellSize") <= Field(first, "CellSize"));

  auto box = filtertesting::ReadSurface(data + "/box.vtp");
  auto boxFirst = mesh(box);
  auto boxUnreachable = mesh(box, 1.0);
  std::cout << "box at h = 0.06, asking for 1: " << Field(boxUnreachable, "GridAttempts") << " grids, kept cell "
            << Field(boxUnreachable, "CellSize") << " (first " << Field(boxFirst, "CellSize") << "), worst hex "
            << Field(boxUnreachable, "MinScaledJacobian") << "\n";
  CHECK_EQUAL(Field(boxFirst, "GridAttempts"), 1.0);
  CHECK_EQUAL(Field(boxUnreachable, "CellSize"), Field(boxFirst, "CellSize"));
  CHECK_EQUAL(Field(boxUnreachable, "MinScaledJacobian"), Field(boxFirst, "MinScaledJacobian"));
  CHECK_EQUAL(Field(boxUnreachable, "GridAttempts"), 5.0);
}

void TestDeterminism(const std::string& data)
{
  auto torus = filtertesting::ReadSurface(data + "/torus.vtp");
  auto a = HexMesh(torus), b = HexMesh(torus);
  bool same = a->GetNumberOfPoints() == b->GetNumberOfPoints() && a->GetNumberOfCells() == b->GetNumberOfCells();
  for (vtkIdType p = 0; same && p < a->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    a->GetPoint(p, x);
    b->GetPoint(p, y);
    same = x[0] == y[0] && x[1] == y[1] && x[2] == y[2];
  }
  CHECK(same);
}

void TestProgressAndErrors(const std::string& data)
{
  auto box = filtertesting::ReadSurface(data + "/box.vtp");
  vtkNew<vtkGHBECVTPolycube> polycube;
  polycube->SetInputData(box);
  vtkNew<vtkPolycubeHexMesher> mesher;
  mesher->SetInputConnection(polycube->GetOutputPort(0));
  vtkNew<filtertesting::ProgressRecorder> progress;
  mesher->AddObserver(vtkCommand::ProgressEvent, progress);
  mesher->Update();
  CHECK(progress->Values.size() >= 10);
  CHECK(std::is_sorted(progress->Values.begin(), progress->Values.end()));
  CHECK_EQUAL(progress->Values.back(), 1.0);
  // Port 1: the same hexes on the polycube, with vertices at the parametric coordinates.
  vtkUnstructuredGrid* parametric = mesher->GetOutput(1);
  CHECK_EQUAL(parametric->GetNumberOfCells(), mesher->GetOutput(0)->GetNumberOfCells());
  double x[3], q[3];
  parametric->GetPoint(0, x);
  mesher->GetOutput(0)->GetPointData()->GetArray("ParametricCoordinates")->GetTuple(0, q);
  CHECK(x[0] == q[0] && x[1] == q[1] && x[2] == q[2]);

  // Not a polycube: a plain sphere.
  vtkNew<vtkSphereSource> sphere;
  sphere->Update();
  vtkNew<vtkPolycubeHexMesher> plain;
  plain->SetInputData(sphere->GetOutput());
  CHECK(filtertesting::FailsWith(plain, "connect output 0 of vtkGHBECVTPolycube"));
  // An invalid polycube: the same labelled box, marked invalid.
  vtkNew<vtkPolyData> invalid;
  invalid->DeepCopy(polycube->GetOutput(0));
  invalid->GetFieldData()->GetArray("PolycubeValid")->SetTuple1(0, 0);
  vtkNew<vtkPolycubeHexMesher> rejecting;
  rejecting->SetInputData(invalid);
  CHECK(filtertesting::FailsWith(rejecting, "The input polycube is not valid"));
  // Labels out of range.
  vtkNew<vtkPolyData> badLabels;
  badLabels->DeepCopy(polycube->GetOutput(0));
  badLabels->GetCellData()->GetArray("PolycubeLabel")->SetTuple1(3, 7);
  vtkNew<vtkPolycubeHexMesher> rejectingLabels;
  rejectingLabels->SetInputData(badLabels);
  CHECK(filtertesting::FailsWith(rejectingLabels, "is not in 0..5"));
  // Empty input: the shared check.
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkPolycubeHexMesher> rejectingEmpty;
  rejectingEmpty->SetInputData(empty);
  CHECK(filtertesting::FailsWith(rejectingEmpty, "empty"));
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cout << "usage: TestPolycubeHexMesher DATA_DIR\n";
    return 1;
  }
  const std::string data = argv[1];
  // The default cell size on the boxes; on the tubes (radius 0.2 to 0.3 for a diagonal of 3 to 4) a cell of 1.5%
  // of the diagonal, so that the flat boundary quads lose less than 2% of the volume (their sagitta ~ h² / 8r).
  TestModel(data, "box", 0, 0.03);
  TestModel(data, "l_block", 0, 0.03);
  TestModel(data, "parabola", 0, 0.015);
  TestModel(data, "t_junction", 0, 0.015);
  TestModel(data, "y_tubes", 0, 0.015);
  TestModel(data, "torus", 1, 0.015);
  TestModel(data, "cad_block", 1, 0.03);
  // A thin-featured model at the default cell size: the sphere's two ears (tubes of radius 0.08), arms of the polycube.
  TestModel(data, "eared_sphere", 0, 0.03);
  TestSurfaceDistance(data);
  TestCreaseDeviation(data);
  TestCADCylinder();
  TestCADCone();
  TestPillowing(data);
  TestProjectToSurfaceOff(data);
  TestBoundaryFitting(data);
  TestCellSize(data);
  TestAcceptableScaledJacobian(data);
  TestDeterminism(data);
  TestProgressAndErrors(data);
  return testharness::Finish("TestPolycubeHexMesher");
}
