"""Hex meshes in finite-element formats, each with a boundary set a solver can load or constrain.

The formats are written by libraries made for them: Abaqus/CalculiX ``.inp``, Gmsh ``.msh`` (4.1, or 2.2),
Nastran ``.bdf`` and Medit ``.mesh`` by meshio; Exodus II ``.e``/``.exo`` by VTK's vtkExodusIIWriter. Every file
numbers nodes and elements from 1 and keeps VTK's hexahedron node order, which is also Abaqus' C3D8, Gmsh's
hexahedron, Nastran's CHEXA and Medit's Hexahedra order.

The boundary set is the hex mesh's boundary faces (faces of one hex only) and their nodes:

====================  =====================================================  =================================
format                boundary faces                                         boundary nodes
====================  =====================================================  =================================
``.inp``              ``*SURFACE, NAME=BOUNDARY`` (element sets                ``*NSET, NSET=BOUNDARY``
                      ``BOUNDARY_S1`` .. ``BOUNDARY_S6`` by C3D8 face)
``.msh``              quadrangles in physical group 2 ``boundary``           the quadrangles' nodes
``.bdf``              CQUAD4 with property 2                                 ``SET1`` 2
``.mesh``             Quadrilaterals with reference 2                        vertices with reference 2
``.e`` ``.exo``       side set 0 ``boundary``                                node set 0 ``boundary``
====================  =====================================================  =================================

The hexes are element set ``VOLUME`` (``.inp``), physical group 1 ``volume`` (``.msh``), property 1 (``.bdf``),
reference 1 (``.mesh``) and element block 1 (Exodus). Cell data ``ScaledJacobian`` goes where the format has
real-valued element data: ``.msh`` (``$ElementData``, a boundary quadrangle carrying its hex's value) and Exodus
(an element variable).
"""
import os

import numpy

from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_QUAD, VTK_VERTEX, vtkCompositeDataSet,
                                           vtkMultiBlockDataSet, vtkUnstructuredGrid)

from .filecheck import cell_array, vtk_points_of

FE_EXTENSIONS = (".inp", ".msh", ".bdf", ".mesh", ".e", ".exo")
MSH_VERSIONS = ("4.1", "2.2")

# The faces of a VTK hexahedron (vtkHexahedron's face order, each listed outward), with the same face's label in
# Abaqus' C3D8 (S1 = nodes 1 2 3 4, ...) and its side number in Exodus II's HEX8.
HEX_FACES = numpy.array([(0, 4, 7, 3), (1, 2, 6, 5), (0, 1, 5, 4), (3, 7, 6, 2), (0, 3, 2, 1), (4, 5, 6, 7)])
ABAQUS_FACE = (6, 4, 3, 5, 1, 2)
EXODUS_SIDE = (4, 2, 1, 3, 5, 6)

VOLUME_TAG, BOUNDARY_TAG = 1, 2


class FEMeshError(RuntimeError):
    """A hex mesh that cannot be written in a finite-element format."""


def hex_arrays(grid):
    """The points (n, 3) and hexahedra (m, 8, 0-based) of a vtkUnstructuredGrid of hexahedra only."""
    if grid.GetNumberOfCells() == 0:
        raise FEMeshError("the mesh has no cells")
    types = vtk_to_numpy(grid.GetCellTypesArray())
    if numpy.any(types != VTK_HEXAHEDRON):
        raise FEMeshError("the mesh has cells other than hexahedra")
    points = vtk_to_numpy(grid.GetPoints().GetData()).astype(numpy.float64)
    hexes = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).astype(numpy.int64).reshape(-1, 8)
    return points, hexes


def boundary_faces(hexes):
    """The faces that belong to one hexahedron only: (hex index, VTK face index), ordered by hex then face.

    Precondition: a conforming mesh (a face shared by two hexes lists the same four nodes in both)."""
    faces = numpy.sort(hexes[:, HEX_FACES].reshape(-1, 4), axis=1)
    order = numpy.lexsort(faces.T[::-1])  # equal faces side by side
    repeated = numpy.all(faces[order[1:]] == faces[order[:-1]], axis=1)
    alone = numpy.ones(len(order), dtype=bool)
    alone[1:] &= ~repeated
    alone[:-1] &= ~repeated
    once = numpy.sort(order[alone])
    return once // 6, once % 6


class BoundarySet:
    """The boundary set of a hex mesh: its faces (as hex and face index, and as outward quads) and their nodes."""

    def __init__(self, hexes):
        self.hexes, self.faces = boundary_faces(hexes)
        self.quads = hexes[self.hexes[:, None], HEX_FACES[self.faces]]
        self.nodes = numpy.unique(self.quads)


def scaled_jacobians(grid):
    array = grid.GetCellData().GetArray("ScaledJacobian")
    return None if array is None else vtk_to_numpy(array).astype(numpy.float64)


def _meshio():
    import meshio  # Debian's python3-meshio; imported here so that the VTK formats do not need it
    return meshio


def _with_volume_and_boundary(points, hexes, boundary, cell_data=None, point_data=None, field_data=None):
    return _meshio().Mesh(points, [("hexahedron", hexes), ("quad", boundary.quads)], cell_data=cell_data or {},
                          point_data=point_data or {}, field_data=field_data or {})


def _write_abaqus(path, points, hexes, boundary, jacobians):
    sets = {"VOLUME": [numpy.arange(len(hexes))]}
    for face in range(6):
        sets[f"BOUNDARY_S{ABAQUS_FACE[face]}"] = [boundary.hexes[boundary.faces == face]]
    sets = {name: members for name, members in sorted(sets.items()) if len(members[0])}
    mesh = _meshio().Mesh(points, [("hexahedron", hexes)], cell_sets=sets, point_sets={"BOUNDARY": boundary.nodes})
    # CalculiX reads fields of at most 20 characters: 14 significant digits, "-1.2345678901234e-05".
    _meshio().write(path, mesh, file_format="abaqus", float_fmt=".13e")
    # meshio names its hexahedron C3D8RH (reduced integration, hybrid), which CalculiX does not have: the plain
    # trilinear C3D8 instead; and meshio writes no surfaces: the boundary's, by face label.
    surface = "".join(f"{name}, {name[len('BOUNDARY_'):]}\n" for name in sets if name.startswith("BOUNDARY_S"))
    _rewrite(path, lambda text: text.replace("*ELEMENT, TYPE=C3D8RH\n", "*ELEMENT, TYPE=C3D8\n", 1) +
             "*SURFACE, NAME=BOUNDARY, TYPE=ELEMENT\n" + surface)


def _rewrite(path, edit):
    with open(path, encoding="ascii") as f:
        text = f.read()
    with open(path, "w", encoding="ascii") as f:
        f.write(edit(text))


def _write_gmsh(path, points, hexes, boundary, jacobians, version):
    on_boundary = numpy.zeros(len(points), dtype=bool)
    on_boundary[boundary.nodes] = True
    cell_data = {"gmsh:physical": [numpy.full(len(hexes), VOLUME_TAG), numpy.full(len(boundary.quads), BOUNDARY_TAG)],
                 "gmsh:geometrical": [numpy.full(len(hexes), 1), numpy.full(len(boundary.quads), 1)]}
    if jacobians is not None:
        cell_data["ScaledJacobian"] = [jacobians, jacobians[boundary.hexes]]
    # Gmsh 4.1 attaches physical groups to entities, which meshio builds from each node's entity: volume 1 inside,
    # surface 1 on the boundary.
    dim_tags = numpy.column_stack([numpy.where(on_boundary, 2, 3), numpy.ones(len(points), dtype=int)])
    mesh = _with_volume_and_boundary(points, hexes, boundary, cell_data=cell_data,
                                     point_data={"gmsh:dim_tags": dim_tags} if version == "4.1" else {},
                                     field_data={"volume": numpy.array([VOLUME_TAG, 3]),
                                                 "boundary": numpy.array([BOUNDARY_TAG, 2])})
    _meshio().write(path, mesh, file_format="gmsh" if version == "4.1" else "gmsh22", binary=False)


def _nastran_printable(points):
    """The points rounded to 10 significant digits, with values below 1e-99 set to 0. meshio prints a GRID* card's
    coordinates with at most 12 significant digits and asserts that each fits its 16 characters, which a negative
    value of 11 digits or more does not ("-1.23456789012E-1"). Raises FEMeshError for coordinates of 1e100 or more."""
    if numpy.abs(points).max() >= 1e100:
        raise FEMeshError("Nastran's 16-character fields cannot hold coordinates of 1e100 or more")
    points = numpy.where(numpy.abs(points) < 1e-99, 0.0, points)
    return numpy.char.mod("%.9e", points).astype(numpy.float64)


def _write_nastran(path, points, hexes, boundary, jacobians):
    mesh = _with_volume_and_boundary(_nastran_printable(points), hexes, boundary, cell_data={
        "nastran:ref": [numpy.full(len(hexes), VOLUME_TAG), numpy.full(len(boundary.quads), BOUNDARY_TAG)]})
    _meshio().write(path, mesh, file_format="nastran")
    # meshio writes no sets: the boundary nodes as SET1 2 (small fields, 8 ids to a line), before ENDDATA
    ids = [f"{i + 1:<8d}" for i in boundary.nodes]
    lines = ["SET1    " + f"{BOUNDARY_TAG:<8d}" + "".join(ids[:7])]
    lines += ["+       " + "".join(ids[i:i + 8]) for i in range(7, len(ids), 8)]
    lines = [line + "+" if k + 1 < len(lines) else line.rstrip() for k, line in enumerate(lines)]
    _rewrite(path, lambda text: text.replace("ENDDATA", "\n".join(lines) + "\nENDDATA", 1))


def _write_medit(path, points, hexes, boundary, jacobians):
    references = numpy.full(len(points), VOLUME_TAG)
    references[boundary.nodes] = BOUNDARY_TAG
    mesh = _with_volume_and_boundary(points, hexes, boundary, point_data={"medit:ref": references}, cell_data={
        "medit:ref": [numpy.full(len(hexes), VOLUME_TAG), numpy.full(len(boundary.quads), BOUNDARY_TAG)]})
    _meshio().write(path, mesh, file_format="medit")


def _unstructured(points, cells, cell_type):
    grid = vtkUnstructuredGrid()
    grid.SetPoints(vtk_points_of(points))
    grid.SetCells(cell_type, cell_array([cells]))
    return grid


def _id_array(name, values):
    array = numpy_to_vtkIdTypeArray(numpy.ascontiguousarray(values, dtype=numpy.int64), deep=1)
    array.SetName(name)
    return array


def _named_block(parent, index, name, data):
    parent.SetBlock(index, data)
    parent.GetMetaData(index).Set(vtkCompositeDataSet.NAME(), name)


def _exodus_input(grid, points, hexes, boundary):
    """The multiblock vtkExodusIIWriter turns into element block, side set and node set (the structure
    vtkExodusIIReader produces): global ids from 1, each side as its hex's index and VTK face index. The sets are
    named "boundary"; their ids are 0, as the writer gives a set whose name has no "ID:" in it."""
    volume = vtkUnstructuredGrid()
    volume.CopyStructure(grid)
    if grid.GetCellData().GetArray("ScaledJacobian") is not None:  # an element variable
        volume.GetCellData().AddArray(grid.GetCellData().GetArray("ScaledJacobian"))
    block = numpy_to_vtk(numpy.full(len(hexes), VOLUME_TAG, dtype=numpy.int32), deep=1)
    block.SetName("ObjectId")  # the element block's id, which the writer does not write as a variable
    volume.GetCellData().AddArray(block)
    volume.GetCellData().SetGlobalIds(_id_array("GlobalElementId", numpy.arange(1, len(hexes) + 1)))
    volume.GetPointData().SetGlobalIds(_id_array("GlobalNodeId", numpy.arange(1, len(points) + 1)))
    sides = _unstructured(points, boundary.quads, VTK_QUAD)
    sides.GetCellData().AddArray(_id_array("SourceElementId", boundary.hexes))
    side_numbers = numpy_to_vtk(boundary.faces.astype(numpy.int32), deep=1)
    side_numbers.SetName("SourceElementSide")
    sides.GetCellData().AddArray(side_numbers)
    nodes = _unstructured(points[boundary.nodes], numpy.arange(len(boundary.nodes))[:, None], VTK_VERTEX)
    nodes.GetPointData().AddArray(_id_array("GlobalNodeId", boundary.nodes + 1))
    root = vtkMultiBlockDataSet()
    for index, (group, name, data) in enumerate((("Element Blocks", "volume", volume),
                                                 ("Side Sets", "boundary", sides),
                                                 ("Node Sets", "boundary", nodes))):
        child = vtkMultiBlockDataSet()
        _named_block(child, 0, name, data)
        _named_block(root, index, group, child)
    return root


def _write_exodus(path, grid, points, hexes, boundary):
    from vtkmodules.vtkIOExodus import vtkExodusIIWriter
    writer = vtkExodusIIWriter()
    writer.SetFileName(path)
    writer.SetStoreDoubles(1)  # coordinates and variables as they are in memory, not single precision
    writer.SetInputData(_exodus_input(grid, points, hexes, boundary))
    writer.Write()
    if not os.path.isfile(path) or os.path.getsize(path) == 0:
        raise FEMeshError("vtkExodusIIWriter wrote nothing")


def write_fe_mesh(grid, path, msh_version="4.1"):
    """Writes a hex mesh (vtkUnstructuredGrid of hexahedra) by extension, with its boundary set (see the module's
    documentation). msh_version: "4.1" or "2.2" for ``.msh``. Raises FEMeshError or OSError."""
    extension = os.path.splitext(path)[1].lower()
    if extension not in FE_EXTENSIONS:
        raise FEMeshError(f"unknown finite-element extension '{extension}' (known: {', '.join(FE_EXTENSIONS)})")
    if msh_version not in MSH_VERSIONS:
        raise FEMeshError(f"unknown Gmsh version '{msh_version}' (known: {', '.join(MSH_VERSIONS)})")
    points, hexes = hex_arrays(grid)
    boundary = BoundarySet(hexes)
    jacobians = scaled_jacobians(grid)
    if extension in (".e", ".exo"):
        _write_exodus(path, grid, points, hexes, boundary)
    elif extension == ".msh":
        _write_gmsh(path, points, hexes, boundary, jacobians, msh_version)
    else:
        {".inp": _write_abaqus, ".bdf": _write_nastran, ".mesh": _write_medit}[extension](
            path, points, hexes, boundary, jacobians)
