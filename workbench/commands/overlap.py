"""Show overlap: the common solid of a selected interfering Clearance object's inputs,
added as a red object (clearance.make_overlap) through the Python console, in one
undo step; active only for an interfering or nested pair."""

import FreeCAD
from FreeCAD import Qt
import FreeCADGui

from .. import resources
from ..enums import Status
from ..gui import console

QT_TRANSLATE_NOOP = Qt.QT_TRANSLATE_NOOP


def _selected_overlapping():
    """The one selected Clearance object whose inputs overlap, or None."""
    chosen = FreeCADGui.Selection.getSelection()
    if len(chosen) != 1:
        return None
    fp = chosen[0]
    proxy = getattr(fp, "Proxy", None)
    if type(proxy).__name__ != "ClearancePair" or not getattr(fp, "Object1", None):
        return None
    return fp if fp.Status in (Status.interference, Status.containment) else None


class ShowOverlap:
    def GetResources(self):
        return {"Pixmap": resources.icon("Clearance_ShowOverlap"),
                "MenuText": QT_TRANSLATE_NOOP("Clearance_ShowOverlap", "Show overlap"),
                "ToolTip": QT_TRANSLATE_NOOP("Clearance_ShowOverlap",
                                             "Adds the volume two interfering parts share, in red, for the selected "
                                             "Clearance object (OCCT's Boolean common; its label gives the volume)")}

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None and _selected_overlapping() is not None

    def Activated(self):
        fp = _selected_overlapping()
        if fp is None:
            return None
        try:
            obj = console.run(f"overlap_object = clearance.make_overlap({console.expression(fp)})")["overlap_object"]
        except Exception as exc:  # noqa: BLE001 - reported, and the document is as it was
            FreeCAD.Console.PrintError(f"Clearance: show overlap: {exc}\n")
            return None
        FreeCAD.Console.PrintMessage(f"Clearance: {obj.Label}\n")
        FreeCADGui.Selection.clearSelection()
        FreeCADGui.Selection.addSelection(obj)  # drawn on top while selected: the parts hide it otherwise
        return obj


FreeCADGui.addCommand("Clearance_ShowOverlap", ShowOverlap())
