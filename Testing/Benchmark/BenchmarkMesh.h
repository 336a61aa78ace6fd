// The benchmarks' conversion of a triangle vtkPolyData to the core's arrays (no check, no repair: the
// benchmark models are clean, and the bare CGAL call must see exactly what the filter sees).
#ifndef PolycubeHex_BenchmarkMesh_h
#define PolycubeHex_BenchmarkMesh_h

#include "Mesh/TriangleMesh.h"

#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

inline polycubehex::TriangleMesh ToTriangleMesh(vtkPolyData* surface)
{
  polycubehex::TriangleMesh mesh;
  mesh.Points.resize(surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    surface->GetPoint(i, mesh.Points[i].data());
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, ids);
    mesh.Triangles.push_back({ int(ids->GetId(0)), int(ids->GetId(1)), int(ids->GetId(2)) });
  }
  return mesh;
}

#endif
