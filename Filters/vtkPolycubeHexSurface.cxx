#include "vtkPolycubeHexSurface.h"

#include "Mesh/SurfaceRefinement.h"

#include <vtkAbstractArray.h>
#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <iomanip>
#include <memory>
#include <sstream>

namespace polycubehex
{

namespace
{
// `mesh`'s points (as doubles) and triangles into `output`.
void SetPointsAndTriangles(const TriangleMesh& mesh, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.NumberOfPoints());
  for (int i = 0; i < mesh.NumberOfPoints(); ++i)
  {
    points->SetPoint(i, mesh.Points[i].data());
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(mesh.NumberOfTriangles(), 3 * mesh.NumberOfTriangles());
  for (const Triangle& t : mesh.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
}
} // namespace

bool ExtractCheckedSurface(vtkAlgorithm* self, vtkPolyData* input, CheckedSurface& surface)
{
  surface = CheckedSurface();
  const vtkIdType nonSurfaceCells = input ? input->GetNumberOfVerts() + input->GetNumberOfLines() : 0;

  // Polygons with fewer than three points cannot be triangulated: they are degenerate triangles.
  vtkIdType shortPolygons = 0, polygonsToSplit = input ? input->GetNumberOfStrips() : 0;
  vtkNew<vtkPolyData> surfaceCells;
  if (input && input->GetPolys())
  {
    vtkNew<vtkIdList> ids;
    vtkCellArray* polys = input->GetPolys();
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
    {
      polys->GetCellAtId(c, ids);
      shortPolygons += ids->GetNumberOfIds() < 3 ? 1 : 0;
      polygonsToSplit += ids->GetNumberOfIds() > 3 ? 1 : 0;
    }
    surfaceCells->SetPoints(input->GetPoints());
    surfaceCells->SetPolys(input->GetPolys());
    surfaceCells->SetStrips(input->GetStrips());
    surfaceCells->GetPointData()->PassData(input->GetPointData());
    // Cell data of polygons and strips only: vertices and lines come first in a vtkPolyData's cell order.
    surfaceCells->GetCellData()->CopyAllocate(input->GetCellData(), input->GetNumberOfPolys() + input->GetNumberOfStrips());
    const vtkIdType first = nonSurfaceCells;
    for (vtkIdType c = 0; c < input->GetNumberOfPolys() + input->GetNumberOfStrips(); ++c)
    {
      surfaceCells->GetCellData()->CopyData(input->GetCellData(), first + c, c);
    }
  }
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(surfaceCells);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  surface.Cells = triangulate->GetOutput();

  TriangleMesh raw;
  if (vtkPoints* points = surface.Cells->GetPoints())
  {
    raw.Points.resize(points->GetNumberOfPoints());
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      points->GetPoint(i, raw.Points[i].data());
    }
  }
  vtkCellArray* triangles = surface.Cells->GetPolys();
  raw.Triangles.reserve(triangles->GetNumberOfCells());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < triangles->GetNumberOfCells(); ++c)
  {
    triangles->GetCellAtId(c, ids);
    raw.Triangles.push_back({ static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
      static_cast<int>(ids->GetId(2)) });
  }

  surface.Report.TriangulatedCells = static_cast<int>(polygonsToSplit);
  bool valid = PrepareSurface(
    raw, static_cast<int>(nonSurfaceCells), surface.Mesh, surface.SourcePoint, surface.Report, &surface.Topology);
  if (shortPolygons > 0)
  {
    surface.Report.Defects.DegenerateTriangles += static_cast<int>(shortPolygons);
    surface.Report.Defects.Empty = false;
    valid = false;
  }
  if (!valid)
  {
    surface.Topology.reset(); // nothing reads the topology of an invalid surface
    std::ostringstream message;
    message << "The input is not a closed, manifold, single-component triangle surface:";
    for (const std::string& e : surface.Report.Errors())
    {
      message << "\n  - " << e;
    }
    vtkErrorWithObjectMacro(self, << message.str());
    return false;
  }
  for (const std::string& w : surface.Report.Warnings())
  {
    vtkWarningWithObjectMacro(self, << "Repaired the input without loss: " << w << ".");
  }
  return true;
}

int RefineCheckedSurface(vtkAlgorithm* self, CheckedSurface& surface, double maximumFraction)
{
  // Most surfaces are left alone: the check alone, without the copies a refinement starts with.
  if (maximumFraction >= 1.0 || RingsAreLocal(surface.Mesh, *surface.Topology, maximumFraction))
  {
    return 0;
  }
  const RefinedSurface refined = RefineToLocalRings(surface.Mesh, *surface.Topology, maximumFraction);
  if (refined.Rounds == 0)
  {
    return 0;
  }
  const TriangleMesh& mesh = refined.Mesh;
  vtkNew<vtkPolyData> cells;
  SetPointsAndTriangles(mesh, cells);

  // Point data: the arrays are indexed by the input's points (surface.SourcePoint of a mesh point).
  vtkPointData* inPD = surface.Cells->GetPointData();
  vtkPointData* outPD = cells->GetPointData();
  vtkNew<vtkIdList> sources;
  std::vector<double> weights;
  for (int a = 0; a < inPD->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* in = inPD->GetAbstractArray(a);
    vtkSmartPointer<vtkAbstractArray> out = vtkSmartPointer<vtkAbstractArray>::Take(in->NewInstance());
    out->SetName(in->GetName());
    out->SetNumberOfComponents(in->GetNumberOfComponents());
    out->SetNumberOfTuples(mesh.NumberOfPoints());
    const bool interpolate = in->GetDataType() == VTK_DOUBLE || in->GetDataType() == VTK_FLOAT;
    for (int p = 0; p < mesh.NumberOfPoints(); ++p)
    {
      const std::vector<std::pair<int, double>>& from = refined.Sources[p];
      if (interpolate)
      {
        sources->SetNumberOfIds(static_cast<vtkIdType>(from.size()));
        weights.resize(from.size());
        for (size_t k = 0; k < from.size(); ++k)
        {
          sources->SetId(static_cast<vtkIdType>(k), surface.SourcePoint[from[k].first]);
          weights[k] = from[k].second;
        }
        out->InterpolateTuple(p, sources, in, weights.data());
      }
      else
      {
        // The nearest input point: the largest weight, the first of equal ones.
        size_t nearest = 0;
        for (size_t k = 1; k < from.size(); ++k)
        {
          nearest = from[k].second > from[nearest].second ? k : nearest;
        }
        out->SetTuple(p, surface.SourcePoint[from[nearest].first], in);
      }
    }
    outPD->AddArray(out);
  }
  for (int attribute = 0; attribute < vtkDataSetAttributes::NUM_ATTRIBUTES; ++attribute)
  {
    if (vtkAbstractArray* active = inPD->GetAbstractAttribute(attribute))
    {
      outPD->SetActiveAttribute(active->GetName(), attribute);
    }
  }
  vtkCellData* inCD = surface.Cells->GetCellData();
  cells->GetCellData()->CopyAllocate(inCD, mesh.NumberOfTriangles());
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    cells->GetCellData()->CopyData(inCD, refined.SourceTriangle[t], t);
  }

  const int before = surface.Mesh.NumberOfTriangles();
  surface.Mesh = mesh;
  surface.SourcePoint.resize(mesh.NumberOfPoints());
  for (int i = 0; i < mesh.NumberOfPoints(); ++i)
  {
    surface.SourcePoint[i] = i;
  }
  surface.Cells = cells;
  surface.Topology = std::make_unique<MeshTopology>(surface.Mesh);

  std::ostringstream message;
  message << std::setprecision(2) << "Refined the input without loss: a triangle's two-ring covered "
          << 100.0 * refined.LargestFractionBefore << "% of the area (more than MaximumRingArea, "
          << 100.0 * maximumFraction
          << "%), too much for the labeling's neighbourhoods to be local (a CAD tessellation?); edges split at "
             "their midpoints in "
          << refined.Rounds << (refined.Rounds == 1 ? " round" : " rounds") << " and " << refined.Flips
          << " flipped within planes: " << before
          << " triangles became " << mesh.NumberOfTriangles() << ", the largest two-ring "
          << 100.0 * refined.LargestFractionAfter << "%.";
  vtkWarningWithObjectMacro(self, << message.str());
  return refined.Rounds;
}

void AddVectors(vtkDataSetAttributes* attributes, const char* name, const std::vector<Vec3>& values)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (size_t i = 0; i < values.size(); ++i)
  {
    array->SetTypedTuple(static_cast<vtkIdType>(i), values[i].data());
  }
  attributes->AddArray(array);
}

void AddFieldValue(vtkFieldData* field, const char* name, int value)
{
  vtkNew<vtkIntArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  field->AddArray(array);
}

void AddFieldValues(vtkFieldData* field, const char* name, const std::vector<double>& values)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  for (double v : values)
  {
    array->InsertNextValue(v);
  }
  field->AddArray(array);
}

std::string InvalidReasons(vtkFieldData* field)
{
  std::string reasons;
  if (auto* why = vtkStringArray::SafeDownCast(field->GetAbstractArray("InvalidReasons")))
  {
    for (vtkIdType i = 0; i < why->GetNumberOfValues(); ++i)
    {
      reasons += (reasons.empty() ? "" : "; ") + why->GetValue(i);
    }
  }
  return reasons;
}

void BuildSurfaceOutput(vtkPolyData* input, const CheckedSurface& surface, vtkPolyData* output)
{
  const TriangleMesh& mesh = surface.Mesh;
  output->Initialize();
  SetPointsAndTriangles(mesh, output);

  vtkPointData* inPD = surface.Cells->GetPointData();
  output->GetPointData()->CopyAllocate(inPD, mesh.NumberOfPoints());
  for (int i = 0; i < mesh.NumberOfPoints(); ++i)
  {
    output->GetPointData()->CopyData(inPD, surface.SourcePoint[i], i);
  }
  output->GetCellData()->PassData(surface.Cells->GetCellData());
  output->GetFieldData()->PassData(input->GetFieldData());
}

} // namespace polycubehex
