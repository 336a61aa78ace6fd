// Image regression, VTK style: the y_tubes surface (translucent) with its skeleton as tubes, compared with
// Testing/Baseline/TestCurveSkeletonImage.png by vtkRegressionTestImage (-V baseline -T temporary dir).
#include "FilterTesting.h"
#include "ImageTesting.h"
#include "vtkCurveSkeleton.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTubeFilter.h>

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : "";
  vtkNew<vtkCurveSkeleton> skeleton;
  skeleton->SetInputData(filtertesting::ReadSurface(data + "/y_tubes.vtp"));

  vtkNew<vtkTubeFilter> tubes;
  tubes->SetInputConnection(skeleton->GetOutputPort(0));
  tubes->SetRadius(0.02);
  tubes->SetNumberOfSides(12);
  vtkNew<vtkPolyDataMapper> skeletonMapper;
  skeletonMapper->SetInputConnection(tubes->GetOutputPort());
  skeletonMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> skeletonActor;
  skeletonActor->SetMapper(skeletonMapper);
  skeletonActor->GetProperty()->SetColor(0.85, 0.15, 0.1);

  vtkNew<vtkPolyDataMapper> surfaceMapper;
  surfaceMapper->SetInputConnection(skeleton->GetOutputPort(1));
  surfaceMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> surfaceActor;
  surfaceActor->SetMapper(surfaceMapper);
  surfaceActor->GetProperty()->SetColor(0.6, 0.7, 0.9);
  surfaceActor->GetProperty()->SetOpacity(0.3);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(skeletonActor);
  renderer->AddActor(surfaceActor);
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->SetUseDepthPeeling(true);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 400);
  window->SetMultiSamples(0);
  window->SetAlphaBitPlanes(1);
  window->AddRenderer(renderer);
  renderer->GetActiveCamera()->SetPosition(0.0, 0.2, 6.0);
  renderer->GetActiveCamera()->SetFocalPoint(0.0, 0.2, 0.0);
  renderer->GetActiveCamera()->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCamera();
  return filtertesting::CompareWithBaseline(argc, argv, window);
}
