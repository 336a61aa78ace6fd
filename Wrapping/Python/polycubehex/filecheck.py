"""Checks of surface files before and after a reader sees them, so that a bad file is a named error.

VTK's readers are made for trusted files: vtkPLYReader frees memory twice or segfaults on a truncated or
corrupted PLY file, vtkOBJReader turns `nan` and `inf` into 0 and keeps face indices past the last vertex,
vtkSTLReader reads a truncated binary file as far as it goes, and a corrupted ASCII one as binary. So:

- PLY is read by meshio (which raises on malformed data) after its header is checked here;
- OBJ is scanned here first (every coordinate a finite number, every index a vertex);
- STL's kind and size are checked here, and the reader's triangle count against the file's;
- whatever a VTK reader reports while reading (errors and warnings) fails the read;
- every surface read is checked last: finite coordinates, point indices in range, at least one polygon.

Every check raises SurfaceFileError with the path, what is wrong, and what was expected.
"""
import math
import os
import re
import struct

import numpy

from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow, vtkPoints, vtkStringOutputWindow
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData


class SurfaceFileError(RuntimeError):
    """A surface file that is missing, unreadable, malformed or of an unknown kind."""


# VTK's "ERROR: In FILE, line N\nCLASS (ADDRESS): " prefix of an error or warning: where, not what.
VTK_MESSAGE_PREFIX = re.compile(r"(?:ERROR|Warning|Generic Warning): In \S+, line \d+\s+(?:\S+ \(0x[0-9a-fA-F]+\):\s*)?")


class ReaderMessages:
    """Collects what VTK prints while it is active (errors and warnings of readers and of their helpers, which
    observers on the reader do not see), instead of letting it reach the terminal."""

    def __enter__(self):
        self._previous = vtkOutputWindow.GetInstance()
        self._window = vtkStringOutputWindow()
        vtkOutputWindow.SetInstance(self._window)
        self._verbosity = vtkLogger.GetCurrentVerbosityCutoff()
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
        return self

    def __exit__(self, *exception):
        vtkOutputWindow.SetInstance(self._previous)
        vtkLogger.SetStderrVerbosity(self._verbosity)
        return False

    def text(self):
        """What was printed, one message after the other, without VTK's source file and line prefixes."""
        output = self._window.GetOutput()
        if isinstance(output, bytes):  # what a reader echoes of a corrupted file need not be UTF-8
            output = output.decode("utf-8", errors="replace")
        messages = (" ".join(m.split()) for m in VTK_MESSAGE_PREFIX.split(output))
        # an executive's "Algorithm X(ADDRESS) returned failure for request: <the request, dumped>" adds nothing
        return "; ".join(m for m in messages if m and not m.startswith("Algorithm "))


# --- PLY ---------------------------------------------------------------------------------------------------------

_PLY_TYPE_SIZES = {"char": 1, "uchar": 1, "int8": 1, "uint8": 1, "short": 2, "ushort": 2, "int16": 2, "uint16": 2,
                   "int": 4, "uint": 4, "int32": 4, "uint32": 4, "float": 4, "float32": 4, "double": 8,
                   "float64": 8}


def _ply_header(path, head):
    """Parses a PLY header: (format, [(element, count, [(property, size, list count size or 0)])], body offset)."""
    if not head.startswith(b"ply"):
        raise SurfaceFileError(f"{path}: not a PLY file (it does not start with 'ply')")
    end = head.find(b"end_header")
    if end < 0:
        raise SurfaceFileError(f"{path}: truncated or malformed PLY header (no 'end_header' line)")
    body = head.find(b"\n", end) + 1
    try:
        lines = head[:end].decode("ascii").splitlines()
    except UnicodeDecodeError:
        raise SurfaceFileError(f"{path}: malformed PLY header (bytes that are not ASCII text)") from None
    kind, elements = None, []
    for number, line in enumerate(lines[1:], 2):
        words = line.split()
        if not words or words[0] in ("comment", "obj_info"):
            continue
        if words[0] == "format" and len(words) == 3 and words[1] in ("ascii", "binary_little_endian",
                                                                     "binary_big_endian"):
            kind = words[1]
        elif words[0] == "element" and len(words) == 3 and words[2].isdigit():
            elements.append((words[1], int(words[2]), []))
        elif (words[0] == "property" and elements and len(words) == 3 and words[1] in _PLY_TYPE_SIZES):
            elements[-1][2].append((words[2], _PLY_TYPE_SIZES[words[1]], 0))
        elif (words[0] == "property" and elements and len(words) == 5 and words[1] == "list"
              and words[2] in _PLY_TYPE_SIZES and words[3] in _PLY_TYPE_SIZES):
            elements[-1][2].append((words[4], _PLY_TYPE_SIZES[words[3]], _PLY_TYPE_SIZES[words[2]]))
        else:
            raise SurfaceFileError(f"{path}: malformed PLY header, line {number}: '{line.strip()}'")
    if kind is None:
        raise SurfaceFileError(f"{path}: malformed PLY header (no 'format ascii|binary_little_endian|"
                               f"binary_big_endian 1.0' line)")
    return kind, elements, body


def _ply_minimum_body(kind, elements):
    """The fewest bytes a PLY body can hold with these element counts (lists of 3 items at least; for ASCII, one
    character and a separator per value)."""
    total = 0
    for name, count, properties in elements:
        if kind == "ascii":
            values = sum(1 + (3 if listed else 0) for _, _, listed in properties)
            total += count * 2 * values
        else:
            total += count * sum(size * (3 if listed else 1) + listed for _, size, listed in properties)
    return total


def check_ply(path):
    """Checks a PLY file's header, its vertex and face elements, and that the file is long enough for its counts."""
    size = os.path.getsize(path)
    with open(path, "rb") as f:
        head = f.read(1 << 16)
    kind, elements, body = _ply_header(path, head)
    names = {name: (count, [p[0] for p in properties]) for name, count, properties in elements}
    if "vertex" not in names or not {"x", "y", "z"} <= set(names["vertex"][1]):
        raise SurfaceFileError(f"{path}: PLY file without a 'vertex' element with x, y and z")
    if "face" not in names:
        raise SurfaceFileError(f"{path}: PLY file without a 'face' element (a point cloud, not a surface)")
    needed = _ply_minimum_body(kind, elements)
    if size - body < needed:
        counts = ", ".join(f"{count} {name}" for name, count, _ in elements)
        raise SurfaceFileError(f"{path}: truncated PLY file: its header declares {counts}, which need at least "
                               f"{needed} bytes, and {size - body} follow the header")


def read_ply(path):
    """Reads a PLY surface with meshio, after check_ply."""
    check_ply(path)
    import meshio  # only here: the VTK-only uses of the package do not need it
    try:
        mesh = meshio.read(path, file_format="ply")
    except Exception as error:  # meshio raises what numpy raises on malformed data
        raise SurfaceFileError(f"{path}: malformed PLY file (meshio: {type(error).__name__}: "
                               f"{' '.join(str(error).split())[:200]})") from None
    return polydata_from_arrays(mesh.points, [block.data for block in mesh.cells
                                              if block.type in ("triangle", "quad", "polygon")])


def vtk_points_of(points):
    """A vtkPoints of a (n, 3) array (copied)."""
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(numpy.ascontiguousarray(points), deep=True))
    return vtk_points


def cell_array(blocks):
    """A vtkCellArray of cell blocks, one (m, k) index array per cell size k, in order."""
    offsets, connectivity, start = [numpy.zeros(1, numpy.int64)], [], 0
    for block in blocks:
        block = numpy.asarray(block, dtype=numpy.int64)
        connectivity.append(block.ravel())
        offsets.append(start + block.shape[1] * numpy.arange(1, len(block) + 1))
        start += block.size
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(numpy.concatenate(offsets).astype(numpy.int64), deep=True),
                  numpy_to_vtkIdTypeArray(numpy.concatenate(connectivity or [numpy.zeros(0, numpy.int64)]),
                                          deep=True))
    return cells


def polydata_from_arrays(points, polygons):
    """A vtkPolyData from a (n, 3) point array and arrays of polygons (one (m, k) array per polygon size k), as read:
    read_surface checks it (check_surface) like every other reader's output."""
    surface = vtkPolyData()
    surface.SetPoints(vtk_points_of(points))
    surface.SetPolys(cell_array(polygons))
    return surface


# --- OBJ ---------------------------------------------------------------------------------------------------------

def check_obj(path):
    """Scans an OBJ file: every vertex ('v') has three finite coordinates and every face ('f') index names a
    vertex, absolute (1-based) or relative (negative); there is at least one face."""
    vertices, faces, largest, largest_line = 0, 0, 0, 0
    with open(path, "rb") as f:
        for number, line in enumerate(f, 1):
            words = line.split()
            if not words:
                continue
            if words[0] == b"v":
                try:
                    coordinates = [float(w) for w in words[1:4]]
                except ValueError:
                    raise SurfaceFileError(f"{path}, line {number}: a vertex coordinate that is not a number") from None
                if len(coordinates) < 3:
                    raise SurfaceFileError(f"{path}, line {number}: a vertex with fewer than 3 coordinates")
                if not all(math.isfinite(c) for c in coordinates):
                    raise SurfaceFileError(f"{path}, line {number}: a non-finite vertex coordinate (nan or inf); "
                                           f"VTK's OBJ reader would turn it into 0")
                vertices += 1
            elif words[0] == b"f":
                try:
                    indices = [int(w.split(b"/")[0]) for w in words[1:]]
                except ValueError:
                    raise SurfaceFileError(f"{path}, line {number}: a face index that is not an integer") from None
                if len(indices) < 3:
                    raise SurfaceFileError(f"{path}, line {number}: a face with fewer than 3 vertices")
                for index in indices:
                    if index == 0 or index < -vertices:
                        raise SurfaceFileError(f"{path}, line {number}: face index {index} names no vertex "
                                               f"({vertices} defined before it)")
                    if index > largest:
                        largest, largest_line = index, number
                faces += 1
    if largest > vertices:
        raise SurfaceFileError(f"{path}, line {largest_line}: face index {largest} past the last vertex "
                               f"(the file has {vertices})")
    if faces == 0:
        raise SurfaceFileError(f"{path}: OBJ file without faces ('f' lines): {vertices} vertices only")
    return vertices, faces


# --- STL ---------------------------------------------------------------------------------------------------------

def _stl_corners(path, data, kind):
    """The (n, 3, 3) float32 corners of an STL file's triangles."""
    if kind == "binary":
        records = numpy.frombuffer(data, dtype=numpy.dtype([("normal", "<f4", 3), ("corners", "<f4", (3, 3)),
                                                             ("attribute", "<u2")]), offset=84)
        return records["corners"]
    numbers = re.findall(rb"vertex\s+(\S+)\s+(\S+)\s+(\S+)", data)
    if len(numbers) != 3 * data.count(b"endfacet"):
        raise SurfaceFileError(f"{path}: malformed ASCII STL file: {len(numbers)} vertices for "
                               f"{data.count(b'endfacet')} facets")
    try:
        return numpy.array(numbers, dtype=float).astype(numpy.float32).reshape(-1, 3, 3)
    except ValueError as error:
        raise SurfaceFileError(f"{path}: malformed ASCII STL file ({error})") from None


def check_stl(path):
    """The kind of an STL file and the triangles VTK's reader should give: ("binary", n) when the file is exactly
    the 84 + 50 m bytes its header declares, ("ascii", n) when it is text starting with 'solid', with n the
    triangles whose three corners differ (the reader drops the others); otherwise an error."""
    with open(path, "rb") as f:
        data = f.read()
    declared = struct.unpack("<I", data[80:84])[0] if len(data) >= 84 else None
    if declared is not None and len(data) == 84 + 50 * declared:
        kind = "binary"
    elif data.lstrip().startswith(b"solid"):
        kind = "ascii"
    elif declared is not None:
        raise SurfaceFileError(f"{path}: truncated or corrupted binary STL file: its header declares {declared} "
                               f"triangles ({84 + 50 * declared} bytes), the file holds {len(data)} bytes")
    else:
        raise SurfaceFileError(f"{path}: not an STL file ({len(data)} bytes: neither text starting with 'solid' "
                               f"nor a binary header)")
    c = _stl_corners(path, data, kind)
    differ = ((c[:, 0] != c[:, 1]).any(axis=1) & (c[:, 1] != c[:, 2]).any(axis=1) &
              (c[:, 2] != c[:, 0]).any(axis=1))
    return kind, int(differ.sum())


# --- OFF ---------------------------------------------------------------------------------------------------------

def read_off(path):
    """Object File Format (OFF): the header 'OFF', the vertex, face and edge counts, one vertex per line, then one
    polygon per line as 'n i0 ... in-1' (a colour after it is ignored)."""
    with open(path, "rb") as f:
        try:
            text = f.read().decode("utf-8")
        except UnicodeDecodeError:
            raise SurfaceFileError(f"{path}: not an OFF file (bytes that are not text)") from None
    lines = [words for words in (line.split("#", 1)[0].split() for line in text.splitlines()) if words]
    if not lines or lines[0][0] != "OFF":
        raise SurfaceFileError(f"{path}: not an OFF file (the first word is not 'OFF'; COFF, NOFF and binary OFF "
                               f"are not read)")
    if len(lines[0]) == 1:
        lines = lines[1:]
    else:
        lines[0] = lines[0][1:]
    try:
        vertex_count, face_count = int(lines[0][0]), int(lines[0][1])
        if vertex_count < 0 or face_count < 0 or len(lines) < 1 + vertex_count + face_count:
            raise SurfaceFileError(f"{path}: truncated OFF file: its header declares {vertex_count} vertices and "
                                   f"{face_count} faces, the file holds {len(lines) - 1} lines after it")
        points = numpy.array([words[:3] for words in lines[1:1 + vertex_count]], dtype=float)
        if points.shape != (vertex_count, 3):
            raise ValueError("a vertex with fewer than 3 coordinates")
        by_size = {}
        for words in lines[1 + vertex_count:1 + vertex_count + face_count]:
            n = int(words[0])
            if n < 3 or len(words) < 1 + n:
                raise ValueError(f"a face '{' '.join(words)}' with fewer than 3 vertices or fewer than it declares")
            by_size.setdefault(n, []).append([int(w) for w in words[1:1 + n]])
    except (IndexError, ValueError) as error:
        raise SurfaceFileError(f"{path}: truncated or malformed OFF file ({error})") from None
    return polydata_from_arrays(points, [numpy.array(faces) for faces in by_size.values()])


# --- every surface -----------------------------------------------------------------------------------------------

def check_arrays(path, points, polygons):
    """Finite coordinates, and every polygon index in [0, number of points)."""
    if len(points) and not numpy.isfinite(points).all():
        bad = int((~numpy.isfinite(points)).any(axis=1).sum())
        raise SurfaceFileError(f"{path}: {bad} point{'s have' if bad > 1 else ' has'} a non-finite coordinate "
                               f"(nan or inf)")
    for block in polygons:
        block = numpy.asarray(block)
        if block.size and (block.min() < 0 or block.max() >= len(points)):
            raise SurfaceFileError(f"{path}: polygon point indices out of range: {int(block.min())} to "
                                   f"{int(block.max())}, with {len(points)} points")


def check_surface(path, surface):
    """A surface as read: points, at least one polygon, finite coordinates, indices in range."""
    if surface.GetNumberOfPoints() == 0:
        raise SurfaceFileError(f"{path}: holds no points")
    polygons = surface.GetPolys().GetNumberOfCells() + surface.GetStrips().GetNumberOfCells()
    if polygons == 0:
        raise SurfaceFileError(f"{path}: holds no polygons ({surface.GetNumberOfPoints()} points, "
                               f"{surface.GetNumberOfCells()} other cells): not a surface")
    points = vtk_to_numpy(surface.GetPoints().GetData())
    connectivity = [vtk_to_numpy(cells.GetConnectivityArray()) for cells in
                    (surface.GetVerts(), surface.GetLines(), surface.GetPolys(), surface.GetStrips())]
    check_arrays(path, points, connectivity)
