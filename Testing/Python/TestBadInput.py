"""Bad input to the polycubehex command, one case per kind: every surface format empty, truncated, corrupted or
with a wrong header; non-finite coordinates; indices out of range; surfaces that are not closed manifolds;
arguments out of range; grids too large for memory; outputs that cannot be written.

Each case runs the command as a user would (a subprocess, so that a crash is seen as one) and asserts: an exit
code above 0 (not killed by a signal), no traceback, exactly one error line `polycubehex: STAGE: REASON` naming
the problem, and the report written with "status": "failed" (except when the report itself cannot be written).
Run with /usr/bin/python3 and PYTHONPATH set to the build tree's dist-packages (ctest does both)."""
import concurrent.futures
import json
import os
import re
import shutil
import struct
import subprocess
import tempfile
import unittest

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOGeometry import vtkOBJWriter, vtkSTLWriter
from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

DATA = os.environ.get("POLYCUBEHEX_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
COMMAND = os.environ.get("POLYCUBEHEX_COMMAND", "polycubehex")


def sphere(center_x=0.0):
    source = vtkSphereSource()
    source.SetThetaResolution(12)
    source.SetPhiResolution(8)
    source.SetCenter(center_x, 0.0, 0.0)
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(source.GetOutputPort())
    triangles.Update()
    return triangles.GetOutput()


def write(writer, surface, path, **settings):
    writer.SetFileName(path)
    writer.SetInputData(surface)
    for name, value in settings.items():
        getattr(writer, "Set" + name)(value)
    writer.Write()
    return path


def edited(surface, edit):
    """A copy of `surface` whose triangles (a list of id triples) went through edit(points, triangles)."""
    points = [surface.GetPoint(i) for i in range(surface.GetNumberOfPoints())]
    triangles = [[surface.GetCell(c).GetPointId(k) for k in range(3)] for c in range(surface.GetNumberOfCells())]
    edit(points, triangles)
    result, vtk_points, cells = vtkPolyData(), vtkPoints(), vtkCellArray()
    for p in points:
        vtk_points.InsertNextPoint(p)
    for t in triangles:
        cells.InsertNextCell(len(t), t)
    result.SetPoints(vtk_points)
    result.SetPolys(cells)
    return result


def slit_tetrahedron():
    """A tetrahedron whose edge (0, 1) is split at point 4 on one side only, closed by a zero-area triangle."""
    surface = vtkPolyData()
    edit = lambda p, t: (p.extend([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (0.5, 0, 0)]),
                         t.extend([[1, 4, 2], [4, 0, 2], [1, 0, 4], [0, 1, 3], [1, 2, 3], [2, 0, 3]]))
    surface.SetPoints(vtkPoints())
    surface.SetPolys(vtkCellArray())
    return edited(surface, edit)


class Fixtures:
    """Good files of every format, and helpers that derive bad ones, in a temporary folder."""

    def __init__(self, folder):
        self.folder = folder
        s = sphere()
        self.obj = write(vtkOBJWriter(), s, self.path("good.obj"))
        self.stl_ascii = write(vtkSTLWriter(), s, self.path("ascii.stl"), FileType=1)
        self.stl_binary = write(vtkSTLWriter(), s, self.path("binary.stl"), FileType=2)
        self.ply_ascii = write(vtkPLYWriter(), s, self.path("ascii.ply"), FileType=1)
        self.ply_binary = write(vtkPLYWriter(), s, self.path("binary.ply"), FileType=2)
        self.vtp = write(vtkXMLPolyDataWriter(), s, self.path("good.vtp"), DataMode=0)
        self.vtk = write(vtkPolyDataWriter(), s, self.path("good.vtk"))
        with open(self.path("good.off"), "w") as f:
            f.write(f"OFF\n{s.GetNumberOfPoints()} {s.GetNumberOfCells()} 0\n")
            f.writelines("%.9g %.9g %.9g\n" % s.GetPoint(i) for i in range(s.GetNumberOfPoints()))
            f.writelines("3 %d %d %d\n" % tuple(s.GetCell(c).GetPointId(k) for k in range(3))
                         for c in range(s.GetNumberOfCells()))
        self.off = self.path("good.off")
        self.box = os.path.join(DATA, "box.vtp")

    def path(self, name):
        return os.path.join(self.folder, name)

    def data(self, path):
        with open(path, "rb") as f:
            return f.read()

    def bytes_file(self, name, content):
        with open(self.path(name), "wb") as f:
            f.write(content)
        return self.path(name)

    def text_file(self, name, content):
        return self.bytes_file(name, content.encode())

    def truncated(self, name, source, fraction):
        content = self.data(source)
        return self.bytes_file(name, content[:int(len(content) * fraction)])

    def replaced(self, name, source, old, new, count=1):
        content = self.data(source)
        assert old in content, (source, old)
        return self.bytes_file(name, content.replace(old, new, count))

    def surface(self, name, surface):
        return write(vtkXMLPolyDataWriter(), surface, self.path(name))


def cases(f):
    """(name, command arguments after the input, input, stage, text the error line must contain)."""
    ply_a, ply_b, obj, off = f.ply_ascii, f.ply_binary, f.obj, f.off
    header_end = f.data(ply_b).index(b"end_header") + len(b"end_header\n")
    vertex_lines = [line for line in f.data(obj).decode().splitlines() if line.startswith("v ")]
    two = vtkAppendPolyData()
    two.AddInputData(sphere())
    two.AddInputData(sphere(3.0))
    two.Update()
    os.makedirs(f.path("folder.obj"), exist_ok=True)
    os.makedirs(f.path("folder.vtu"), exist_ok=True)
    f.text_file("a_file", "not a folder")
    return [
        # files that are not there or not surfaces
        ("missing file", [], f.path("missing.obj"), "input", "no such file"),
        ("a folder", [], f.path("folder.obj"), "input", "is a folder"),
        ("unknown extension", [], f.text_file("surface.xyz", "1 2 3\n"), "input", "unknown surface extension"),
        *[(f"empty {ext}", [], f.bytes_file(f"empty.{ext}", b""), "input", "the file is empty")
          for ext in ("obj", "off", "stl", "ply", "vtp", "vtk")],
        # OBJ: what VTK's reader would alter silently
        ("obj nan", [], f.replaced("nan.obj", obj, vertex_lines[3].encode(), b"v nan 0 0"), "input",
         "non-finite vertex coordinate"),
        ("obj inf", [], f.replaced("inf.obj", obj, vertex_lines[5].encode(), b"v 0 inf 0"), "input",
         "non-finite vertex coordinate"),
        ("obj index past the end", [], f.text_file("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), "input",
         "face index 9 past the last vertex"),
        ("obj index 0", [], f.text_file("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "input",
         "face index 0 names no vertex"),
        ("obj relative index before the first", [], f.text_file("relative.obj", "v 0 0 0\nv 1 0 0\nf -1 -2 -3\n"),
         "input", "face index -3 names no vertex"),
        ("obj coordinate not a number", [], f.replaced("word.obj", obj, vertex_lines[2].encode(), b"v 0 zero 0"),
         "input", "not a number"),
        ("obj without faces", [], f.text_file("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "input",
         "without faces"),
        ("obj face of two vertices", [], f.text_file("edge.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n"), "input",
         "fewer than 3 vertices"),
        ("obj vertex of two coordinates", [], f.text_file("short.obj", "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "input",
         "fewer than 3 coordinates"),
        # OFF
        ("off wrong header", [], f.replaced("header.off", off, b"OFF", b"0FF"), "input", "not an OFF file"),
        ("off truncated", [], f.truncated("truncated.off", off, 0.6), "input", "truncated OFF file"),
        ("off index out of range", [], f.text_file("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
         "input", "indices out of range"),
        ("off nan", [], f.text_file("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"), "input",
         "non-finite coordinate"),
        ("off counts not numbers", [], f.text_file("counts.off", "OFF\nmany few 0\n"), "input", "malformed OFF"),
        # PLY: VTK's reader crashes on all of these; meshio reads after the header checks
        ("ply header cut", [], f.truncated("header.ply", ply_a, 0.001), "input", "no 'end_header'"),
        ("ply ascii body cut", [], f.truncated("ascii_cut.ply", ply_a, 0.5), "input", "PLY file"),
        ("ply binary body cut", [], f.truncated("binary_cut.ply", ply_b, 0.5), "input", "truncated PLY file"),
        ("ply wrong format", [], f.replaced("format.ply", ply_a, b"format ascii 1.0", b"format text 1.0"), "input",
         "malformed PLY header"),
        ("ply not ply", [], f.replaced("magic.ply", ply_a, b"ply", b"plx"), "input", "not a PLY file"),
        ("ply without faces", [], f.text_file("cloud.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"
                                              "property float x\nproperty float y\nproperty float z\nend_header\n"
                                              "0 0 0\n"), "input", "without a 'face' element"),
        ("ply huge counts", [], f.replaced("huge.ply", ply_b, b"element vertex ", b"element vertex 9999999999"),
         "input", "truncated PLY file"),
        ("ply indices out of range", [],
         f.bytes_file("range.ply", f.data(ply_b)[:header_end] + f.data(ply_b)[header_end:-4] +
                      struct.pack("<i", 100000)), "input", "indices out of range"),
        ("ply corrupted body", [], f.replaced("corrupt.ply", ply_a, b"\n3 ", b"\n3 x ", 5), "input",
         "malformed PLY file"),
        ("ply nan", [], f.text_file("nan.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                    "property float y\nproperty float z\nelement face 1\n"
                                    "property list uchar int vertex_indices\nend_header\n0 0 0\nnan 0 0\n0 1 0\n"
                                    "3 0 1 2\n"), "input", "non-finite coordinate"),
        # STL
        ("stl binary cut", [], f.truncated("binary_cut.stl", f.stl_binary, 0.7), "input", "truncated or corrupted binary STL"),
        ("stl ascii cut", [], f.truncated("ascii_cut.stl", f.stl_ascii, 0.5), "input", "STL"),
        ("stl ascii corrupted", [], f.replaced("corrupt.stl", f.stl_ascii, b"vertex", b"vertx", 3), "input",
         "malformed ASCII STL"),
        ("stl neither", [], f.text_file("words.stl", "this is not an STL file"), "input", "not an STL file"),
        # VTK XML and legacy
        ("vtp cut", [], f.truncated("cut.vtp", f.vtp, 0.5), "input", "the VTK reader reported"),
        ("vtp not xml", [], f.replaced("header.vtp", f.vtp, b"<VTKFile", b"<VTKFil"), "input",
         "the VTK reader reported"),
        ("vtk cut", [], f.truncated("cut.vtk", f.vtk, 0.5), "input", "the VTK reader reported"),
        ("vtk wrong header", [], f.replaced("header.vtk", f.vtk, b"# vtk DataFile", b"# xyz DataFile"), "input",
         "the VTK reader reported"),
        ("vtk points only", [], f.text_file("points.vtk", "# vtk DataFile Version 3.0\npoints\nASCII\n"
                                            "DATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"), "input",
         "holds no polygons"),
        ("vtp nan", [], f.surface("nan.vtp", edited(sphere(), lambda p, t: p.__setitem__(4, (float("nan"), 0, 0)))),
         "input", "non-finite coordinate"),
        ("vtp index out of range", [], f.surface("range.vtp", edited(sphere(), lambda p, t: t[0].__setitem__(0, 999))),
         "input", "indices out of range"),
        # surfaces the method cannot mesh
        ("open surface", [], f.surface("open.vtp", edited(sphere(), lambda p, t: t.pop(10))), "skeleton",
         "the surface is open: 3 boundary edges"),
        ("two components", [], f.surface("two.vtp", two.GetOutput()), "skeleton", "2 connected components"),
        ("non-manifold edge", [], f.surface("fin.vtp", edited(sphere(), lambda p, t: (
            p.append((2.0, 2.0, 2.0)), t.append([t[0][0], t[0][1], len(p) - 1]),
            t.append([t[0][1], t[0][0], len(p) - 1])))), "skeleton", "non-manifold edge"),
        ("degenerate triangle", [], f.surface("slit.vtp", slit_tetrahedron()), "skeleton",
         "1 degenerate (zero-area) triangle"),
        # arguments
        *[(f"--cell-size {value}", ["--cell-size", value], f.box, "arguments", "must be in (0, 1]")
          for value in ("0", "-1", "nan", "2")],
        ("--cell-size not a number", ["--cell-size", "abc"], f.box, "arguments", "invalid float value"),
        ("--cells negative", ["--cells", "-5"], f.box, "arguments", "--cells -5: must be in"),
        ("--cells past an int", ["--cells", "1000000000000"], f.box, "arguments", "must be in [0, --max-cells"),
        ("--max-cells 0", ["--max-cells", "0"], f.box, "arguments", "--max-cells 0: must be in"),
        ("--msh-version 3", ["--msh-version", "3"], f.box, "arguments", "invalid choice"),
        ("--plot unknown extension", ["--plot", f.path("q.gif")], f.box, "output", "unknown plot extension"),
        ("--plot in a file's folder", ["--plot", f.path("a_file/q.png")], f.box, "output", "is a file, not a folder"),
        ("--segmentation unknown", ["--segmentation", "sometimes"], f.box, "arguments", "invalid choice"),
        # memory: the grid is estimated before it is allocated
        ("--cell-size 0.0001", ["--cell-size", "0.0001"], f.box, "hex",
         "more than MaximumNumberOfCells (20000000); a CellSize of"),
        ("--cells past --max-cells", ["--cells", "5000", "--max-cells", "1000"], f.box, "arguments",
         "--cells 5000: must be in [0, --max-cells = 1000]"),
        ("--max-cells below the grid", ["--max-cells", "100"], f.box, "hex", "more than MaximumNumberOfCells (100)"),
        # outputs
        ("output folder is a file", ["-o", f.path("a_file/mesh.vtu")], f.box, "output", "is a file, not a folder"),
        ("output is a folder", ["-o", f.path("folder.vtu")], f.box, "output", "is a folder"),
        ("output extension unknown", ["-o", f.path("mesh.xyz")], f.box, "output", "unknown mesh extension"),
        ("surface distance folder is a file", ["--surface-distance", f.path("a_file/distance.vtp")], f.box, "output",
         "is a file, not a folder"),
        ("report folder is a file", ["--report", f.path("a_file/report.json")], f.box, "report",
         "is a file, not a folder"),
    ]


USAGE_ERRORS = ("invalid float value", "invalid choice")
ERROR_LINE = re.compile(r"^polycubehex: (?!warning:)(\w+): (.*)$")


def run(case, folder, index):
    name, arguments, input_path, stage, text = case
    report = os.path.join(folder, f"report{index}.json")
    command = [COMMAND, input_path, "-o", os.path.join(folder, f"mesh{index}.vtu"), "--report", report] + arguments
    result = subprocess.run(command, capture_output=True, text=True, timeout=600)
    # Progress bars redraw with carriage returns; what is left are the command's lines.
    lines = [line for line in re.split(r"[\r\n]", result.stderr) if line.startswith("polycubehex:")]
    return case, result, [ERROR_LINE.match(line) for line in lines if ERROR_LINE.match(line)], report


class BadInput(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.mkdtemp(prefix="polycubehex_bad_")
        cls.cases = cases(Fixtures(cls.folder))
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            cls.results = list(pool.map(lambda item: run(item[1], cls.folder, item[0]), enumerate(cls.cases)))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.folder, ignore_errors=True)

    def test_at_least_forty_cases(self):
        self.assertGreaterEqual(len(self.cases), 40)

    def test_each_case_fails_with_one_named_error_and_no_crash(self):
        for (name, arguments, _, stage, text), result, errors, report in self.results:
            with self.subTest(case=name):
                self.assertGreater(result.returncode, 0, f"killed by signal {-result.returncode}: {result.stderr}")
                self.assertNotIn("Traceback", result.stderr)
                self.assertEqual(len(errors), 1, result.stderr)
                self.assertEqual(errors[0].group(1), stage, errors[0].group(0))
                self.assertIn(text, errors[0].group(2))
                # A command line argparse cannot parse, or a report path that cannot be written, leaves no report.
                if stage == "report" or text in USAGE_ERRORS:
                    self.assertFalse(os.path.exists(report))
                    continue
                with open(report, encoding="utf-8") as f:
                    written = json.load(f)
                self.assertEqual(written["status"], "failed")
                self.assertTrue(written["error"].startswith(stage + ":"), written["error"])


if __name__ == "__main__":
    unittest.main()
