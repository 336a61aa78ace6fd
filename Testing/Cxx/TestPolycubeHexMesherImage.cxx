// Image regression, VTK style: the torus's hex mesh with the half y > 0 cut away, whole hexes kept (crinkle
// clip), so that the interior grid and the pillow layer show in the section; coloured by ScaledJacobian
// (blue 0.5 … red 1); compared with Testing/Baseline/TestPolycubeHexMesherImage.png.
#include "FilterTesting.h"
#include "ImageTesting.h"
#include "vtkGHBECVTPolycube.h"
#include "vtkPolycubeHexMesher.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDataSetMapper.h>
#include <vtkExtractGeometry.h>
#include <vtkLookupTable.h>
#include <vtkPlane.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : "";
  vtkNew<vtkGHBECVTPolycube> polycube;
  polycube->SetInputData(filtertesting::ReadSurface(data + "/torus.vtp"));
  vtkNew<vtkPolycubeHexMesher> mesher;
  mesher->SetInputConnection(polycube->GetOutputPort(0));
  mesher->SetCellSize(0.02);

  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0.0, 0.0, 0.0);
  plane->SetNormal(0.0, 1.0, 0.0);
  vtkNew<vtkExtractGeometry> clip;
  clip->SetInputConnection(mesher->GetOutputPort(0));
  clip->SetImplicitFunction(plane);
  clip->ExtractInsideOn();
  clip->ExtractBoundaryCellsOn();

  vtkNew<vtkLookupTable> quality;
  quality->SetHueRange(0.667, 0.0);
  quality->SetTableRange(0.5, 1.0);
  quality->Build();
  vtkNew<vtkDataSetMapper> mapper;
  mapper->SetInputConnection(clip->GetOutputPort());
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("ScaledJacobian");
  mapper->SetLookupTable(quality);
  mapper->SetScalarRange(0.5, 1.0);
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.1, 0.1, 0.1);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->GetActiveCamera()->SetPosition(0.0, 6.0, 2.0);
  renderer->GetActiveCamera()->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->GetActiveCamera()->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.4);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(500, 350);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  return filtertesting::CompareWithBaseline(argc, argv, window);
}
