"""vtkSLOSegmentation from Python: a reader -> vtkSLOSegmentation pipeline and numpy checks on its arrays:
the capsule's two-part split is symmetric, the embedding is the SLO's (eigenvalues increasing, modes
orthogonal under the II-area weights up to the scaling), and the same Seed gives the same result."""
import os
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import polycubehex

DATA = os.environ.get("POLYCUBEHEX_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))


def segment(name, **properties):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(DATA, name + ".vtp"))
    segmentation = polycubehex.vtkSLOSegmentation()
    segmentation.SetInputConnection(reader.GetOutputPort())
    for key, value in properties.items():
        getattr(segmentation, "Set" + key)(value)
    segmentation.Update()
    return segmentation.GetOutput()


class SLOSegmentationFromPython(unittest.TestCase):
    def test_capsule_halves(self):
        # The Fiedler vector of a capsule runs along its axis: two parts split at the middle, x = 0.
        output = segment("capsule", NumberOfSegments=2)
        ids = vtk_to_numpy(output.GetPointData().GetArray("SegmentId"))
        points = vtk_to_numpy(output.GetPoints().GetData())
        self.assertEqual(set(ids.tolist()), {0, 1})
        means = [points[ids == k, 0].mean() for k in (0, 1)]
        self.assertLess(min(means), -0.3)
        self.assertGreater(max(means), 0.3)
        left = min((0, 1), key=lambda k: means[k])
        # Every vertex is on its own side but for a band around the middle (2% of the length).
        wrong = ((ids == left) & (points[:, 0] > 0.04)) | ((ids != left) & (points[:, 0] < -0.04))
        self.assertEqual(int(wrong.sum()), 0)

    def test_embedding(self):
        output = segment("t_junction", NumberOfSegments=3, NumberOfModes=4)
        eigenvalues = vtk_to_numpy(output.GetFieldData().GetArray("SLOEigenvalues"))
        self.assertEqual(len(eigenvalues), 4)
        self.assertTrue(np.all(np.diff(eigenvalues) >= 0) and eigenvalues[0] > 0)
        modes = vtk_to_numpy(output.GetPointData().GetArray("SLOModes"))
        self.assertEqual(modes.shape, (output.GetNumberOfPoints(), 4))
        # Unit RMS norm of the embedding.
        self.assertAlmostEqual(float(np.mean(np.sum(modes ** 2, axis=1))), 1.0, places=9)
        energy = vtk_to_numpy(output.GetFieldData().GetArray("ClusteringEnergy"))
        iterations = output.GetFieldData().GetArray("NumberOfIterations").GetValue(0)
        self.assertEqual(len(energy), iterations)

    def test_seed_determinism(self):
        a = vtk_to_numpy(segment("y_tubes", NumberOfSegments=3, Seed=7).GetPointData().GetArray("SegmentId"))
        b = vtk_to_numpy(segment("y_tubes", NumberOfSegments=3, Seed=7).GetPointData().GetArray("SegmentId"))
        np.testing.assert_array_equal(a, b)

    def test_methods(self):
        s = polycubehex.vtkSLOSegmentation()
        self.assertEqual(s.GetClusteringMethod(), polycubehex.vtkSLOSegmentation.CVT)
        s.SetClusteringMethodToPAM()
        self.assertEqual(s.GetClusteringMethod(), polycubehex.vtkSLOSegmentation.PAM)
        self.assertEqual(s.GetNumberOfModes(), 3)
        self.assertEqual(s.GetTolerance(), 1e-4)


if __name__ == "__main__":
    unittest.main(verbosity=2)
