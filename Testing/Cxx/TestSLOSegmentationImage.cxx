// Image regression, VTK style: the t_junction surface coloured by SegmentId (3 parts), compared with
// Testing/Baseline/TestSLOSegmentationImage.png.
#include "FilterTesting.h"
#include "ImageTesting.h"
#include "vtkSLOSegmentation.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLookupTable.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : "";
  vtkNew<vtkSLOSegmentation> segmentation;
  segmentation->SetInputData(filtertesting::ReadSurface(data + "/t_junction.vtp"));
  segmentation->SetNumberOfSegments(3);

  vtkNew<vtkLookupTable> colors;
  colors->SetNumberOfTableValues(3);
  colors->SetTableValue(0, 0.90, 0.35, 0.30);
  colors->SetTableValue(1, 0.30, 0.65, 0.90);
  colors->SetTableValue(2, 0.95, 0.80, 0.25);
  colors->SetTableRange(0, 2);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(segmentation->GetOutputPort());
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("SegmentId");
  mapper->SetLookupTable(colors);
  mapper->SetScalarRange(0, 2);
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 400);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  renderer->GetActiveCamera()->SetPosition(0.8, 0.5, 6.0);
  renderer->GetActiveCamera()->SetFocalPoint(0.0, -0.4, 0.0);
  renderer->GetActiveCamera()->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCamera();
  return filtertesting::CompareWithBaseline(argc, argv, window);
}
