"""The measuring commands: point to face, face clearance, solid clearance.
Each reads the selection (containers' placements kept: paths from the
top-level object), makes one Clearance object in one undo step through the
Python console (echoed, recorded in macros: gui/console.py), and is
active only when the selection fits."""

import FreeCAD
from FreeCAD import Qt
import FreeCADGui

from .. import resources
from ..gui import console
from ..result import distance_text

QT_TRANSLATE_NOOP = Qt.QT_TRANSLATE_NOOP  # marks strings for translation; FreeCAD translates at display


class Item:
    """One selected thing: a top-level object, a sub-element path ('' = the
    whole object), and the picked point."""

    def __init__(self, obj, sub, point):
        self.obj, self.sub, self.point = obj, sub, point

    @property
    def element(self):
        return self.sub.split(".")[-1] if self.sub else ""

    @property
    def is_face(self):
        return self.element.startswith("Face")

    @property
    def is_edge(self):
        return self.element.startswith("Edge")

    @property
    def is_vertex(self):
        return self.element.startswith("Vertex")

    @property
    def owner(self):
        """(object, [path]) of the whole object that holds the element."""
        prefix = self.sub[:self.sub.rfind(".") + 1] if "." in self.sub else ""
        return (self.obj, [prefix] if prefix else [])


def selection():
    """The selection as Items, in the order picked."""
    items = []
    for s in FreeCADGui.Selection.getSelectionEx("", 0):
        subs = list(s.SubElementNames) or [""]
        points = list(s.PickedPoints) + [None] * len(subs)
        for sub, point in zip(subs, points):
            items.append(Item(s.Object, sub, point))
    return items


def _make(a, b, what):
    try:
        fp = console.run(f"clearance_object = clearance.make_clearance({console.expression(a)}, "
                           f"{console.expression(b)})")["clearance_object"]
    except Exception as exc:  # noqa: BLE001 - reported, and the document is as it was
        FreeCAD.Console.PrintError(f"Clearance: {what}: {exc}\n")
        return None
    FreeCAD.Console.PrintMessage(
        f"Clearance: {fp.Label}: {distance_text(fp.Status, fp.Distance.Value, fp.Lower.Value, fp.ToleranceReached, 9)} in "
        f"[{fp.Lower.Value:.9g}, {fp.Upper.Value:.9g}], "
        f"{fp.Status}; {fp.Element1 or 'point'} - {fp.Element2} ({fp.UpdateTime:.1f} ms)\n")
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(fp)
    return fp


class Measure:
    """A measuring command: active while the selection gives its two inputs
    (`inputs(items)`, None when it does not fit); running makes their Clearance object."""

    icon = menu = tip = what = ""

    def GetResources(self):
        return {"Pixmap": resources.icon(self.icon), "MenuText": self.menu, "ToolTip": self.tip}

    @staticmethod
    def inputs(items):
        raise NotImplementedError

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None and self.inputs(selection()) is not None

    def Activated(self):
        found = self.inputs(selection())
        if found:
            return _make(*found, self.what)


class PointToFace(Measure):
    """A face (or an edge) and a vertex, or a point picked on any other element."""
    icon, what = "Clearance_PointFace", "point to face"
    menu = QT_TRANSLATE_NOOP("Clearance_PointFace", "Point to face")
    tip = QT_TRANSLATE_NOOP("Clearance_PointFace", "Certified distance from a point to a face or an edge: select it, "
                                                   "then a vertex or a point on another element")

    @staticmethod
    def inputs(items):
        if len(items) != 2:
            return None
        targets = [i for i in items if i.is_face] + [i for i in items if i.is_edge]
        if not targets:
            return None
        face = targets[0]
        other = items[1] if items[0] is face else items[0]
        if other.is_vertex:
            return (other.obj, [other.sub]), (face.obj, [face.sub])
        if other.point is not None:
            return other.point, (face.obj, [face.sub])
        return None


class FaceClearance(Measure):
    icon, what = "Clearance_FaceClearance", "face clearance"
    menu = QT_TRANSLATE_NOOP("Clearance_FaceClearance", "Face clearance")
    tip = QT_TRANSLATE_NOOP("Clearance_FaceClearance",
                            "Certified minimum distance between two selected faces or edges (of one object or two)")

    @staticmethod
    def inputs(items):
        if len(items) == 2 and all(i.is_face or i.is_edge for i in items) and \
                (items[0].obj, items[0].sub) != (items[1].obj, items[1].sub):
            return (items[0].obj, [items[0].sub]), (items[1].obj, [items[1].sub])
        return None


class SolidClearance(Measure):
    icon, what = "Clearance_SolidClearance", "solid clearance"
    menu = QT_TRANSLATE_NOOP("Clearance_SolidClearance", "Solid clearance")
    tip = QT_TRANSLATE_NOOP("Clearance_SolidClearance", "Certified clearance between two selected objects (solids, "
                                                        "shells, compounds): distance, contact or interference")

    @staticmethod
    def inputs(items):
        owners = []  # the whole objects (with their container paths) the selection touches
        for i in items:
            if i.owner not in owners:
                owners.append(i.owner)
        return tuple(owners) if len(owners) == 2 else None


FreeCADGui.addCommand("Clearance_PointFace", PointToFace())
FreeCADGui.addCommand("Clearance_FaceClearance", FaceClearance())
FreeCADGui.addCommand("Clearance_SolidClearance", SolidClearance())
