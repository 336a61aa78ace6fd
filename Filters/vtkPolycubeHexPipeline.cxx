#include "vtkPolycubeHexPipeline.h"

#include "vtkCurveSkeleton.h"
#include "vtkGHBECVTPolycube.h"
#include "vtkPolycubeHexMesher.h"
#include "vtkPolycubeHexParallel.h"
#include "vtkPolycubeHexSurface.h"
#include "vtkSLOSegmentation.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <chrono>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkPolycubeHexPipeline);
vtkCxxSetObjectMacro(vtkPolycubeHexPipeline, Controller, vtkMultiProcessController);

namespace
{
// What vtkErrorMacro and vtkWarningMacro say, without their "ERROR: In FILE, line N\nCLASS (ADDRESS): " prefix.
std::string MessageText(const char* message)
{
  std::string text = message ? message : "";
  const size_t line = text.find('\n');
  const size_t where = line == std::string::npos ? std::string::npos : text.find("): ", line);
  if (where != std::string::npos && text.find(": In ") < line)
  {
    text = text.substr(where + 3);
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
  {
    text.pop_back();
  }
  return text;
}

// Observes one stage's filter: progress forwarded to the pipeline over [Start, End], messages collected.
class StageObserver : public vtkCommand
{
public:
  static StageObserver* New() { return new StageObserver; }

  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    if (event == vtkCommand::ProgressEvent)
    {
      this->Owner->UpdateProgress(this->Start + (this->End - this->Start) * *static_cast<double*>(data));
    }
    else if (event == vtkCommand::ErrorEvent)
    {
      this->Errors += (this->Errors.empty() ? "" : " ") + MessageText(static_cast<const char*>(data));
    }
    else if (event == vtkCommand::WarningEvent)
    {
      this->Warnings.push_back(MessageText(static_cast<const char*>(data)));
    }
  }

  vtkAlgorithm* Owner = nullptr;
  double Start = 0.0, End = 1.0;
  std::string Errors;
  std::vector<std::string> Warnings;
};

bool IsValid(vtkGHBECVTPolycube* polycube)
{
  vtkDataArray* valid = polycube->GetOutput(0)->GetFieldData()->GetArray("PolycubeValid");
  return valid && valid->GetNumberOfTuples() > 0 && valid->GetTuple1(0) == 1.0;
}

} // namespace

vtkPolycubeHexPipeline::vtkPolycubeHexPipeline()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
  this->SetNumberOfOutputPorts(2);
}

vtkPolycubeHexPipeline::~vtkPolycubeHexPipeline()
{
  this->SetController(nullptr);
}

int vtkPolycubeHexPipeline::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkPolycubeHexPipeline::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPolyData");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

bool vtkPolycubeHexPipeline::RunStage(vtkAlgorithm* filter, const char* stage, double start, double end, double& seconds)
{
  vtkNew<StageObserver> observer;
  observer->Owner = this;
  observer->Start = start;
  observer->End = end;
  for (unsigned long event : { vtkCommand::ProgressEvent, vtkCommand::ErrorEvent, vtkCommand::WarningEvent })
  {
    filter->AddObserver(event, observer);
  }
  // The stage's executive says that its filter failed, with the request dumped: this filter says why instead.
  vtkNew<vtkCallbackCommand> silence;
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, silence);
  const auto begin = std::chrono::steady_clock::now();
  const bool ok = filter->GetExecutive()->Update() == 1;
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  filter->RemoveObserver(observer);
  filter->GetExecutive()->RemoveObserver(silence);
  for (const std::string& warning : observer->Warnings)
  {
    vtkWarningMacro(<< stage << ": " << warning);
  }
  if (!ok)
  {
    vtkErrorMacro(<< stage << ": " << (observer->Errors.empty() ? "the filter failed" : observer->Errors));
  }
  return ok;
}

int vtkPolycubeHexPipeline::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // On several ranks, rank 0 runs the stages on the whole surface (vtkPolycubeHexParallel.h); first, before any
  // return. The stages' filters then run on this rank alone.
  const vtkSmartPointer<vtkPolyData> input =
    polycubehex::GatherOnFirstRank(this->Controller, vtkPolyData::GetData(inputVector[0], 0));
  if (!input)
  {
    return 1;
  }
  vtkNew<vtkPolyData> surface;
  surface->ShallowCopy(input);
  double seconds[4] = { 0.0, 0.0, 0.0, 0.0 }; // skeleton, segmentation, polycube, hex mesh

  vtkNew<vtkCurveSkeleton> skeleton;
  skeleton->SetController(nullptr);
  skeleton->SetInputData(surface);
  if (!this->RunStage(skeleton, "skeleton", 0.0, 0.15, seconds[0]))
  {
    return 0;
  }
  auto polycubeOf = [&](vtkAlgorithmOutput* labeledInput, bool presegmented, double start, double end) {
    vtkSmartPointer<vtkGHBECVTPolycube> polycube = vtkSmartPointer<vtkGHBECVTPolycube>::New();
    polycube->SetController(nullptr);
    polycube->SetInputConnection(labeledInput);
    polycube->SetSkeletonConnection(skeleton->GetOutputPort(0));
    polycube->SetUseCurveSkeleton(this->UseCurveSkeleton);
    polycube->SetUsePreSegmentation(presegmented);
    polycube->SetMaximumRingArea(this->MaximumRingArea);
    return this->RunStage(polycube, "polycube", start, end, seconds[2]) ? polycube : nullptr;
  };

  vtkSmartPointer<vtkGHBECVTPolycube> polycube;
  if (this->Segmentation != SEGMENTATION_ALWAYS)
  {
    polycube = polycubeOf(skeleton->GetOutputPort(1), false, 0.15, 0.4);
    if (!polycube)
    {
      return 0;
    }
  }
  bool presegmentationUsed = false;
  if (this->Segmentation == SEGMENTATION_ALWAYS || (this->Segmentation == SEGMENTATION_AUTO && !IsValid(polycube)))
  {
    vtkNew<vtkSLOSegmentation> segmentation;
    segmentation->SetController(nullptr);
    segmentation->SetInputConnection(skeleton->GetOutputPort(1));
    segmentation->SetNumberOfSegments(this->NumberOfSegments);
    if (!this->RunStage(segmentation, "segmentation", 0.4, 0.45, seconds[1]))
    {
      return 0;
    }
    vtkSmartPointer<vtkGHBECVTPolycube> presegmented = polycubeOf(segmentation->GetOutputPort(), true, 0.45, 0.5);
    if (!presegmented)
    {
      return 0;
    }
    if (!polycube || IsValid(presegmented))
    {
      polycube = presegmented;
      presegmentationUsed = true;
    }
  }
  if (!IsValid(polycube))
  {
    vtkErrorMacro("polycube: no valid polycube (" << polycubehex::InvalidReasons(polycube->GetOutput(0)->GetFieldData()) << ")");
    return 0;
  }

  vtkNew<vtkPolycubeHexMesher> mesher;
  mesher->SetController(nullptr);
  mesher->SetInputConnection(polycube->GetOutputPort(0));
  mesher->SetCellSize(this->CellSize);
  mesher->SetTargetNumberOfCells(this->TargetNumberOfCells);
  mesher->SetMaximumNumberOfCells(this->MaximumNumberOfCells);
  mesher->SetPillowing(this->Pillowing);
  mesher->SetBoundaryFitting(this->BoundaryFitting);
  if (!this->RunStage(mesher, "hex", 0.5, 1.0, seconds[3]))
  {
    return 0;
  }

  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->ShallowCopy(mesher->GetOutput(0));
  vtkNew<vtkFieldData> field; // the mesher's field data is shared by the shallow copy: extended in a copy
  field->ShallowCopy(mesher->GetOutput(0)->GetFieldData());
  polycubehex::AddFieldValue(field, "UsedPreSegmentation", presegmentationUsed ? 1 : 0);
  polycubehex::AddFieldValues(field, "StageSeconds", { seconds[0], seconds[1], seconds[2], seconds[3] });
  output->SetFieldData(field);
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(mesher->GetOutputDataObject(2));
  return 1;
}

void vtkPolycubeHexPipeline::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UseCurveSkeleton: " << (this->UseCurveSkeleton ? "On" : "Off") << "\n";
  os << indent << "Segmentation: "
     << (this->Segmentation == SEGMENTATION_AUTO ? "Auto"
                                                 : this->Segmentation == SEGMENTATION_ALWAYS ? "Always" : "Never")
     << "\n";
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
  os << indent << "MaximumRingArea: " << this->MaximumRingArea << "\n";
  os << indent << "CellSize: " << this->CellSize << "\n";
  os << indent << "TargetNumberOfCells: " << this->TargetNumberOfCells << "\n";
  os << indent << "MaximumNumberOfCells: " << this->MaximumNumberOfCells << "\n";
  os << indent << "Pillowing: " << (this->Pillowing ? "On" : "Off") << "\n";
  os << indent << "BoundaryFitting: " << (this->BoundaryFitting ? "On" : "Off") << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}
