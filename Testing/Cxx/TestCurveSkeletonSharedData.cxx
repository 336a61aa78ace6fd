// vtkCurveSkeleton on the real surfaces of ../shared/data: the number of independent cycles of the skeleton
// graph equals the genus of the surface (README of the shared data). Skipped when the folder is absent.
#include "FilterTesting.h"
#include "vtkCurveSkeleton.h"

#include <vtkFieldData.h>

#include <chrono>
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
    int Genus;
  } models[] = { { "bunny_igl.obj", 0 }, { "bust_hexgen.obj", 0 }, { "eight.obj", 2 },
    { "fertility_hexgen.obj", 4 }, { "hepta_hexgen.obj", 0 }, { "rockerarm_hexgen.obj", 1 } };
  for (const auto& model : models)
  {
    const std::string path = shared + "/" + model.File;
    if (!std::ifstream(path))
    {
      std::cout << "SKIP " << model.File << ": not present\n";
      continue;
    }
    auto input = filtertesting::ReadSurface(path);
    vtkNew<vtkCurveSkeleton> filter;
    filter->SetInputData(input);
    const auto start = std::chrono::steady_clock::now();
    filter->Update();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    vtkPolyData* skeleton = filter->GetOutput(0);
    const vtkIdType cycles = skeleton->GetNumberOfLines() - skeleton->GetNumberOfPoints() + 1;
    std::cout << model.File << ": " << input->GetNumberOfCells() << " triangles, " << skeleton->GetNumberOfPoints()
              << " skeleton points, " << cycles << " cycles (genus " << model.Genus << "), " << seconds << " s\n";
    CHECK_EQUAL(cycles, vtkIdType(model.Genus));
    CHECK_EQUAL(static_cast<int>(skeleton->GetFieldData()->GetArray("NumberOfCycles")->GetTuple1(0)), model.Genus);
  }
  return testharness::Finish("TestCurveSkeletonSharedData");
}
