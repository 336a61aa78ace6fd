"""Finite-element formats, checked by their real clients: every format the command writes is read back (meshio;
vtkExodusIIReader for Exodus II) and compared with the mesh in memory (hexes, points, scaled Jacobians, boundary
set); Gmsh checks the .msh files; CalculiX solves the .inp. Run with /usr/bin/python3 and PYTHONPATH set to the
build tree's dist-packages (ctest does both). Gmsh and CalculiX tests are skipped, saying so, without gmsh or ccx
(./setup.sh installs both).

The CalculiX case with a closed-form answer is the patch test of uniaxial tension: a box fixed in x on one end
face and pulled by a pressure on the other (through the boundary set's faces there) is in uniform stress p, with
u = (p x / E, -nu p y / E, -nu p z / E), which trilinear hexes reproduce exactly on any valid mesh whose end and
side faces are flat."""
import os
import re
import shutil
import subprocess
import tempfile
import unittest

import meshio
import numpy

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkDataObjectTreeIterator, vtkUnstructuredGrid
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkIOExodus import vtkExodusIIReader

import polycubehex
from polycubehex.femesh import ABAQUS_FACE, HEX_FACES, boundary_faces
from polycubehex.filecheck import SurfaceFileError
from polycubehex.io import read_surface, write_mesh

DATA = os.environ.get("POLYCUBEHEX_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
COMMAND = os.environ.get("POLYCUBEHEX_COMMAND", "polycubehex")

# Abaqus' C3D8 faces by label, 0-based nodes (S1 = nodes 1 2 3 4, ...), from the Abaqus/CalculiX manuals.
C3D8_FACES = {1: (0, 1, 2, 3), 2: (4, 7, 6, 5), 3: (0, 4, 5, 1), 4: (1, 5, 6, 2), 5: (2, 6, 7, 3), 6: (3, 7, 4, 0)}


def mesh_of(model, cell_size=0.03):
    grid, report = polycubehex.mesh_surface(read_surface(os.path.join(DATA, model)), cell_size=cell_size)
    assert report["status"] == "ok", report["error"]
    return grid


def arrays(grid):
    points = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    hexes = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 8)
    return points, hexes, vtk_to_numpy(grid.GetCellData().GetArray("ScaledJacobian"))


def vtk_boundary(grid):
    """The mesh's boundary quads (as sorted node tuples) by VTK's own surface filter."""
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputData(grid)
    surface.PassThroughPointIdsOn()
    surface.Update()
    ids = vtk_to_numpy(surface.GetOutput().GetPointData().GetArray("vtkOriginalPointIds"))
    quads = vtk_to_numpy(surface.GetOutput().GetPolys().GetConnectivityArray()).reshape(-1, 4)
    return {tuple(sorted(q)) for q in ids[quads]}


def block(mesh, cell_type):
    blocks = [b.data for b in mesh.cells if b.type == cell_type]
    return numpy.concatenate(blocks) if blocks else numpy.zeros((0, 8), dtype=int)


def block_data(mesh, name, cell_type):
    return numpy.concatenate([d for d, b in zip(mesh.cell_data[name], mesh.cells) if b.type == cell_type])


class BoundaryFaces(unittest.TestCase):
    def test_two_hexes(self):
        # Two unit cubes side by side: 10 boundary faces, each listed outward, and the shared face left out.
        hexes = numpy.array([[0, 1, 2, 3, 4, 5, 6, 7], [1, 8, 9, 2, 5, 10, 11, 6]])
        points = numpy.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1],
                              [2, 0, 0], [2, 1, 0], [2, 0, 1], [2, 1, 1]], dtype=float)
        cells, faces = boundary_faces(hexes)
        self.assertEqual(len(cells), 10)
        self.assertNotIn((0, 1), list(zip(cells, faces)))  # hex 0's +x face is hex 1's -x face
        for cell, face in zip(cells, faces):
            quad = points[hexes[cell][HEX_FACES[face]]]
            normal = numpy.cross(quad[1] - quad[0], quad[3] - quad[0])
            self.assertGreater(numpy.dot(normal, quad.mean(axis=0) - points[hexes[cell]].mean(axis=0)), 0)

    def test_face_tables_agree(self):
        # The same face in VTK's order and in C3D8's is the same set of nodes; VTK lists it outward, the Abaqus
        # manual inward (the same cycle reversed).
        for face, nodes in enumerate(HEX_FACES):
            inward = C3D8_FACES[ABAQUS_FACE[face]][::-1]
            self.assertIn(tuple(nodes), [tuple(inward[k:] + inward[:k]) for k in range(4)])


class NotAHexMesh(unittest.TestCase):
    def test_refused_with_the_reason(self):
        # A grid of tetrahedra, or none at all, is a named error for every finite-element format, and no file.
        tetrahedra = vtkUnstructuredGrid()
        points = vtkPoints()
        for p in ((0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)):
            points.InsertNextPoint(p)
        tetrahedra.SetPoints(points)
        tetrahedra.InsertNextCell(VTK_TETRA, 4, [0, 1, 2, 3])
        with tempfile.TemporaryDirectory() as folder:
            for grid, reason in ((tetrahedra, "cells other than hexahedra"), (vtkUnstructuredGrid(), "no cells")):
                for extension in (".inp", ".msh", ".bdf", ".mesh", ".e"):
                    path = os.path.join(folder, "m" + extension)
                    with self.subTest(extension=extension, reason=reason):
                        with self.assertRaises(SurfaceFileError) as raised:
                            write_mesh(grid, path)
                        self.assertIn(reason, str(raised.exception))
                        self.assertFalse(os.path.exists(path))


class Formats(unittest.TestCase):
    """Every format from the eared sphere's mesh (curved, with two ears), read back and compared."""

    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        cls.grid = mesh_of("eared_sphere.vtp")
        cls.points, cls.hexes, cls.jacobians = arrays(cls.grid)
        cls.boundary = vtk_boundary(cls.grid)
        cls.boundary_nodes = numpy.unique(numpy.array(sorted(cls.boundary)))

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def written(self, name, **options):
        path = os.path.join(self.folder.name, name)
        write_mesh(self.grid, path, **options)
        return path

    def assert_same_hexes(self, mesh, digits, order=None):
        """The read mesh's points (the file's points `order`, when it groups them) and hexes are the mesh's."""
        order = numpy.arange(len(self.points)) if order is None else order
        numpy.testing.assert_allclose(mesh.points, self.points[order], rtol=0, atol=10.0 ** -digits)
        numpy.testing.assert_array_equal(order[block(mesh, "hexahedron")], self.hexes)  # VTK's node order

    def assert_boundary_quads(self, mesh):
        quads = block(mesh, "quad")
        self.assertEqual({tuple(sorted(q)) for q in quads}, self.boundary)
        self.assertEqual(len(quads), len(self.boundary))

    def test_abaqus(self):
        path = self.written("mesh.inp")
        with open(path, encoding="ascii") as f:
            text = f.read()
        self.assertIn("*ELEMENT, TYPE=C3D8\n", text)
        nodes = text[text.index("*NODE\n") + 6:text.index("*ELEMENT")].splitlines()
        self.assertEqual(len(nodes), len(self.points))
        self.assertTrue(all(len(field.strip()) <= 20 for line in nodes for field in line.split(",")))  # CalculiX
        mesh = meshio.read(path)
        self.assert_same_hexes(mesh, 12)
        self.assertEqual(sorted(numpy.concatenate(mesh.cell_sets["VOLUME"])), list(range(len(self.hexes))))
        numpy.testing.assert_array_equal(numpy.sort(mesh.point_sets["BOUNDARY"]), self.boundary_nodes)
        # The surface BOUNDARY: its element sets by C3D8 face label give exactly the boundary quads.
        surface = re.search(r"\*SURFACE, NAME=BOUNDARY, TYPE=ELEMENT\n((?:BOUNDARY_S\d, S\d\n)+)", text)
        self.assertIsNotNone(surface)
        faces = set()
        for line in surface.group(1).splitlines():
            name, label = (word.strip() for word in line.split(","))
            self.assertEqual(name, "BOUNDARY_" + label)
            for element in numpy.concatenate(mesh.cell_sets[name]):
                faces.add(tuple(sorted(self.hexes[element][list(C3D8_FACES[int(label[1])])])))
        self.assertEqual(faces, self.boundary)

    def test_gmsh_41_and_22(self):
        for version in ("4.1", "2.2"):
            with self.subTest(version=version):
                path = self.written(f"mesh{version}.msh", msh_version=version)
                with open(path, encoding="ascii") as f:
                    self.assertEqual(f.read(64).split("\n")[1].split()[:2], [version, "0"])  # ASCII
                if version == "2.2":  # meshio 7.0 splits 2.2's element data wrongly over the blocks: read by hand
                    self.assertEqual(element_data(path, "ScaledJacobian")[:len(self.hexes)].tolist(),
                                     self.jacobians.tolist())
                    continue
                mesh = meshio.read(path)
                # Gmsh 4.1 lists nodes by entity, the boundary surface's first, and meshio reads them in that order.
                interior = numpy.setdiff1d(numpy.arange(len(self.points)), self.boundary_nodes)
                order = numpy.concatenate([self.boundary_nodes, interior])
                self.assert_same_hexes(mesh, 15, order)
                self.assertEqual({tuple(sorted(q)) for q in order[block(mesh, "quad")]}, self.boundary)
                self.assertEqual(block_data(mesh, "ScaledJacobian", "hexahedron").tolist(), self.jacobians.tolist())
                self.assertEqual(set(block_data(mesh, "gmsh:physical", "hexahedron")), {1})
                self.assertEqual(set(block_data(mesh, "gmsh:physical", "quad")), {2})
                self.assertEqual({name: list(tag) for name, tag in mesh.field_data.items()},
                                 {"volume": [1, 3], "boundary": [2, 2]})

    @unittest.skipUnless(shutil.which("gmsh"), "gmsh is not installed (./setup.sh installs it)")
    def test_gmsh_checks_both(self):
        for version in ("4.1", "2.2"):
            with self.subTest(version=version):
                path = self.written(f"checked{version}.msh", msh_version=version)
                run = subprocess.run(["gmsh", "-check", path], capture_output=True, text=True, timeout=300)
                self.assertEqual(run.returncode, 0, run.stdout + run.stderr)
                self.assertNotIn("Error", run.stdout + run.stderr)
                self.assertIn(f"{len(self.hexes) + len(self.boundary)} elements", run.stdout)

    def test_nastran(self):
        path = self.written("mesh.bdf")
        mesh = meshio.read(path)
        self.assert_same_hexes(mesh, 9)  # 12 significant digits in 16 characters
        self.assert_boundary_quads(mesh)
        self.assertEqual(set(block_data(mesh, "nastran:ref", "hexahedron")), {1})
        self.assertEqual(set(block_data(mesh, "nastran:ref", "quad")), {2})
        with open(path, encoding="ascii") as f:
            text = f.read()
        card = text[text.index("SET1"):text.index("ENDDATA")]
        fields = [line[i:i + 8].strip() for line in card.splitlines() for i in range(8, min(len(line), 72), 8)]
        self.assertEqual(fields[0], "2")
        numpy.testing.assert_array_equal(numpy.array([int(f) for f in fields[1:]]) - 1, self.boundary_nodes)

    def test_medit(self):
        mesh = meshio.read(self.written("mesh.mesh"))
        self.assert_same_hexes(mesh, 15)
        self.assert_boundary_quads(mesh)
        references = mesh.point_data["medit:ref"]
        numpy.testing.assert_array_equal(numpy.flatnonzero(references == 2), self.boundary_nodes)
        self.assertEqual(set(block_data(mesh, "medit:ref", "quad")), {2})

    def test_exodus(self):
        for extension in (".e", ".exo"):
            with self.subTest(extension=extension):
                path = self.written("mesh" + extension)
                # The element block: every node in the file's order, in double precision, and the scaled Jacobian.
                reader = vtkExodusIIReader()
                reader.SetFileName(path)
                reader.SetSqueezePoints(False)
                reader.UpdateInformation()
                self.assertEqual(reader.GetObjectName(vtkExodusIIReader.ELEM_BLOCK, 0), "volume")
                self.assertEqual(reader.GetObjectId(vtkExodusIIReader.ELEM_BLOCK, 0), 1)
                reader.SetElementResultArrayStatus("ScaledJacobian", 1)
                reader.Update()
                volume = leaves(reader.GetOutput())["volume"]
                numpy.testing.assert_array_equal(vtk_to_numpy(volume.GetPoints().GetData()), self.points)
                numpy.testing.assert_array_equal(
                    vtk_to_numpy(volume.GetCells().GetConnectivityArray()).reshape(-1, 8), self.hexes)
                numpy.testing.assert_array_equal(vtk_to_numpy(volume.GetCellData().GetArray("ScaledJacobian")),
                                                 self.jacobians)
                # The side set and the node set, by global node ids (VTK 9.1's reader crashes on sets read with
                # SqueezePoints off).
                reader = vtkExodusIIReader()
                reader.SetFileName(path)
                reader.GenerateGlobalNodeIdArrayOn()
                reader.UpdateInformation()
                for kind in (vtkExodusIIReader.SIDE_SET, vtkExodusIIReader.NODE_SET):
                    self.assertEqual(reader.GetNumberOfObjects(kind), 1)
                    self.assertEqual(reader.GetObjectName(kind, 0), "boundary")
                    reader.SetObjectStatus(kind, 0, 1)
                self.assertEqual(reader.GetNumberOfEntriesInObject(vtkExodusIIReader.SIDE_SET, 0), len(self.boundary))
                self.assertEqual(reader.GetNumberOfEntriesInObject(vtkExodusIIReader.NODE_SET, 0),
                                 len(self.boundary_nodes))
                reader.Update()
                sides, nodes = leaves(reader.GetOutput())["boundary"]
                side_ids = vtk_to_numpy(sides.GetPointData().GetArray("GlobalNodeId")) - 1
                quads = vtk_to_numpy(sides.GetCells().GetConnectivityArray()).reshape(-1, 4)
                self.assertEqual({tuple(sorted(q)) for q in side_ids[quads]}, self.boundary)
                node_ids = vtk_to_numpy(nodes.GetPointData().GetArray("GlobalNodeId")) - 1
                numpy.testing.assert_array_equal(numpy.sort(node_ids), self.boundary_nodes)


def leaves(multiblock):
    """The readers' leaves by name; a name used twice (the side set and the node set) maps to a list."""
    found = {}
    iterator = vtkDataObjectTreeIterator()
    iterator.SetDataSet(multiblock)
    iterator.VisitOnlyLeavesOn()
    iterator.InitTraversal()
    while not iterator.IsDoneWithTraversal():
        name = iterator.GetCurrentMetaData().Get(multiblock.NAME())
        data = iterator.GetCurrentDataObject()
        if name in found:
            found[name] = (found[name] if isinstance(found[name], list) else [found[name]]) + [data]
        else:
            found[name] = data
        iterator.GoToNextItem()
    return found


def element_data(path, name):
    """The values of an ASCII Gmsh 2.2 $ElementData block, in element order."""
    with open(path, encoding="ascii") as f:
        text = f.read()
    start = text.index(f'$ElementData\n1\n"{name}"\n')
    lines = text[start:text.index("$EndElementData", start)].splitlines()
    count = int(lines[8])  # tags: 1 string, 1 real, 3 integers (step, components, count)
    return numpy.array([float(line.split()[1]) for line in lines[9:9 + count]])


class CalculiX(unittest.TestCase):
    """The exported .inp solved by CalculiX (ccx): the job finishes, no element has a nonpositive Jacobian, and the
    displacements are finite; on the box, exactly the closed-form uniaxial tension."""

    E, NU, PRESSURE = 1000.0, 0.3, 1.0

    def setUp(self):
        if not shutil.which("ccx"):
            self.skipTest("CalculiX (ccx) is not installed (./setup.sh installs calculix-ccx)")
        self.folder = tempfile.TemporaryDirectory()
        self.addCleanup(self.folder.cleanup)

    def exported(self, model, cell_size):
        """Meshes a model by the command into .inp and reads the file back."""
        path = os.path.join(self.folder.name, "mesh.inp")
        run = subprocess.run([COMMAND, os.path.join(DATA, model), "-o", path, "--cell-size", str(cell_size)],
                             capture_output=True, text=True, timeout=600)
        self.assertEqual(run.returncode, 0, run.stderr)
        return path, meshio.read(path)

    def end_faces(self, mesh, x, tolerance):
        """The boundary faces (element sets by C3D8 label) whose four nodes lie at coordinate x."""
        hexes = block(mesh, "hexahedron")
        faces = {}
        for name, members in mesh.cell_sets.items():
            if name.startswith("BOUNDARY_S"):
                label = int(name[-1])
                elements = numpy.concatenate(members)
                at_x = numpy.all(numpy.abs(mesh.points[hexes[elements][:, C3D8_FACES[label]], 0] - x) < tolerance,
                                 axis=1)
                if at_x.any():
                    faces[label] = elements[at_x] + 1
        return faces

    def solve(self, path, mesh, steps):
        """Appends material, section and the step lines to the exported deck, runs ccx, returns the boundary nodes'
        displacements (ids from 1, rows u) and ccx's output."""
        job = os.path.join(self.folder.name, "job")
        with open(path, encoding="ascii") as f:
            deck = f.read()
        deck += (f"*MATERIAL, NAME=ELASTIC\n*ELASTIC\n{self.E}, {self.NU}\n"
                 "*SOLID SECTION, ELSET=VOLUME, MATERIAL=ELASTIC\n*STEP\n*STATIC\n" + steps +
                 "*NODE PRINT, NSET=BOUNDARY\nU\n*END STEP\n")
        with open(job + ".inp", "w", encoding="ascii") as f:
            f.write(deck)
        run = subprocess.run(["ccx", "-i", job], capture_output=True, text=True, timeout=1200, cwd=self.folder.name)
        output = run.stdout + run.stderr
        self.assertEqual(run.returncode, 0, output[-2000:])
        self.assertIn("Job finished", output)
        self.assertNotIn("*ERROR", output)
        self.assertNotRegex(output.lower(), r"(nonpositive|negative) jacobian")
        displacements = {}
        with open(job + ".dat", encoding="ascii") as f:
            for line in f:
                words = line.split()
                if len(words) == 4 and words[0].isdigit():
                    displacements[int(words[0])] = [float(w) for w in words[1:]]
        ids = numpy.array(sorted(displacements))
        self.assertEqual(len(ids), len(mesh.point_sets["BOUNDARY"]))
        return ids, numpy.array([displacements[i] for i in ids]), output

    @staticmethod
    def sets(**members):
        return "".join(f"*{kind}, {kind}={name}\n" + ",\n".join(", ".join(str(i) for i in ids[k:k + 8])
                                                                 for k in range(0, len(ids), 8)) + "\n"
                       for name, (kind, ids) in members.items())

    def test_uniaxial_tension_of_the_box_is_exact(self):
        path, mesh = self.exported("box.vtp", 0.1)
        points = mesh.points
        low, high = points.min(axis=0), points.max(axis=0)
        tolerance = 1e-9 * numpy.linalg.norm(high - low)
        boundary = mesh.point_sets["BOUNDARY"]
        fixed = boundary[numpy.abs(points[boundary, 0] - low[0]) < tolerance]
        corner = fixed[numpy.argmin(points[fixed, 1] + points[fixed, 2])]  # the end face's (low y, low z) corner
        edge = fixed[numpy.abs(points[fixed, 2] - points[corner, 2]) < tolerance]
        other = edge[numpy.argmax(points[edge, 1])]  # on the corner's edge along y: its z stays put
        pulled = self.end_faces(mesh, high[0], tolerance)
        self.assertGreater(sum(len(e) for e in pulled.values()), 0)
        with open(path, "a", encoding="ascii") as f:  # the load case's sets, after the exported ones
            f.write(self.sets(FIXED=("NSET", fixed + 1), CORNER=("NSET", [corner + 1]), OTHER=("NSET", [other + 1]),
                              **{f"PULLED_S{k}": ("ELSET", e) for k, e in pulled.items()}))
            f.write("*SURFACE, NAME=PULLED, TYPE=ELEMENT\n" + "".join(f"PULLED_S{k}, S{k}\n" for k in pulled))
        ids, u, _ = self.solve(path, mesh, "*BOUNDARY\nFIXED, 1, 1\nCORNER, 2, 3\nOTHER, 3, 3\n"
                                           f"*DSLOAD\nPULLED, P, {-self.PRESSURE}\n")
        x = points[ids - 1] - points[corner]
        strain = self.PRESSURE / self.E
        exact = numpy.column_stack([strain * (points[ids - 1, 0] - low[0]), -self.NU * strain * x[:, 1],
                                    -self.NU * strain * x[:, 2]])
        length = high[0] - low[0]
        self.assertLess(numpy.abs(u - exact).max(), 1e-6 * strain * length)

    def test_a_curved_mesh_under_load(self):
        # The eared sphere fixed at its lowest x and pressed on the whole boundary surface: the job runs through the
        # exported surface, every element's Jacobian is positive, and the displacements are finite and not all 0.
        path, mesh = self.exported("eared_sphere.vtp", 0.05)
        points = mesh.points
        low, high = points.min(axis=0), points.max(axis=0)
        boundary = mesh.point_sets["BOUNDARY"]
        fixed = boundary[points[boundary, 0] < low[0] + 0.1 * (high[0] - low[0])]
        self.assertGreater(len(fixed), 3)
        with open(path, "a", encoding="ascii") as f:
            f.write(self.sets(FIXED=("NSET", fixed + 1)))
        ids, u, _ = self.solve(path, mesh, f"*BOUNDARY\nFIXED, 1, 3\n*DSLOAD\nBOUNDARY, P, {self.PRESSURE}\n")
        self.assertTrue(numpy.all(numpy.isfinite(u)))
        moved = numpy.linalg.norm(u, axis=1)
        self.assertGreater(moved.max(), 0.0)
        # Under a uniform pressure the body shrinks: the free end moves towards the fixed one.
        far = points[ids - 1, 0] > high[0] - 0.1 * (high[0] - low[0])
        self.assertLess(u[far, 0].mean(), 0.0)


if __name__ == "__main__":
    unittest.main()
