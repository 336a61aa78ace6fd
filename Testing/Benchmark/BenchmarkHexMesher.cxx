// Benchmark of the whole pipeline and of vtkPolycubeHexMesher.
//   BenchmarkHexMesher [--target N] MODEL...  per model: seconds of skeleton, polycube, and the mesher's stages
//                                          (quantization + grid, mapping, pillowing, smoothing, quality), hexes,
//                                          min/mean scaled Jacobian, inverted, Hausdorff / diagonal; with
//                                          --target, the mesher's TargetNumberOfCells is N (else its defaults)
//   BenchmarkHexMesher --scaling MODEL     the mesher at cell sizes 0.04, 0.02, 0.01, 0.005 of the diagonal
//                                          (h halved three times): hexes, seconds, peak memory (each size in
//                                          its own process, so that the peaks are its own)
#include "../Cxx/FilterTesting.h"
#include "vtkCurveSkeleton.h"
#include "vtkGHBECVTPolycube.h"
#include "vtkPolycubeHexMesher.h"

#include <vtkFieldData.h>
#include <vtkUnstructuredGrid.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace
{
double Since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double Field(vtkDataObject* data, const char* name, int component = 0)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a ? a->GetComponent(component, 0) : -1.0;
}

double Tuple(vtkDataObject* data, const char* name, int tuple)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a && tuple < a->GetNumberOfTuples() ? a->GetTuple1(tuple) : -1.0;
}

int Table(int argc, char* argv[])
{
  std::printf("| model | triangles | skeleton s | polycube s | grid s | mapping s | pillowing s | smoothing s | "
              "quality s | total s | hexes | min SJ | mean SJ | inverted | Hausdorff / diagonal |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  int target = 0;
  for (int a = 1; a < argc; ++a)
  {
    if (std::strcmp(argv[a], "--target") == 0 && a + 1 < argc)
    {
      target = std::atoi(argv[++a]);
      continue;
    }
    const std::string path = argv[a];
    const std::string name = path.substr(path.find_last_of('/') + 1);
    auto input = filtertesting::ReadSurface(path);
    const auto start = std::chrono::steady_clock::now();
    vtkNew<vtkCurveSkeleton> skeleton;
    skeleton->SetInputData(input);
    skeleton->Update();
    const double skeletonSeconds = Since(start);
    vtkNew<vtkGHBECVTPolycube> polycube;
    polycube->SetInputConnection(0, skeleton->GetOutputPort(1));
    polycube->SetSkeletonConnection(skeleton->GetOutputPort(0));
    auto polycubeStart = std::chrono::steady_clock::now();
    polycube->Update();
    const double polycubeSeconds = Since(polycubeStart);
    if (Field(polycube->GetOutput(0), "PolycubeValid") != 1.0)
    {
      std::printf("| %s | %lld | %.2f | %.2f | – | – | – | – | – | %.2f | no valid polycube | | | | |\n", name.c_str(),
        static_cast<long long>(input->GetNumberOfCells()), skeletonSeconds, polycubeSeconds, Since(start));
      std::fflush(stdout);
      continue;
    }
    vtkNew<vtkPolycubeHexMesher> mesher;
    mesher->SetInputConnection(polycube->GetOutputPort(0));
    mesher->SetTargetNumberOfCells(target);
    mesher->Update();
    const double total = Since(start);
    vtkUnstructuredGrid* mesh = mesher->GetOutput(0);
    std::printf("| %s | %lld | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %lld | %.3f | %.3f | %d | %.4f |\n",
      name.c_str(), static_cast<long long>(input->GetNumberOfCells()), skeletonSeconds, polycubeSeconds,
      Tuple(mesh, "Seconds", 0), Tuple(mesh, "Seconds", 1), Tuple(mesh, "Seconds", 2), Tuple(mesh, "Seconds", 3),
      Tuple(mesh, "Seconds", 4), total, static_cast<long long>(mesh->GetNumberOfCells()),
      Field(mesh, "MinScaledJacobian"), Field(mesh, "MeanScaledJacobian"),
      static_cast<int>(Field(mesh, "NumberOfInvertedCells")), Field(mesh, "RelativeHausdorffDistance"));
    std::fflush(stdout);
  }
  return 0;
}

int Scaling(const std::string& path)
{
  std::printf("| cell size / diagonal | hexes | mesher s | peak memory MiB | min SJ | mean SJ | inverted |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|\n");
  std::fflush(stdout);
  for (double cellSize : { 0.04, 0.02, 0.01, 0.005 })
  {
    const pid_t child = fork();
    if (child == 0)
    {
      vtkNew<vtkGHBECVTPolycube> polycube;
      polycube->SetInputData(filtertesting::ReadSurface(path));
      polycube->Update();
      vtkNew<vtkPolycubeHexMesher> mesher;
      mesher->SetInputConnection(polycube->GetOutputPort(0));
      mesher->SetCellSize(cellSize);
      const auto start = std::chrono::steady_clock::now();
      mesher->Update();
      const double seconds = Since(start);
      rusage usage;
      getrusage(RUSAGE_SELF, &usage);
      vtkUnstructuredGrid* mesh = mesher->GetOutput(0);
      std::printf("| %.3f | %lld | %.2f | %.0f | %.3f | %.3f | %d |\n", cellSize,
        static_cast<long long>(mesh->GetNumberOfCells()), seconds, usage.ru_maxrss / 1024.0,
        Field(mesh, "MinScaledJacobian"), Field(mesh, "MeanScaledJacobian"),
        static_cast<int>(Field(mesh, "NumberOfInvertedCells")));
      std::fflush(stdout);
      _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
  }
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc == 3 && std::strcmp(argv[1], "--scaling") == 0)
  {
    return Scaling(argv[2]);
  }
  return Table(argc, argv);
}
