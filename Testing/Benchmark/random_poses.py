"""Surfaces in random poses: the polycube alone, or the whole pipeline, per model and seed, as a table.

Each pose is the rotation drawn by numpy.random.default_rng(seed): a normal axis, then an angle uniform in
[0°, 180°), as the README's surveys use. Run from the source tree after building build/vtk:

    PYTHONPATH=build/vtk/lib/python3/dist-packages /usr/bin/python3 Testing/Benchmark/random_poses.py \
        [--polycube] --seeds FIRST END MODEL...

--polycube: vtkCurveSkeleton then vtkGHBECVTPolycube with their defaults (validity, charts, corners, which frames
were kept, the stages' reach, the smoothing of the surface copy that made it, the polycube filter's seconds);
otherwise polycubehex.mesh_surface with its defaults (the polycube's validity, corners, reach and smoothing, the hex
mesh's figures and the whole pipeline's seconds). Seeds FIRST to
END − 1. A model that is not there is skipped with a message (the shared data live beside the project, in
../shared/data).
"""

import argparse
import os
import sys
import time

import numpy as np
import polycubehex
from polycubehex import io
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter


POLYCUBE_COLUMNS = ["valid", "charts", "corners", "frames", "reach", "smoothing", "polycube s"]
PIPELINE_COLUMNS = ["valid", "corners", "reach", "smoothing", "hexes", "min SJ", "mean SJ", "Hausdorff / diagonal",
                    "inverted", "grids", "total s", "error"]


def print_header(header, text_columns):
    """A markdown table's header; the columns not in text_columns are right-aligned."""
    print("| " + " | ".join(header) + " |")
    print("|" + "".join("---|" if name in text_columns else "---:|" for name in header))


def print_row(cells):
    print("| " + " | ".join(str(c) for c in cells) + " |", flush=True)


def read_models(paths):
    """(path, surface) for each path that is there; the others are skipped with a message."""
    for path in paths:
        if not os.path.exists(path):
            print(f"skipped {path}: no such file (the shared data live in ../shared/data)", file=sys.stderr)
            continue
        yield path, io.read_surface(path)


def turned(surface, degrees, axis):
    """The surface turned by `degrees` about `axis` (vtkTransform.RotateWXYZ's rotation)."""
    transform = vtkTransform()
    transform.RotateWXYZ(degrees, *axis)
    rotate = vtkTransformPolyDataFilter()
    rotate.SetTransform(transform)
    rotate.SetInputData(surface)
    rotate.Update()
    return rotate.GetOutput()


def random_pose(surface, seed):
    """The surface turned by seed's rotation; returns (surface, axis, angle in degrees)."""
    rng = np.random.default_rng(seed)
    axis = rng.normal(size=3)
    angle = rng.uniform(0.0, 180.0)
    return turned(surface, angle, axis), axis / np.linalg.norm(axis), angle


def kept_frames(field):
    if field.GetArray("UsedCurveSkeleton").GetTuple1(0):
        return "skeleton"
    frame = [field.GetArray("PolycubeFrame").GetValue(i) for i in range(9)]
    return "world" if np.allclose(frame, np.eye(3).ravel()) else "pose"


def polycube_row(surface):
    skeleton = polycubehex.vtkCurveSkeleton()
    skeleton.SetInputData(surface)
    skeleton.Update()
    polycube = polycubehex.vtkGHBECVTPolycube()
    polycube.SetInputConnection(0, skeleton.GetOutputPort(1))
    polycube.SetSkeletonConnection(skeleton.GetOutputPort(0))
    started = time.perf_counter()
    polycube.Update()
    seconds = time.perf_counter() - started
    field = polycube.GetOutput(0).GetFieldData()
    value = lambda name: int(field.GetArray(name).GetTuple1(0))
    optional = lambda name: int(field.GetArray(name).GetTuple1(0)) if field.GetArray(name) else "–"  # older libraries
    return ["yes" if value("PolycubeValid") else "no", value("NumberOfCharts"), value("NumberOfCorners"),
            kept_frames(field), optional("SearchReach"), optional("SmoothingIterations"), f"{seconds:.2f}"]


def pipeline_row(surface):
    _, report = polycubehex.mesh_surface(surface)
    polycube, hexes = report["stages"]["polycube"], report.get("hex") or {}
    row = ["yes" if polycube.get("valid") else "no", polycube.get("corners"), polycube.get("search_reach", "–"),
           polycube.get("smoothing_iterations", "–")]
    if not hexes:
        return row + ["–"] * 6 + [f"{report['total_seconds']:.1f}", report.get("error") or ""]
    return row + [hexes["cells"], f"{hexes['min_scaled_jacobian']:.3f}", f"{hexes['mean_scaled_jacobian']:.3f}",
                  f"{hexes['hausdorff_relative']:.3f}", hexes["inverted"], hexes["grid_attempts"],
                  f"{report['total_seconds']:.1f}", ""]


def survey_variants(description, column, option, parse, default, help_text, make):
    """The command line and table of a survey of variants of each model (resolutions.py, noise.py): `option` lists
    the values, `make(surface, value)` makes the variant, its row is polycube_row's or pipeline_row's."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--polycube", action="store_true", help="the polycube alone, not the whole pipeline")
    parser.add_argument(option, dest="values", type=lambda text: [parse(value) for value in text.split(",")],
                        default=default, metavar="V,V,...", help=help_text)
    parser.add_argument("models", nargs="+", help="closed triangle surfaces (.obj, .vtp, ...)")
    arguments = parser.parse_args()
    columns = POLYCUBE_COLUMNS if arguments.polycube else PIPELINE_COLUMNS
    print_header(["model", column, "triangles"] + columns, {"model", "valid", "frames", "error"})
    for path, surface in read_models(arguments.models):
        for value in arguments.values:
            variant = make(surface, value)
            row = polycube_row(variant) if arguments.polycube else pipeline_row(variant)
            print_row([os.path.basename(path), value, variant.GetNumberOfCells()] + row)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--polycube", action="store_true", help="the polycube alone, not the whole pipeline")
    parser.add_argument("--seeds", nargs=2, type=int, default=[0, 10], metavar=("FIRST", "END"))
    parser.add_argument("models", nargs="+", help="closed triangle surfaces (.obj, .vtp, ...)")
    arguments = parser.parse_args()
    text = {"model", "axis", "valid", "frames", "error"}
    if arguments.polycube:
        columns = POLYCUBE_COLUMNS
    else:
        columns = PIPELINE_COLUMNS
    print_header(["model", "seed", "axis", "angle"] + columns, text)
    for path, surface in read_models(arguments.models):
        for seed in range(*arguments.seeds):
            posed, axis, angle = random_pose(surface, seed)
            row = polycube_row(posed) if arguments.polycube else pipeline_row(posed)
            cells = [os.path.basename(path), seed, "(" + ", ".join(f"{c:.2f}" for c in axis) + ")", f"{angle:.1f}°"]
            print_row(cells + row)


if __name__ == "__main__":
    main()
