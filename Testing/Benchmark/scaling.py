"""How the whole method scales with the number of hexes: each model meshed by the polycubehex command at several
--cells, one process each.

    PYTHONPATH=build/vtk/lib/python3/dist-packages /usr/bin/python3 Testing/Benchmark/scaling.py \\
        [--cells 5000,20000,100000,300000,1000000] [--timeout SECONDS] [MODEL...]

Models by default: Data/torus.vtp and the shared bunny and fertility (../shared/data; a missing one is skipped with
a message). Per model and size one Markdown row: the grid cells asked for, hexes made, grids made (GridAttempts:
1 when the first grid was kept), seconds of the skeleton, the polycube, and the hex mesher's steps (grid, mapping,
pillowing, smoothing, quality), the whole process's wall seconds and peak resident memory (/usr/bin/time's maximum
RSS), min / mean scaled Jacobian, inverted hexes and the two-sided Hausdorff distance in % of the diagonal. A run
past the timeout (default 3600 s) or failing says so in its row.
"""

import argparse
import json
import os
import re
import subprocess
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
COMMAND = os.path.join(HERE, "../../build/vtk/bin/polycubehex")
MODELS = [os.path.join(HERE, "../../Data/torus.vtp"), os.path.join(HERE, "../../../shared/data/bunny_igl.obj"),
          os.path.join(HERE, "../../../shared/data/fertility_hexgen.obj")]
STEPS = ("grid", "mapping", "pillowing", "smoothing", "quality")
HEADER = ("| model | cells asked | hexes | grids | skeleton s | polycube s | " + " | ".join(f"{s} s" for s in STEPS) +
          " | total s | peak MiB | min SJ | mean SJ | inverted | Hausdorff % |")


def row(path, cells, timeout):
    name = os.path.splitext(os.path.basename(path))[0]
    with tempfile.TemporaryDirectory() as folder:
        report_path = os.path.join(folder, "report.json")
        start = time.perf_counter()
        try:
            run = subprocess.run(["/usr/bin/time", "-f", "peak %M", COMMAND, path, "-o", os.path.join(folder, "m.vtu"),
                                  "--cells", str(cells), "--report", report_path],
                                 capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return f"| {name} | {cells} | past the timeout of {timeout} s |"
        seconds = time.perf_counter() - start
        peak = re.search(r"peak (\d+)", run.stderr)
        peak = f"{int(peak.group(1)) / 1024:.0f}" if peak else ""
        if not os.path.exists(report_path):
            return f"| {name} | {cells} | failed: {run.stderr.strip().splitlines()[-1] if run.stderr else run.returncode} |"
        with open(report_path, encoding="utf-8") as f:
            report = json.load(f)
    if report["status"] != "ok":
        return f"| {name} | {cells} | {report['error']} |"
    stages, hexes = report["stages"], report["hex"]
    steps = " | ".join(f"{hexes['step_seconds'].get(s, 0.0):.2f}" for s in STEPS)
    return (f"| {name} | {cells} | {hexes['cells']} | {hexes['grid_attempts']} | {stages['skeleton']['seconds']:.2f} | "
            f"{stages['polycube']['seconds']:.2f} | {steps} | {seconds:.1f} | {peak} | "
            f"{hexes['min_scaled_jacobian']:.3f} | {hexes['mean_scaled_jacobian']:.3f} | {hexes['inverted']} | "
            f"{100 * hexes['hausdorff_relative']:.2f} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("models", nargs="*", default=MODELS)
    parser.add_argument("--cells", default="5000,20000,100000,300000,1000000",
                        help="the sizes, grid cells as polycubehex --cells takes them")
    parser.add_argument("--timeout", type=float, default=3600.0, help="seconds a run may take")
    args = parser.parse_args()
    print(HEADER)
    print("|---|" + "---:|" * (HEADER.count("|") - 2))
    for path in args.models:
        if not os.path.exists(path):
            print(f"skipped {path}: no such file (the shared data live in ../shared/data)", flush=True)
            continue
        for cells in (int(c) for c in args.cells.split(",")):
            print(row(path, cells, args.timeout), flush=True)


if __name__ == "__main__":
    main()
