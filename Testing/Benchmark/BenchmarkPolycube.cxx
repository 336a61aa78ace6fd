// Benchmark of vtkGHBECVTPolycube: per model, the skeleton's seconds, then with that skeleton the seconds of
// labeling, repair and deformation (of the pass kept), the whole filter's wall-clock seconds without the
// skeleton (both passes when it falls back to world axes) and those per 25k triangles (the target: under 1),
// charts, corners, validity and flipped triangles, for gHBECVT and HBECVT.
//   BenchmarkPolycube MODEL...
#include "../Cxx/FilterTesting.h"
#include "vtkCurveSkeleton.h"
#include "vtkGHBECVTPolycube.h"

#include <vtkFieldData.h>
#include <vtkStringArray.h>

#include <chrono>
#include <cstdio>

namespace
{
int Field(vtkPolyData* data, const char* name)
{
  return static_cast<int>(data->GetFieldData()->GetArray(name)->GetTuple1(0));
}
} // namespace

int main(int argc, char* argv[])
{
  std::printf("| model | triangles | skeleton s | labeling s | repair s | deformation s | filter s | per 25k tris s | "
              "frames | charts | corners | valid | flipped | HBECVT corners (valid) | why not valid |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---|\n");
  for (int a = 1; a < argc; ++a)
  {
    const std::string path = argv[a];
    auto input = filtertesting::ReadSurface(path);
    vtkNew<vtkCurveSkeleton> skeleton;
    skeleton->SetInputData(input);
    auto start = std::chrono::steady_clock::now();
    skeleton->Update();
    const double skeletonSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    vtkNew<vtkGHBECVTPolycube> polycube;
    polycube->SetInputConnection(0, skeleton->GetOutputPort(1));
    polycube->SetSkeletonConnection(skeleton->GetOutputPort(0));
    skeleton->Update();
    start = std::chrono::steady_clock::now();
    polycube->Update();
    const double polycubeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    vtkPolyData* out = polycube->GetOutput(0);
    vtkDataArray* seconds = out->GetFieldData()->GetArray("Seconds");
    vtkNew<vtkGHBECVTPolycube> world;
    world->SetInputData(input);
    world->SetUseCurveSkeleton(false);
    world->Update();
    std::string why;
    auto* reasons = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("InvalidReasons"));
    for (vtkIdType i = 0; reasons && i < reasons->GetNumberOfValues(); ++i)
    {
      why += (why.empty() ? "" : "; ") + reasons->GetValue(i);
    }
    const std::string name = path.substr(path.find_last_of('/') + 1);
    const double triangles = static_cast<double>(input->GetNumberOfCells());
    std::printf("| %s | %.0f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %s | %d | %d | %s | %d | %d (%s) | %s |\n",
      name.c_str(), triangles, skeletonSeconds, seconds->GetTuple1(0), seconds->GetTuple1(1), seconds->GetTuple1(2),
      polycubeSeconds, polycubeSeconds * 25000.0 / triangles, Field(out, "UsedCurveSkeleton") ? "skeleton" : "world", Field(out, "NumberOfCharts"),
      Field(out, "NumberOfCorners"),
      Field(out, "PolycubeValid") ? "yes" : "no", Field(out, "FlippedTriangles"),
      Field(world->GetOutput(0), "NumberOfCorners"), Field(world->GetOutput(0), "PolycubeValid") ? "yes" : "no",
      why.c_str());
    std::fflush(stdout);
  }
  return 0;
}
