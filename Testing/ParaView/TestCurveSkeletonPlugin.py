"""pvbatch: load the PolycubeHex plugin, apply Curve Skeleton to a Data model, check both outputs, the menu
category and the documentation of every property, and that bad input gives an empty output, not a crash.

Usage: pvbatch TestCurveSkeletonPlugin.py PLUGIN DATA_DIR  (fails by raising, passes by falling off the end:
sys.exit in pvbatch turns into an X error)."""
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

from plugin_testing import check, check_proxy_definition, expect_error

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())
check_proxy_definition("PolycubeHexCurveSkeleton")
reader = XMLPolyDataReader(FileName=[data + "/t_junction.vtp"])
skeleton = CurveSkeleton(Input=reader)
skeleton.UpdatePipeline()
graph = servermanager.Fetch(skeleton, idx=0)
surface = servermanager.Fetch(skeleton, idx=1)
check(graph.GetNumberOfPoints() > 10, f"skeleton has {graph.GetNumberOfPoints()} points")
names = [graph.GetPointData().GetArrayName(i) for i in range(graph.GetPointData().GetNumberOfArrays())]
for name in ("Radius", "Degree", "Tangent", "FrameU", "FrameV"):
    check(name in names, f"skeleton point array {name} missing: {names}")
degree = graph.GetPointData().GetArray("Degree")
degrees = [int(degree.GetValue(i)) for i in range(graph.GetNumberOfPoints())]
check(degrees.count(3) == 1 and degrees.count(1) == 3, f"T junction: degrees {sorted(set(degrees))}")
check(graph.GetFieldData().GetArray("NumberOfCycles").GetValue(0) == 0, "a T has no cycle")
ids = surface.GetPointData().GetArray("SkeletonPointId")
check(ids is not None and ids.GetNumberOfTuples() == surface.GetNumberOfPoints(), "SkeletonPointId on points")
low, high = ids.GetRange()
check(low >= 0 and high < graph.GetNumberOfPoints(), f"SkeletonPointId range {low}..{high}")
check(surface.GetCellData().GetArray("SkeletonPointId") is not None, "SkeletonPointId on cells")

# Bad input: an error naming the defect, empty outputs, and pvbatch goes on.
expect_error(CurveSkeleton(Input=Plane(XResolution=4, YResolution=4)), "the surface is open: 16 boundary edges", (0, 1))
expect_error(CurveSkeleton(Input=AppendGeometry(Input=[Sphere(), Sphere(Center=[3, 0, 0])])),
             "the surface has 2 connected components", (0, 1))
expect_error(CurveSkeleton(Input=Line()), "1 cell is not a surface cell", (0, 1))
print("TestCurveSkeletonPlugin: all checks passed")
