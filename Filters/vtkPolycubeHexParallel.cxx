#include "vtkPolycubeHexParallel.h"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <vector>

namespace polycubehex
{

namespace
{
/// The global id of each tuple of `ids` (a vtkDataSetAttributes' GlobalIds array).
std::vector<vtkIdType> GlobalIds(vtkDataArray* ids)
{
  std::vector<vtkIdType> values(ids->GetNumberOfTuples());
  for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
  {
    values[i] = static_cast<vtkIdType>(ids->GetTuple1(i));
  }
  return values;
}

/// `appended` with its points merged by global point id and ordered by it, and its cells ordered by global
/// cell id (each when present); the polygons only, with their point and cell data.
vtkSmartPointer<vtkPolyData> OrderByGlobalIds(vtkPolyData* appended)
{
  const vtkIdType np = appended->GetNumberOfPoints(), nc = appended->GetNumberOfPolys();
  // Points: the first point of each global id, in increasing id order.
  std::vector<vtkIdType> newPoint(np);
  std::vector<vtkIdType> kept; // appended point of each new point
  if (vtkDataArray* ids = appended->GetPointData()->GetGlobalIds())
  {
    const std::vector<vtkIdType> global = GlobalIds(ids);
    std::map<vtkIdType, vtkIdType> first;
    for (vtkIdType i = 0; i < np; ++i)
    {
      first.emplace(global[i], i);
    }
    std::map<vtkIdType, vtkIdType> index;
    for (const auto& entry : first)
    {
      index[entry.first] = static_cast<vtkIdType>(kept.size());
      kept.push_back(entry.second);
    }
    for (vtkIdType i = 0; i < np; ++i)
    {
      newPoint[i] = index[global[i]];
    }
  }
  else
  {
    kept.resize(np);
    std::iota(kept.begin(), kept.end(), 0);
    std::iota(newPoint.begin(), newPoint.end(), 0);
  }
  // Cells: by global id, ties in appended order.
  std::vector<vtkIdType> order(nc);
  std::iota(order.begin(), order.end(), 0);
  if (vtkDataArray* ids = appended->GetCellData()->GetGlobalIds())
  {
    const std::vector<vtkIdType> global = GlobalIds(ids);
    std::stable_sort(order.begin(), order.end(), [&](vtkIdType a, vtkIdType b) { return global[a] < global[b]; });
  }

  auto result = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(appended->GetPoints()->GetDataType());
  points->SetNumberOfPoints(static_cast<vtkIdType>(kept.size()));
  result->GetPointData()->CopyAllocate(appended->GetPointData(), static_cast<vtkIdType>(kept.size()));
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(kept.size()); ++i)
  {
    points->SetPoint(i, appended->GetPoint(kept[i]));
    result->GetPointData()->CopyData(appended->GetPointData(), kept[i], i);
  }
  result->SetPoints(points);
  // vtkAppendPolyData puts the polygons after any vertices and lines: cell ids of polygons start past them.
  const vtkIdType firstPolygon = appended->GetNumberOfVerts() + appended->GetNumberOfLines();
  vtkNew<vtkCellArray> polygons;
  result->GetCellData()->CopyAllocate(appended->GetCellData(), nc);
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < nc; ++c)
  {
    appended->GetPolys()->GetCellAtId(order[c], cell);
    for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
    {
      cell->SetId(k, newPoint[cell->GetId(k)]);
    }
    polygons->InsertNextCell(cell);
    result->GetCellData()->CopyData(appended->GetCellData(), firstPolygon + order[c], c);
  }
  result->SetPolys(polygons);
  return result;
}

/// Rank 0's surface from every rank's piece.
vtkSmartPointer<vtkPolyData> Assemble(const std::vector<vtkSmartPointer<vtkDataObject>>& pieces)
{
  std::vector<vtkPolyData*> held;
  for (const auto& piece : pieces)
  {
    auto* poly = vtkPolyData::SafeDownCast(piece);
    if (poly && poly->GetNumberOfCells() > 0)
    {
      held.push_back(poly);
    }
  }
  if (held.empty())
  {
    return vtkSmartPointer<vtkPolyData>::New();
  }
  if (held.size() == 1)
  {
    return held[0]; // the serial run's input
  }
  vtkNew<vtkAppendPolyData> append;
  for (vtkPolyData* piece : held)
  {
    append->AddInputData(piece);
  }
  append->Update();
  vtkSmartPointer<vtkPolyData> surface = OrderByGlobalIds(append->GetOutput());
  surface->GetFieldData()->ShallowCopy(held[0]->GetFieldData());
  return surface;
}
} // namespace

vtkSmartPointer<vtkPolyData> GatherOnFirstRank(vtkMultiProcessController* controller, vtkPolyData* input)
{
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return input;
  }
  vtkNew<vtkPolyData> piece;
  if (input)
  {
    piece->ShallowCopy(input);
    if (piece->GetCellGhostArray())
    {
      piece->RemoveGhostCells();
    }
  }
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  controller->Gather(piece, pieces, 0);
  if (controller->GetLocalProcessId() != 0)
  {
    return nullptr;
  }
  return Assemble(pieces);
}

} // namespace polycubehex
