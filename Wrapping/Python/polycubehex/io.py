"""Reading surfaces and writing surfaces and hex meshes by file extension, for the polycubehex command and scripts."""
import os

from vtkmodules.vtkCommonCore import vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
from vtkmodules.vtkIOLegacy import vtkDataSetReader, vtkPolyDataWriter, vtkUnstructuredGridWriter
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter

SURFACE_EXTENSIONS = (".obj", ".off", ".stl", ".ply", ".vtp", ".vtk")


class SurfaceFileError(RuntimeError):
    """A surface file that is missing, unreadable or of an unknown kind."""


def _read_off(path):
    """Object File Format (OFF): the header, counts, vertices, then polygons as 'n i0 ... in-1'."""
    with open(path, encoding="utf-8", errors="replace") as f:
        words = [w for line in f for w in line.split("#", 1)[0].split()]
    if not words or not words[0].endswith("OFF"):
        raise SurfaceFileError(f"{path}: not an OFF file (no OFF header)")
    try:
        position = 1
        nv, nf = int(words[position]), int(words[position + 1])
        position += 3
        points = vtkPoints()
        points.SetDataTypeToDouble()
        for _ in range(nv):
            points.InsertNextPoint(float(words[position]), float(words[position + 1]), float(words[position + 2]))
            position += 3
        polys = vtkCellArray()
        for _ in range(nf):
            n = int(words[position])
            polys.InsertNextCell(n, [int(w) for w in words[position + 1:position + 1 + n]])
            position += 1 + n
    except (IndexError, ValueError) as error:
        raise SurfaceFileError(f"{path}: truncated or malformed OFF file ({error})") from None
    surface = vtkPolyData()
    surface.SetPoints(points)
    surface.SetPolys(polys)
    return surface


def read_surface(path):
    """Reads a surface from .obj, .off, .stl, .ply, .vtp or .vtk (legacy; any dataset, its surface taken)."""
    extension = os.path.splitext(path)[1].lower()
    if extension not in SURFACE_EXTENSIONS:
        raise SurfaceFileError(f"{path}: unknown surface extension '{extension}' "
                               f"(known: {', '.join(SURFACE_EXTENSIONS)})")
    if not os.path.isfile(path):
        raise SurfaceFileError(f"{path}: no such file")
    if extension == ".off":
        return _read_off(path)
    reader = {".obj": vtkOBJReader, ".stl": vtkSTLReader, ".ply": vtkPLYReader,
              ".vtp": vtkXMLPolyDataReader, ".vtk": vtkDataSetReader}[extension]()
    reader.SetFileName(path)
    reader.Update()
    output = reader.GetOutputDataObject(0)
    if output is None or output.GetNumberOfPoints() == 0:
        raise SurfaceFileError(f"{path}: could not be read, or holds no points")
    if not isinstance(output, vtkPolyData):
        geometry = vtkGeometryFilter()
        geometry.SetInputData(output)
        geometry.Update()
        output = geometry.GetOutput()
    surface = vtkPolyData()
    surface.ShallowCopy(output)
    return surface


def write_polydata(polydata, path):
    """Writes .vtp (XML, binary) or .vtk (legacy)."""
    extension = os.path.splitext(path)[1].lower()
    if extension == ".vtp":
        writer = vtkXMLPolyDataWriter()
        writer.SetDataModeToBinary()
    elif extension == ".vtk":
        writer = vtkPolyDataWriter()
        writer.SetFileTypeToBinary()
    else:
        raise SurfaceFileError(f"{path}: unknown output extension '{extension}' (known: .vtp, .vtk)")
    writer.SetFileName(path)
    writer.SetInputData(polydata)
    if not writer.Write():
        raise SurfaceFileError(f"{path}: could not be written")


MESH_EXTENSIONS = (".vtu", ".vtk", ".mesh")


def _write_medit(grid, path):
    """Medit ASCII .mesh (MeshVersionFormatted 2): vertices, then hexahedra with 1-based indices in VTK's order
    (bottom face counter-clockwise seen from the top, then the top face), reference 0."""
    points = grid.GetPoints()
    with open(path, "w", encoding="ascii") as f:
        f.write("MeshVersionFormatted 2\nDimension 3\n\nVertices\n")
        f.write(f"{grid.GetNumberOfPoints()}\n")
        for i in range(grid.GetNumberOfPoints()):
            x, y, z = points.GetPoint(i)
            f.write(f"{x:.17g} {y:.17g} {z:.17g} 0\n")
        f.write(f"\nHexahedra\n{grid.GetNumberOfCells()}\n")
        cell = vtkIdList()
        for c in range(grid.GetNumberOfCells()):
            grid.GetCellPoints(c, cell)
            f.write(" ".join(str(cell.GetId(k) + 1) for k in range(cell.GetNumberOfIds())) + " 0\n")
        f.write("\nEnd\n")


def write_mesh(grid, path):
    """Writes a vtkUnstructuredGrid by extension: .vtu (XML, binary), .vtk (legacy, binary), .mesh (Medit)."""
    extension = os.path.splitext(path)[1].lower()
    directory = os.path.dirname(path)
    if directory:
        os.makedirs(directory, exist_ok=True)
    if extension == ".mesh":
        try:
            _write_medit(grid, path)
        except OSError as error:
            raise SurfaceFileError(f"{path}: could not be written ({error})") from None
        return
    if extension == ".vtu":
        writer = vtkXMLUnstructuredGridWriter()
        writer.SetDataModeToBinary()
    elif extension == ".vtk":
        writer = vtkUnstructuredGridWriter()
        writer.SetFileTypeToBinary()
    else:
        raise SurfaceFileError(f"{path}: unknown mesh extension '{extension}' (known: {', '.join(MESH_EXTENSIONS)})")
    writer.SetFileName(path)
    writer.SetInputData(grid)
    if not writer.Write():
        raise SurfaceFileError(f"{path}: could not be written")
