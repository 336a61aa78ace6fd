// Benchmark of vtkGHBECVTPolycube: per model, the skeleton's seconds, then with that skeleton the seconds of
// labeling, repair and deformation (of the pass kept), the whole filter's wall-clock seconds without the
// skeleton (both passes when it falls back to world axes) and those per 25k triangles (the target: under 1),
// charts, corners, validity and flipped triangles, for gHBECVT and HBECVT. The filter runs three times (its
// output is the same each time); the stage seconds and "filter s" are the fastest run's, "slowest per 25k s"
// is the slowest run's per 25k triangles, so that the spread of this VM shows beside the figure, and "kept
// pass per 25k s" is the fastest run's labeling + repair + deformation per 25k triangles: the issue's measure
// of the target, narrower than the whole filter's.
//   BenchmarkPolycube MODEL...
#include "../Cxx/FilterTesting.h"
#include "vtkCurveSkeleton.h"
#include "vtkGHBECVTPolycube.h"

#include <vtkFieldData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace
{
constexpr int Runs = 3;

int Field(vtkPolyData* data, const char* name)
{
  return static_cast<int>(data->GetFieldData()->GetArray(name)->GetTuple1(0));
}
} // namespace

int main(int argc, char* argv[])
{
  std::printf("| model | triangles | skeleton s | labeling s | repair s | deformation s | filter s | per 25k tris s | "
              "slowest per 25k s | kept pass per 25k s | frames | charts | corners | valid | flipped | "
              "HBECVT corners (valid) | why not valid |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---|\n");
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
    double polycubeSeconds = 1e300, slowestSeconds = 0.0, stages[3] = { 0.0, 0.0, 0.0 };
    for (int run = 0; run < Runs; ++run)
    {
      polycube->Modified();
      start = std::chrono::steady_clock::now();
      polycube->Update();
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      slowestSeconds = std::max(slowestSeconds, wall);
      if (wall < polycubeSeconds)
      {
        polycubeSeconds = wall;
        vtkDataArray* seconds = polycube->GetOutput(0)->GetFieldData()->GetArray("Seconds");
        for (int k = 0; k < 3; ++k)
        {
          stages[k] = seconds->GetTuple1(k);
        }
      }
    }
    vtkPolyData* out = polycube->GetOutput(0);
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
    const double per25k = 25000.0 / triangles;
    std::printf("| %s | %.0f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %s | %d | %d | %s | %d | %d (%s) "
                "| %s |\n",
      name.c_str(), triangles, skeletonSeconds, stages[0], stages[1], stages[2], polycubeSeconds,
      polycubeSeconds * per25k, slowestSeconds * per25k, (stages[0] + stages[1] + stages[2]) * per25k,
      Field(out, "UsedCurveSkeleton") ? "skeleton" : "world", Field(out, "NumberOfCharts"),
      Field(out, "NumberOfCorners"), Field(out, "PolycubeValid") ? "yes" : "no", Field(out, "FlippedTriangles"),
      Field(world->GetOutput(0), "NumberOfCorners"), Field(world->GetOutput(0), "PolycubeValid") ? "yes" : "no",
      why.c_str());
    std::fflush(stdout);
  }
  return 0;
}
