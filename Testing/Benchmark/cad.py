"""CAD tessellations: the whole pipeline on VTK's sources, whose triangles span whole faces, as a table.

Each source is triangulated (vtkTriangleFilter) and cleaned (vtkCleanPolyData), as a CAD export's STL would be
read. Run from the source tree after building build/vtk:

    PYTHONPATH=build/vtk/lib/python3/dist-packages /usr/bin/python3 Testing/Benchmark/cad.py \\
        [--max-ring-area 0.1] [SHAPE...]

SHAPE is cylinderN (vtkCylinderSource with N sides, radius 0.5, height 3), coneN (vtkConeSource, N sides), sphereN
(vtkSphereSource, N by N), cube (vtkCubeSource, 12 triangles), defaultcone, defaultcylinder, defaultsphere (those
sources with VTK's default settings), or one of the prisms lbracket, tbar and ushape (an L, T or U profile extruded,
each face one polygon before triangulation); by default all of them but the three default sources, with 12, 24, 48,
96 and 200 sides for the cylinder, 8 for the sphere and 4, 8, 16, 32 and 64 for the cone. "2-ring" is the largest
fraction of the area that a triangle and its two rings cover, above MaximumRingArea vtkGHBECVTPolycube refines the
surface; "refined" is the triangles the polycube was built on. --max-ring-area 1 turns the refinement off (the
pipeline as it was without it).
"""

import argparse
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkConeSource, vtkCubeSource, vtkCylinderSource, vtkSphereSource

from polycubehex import pipeline

DEFAULT_SHAPES = ["cylinder12", "cylinder24", "cylinder48", "cylinder96", "cylinder200", "cube", "lbracket", "tbar",
                  "ushape", "sphere8", "cone4", "cone8", "cone16", "cone32", "cone64"]
PROFILES = {  # counter-clockwise outlines in the xy plane, and the extrusion's height
    "lbracket": ([(0, 0), (3, 0), (3, 1), (1, 1), (1, 2.5), (0, 2.5)], 1.2),
    "tbar": ([(0, 0), (1, 0), (1, 2), (2, 2), (2, 3), (-1, 3), (-1, 2), (0, 2)], 0.8),
    "ushape": ([(0, 0), (3, 0), (3, 2), (2, 2), (2, 1), (1, 1), (1, 2), (0, 2)], 1.0),
}


def prism(profile, height):
    """The profile extruded along z: two polygons and a quad per side, outward."""
    n = len(profile)
    points = vtkPoints()
    for z in (0.0, height):
        for x, y in profile:
            points.InsertNextPoint(x, y, z)
    polygons = vtkCellArray()
    polygons.InsertNextCell(n, list(reversed(range(n))))
    polygons.InsertNextCell(n, [n + i for i in range(n)])
    for i in range(n):
        polygons.InsertNextCell(4, [i, (i + 1) % n, n + (i + 1) % n, n + i])
    surface = vtkPolyData()
    surface.SetPoints(points)
    surface.SetPolys(polygons)
    return surface


def source(shape):
    defaults = {"defaultcone": vtkConeSource, "defaultcylinder": vtkCylinderSource, "defaultsphere": vtkSphereSource}
    if shape in defaults:
        s = defaults[shape]()  # as VTK (and ParaView's Sources menu) makes it
    elif shape.startswith("cylinder"):
        s = vtkCylinderSource()
        s.SetResolution(int(shape[len("cylinder"):]))
        s.SetRadius(0.5)
        s.SetHeight(3.0)
    elif shape.startswith("cone"):
        s = vtkConeSource()
        s.SetResolution(int(shape[len("cone"):]))
        s.SetRadius(0.8)
        s.SetHeight(2.0)
    elif shape.startswith("sphere"):
        s = vtkSphereSource()
        s.SetThetaResolution(int(shape[len("sphere"):]))
        s.SetPhiResolution(int(shape[len("sphere"):]))
    elif shape == "cube":
        s = vtkCubeSource()
    elif shape in PROFILES:
        s = None
    else:
        raise SystemExit(f"unknown shape {shape}")
    triangles = vtkTriangleFilter()
    if s is None:
        triangles.SetInputData(prism(*PROFILES[shape]))
    else:
        triangles.SetInputConnection(s.GetOutputPort())
    clean = vtkCleanPolyData()
    clean.SetInputConnection(triangles.GetOutputPort())
    clean.Update()
    surface = clean.GetOutput()
    surface.GetPointData().Initialize()  # the sources' normals and texture coordinates are not the shape's
    surface.GetCellData().Initialize()
    return surface


def largest_two_ring(surface):
    """The largest fraction of the area covered by a triangle and the triangles within two vertex rings of it."""
    points = vtk_to_numpy(surface.GetPoints().GetData())
    triangles = vtk_to_numpy(surface.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    areas = 0.5 * np.linalg.norm(np.cross(points[triangles[:, 1]] - points[triangles[:, 0]],
                                          points[triangles[:, 2]] - points[triangles[:, 0]]), axis=1)
    around = [[] for _ in range(len(points))]
    for t, corners in enumerate(triangles):
        for v in corners:
            around[v].append(t)
    largest = 0.0
    for t in range(len(triangles)):
        ring, front = {t}, {t}
        for _ in range(2):
            front = {u for s in front for v in triangles[s] for u in around[v]} - ring
            ring |= front
        largest = max(largest, areas[list(ring)].sum() / areas.sum())
    return largest


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("shapes", nargs="*", default=DEFAULT_SHAPES)
    parser.add_argument("--max-ring-area", type=float, default=0.1)
    args = parser.parse_args()
    print("| shape | triangles | 2-ring | refined | charts | corners | hexes | grids | min SJ | mean SJ | inverted | "
          "Hausdorff | seconds |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for shape in args.shapes:
        surface = source(shape)
        started = time.perf_counter()
        grid, report = pipeline.mesh_surface(surface, max_ring_area=args.max_ring_area)
        seconds = time.perf_counter() - started
        polycube, hexes = report["stages"]["polycube"], report["hex"] or {}
        row = [shape, surface.GetNumberOfCells(), f"{largest_two_ring(surface):.3f}", polycube.get("triangles", "–"),
               polycube["charts"], polycube["corners"]]
        if report["status"] == "ok":
            row += [hexes["cells"], hexes["grid_attempts"], f"{hexes['min_scaled_jacobian']:.3f}",
                    f"{hexes['mean_scaled_jacobian']:.3f}", hexes["inverted"],
                    f"{100 * hexes['hausdorff_relative']:.2f}%"]
        else:
            row += [report["error"].split(":")[0] + " failed", "", "", "", "", "", ""]
        row.append(f"{seconds:.1f}")
        print("| " + " | ".join(str(c) for c in row) + " |", flush=True)


if __name__ == "__main__":
    main()
