"""Clearance sweep: the moving part, the part it moves past, and optionally the axis
(a cylindrical face, a hinge pin's, or a straight edge) picked in that order; makes
a Clearance sweep (clearance.make_sweep: a full turn about the axis, or about the
vertical through the moving part's middle without one) through the Python console,
in one undo step, and opens its panel to set the range and see the profile."""

import FreeCAD
from FreeCAD import Qt
import FreeCADGui

from .. import resources
from ..gui import console
from .measure import selection

QT_TRANSLATE_NOOP = Qt.QT_TRANSLATE_NOOP


def _is_axis(item):
    """Whether a selected element is a cylindrical face or a straight edge."""
    if not (item.is_face or item.is_edge):
        return False
    try:
        shape = item.obj.getSubObject(item.sub)
    except Exception:  # noqa: BLE001 - an element that cannot be read is no axis
        return False
    if item.is_face:
        return hasattr(getattr(shape, "Surface", None), "Radius") and hasattr(shape.Surface, "Axis") \
            and "Cylinder" in type(shape.Surface).__name__
    return type(getattr(shape, "Curve", None)).__name__ in ("Line", "LineSegment")


def _joint(items):
    """(the joint, the other items) where one selected item is an Assembly joint (FreeCAD 1.0)."""
    from ..assembly import is_joint
    joints = [it for it in items if is_joint(it.obj) and getattr(it.obj, "JointType", None)]
    if len(joints) != 1:
        return None, items
    return joints[0].obj, [it for it in items if it is not joints[0]]


def inputs(items):
    """(moving, fixed, axis item or None) of a selection, or None where it does not fit.
    With a joint selected (alone: against its other part; or with the part to pass):
    ("joint", the joint, the fixed part or None)."""
    joint, others = _joint(items)
    if joint is not None:
        if len(others) > 1:
            return None
        return "joint", joint, others[0].owner if others else None
    if len(items) == 3 and _is_axis(items[2]):
        axis = items[2]
    elif len(items) == 2:
        axis = None
    else:
        return None
    moving, fixed = items[0].owner, items[1].owner
    if moving == fixed:
        return None
    return moving, fixed, axis


class Sweep:
    def GetResources(self):
        return {"Pixmap": resources.icon("Clearance_Sweep"),
                "MenuText": QT_TRANSLATE_NOOP("Clearance_Sweep", "Clearance sweep"),
                "ToolTip": QT_TRANSLATE_NOOP("Clearance_Sweep",
                                             "The minimum clearance over a whole motion, certified: select the moving "
                                             "part, the part it moves past, and the axis (a cylindrical face or a "
                                             "straight edge); or an Assembly joint (and the part to pass)")}

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None and inputs(selection()) is not None

    def Activated(self):
        found = inputs(selection())
        if found is None:
            return None
        moving, fixed, axis = found
        if moving == "joint":  # the joint's part, through the joint's range
            joint = console.expression(fixed)
            against = console.expression(axis) if axis is not None else "joint_motion.fixed"
            try:
                fp = console.run(f"joint_motion = clearance.joint_motion({joint})",
                                 f"sweep_object = clearance.make_sweep(joint_motion.moving, {against}, joint_motion)"
                                 )["sweep_object"]
            except Exception as exc:  # noqa: BLE001 - reported, and the document is as it was
                FreeCAD.Console.PrintError(f"Clearance: sweep: {exc}\n")
                return None
            return self.opened(fp)
        if axis is not None:
            element = f"({console.expression(axis.obj)}).getSubObject({axis.sub!r})"
            motion = f"clearance.Motion.from_axis({element}, 0, 360)"
        else:
            box = moving[0].getSubObject(moving[1][0]).BoundBox if moving[1] else moving[0].Shape.BoundBox
            c = box.Center
            motion = f"clearance.Motion.rotation(({c.x!r}, {c.y!r}, {c.z!r}), (0, 0, 1), 0, 360)"
        try:
            fp = console.run(f"sweep_object = clearance.make_sweep({console.expression(moving)}, "
                             f"{console.expression(fixed)}, {motion})")["sweep_object"]
        except Exception as exc:  # noqa: BLE001 - reported, and the document is as it was
            FreeCAD.Console.PrintError(f"Clearance: sweep: {exc}\n")
            return None
        return self.opened(fp)

    @staticmethod
    def opened(fp):
        """Reports a new sweep and opens its panel."""
        FreeCAD.Console.PrintMessage(f"Clearance: {fp.Label}: {fp.Status}, minimum in [{fp.Lower.Value:.9g}, "
                                     f"{fp.Upper.Value:.9g}] at {fp.At:.6g} ({fp.Queries} queries, "
                                     f"{fp.UpdateTime:.0f} ms)\n")
        FreeCADGui.Selection.clearSelection()
        FreeCADGui.ActiveDocument.setEdit(fp, 0)
        return fp


FreeCADGui.addCommand("Clearance_Sweep", Sweep())
