// The end of every image regression test: render, compare with the baseline given by -V (VTK's
// vtkRegressionTestImage, which reads argc/argv), start the interactor when asked (-I), and the exit code.
#ifndef PolycubeHex_ImageTesting_h
#define PolycubeHex_ImageTesting_h

#include <vtkNew.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>

namespace filtertesting
{

inline int CompareWithBaseline(int argc, char* argv[], vtkRenderWindow* window)
{
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return result == vtkRegressionTester::FAILED ? 1 : 0;
}

} // namespace filtertesting

#endif
