"""The whole method as one VTK pipeline: closed surface to all-hex mesh, with a report.

``mesh_surface(surface)`` runs vtkCurveSkeleton, vtkGHBECVTPolycube (the skeleton connected) and
vtkPolycubeHexMesher; when that polycube is not valid, it runs vtkSLOSegmentation and labels again with the
segments as pre-segmentation (the paper's §4), and keeps that result if it is valid. It returns the hex grid
(``None`` on failure) and the report, a dict that ``json.dump`` writes as is.
"""
import time

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand

from .filecheck import VTK_MESSAGE_PREFIX
from .PolycubeHexFilters import vtkCurveSkeleton, vtkGHBECVTPolycube, vtkPolycubeHexMesher, vtkSLOSegmentation


class _Messages:
    """Collects a filter's errors and warnings instead of letting VTK print them."""

    def __init__(self, algorithm):
        self.errors, self.warnings = [], []
        algorithm.AddObserver(vtkCommand.ErrorEvent, self._error)
        algorithm.AddObserver(vtkCommand.WarningEvent, self._warning)

    @calldata_type(VTK_STRING)
    def _error(self, caller, event, message=None):
        self.errors.append(VTK_MESSAGE_PREFIX.sub("", " ".join(str(message or "").split())))

    @calldata_type(VTK_STRING)
    def _warning(self, caller, event, message=None):
        self.warnings.append(VTK_MESSAGE_PREFIX.sub("", " ".join(str(message or "").split())))


class StageError(RuntimeError):
    """A stage of the pipeline failed; ``stage`` names it."""

    def __init__(self, stage, reason):
        super().__init__(f"{stage}: {reason}")
        self.stage, self.reason = stage, reason


def _field(data, name):
    array = data.GetFieldData().GetArray(name)
    return array.GetValue(0) if array is not None else None


def _run(algorithm, stage, progress, warnings):
    """Updates one filter, with its progress forwarded as progress(stage, fraction); raises StageError on failure."""
    messages = _Messages(algorithm)
    if progress:
        algorithm.AddObserver(vtkCommand.ProgressEvent, lambda caller, event: progress(stage, caller.GetProgress()))
    start = time.perf_counter()
    ok = algorithm.GetExecutive().Update() == 1
    seconds = time.perf_counter() - start
    warnings.extend(f"{stage}: {w}" for w in messages.warnings)
    if not ok:
        raise StageError(stage, " ".join(messages.errors) or "the filter failed")
    return seconds


def _frames(labeled):
    """Which label space made the polycube: "skeleton" (gHBECVT), "world" (HBECVT) or "pose" (HBECVT in a pose of
    the surface's own, PolycubeFrame not the identity)."""
    if _field(labeled, "UsedCurveSkeleton"):
        return "skeleton"
    frame = labeled.GetFieldData().GetArray("PolycubeFrame")
    identity = frame is None or all(frame.GetValue(k) == (1.0 if k in (0, 4, 8) else 0.0) for k in range(9))
    return "world" if identity else "pose"


# vtkPolycubeHexMesher's Seconds (the kept grid and its quantization, mapping, pillowing, smoothing, quality
# measures) and SmoothingSeconds, by step.
HEX_STEPS = ("grid", "mapping", "pillowing", "smoothing", "quality")
SMOOTHING_STEPS = ("laplacian", "optimization", "mean_relaxation", "minimum_relaxation", "mean_climb",
                   "boundary_fitting")


def _values(grid, name, keys):
    """A field data array of the mesh as a dict by `keys`, or {} without it."""
    values = grid.GetFieldData().GetArray(name)
    return {key: values.GetValue(k) for k, key in enumerate(keys)} if values is not None else {}


def _bounding_box_diagonal(data):
    b = data.GetBounds()
    return ((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2) ** 0.5


def mesh_surface(surface, cell_size=0.03, target_cells=0, pillowing=True, segmentation="auto", number_of_segments=8,
                 progress=None, file_name=None, max_ring_area=0.1, surface_distance=None, boundary_fitting=True,
                 max_cells=20000000):
    """Hex-meshes a closed triangle surface (vtkPolyData).

    cell_size: grid cell edge relative to the polycube's bounding-box diagonal (ignored when target_cells > 0).
    max_cells: vtkPolycubeHexMesher's MaximumNumberOfCells (a larger grid is refused, with the cell size that fits).
    max_ring_area: vtkGHBECVTPolycube's MaximumRingArea (a CAD tessellation is refined above it; 1: never).
    segmentation: "auto" (SLO pre-segmentation only when the polycube without it is not valid), "always" or
    "never". boundary_fitting: vtkPolycubeHexMesher's BoundaryFitting (boundary vertices slide onto the tips, ears
    and creases the boundary misses). progress: called as progress(stage, fraction). surface_distance: a vtkPolyData that, on success, gets
    the checked input surface with point data SurfaceDistance (each point's distance to the hex mesh's boundary).
    Returns (vtkUnstructuredGrid or None, report).
    """
    started = time.perf_counter()
    report = {
        "input": {"file": file_name, "vertices": surface.GetNumberOfPoints(), "triangles": surface.GetNumberOfCells(),
                  "bbox_diagonal": _bounding_box_diagonal(surface)},
        "stages": {"segmentation": {"seconds": 0.0, "segments": 0, "used": False},
                   "skeleton": {"seconds": 0.0, "nodes": 0},
                   "polycube": {"seconds": 0.0, "charts": 0, "corners": 0, "valid": False},
                   "hex": {"seconds": 0.0}},
        "hex": None, "warnings": [], "total_seconds": 0.0, "status": "failed", "error": None,
    }
    stages = report["stages"]
    grid = None
    try:
        skeleton = vtkCurveSkeleton()
        skeleton.SetInputData(surface)
        stages["skeleton"]["seconds"] = _run(skeleton, "skeleton", progress, report["warnings"])
        stages["skeleton"]["nodes"] = skeleton.GetOutput(0).GetNumberOfPoints()

        def polycube_from(labeled_input, presegmented):
            polycube = vtkGHBECVTPolycube()
            polycube.SetInputData(labeled_input)
            polycube.SetSkeletonConnection(skeleton.GetOutputPort(0))
            polycube.SetUsePreSegmentation(presegmented)
            polycube.SetMaximumRingArea(max_ring_area)
            stages["polycube"]["seconds"] += _run(polycube, "polycube", progress, report["warnings"])
            return polycube

        polycube = None
        if segmentation != "always":
            polycube = polycube_from(skeleton.GetOutput(1), False)
        if segmentation == "always" or (segmentation == "auto" and not _field(polycube.GetOutput(0), "PolycubeValid")):
            slo = vtkSLOSegmentation()
            slo.SetInputData(skeleton.GetOutput(1))
            slo.SetNumberOfSegments(number_of_segments)
            stages["segmentation"]["seconds"] = _run(slo, "segmentation", progress, report["warnings"])
            segments = slo.GetOutput().GetCellData().GetArray("SegmentId")
            stages["segmentation"]["segments"] = len({int(segments.GetValue(i)) for i in range(segments.GetNumberOfTuples())})
            presegmented = polycube_from(slo.GetOutput(), True)
            if polycube is None or _field(presegmented.GetOutput(0), "PolycubeValid"):
                polycube = presegmented
                stages["segmentation"]["used"] = True
        labeled = polycube.GetOutput(0)
        stages["polycube"].update(charts=int(_field(labeled, "NumberOfCharts")),
                                  corners=int(_field(labeled, "NumberOfCorners")),
                                  valid=bool(_field(labeled, "PolycubeValid")),
                                  flipped_triangles=int(_field(labeled, "FlippedTriangles")),
                                  search_reach=int(_field(labeled, "SearchReach")),
                                  smoothing_iterations=int(_field(labeled, "SmoothingIterations")),
                                  refinement_rounds=int(_field(labeled, "RefinementRounds")),
                                  frames=_frames(labeled),
                                  branches=int(_field(labeled, "NumberOfBranches")),
                                  arms=int(_field(labeled, "NumberOfArms")),
                                  triangles=labeled.GetNumberOfCells())
        if not stages["polycube"]["valid"]:
            reasons = labeled.GetFieldData().GetAbstractArray("InvalidReasons")
            why = "; ".join(reasons.GetValue(i) for i in range(reasons.GetNumberOfValues())) if reasons else ""
            raise StageError("polycube", f"no valid polycube ({why})")

        mesher = vtkPolycubeHexMesher()
        mesher.SetInputConnection(polycube.GetOutputPort(0))
        mesher.SetCellSize(cell_size)
        mesher.SetTargetNumberOfCells(target_cells)
        mesher.SetMaximumNumberOfCells(max_cells)
        mesher.SetPillowing(pillowing)
        mesher.SetBoundaryFitting(boundary_fitting)
        stages["hex"]["seconds"] = _run(mesher, "hex", progress, report["warnings"])
        grid = mesher.GetOutput(0)
        report["hex"] = {
            "cells": grid.GetNumberOfCells(),
            "grid_cells": int(_field(grid, "GridCells")),
            "cell_size": _field(grid, "CellSize"),
            "grid_attempts": int(_field(grid, "GridAttempts")),
            "min_scaled_jacobian": _field(grid, "MinScaledJacobian"),
            "mean_scaled_jacobian": _field(grid, "MeanScaledJacobian"),
            "inverted": int(_field(grid, "NumberOfInvertedCells")),
            "hausdorff": _field(grid, "HausdorffDistance"),
            "hausdorff_relative": _field(grid, "RelativeHausdorffDistance"),
            "mean_distance": _field(grid, "MeanDistance"),
            "mean_distance_relative": _field(grid, "RelativeMeanDistance"),
            "crease_deviation": _field(grid, "CreaseDeviation"),
            "crease_deviation_relative": _field(grid, "RelativeCreaseDeviation"),
            "step_seconds": _values(grid, "Seconds", HEX_STEPS),
            "smoothing_seconds": _values(grid, "SmoothingSeconds", SMOOTHING_STEPS),
        }
        if surface_distance is not None:
            surface_distance.DeepCopy(mesher.GetOutputDataObject(2))
        report["status"] = "ok"
    except StageError as error:
        report["error"] = str(error)
        grid = None
    report["total_seconds"] = time.perf_counter() - started
    return grid, report
