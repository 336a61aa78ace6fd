// Shared helpers of the filter tests: reading models, catching VTK errors and warnings, checking values.
#ifndef PolycubeHex_FilterTesting_h
#define PolycubeHex_FilterTesting_h

#include "../Core/TestHarness.h"

#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkObject.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <string>
#include <vector>

namespace filtertesting
{

inline vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path)
{
  vtkSmartPointer<vtkPolyData> surface;
  if (path.size() > 4 && path.substr(path.size() - 4) == ".obj")
  {
    vtkNew<vtkOBJReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    surface = reader->GetOutput();
  }
  else
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    surface = reader->GetOutput();
  }
  return surface;
}

/// Collects the text of every error and warning an object emits.
class MessageCatcher : public vtkCommand
{
public:
  static MessageCatcher* New() { return new MessageCatcher; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings)
      .push_back(data ? static_cast<const char*>(data) : "");
  }
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  bool ErrorMentions(const std::string& text) const { return Mentions(this->Errors, text); }
  bool WarningMentions(const std::string& text) const { return Mentions(this->Warnings, text); }
  std::vector<std::string> Errors, Warnings;

private:
  static bool Mentions(const std::vector<std::string>& messages, const std::string& text)
  {
    for (const std::string& m : messages)
    {
      if (m.find(text) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }
};

/// Collects progress values.
class ProgressRecorder : public vtkCommand
{
public:
  static ProgressRecorder* New() { return new ProgressRecorder; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Values.push_back(*static_cast<double*>(data));
  }
  std::vector<double> Values;
};

} // namespace filtertesting

#endif
