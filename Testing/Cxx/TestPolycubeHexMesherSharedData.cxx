// The whole pipeline on the real surfaces of ../shared/data, fully automatic (vtkGHBECVTPolycube with its
// defaults, then vtkPolycubeHexMesher with its defaults): for each model hexes, min/mean scaled Jacobian,
// inverted hexes, Hausdorff distance and seconds. Zero inverted hexes on every model with a valid polycube,
// and a minimum and mean scaled Jacobian at least the authors' hand-assisted meshes' (fertility 0.202 / 0.798,
// rockerarm 0.101 / 0.817, hepta 0.242 / 0.897). The boundary fitting against the same mesher without it: a
// Hausdorff distance no larger, a worst hex no worse, the hepta's distance more than halved. A model without a
// valid polycube is reported, not meshed.
// Then fertility in three rotated poses where only a cube-aligned pose of its own gives a valid polycube (its axes
// rotated against the input's): where the lattice folded a short polycube edge (117°), where the default cells
// left a nearly flat hex (30° about z), and where the skeleton's frames gave the polycube and the lattice folded it
// (14.55°, with the patch layouts' earlier ε schedule): meshed all the same, with the authors' figures. Skipped when the folder is absent.
#include "FilterTesting.h"
#include "vtkGHBECVTPolycube.h"
#include "vtkPolycubeHexMesher.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnstructuredGrid.h>

#include <chrono>
#include <cstdio>
#include <fstream>

int main(int argc, char* argv[])
{
  const std::string shared = filtertesting::SharedDataOrSkip(argc, argv);
  if (shared.empty())
  {
    return 125;
  }
  const struct
  {
    const char* File;
    double ReferenceMinimum, ReferenceMean; // the authors' published meshes; 0 when none
  } models[] = { { "bunny_igl.obj", 0.0, 0.0 }, { "bust_hexgen.obj", 0.0, 0.0 }, { "eight.obj", 0.0, 0.0 },
    { "fertility_hexgen.obj", 0.202, 0.798 }, { "hepta_hexgen.obj", 0.242, 0.897 },
    { "rockerarm_hexgen.obj", 0.101, 0.817 } };
  int meshed = 0;
  for (const auto& model : models)
  {
    const std::string path = shared + "/" + model.File;
    if (!std::ifstream(path))
    {
      std::cout << "SKIP " << model.File << ": not present\n";
      continue;
    }
    vtkNew<vtkGHBECVTPolycube> polycube;
    polycube->SetInputData(filtertesting::ReadSurface(path));
    const auto start = std::chrono::steady_clock::now();
    polycube->Update();
    if (polycube->GetOutput(0)->GetFieldData()->GetArray("PolycubeValid")->GetTuple1(0) != 1.0)
    {
      std::cout << model.File << ": no valid polycube, not meshed\n";
      continue;
    }
    vtkNew<vtkPolycubeHexMesher> mesher;
    mesher->SetInputConnection(polycube->GetOutputPort(0));
    mesher->Update();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    vtkUnstructuredGrid* mesh = mesher->GetOutput(0);
    auto field = [mesh](const char* name) { return mesh->GetFieldData()->GetArray(name)->GetTuple1(0); };
    std::printf("%s: %lld hexes, scaled Jacobian min %.3f mean %.3f, %d inverted, Hausdorff %.4f of the diagonal, "
                "%.2f s (polycube and hex mesh)\n",
      model.File, static_cast<long long>(mesh->GetNumberOfCells()), field("MinScaledJacobian"),
      field("MeanScaledJacobian"), static_cast<int>(field("NumberOfInvertedCells")), field("RelativeHausdorffDistance"),
      seconds);
    CHECK(mesh->GetNumberOfCells() > 0);
    ++meshed;
    CHECK_EQUAL(field("NumberOfInvertedCells"), 0.0);
    CHECK(field("MinScaledJacobian") >= model.ReferenceMinimum);
    CHECK(field("MeanScaledJacobian") >= model.ReferenceMean);

    // The boundary fitting brings the boundary no farther from the input and the worst hex no lower; on the
    // hepta, whose tabs' tips and edges the mapping misses, it more than halves the Hausdorff distance.
    vtkNew<vtkPolycubeHexMesher> unfitted;
    unfitted->SetInputConnection(polycube->GetOutputPort(0));
    unfitted->BoundaryFittingOff();
    unfitted->Update();
    vtkUnstructuredGrid* without = unfitted->GetOutput(0);
    auto fieldWithout = [without](const char* name) { return without->GetFieldData()->GetArray(name)->GetTuple1(0); };
    std::printf("  without the boundary fitting: Hausdorff %.4f, mean distance %.5f, scaled Jacobian min %.3f mean "
                "%.3f; with it: mean distance %.5f\n",
      fieldWithout("RelativeHausdorffDistance"), fieldWithout("RelativeMeanDistance"), fieldWithout("MinScaledJacobian"),
      fieldWithout("MeanScaledJacobian"), field("RelativeMeanDistance"));
    CHECK(field("RelativeHausdorffDistance") <= fieldWithout("RelativeHausdorffDistance"));
    CHECK(field("MinScaledJacobian") >= fieldWithout("MinScaledJacobian"));
    if (std::string(model.File) == "hepta_hexgen.obj")
    {
      CHECK(field("RelativeHausdorffDistance") < 0.5 * fieldWithout("RelativeHausdorffDistance"));
    }
  }
  std::cout << meshed << " of 6 models meshed\n";
  const std::string fertility = shared + "/fertility_hexgen.obj";
  // At 117° the lattice folded a short polycube edge, which the quantization's patch untangling unfolds; at 30°
  // about z the default cells left a hex of scaled Jacobian 0.05, below AcceptableScaledJacobian; at 14.55° the
  // skeleton's frames gave a valid polycube of 44 corners that folded on the lattice at every cell size until the
  // quantization untangled patches. With the patch layouts' ε schedule (PatchUntangling.cxx) the skeleton's frames
  // give fertility no valid polycube there (its cube-aligned pose does), and in only one of 90 random poses
  // (Testing/Benchmark/random_poses.py --polycube --seeds 0 90: seed 44, 29 charts and 62 corners, whose first grid's
  // worst hex is 0.188, below the authors' minimum).
  struct Pose
  {
    double Degrees, Axis[3];
  };
  const Pose poses[] = { { 117.0, { 0.3, -0.8, 0.5 } }, { 30.0, { 0.0, 0.0, 1.0 } }, { 14.55, { -0.65, -0.17, 1.66 } } };
  vtkSmartPointer<vtkPolyData> surface;
  if (std::ifstream(fertility))
  {
    surface = filtertesting::ReadSurface(fertility);
  }
  for (const Pose& pose : poses)
  {
    if (!surface)
    {
      break;
    }
    vtkNew<vtkTransform> rotation;
    rotation->RotateWXYZ(pose.Degrees, pose.Axis[0], pose.Axis[1], pose.Axis[2]);
    vtkNew<vtkTransformPolyDataFilter> posed;
    posed->SetInputData(surface);
    posed->SetTransform(rotation);
    vtkNew<vtkGHBECVTPolycube> polycube;
    polycube->SetInputConnection(posed->GetOutputPort());
    vtkNew<vtkPolycubeHexMesher> mesher;
    mesher->SetInputConnection(polycube->GetOutputPort(0));
    mesher->Update();
    vtkFieldData* labeled = polycube->GetOutput(0)->GetFieldData();
    vtkDataArray* frame = labeled->GetArray("PolycubeFrame");
    vtkUnstructuredGrid* mesh = mesher->GetOutput(0);
    CHECK_EQUAL(labeled->GetArray("PolycubeValid")->GetTuple1(0), 1.0);
    CHECK(frame->GetTuple1(0) != 1.0); // a pose of its own
    CHECK(mesh->GetNumberOfCells() > 0);
    if (mesh->GetNumberOfCells() > 0)
    {
      auto field = [mesh](const char* name) { return mesh->GetFieldData()->GetArray(name)->GetTuple1(0); };
      std::printf("fertility rotated %.2f°: %lld hexes, scaled Jacobian min %.3f mean %.3f, %d inverted, Hausdorff "
                  "%.4f of the diagonal, grid attempts %d\n",
        pose.Degrees, static_cast<long long>(mesh->GetNumberOfCells()), field("MinScaledJacobian"),
        field("MeanScaledJacobian"), static_cast<int>(field("NumberOfInvertedCells")),
        field("RelativeHausdorffDistance"), static_cast<int>(field("GridAttempts")));
      CHECK_EQUAL(field("NumberOfInvertedCells"), 0.0);
      CHECK(field("MinScaledJacobian") >= 0.202);
      CHECK(field("MeanScaledJacobian") >= 0.798);
    }
  }
  return testharness::Finish("TestPolycubeHexMesherSharedData");
}
