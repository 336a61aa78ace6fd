// Image regression, VTK style: the labeled parabola (left) beside its polycube, a single box (right), both
// coloured by PolycubeLabel with a 6-colour table; compared with Testing/Baseline/TestGHBECVTPolycubeImage.png.
#include "FilterTesting.h"
#include "ImageTesting.h"
#include "vtkGHBECVTPolycube.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLookupTable.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : "";
  vtkNew<vtkGHBECVTPolycube> polycube;
  polycube->SetInputData(filtertesting::ReadSurface(data + "/parabola.vtp"));

  // +X, −X, +Y, −Y, +Z, −Z: one hue per axis, dark for the negative side.
  vtkNew<vtkLookupTable> labels;
  labels->SetNumberOfTableValues(6);
  const double colors[6][3] = { { 0.90, 0.25, 0.20 }, { 0.50, 0.10, 0.08 }, { 0.30, 0.80, 0.30 },
    { 0.10, 0.40, 0.12 }, { 0.25, 0.45, 0.95 }, { 0.10, 0.15, 0.50 } };
  for (int k = 0; k < 6; ++k)
  {
    labels->SetTableValue(k, colors[k][0], colors[k][1], colors[k][2]);
  }
  labels->SetTableRange(0, 5);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(600, 300);
  window->SetMultiSamples(0);
  for (int port = 0; port < 2; ++port)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(polycube->GetOutputPort(port));
    mapper->SetScalarModeToUseCellFieldData();
    mapper->SelectColorArray("PolycubeLabel");
    mapper->SetLookupTable(labels);
    mapper->SetScalarRange(0, 5);
    mapper->ScalarVisibilityOn();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(0.5 * port, 0.0, 0.5 * port + 0.5, 1.0);
    renderer->AddActor(actor);
    renderer->SetBackground(1.0, 1.0, 1.0);
    renderer->GetActiveCamera()->SetPosition(0.3, 0.6, 5.0);
    renderer->GetActiveCamera()->SetFocalPoint(0.0, 0.0, 0.0);
    renderer->GetActiveCamera()->SetViewUp(0.0, 1.0, 0.0);
    renderer->ResetCamera();
    renderer->GetActiveCamera()->Elevation(30.0);
    renderer->GetActiveCamera()->Azimuth(port == 0 ? 25.0 : 60.0);
    renderer->ResetCamera();
    window->AddRenderer(renderer);
  }
  return filtertesting::CompareWithBaseline(argc, argv, window);
}
