"""Noisy surfaces: the polycube alone, or the whole pipeline, per model and noise amplitude, as a table.

Every vertex moves along its normal (vtkPolyDataNormals, no splitting) by normal noise of RMS AMPLITUDE mean edge
lengths, drawn by numpy.random.default_rng(1); amplitude 0 is the surface as it is. Run from the source tree after
building build/vtk:

    PYTHONPATH=build/vtk/lib/python3/dist-packages /usr/bin/python3 Testing/Benchmark/noise.py \\
        [--polycube] [--amplitudes 0.5,1] MODEL...

The columns are random_poses.py's after the amplitude and the triangle count. "smoothing" is the λ|μ smoothing of
the surface copy that made the polycube: above 0 means that no pass, pose or reach made the noisy surface itself
valid (vtkGHBECVTPolycube's fallback). A model that is not there is skipped with a message (the shared data live
beside the project, in ../shared/data).
"""

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals

from random_poses import survey_variants


def noisy(surface, amplitude):
    if amplitude == 0:
        return surface
    points = vtk_to_numpy(surface.GetPoints().GetData()).astype(float)
    triangles = vtk_to_numpy(surface.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    edge = np.linalg.norm(points[triangles[:, 1]] - points[triangles[:, 0]], axis=1).mean()
    normals = vtkPolyDataNormals()
    normals.SetInputData(surface)
    normals.ComputePointNormalsOn()
    normals.SplittingOff()
    normals.Update()
    directions = vtk_to_numpy(normals.GetOutput().GetPointData().GetNormals())
    offsets = amplitude * edge * np.random.default_rng(1).standard_normal(len(points))
    moved = vtkPolyData()
    moved.DeepCopy(surface)
    moved.GetPoints().SetData(numpy_to_vtk(points + offsets[:, None] * directions, deep=True))
    return moved


def main():
    survey_variants(__doc__.splitlines()[0], "noise", "--amplitudes", float, [0.5, 1.0],
                    "noise RMS in mean edge lengths (default 0.5,1)", noisy)


if __name__ == "__main__":
    main()
