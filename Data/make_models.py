#!/usr/bin/python3
"""Generates the small closed test models of PolycubeHex as .vtp files in this folder.

Run with Debian's interpreter (it has VTK): /usr/bin/python3 Data/make_models.py [OUTPUT_DIR [MODEL...]]
(every model by default).

Every model is a closed, edge- and vertex-manifold, single-component, outward-oriented triangle surface;
the script checks that before writing. Two constructions:
- boxes and bent boxes: the boundary faces of a set of lattice voxels, each face cut into a grid of quads
  (exact lattice coordinates, so that shared points merge exactly), optionally mapped by a smooth function;
- tubes: the zero level set of a smooth implicit function (union of capsules with a smooth minimum),
  contoured by vtkFlyingEdges3D on a grid offset by an irrational fraction (so that no sample is exactly on
  the surface, which would make zero-area triangles), then smoothed and decimated to even triangles.
The torus is a periodic parametric grid.
"""
import math
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkImageData, vtkPolyData
from vtkmodules.vtkFiltersCore import (
    vtkCleanPolyData,
    vtkFeatureEdges,
    vtkFlyingEdges3D,
    vtkMassProperties,
    vtkPolyDataConnectivityFilter,
    vtkQuadricDecimation,
    vtkTriangleFilter,
    vtkWindowedSincPolyDataFilter,
)
from vtkmodules.vtkFiltersCore import vtkReverseSense
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def polydata(points, triangles):
    """vtkPolyData from an (n, 3) float array and an (m, 3) int array."""
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=True))
    tris = np.ascontiguousarray(triangles, dtype=np.int64)
    cells = vtkCellArray()
    offsets = np.arange(0, 3 * len(tris) + 1, 3, dtype=np.int64)
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                  numpy_to_vtkIdTypeArray(tris.reshape(-1), deep=True))
    poly = vtkPolyData()
    poly.SetPoints(pts)
    poly.SetPolys(cells)
    return poly


def voxel_surface(voxels, subdivisions):
    """Boundary of a union of unit voxels (integer (i, j, k) triples), each face cut into s x s quads.

    Faces are emitted counter-clockwise seen from outside; points are on the lattice of step 1/s and are
    merged exactly by key.
    """
    s = subdivisions
    filled = set(map(tuple, voxels))
    index = {}
    points = []
    triangles = []

    def point(key):
        if key not in index:
            index[key] = len(points)
            points.append([k / s for k in key])
        return index[key]

    for (i, j, k) in sorted(filled):
        for axis in range(3):
            for side in (-1, 1):
                neighbour = [i, j, k]
                neighbour[axis] += side
                if tuple(neighbour) in filled:
                    continue
                # Face plane and its two in-plane axes, ordered so that (a, b, outward) is right-handed.
                a, b = [(1, 2), (2, 0), (0, 1)][axis]
                if side < 0:
                    a, b = b, a
                origin = [i * s, j * s, k * s]
                if side > 0:
                    origin[axis] += s
                for u in range(s):
                    for v in range(s):
                        corner = []
                        for du, dv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                            key = list(origin)
                            key[a] += u + du
                            key[b] += v + dv
                            corner.append(point(tuple(key)))
                        triangles.append([corner[0], corner[1], corner[2]])
                        triangles.append([corner[0], corner[2], corner[3]])
    return np.array(points, dtype=np.float64), np.array(triangles, dtype=np.int64)


def rotation(axis, angle):
    axis = np.asarray(axis, dtype=np.float64)
    axis /= np.linalg.norm(axis)
    x, y, z = axis
    c, s = math.cos(angle), math.sin(angle)
    return np.array([
        [c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
        [y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s],
        [z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)]])


def box():
    """Unit cube, 8 x 8 quads a face."""
    return polydata(*voxel_surface([(0, 0, 0)], 8))


def rotated_box():
    """A 2 x 1.2 x 0.8 box, rotated by 30 degrees about (1, 2, 3): its faces are not axis aligned."""
    points, triangles = voxel_surface([(0, 0, 0)], 10)
    points = (points - 0.5) * np.array([2.0, 1.2, 0.8])
    return polydata(points @ rotation((1, 2, 3), math.radians(30)).T, triangles)


def l_block():
    """An L-shaped prism of five unit voxels (arms of length 3 in the xy plane), 5 quads a voxel face. The arms
    are long enough for the skeleton to follow them (the skeleton of a fatter L runs along its diagonal)."""
    return polydata(*voxel_surface([(0, 0, 0), (1, 0, 0), (2, 0, 0), (0, 1, 0), (0, 2, 0)], 5))


def cad_block():
    """A CAD-like block (fandisk-like): 4 x 3 x 2 voxels with a 2 x 1 hole through it along z, its top face slanted
    (z scaled by 1 + 0.0375 x: the top rises from 2 to 2.3 along x, every face stays planar) and chamfered along its
    front edge (beyond y = 2.5 the top falls by 0.7 of the distance: a crease of 35 degrees inside the top, which
    no polycube edge follows), 4 quads a voxel face."""
    voxels = [(i, j, k) for i in range(4) for j in range(3) for k in range(2) if not (j == 1 and i in (1, 2))]
    points, triangles = voxel_surface(voxels, 4)
    top = 2.0 * (1.0 + 0.0375 * points[:, 0])
    points[:, 2] *= 1.0 + 0.0375 * points[:, 0]
    points[:, 2] -= 0.7 * np.maximum(0.0, points[:, 1] - 2.5) * points[:, 2] / top
    return polydata(points, triangles)


def finned_block():
    """A 4 x 3 x 1 block with a thin fin on top: 0.1 thick (a third of a default cell), 1.5 tall and 4 long, made of
    voxels (the fin: a row of 4 x 1 x 2 voxels on the block's middle row) squeezed along y by a piecewise-linear map
    (y in [1, 2] onto [1.45, 1.55]) and the fin's height scaled to 1.5, 4 quads a voxel face: every face planar and
    axis aligned, the fin thinner than the cells."""
    voxels = [(i, j, 0) for i in range(4) for j in range(3)] + [(i, 1, k) for i in range(4) for k in (1, 2)]
    points, triangles = voxel_surface(voxels, 4)
    points[:, 1] = np.interp(points[:, 1], [0.0, 1.0, 2.0, 3.0], [0.0, 1.45, 1.55, 3.0])
    points[:, 2] = np.where(points[:, 2] > 1.0, 1.0 + 0.75 * (points[:, 2] - 1.0), points[:, 2])
    return polydata(points, triangles)


def parabola():
    """A tube of square section (0.4 x 0.4) swept along the parabola y = 0.5 x^2, x in [-2.5, 2.5]
    (the U of the paper's Fig. 2; the ends turn by 68 degrees): a straight 40 x 1 x 1 voxel bar bent by mapping
    its long axis onto the parabola, its cross-section onto the parabola's normal plane."""
    bar = [(i, 0, 0) for i in range(40)]
    points, triangles = voxel_surface(bar, 3)
    # Arc-length parametrization of the parabola, so that the bar's sections stay evenly spaced.
    xs = np.linspace(-2.5, 2.5, 4001)
    ds = np.sqrt(1.0 + xs ** 2)
    arc = np.concatenate([[0.0], np.cumsum(0.5 * (ds[1:] + ds[:-1]) * np.diff(xs))])
    length = arc[-1]
    width = 0.4
    t = points[:, 0] / 40.0 * length
    x = np.interp(t, arc, xs)
    tangent = np.stack([np.ones_like(x), x, np.zeros_like(x)], axis=1)
    tangent /= np.linalg.norm(tangent, axis=1)[:, None]
    normal = np.stack([-tangent[:, 1], tangent[:, 0], np.zeros_like(x)], axis=1)
    a = (points[:, 1] - 0.5) * width
    b = (points[:, 2] - 0.5) * width
    centre = np.stack([x, 0.5 * x ** 2, np.zeros_like(x)], axis=1)
    mapped = centre + a[:, None] * normal + b[:, None] * np.array([0.0, 0.0, 1.0])
    return polydata(mapped, triangles)


def torus():
    """Torus with major radius 1 and tube radius 0.3: 66 x 26 periodic quads. Neither count is a multiple of 8,
    so that no ring of grid edges lies exactly where two polycube labels tie (at 45 degrees): such exact ties
    are a symmetry of the fixture, not of shapes, and zigzag the chart boundaries."""
    n, m = 66, 26
    u = 2 * math.pi * np.arange(n) / n
    v = 2 * math.pi * np.arange(m) / m
    uu, vv = np.meshgrid(u, v, indexing="ij")
    points = np.stack([(1 + 0.3 * np.cos(vv)) * np.cos(uu), (1 + 0.3 * np.cos(vv)) * np.sin(uu),
                       0.3 * np.sin(vv)], axis=-1).reshape(-1, 3)
    triangles = []
    for i in range(n):
        for j in range(m):
            a, b = i * m + j, ((i + 1) % n) * m + j
            c, d = ((i + 1) % n) * m + (j + 1) % m, i * m + (j + 1) % m
            triangles += [[a, b, c], [a, c, d]]
    return polydata(points, np.array(triangles))


def segment_distance(p, a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = b - a
    t = np.clip(((p - a) @ d) / (d @ d), 0.0, 1.0)
    return np.linalg.norm(p - (a + t[:, None] * d), axis=1)


def smooth_min(values, k):
    """Polynomial smooth minimum over a list of arrays (blends joints over a width k)."""
    result = values[0]
    for v in values[1:]:
        h = np.clip(0.5 + 0.5 * (v - result) / k, 0.0, 1.0)
        result = v * (1 - h) + result * h - k * h * (1 - h)
    return result


def implicit_surface(field, bounds, spacing, target_triangles):
    """Contour field(points) = 0 inside bounds; smooth and decimate to about target_triangles."""
    lo = np.asarray(bounds[0], float)
    hi = np.asarray(bounds[1], float)
    # An irrational offset keeps every sample off the surface (no zero-area triangles).
    offset = spacing * (math.sqrt(2) - 1.0) * 0.5
    dims = np.ceil((hi - lo) / spacing).astype(int) + 1
    image = vtkImageData()
    image.SetDimensions(*dims)
    image.SetSpacing(spacing, spacing, spacing)
    image.SetOrigin(*(lo + offset))
    grid = np.stack(np.meshgrid(*[lo[c] + offset + spacing * np.arange(dims[c]) for c in range(3)],
                                indexing="ij"), axis=-1)
    # VTK images are x-fastest.
    values = field(grid.transpose(2, 1, 0, 3).reshape(-1, 3))
    image.GetPointData().SetScalars(numpy_to_vtk(values.astype(np.float64), deep=True))
    contour = vtkFlyingEdges3D()
    contour.SetInputData(image)
    contour.SetValue(0, 0.0)
    contour.ComputeNormalsOff()
    contour.ComputeGradientsOff()
    smooth = vtkWindowedSincPolyDataFilter()
    smooth.SetInputConnection(contour.GetOutputPort())
    smooth.SetNumberOfIterations(20)
    smooth.SetPassBand(0.05)
    smooth.NormalizeCoordinatesOn()
    smooth.Update()
    current = smooth.GetOutput().GetNumberOfPolys()
    decimate = vtkQuadricDecimation()
    decimate.SetInputConnection(smooth.GetOutputPort())
    decimate.SetTargetReduction(max(0.0, 1.0 - target_triangles / current))
    decimate.VolumePreservationOn()
    # Flying edges orients triangles towards increasing values: inward for a field negative inside.
    outward = vtkReverseSense()
    outward.SetInputConnection(decimate.GetOutputPort())
    outward.ReverseCellsOn()
    clean = vtkCleanPolyData()
    clean.SetInputConnection(outward.GetOutputPort())
    clean.PointMergingOn()
    clean.SetTolerance(0.0)
    clean.Update()
    out = vtkPolyData()
    out.DeepCopy(clean.GetOutput())
    out.GetPointData().Initialize()
    return out


def capsule():
    """A capsule (cylinder of radius 0.25 with hemispherical ends) along x from -1 to 1."""
    return implicit_surface(lambda p: segment_distance(p, (-0.75, 0, 0), (0.75, 0, 0)) - 0.25,
                            ((-1.1, -0.35, -0.35), (1.1, 0.35, 0.35)), 0.02, 3000)


def dumbbell():
    """Two spheres of radius 0.5 joined by a neck of radius 0.15 along x."""
    def field(p):
        ball_a = np.linalg.norm(p - np.array([-0.9, 0, 0]), axis=1) - 0.5
        ball_b = np.linalg.norm(p - np.array([0.9, 0, 0]), axis=1) - 0.5
        neck = segment_distance(p, (-0.9, 0, 0), (0.9, 0, 0)) - 0.15
        return smooth_min([ball_a, ball_b, neck], 0.08)
    return implicit_surface(field, ((-1.5, -0.6, -0.6), (1.5, 0.6, 0.6)), 0.02, 4000)


def t_junction():
    """Two tubes of radius 0.2: a bar along x (-1..1) and a stem along -y (0..-1) meeting in a T."""
    def field(p):
        bar = segment_distance(p, (-1.0, 0, 0), (1.0, 0, 0)) - 0.2
        stem = segment_distance(p, (0, 0, 0), (0, -1.0, 0)) - 0.2
        return smooth_min([bar, stem], 0.05)
    return implicit_surface(field, ((-1.3, -1.3, -0.3), (1.3, 0.3, 0.3)), 0.02, 4000)


def y_tubes():
    """Three tubes of radius 0.18 from the origin, 120 degrees apart in the xy plane, length 1."""
    def field(p):
        arms = []
        for k in range(3):
            angle = math.pi / 2 + 2 * math.pi * k / 3
            arms.append(segment_distance(p, (0, 0, 0), (math.cos(angle), math.sin(angle), 0)) - 0.18)
        return smooth_min(arms, 0.05)
    return implicit_surface(field, ((-1.2, -0.8, -0.3), (1.2, 1.3, 0.3)), 0.02, 4000)


def quadruped():
    """A body (a capsule of radius 0.3 along x, -0.6..0.6) on four legs along -z, 0.8 long, of radii 0.12, 0.09,
    0.065 and 0.045: the thinnest about three triangles across."""
    legs = [((-0.45, -0.16), 0.12), ((-0.45, 0.16), 0.09), ((0.45, -0.16), 0.065), ((0.45, 0.16), 0.045)]

    def field(p):
        parts = [segment_distance(p, (-0.6, 0, 0), (0.6, 0, 0)) - 0.3]
        for (x, y), r in legs:
            parts.append(segment_distance(p, (x, y, -0.1), (x, y, -0.9)) - r)
        return smooth_min(parts, 0.04)
    return implicit_surface(field, ((-1.0, -0.4, -1.05), (1.0, 0.4, 0.4)), 0.012, 8000)


def eared_sphere():
    """A sphere of radius 0.5 with two ears: tubes of radius 0.08 rising 0.6 above it, splayed in the xz plane."""
    def field(p):
        parts = [np.linalg.norm(p, axis=1) - 0.5]
        for side in (-1.0, 1.0):
            parts.append(segment_distance(p, (0.2 * side, 0, 0.3), (0.4 * side, 0, 1.0)) - 0.08)
        return smooth_min(parts, 0.04)
    return implicit_surface(field, ((-0.62, -0.62, -0.62), (0.62, 0.62, 1.2)), 0.012, 6000)


MODELS = {
    "box": box,
    "rotated_box": rotated_box,
    "l_block": l_block,
    "parabola": parabola,
    "torus": torus,
    "capsule": capsule,
    "dumbbell": dumbbell,
    "t_junction": t_junction,
    "y_tubes": y_tubes,
    "quadruped": quadruped,
    "cad_block": cad_block,
    "finned_block": finned_block,
    "eared_sphere": eared_sphere,
}


def check(name, poly):
    """Closed, manifold, one component, outward: raise otherwise (the models are test fixtures)."""
    edges = vtkFeatureEdges()
    edges.SetInputData(poly)
    edges.BoundaryEdgesOn()
    edges.NonManifoldEdgesOn()
    edges.FeatureEdgesOff()
    edges.ManifoldEdgesOff()
    edges.Update()
    connectivity = vtkPolyDataConnectivityFilter()
    connectivity.SetInputData(poly)
    connectivity.SetExtractionModeToAllRegions()
    connectivity.Update()
    mass = vtkMassProperties()
    mass.SetInputData(poly)
    mass.Update()
    # Signed volume by the divergence theorem: vtkMassProperties reports the absolute value.
    pts = np.array([poly.GetPoint(i) for i in range(poly.GetNumberOfPoints())])
    tris = np.array([[poly.GetCell(c).GetPointId(k) for k in range(3)] for c in range(poly.GetNumberOfCells())])
    a, b, c = pts[tris[:, 0]], pts[tris[:, 1]], pts[tris[:, 2]]
    signed = np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0
    if edges.GetOutput().GetNumberOfCells() or connectivity.GetNumberOfExtractedRegions() != 1 or signed <= 0:
        raise RuntimeError(f"{name}: not a closed outward single-component surface: "
                           f"{edges.GetOutput().GetNumberOfCells()} open or non-manifold edges, "
                           f"{connectivity.GetNumberOfExtractedRegions()} regions, signed volume {signed}")
    return signed


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    os.makedirs(out_dir, exist_ok=True)
    names = sys.argv[2:] or list(MODELS)
    for name in names:
        poly = MODELS[name]()
        tri = vtkTriangleFilter()
        tri.SetInputData(poly)
        tri.Update()
        poly = tri.GetOutput()
        volume = check(name, poly)
        writer = vtkXMLPolyDataWriter()
        writer.SetFileName(os.path.join(out_dir, name + ".vtp"))
        writer.SetInputData(poly)
        writer.SetDataModeToBinary()
        writer.SetCompressorTypeToZLib()
        if not writer.Write():
            raise RuntimeError(f"{name}: could not write {writer.GetFileName()}")
        print(f"{name:12s} {poly.GetNumberOfPoints():6d} points {poly.GetNumberOfCells():6d} triangles "
              f"volume {volume:.4f}")


if __name__ == "__main__":
    main()
