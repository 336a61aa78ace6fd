"""pvbatch image regression: the y_tubes surface (translucent) with its skeleton as tubes, from ParaView,
compared with Testing/Baseline/TestCurveSkeletonPluginImage.png by vtkTesting.

Usage: pvbatch TestCurveSkeletonPluginImage.py PLUGIN DATA_DIR BASELINE TEMP_DIR"""
import sys

from paraview.simple import *  # noqa: F401,F403

from plugin_testing import check_image, image_view

plugin, data, baseline, temporary = sys.argv[1:5]
LoadPlugin(plugin, remote=False, ns=globals())

reader = XMLPolyDataReader(FileName=[data + "/y_tubes.vtp"])
skeleton = CurveSkeleton(Input=reader)
tubes = Tube(Input=OutputPort(skeleton, 0), Radius=0.02, NumberofSides=12)

view = image_view()
surface_display = Show(OutputPort(skeleton, 1), view)
ColorBy(surface_display, ("POINTS", None))
surface_display.DiffuseColor = [0.6, 0.7, 0.9]
surface_display.AmbientColor = [0.6, 0.7, 0.9]
surface_display.Opacity = 0.3
tube_display = Show(tubes, view)
ColorBy(tube_display, ("POINTS", None))
tube_display.DiffuseColor = [0.85, 0.15, 0.1]
tube_display.AmbientColor = [0.85, 0.15, 0.1]
view.CameraPosition = [0.0, 0.2, 6.0]
view.CameraFocalPoint = [0.0, 0.2, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.ResetCamera()
Render(view)

check_image(view, "TestCurveSkeletonPluginImage", baseline, temporary)
print("TestCurveSkeletonPluginImage: image matches the baseline")
