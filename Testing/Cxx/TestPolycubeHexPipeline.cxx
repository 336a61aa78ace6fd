// vtkPolycubeHexPipeline, the one-step filter: the same mesh as the stage filters chained by hand (bit for bit, on
// the box), the polycube's figures and its own in the output's field data, the pre-segmentation run when asked
// (Always) and kept, progress that only grows to 1, the stages' warnings passed on with the stage's name, and a
// failing stage named in the error (the open-surface and other defects: TestFiltersBadInput).
#include "FilterTesting.h"
#include "vtkCurveSkeleton.h"
#include "vtkGHBECVTPolycube.h"
#include "vtkPolycubeHexMesher.h"
#include "vtkPolycubeHexPipeline.h"

#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkReverseSense.h>
#include <vtkUnstructuredGrid.h>

#include <string>
#include <vector>

namespace
{
class ProgressRecorder : public vtkCommand
{
public:
  static ProgressRecorder* New() { return new ProgressRecorder; }
  void Execute(vtkObject*, unsigned long, void* data) override { this->Values.push_back(*static_cast<double*>(data)); }
  std::vector<double> Values;
};

double Field(vtkDataObject* data, const char* name, int component = 0)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  CHECK(array != nullptr);
  return array ? array->GetComponent(0, component) : -1.0;
}

bool SameMesh(vtkUnstructuredGrid* a, vtkUnstructuredGrid* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() || a->GetNumberOfCells() != b->GetNumberOfCells())
  {
    return false;
  }
  for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    a->GetPoint(p, x);
    b->GetPoint(p, y);
    if (x[0] != y[0] || x[1] != y[1] || x[2] != y[2])
    {
      return false;
    }
  }
  vtkDataArray* ca = a->GetCells()->GetConnectivityArray();
  vtkDataArray* cb = b->GetCells()->GetConnectivityArray();
  for (vtkIdType i = 0; i < ca->GetNumberOfValues(); ++i)
  {
    if (ca->GetTuple1(i) != cb->GetTuple1(i))
    {
      return false;
    }
  }
  return true;
}

void TheStagesChainedByHand(vtkPolyData* box)
{
  vtkNew<vtkCurveSkeleton> skeleton;
  skeleton->SetInputData(box);
  vtkNew<vtkGHBECVTPolycube> polycube;
  polycube->SetInputConnection(skeleton->GetOutputPort(1));
  polycube->SetSkeletonConnection(skeleton->GetOutputPort(0));
  vtkNew<vtkPolycubeHexMesher> mesher;
  mesher->SetInputConnection(polycube->GetOutputPort(0));
  mesher->SetCellSize(0.1);
  mesher->Update();

  vtkNew<vtkPolycubeHexPipeline> pipeline;
  pipeline->SetInputData(box);
  pipeline->SetCellSize(0.1);
  vtkNew<ProgressRecorder> recorder;
  pipeline->AddObserver(vtkCommand::ProgressEvent, recorder);
  const std::vector<double>& progress = recorder->Values;
  CHECK(pipeline->GetExecutive()->Update() == 1);
  vtkUnstructuredGrid* mesh = pipeline->GetOutput();
  CHECK(mesh->GetNumberOfCells() > 0);
  CHECK(SameMesh(mesh, mesher->GetOutput()));
  CHECK(Field(mesh, "NumberOfCharts") == 6 && Field(mesh, "NumberOfCorners") == 8);
  CHECK(Field(mesh, "UsedCurveSkeleton") == 1 && Field(mesh, "UsedPreSegmentation") == 0);
  CHECK(Field(mesh, "NumberOfInvertedCells") == 0);
  CHECK(mesh->GetFieldData()->GetArray("StageSeconds")->GetNumberOfComponents() *
          mesh->GetFieldData()->GetArray("StageSeconds")->GetNumberOfTuples() ==
    4);
  CHECK(Field(mesh, "StageSeconds", 0) > 0.0 && Field(mesh, "StageSeconds", 1) == 0.0); // no segmentation ran
  auto* distances = vtkPolyData::SafeDownCast(pipeline->GetOutputDataObject(1));
  CHECK(distances && distances->GetNumberOfPoints() == box->GetNumberOfPoints());
  CHECK(distances && distances->GetPointData()->GetArray("SurfaceDistance") != nullptr);
  bool growing = !progress.empty() && progress.back() == 1.0;
  for (size_t i = 1; i < progress.size(); ++i)
  {
    growing = growing && progress[i] >= progress[i - 1] && progress[i] <= 1.0;
  }
  CHECK(growing);
  CHECK(progress.size() > 10); // every stage's own progress comes through
}

void PreSegmentationAlways(vtkPolyData* box)
{
  vtkNew<vtkPolycubeHexPipeline> pipeline;
  pipeline->SetInputData(box);
  pipeline->SetCellSize(0.1);
  pipeline->SetSegmentation(vtkPolycubeHexPipeline::SEGMENTATION_ALWAYS);
  pipeline->SetNumberOfSegments(2);
  CHECK(pipeline->GetExecutive()->Update() == 1);
  CHECK(Field(pipeline->GetOutput(), "UsedPreSegmentation") == 1);
  CHECK(Field(pipeline->GetOutput(), "NumberOfInvertedCells") == 0);
  CHECK(Field(pipeline->GetOutput(), "StageSeconds", 1) > 0.0);
}

void WarningsAndErrorsNamedByStage(vtkPolyData* box)
{
  // An inward box is flipped outward by the skeleton stage's input check, with a warning that says so.
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputData(box);
  reverse->ReverseCellsOn();
  reverse->Update();
  vtkNew<vtkPolycubeHexPipeline> pipeline;
  pipeline->SetInputData(reverse->GetOutput());
  pipeline->SetCellSize(0.1);
  vtkNew<filtertesting::MessageCatcher> messages;
  messages->Watch(pipeline);
  CHECK(pipeline->GetExecutive()->Update() == 1);
  CHECK(messages->WarningMentions("skeleton: "));
  CHECK(messages->WarningMentions("flipped it outward"));
  CHECK(messages->Errors.empty());

  // A grid past MaximumNumberOfCells is the hex stage's error, with the mesher's reason.
  vtkNew<vtkPolycubeHexPipeline> refused;
  refused->SetInputData(box);
  refused->SetMaximumNumberOfCells(10);
  CHECK(filtertesting::FailsWith(refused, "hex: Hex meshing refused"));
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : ".";
  vtkSmartPointer<vtkPolyData> box = filtertesting::ReadSurface(data + "/box.vtp");
  TheStagesChainedByHand(box);
  PreSegmentationAlways(box);
  WarningsAndErrorsNamedByStage(box);
  vtkNew<vtkPolycubeHexPipeline> printed;
  printed->Print(std::cout);
  return testharness::Finish("TestPolycubeHexPipeline");
}
