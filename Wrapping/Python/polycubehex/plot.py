"""A hex mesh's quality as a picture: histograms of the scaled Jacobian and of the surface distance (matplotlib)."""
import os

import numpy

from vtkmodules.util.numpy_support import vtk_to_numpy

PLOT_EXTENSIONS = (".png", ".svg", ".pdf")


def _histogram(axes, values, bins, value_range, colour, label, unit="", legend="upper left"):
    counts, edges, _ = axes.hist(values, bins=bins, range=value_range, color=colour, edgecolor="white", linewidth=0.3)
    low, mean, high = float(values.min()), float(values.mean()), float(values.max())
    for value, style, name in ((low, ":", "min"), (mean, "--", "mean"), (high, "-.", "max")):
        axes.axvline(value, color="black", linestyle=style, linewidth=1, label=f"{name} {value:.3g}{unit}")
    axes.set_xlabel(label)
    axes.legend(loc=legend, fontsize="small", frameon=False)
    return counts, edges


def plot_quality(path, grid, distances=None, title=None):
    """Writes histograms of a hex mesh's cell data ScaledJacobian and, when `distances` (the input surface with point
    data SurfaceDistance, as mesh_surface gives it) is given, of each input point's distance to the hex mesh's
    boundary in % of the input's bounding-box diagonal. The format follows the extension (.png, .svg or .pdf).
    Returns {"scaled_jacobian": (counts, edges)[, "surface_distance": (counts, edges)]}."""
    import matplotlib  # Debian's python3-matplotlib; imported here, so that only --plot needs it
    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    jacobians = vtk_to_numpy(grid.GetCellData().GetArray("ScaledJacobian"))
    panels = 1 if distances is None else 2
    figure = Figure(figsize=(6 * panels, 4), dpi=100, layout="constrained")
    axes = figure.subplots(1, panels, squeeze=False)[0]
    histograms = {"scaled_jacobian": _histogram(axes[0], jacobians, 50, (min(0.0, float(jacobians.min())), 1.0),
                                                "#3b75af", "scaled Jacobian (1: a cube)")}
    axes[0].set_ylabel("hexes")
    axes[0].set_title(f"{len(jacobians)} hexes, {int(numpy.count_nonzero(jacobians <= 0))} inverted")
    if distances is not None:
        relative = 100 * vtk_to_numpy(distances.GetPointData().GetArray("SurfaceDistance")) / distances.GetLength()
        histograms["surface_distance"] = _histogram(axes[1], relative, 50, (0.0, max(float(relative.max()), 1e-12)),
                                                    "#c15a3a", "distance to the hex boundary (% of the diagonal)",
                                                    "%", legend="upper right")
        axes[1].set_ylabel("input points")
        axes[1].set_yscale("log")
        axes[1].set_title(f"{len(relative)} input points")
    if title:
        figure.suptitle(title)
    figure.savefig(path, format=os.path.splitext(path)[1][1:].lower())
    return histograms
