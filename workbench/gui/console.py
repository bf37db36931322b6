"""What the commands do goes through FreeCAD's Python console (FreeCADGui.doCommand,
the idiom of Draft's commands): each action is echoed in the console and
recorded in a macro as the public API call that does it, and the recording
replays headless in freecadcmd. expression() writes an input as Python source."""

import __main__

import FreeCAD
import FreeCADGui


def expression(value):
    """Python source for a command's input: a document object, an (object,
    [sub-elements]) selection, a point, or a list of them."""
    if isinstance(value, (list, tuple)) and len(value) == 2 and hasattr(value[0], "Document") \
            and isinstance(value[1], (list, tuple)):
        return f"({expression(value[0])}, {list(value[1])!r})"
    if hasattr(value, "Document") and hasattr(value, "Name"):
        return f"FreeCAD.getDocument({value.Document.Name!r}).getObject({value.Name!r})"
    if isinstance(value, FreeCAD.Vector):
        return f"FreeCAD.Vector({value.x!r}, {value.y!r}, {value.z!r})"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(expression(v) for v in value) + "]"
    return repr(value)


def run(*lines):
    """Runs the lines in the console's namespace (echoed, recorded); returns that
    namespace, where the lines' variables are. Raises what the lines raise."""
    for module in ("FreeCAD", "clearance"):  # imported once per session, as FreeCAD's own commands do
        FreeCADGui.addModule(module)
    for line in lines:
        FreeCADGui.doCommand(line)
    return vars(__main__)
