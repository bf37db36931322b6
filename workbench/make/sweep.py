"""make_sweep: a new Clearance sweep (clearance.objects.sweep) in the document, a part
moved through a motion past another, in one undo step."""

import FreeCAD

from ..objects.clearance import part_label
from ..objects.sweep import ClearanceSweep


def _as_link(x, what):
    if isinstance(x, tuple) and len(x) == 2 and hasattr(x[0], "TypeId"):
        return (x[0], [x[1]] if isinstance(x[1], str) else list(x[1]))
    if hasattr(x, "TypeId"):
        return (x, [])
    raise TypeError(f"clearance.make_sweep: {what} must be a document object or (object, ['Face3']), "
                    f"not {type(x).__name__}")


def make_sweep(moving, fixed, motion, minimum_clearance=0.0, tolerance=None, name="Sweep", group=None):
    """A new Clearance sweep of `moving` (moved by `motion`, a clearance.Motion of kind
    rotation, translation or screw, on top of its own placement) past `fixed`,
    recomputed; returns it. `motion` may also be a joint's (clearance.joint_motion):
    the sweep then keeps the joint and reads its motion from it at each recompute.
    The result (Lower, Upper, At, FirstBelow, Status, the profile) stays in the
    document and follows the inputs. One undo step; nothing is added on an error."""
    joint = getattr(motion, "joint", None)  # a JointMotion
    if joint is not None:
        motion = motion.motion
    if motion.kind not in ("rotation", "translation", "screw"):
        raise ValueError(f"clearance.make_sweep: a {motion.kind} motion is not kept in a document; "
                         "use clearance.sweep for it")
    lm, lf = _as_link(moving, "moving"), _as_link(fixed, "fixed")
    if lm[0] is lf[0] and not lm[1] and not lf[1]:
        raise ValueError(f"clearance.make_sweep: '{lm[0].Label}' against itself")
    doc = lf[0].Document
    doc.openTransaction("Clearance sweep")
    made = None
    try:
        fp = doc.addObject("App::FeaturePython", name)
        made = fp.Name
        ClearanceSweep(fp)
        fp.Moving, fp.Fixed = lm, lf
        fp.MotionKind = motion.kind.capitalize()
        fp.Joint = joint
        fp.Center = FreeCAD.Vector(*motion.center)
        fp.Axis = FreeCAD.Vector(*motion.axis)
        fp.Start, fp.End = motion.start, motion.end
        fp.Pitch = motion.pitch
        fp.MinimumClearance = float(minimum_clearance)
        if tolerance:
            fp.Tolerance = float(tolerance)
        fp.Label = f"Sweep {part_label(lm)} - {part_label(lf)}"
        if group is not None:
            group.addObject(fp)
        if FreeCAD.GuiUp:
            from ..viewproviders.sweep import ViewProviderSweep
            ViewProviderSweep(fp.ViewObject)
        fp.recompute()
        if fp.Status == "error":
            raise ValueError(f"clearance.make_sweep: {fp.StopReason}")
    except Exception:
        doc.abortTransaction()
        if made is not None and doc.getObject(made) is not None:
            doc.removeObject(made)
        raise
    doc.commitTransaction()
    return fp
