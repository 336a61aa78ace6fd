"""vtkGHBECVTPolycube from Python: reader -> vtkCurveSkeleton -> vtkGHBECVTPolycube (skeleton connected
explicitly), and numpy checks: every chart of the polycube is planar and axis-aligned, at the label's side."""
import os
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import polycubehex

DATA = os.environ.get("POLYCUBEHEX_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
SHARED = os.environ.get("POLYCUBEHEX_SHARED_DATA_DIR",
                        os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data"))
ENGINE_MOUNT = os.path.join(SHARED, "mount1_hexgen.obj")


class GHBECVTPolycubeFromPython(unittest.TestCase):
    def polycube(self, name):
        self.reader = vtkXMLPolyDataReader()  # kept alive: an output port does not own its algorithm
        self.reader.SetFileName(os.path.join(DATA, name + ".vtp"))
        self.skeleton = polycubehex.vtkCurveSkeleton()
        self.skeleton.SetInputConnection(self.reader.GetOutputPort())
        polycube = polycubehex.vtkGHBECVTPolycube()
        polycube.SetInputConnection(0, self.skeleton.GetOutputPort(1))
        polycube.SetSkeletonConnection(self.skeleton.GetOutputPort(0))
        polycube.Update()
        return polycube

    def test_l_block_charts_are_axis_aligned_planes(self):
        polycube = self.polycube("l_block")
        labeled = polycube.GetOutput(0)
        field = labeled.GetFieldData()
        self.assertEqual(field.GetArray("PolycubeValid").GetValue(0), 1)
        self.assertEqual(field.GetArray("NumberOfCharts").GetValue(0), 8)
        self.assertEqual(field.GetArray("NumberOfCorners").GetValue(0), 12)
        self.assertEqual(field.GetAbstractArray("InvalidReasons").GetNumberOfValues(), 0)
        coordinates = vtk_to_numpy(labeled.GetPointData().GetArray("PolycubeCoordinates"))
        triangles = vtk_to_numpy(labeled.GetPolys().GetData()).reshape(-1, 4)[:, 1:]
        labels = vtk_to_numpy(labeled.GetCellData().GetArray("PolycubeLabel"))
        charts = vtk_to_numpy(labeled.GetCellData().GetArray("ChartId"))
        extent = np.ptp(coordinates, axis=0).max()
        for chart in np.unique(charts):
            label = labels[charts == chart][0]
            self.assertTrue(np.all(labels[charts == chart] == label))
            axis = label // 2
            values = coordinates[triangles[charts == chart].ravel(), axis]
            self.assertLess(np.ptp(values), 1e-9 * extent)  # planar, perpendicular to its axis
        # Port 1 is the same triangles at those coordinates.
        np.testing.assert_array_equal(vtk_to_numpy(polycube.GetOutput(1).GetPoints().GetData()), coordinates)
        corners = vtk_to_numpy(labeled.GetPointData().GetArray("IsCorner"))
        self.assertEqual(int(corners.sum()), 12)
        # Valid in the skeleton's frames: the polycube's axes are the input's (PolycubeFrame, row-major).
        frame = vtk_to_numpy(field.GetArray("PolycubeFrame"))
        np.testing.assert_array_equal(frame, np.eye(3).ravel())
        self.assertEqual(field.GetArray("SearchReach").GetValue(0), 1)  # at the stages' first reach
        self.assertEqual(field.GetArray("SmoothingIterations").GetValue(0), 0)  # on the input itself
        self.assertEqual(field.GetArray("RefinementRounds").GetValue(0), 0)  # its own triangles: its rings are local

    @unittest.skipUnless(os.path.exists(ENGINE_MOUNT), f"no {ENGINE_MOUNT} (the shared real surfaces)")
    def test_engine_mount_where_every_label_strays(self):
        # In one of the engine mount's fallback poses the reruns without stray labels (StrayLabels) would
        # exclude every label, which left the CVT without generators and crashed the filter; the last rerun's
        # labels are kept instead.
        from polycubehex import io
        polycube = polycubehex.vtkGHBECVTPolycube()
        polycube.SetInputData(io.read_surface(ENGINE_MOUNT))
        polycube.Update()
        field = polycube.GetOutput(0).GetFieldData()
        self.assertEqual(field.GetArray("PolycubeValid").GetValue(0), 1)
        self.assertEqual(field.GetArray("FlippedTriangles").GetValue(0), 0)

    def test_defaults(self):
        f = polycubehex.vtkGHBECVTPolycube()
        self.assertTrue(f.GetUseCurveSkeleton())
        self.assertFalse(f.GetUsePreSegmentation())
        self.assertEqual(f.GetRingSize(), 2)
        self.assertEqual(f.GetTolerance(), 1e-4)
        self.assertEqual(f.GetSearchReach(), 1)
        f.SetSearchReach(0)  # clamped: the reach is at least the stages' own rings
        self.assertEqual(f.GetSearchReach(), 1)
        self.assertEqual(f.GetSmoothingIterations(), 0)
        f.SetSmoothingIterations(-5)  # clamped: no smoothing is the least
        self.assertEqual(f.GetSmoothingIterations(), 0)
        f.SetSmoothingIterations(5000)
        self.assertEqual(f.GetSmoothingIterations(), 1000)
        self.assertEqual(f.GetMaximumRingArea(), 0.1)
        f.SetMaximumRingArea(2.0)  # clamped: a fraction of the area, 1 never refines
        self.assertEqual(f.GetMaximumRingArea(), 1.0)
        f.SetMaximumRingArea(0.0)
        self.assertEqual(f.GetMaximumRingArea(), 0.001)
        self.assertEqual(f.GetNumberOfInputPorts(), 2)
        self.assertEqual(f.GetNumberOfOutputPorts(), 2)


if __name__ == "__main__":
    unittest.main(verbosity=2)
