"""Helpers of the pvbatch tests: fail by raising (sys.exit misbehaves in pvbatch), observe a filter's errors,
check a proxy's menu category and documentation."""
from paraview import servermanager
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def check_proxy_definition(xml_name):
    """The proxy is registered, in the Polycube menu, and every property has a documentation text."""
    prototype = servermanager.ProxyManager().GetPrototypeProxy("filters", xml_name)
    check(prototype is not None, f"the plugin did not register {xml_name}")
    hints = prototype.GetHints()
    menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
    check(menu is not None and menu.GetAttribute("category") == "Polycube", f"{xml_name} is not in the Polycube menu")
    iterator = prototype.NewPropertyIterator()
    iterator.Begin()
    undocumented = []
    while not iterator.IsAtEnd():
        documentation = iterator.GetProperty().GetDocumentation()
        if documentation is None or not documentation.GetDescription().strip():
            undocumented.append(iterator.GetKey())
        iterator.Next()
    check(not undocumented, f"{xml_name}: properties without documentation: {undocumented}")


def errors_of(proxy):
    """Runs the proxy's pipeline and returns the error messages its VTK object emitted (builtin connection)."""
    errors = []

    @calldata_type(VTK_STRING)
    def on_error(caller, event, message):
        errors.append(message)

    proxy.GetClientSideObject().AddObserver(vtkCommand.ErrorEvent, on_error)
    proxy.UpdatePipeline()
    return errors


def expect_error(proxy, text, ports=(0,)):
    errors = errors_of(proxy)
    check(any(text in e for e in errors), f"expected an error with '{text}', got: {errors}")
    for port in ports:
        check(servermanager.Fetch(proxy, idx=port).GetNumberOfPoints() == 0, f"{text}: output {port} is not empty")


def image_view(size=400):
    """A render view for an image regression: white, without the orientation axes."""
    from paraview.simple import CreateView
    view = CreateView("RenderView")
    view.ViewSize = [size, size]
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    return view


def check_image(view, name, baseline, temporary, threshold=10.0):
    """Saves the view as TEMPORARY/NAME.png and compares it with the baseline by vtkTesting."""
    import os
    from paraview.simple import SaveScreenshot
    from vtkmodules.vtkTestingRendering import vtkTesting
    image = os.path.join(temporary, name + ".png")
    SaveScreenshot(image, view, ImageResolution=list(view.ViewSize))
    testing = vtkTesting()
    for argument in ("-V", baseline, "-T", temporary):
        testing.AddArgument(argument)
    check(testing.RegressionTest(image, threshold) == vtkTesting.PASSED,
          f"image differs from {baseline} (candidate in {temporary})")
