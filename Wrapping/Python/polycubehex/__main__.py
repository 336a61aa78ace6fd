"""The polycubehex command: `polycubehex skeleton INPUT -o PREFIX`.

Runs vtkCurveSkeleton on a closed surface and writes PREFIX_skeleton.vtp (the graph with Radius, Degree and
the local frames) and PREFIX_surface.vtp (the surface with SkeletonPointId). Progress goes to stderr, a
summary to stdout. Exit code 0 only on success; otherwise one line naming the stage and the reason.
"""
import argparse
import os
import sys
import time

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand

from . import vtkCurveSkeleton  # noqa: F401  (the wrapped filter)
from .io import SurfaceFileError, read_surface, write_polydata


class _Messages:
    """Collects a filter's errors and warnings instead of letting VTK print them."""

    def __init__(self, algorithm):
        self.errors, self.warnings = [], []
        algorithm.AddObserver(vtkCommand.ErrorEvent, self._error)
        algorithm.AddObserver(vtkCommand.WarningEvent, self._warning)

    @calldata_type(VTK_STRING)
    def _error(self, caller, event, message=None):
        self.errors.append(str(message or ""))

    @calldata_type(VTK_STRING)
    def _warning(self, caller, event, message=None):
        self.warnings.append(str(message or ""))


def _progress_bar(stage):
    shown = []

    def show(caller, event):
        fraction = round(caller.GetProgress(), 3)
        if shown and fraction <= shown[-1]:
            return  # VTK reports the end of an execution once more; equal steps are not redrawn
        shown.append(fraction)
        filled = int(30 * fraction)
        sys.stderr.write(f"\r{stage:10s} [{'#' * filled}{'.' * (30 - filled)}] {100 * fraction:5.1f}%")
        if fraction >= 1.0:
            sys.stderr.write("\n")
        sys.stderr.flush()
    return show


def skeleton_command(args):
    try:
        surface = read_surface(args.input)
    except SurfaceFileError as error:
        print(f"polycubehex: input: {error}", file=sys.stderr)
        return 2
    skeleton = vtkCurveSkeleton()
    messages = _Messages(skeleton)
    skeleton.AddObserver(vtkCommand.ProgressEvent, _progress_bar("skeleton"))
    skeleton.SetInputData(surface)
    start = time.perf_counter()
    ok = skeleton.GetExecutive().Update() == 1
    seconds = time.perf_counter() - start
    for warning in messages.warnings:
        print(f"polycubehex: warning: {warning.strip()}", file=sys.stderr)
    if not ok or skeleton.GetOutput(0).GetNumberOfPoints() == 0:
        reason = " ".join(" ".join(messages.errors).split()) or "no skeleton was produced"
        print(f"polycubehex: skeleton: {reason}", file=sys.stderr)
        return 1
    graph = skeleton.GetOutput(0)
    prefix = args.output or os.path.splitext(os.path.basename(args.input))[0]
    directory = os.path.dirname(prefix)
    if directory:
        os.makedirs(directory, exist_ok=True)
    try:
        write_polydata(graph, prefix + "_skeleton.vtp")
        write_polydata(skeleton.GetOutput(1), prefix + "_surface.vtp")
    except SurfaceFileError as error:
        print(f"polycubehex: output: {error}", file=sys.stderr)
        return 1
    degree = graph.GetPointData().GetArray("Degree")
    degrees = [int(degree.GetValue(i)) for i in range(graph.GetNumberOfPoints())]
    field = graph.GetFieldData()
    print(f"input        {args.input}: {surface.GetNumberOfPoints()} points, {surface.GetNumberOfCells()} cells")
    print(f"skeleton     {graph.GetNumberOfPoints()} points, {graph.GetNumberOfLines()} edges, "
          f"{int(field.GetArray('NumberOfCycles').GetValue(0))} cycles, {degrees.count(1)} end points, "
          f"{sum(d > 2 for d in degrees)} junctions")
    print(f"contraction  {int(field.GetArray('NumberOfIterations').GetValue(0))} iterations, "
          f"{'converged' if field.GetArray('Converged').GetValue(0) else 'stopped at MaxIterations'}, "
          f"{seconds:.2f} s")
    print(f"wrote        {prefix}_skeleton.vtp, {prefix}_surface.vtp")
    return 0


def main(argv=None):
    parser = argparse.ArgumentParser(prog="polycubehex", description=__doc__.split("\n\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    skeleton = commands.add_parser("skeleton", help="curve skeleton with local frames of a closed surface")
    skeleton.add_argument("input", help="closed triangle surface (.obj .off .stl .ply .vtp .vtk)")
    skeleton.add_argument("-o", "--output", help="output prefix (default: the input's name)")
    args = parser.parse_args(argv)
    return skeleton_command(args)


if __name__ == "__main__":
    sys.exit(main())
