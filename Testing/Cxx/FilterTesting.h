// Shared helpers of the filter tests: reading models, making noisy copies and CAD-style surfaces, catching VTK
// errors and warnings, checking values.
#ifndef PolycubeHex_FilterTesting_h
#define PolycubeHex_FilterTesting_h

#include "../Core/TestHarness.h"

#include <vtkAlgorithm.h>
#include <vtkCleanPolyData.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkConeSource.h>
#include <vtkCylinderSource.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkExecutive.h>
#include <vtkIdList.h>
#include <vtkLinearExtrusionFilter.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace filtertesting
{

/// A copy of `data` that owns its arrays: edits to it leave `data` (and the pipeline that made it) alone.
inline vtkSmartPointer<vtkPolyData> DeepCopyOf(vtkPolyData* data)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(data);
  return copy;
}

/// `source` triangulated and cleaned as a CAD export's STL would be read: its triangles span whole faces.
inline vtkSmartPointer<vtkPolyData> CADSurface(vtkAlgorithm* source)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(triangles->GetOutputPort());
  clean->Update();
  vtkSmartPointer<vtkPolyData> surface = vtkSmartPointer<vtkPolyData>::New();
  surface->CopyStructure(clean->GetOutput()); // the source's normals and texture coordinates are not the shape's
  return surface;
}

/// A vtkCylinderSource or vtkConeSource with `sides` sides, as CADSurface reads it.
template <typename Source>
vtkSmartPointer<vtkPolyData> CADSolidOfRevolution(int sides, double height, double radius)
{
  vtkNew<Source> source;
  source->SetResolution(sides);
  source->SetHeight(height);
  source->SetRadius(radius);
  return CADSurface(source);
}

/// vtkCylinderSource's cylinder (radius 0.5, height 3, capped): every vertex on a rim, the caps fans of slivers,
/// each side a quad of two slivers.
inline vtkSmartPointer<vtkPolyData> CADCylinder(int sides)
{
  return CADSolidOfRevolution<vtkCylinderSource>(sides, 3.0, 0.5);
}

/// vtkConeSource's cone: apex at x = 1, the base at x = −1 (radius 0.8), as Testing/Benchmark/cad.py makes it.
inline vtkSmartPointer<vtkPolyData> CADCone(int sides)
{
  return CADSolidOfRevolution<vtkConeSource>(sides, 2.0, 0.8);
}

/// An L profile (3 × 2.5, arms 1 thick) extruded 1.2 along z by vtkLinearExtrusionFilter, capped, as one
/// polygon and six quads: its caps face against its sides.
inline vtkSmartPointer<vtkPolyData> ExtrudedLBracket()
{
  vtkNew<vtkPoints> points;
  const double profile[6][2] = { { 0, 0 }, { 3, 0 }, { 3, 1 }, { 1, 1 }, { 1, 2.5 }, { 0, 2.5 } };
  for (const auto& p : profile)
  {
    points->InsertNextPoint(p[0], p[1], 0.0);
  }
  vtkNew<vtkCellArray> polygon;
  const vtkIdType ids[6] = { 0, 1, 2, 3, 4, 5 };
  polygon->InsertNextCell(6, ids);
  vtkNew<vtkPolyData> lShape;
  lShape->SetPoints(points);
  lShape->SetPolys(polygon);
  vtkNew<vtkLinearExtrusionFilter> extrusion;
  extrusion->SetInputData(lShape);
  extrusion->SetExtrusionTypeToVectorExtrusion();
  extrusion->SetVector(0.0, 0.0, 1.2);
  extrusion->CappingOn();
  extrusion->Update();
  vtkSmartPointer<vtkPolyData> bracket = vtkSmartPointer<vtkPolyData>::New();
  bracket->ShallowCopy(extrusion->GetOutput());
  return bracket;
}

// `surface` with every vertex moved along its normal by uniform noise of RMS `rms` mean edge lengths (raw
// std::mt19937 output from `seed`: the same noise on every platform).
inline vtkSmartPointer<vtkPolyData> NoisyAlongNormals(vtkPolyData* surface, double rms, unsigned seed)
{
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(surface);
  normals->ComputePointNormalsOn();
  normals->ComputeCellNormalsOff();
  normals->SplittingOff();
  normals->Update();
  vtkDataArray* n = normals->GetOutput()->GetPointData()->GetNormals();
  double edges = 0.0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, ids);
    for (int k = 0; k < 3; ++k)
    {
      double x[3], y[3];
      surface->GetPoint(ids->GetId(k), x);
      surface->GetPoint(ids->GetId((k + 1) % 3), y);
      edges += std::sqrt(vtkMath::Distance2BetweenPoints(x, y));
    }
  }
  const double amplitude = std::sqrt(3.0) * rms * edges / (3.0 * surface->GetNumberOfCells());
  auto noisy = vtkSmartPointer<vtkPolyData>::New();
  noisy->DeepCopy(surface);
  std::mt19937 random(seed);
  for (vtkIdType i = 0; i < noisy->GetNumberOfPoints(); ++i)
  {
    double p[3];
    noisy->GetPoint(i, p);
    const double offset = amplitude * (2.0 * (random() / 4294967296.0) - 1.0);
    for (int c = 0; c < 3; ++c)
    {
      p[c] += offset * n->GetComponent(i, c);
    }
    noisy->GetPoints()->SetPoint(i, p);
  }
  return noisy;
}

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

/**
 * Updates `filter` (inputs and properties set by the caller) and tells whether it failed as bad input must:
 * a failed update, an error mentioning `text`, and empty outputs. Prints what it got otherwise.
 */
inline bool FailsWith(vtkAlgorithm* filter, const std::string& text)
{
  vtkNew<MessageCatcher> messages;
  messages->Watch(filter);
  const bool failed = filter->GetExecutive()->Update() == 0;
  bool empty = true;
  for (int port = 0; port < filter->GetNumberOfOutputPorts(); ++port)
  {
    vtkDataSet* output = vtkDataSet::SafeDownCast(filter->GetOutputDataObject(port));
    empty = empty && (!output || output->GetNumberOfPoints() == 0);
  }
  const bool mentioned = messages->ErrorMentions(text);
  if (!(failed && empty && mentioned))
  {
    std::cout << "expected a failure with \"" << text << "\": failed " << failed << ", empty outputs " << empty
              << ", errors:\n";
    for (const std::string& e : messages->Errors)
    {
      std::cout << "  " << e << "\n";
    }
  }
  return failed && empty && mentioned;
}

/**
 * The folder of the shared real surfaces (../shared/data) given on the command line, or an empty string after
 * printing why the test skips (it then returns 125, which ctest reports as skipped).
 */
inline std::string SharedDataOrSkip(int argc, char* argv[])
{
  const std::string shared = argc > 1 ? argv[1] : "";
  if (shared.empty() || !std::ifstream(shared + "/README.md"))
  {
    std::cout << "SKIP: the shared test surfaces (" << shared << ") are not present\n";
    return "";
  }
  return shared;
}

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
