"""Client-server ParaView: a 2-rank pvserver on localhost, a pvpython client that connects, loads the plugin on
both sides and meshes a Data model; the mesh is the serial run's (TestParallelPlugin.py serial), bit for bit.

Usage: pvpython --force-offscreen-rendering TestClientServerPlugin.py PLUGIN MODEL SERIAL.json MPIEXEC PVSERVER"""
import os
import sys

# pvpython puts the system's packages first, where python3-vtk9's vtkmodules (VTK 9.1) would shadow ParaView's.
sys.path[:0] = [path for path in os.environ.get("PYTHONPATH", "").split(os.pathsep) if path]

import hashlib  # noqa: E402
import json  # noqa: E402
import socket  # noqa: E402
import subprocess  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402

from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: F401,F403,E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

from plugin_testing import check  # noqa: E402

plugin, model, serial_path, mpiexec, pvserver = sys.argv[1:6]


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


port = free_port()
# Its output goes to a file, read while it starts (through a pipe it would come only at its exit).
log = tempfile.NamedTemporaryFile("w+", prefix="pvserver_", suffix=".log")
# pvpython runs as an MPI singleton: its Open MPI variables would make the server's mpiexec a nested launch.
environment = {name: value for name, value in os.environ.items()
               if not name.startswith(("OMPI_", "PMIX_")) or name.startswith("OMPI_ALLOW_RUN_AS_ROOT")}
server = subprocess.Popen([mpiexec, "-n", "2", pvserver, f"--server-port={port}", "--force-offscreen-rendering"],
                          stdout=log, stderr=subprocess.STDOUT, env=environment)


def wait_until_accepting(seconds):
    for _ in range(int(seconds / 0.25)):
        log.seek(0)
        if "Accepting connection" in log.read() or server.poll() is not None:
            break
        time.sleep(0.25)
    log.seek(0)
    text = log.read()
    return "Accepting connection" in text, text


try:
    accepting, text = wait_until_accepting(120)
    check(accepting, f"pvserver did not start: {text}")
    Connect("localhost", port)
    LoadPlugin(plugin, remote=False, ns=globals())
    LoadPlugin(plugin, remote=True, ns=globals())
    surface = XMLPolyDataReader(FileName=[model])
    skeleton = CurveSkeleton(Input=surface)
    polycube = gHBECVTPolycube(Input=OutputPort(skeleton, 1), Skeleton=OutputPort(skeleton, 0))
    mesher = PolycubeHexMesher(Input=OutputPort(polycube, 0))
    mesher.UpdatePipeline()
    check(mesher.GetDataInformation().GetNumberOfCells() > 0, "the server made hexes")
    mesh = servermanager.Fetch(mesher, 0, idx=0)
    jacobians = vtk_to_numpy(mesh.GetCellData().GetArray("ScaledJacobian"))
    sha1 = hashlib.sha1(vtk_to_numpy(mesh.GetPoints().GetData()).tobytes() +
                        vtk_to_numpy(mesh.GetCells().GetConnectivityArray()).tobytes() + jacobians.tobytes())
    with open(serial_path, encoding="utf-8") as f:
        serial = json.load(f)
    check(mesh.GetNumberOfCells() == serial["hexes"], f"{mesh.GetNumberOfCells()} hexes, serial {serial['hexes']}")
    check(sha1.hexdigest() == serial["sha1"], "the 2-rank server's mesh is the serial one bit for bit")
    Disconnect()
    print(f"TestClientServerPlugin: {mesh.GetNumberOfCells()} hexes from a 2-rank pvserver, the serial mesh")
finally:
    for stop in (lambda: None, server.terminate, server.kill):  # after the client has disconnected
        stop()
        try:
            server.wait(5)
            break
        except subprocess.TimeoutExpired:
            continue
