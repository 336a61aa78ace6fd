"""The polycubehex command: a closed triangle surface to an all-hex mesh.

  polycubehex INPUT -o OUTPUT [--report REPORT.json] [--cell-size H | --cells N] [--max-cells N] [--no-pillowing]
              [--no-boundary-fitting] [--segmentation auto|always|never] [--msh-version 4.1|2.2]
              [--surface-distance SURFACE] [--plot QUALITY.png]
  polycubehex skeleton INPUT [-o PREFIX]

The first form runs skeleton, polycube (with SLO pre-segmentation when the polycube without it is not
valid) and hex mesher in one VTK pipeline and writes OUTPUT by extension: .vtu, .vtk (legacy), or a
finite-element format with the boundary set: .inp (Abaqus/CalculiX), .msh (Gmsh), .bdf (Nastran), .mesh
(Medit), .e/.exo (Exodus II). The second writes PREFIX_skeleton.vtp and PREFIX_surface.vtp. Progress bars per stage go to stderr,
a summary to stdout. Exit code 0 only on success; otherwise one line naming the stage and the reason (and
the report, when asked for, says so too).
"""
import argparse
import os
import sys
import time

from vtkmodules.vtkCommonCore import vtkCommand, vtkLogger, vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkCommonDataModel import vtkPolyData

import json

from . import vtkCurveSkeleton  # noqa: F401  (the wrapped filter)
from .femesh import MSH_VERSIONS
from .io import MESH_EXTENSIONS, SurfaceFileError, read_surface, write_mesh, write_polydata
from .pipeline import _Messages, mesh_surface
from .plot import PLOT_EXTENSIONS, plot_quality


def _progress_bar(stage):
    shown = []

    def show(caller, event):
        fraction = round(caller.GetProgress(), 2)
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
        reason = " ".join(messages.errors) or "no skeleton was produced"
        print(f"polycubehex: skeleton: {reason}", file=sys.stderr)
        return 1
    graph = skeleton.GetOutput(0)
    prefix = args.output or os.path.splitext(os.path.basename(args.input))[0]
    unwritable = output_path_error(prefix + "_skeleton.vtp")
    if unwritable:
        print(f"polycubehex: output: {unwritable}", file=sys.stderr)
        return 2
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


def _stage_progress():
    bars = {}

    def progress(stage, fraction):
        if stage not in bars:
            bars[stage] = _progress_bar(stage)

        class Caller:
            @staticmethod
            def GetProgress():
                return fraction
        bars[stage](Caller, None)
    return progress


def _write_report(path, report):
    if not path:
        return
    try:
        with open(path, "w", encoding="utf-8") as f:
            json.dump(report, f, indent=2)
            f.write("\n")
    except OSError as error:
        print(f"polycubehex: report: {path}: could not be written ({error.strerror or error})", file=sys.stderr)


def output_path_error(path):
    """Why `path` cannot be written (its folder is created when missing), or None. Checked before the work."""
    if os.path.isdir(path):
        return f"{path}: is a folder"
    directory = os.path.dirname(os.path.abspath(path))
    ancestor = directory
    while not os.path.exists(ancestor):
        ancestor = os.path.dirname(ancestor)
    if not os.path.isdir(ancestor):
        return f"{path}: {ancestor} is a file, not a folder"
    try:
        os.makedirs(directory, exist_ok=True)
    except OSError as error:
        return f"{path}: its folder cannot be made ({error.strerror or error}: {error.filename or directory})"
    if not os.access(directory, os.W_OK):
        return f"{path}: its folder {directory} is not writable"
    return None


MAXIMUM_INT = 2 ** 31 - 1


def argument_error(args):
    """What is out of range in the mesh command's arguments, or None."""
    if not (0.0 < args.cell_size <= 1.0):  # also false for nan
        return f"--cell-size {args.cell_size}: must be in (0, 1], a fraction of the polycube's diagonal"
    if not (1 <= args.max_cells <= MAXIMUM_INT):
        return f"--max-cells {args.max_cells}: must be in [1, {MAXIMUM_INT}]"
    if not (0 <= args.cells <= args.max_cells):
        return f"--cells {args.cells}: must be in [0, --max-cells = {args.max_cells}]"
    return None


def mesh_command(args):
    report = {"input": {"file": args.input}, "status": "failed"}
    if args.report:
        unwritable = output_path_error(args.report)
        if unwritable:
            print(f"polycubehex: report: {unwritable}", file=sys.stderr)
            return 2
    extension = os.path.splitext(args.output)[1].lower()
    problem = argument_error(args)
    if problem:
        report["error"] = f"arguments: {problem}"
    elif extension not in MESH_EXTENSIONS:
        report["error"] = f"output: unknown mesh extension '{extension}' (known: {', '.join(MESH_EXTENSIONS)})"
    elif args.plot and os.path.splitext(args.plot)[1].lower() not in PLOT_EXTENSIONS:
        report["error"] = (f"output: {args.plot}: unknown plot extension '{os.path.splitext(args.plot)[1]}' "
                           f"(known: {', '.join(PLOT_EXTENSIONS)})")
    else:
        problems = (output_path_error(path) for path in (args.output, args.surface_distance, args.plot) if path)
        unwritable = next((problem for problem in problems if problem), None)
        if unwritable:
            report["error"] = f"output: {unwritable}"
    if report.get("error"):
        print(f"polycubehex: {report['error']}", file=sys.stderr)
        _write_report(args.report, report)
        return 2
    try:
        surface = read_surface(args.input)
    except SurfaceFileError as error:
        report["error"] = f"input: {error}"
        print(f"polycubehex: {report['error']}", file=sys.stderr)
        _write_report(args.report, report)
        return 2
    distances = vtkPolyData() if args.surface_distance or args.plot else None
    grid, report = mesh_surface(surface, cell_size=args.cell_size, target_cells=args.cells, max_cells=args.max_cells,
                                pillowing=not args.no_pillowing, boundary_fitting=not args.no_boundary_fitting,
                                segmentation=args.segmentation,
                                progress=_stage_progress(), file_name=args.input, surface_distance=distances)
    for warning in report["warnings"]:
        print(f"polycubehex: warning: {warning}", file=sys.stderr)
    if grid is not None:
        try:
            write_mesh(grid, args.output, msh_version=args.msh_version)
            if args.surface_distance:
                write_polydata(distances, args.surface_distance)
        except SurfaceFileError as error:
            report.update(status="failed", error=f"output: {error}")
    if grid is not None and args.plot and report["status"] == "ok":
        try:
            plot_quality(args.plot, grid, distances, title=os.path.basename(args.input))
            report["plot"] = args.plot
        except (OSError, ValueError) as error:
            report.update(status="failed", error=f"output: {args.plot}: could not be drawn ({error})")
    if report["status"] != "ok":
        print(f"polycubehex: {report['error']}", file=sys.stderr)
        _write_report(args.report, report)
        return 1
    _write_report(args.report, report)
    stages, hexes = report["stages"], report["hex"]
    polycube = stages["polycube"]
    print(f"input        {args.input}: {report['input']['vertices']} vertices, {report['input']['triangles']} triangles")
    if stages["segmentation"]["segments"]:
        print(f"segmentation {stages['segmentation']['segments']} SLO segments, "
              f"{'used' if stages['segmentation']['used'] else 'not used'}, {stages['segmentation']['seconds']:.2f} s")
    print(f"skeleton     {stages['skeleton']['nodes']} nodes, {stages['skeleton']['seconds']:.2f} s")
    reach = f" at reach {polycube['search_reach']}" if polycube["search_reach"] > 1 else ""
    if polycube["smoothing_iterations"] > 0:
        reach += f" on the surface smoothed by {polycube['smoothing_iterations']} iterations"
    if polycube["refinement_rounds"] > 0:
        reach += f" on the surface refined to {polycube['triangles']} triangles"
    frames = {"skeleton": "skeleton frames", "world": "world axes", "pose": "a pose of its own"}[polycube["frames"]]
    branches = (f"; {polycube['arms']} of {polycube['branches']} branches are arms" if polycube["branches"] > 0
                else "")
    print(f"polycube     {polycube['charts']} charts, {polycube['corners']} corners, valid{reach} ({frames}{branches}), "
          f"{polycube['seconds']:.2f} s")
    print(f"hex mesh     {hexes['cells']} hexes, scaled Jacobian min {hexes['min_scaled_jacobian']:.3f} "
          f"mean {hexes['mean_scaled_jacobian']:.3f}, {hexes['inverted']} inverted, Hausdorff "
          f"{100 * hexes['hausdorff_relative']:.2f}% of the diagonal (mean distance "
          f"{100 * hexes['mean_distance_relative']:.2f}%), {stages['hex']['seconds']:.2f} s")
    print(f"wrote        {args.output}" + "".join(f", {path}" for path in (args.surface_distance, args.plot) if path) +
          (f", {args.report}" if args.report else "") +
          f" ({report['total_seconds']:.2f} s in all)")
    return 0


class _Parser(argparse.ArgumentParser):
    """argparse, with its usage errors as the command's one line."""

    def error(self, message):
        print(f"polycubehex: arguments: {message} (see {self.prog} --help)", file=sys.stderr)
        sys.exit(2)


def main(argv=None):
    """The command; whatever escapes it is one line on stderr and a non-zero exit code, never a traceback."""
    try:
        return _main(argv)
    except KeyboardInterrupt:
        print("polycubehex: interrupted", file=sys.stderr)
        return 130
    except MemoryError:
        print("polycubehex: out of memory (try a larger --cell-size or a smaller --max-cells)", file=sys.stderr)
        return 3
    except Exception as error:  # a bug of ours: said in one line, with what to report
        print(f"polycubehex: internal error: {type(error).__name__}: {error} (please report it with the input)",
              file=sys.stderr)
        return 3


def _main(argv):
    argv = sys.argv[1:] if argv is None else list(argv)
    # The filters' own errors are observed and reported as one line; what VTK's executives print besides (the
    # failed request, dumped) stays out of the terminal.
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    vtkOutputWindow.SetInstance(vtkStringOutputWindow())
    summary = __doc__.split("\n\n")[0]
    if argv and argv[0] == "skeleton":
        parser = _Parser(prog="polycubehex skeleton",
                                         description="Curve skeleton with local frames of a closed surface.")
        parser.add_argument("input", help="closed triangle surface (.obj .off .stl .ply .vtp .vtk)")
        parser.add_argument("-o", "--output", help="output prefix (default: the input's name)")
        return skeleton_command(parser.parse_args(argv[1:]))
    parser = _Parser(prog="polycubehex", description=summary,
                                     epilog="polycubehex skeleton INPUT [-o PREFIX]: the curve skeleton only.")
    parser.add_argument("input", help="closed triangle surface (.obj .off .stl .ply .vtp .vtk)")
    parser.add_argument("-o", "--output", required=True,
                        help="hex mesh to write: .vtu, .vtk, or with the boundary set .inp (Abaqus/CalculiX), .msh "
                             "(Gmsh), .bdf (Nastran), .mesh (Medit), .e or .exo (Exodus II)")
    parser.add_argument("--msh-version", choices=MSH_VERSIONS, default="4.1",
                        help="the Gmsh format of a .msh output (default 4.1)")
    parser.add_argument("--report", help="JSON report to write")
    parser.add_argument("--surface-distance", metavar="SURFACE",
                        help="also write the input surface (.vtp or .vtk) with point data SurfaceDistance, each "
                             "point's distance to the hex mesh's boundary")
    parser.add_argument("--plot", metavar="QUALITY.png",
                        help="also draw histograms of the scaled Jacobian and of the surface distance (.png, .svg "
                             "or .pdf)")
    parser.add_argument("--cell-size", type=float, default=0.03,
                        help="grid cell edge relative to the polycube's bounding-box diagonal (default 0.03)")
    parser.add_argument("--cells", type=int, default=0, help="about this many grid cells instead of --cell-size")
    parser.add_argument("--max-cells", type=int, default=20000000,
                        help="refuse a grid of more cells than this, naming the cell size that fits (default 20 "
                             "million, about 20 GiB)")
    parser.add_argument("--no-pillowing", action="store_true", help="no pillow layer along the boundary")
    parser.add_argument("--no-boundary-fitting", action="store_true",
                        help="leave the boundary where the smoothing put it (by default its vertices slide onto the "
                             "tips, ears and creases it misses)")
    parser.add_argument("--segmentation", choices=("auto", "always", "never"), default="auto",
                        help="SLO pre-segmentation: only when it helps (default), always, never")
    return mesh_command(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
