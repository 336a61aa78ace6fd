// The README's C++ example: skeleton of a Data model; prints the number of cycles and fails if none is made.
#include <vtkCurveSkeleton.h>
#include <vtkFieldData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    return 1;
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkCurveSkeleton> skeleton;
  skeleton->SetInputConnection(reader->GetOutputPort());
  skeleton->SetPruneFactor(1.5);
  skeleton->Update();
  vtkPolyData* graph = skeleton->GetOutput(0);
  std::cout << graph->GetNumberOfPoints() << " skeleton points, "
            << graph->GetFieldData()->GetArray("NumberOfCycles")->GetTuple1(0) << " cycles\n";
  return graph->GetNumberOfPoints() > 0 ? 0 : 1;
}
