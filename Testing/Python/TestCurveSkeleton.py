"""vtkCurveSkeleton from Python: a pipeline source -> vtkCurveSkeleton -> checks on the arrays, and the
polycubehex command on a Data model and on bad input. Run with /usr/bin/python3 and PYTHONPATH set to the
build tree's dist-packages (ctest does both)."""
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import polycubehex

DATA = os.environ.get("POLYCUBEHEX_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
COMMAND = os.environ.get("POLYCUBEHEX_COMMAND", "polycubehex")


def ellipsoid_pipeline():
    """A sphere stretched to semi-axes (1, 0.25, 0.25): its skeleton is a path along x."""
    sphere = vtkSphereSource()
    sphere.SetRadius(1.0)  # vtkSphereSource defaults to 0.5
    sphere.SetThetaResolution(48)
    sphere.SetPhiResolution(24)
    transform = vtkTransform()
    transform.Scale(1.0, 0.25, 0.25)
    stretch = vtkTransformPolyDataFilter()
    stretch.SetInputConnection(sphere.GetOutputPort())
    stretch.SetTransform(transform)
    return stretch


class CurveSkeletonFromPython(unittest.TestCase):
    def test_filter_class_is_in_the_package(self):
        self.assertTrue(hasattr(polycubehex, "vtkCurveSkeleton"))
        self.assertIn("vtkPolyDataAlgorithm", [c.__name__ for c in type(polycubehex.vtkCurveSkeleton()).__mro__])

    def test_pipeline_arrays(self):
        source = ellipsoid_pipeline()  # kept alive: an output port does not own its algorithm
        skeleton = polycubehex.vtkCurveSkeleton()
        skeleton.SetInputConnection(source.GetOutputPort())
        self.assertEqual(skeleton.GetNumberOfOutputPorts(), 2)
        skeleton.Update()
        graph = skeleton.GetOutput(0)
        surface = skeleton.GetOutput(1)
        n = graph.GetNumberOfPoints()
        self.assertGreater(n, 2)
        points = vtk_to_numpy(graph.GetPoints().GetData())
        # On the x axis, within 2% of the bounding-box diagonal (sqrt(2^2 + 0.5^2 + 0.5^2)).
        diagonal = np.sqrt(4.0 + 0.25 + 0.25)
        self.assertLess(np.hypot(points[:, 1], points[:, 2]).max(), 0.02 * diagonal)
        degree = vtk_to_numpy(graph.GetPointData().GetArray("Degree"))
        self.assertEqual(int((degree == 1).sum()), 2)
        self.assertEqual(int((degree > 2).sum()), 0)
        t = vtk_to_numpy(graph.GetPointData().GetArray("Tangent"))
        u = vtk_to_numpy(graph.GetPointData().GetArray("FrameU"))
        v = vtk_to_numpy(graph.GetPointData().GetArray("FrameV"))
        frames = np.stack([t, u, v], axis=1)  # rows: the rotation from global to local axes
        np.testing.assert_allclose(frames @ frames.transpose(0, 2, 1), np.broadcast_to(np.eye(3), (n, 3, 3)),
                                   atol=1e-9)
        np.testing.assert_allclose(np.linalg.det(frames), 1.0, atol=1e-9)
        # A straight path: the tangent is +-x everywhere but at the tips.
        self.assertGreater(np.abs(t[:, 0]).mean(), 0.95)
        radius = vtk_to_numpy(graph.GetPointData().GetArray("Radius"))
        self.assertTrue((radius > 0).all())
        # The middle of the ellipsoid has radius 0.25 (the nearest skeleton point to the origin).
        middle = np.argmin(np.abs(points[:, 0]))
        self.assertAlmostEqual(radius[middle], 0.25, delta=0.025)
        ids = vtk_to_numpy(surface.GetPointData().GetArray("SkeletonPointId"))
        self.assertEqual(len(ids), surface.GetNumberOfPoints())
        self.assertTrue(((ids >= 0) & (ids < n)).all())
        cell_ids = vtk_to_numpy(surface.GetCellData().GetArray("SkeletonPointId"))
        self.assertEqual(len(cell_ids), surface.GetNumberOfCells())
        cycles = graph.GetFieldData().GetArray("NumberOfCycles").GetValue(0)
        self.assertEqual(cycles, 0)

    def test_properties_have_cgal_defaults(self):
        s = polycubehex.vtkCurveSkeleton()
        self.assertEqual(s.GetQualitySpeedTradeoff(), 0.1)
        self.assertEqual(s.GetMediallyCenteredSpeedTradeoff(), 0.2)
        self.assertTrue(s.GetMediallyCentered())
        self.assertEqual(s.GetAreaVariationFactor(), 1e-4)
        self.assertEqual(s.GetMaxIterations(), 500)
        self.assertEqual(s.GetMaxTriangleAngle(), 110.0)
        self.assertEqual(s.GetMinEdgeLength(), 0.002)


class PolycubehexCommand(unittest.TestCase):
    def run_command(self, *args):
        return subprocess.run([COMMAND, *args], capture_output=True, text=True, timeout=300)

    def test_torus(self):
        with tempfile.TemporaryDirectory() as tmp:
            prefix = os.path.join(tmp, "torus")
            result = self.run_command("skeleton", os.path.join(DATA, "torus.vtp"), "-o", prefix)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("1 cycles", result.stdout)
            self.assertTrue(os.path.isfile(prefix + "_skeleton.vtp"))
            self.assertTrue(os.path.isfile(prefix + "_surface.vtp"))
            reader = vtkXMLPolyDataReader()
            reader.SetFileName(prefix + "_skeleton.vtp")
            reader.Update()
            graph = reader.GetOutput()
            self.assertEqual(graph.GetNumberOfLines() - graph.GetNumberOfPoints() + 1, 1)

    def test_bad_input(self):
        with tempfile.TemporaryDirectory() as tmp:
            missing = self.run_command("skeleton", os.path.join(tmp, "missing.vtp"))
            self.assertNotEqual(missing.returncode, 0)
            self.assertIn("no such file", missing.stderr)
            unknown = self.run_command("skeleton", os.path.join(tmp, "model.xyz"))
            self.assertNotEqual(unknown.returncode, 0)
            self.assertIn("unknown surface extension", unknown.stderr)
            # An open surface: an OFF file with one triangle.
            open_surface = os.path.join(tmp, "open.off")
            with open(open_surface, "w") as f:
                f.write("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
            result = self.run_command("skeleton", open_surface)
            self.assertNotEqual(result.returncode, 0)
            self.assertIn("skeleton:", result.stderr)
            self.assertIn("3 boundary edges", result.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
