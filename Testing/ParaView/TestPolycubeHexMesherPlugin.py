"""pvbatch: the four filters as one ParaView pipeline on the L-block (SLO Segmentation, Curve Skeleton,
gHBECVT Polycube with the skeleton connected, Polycube Hex Mesher): an all-hex mesh without inverted hexes,
scaled Jacobian at least 0.5, coloured by ScaledJacobian; documented properties; a non-polycube refused.

Usage: pvbatch TestPolycubeHexMesherPlugin.py PLUGIN DATA_DIR"""
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

from plugin_testing import check, check_proxy_definition, expect_error

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())
check_proxy_definition("PolycubeHexPolycubeHexMesher")

reader = XMLPolyDataReader(FileName=[data + "/l_block.vtp"])
segmentation = SLOSegmentation(Input=reader)
skeleton = CurveSkeleton(Input=segmentation)
polycube = gHBECVTPolycube(Input=OutputPort(skeleton, 1), Skeleton=OutputPort(skeleton, 0))
mesher = PolycubeHexMesher(Input=OutputPort(polycube, 0))
mesher.UpdatePipeline()
mesh = servermanager.Fetch(mesher, idx=0)
parametric = servermanager.Fetch(mesher, idx=1)
field = mesh.GetFieldData()
check(mesh.GetNumberOfCells() > 0, "hexes")
check(all(mesh.GetCellType(c) == 12 for c in range(mesh.GetNumberOfCells())), "VTK_HEXAHEDRON cells only")
check(field.GetArray("NumberOfInvertedCells").GetValue(0) == 0, "no inverted hex")
minimum = field.GetArray("MinScaledJacobian").GetValue(0)
check(minimum >= 0.5, f"min scaled Jacobian {minimum}")
check(field.GetArray("RelativeHausdorffDistance").GetValue(0) <= 0.01, "Hausdorff within 1% of the diagonal")
check(parametric.GetNumberOfCells() == mesh.GetNumberOfCells(), "the parametric mesh has the same hexes")
check(mesh.GetPointData().GetArray("ParametricCoordinates") is not None, "ParametricCoordinates")
display = Show(OutputPort(mesher, 0))
check(list(display.ColorArrayName) == ["CELLS", "ScaledJacobian"], f"coloured by {list(display.ColorArrayName)}")
check(display.Representation == "Surface With Edges", f"representation {display.Representation}")

# A surface that is no polycube is an error (an invalid polycube too: Filters.TestPolycubeHexMesher).
expect_error(PolycubeHexMesher(Input=Sphere()), "connect output 0 of vtkGHBECVTPolycube", (0, 1))
print("TestPolycubeHexMesherPlugin: all checks passed")
