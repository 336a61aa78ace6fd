"""Surfaces at finer resolutions: the polycube alone, or the whole pipeline, per model and Loop subdivision level.

Each level is vtkLoopSubdivisionFilter applied that many times (four times the triangles each, the same shape),
level 0 the surface as it is. Run from the source tree after building build/vtk:

    PYTHONPATH=build/vtk/lib/python3/dist-packages /usr/bin/python3 Testing/Benchmark/resolutions.py \\
        [--polycube] [--levels 0,1] MODEL...

The columns are random_poses.py's (--polycube: vtkCurveSkeleton then vtkGHBECVTPolycube with their defaults;
otherwise polycubehex.mesh_surface's), after the level and the triangle count. A model that is not there is skipped
with a message (the shared data live beside the project, in ../shared/data).
"""

import argparse
import os

from vtkmodules.vtkFiltersModeling import vtkLoopSubdivisionFilter

from random_poses import PIPELINE_COLUMNS, POLYCUBE_COLUMNS, pipeline_row, polycube_row, print_header, print_row, \
    read_models


def subdivided(surface, level):
    if level == 0:
        return surface
    subdivision = vtkLoopSubdivisionFilter()
    subdivision.SetNumberOfSubdivisions(level)
    subdivision.SetInputData(surface)
    subdivision.Update()
    return subdivision.GetOutput()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--polycube", action="store_true", help="the polycube alone, not the whole pipeline")
    parser.add_argument("--levels", type=lambda text: [int(level) for level in text.split(",")], default=[0, 1],
                        metavar="L,L,...", help="Loop subdivision levels (default 0,1)")
    parser.add_argument("models", nargs="+", help="closed triangle surfaces (.obj, .vtp, ...)")
    arguments = parser.parse_args()
    columns = POLYCUBE_COLUMNS if arguments.polycube else PIPELINE_COLUMNS
    print_header(["model", "level", "triangles"] + columns, {"model", "valid", "frames", "error"})
    for path, surface in read_models(arguments.models):
        for level in arguments.levels:
            fine = subdivided(surface, level)
            row = polycube_row(fine) if arguments.polycube else pipeline_row(fine)
            print_row([os.path.basename(path), level, fine.GetNumberOfCells()] + row)


if __name__ == "__main__":
    main()
