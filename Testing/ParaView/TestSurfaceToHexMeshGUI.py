"""The ParaView GUI (the Qt client, under the tests' X server): the plugin loads and Surface To Hex Mesh runs there
as in pvbatch. Driver, run by /usr/bin/python3: starts `paraview --script=` with the script below, waits for the
result it writes, and ends the GUI (which does not exit by itself after a script).

Usage: python3 TestSurfaceToHexMeshGUI.py PARAVIEW PLUGIN DATA_DIR TEMP_DIR"""
import json
import os
import subprocess
import sys
import time

GUI_SCRIPT = '''
import json, os, traceback
try:
    from paraview.simple import *
    from paraview import servermanager
    LoadPlugin({plugin!r}, remote=False, ns=globals())
    reader = XMLPolyDataReader(FileName=[{model!r}])
    one_step = SurfaceToHexMesh(Input=reader)
    display = Show(one_step)
    Render()
    mesh = servermanager.Fetch(one_step)
    SaveScreenshot({picture!r}, GetActiveView(), ImageResolution=[600, 400])
    got = {{"cells": mesh.GetNumberOfCells(),
           "inverted": int(mesh.GetFieldData().GetArray("NumberOfInvertedCells").GetValue(0)),
           "coloured by ScaledJacobian": [str(name) for name in display.ColorArrayName] == ["CELLS", "ScaledJacobian"],
           "surface with edges": display.Representation == "Surface With Edges"}}
except Exception:
    got = {{"error": traceback.format_exc()}}
with open({result!r} + ".part", "w") as f:
    json.dump(got, f)
os.rename({result!r} + ".part", {result!r})  # whole, or not there
'''

paraview, plugin, data, temporary = sys.argv[1:5]
result = os.path.join(temporary, "TestSurfaceToHexMeshGUI.json")
script = os.path.join(temporary, "TestSurfaceToHexMeshGUI_script.py")
if os.path.exists(result):
    os.remove(result)
with open(script, "w", encoding="utf-8") as f:
    f.write(GUI_SCRIPT.format(plugin=plugin, model=os.path.join(data, "eared_sphere.vtp"), result=result,
                              picture=os.path.join(temporary, "TestSurfaceToHexMeshGUI.png")))
gui = subprocess.Popen([paraview, f"--script={script}"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
deadline = time.monotonic() + 240
while not os.path.exists(result) and gui.poll() is None and time.monotonic() < deadline:
    time.sleep(1)
gui.kill()
output = gui.communicate()[0]
if not os.path.exists(result):
    raise AssertionError(f"the GUI wrote no result (exit {gui.returncode}):\n{output[-3000:]}")
with open(result, encoding="utf-8") as f:
    got = json.load(f)
if "error" in got or not (got["cells"] > 0 and got["inverted"] == 0 and got["coloured by ScaledJacobian"] and
                          got["surface with edges"]):
    raise AssertionError(f"unexpected result in the GUI: {got}")
print(f"TestSurfaceToHexMeshGUI: {got['cells']} hexes in the GUI, none inverted, coloured by ScaledJacobian")
