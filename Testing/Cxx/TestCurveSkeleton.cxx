// vtkCurveSkeleton on the Data models: topology of the graph, radii, frames, correspondence, determinism and
// progress, each against a closed-form expectation of the model.
#include "FilterTesting.h"
#include "vtkCurveSkeleton.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkMath.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
struct Run
{
  vtkSmartPointer<vtkPolyData> Skeleton;
  vtkSmartPointer<vtkPolyData> Surface;
  std::vector<double> Progress;
};

Run Skeletonize(vtkPolyData* input)
{
  vtkNew<vtkCurveSkeleton> filter;
  vtkNew<filtertesting::ProgressRecorder> progress;
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  filter->SetInputData(input);
  filter->Update();
  Run run;
  run.Skeleton = filter->GetOutput(0);
  run.Surface = filter->GetOutput(1);
  run.Progress = progress->Values;
  return run;
}

std::vector<int> Degrees(vtkPolyData* skeleton)
{
  vtkDataArray* degree = skeleton->GetPointData()->GetArray("Degree");
  std::vector<int> result(skeleton->GetNumberOfPoints());
  for (vtkIdType i = 0; i < skeleton->GetNumberOfPoints(); ++i)
  {
    result[i] = static_cast<int>(degree->GetTuple1(i));
  }
  return result;
}

int FieldValue(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? static_cast<int>(array->GetTuple1(0)) : -1;
}

double Diagonal(vtkPolyData* data)
{
  return data->GetLength();
}

double Angle(const double a[3], const double b[3])
{
  return std::acos(std::max(-1.0, std::min(1.0, vtkMath::Dot(a, b))));
}

// Frames orthonormal to 1e-9 and right-handed; along every edge between two chain points the normal-plane
// axis turns by no more than the tangent does (parallel transport adds no twist), except where a cycle
// closes (at most one edge per cycle).
void CheckFrames(vtkPolyData* skeleton, const std::string& name)
{
  vtkDataArray* tangent = skeleton->GetPointData()->GetArray("Tangent");
  vtkDataArray* u = skeleton->GetPointData()->GetArray("FrameU");
  vtkDataArray* v = skeleton->GetPointData()->GetArray("FrameV");
  CHECK(tangent && u && v);
  if (!tangent || !u || !v)
  {
    return;
  }
  for (vtkIdType i = 0; i < skeleton->GetNumberOfPoints(); ++i)
  {
    double t[3], a[3], b[3], cross[3];
    tangent->GetTuple(i, t);
    u->GetTuple(i, a);
    v->GetTuple(i, b);
    CHECK_NEAR(vtkMath::Dot(t, t), 1.0, 1e-9);
    CHECK_NEAR(vtkMath::Dot(a, a), 1.0, 1e-9);
    CHECK_NEAR(vtkMath::Dot(b, b), 1.0, 1e-9);
    CHECK_NEAR(vtkMath::Dot(t, a), 0.0, 1e-9);
    CHECK_NEAR(vtkMath::Dot(t, b), 0.0, 1e-9);
    CHECK_NEAR(vtkMath::Dot(a, b), 0.0, 1e-9);
    vtkMath::Cross(t, a, cross);
    CHECK_NEAR(vtkMath::Dot(cross, b), 1.0, 1e-9);
  }
  const std::vector<int> degree = Degrees(skeleton);
  int twisted = 0, smoothEdges = 0;
  vtkNew<vtkIdList> ids;
  vtkCellArray* lines = skeleton->GetLines();
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    lines->GetCellAtId(c, ids);
    const vtkIdType p = ids->GetId(0), q = ids->GetId(1);
    if (degree[p] != 2 || degree[q] != 2)
    {
      continue;
    }
    ++smoothEdges;
    double tp[3], tq[3], up[3], uq[3];
    tangent->GetTuple(p, tp);
    tangent->GetTuple(q, tq);
    u->GetTuple(p, up);
    u->GetTuple(q, uq);
    if (Angle(up, uq) > Angle(tp, tq) + 1e-6)
    {
      ++twisted;
    }
  }
  const int cycles = FieldValue(skeleton, "NumberOfCycles");
  if (twisted > cycles)
  {
    std::cout << name << ": " << twisted << " of " << smoothEdges << " chain edges twist\n";
  }
  CHECK(twisted <= cycles);
}

// Every surface vertex and triangle refers to an existing skeleton point.
void CheckCorrespondence(const Run& run, vtkPolyData* input)
{
  vtkDataArray* pointIds = run.Surface->GetPointData()->GetArray("SkeletonPointId");
  vtkDataArray* cellIds = run.Surface->GetCellData()->GetArray("SkeletonPointId");
  CHECK(pointIds && cellIds);
  if (!pointIds || !cellIds)
  {
    return;
  }
  CHECK_EQUAL(run.Surface->GetNumberOfPoints(), input->GetNumberOfPoints());
  CHECK_EQUAL(run.Surface->GetNumberOfCells(), input->GetNumberOfCells());
  const double n = static_cast<double>(run.Skeleton->GetNumberOfPoints());
  double range[2];
  pointIds->GetRange(range);
  CHECK(range[0] >= 0.0 && range[1] < n);
  cellIds->GetRange(range);
  CHECK(range[0] >= 0.0 && range[1] < n);
  vtkDataArray* radius = run.Skeleton->GetPointData()->GetArray("Radius");
  radius->GetRange(range);
  CHECK(range[0] > 0.0);
}

void CheckProgress(const Run& run)
{
  CHECK(run.Progress.size() >= 3);
  CHECK(std::is_sorted(run.Progress.begin(), run.Progress.end()));
  CHECK(!run.Progress.empty() && run.Progress.back() == 1.0);
}

void TestCapsule(const std::string& data)
{
  // Capsule along x, radius 0.25: the skeleton is a path on the x axis.
  auto input = filtertesting::ReadSurface(data + "/capsule.vtp");
  const Run run = Skeletonize(input);
  const std::vector<int> degree = Degrees(run.Skeleton);
  CHECK_EQUAL(std::count(degree.begin(), degree.end(), 1), 2L);
  CHECK_EQUAL(std::count_if(degree.begin(), degree.end(), [](int d) { return d > 2; }), 0L);
  CHECK_EQUAL(FieldValue(run.Skeleton, "NumberOfCycles"), 0);
  const double diagonal = Diagonal(input);
  double worst = 0.0;
  for (vtkIdType i = 0; i < run.Skeleton->GetNumberOfPoints(); ++i)
  {
    double p[3];
    run.Skeleton->GetPoint(i, p);
    worst = std::max(worst, std::hypot(p[1], p[2]));
  }
  std::cout << "capsule: " << run.Skeleton->GetNumberOfPoints() << " points, farthest from the axis "
            << worst / diagonal << " of the diagonal\n";
  CHECK(worst <= 0.02 * diagonal);
  CheckFrames(run.Skeleton, "capsule");
  CheckCorrespondence(run, input);
  CheckProgress(run);
}

void TestTorus(const std::string& data)
{
  // Torus: major radius 1, tube radius 0.3: one cycle, radius 0.3, points on the unit circle.
  auto input = filtertesting::ReadSurface(data + "/torus.vtp");
  const Run run = Skeletonize(input);
  const vtkIdType n = run.Skeleton->GetNumberOfPoints();
  CHECK_EQUAL(run.Skeleton->GetNumberOfLines() - n + 1, vtkIdType(1));
  CHECK_EQUAL(FieldValue(run.Skeleton, "NumberOfCycles"), 1);
  vtkDataArray* radius = run.Skeleton->GetPointData()->GetArray("Radius");
  double meanRadius = 0.0, worstCircle = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    meanRadius += radius->GetTuple1(i) / n;
    double p[3];
    run.Skeleton->GetPoint(i, p);
    worstCircle = std::max(worstCircle, std::fabs(std::hypot(std::hypot(p[0], p[1]) - 1.0, p[2])));
  }
  std::cout << "torus: " << n << " points, mean radius " << meanRadius << ", farthest from the core circle "
            << worstCircle << "\n";
  CHECK(std::fabs(meanRadius - 0.3) <= 0.1 * 0.3);
  CHECK(worstCircle <= 0.02 * Diagonal(input));
  CheckFrames(run.Skeleton, "torus");
  CheckCorrespondence(run, input);
}

void TestBranches(const std::string& data)
{
  // Three tubes from one point: exactly one node of degree 3. A T of two tubes: one junction, three ends.
  for (const char* name : { "y_tubes", "t_junction" })
  {
    auto input = filtertesting::ReadSurface(data + "/" + name + ".vtp");
    const Run run = Skeletonize(input);
    const std::vector<int> degree = Degrees(run.Skeleton);
    CHECK_EQUAL(std::count(degree.begin(), degree.end(), 3), 1L);
    CHECK_EQUAL(std::count_if(degree.begin(), degree.end(), [](int d) { return d > 3; }), 0L);
    CHECK_EQUAL(std::count(degree.begin(), degree.end(), 1), 3L);
    CHECK_EQUAL(FieldValue(run.Skeleton, "NumberOfCycles"), 0);
    CheckFrames(run.Skeleton, name);
    CheckCorrespondence(run, input);
  }
}

void TestPathsAndDeterminism(const std::string& data)
{
  for (const char* name : { "parabola", "dumbbell", "box", "rotated_box", "l_block" })
  {
    auto input = filtertesting::ReadSurface(data + "/" + name + ".vtp");
    const Run first = Skeletonize(input);
    const Run second = Skeletonize(input);
    const std::vector<int> degree = Degrees(first.Skeleton);
    // Every one of these is a single bar: a path.
    CHECK_EQUAL(std::count(degree.begin(), degree.end(), 1), 2L);
    CHECK_EQUAL(FieldValue(first.Skeleton, "NumberOfCycles"), 0);
    CheckFrames(first.Skeleton, name);
    CheckCorrespondence(first, input);
    // Same input, same parameters: the same skeleton, to the bit.
    CHECK_EQUAL(first.Skeleton->GetNumberOfPoints(), second.Skeleton->GetNumberOfPoints());
    bool identical = first.Skeleton->GetNumberOfPoints() == second.Skeleton->GetNumberOfPoints();
    for (vtkIdType i = 0; identical && i < first.Skeleton->GetNumberOfPoints(); ++i)
    {
      double p[3], q[3];
      first.Skeleton->GetPoint(i, p);
      second.Skeleton->GetPoint(i, q);
      identical = p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
    }
    vtkDataArray* a = first.Surface->GetPointData()->GetArray("SkeletonPointId");
    vtkDataArray* b = second.Surface->GetPointData()->GetArray("SkeletonPointId");
    for (vtkIdType i = 0; identical && i < a->GetNumberOfTuples(); ++i)
    {
      identical = a->GetTuple1(i) == b->GetTuple1(i);
    }
    if (!identical)
    {
      std::cout << name << ": two runs differ\n";
    }
    CHECK(identical);
  }
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cout << "usage: TestCurveSkeleton DATA_DIR\n";
    return 1;
  }
  const std::string data = argv[1];
  TestCapsule(data);
  TestTorus(data);
  TestBranches(data);
  TestPathsAndDeterminism(data);
  return testharness::Finish("TestCurveSkeleton");
}
