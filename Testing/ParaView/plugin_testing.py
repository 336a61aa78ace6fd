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
