"""Makes the README's pictures: Documentation/method.png, the whole method on Data/y_tubes.vtp, and
Documentation/quality.png, the quality plot of Data/eared_sphere.vtp's mesh.

    PYTHONPATH=build/vtk/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 Documentation/make_pictures.py

method.png: five views side by side, one per stage: the surface, its curve skeleton (with the surface faint), the
SLO segmentation, the polycube coloured by label, and the hex mesh coloured by scaled Jacobian (the filters'
defaults throughout). Rendering needs an X display (Xvfb will do): VTK 9.1 on Debian renders through GLX only.
quality.png: what `polycubehex Data/eared_sphere.vtp -o mesh.vtu --plot quality.png` draws.
"""

import os

import polycubehex
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkFiltersCore import vtkTubeFilter
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkCamera, vtkDataSetMapper, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the rendering back end)

HERE = os.path.dirname(os.path.abspath(__file__))
MODEL = os.path.join(HERE, "../Data/y_tubes.vtp")
VIEW = 260  # pixels per view


def actor(mapper, color=None, opacity=1.0, edges=False):
    result = vtkActor()
    result.SetMapper(mapper)
    if color:
        result.GetProperty().SetColor(*color)
    result.GetProperty().SetOpacity(opacity)
    if edges:
        result.GetProperty().EdgeVisibilityOn()
        result.GetProperty().SetEdgeColor(0.15, 0.15, 0.15)
    return result


def scalar_mapper(data, array, value_range, table=None, surface=False):
    mapper = vtkDataSetMapper() if surface else vtkPolyDataMapper()
    mapper.SetInputData(data)
    mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray(array)
    mapper.SetScalarRange(*value_range)
    if table:
        mapper.SetLookupTable(table)
    return mapper


def label_table():
    table = vtkLookupTable()
    table.SetNumberOfTableValues(6)
    colours = [(0.80, 0.20, 0.15), (0.95, 0.55, 0.45), (0.15, 0.55, 0.20), (0.55, 0.85, 0.50), (0.15, 0.30, 0.75),
               (0.55, 0.65, 0.95)]
    for i, colour in enumerate(colours):
        table.SetTableValue(i, *colour, 1.0)
    table.Build()
    return table


def quality_table():
    table = vtkLookupTable()
    table.SetHueRange(0.67, 0.0)  # blue (poor) to red (1, a cube)
    table.Build()
    return table


def stages():
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(MODEL)
    reader.Update()
    surface = reader.GetOutput()
    skeleton = polycubehex.vtkCurveSkeleton()
    skeleton.SetInputData(surface)
    segmentation = polycubehex.vtkSLOSegmentation()
    segmentation.SetInputData(surface)
    segmentation.SetNumberOfSegments(3)
    polycube = polycubehex.vtkGHBECVTPolycube()
    polycube.SetInputConnection(0, skeleton.GetOutputPort(1))
    polycube.SetInputConnection(1, skeleton.GetOutputPort(0))
    mesher = polycubehex.vtkPolycubeHexMesher()
    mesher.SetInputConnection(polycube.GetOutputPort(0))
    for algorithm in (skeleton, segmentation, mesher):
        algorithm.Update()
    return surface, skeleton, segmentation, polycube, mesher


def main():
    surface, skeleton, segmentation, polycube, mesher = stages()
    plain = vtkPolyDataMapper()
    plain.SetInputData(surface)
    tubes = vtkTubeFilter()
    tubes.SetInputData(skeleton.GetOutput(0))
    tubes.SetRadius(0.02 * surface.GetLength())
    tubes.SetNumberOfSides(12)
    skeleton_mapper = vtkPolyDataMapper()
    skeleton_mapper.SetInputConnection(tubes.GetOutputPort())
    skeleton_mapper.ScalarVisibilityOff()
    segments = segmentation.GetOutput()
    segment_count = segments.GetFieldData().GetArray("NumberOfSegments").GetValue(0)
    boundary = vtkDataSetSurfaceFilter()
    boundary.SetInputData(mesher.GetOutput())
    boundary.Update()
    views = [
        [actor(plain, (0.85, 0.85, 0.80))],
        [actor(skeleton_mapper, (0.70, 0.10, 0.10)), actor(plain, (0.85, 0.85, 0.80), opacity=0.25)],
        [actor(scalar_mapper(segments, "SegmentId", (0, max(1, segment_count - 1))))],
        [actor(scalar_mapper(polycube.GetOutput(1), "PolycubeLabel", (0, 5), label_table()))],
        [actor(scalar_mapper(boundary.GetOutput(), "ScaledJacobian", (0.0, 1.0), quality_table()), edges=True)],
    ]
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(VIEW * len(views), VIEW)
    camera = vtkCamera()
    for k, actors in enumerate(views):
        renderer = vtkRenderer()
        renderer.SetViewport(k / len(views), 0.0, (k + 1) / len(views), 1.0)
        renderer.SetBackground(1.0, 1.0, 1.0)
        for a in actors:
            renderer.AddActor(a)
        renderer.SetActiveCamera(camera)
        window.AddRenderer(renderer)
        if k == 0:
            renderer.ResetCamera()
            camera.Elevation(20)
            camera.Azimuth(25)
            camera.Zoom(1.25)
    window.Render()
    capture = vtkWindowToImageFilter()
    capture.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetFileName(os.path.join(HERE, "method.png"))
    writer.SetInputConnection(capture.GetOutputPort())
    writer.Write()


def quality_plot():
    from polycubehex.io import read_surface
    from polycubehex.plot import plot_quality
    from vtkmodules.vtkCommonDataModel import vtkPolyData

    distances = vtkPolyData()
    grid, report = polycubehex.mesh_surface(read_surface(os.path.join(HERE, "../Data/eared_sphere.vtp")),
                                            surface_distance=distances)
    plot_quality(os.path.join(HERE, "quality.png"), grid, distances, title="eared_sphere.vtp")


if __name__ == "__main__":
    main()
    quality_plot()
