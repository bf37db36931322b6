"""make_clearance: a new Clearance object (clearance.objects.clearance) in the
document, measuring two inputs, in one undo step."""

import FreeCAD

from ..enums import Status
from ..objects.clearance import ClearancePair
from ..shapes import as_point


def _as_link(x):
    """A make_clearance input as a PropertyLinkSub value, or a point (Vector)."""
    if isinstance(x, tuple) and len(x) == 2 and hasattr(x[0], "TypeId"):
        subs = [x[1]] if isinstance(x[1], str) else list(x[1])
        return (x[0], subs), None
    if hasattr(x, "TypeId"):
        return (x, []), None
    p = as_point(x)
    if p is None:
        raise TypeError(f"clearance.make_clearance: expected a document object, (object, ['Face3']) or a point; "
                        f"got {type(x).__name__}")
    return None, FreeCAD.Vector(*p)


def make_clearance(a, b, minimum_clearance=0.0, tolerance=None, name="Clearance", group=None):
    """A new Clearance object measuring a against b, recomputed; returns it.

    a, b: document objects, or (object, ['Face3']) selections of faces (or a
    vertex for a), or for a a fixed point (FreeCAD.Vector / 3-tuple).
    tolerance: absolute; None: the preference (1e-6 of the pair's size).
    group: a document group to put it in. One undo step.
    """
    la, point = _as_link(a)
    lb, point_b = _as_link(b)
    if lb is None:
        raise TypeError("clearance.make_clearance: the second input must be a document object or a selection of it")
    if la and la[0] is lb[0] and not la[1] and not lb[1]:
        raise ValueError(f"clearance.make_clearance: '{lb[0].Label}' against itself; pick two objects, "
                         "or two faces of it")
    doc = lb[0].Document
    doc.openTransaction("Clearance")
    made = None  # its name: after an aborted transaction the object itself is gone
    try:
        fp = doc.addObject("App::FeaturePython", name)
        made = fp.Name
        ClearancePair(fp)
        if la:
            fp.Object1 = la
        else:
            fp.QueryPoint = point
        fp.Object2 = lb
        fp.MinimumClearance = float(minimum_clearance)
        if tolerance:
            fp.Tolerance = float(tolerance)
        first = la[0].Label if la else "point"
        fp.Label = f"Clearance {first} - {lb[0].Label}"
        if group is not None:
            group.addObject(fp)
        if FreeCAD.GuiUp:
            from ..viewproviders.clearance import ViewProviderClearance
            ViewProviderClearance(fp.ViewObject)
        fp.recompute()
        if fp.Status == Status.error:
            raise ValueError(f"clearance.make_clearance: {fp.StopReason}")
    except Exception:
        doc.abortTransaction()  # nothing half-made stays behind
        if made is not None and doc.getObject(made) is not None:  # a document without undo
            doc.removeObject(made)
        raise
    doc.commitTransaction()
    return fp
