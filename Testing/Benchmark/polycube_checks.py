"""Checks for restructuring and speed work: is a change exact, and is it faster.

    PYTHONPATH=build/vtk/lib/python3/dist-packages /usr/bin/python3 Testing/Benchmark/polycube_checks.py \
        hashes [--poses] MODEL...
    PYTHONPATH=build/vtk/lib/python3/dist-packages /usr/bin/python3 Testing/Benchmark/polycube_checks.py \
        hexes MODEL...
    /usr/bin/python3 Testing/Benchmark/polycube_checks.py ab --trees TREE_A TREE_B [--processes N] [--runs R] MODEL

hashes: per model and pass (the skeleton's frames given, then UseCurveSkeleton off), the SHA-1 of the output's
PolycubeCoordinates and PolycubeLabel, with charts, corners and validity; --poses adds fertility (from
../shared/data) in the three rotated poses of Filters.TestPolycubeHexMesherSharedData, skeleton computed by the
filter. Two builds' outputs diffed line for line say whether a change left every polycube the same bit for bit.

hexes: per model, the whole method at its defaults (polycubehex.mesh_surface, as the command runs it): the SHA-1
of the hex mesh's points, cells and ScaledJacobian, with its hexes, minimum and mean scaled Jacobian and
Hausdorff distance: the same check for the hex mesher.

ab: the filter's seconds on MODEL (skeleton given) in two build trees (each a source tree with build/vtk built),
as N processes per tree, alternating, each running the filter R times; per process the fastest run is kept, and
the medians of those are printed with the median CPU-seconds. Processes are what vary on this VM: one runs every
repetition about a quarter slower than the next (Testing/Benchmark/README.md, "Timing on this VM"), so one process
proves nothing.
"""

import argparse
import hashlib
import os
import statistics
import subprocess
import sys
import time

FERTILITY_POSES = [(117.0, (0.3, -0.8, 0.5)), (30.0, (0.0, 0.0, 1.0)), (14.55, (-0.65, -0.17, 1.66))]


def polycube_filter(surface, skeleton=None, use_skeleton=True):
    from polycubehex import vtkGHBECVTPolycube
    polycube = vtkGHBECVTPolycube()
    if skeleton is not None:
        polycube.SetInputConnection(0, skeleton.GetOutputPort(1))
        polycube.SetInputConnection(1, skeleton.GetOutputPort(0))
    else:
        polycube.SetInputData(surface)
    polycube.SetUseCurveSkeleton(use_skeleton)
    return polycube


def describe(name, polycube):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    output = polycube.GetOutput(0)
    digest = hashlib.sha1()
    digest.update(vtk_to_numpy(output.GetPointData().GetArray("PolycubeCoordinates")).tobytes())
    digest.update(vtk_to_numpy(output.GetCellData().GetArray("PolycubeLabel")).tobytes())
    field = output.GetFieldData()
    counts = [int(field.GetArray(key).GetTuple1(0)) for key in ("NumberOfCharts", "NumberOfCorners", "PolycubeValid")]
    print(f"{name:34s} {digest.hexdigest()[:16]}  charts {counts[0]:3d}  corners {counts[1]:3d}  valid {counts[2]}",
          flush=True)


def hashes(arguments):
    from polycubehex import io, vtkCurveSkeleton
    from random_poses import turned
    for path in arguments.models:
        if not os.path.exists(path):
            print(f"skipped {path}: no such file (the shared data live in ../shared/data)", file=sys.stderr)
            continue
        surface = io.read_surface(path)
        skeleton = vtkCurveSkeleton()
        skeleton.SetInputData(surface)
        skeleton.Update()
        for use_skeleton, pass_name in ((True, "skeleton"), (False, "world")):
            polycube = polycube_filter(surface, skeleton, use_skeleton)
            polycube.Update()
            describe(f"{os.path.basename(path)} {pass_name}", polycube)
    if arguments.poses:
        path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../../shared/data/fertility_hexgen.obj")
        if not os.path.exists(path):
            print(f"skipped the poses: no {path}", file=sys.stderr)
            return
        surface = io.read_surface(path)
        for degrees, axis in FERTILITY_POSES:
            polycube = polycube_filter(turned(surface, degrees, axis))
            polycube.Update()
            describe(f"fertility at {degrees}°", polycube)


def hexes(arguments):
    import polycubehex
    from polycubehex import io
    from vtkmodules.util.numpy_support import vtk_to_numpy
    for path in arguments.models:
        if not os.path.exists(path):
            print(f"skipped {path}: no such file (the shared data live in ../shared/data)", file=sys.stderr)
            continue
        grid, report = polycubehex.mesh_surface(io.read_surface(path))
        if grid is None:
            print(f"{os.path.basename(path):34s} failed: {report['error']}", flush=True)
            continue
        digest = hashlib.sha1()
        digest.update(vtk_to_numpy(grid.GetPoints().GetData()).tobytes())
        digest.update(vtk_to_numpy(grid.GetCells().GetConnectivityArray()).tobytes())
        digest.update(vtk_to_numpy(grid.GetCellData().GetArray("ScaledJacobian")).tobytes())
        quality = report["hex"]
        print(f"{os.path.basename(path):34s} {digest.hexdigest()[:16]}  hexes {quality['cells']:6d}  "
              f"SJ min {quality['min_scaled_jacobian']:.4f} mean {quality['mean_scaled_jacobian']:.4f}  "
              f"Hausdorff {100 * quality['hausdorff_relative']:.2f}%", flush=True)


def seconds(arguments):
    """One process of `ab`: the filter's wall and CPU seconds, R times, one line of "wall cpu" pairs."""
    from polycubehex import io, vtkCurveSkeleton
    surface = io.read_surface(arguments.model)
    skeleton = vtkCurveSkeleton()
    skeleton.SetInputData(surface)
    skeleton.Update()
    polycube = polycube_filter(surface, skeleton)
    runs = []
    for _ in range(arguments.runs):
        polycube.Modified()
        wall, cpu = time.perf_counter(), time.process_time()
        polycube.Update()
        runs.append(f"{time.perf_counter() - wall:.4f} {time.process_time() - cpu:.4f}")
    print(" ".join(runs))


def ab(arguments):
    fastest = {tree: [] for tree in arguments.trees}
    for _ in range(arguments.processes):
        for tree in arguments.trees:
            environment = dict(os.environ, PYTHONPATH=os.path.join(tree, "build/vtk/lib/python3/dist-packages"))
            line = subprocess.run([sys.executable, os.path.abspath(__file__), "seconds", "--runs",
                                   str(arguments.runs), arguments.model], env=environment, check=True,
                                  capture_output=True, text=True).stdout.split()
            pairs = [(float(line[k]), float(line[k + 1])) for k in range(0, len(line), 2)]
            fastest[tree].append(min(pairs))
    for tree, runs in fastest.items():
        walls = sorted(wall for wall, _ in runs)
        print(f"{tree}: median {statistics.median(walls):.3f} s (CPU {statistics.median(c for _, c in runs):.2f} s), "
              f"per process {' '.join(f'{w:.3f}' for w in walls)}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    commands = parser.add_subparsers(dest="command", required=True)
    hashes_parser = commands.add_parser("hashes")
    hashes_parser.add_argument("--poses", action="store_true")
    hashes_parser.add_argument("models", nargs="*")
    hexes_parser = commands.add_parser("hexes")
    hexes_parser.add_argument("models", nargs="*")
    ab_parser = commands.add_parser("ab")
    ab_parser.add_argument("--trees", nargs=2, required=True)
    ab_parser.add_argument("--processes", type=int, default=10)
    ab_parser.add_argument("--runs", type=int, default=3)
    ab_parser.add_argument("model")
    seconds_parser = commands.add_parser("seconds")
    seconds_parser.add_argument("--runs", type=int, default=3)
    seconds_parser.add_argument("model")
    arguments = parser.parse_args()
    {"hashes": hashes, "hexes": hexes, "ab": ab, "seconds": seconds}[arguments.command](arguments)


if __name__ == "__main__":
    main()
