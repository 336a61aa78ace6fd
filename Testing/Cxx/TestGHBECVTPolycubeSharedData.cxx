// vtkGHBECVTPolycube on the real surfaces of ../shared/data with its defaults and no hand edits: for each model
// charts, corners, validity, flipped triangles and seconds; valid on all 6 models (the issue asks for at least
// 4; the bar is what is measured, so that a regression shows), each valid one
// with no flipped triangle and every chart a polycube face (a valid labeling). Then each model again in three
// fixed rotated poses, all 18 valid: the cube-aligned poses the filter falls back to make validity depend on the
// shape, not on the coordinates it came in (without them, 11 of 18 random rotations of these models were
// valid). In the third, 30° about z, fertility is valid neither in the skeleton's frames nor in world axes, and
// the first four of those poses fail too. Every one of them at the stages' first reach. Last, the bunny
// Loop-subdivided once (27,864 triangles): valid at the first reach with both ears as arms (with a global chart
// floor alone its ears merged into the head, whose folds then spanned twice the vertex rings and needed twice the
// reach; Filters.TestGHBECVTPolycube keeps a surface that needs it, the Y tubes subdivided twice). Then each model with noise of RMS half an edge length along its
// normals: all six valid, at least four of them (as measured) only from a smoothed copy — the bust, eight and the
// rocker arm at 10 λ|μ iterations, fertility at 270. The skeleton's branches by anatomy: the bunny's two ears,
// homer's arms, legs and head; cheburashka valid on its own surface in the skeleton's frames. Skipped when the
// folder is absent.
#include "FilterTesting.h"
#include "vtkGHBECVTPolycube.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkLoopSubdivisionFilter.h>
#include <vtkStringArray.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTrivialProducer.h>

#include <chrono>
#include <cstdio>

namespace
{
// vtkGHBECVTPolycube with its defaults on what `input` makes: its Labeled Surface, and the seconds it took.
struct PolycubeRun
{
  vtkSmartPointer<vtkPolyData> Labeled;
  double Seconds = 0.0;
  int Value(const char* name) const
  {
    return static_cast<int>(this->Labeled->GetFieldData()->GetArray(name)->GetTuple1(0));
  }
};

PolycubeRun RunPolycube(vtkAlgorithm* input)
{
  vtkNew<vtkGHBECVTPolycube> polycube;
  polycube->SetInputConnection(input->GetOutputPort());
  input->Update();
  const auto start = std::chrono::steady_clock::now();
  polycube->Update();
  PolycubeRun run;
  run.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.Labeled = polycube->GetOutput(0);
  return run;
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string shared = filtertesting::SharedDataOrSkip(argc, argv);
  if (shared.empty())
  {
    return 125;
  }
  const char* models[] = { "bunny_igl.obj", "bust_hexgen.obj", "eight.obj", "fertility_hexgen.obj",
    "hepta_hexgen.obj", "rockerarm_hexgen.obj" };
  // (angle in degrees, axis): none, then three arbitrary rotations.
  const double poses[][4] = { { 0.0, 0.0, 0.0, 1.0 }, { 117.0, 0.3, -0.8, 0.5 }, { 63.0, -0.6, 0.2, 0.77 },
    { 30.0, 0.0, 0.0, 1.0 } };
  int valid = 0, present = 0, rotatedValid = 0, rotated = 0;
  for (const char* model : models)
  {
    const std::string path = shared + "/" + model;
    if (!std::ifstream(path))
    {
      std::cout << "SKIP " << model << ": not present\n";
      continue;
    }
    ++present;
    vtkSmartPointer<vtkPolyData> surface = filtertesting::ReadSurface(path);
    for (const auto& pose : poses)
    {
      vtkNew<vtkTransform> rotation;
      rotation->RotateWXYZ(pose[0], pose[1], pose[2], pose[3]);
      vtkNew<vtkTransformPolyDataFilter> posed;
      posed->SetInputData(surface);
      posed->SetTransform(rotation);
      const PolycubeRun run = RunPolycube(posed);
      vtkFieldData* field = run.Labeled->GetFieldData();
      auto value = [&run](const char* name) { return run.Value(name); };
      std::string why;
      auto* reasons = vtkStringArray::SafeDownCast(field->GetAbstractArray("InvalidReasons"));
      for (vtkIdType i = 0; reasons && i < reasons->GetNumberOfValues(); ++i)
      {
        why += (why.empty() ? "" : "; ") + reasons->GetValue(i);
      }
      // The polycube's axes: the world's, or a pose of the surface's own (PolycubeFrame not the identity).
      vtkDataArray* frame = field->GetArray("PolycubeFrame");
      const bool ownPose = frame->GetTuple1(0) != 1.0 || frame->GetTuple1(4) != 1.0 || frame->GetTuple1(8) != 1.0;
      std::printf("%s rotated %.0f°: %d charts, %d corners, %d arms of %d branches, valid %d, %d flipped, %s, %.1f s%s%s\n",
        model, pose[0], value("NumberOfCharts"), value("NumberOfCorners"), value("NumberOfArms"),
        value("NumberOfBranches"), value("PolycubeValid"), value("FlippedTriangles"),
        value("UsedCurveSkeleton") ? "skeleton frames" : (ownPose ? "cube-aligned pose" : "world axes"), run.Seconds,
        why.empty() ? "" : ": ", why.c_str());
      if (std::string(model) == "bunny_igl.obj" && pose[0] == 0.0)
      {
        // Its ears, each a polycube arm; its trunk is the body. (Rotated, CGAL's skeleton differs at rounding level
        // and can keep a twig of the tail: 3 branches at 117° and 30°.)
        CHECK_EQUAL(value("NumberOfBranches"), 2);
        CHECK_EQUAL(value("NumberOfArms"), 2);
      }
      if (value("PolycubeValid") == 1)
      {
        (pose[0] == 0.0 ? valid : rotatedValid) += 1;
        CHECK_EQUAL(value("FlippedTriangles"), 0);
        CHECK(reasons == nullptr || reasons->GetNumberOfValues() == 0);
        CHECK(value("NumberOfCorners") >= 8); // a polycube has at least a cube's corners
        CHECK_EQUAL(value("SearchReach"), 1);
      }
      rotated += pose[0] == 0.0 ? 0 : 1;
    }
  }
  std::cout << valid << " of " << present << " models give a valid polycube, " << rotatedValid << " of " << rotated
            << " rotated copies\n";
  if (std::ifstream(shared + "/bunny_igl.obj"))
  {
    vtkNew<vtkLoopSubdivisionFilter> subdivision;
    subdivision->SetInputData(filtertesting::ReadSurface(shared + "/bunny_igl.obj"));
    subdivision->SetNumberOfSubdivisions(1);
    const PolycubeRun run = RunPolycube(subdivision);
    std::printf("bunny_igl.obj Loop-subdivided once (%lld triangles): %d charts, %d corners, %d arms of %d branches, "
                "valid %d, %d flipped, reach %d, %.1f s with the skeleton\n",
      static_cast<long long>(run.Labeled->GetNumberOfCells()), run.Value("NumberOfCharts"),
      run.Value("NumberOfCorners"), run.Value("NumberOfArms"), run.Value("NumberOfBranches"),
      run.Value("PolycubeValid"), run.Value("FlippedTriangles"), run.Value("SearchReach"), run.Seconds);
    CHECK_EQUAL(run.Value("PolycubeValid"), 1);
    CHECK_EQUAL(run.Value("FlippedTriangles"), 0);
    CHECK(run.Value("NumberOfBranches") >= 2); // the ears, and on this finer mesh CGAL keeps a twig of the tail
    CHECK_EQUAL(run.Value("NumberOfArms"), run.Value("NumberOfBranches"));
  }
  // Noise: each model with its vertices moved along their normals by uniform noise of RMS half an edge length.
  int noisyValid = 0, smoothed = 0;
  for (const char* name : { "bunny_igl.obj", "bust_hexgen.obj", "eight.obj", "fertility_hexgen.obj", "hepta_hexgen.obj",
         "rockerarm_hexgen.obj" })
  {
    if (!std::ifstream(shared + "/" + name))
    {
      continue;
    }
    vtkNew<vtkTrivialProducer> noisy;
    noisy->SetOutput(filtertesting::NoisyAlongNormals(filtertesting::ReadSurface(shared + "/" + name), 0.5, 11));
    const PolycubeRun run = RunPolycube(noisy);
    std::printf("%s with noise of half an edge: %d charts, %d corners, valid %d, %d flipped, smoothing %d, %.1f s\n",
      name, run.Value("NumberOfCharts"), run.Value("NumberOfCorners"), run.Value("PolycubeValid"),
      run.Value("FlippedTriangles"), run.Value("SmoothingIterations"), run.Seconds);
    CHECK_EQUAL(run.Value("PolycubeValid"), 1);
    CHECK_EQUAL(run.Value("FlippedTriangles"), 0);
    noisyValid += run.Value("PolycubeValid");
    smoothed += run.Value("SmoothingIterations") > 0 ? 1 : 0;
  }
  std::cout << noisyValid << " noisy models give a valid polycube, " << smoothed << " of them from a smoothed copy\n";
  if (present == 6)
  {
    CHECK(smoothed >= 4); // as measured: no pass, pose or reach makes four of them valid as they are
    CHECK(valid == 6);
    CHECK(rotatedValid == 18);
  }
  // Homer's branches: two arms, two legs and the head (PolycubeArms.h), whichever label space makes its polycube.
  if (std::ifstream(shared + "/homer.obj"))
  {
    vtkNew<vtkTrivialProducer> homer;
    homer->SetOutput(filtertesting::ReadSurface(shared + "/homer.obj"));
    const PolycubeRun run = RunPolycube(homer);
    std::printf("homer.obj: %d arms of %d branches, valid %d\n", run.Value("NumberOfArms"),
      run.Value("NumberOfBranches"), run.Value("PolycubeValid"));
    CHECK_EQUAL(run.Value("NumberOfBranches"), 5);
    CHECK_EQUAL(run.Value("PolycubeValid"), 1);
  }
  // Cheburashka, whose stubby arms (2.1 radii long) and large ears are branches: valid on its own surface, in the
  // skeleton's frames, with no smoothed copy (LabelSpace.cxx's BranchBlendRadii); its ears are arms.
  if (std::ifstream(shared + "/cheburashka.obj"))
  {
    vtkNew<vtkTrivialProducer> cheburashka;
    cheburashka->SetOutput(filtertesting::ReadSurface(shared + "/cheburashka.obj"));
    const PolycubeRun run = RunPolycube(cheburashka);
    std::printf("cheburashka.obj: %d arms of %d branches, valid %d, skeleton frames %d, smoothing %d, %.1f s\n",
      run.Value("NumberOfArms"), run.Value("NumberOfBranches"), run.Value("PolycubeValid"),
      run.Value("UsedCurveSkeleton"), run.Value("SmoothingIterations"), run.Seconds);
    CHECK_EQUAL(run.Value("PolycubeValid"), 1);
    CHECK_EQUAL(run.Value("UsedCurveSkeleton"), 1);
    CHECK_EQUAL(run.Value("SmoothingIterations"), 0);
    CHECK_EQUAL(run.Value("NumberOfBranches"), 5);
    CHECK(run.Value("NumberOfArms") >= 2);
  }
  return testharness::Finish("TestGHBECVTPolycubeSharedData");
}
