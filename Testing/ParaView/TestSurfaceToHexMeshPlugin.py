"""pvbatch: the one-step filter Surface To Hex Mesh on the eared sphere gives the mesh of the four-filter pipeline
(Curve Skeleton, gHBECVT Polycube, Polycube Hex Mesher) bit for bit, with the polycube's figures and the surface
distance; its properties are documented and in the Polycube menu; an open surface is an error naming the stage;
the mesh coloured by ScaledJacobian is compared with Testing/Baseline/TestSurfaceToHexMeshPlugin.png by vtkTesting.

Usage: pvbatch TestSurfaceToHexMeshPlugin.py PLUGIN DATA_DIR BASELINE TEMP_DIR"""
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy

from plugin_testing import check, check_image, check_proxy_definition, expect_error, image_view

plugin, data, baseline, temporary = sys.argv[1:5]
LoadPlugin(plugin, remote=False, ns=globals())
check_proxy_definition("PolycubeHexSurfaceToHexMesh")

reader = XMLPolyDataReader(FileName=[data + "/eared_sphere.vtp"])
one_step = SurfaceToHexMesh(Input=reader)
one_step.UpdatePipeline()
mesh = servermanager.Fetch(one_step, idx=0)
distances = servermanager.Fetch(one_step, idx=1)
field = mesh.GetFieldData()
check(mesh.GetNumberOfCells() > 0 and all(mesh.GetCellType(c) == 12 for c in range(mesh.GetNumberOfCells())),
      "hexahedra only")
check(field.GetArray("NumberOfInvertedCells").GetValue(0) == 0, "no inverted hex")
check(field.GetArray("UsedCurveSkeleton").GetValue(0) == 1, "the skeleton's frames")
check(field.GetArray("NumberOfArms").GetValue(0) == 2, "the two ears are arms")
check(field.GetArray("UsedPreSegmentation").GetValue(0) == 0, "valid without pre-segmentation (Auto)")
check(field.GetArray("StageSeconds").GetNumberOfTuples() == 4, "seconds of the four stages")
check(distances.GetPointData().GetArray("SurfaceDistance") is not None, "SurfaceDistance on the input")
check(distances.GetNumberOfPoints() > 0, "the surface distance output")

# The same mesh as the stage filters chained by hand.
skeleton = CurveSkeleton(Input=reader)
polycube = gHBECVTPolycube(Input=OutputPort(skeleton, 1), Skeleton=OutputPort(skeleton, 0))
mesher = PolycubeHexMesher(Input=OutputPort(polycube, 0))
mesher.UpdatePipeline()
chained = servermanager.Fetch(mesher, idx=0)
check((vtk_to_numpy(chained.GetPoints().GetData()) == vtk_to_numpy(mesh.GetPoints().GetData())).all(),
      "the four-filter pipeline's points")
check((vtk_to_numpy(chained.GetCells().GetConnectivityArray()) ==
       vtk_to_numpy(mesh.GetCells().GetConnectivityArray())).all(), "the four-filter pipeline's hexes")

# An open surface: the skeleton stage says why, and both outputs are empty.
expect_error(SurfaceToHexMesh(Input=Plane()), "skeleton: The input is not a closed", (0, 1))

view = image_view()
display = Show(OutputPort(one_step, 0), view)
check(list(display.ColorArrayName) == ["CELLS", "ScaledJacobian"], f"coloured by {list(display.ColorArrayName)}")
check(display.Representation == "Surface With Edges", f"representation {display.Representation}")
lut = GetColorTransferFunction("ScaledJacobian")
lut.ApplyPreset("Cool to Warm", True)
lut.RescaleTransferFunction(0.0, 1.0)
display.SetScalarBarVisibility(view, False)
display.EdgeColor = [0.25, 0.25, 0.25]
Render(view)  # paraview.simple resets the camera at a view's first render: the camera is set after it
bounds = mesh.GetBounds()
center = [0.5 * (bounds[2 * k] + bounds[2 * k + 1]) for k in range(3)]
diagonal = sum((bounds[2 * k + 1] - bounds[2 * k]) ** 2 for k in range(3)) ** 0.5
view.CameraFocalPoint = center
view.CameraPosition = [c + 2.0 * diagonal * d for c, d in zip(center, (0.5, 0.45, 0.74))]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 30.0
Render(view)

check_image(view, "TestSurfaceToHexMeshPlugin", baseline, temporary)
print("TestSurfaceToHexMeshPlugin: all checks passed, image matches the baseline")
