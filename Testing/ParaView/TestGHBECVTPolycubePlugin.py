"""pvbatch: gHBECVT Polycube from the plugin: the parabola becomes one box (6 charts, 8 corners, valid),
labels coloured by PolycubeLabel, both outputs present, documented properties, and clear errors.

Usage: pvbatch TestGHBECVTPolycubePlugin.py PLUGIN DATA_DIR"""
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

from plugin_testing import check, check_proxy_definition, expect_error

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())
check_proxy_definition("PolycubeHexGHBECVTPolycube")

reader = XMLPolyDataReader(FileName=[data + "/parabola.vtp"])
polycube = gHBECVTPolycube(Input=reader)
polycube.UpdatePipeline()
labeled = servermanager.Fetch(polycube, idx=0)
surface = servermanager.Fetch(polycube, idx=1)
field = labeled.GetFieldData()
check(polycube.SearchReach == 1, f"SearchReach = {polycube.SearchReach}, expected 1 by default")
check(polycube.SmoothingIterations == 0, f"SmoothingIterations = {polycube.SmoothingIterations}, expected 0 by default")
check(polycube.MaximumRingArea == 0.1, f"MaximumRingArea = {polycube.MaximumRingArea}, expected 0.1 by default")
for name, expected in (("NumberOfCharts", 6), ("NumberOfCorners", 8), ("PolycubeValid", 1), ("FlippedTriangles", 0),
                       ("SearchReach", 1), ("SmoothingIterations", 0), ("RefinementRounds", 0)):
    value = field.GetArray(name).GetValue(0)
    check(value == expected, f"{name} = {value}, expected {expected}")
check(surface.GetNumberOfPoints() == labeled.GetNumberOfPoints(), "the polycube has the surface's vertices")
check(surface.GetCellData().GetArray("PolycubeLabel") is not None, "the polycube carries the labels")
check(labeled.GetPointData().GetArray("PolycubeCoordinates").GetNumberOfComponents() == 3, "PolycubeCoordinates")
display = Show(OutputPort(polycube, 0))
check(list(display.ColorArrayName) == ["CELLS", "PolycubeLabel"], f"coloured by {list(display.ColorArrayName)}")

# The same with an explicit Curve Skeleton.
skeleton = CurveSkeleton(Input=reader)
explicit = gHBECVTPolycube(Input=OutputPort(skeleton, 1), Skeleton=OutputPort(skeleton, 0))
explicit.UpdatePipeline()
check(servermanager.Fetch(explicit, idx=0).GetFieldData().GetArray("NumberOfCorners").GetValue(0) == 8,
      "explicit skeleton: 8 corners")

expect_error(gHBECVTPolycube(Input=reader, Skeleton=Sphere()), "Input port 1 is not a curve skeleton", (0, 1))
expect_error(gHBECVTPolycube(Input=Plane()), "the surface is open", (0, 1))
print("TestGHBECVTPolycubePlugin: all checks passed")
