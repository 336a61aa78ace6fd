// vtkSLOSegmentation on the Data models: the expected number of connected parts, cut at the neck or junction;
// outputs, determinism, baselines, progress, and parameter errors.
#include "FilterTesting.h"
#include "vtkSLOSegmentation.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkMath.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <set>

namespace
{
struct Segmentation
{
  vtkSmartPointer<vtkPolyData> Output;
  std::vector<int> Segment;
  std::vector<double> Progress;
  bool Succeeded = false;
};

Segmentation Segment(vtkPolyData* input, int segments, int method = vtkSLOSegmentation::CVT)
{
  vtkNew<vtkSLOSegmentation> filter;
  vtkNew<filtertesting::ProgressRecorder> progress;
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  filter->SetInputData(input);
  filter->SetNumberOfSegments(segments);
  filter->SetClusteringMethod(method);
  Segmentation s;
  s.Succeeded = filter->GetExecutive()->Update() == 1;
  s.Output = filter->GetOutput();
  s.Progress = progress->Values;
  if (vtkDataArray* ids = s.Output->GetPointData()->GetArray("SegmentId"))
  {
    for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
    {
      s.Segment.push_back(static_cast<int>(ids->GetTuple1(i)));
    }
  }
  return s;
}

// Mesh edges of the output, each once.
std::set<std::pair<vtkIdType, vtkIdType>> Edges(vtkPolyData* mesh)
{
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % 3);
      edges.emplace(std::min(a, b), std::max(a, b));
    }
  }
  return edges;
}

// Connected components of each segment over the mesh edges.
std::map<int, int> ComponentsPerSegment(const Segmentation& s)
{
  std::vector<vtkIdType> parent(s.Segment.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<vtkIdType(vtkIdType)> find = [&](vtkIdType x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  for (const auto& e : Edges(s.Output))
  {
    if (s.Segment[e.first] == s.Segment[e.second])
    {
      parent[find(e.first)] = find(e.second);
    }
  }
  std::map<int, std::set<vtkIdType>> roots;
  for (size_t i = 0; i < s.Segment.size(); ++i)
  {
    roots[s.Segment[i]].insert(find(static_cast<vtkIdType>(i)));
  }
  std::map<int, int> count;
  for (const auto& r : roots)
  {
    count[r.first] = static_cast<int>(r.second.size());
  }
  return count;
}

// Largest distance from a cut (mid-point of an edge between two segments) to the region `outside` measures.
double WorstCut(const Segmentation& s, const std::function<double(const double*)>& outside)
{
  double worst = 0.0;
  for (const auto& e : Edges(s.Output))
  {
    if (s.Segment[e.first] != s.Segment[e.second])
    {
      double a[3], b[3], m[3];
      s.Output->GetPoint(e.first, a);
      s.Output->GetPoint(e.second, b);
      for (int c = 0; c < 3; ++c)
      {
        m[c] = 0.5 * (a[c] + b[c]);
      }
      worst = std::max(worst, outside(m));
    }
  }
  return worst;
}

void CheckParts(const std::string& data, const char* name, int parts, double junctionRadius,
  const std::function<double(const double*)>& outside)
{
  auto input = filtertesting::ReadSurface(data + "/" + name + ".vtp");
  const double diagonal = input->GetLength();
  const Segmentation s = Segment(input, parts);
  CHECK(s.Succeeded);
  const std::map<int, int> components = ComponentsPerSegment(s);
  CHECK_EQUAL(components.size(), size_t(parts));
  for (const auto& c : components)
  {
    CHECK_EQUAL(c.second, 1);
  }
  const double worst = WorstCut(s, outside);
  std::cout << name << ": " << components.size() << " parts, farthest cut " << worst / diagonal
            << " of the diagonal outside the " << (junctionRadius > 0 ? "junction" : "neck") << "\n";
  CHECK(worst <= 0.03 * diagonal);
}

void TestParts(const std::string& data)
{
  // Dumbbell: balls at x = +-0.9 (radius 0.5) joined by a neck |x| <= 0.4: two parts, cut on the neck.
  CheckParts(data, "dumbbell", 2, 0.0, [](const double* p) { return std::max(0.0, std::fabs(p[0]) - 0.4); });
  // T of tubes of radius 0.2 meeting at the origin: the tubes' intersection lies within r sqrt(2).
  CheckParts(data, "t_junction", 3, 0.2 * std::sqrt(2.0),
    [](const double* p) { return std::max(0.0, std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 0.2 * std::sqrt(2.0)); });
  // Y of tubes of radius 0.18 at 120 degrees: neighbouring tubes meet within r / sin(60°) of the centre,
  // plus the smooth blend (0.05).
  const double reach = 0.18 / std::sin(std::acos(-1.0) / 3) + 0.05;
  CheckParts(data, "y_tubes", 3, reach, [reach](const double* p) {
    return std::max(0.0, std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - reach);
  });
}

void TestOutputsAndDeterminism(const std::string& data)
{
  auto input = filtertesting::ReadSurface(data + "/t_junction.vtp");
  const Segmentation a = Segment(input, 3);
  const Segmentation b = Segment(input, 3);
  CHECK(a.Segment == b.Segment);
  vtkPointData* pd = a.Output->GetPointData();
  CHECK(pd->GetArray("SLOModes") && pd->GetArray("SLOModes")->GetNumberOfComponents() == 3);
  vtkDataArray* cells = a.Output->GetCellData()->GetArray("SegmentId");
  CHECK(cells && cells->GetNumberOfTuples() == input->GetNumberOfCells());
  vtkFieldData* fd = a.Output->GetFieldData();
  vtkDataArray* eigenvalues = fd->GetArray("SLOEigenvalues");
  CHECK(eigenvalues && eigenvalues->GetNumberOfTuples() == 3);
  if (eigenvalues)
  {
    CHECK(eigenvalues->GetTuple1(0) > 0.0);
    CHECK(eigenvalues->GetTuple1(0) <= eigenvalues->GetTuple1(1) && eigenvalues->GetTuple1(1) <= eigenvalues->GetTuple1(2));
  }
  vtkDataArray* energy = fd->GetArray("ClusteringEnergy");
  vtkDataArray* iterations = fd->GetArray("NumberOfIterations");
  CHECK(energy && iterations && energy->GetNumberOfTuples() == iterations->GetTuple1(0));
  CHECK(fd->GetArray("NumberOfSegments") && fd->GetArray("NumberOfSegments")->GetTuple1(0) == 3);
  CHECK(a.Progress.size() >= 3 && std::is_sorted(a.Progress.begin(), a.Progress.end()));
  CHECK(!a.Progress.empty() && a.Progress.back() == 1.0);
  // The baselines run on the same embedding and agree on this easy case.
  auto dumbbell = filtertesting::ReadSurface(data + "/dumbbell.vtp");
  for (int method : { vtkSLOSegmentation::KMEANS, vtkSLOSegmentation::PAM })
  {
    const Segmentation s = Segment(dumbbell, 2, method);
    CHECK(s.Succeeded);
    CHECK_EQUAL(ComponentsPerSegment(s).size(), size_t(2));
    CHECK(WorstCut(s, [](const double* p) { return std::max(0.0, std::fabs(p[0]) - 0.4); }) <= 0.03 * dumbbell->GetLength());
  }
}

double BoundaryLength(const Segmentation& s)
{
  double length = 0.0;
  for (const auto& e : Edges(s.Output))
  {
    if (s.Segment[e.first] != s.Segment[e.second])
    {
      double a[3], b[3];
      s.Output->GetPoint(e.first, a);
      s.Output->GetPoint(e.second, b);
      length += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
    }
  }
  return length;
}

void TestBoundaryTerm(const std::string& data)
{
  // Eight parts of the dumbbell: the balls' embeddings are round, and k-means cuts them by long boundaries
  // across; the boundary term shortens them (same embedding, same L, same seeds).
  auto input = filtertesting::ReadSurface(data + "/dumbbell.vtp");
  const Segmentation cvt = Segment(input, 8, vtkSLOSegmentation::CVT);
  const Segmentation kmeans = Segment(input, 8, vtkSLOSegmentation::KMEANS);
  const double a = BoundaryLength(cvt), b = BoundaryLength(kmeans);
  std::cout << "dumbbell, 8 parts: boundary length CVT " << a << ", k-means " << b << "\n";
  CHECK(a < 0.6 * b);
}

void TestParameterErrors(const std::string& data)
{
  auto input = filtertesting::ReadSurface(data + "/box.vtp");
  auto expect = [&](const std::function<void(vtkSLOSegmentation*)>& configure, const std::string& text) {
    vtkNew<vtkSLOSegmentation> filter;
    filter->SetInputData(input);
    configure(filter);
    CHECK(filtertesting::FailsWith(filter, text));
  };
  expect([&](vtkSLOSegmentation* f) { f->SetNumberOfSegments(input->GetNumberOfPoints() + 1); },
    "is larger than the number of vertices");
  expect([](vtkSLOSegmentation* f) { f->SetNumberOfModes(0); }, "NumberOfModes must be at least 1");
  expect([](vtkSLOSegmentation* f) { f->SetEta(-0.5); }, "Eta must be >= 0");
  // The shared input check.
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkSLOSegmentation> filter;
  filter->SetInputData(empty);
  CHECK(filtertesting::FailsWith(filter, "the input is empty"));
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    return 1;
  }
  const std::string data = argv[1];
  TestParts(data);
  TestOutputsAndDeterminism(data);
  TestBoundaryTerm(data);
  TestParameterErrors(data);
  return testharness::Finish("TestSLOSegmentation");
}
