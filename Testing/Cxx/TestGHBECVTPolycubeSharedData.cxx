// vtkGHBECVTPolycube on the real surfaces of ../shared/data with its defaults and no hand edits: for each model
// charts, corners, validity, flipped triangles and seconds; valid on all 6 models (the issue asks for at least
// 4; the bar is what is measured, so that a regression shows), each valid one
// with no flipped triangle and every chart a polycube face (a valid labeling). Skipped when the folder is absent.
#include "FilterTesting.h"
#include "vtkGHBECVTPolycube.h"

#include <vtkFieldData.h>
#include <vtkStringArray.h>

#include <chrono>
#include <cstdio>

int main(int argc, char* argv[])
{
  const std::string shared = filtertesting::SharedDataOrSkip(argc, argv);
  if (shared.empty())
  {
    return 125;
  }
  const char* models[] = { "bunny_igl.obj", "bust_hexgen.obj", "eight.obj", "fertility_hexgen.obj",
    "hepta_hexgen.obj", "rockerarm_hexgen.obj" };
  int valid = 0, present = 0;
  for (const char* model : models)
  {
    const std::string path = shared + "/" + model;
    if (!std::ifstream(path))
    {
      std::cout << "SKIP " << model << ": not present\n";
      continue;
    }
    ++present;
    vtkNew<vtkGHBECVTPolycube> polycube;
    polycube->SetInputData(filtertesting::ReadSurface(path));
    const auto start = std::chrono::steady_clock::now();
    polycube->Update();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    vtkFieldData* field = polycube->GetOutput(0)->GetFieldData();
    auto value = [field](const char* name) { return static_cast<int>(field->GetArray(name)->GetTuple1(0)); };
    std::string why;
    auto* reasons = vtkStringArray::SafeDownCast(field->GetAbstractArray("InvalidReasons"));
    for (vtkIdType i = 0; reasons && i < reasons->GetNumberOfValues(); ++i)
    {
      why += (why.empty() ? "" : "; ") + reasons->GetValue(i);
    }
    std::printf("%s: %d charts, %d corners, valid %d, %d flipped, %s frames, %.1f s%s%s\n", model,
      value("NumberOfCharts"), value("NumberOfCorners"), value("PolycubeValid"), value("FlippedTriangles"),
      value("UsedCurveSkeleton") ? "skeleton" : "world", seconds, why.empty() ? "" : ": ", why.c_str());
    if (value("PolycubeValid") == 1)
    {
      ++valid;
      CHECK_EQUAL(value("FlippedTriangles"), 0);
      CHECK(reasons == nullptr || reasons->GetNumberOfValues() == 0);
      CHECK(value("NumberOfCorners") >= 8); // a polycube has at least a cube's corners
    }
  }
  std::cout << valid << " of " << present << " models give a valid polycube\n";
  if (present == 6)
  {
    CHECK(valid == 6);
  }
  return testharness::Finish("TestGHBECVTPolycubeSharedData");
}
