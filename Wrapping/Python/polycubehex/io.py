"""Reading surfaces and writing surfaces and hex meshes by file extension, for the polycubehex command and scripts."""
import os

from vtkmodules.vtkCommonDataModel import vtkFieldData, vtkPolyData
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
from vtkmodules.vtkIOLegacy import vtkDataSetReader, vtkPolyDataWriter, vtkUnstructuredGridWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter

from .femesh import FE_EXTENSIONS, FEMeshError, write_fe_mesh
from .filecheck import ReaderMessages, SurfaceFileError, check_obj, check_stl, check_surface, read_off, read_ply

SURFACE_EXTENSIONS = (".obj", ".off", ".stl", ".ply", ".vtp", ".vtk")


def _read_with_vtk(path, reader):
    """Runs a VTK reader; anything it reports while reading (error or warning) fails the read."""
    reader.SetFileName(path)
    with ReaderMessages() as messages:
        reader.Update()
    if messages.text():
        raise SurfaceFileError(f"{path}: the VTK reader reported: {messages.text()[:300]}")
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


def _read_counted(path, reader, expected, what):
    """Runs a VTK reader and checks that it read the `expected` polygons the file holds (`what` names them)."""
    surface = _read_with_vtk(path, reader)
    read = surface.GetPolys().GetNumberOfCells()
    if read != expected:
        raise SurfaceFileError(f"{path}: the reader read {read} {what} where the file holds {expected}: the file is "
                               f"corrupted")
    return surface


def _read_stl(path):
    kind, triangles = check_stl(path)
    return _read_counted(path, vtkSTLReader(), triangles, f"triangles ({kind} STL)")


def _read_obj(path):
    return _read_counted(path, vtkOBJReader(), check_obj(path)[1], "faces")


_READERS = {".obj": _read_obj, ".off": read_off, ".stl": _read_stl, ".ply": read_ply,
            ".vtp": lambda path: _read_with_vtk(path, vtkXMLPolyDataReader()),
            ".vtk": lambda path: _read_with_vtk(path, vtkDataSetReader())}


def read_surface(path):
    """Reads a surface from .obj, .off, .stl, .ply, .vtp or .vtk (legacy; any dataset, its surface taken).

    Each file is checked before and after its reader (see filecheck): a truncated, corrupted or non-finite file
    raises SurfaceFileError naming what is wrong; nothing is read silently altered."""
    extension = os.path.splitext(path)[1].lower()
    if extension not in SURFACE_EXTENSIONS:
        raise SurfaceFileError(f"{path}: unknown surface extension '{extension}' "
                               f"(known: {', '.join(SURFACE_EXTENSIONS)})")
    if os.path.isdir(path):
        raise SurfaceFileError(f"{path}: is a folder, not a file")
    if not os.path.isfile(path):
        raise SurfaceFileError(f"{path}: no such file")
    if os.path.getsize(path) == 0:
        raise SurfaceFileError(f"{path}: the file is empty")
    try:
        surface = _READERS[extension](path)
    except OSError as error:
        raise SurfaceFileError(f"{path}: could not be read ({error.strerror or error})") from None
    except MemoryError:
        raise SurfaceFileError(f"{path}: does not fit in memory") from None
    check_surface(path, surface)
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


MESH_EXTENSIONS = (".vtu", ".vtk") + FE_EXTENSIONS


def _without_string_arrays(data):
    """A shallow copy of `data` without string arrays in its field, point and cell data: meshio and other readers of
    .vtu refuse them ("Illegal data type 'String'"); the reasons they would hold are in the command's report."""
    copy = data.NewInstance()
    copy.ShallowCopy(data)
    field = vtkFieldData()  # a new one: a shallow copy may share the original's
    for i in range(data.GetFieldData().GetNumberOfArrays()):
        if not data.GetFieldData().GetAbstractArray(i).IsA("vtkStringArray"):
            field.AddArray(data.GetFieldData().GetAbstractArray(i))
    copy.SetFieldData(field)
    for attributes in (copy.GetPointData(), copy.GetCellData()):
        strings = [attributes.GetAbstractArray(i).GetName() for i in range(attributes.GetNumberOfArrays())
                   if attributes.GetAbstractArray(i).IsA("vtkStringArray")]
        for name in strings:
            attributes.RemoveArray(name)
    return copy


def write_mesh(grid, path, msh_version="4.1"):
    """Writes a hex mesh (vtkUnstructuredGrid) by extension: .vtu (XML, binary) and .vtk (legacy, binary) by VTK's
    writers; .inp (Abaqus/CalculiX), .msh (Gmsh msh_version "4.1" or "2.2"), .bdf (Nastran), .mesh (Medit) and
    .e/.exo (Exodus II) with a boundary set (polycubehex.femesh). Raises SurfaceFileError naming the problem."""
    extension = os.path.splitext(path)[1].lower()
    directory = os.path.dirname(path)
    if directory:
        try:
            os.makedirs(directory, exist_ok=True)
        except OSError as error:
            raise SurfaceFileError(f"{path}: its folder cannot be made ({error.strerror or error})") from None
    if extension in FE_EXTENSIONS:
        try:
            write_fe_mesh(grid, path, msh_version)
        except OSError as error:
            raise SurfaceFileError(f"{path}: could not be written ({error.strerror or error})") from None
        except FEMeshError as error:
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
    writer.SetInputData(_without_string_arrays(grid))
    if not writer.Write():
        raise SurfaceFileError(f"{path}: could not be written")
