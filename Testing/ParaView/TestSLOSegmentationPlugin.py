"""pvbatch: SLO Segmentation from the plugin on a Data model: three connected parts of the T, coloured by
SegmentId when shown, documented properties, and errors for bad parameters and bad input.

Usage: pvbatch TestSLOSegmentationPlugin.py PLUGIN DATA_DIR"""
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

from plugin_testing import check, check_proxy_definition, expect_error

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())
check_proxy_definition("PolycubeHexSLOSegmentation")

reader = XMLPolyDataReader(FileName=[data + "/t_junction.vtp"])
segmentation = SLOSegmentation(Input=reader, NumberOfSegments=3)
segmentation.UpdatePipeline()
surface = servermanager.Fetch(segmentation)
ids = surface.GetPointData().GetArray("SegmentId")
check(ids is not None, "SegmentId missing")
check(sorted(set(int(ids.GetValue(i)) for i in range(ids.GetNumberOfTuples()))) == [0, 1, 2], "three segments")
check(surface.GetCellData().GetArray("SegmentId") is not None, "cell SegmentId missing")
check(surface.GetPointData().GetArray("SLOModes").GetNumberOfComponents() == 3, "SLOModes has p components")
check(surface.GetFieldData().GetArray("SLOEigenvalues").GetNumberOfTuples() == 3, "three eigenvalues")

display = Show(segmentation)
check(list(display.ColorArrayName) == ["POINTS", "SegmentId"], f"coloured by {list(display.ColorArrayName)}")

expect_error(SLOSegmentation(Input=reader, NumberOfSegments=100000), "is larger than the number of vertices")
expect_error(SLOSegmentation(Input=reader, Eta=-1.0), "Eta must be >= 0")
expect_error(SLOSegmentation(Input=Plane()), "the surface is open")
print("TestSLOSegmentationPlugin: all checks passed")
