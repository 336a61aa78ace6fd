/**
 * @file vtkPolycubeHexSurface.h
 * @brief The VTK side of the shared input check: vtkPolyData to a checked TriangleMesh and back.
 *
 * Every PolycubeHex filter calls ExtractCheckedSurface first. Lossless repairs (triangulating polygons and
 * strips, merging duplicate points, dropping unused points, orienting outward) are applied and reported with
 * vtkWarningMacro; every other defect is reported with vtkErrorMacro, naming the problem, its count and a VTK
 * filter that would fix it, and the filter must then return 0 with an empty output.
 */
#ifndef vtkPolycubeHexSurface_h
#define vtkPolycubeHexSurface_h

#include "Mesh/SurfaceCheck.h"
#include "Mesh/TriangleMesh.h"

#include <vtkDataSetAttributes.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkFieldData;
class vtkPolyData;

namespace polycubehex
{

/// A checked surface together with what is needed to carry the input's arrays over to outputs.
struct CheckedSurface
{
  TriangleMesh Mesh;
  std::vector<int> SourcePoint;        ///< input point of each mesh point
  vtkSmartPointer<vtkPolyData> Cells;  ///< the input's triangles (after triangulation), for cell data
  SurfaceReport Report;
  std::unique_ptr<MeshTopology> Topology; ///< Mesh's topology, which the check built
};

/**
 * Converts and checks `input`. On failure reports every defect through `self`'s error macro and
 * returns false; on success warns about the lossless repairs that were applied.
 */
bool ExtractCheckedSurface(vtkAlgorithm* self, vtkPolyData* input, CheckedSurface& surface);

/// Adds a one-component array named `name` holding `values` to `attributes`.
template <class ArrayT, class Values>
void AddArray(vtkDataSetAttributes* attributes, const char* name, const Values& values)
{
  vtkNew<ArrayT> array;
  array->SetName(name);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (size_t i = 0; i < values.size(); ++i)
  {
    array->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  attributes->AddArray(array);
}

/// Adds a three-component double array.
void AddVectors(vtkDataSetAttributes* attributes, const char* name, const std::vector<Vec3>& values);

/// Adds a one-tuple int array to field data.
void AddFieldValue(vtkFieldData* field, const char* name, int value);

/// Adds a double array with `values` as its tuples (one component) to field data.
void AddFieldValues(vtkFieldData* field, const char* name, const std::vector<double>& values);

/// A polycube's field data `InvalidReasons` (vtkGHBECVTPolycube) joined by "; ", empty without it.
std::string InvalidReasons(vtkFieldData* field);

/**
 * Refines `surface` losslessly where one triangle's two-ring covers more than `maximumFraction` of its area
 * (SurfaceRefinement.h), carrying the input's arrays over: cell data from the input triangle each new one lies
 * in; floating-point point data interpolated at the new points; other point data (ids, labels) from the input
 * point of largest weight. Warns through `self` when it refined. @return the rounds applied (0: unchanged).
 */
int RefineCheckedSurface(vtkAlgorithm* self, CheckedSurface& surface, double maximumFraction);

/// Writes the checked surface into `output` with the input's point data (through SourcePoint) and cell data.
void BuildSurfaceOutput(vtkPolyData* input, const CheckedSurface& surface, vtkPolyData* output);

} // namespace polycubehex

#endif
