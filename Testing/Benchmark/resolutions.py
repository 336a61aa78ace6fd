"""Surfaces at finer resolutions: the polycube alone, or the whole pipeline, per model and Loop subdivision level.

Each level is vtkLoopSubdivisionFilter applied that many times (four times the triangles each, the same shape),
level 0 the surface as it is. Run from the source tree after building build/vtk:

    PYTHONPATH=build/vtk/lib/python3/dist-packages /usr/bin/python3 Testing/Benchmark/resolutions.py \\
        [--polycube] [--levels 0,1] MODEL...

The columns are random_poses.py's (--polycube: vtkCurveSkeleton then vtkGHBECVTPolycube with their defaults;
otherwise polycubehex.mesh_surface's), after the level and the triangle count. A model that is not there is skipped
with a message (the shared data live beside the project, in ../shared/data).
"""

from vtkmodules.vtkFiltersModeling import vtkLoopSubdivisionFilter

from random_poses import survey_variants


def subdivided(surface, level):
    if level == 0:
        return surface
    subdivision = vtkLoopSubdivisionFilter()
    subdivision.SetNumberOfSubdivisions(level)
    subdivision.SetInputData(surface)
    subdivision.Update()
    return subdivision.GetOutput()


def main():
    survey_variants(__doc__.splitlines()[0], "level", "--levels", int, [0, 1], "Loop subdivision levels (default 0,1)",
                    subdivided)


if __name__ == "__main__":
    main()
