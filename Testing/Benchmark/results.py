"""The README's results table: the polycubehex command with its defaults on each model, one process each.

    PYTHONPATH=build/vtk/lib/python3/dist-packages /usr/bin/python3 Testing/Benchmark/results.py MODEL...

Per model one Markdown row: triangles; the polycube's label space (skeleton: gHBECVT in the skeleton's frames; world
or pose: the HBECVT fallbacks; "+ smoothed N" when only a copy smoothed by N λ|μ iterations was valid), charts,
corners, and arms of branches (PolycubeArms.h); hexes, min / mean scaled Jacobian, inverted
hexes, two-sided Hausdorff distance and mean distance in % of the bounding-box diagonal, and the whole process's wall seconds. A run
that fails says so in its row (the command's error line, or the signal that ended it).
"""

import json
import os
import subprocess
import sys
import tempfile
import time

COMMAND = os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../build/vtk/bin/polycubehex")


def row(path):
    name = os.path.splitext(os.path.basename(path))[0]
    with tempfile.TemporaryDirectory() as folder:
        report_path = os.path.join(folder, "report.json")
        start = time.perf_counter()
        run = subprocess.run([COMMAND, path, "-o", os.path.join(folder, "mesh.vtu"), "--report", report_path],
                             capture_output=True, text=True)
        seconds = time.perf_counter() - start
        if run.returncode < 0:
            return f"| {name} | | | | | | | | | | | | crashed (signal {-run.returncode}) |"
        with open(report_path) as file:
            report = json.load(file)
    if report["status"] != "ok":
        return f"| {name} | {report['input']['triangles']} | | | | | | | | | | | {report['error']} |"
    polycube, hexes = report["stages"]["polycube"], report["hex"]
    frames = polycube["frames"] + (f" + smoothed {polycube['smoothing_iterations']}"
                                   if polycube["smoothing_iterations"] else "")
    return (f"| {name} | {report['input']['triangles']} | {frames} | {polycube['charts']} | {polycube['corners']} | "
            f"{polycube['arms']} / {polycube['branches']} | "
            f"{hexes['cells']} | {hexes['min_scaled_jacobian']:.3f} | {hexes['mean_scaled_jacobian']:.3f} | "
            f"{hexes['inverted']} | {100 * hexes['hausdorff_relative']:.2f} | "
            f"{100 * hexes['mean_distance_relative']:.2f} | {seconds:.1f} |")


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print("| model | triangles | label space | charts | corners | arms / branches | hexes | min SJ | mean SJ | inverted | "
          "Hausdorff % | mean distance % | seconds |")
    print("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for path in sys.argv[1:]:
        if not os.path.exists(path):
            print(f"skipped {path}: no such file (the shared data live in ../shared/data)", file=sys.stderr)
            continue
        print(row(path), flush=True)


if __name__ == "__main__":
    main()
