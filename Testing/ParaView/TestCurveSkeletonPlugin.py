"""pvbatch: load the PolycubeHex plugin, apply Curve Skeleton to a Data model, check both outputs, the menu
category and the documentation of every property, and that bad input gives an empty output, not a crash.

Usage: pvbatch TestCurveSkeletonPlugin.py PLUGIN DATA_DIR  (fails by raising, passes by falling off the end:
sys.exit in pvbatch turns into an X error)."""
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())


def check(condition, message):
    if not condition:
        raise AssertionError(message)


prototype = servermanager.ProxyManager().GetPrototypeProxy("filters", "PolycubeHexCurveSkeleton")
check(prototype is not None, "the plugin did not register the Curve Skeleton proxy")
hints = prototype.GetHints()
menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
check(menu is not None and menu.GetAttribute("category") == "Polycube", "not in the Polycube menu")
iterator = prototype.NewPropertyIterator()
iterator.Begin()
undocumented = []
while not iterator.IsAtEnd():
    prop = iterator.GetProperty()
    documentation = prop.GetDocumentation()
    if documentation is None or not documentation.GetDescription().strip():
        undocumented.append(iterator.GetKey())
    iterator.Next()
check(not undocumented, f"properties without documentation: {undocumented}")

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

# Bad input gives an error naming the defect and empty outputs, and pvbatch goes on. The filter runs in this
# process (builtin session): observe its errors there.
def expect_error(source, text):
    bad = CurveSkeleton(Input=source)
    errors = []

    @calldata_type(VTK_STRING)
    def on_error(caller, event, message):
        errors.append(message)

    bad.GetClientSideObject().AddObserver(vtkCommand.ErrorEvent, on_error)
    bad.UpdatePipeline()
    check(any(text in e for e in errors), f"expected an error with '{text}', got: {errors}")
    check(servermanager.Fetch(bad, idx=0).GetNumberOfPoints() == 0, f"{text}: a skeleton was produced")
    check(servermanager.Fetch(bad, idx=1).GetNumberOfPoints() == 0, f"{text}: a surface was produced")


expect_error(Plane(XResolution=4, YResolution=4), "the surface is open: 16 boundary edges")
expect_error(AppendGeometry(Input=[Sphere(), Sphere(Center=[3, 0, 0])]), "the surface has 2 connected components")
expect_error(Line(), "1 cell is not a surface cell")
print("TestCurveSkeletonPlugin: all checks passed")
