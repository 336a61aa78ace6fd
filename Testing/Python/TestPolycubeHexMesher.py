"""vtkPolycubeHexMesher and the whole pipeline from Python: polycubehex.mesh_surface on a Data model (a hex grid
and a report that matches the grid's own field data), and the polycubehex command: every output format
written and readable, the JSON report, and bad input (open surface, missing file, unknown extensions) failing
with a clear one-line message and a non-zero exit code. Run with /usr/bin/python3 and PYTHONPATH set to the
build tree's dist-packages (ctest does both)."""
import json
import os
import subprocess
import tempfile
import unittest

import meshio

from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkIOExodus import vtkExodusIIReader
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader

import polycubehex
from polycubehex.io import read_surface, write_polydata
from polycubehex.plot import plot_quality

DATA = os.environ.get("POLYCUBEHEX_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
COMMAND = os.environ.get("POLYCUBEHEX_COMMAND", "polycubehex")


def open_square():
    """Two triangles: an open surface."""
    source = vtkPlaneSource()
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(source.GetOutputPort())
    triangles.Update()
    return triangles.GetOutput()


def field(data, name):
    return data.GetFieldData().GetArray(name).GetValue(0)


class MeshSurface(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.stages = []
        cls.grid, cls.report = polycubehex.mesh_surface(
            read_surface(os.path.join(DATA, "parabola.vtp")), cell_size=0.02,
            progress=lambda stage, fraction: cls.stages.append(stage))

    def test_an_all_hex_mesh_without_inverted_cells(self):
        self.assertEqual(self.report["status"], "ok", self.report["error"])
        self.assertGreater(self.grid.GetNumberOfCells(), 0)
        self.assertTrue(all(self.grid.GetCellType(c) == VTK_HEXAHEDRON for c in range(self.grid.GetNumberOfCells())))
        self.assertEqual(self.report["hex"]["inverted"], 0)
        self.assertGreaterEqual(self.report["hex"]["min_scaled_jacobian"], 0.5)
        self.assertLessEqual(self.report["hex"]["hausdorff_relative"], 0.01)

    def test_the_report_is_the_mesh_field_data(self):
        hexes = self.report["hex"]
        self.assertEqual(hexes["cells"], self.grid.GetNumberOfCells())
        self.assertEqual(hexes["min_scaled_jacobian"], field(self.grid, "MinScaledJacobian"))
        self.assertEqual(hexes["mean_scaled_jacobian"], field(self.grid, "MeanScaledJacobian"))
        self.assertEqual(hexes["inverted"], field(self.grid, "NumberOfInvertedCells"))
        self.assertEqual(hexes["hausdorff_relative"], field(self.grid, "RelativeHausdorffDistance"))
        stages = self.report["stages"]
        self.assertEqual((stages["polycube"]["charts"], stages["polycube"]["corners"]), (6, 8))  # one bent box
        self.assertTrue(stages["polycube"]["valid"])
        self.assertEqual(stages["polycube"]["search_reach"], 1)  # the stages' first reach takes the parabola's folds
        self.assertEqual(stages["polycube"]["smoothing_iterations"], 0)  # the parabola itself, not a smoothed copy
        self.assertEqual(stages["polycube"]["refinement_rounds"], 0)  # on its own triangles
        self.assertEqual(stages["polycube"]["triangles"], self.report["input"]["triangles"])
        self.assertGreater(stages["skeleton"]["nodes"], 0)
        self.assertEqual(stages["segmentation"]["segments"], 0)  # valid without it: not run ("auto")
        self.assertLessEqual(sum(s["seconds"] for s in stages.values()), self.report["total_seconds"])
        # The hex stage's steps, and the smoothing's steps within its smoothing, in the mesh's field data's order.
        steps, smoothing = hexes["step_seconds"], hexes["smoothing_seconds"]
        self.assertEqual(list(steps), ["grid", "mapping", "pillowing", "smoothing", "quality"])
        self.assertEqual(list(smoothing), ["laplacian", "optimization", "mean_relaxation", "minimum_relaxation",
                                           "mean_climb", "boundary_fitting"])
        self.assertTrue(all(value >= 0.0 for value in list(steps.values()) + list(smoothing.values())))
        self.assertLessEqual(sum(steps.values()), stages["hex"]["seconds"])
        self.assertLessEqual(sum(smoothing.values()), steps["smoothing"] * (1 + 1e-9))

    def test_progress_per_stage(self):
        self.assertEqual([s for i, s in enumerate(self.stages) if i == 0 or self.stages[i - 1] != s],
                         ["skeleton", "polycube", "hex"])

    def test_boundary_fitting_option(self):
        # The command with and without the boundary fitting on the CAD block: its chamfer is a crease inside a
        # polycube face, which only the fitting's crease samples put hex edges on (Filters.TestPolycubeHexMesher).
        reports = {}
        with tempfile.TemporaryDirectory() as folder:
            for option in ([], ["--no-boundary-fitting"]):
                report = os.path.join(folder, "report.json")
                run = subprocess.run([COMMAND, os.path.join(DATA, "cad_block.vtp"), "-o", os.path.join(folder, "m.vtu"),
                                      "--report", report] + option, capture_output=True, text=True)
                self.assertEqual(run.returncode, 0, run.stderr)
                with open(report) as file:
                    reports[bool(option)] = json.load(file)["hex"]
        fitted, unfitted = reports[False], reports[True]
        self.assertLess(fitted["crease_deviation_relative"], unfitted["crease_deviation_relative"] / 3)
        self.assertLess(fitted["hausdorff_relative"], unfitted["hausdorff_relative"])
        self.assertGreaterEqual(fitted["min_scaled_jacobian"], unfitted["min_scaled_jacobian"])

    def test_segmentation_always(self):
        grid, report = polycubehex.mesh_surface(read_surface(os.path.join(DATA, "box.vtp")), segmentation="always",
                                                number_of_segments=2)
        self.assertEqual(report["stages"]["segmentation"]["segments"], 2)
        self.assertTrue(report["stages"]["segmentation"]["used"])
        self.assertEqual(report["status"], "ok", report["error"])

    def test_an_open_surface_fails_at_the_skeleton(self):
        grid, report = polycubehex.mesh_surface(open_square())
        self.assertIsNone(grid)
        self.assertEqual(report["status"], "failed")
        self.assertTrue(report["error"].startswith("skeleton: "), report["error"])
        self.assertIn("the surface is open", report["error"])


class Command(unittest.TestCase):
    def run_command(self, *arguments):
        return subprocess.run([COMMAND, *arguments], capture_output=True, text=True, timeout=600)

    def test_every_output_format(self):
        with tempfile.TemporaryDirectory() as directory:
            for extension in (".vtu", ".vtk", ".inp", ".msh", ".bdf", ".mesh", ".e", ".exo"):
                output = os.path.join(directory, "l_block" + extension)
                report_path = os.path.join(directory, "l_block" + extension + ".json")
                result = self.run_command(os.path.join(DATA, "l_block.vtp"), "-o", output, "--report", report_path)
                self.assertEqual(result.returncode, 0, result.stderr)
                self.assertIn("hex mesh", result.stdout)
                with open(report_path, encoding="utf-8") as f:
                    report = json.load(f)
                self.assertEqual(report["status"], "ok")
                for key in ("input", "stages", "hex", "total_seconds", "status", "error"):
                    self.assertIn(key, report)
                for key in ("file", "vertices", "triangles", "bbox_diagonal"):
                    self.assertIn(key, report["input"])
                for stage, keys in (("segmentation", ("seconds", "segments")), ("skeleton", ("seconds", "nodes")),
                                    ("polycube", ("seconds", "charts", "corners", "valid", "search_reach",
                                                  "smoothing_iterations", "refinement_rounds", "triangles")),
                                    ("hex", ("seconds",))):
                    for key in keys:
                        self.assertIn(key, report["stages"][stage])
                cells, points = self.read_back(output)
                self.assertEqual(cells, report["hex"]["cells"])
                self.assertGreater(points, cells)  # a hex mesh has about as many points as cells, more with the boundary
                if extension == ".vtu":
                    # No string arrays in what the command writes: meshio (FE tools' reader) refuses them.
                    mesh = meshio.read(output)
                    self.assertEqual(sum(len(block.data) for block in mesh.cells if block.type == "hexahedron"),
                                     cells)
                    self.assertEqual(len(mesh.points), points)

    def test_quality_plot(self):
        # --plot draws the scaled Jacobian's and the surface distance's histograms: a 1200 x 400 PNG; the
        # histograms count every hex and every input point.
        with tempfile.TemporaryDirectory() as directory:
            plot, report_path = os.path.join(directory, "quality.png"), os.path.join(directory, "r.json")
            result = self.run_command(os.path.join(DATA, "parabola.vtp"), "-o", os.path.join(directory, "p.vtu"),
                                      "--plot", plot, "--report", report_path)
            self.assertEqual(result.returncode, 0, result.stderr)
            with open(report_path, encoding="utf-8") as f:
                self.assertEqual(json.load(f)["plot"], plot)
            reader = vtkPNGReader()
            reader.SetFileName(plot)
            reader.Update()
            self.assertEqual(reader.GetOutput().GetDimensions()[:2], (1200, 400))
        surface = read_surface(os.path.join(DATA, "parabola.vtp"))
        distances = vtkPolyData()
        grid, report = polycubehex.mesh_surface(surface, surface_distance=distances)
        with tempfile.TemporaryDirectory() as directory:
            histograms = plot_quality(os.path.join(directory, "q.svg"), grid, distances)
            self.assertTrue(os.path.getsize(os.path.join(directory, "q.svg")) > 0)
        self.assertEqual(histograms["scaled_jacobian"][0].sum(), grid.GetNumberOfCells())
        self.assertEqual(histograms["surface_distance"][0].sum(), surface.GetNumberOfPoints())

    def test_msh_version(self):
        # .msh is Gmsh 4.1 unless --msh-version 2.2 says otherwise (Python.TestFEFormats checks both in full).
        with tempfile.TemporaryDirectory() as directory:
            for option, version in (([], "4.1"), (["--msh-version", "2.2"], "2.2")):
                output = os.path.join(directory, f"box{version}.msh")
                result = self.run_command(os.path.join(DATA, "box.vtp"), "-o", output, "--cell-size", "0.2", *option)
                self.assertEqual(result.returncode, 0, result.stderr)
                with open(output, encoding="ascii") as f:
                    self.assertEqual(f.read().split("\n")[1], f"{version} 0 8")

    def test_surface_distance(self):
        # --surface-distance writes the input with each point's distance to the hex boundary; its largest value is
        # the input's side of the Hausdorff distance, and the report's mean distance lies below that.
        with tempfile.TemporaryDirectory() as directory:
            distances = os.path.join(directory, "parabola_distance.vtp")
            report_path = os.path.join(directory, "parabola.json")
            result = self.run_command(os.path.join(DATA, "parabola.vtp"), "-o", os.path.join(directory, "p.vtu"),
                                      "--surface-distance", distances, "--report", report_path)
            self.assertEqual(result.returncode, 0, result.stderr)
            with open(report_path, encoding="utf-8") as f:
                hexes = json.load(f)["hex"]
            reader = vtkXMLPolyDataReader()
            reader.SetFileName(distances)
            reader.Update()
            values = reader.GetOutput().GetPointData().GetArray("SurfaceDistance")
            self.assertIsNotNone(values)
            self.assertEqual(values.GetNumberOfTuples(), reader.GetOutput().GetNumberOfPoints())
            self.assertLessEqual(values.GetRange()[1], hexes["hausdorff"] * (1 + 1e-12))
            self.assertGreater(hexes["mean_distance"], 0.0)
            self.assertLess(hexes["mean_distance"], hexes["hausdorff"])
            self.assertAlmostEqual(hexes["mean_distance_relative"] * reader.GetOutput().GetLength(),
                                   hexes["mean_distance"], delta=1e-3 * hexes["mean_distance"])

    def read_back(self, path):
        """The hexes and points of a written mesh, read by the format's client (Python.TestFEFormats compares each
        format in full)."""
        if path.endswith((".e", ".exo")):
            reader = vtkExodusIIReader()
            reader.SetFileName(path)
            reader.SetSqueezePoints(False)
            reader.Update()
            volume = reader.GetOutput().GetBlock(0).GetBlock(0)
            return volume.GetNumberOfCells(), volume.GetNumberOfPoints()
        if not path.endswith((".vtu", ".vtk")):
            mesh = meshio.read(path)
            return sum(len(block.data) for block in mesh.cells if block.type == "hexahedron"), len(mesh.points)
        reader = vtkXMLUnstructuredGridReader() if path.endswith(".vtu") else vtkUnstructuredGridReader()
        reader.SetFileName(path)
        reader.Update()
        grid = reader.GetOutput()
        self.assertIsNotNone(grid.GetCellData().GetArray("ScaledJacobian"))
        self.assertEqual(grid.GetFieldData().GetArray("NumberOfInvertedCells").GetValue(0), 0)
        return grid.GetNumberOfCells(), grid.GetNumberOfPoints()

    def test_bad_input(self):
        with tempfile.TemporaryDirectory() as directory:
            open_surface = os.path.join(directory, "open.vtp")
            write_polydata(open_square(), open_surface)
            report_path = os.path.join(directory, "open.json")
            output = os.path.join(directory, "out.vtu")
            cases = (((open_surface, "-o", output, "--report", report_path), "skeleton: ", "the surface is open"),
                     ((os.path.join(directory, "missing.obj"), "-o", output), "input: ", "no such file"),
                     ((os.path.join(DATA, "box.vtp"), "-o", os.path.join(directory, "out.xyz")), "output: ",
                      "unknown mesh extension"),
                     ((os.path.join(directory, "box.xyz"), "-o", output), "input: ", "unknown surface extension"))
            for arguments, stage, reason in cases:
                result = self.run_command(*arguments)
                self.assertNotEqual(result.returncode, 0, arguments)
                lines = [line for line in result.stderr.splitlines() if line.startswith("polycubehex:")]
                self.assertEqual(len(lines), 1, result.stderr)
                self.assertTrue(lines[0].startswith("polycubehex: " + stage), lines[0])
                self.assertIn(reason, lines[0])
                self.assertNotIn("Traceback", result.stderr)
                self.assertFalse(os.path.exists(output))
            with open(report_path, encoding="utf-8") as f:
                report = json.load(f)
            self.assertEqual(report["status"], "failed")
            self.assertTrue(report["error"].startswith("skeleton: "))


if __name__ == "__main__":
    unittest.main()
