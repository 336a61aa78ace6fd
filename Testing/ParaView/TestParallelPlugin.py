"""pvbatch on one or several MPI ranks: Curve Skeleton, gHBECVT Polycube (the skeleton connected) and Polycube Hex
Mesher on a Data model give the serial run's hex mesh, bit for bit, whether the surface is read on rank 0 or
distributed over the ranks.

Usage:
  pvbatch TestParallelPlugin.py PLUGIN MODEL RESULT.json serial            # writes the serial run's figures
  mpiexec -n 2 pvbatch TestParallelPlugin.py PLUGIN MODEL RESULT.json rank0        # compares with them
  mpiexec -n 2 pvbatch TestParallelPlugin.py PLUGIN MODEL RESULT.json distributed  # idem

rank0: the .vtp file (one piece) is read on rank 0, rank 1 gets an empty piece. distributed: the surface gets
global ids (Generate Global Ids), is split over the ranks by Redistribute DataSet and turned back into triangles
by Extract Surface, so that each rank holds about half of it. The filters gather it on rank 0 (Filters/
vtkPolycubeHexParallel.h); every rank's filters must run without an error (ctest fails on one)."""
import hashlib
import json
import sys

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy

from plugin_testing import check

plugin, model, result_path, mode = sys.argv[1:5]
LoadPlugin(plugin, remote=False, ns=globals())
controller = servermanager.vtkProcessModule.GetProcessModule().GetGlobalController()
ranks = controller.GetNumberOfProcesses() if controller else 1
check(ranks == (1 if mode == "serial" else 2), f"{mode} run on {ranks} ranks")

surface = XMLPolyDataReader(FileName=[model])
if mode == "distributed":
    surface = ExtractSurface(Input=RedistributeDataSet(Input=GenerateGlobalIds(Input=surface)))
    surface.UpdatePipeline()
    total = surface.GetDataInformation().GetNumberOfCells()
    pieces = [servermanager.Fetch(surface, rank).GetNumberOfCells() for rank in range(ranks)]
    check(all(0 < piece < total for piece in pieces), f"each rank holds part of the surface: {pieces} of {total}")
skeleton = CurveSkeleton(Input=surface)
polycube = gHBECVTPolycube(Input=OutputPort(skeleton, 1), Skeleton=OutputPort(skeleton, 0))
mesher = PolycubeHexMesher(Input=OutputPort(polycube, 0))
mesher.UpdatePipeline()
mesh = servermanager.Fetch(mesher, 0, idx=0)  # rank 0's output: the whole mesh
for rank in range(1, ranks):
    check(servermanager.Fetch(mesher, rank, idx=0).GetNumberOfCells() == 0, f"rank {rank}'s output is empty")

jacobians = vtk_to_numpy(mesh.GetCellData().GetArray("ScaledJacobian"))
figures = {
    "hexes": mesh.GetNumberOfCells(),
    "points": mesh.GetNumberOfPoints(),
    "min_scaled_jacobian": float(jacobians.min()),
    "mean_scaled_jacobian": float(jacobians.mean()),
    # the whole mesh, bit for bit: coordinates, connectivity and qualities
    "sha1": hashlib.sha1(vtk_to_numpy(mesh.GetPoints().GetData()).tobytes() +
                         vtk_to_numpy(mesh.GetCells().GetConnectivityArray()).tobytes() +
                         jacobians.tobytes()).hexdigest(),
}
check(figures["hexes"] > 0, "a hex mesh")
if mode == "serial":
    with open(result_path, "w", encoding="utf-8") as f:
        json.dump(figures, f)
else:
    with open(result_path, encoding="utf-8") as f:
        serial = json.load(f)
    check(figures == serial, f"{mode} on {ranks} ranks: {figures}, serial: {serial}")
print(f"TestParallelPlugin {mode}: {figures['hexes']} hexes, min {figures['min_scaled_jacobian']:.3f}, "
      f"the serial mesh bit for bit" if mode != "serial" else f"TestParallelPlugin serial: {figures}")
