// Benchmark: vtkCurveSkeleton (input check, CGAL contraction, correspondence, pruning, frames, VTK output)
// against a bare call of CGAL's extract_mean_curvature_flow_skeleton on the same mesh. Prints a table.
//   BenchmarkCurveSkeleton [REPEATS] MODEL...
// Each time is the best of REPEATS runs (default 3), in seconds of wall time.
#include "../Cxx/FilterTesting.h"
#include "BenchmarkMesh.h"
#include "Skeleton/MeanCurvatureSkeleton.h"
#include "vtkCurveSkeleton.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
template <class F>
double BestOf(int repeats, F&& f)
{
  double best = 1e300;
  for (int r = 0; r < repeats; ++r)
  {
    const auto start = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}
} // namespace

int main(int argc, char* argv[])
{
  int first = 1, repeats = 3;
  if (argc > 1 && std::string(argv[1]).find_first_not_of("0123456789") == std::string::npos)
  {
    repeats = std::max(1, std::atoi(argv[1]));
    first = 2;
  }
  std::printf("| model | triangles | skeleton points (ours / CGAL) | seconds ours | seconds CGAL alone | ratio |\n");
  std::printf("|---|---:|---:|---:|---:|---:|\n");
  for (int a = first; a < argc; ++a)
  {
    const std::string path = argv[a];
    vtkSmartPointer<vtkPolyData> surface = filtertesting::ReadSurface(path);
    if (!surface || surface->GetNumberOfPolys() == 0)
    {
      std::printf("| %s | (could not be read) | | | | |\n", path.c_str());
      continue;
    }
    // The same arrays for the bare call (the files are clean: no repair changes them).
    const polycubehex::TriangleMesh mesh = ToTriangleMesh(surface);
    vtkIdType oursPoints = 0;
    const double ours = BestOf(repeats, [&]() {
      vtkNew<vtkCurveSkeleton> filter;
      filter->SetInputData(surface);
      filter->Update();
      oursPoints = filter->GetOutput(0)->GetNumberOfPoints();
    });
    int cgalPoints = 0;
    const double cgal = BestOf(repeats, [&]() {
      cgalPoints = polycubehex::ExtractMeanCurvatureSkeletonWithCGALDefaults(mesh).NumberOfPoints();
    });
    const std::string name = path.substr(path.find_last_of('/') + 1);
    std::printf("| %s | %lld | %lld / %d | %.3f | %.3f | %.2f |\n", name.c_str(),
      static_cast<long long>(mesh.Triangles.size()), static_cast<long long>(oursPoints), cgalPoints, ours, cgal,
      ours / cgal);
    std::fflush(stdout);
  }
  return 0;
}
