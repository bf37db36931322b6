"""make_overlap: the common solid of an interfering Clearance object's two inputs,
as a red object in the document, in one undo step (Show overlap)."""

import FreeCAD

from ..enums import Status

OVERLAP_COLOR = (0.9, 0.1, 0.1)


def overlap_shape(fp):
    """The common solid of a Clearance object's inputs, placed: OCCT's Boolean common
    with the pair's tolerance as its fuzzy value. Raises ValueError when the pair does
    not interfere (or nest), RuntimeError when the Boolean fails or leaves nothing."""
    from ..document import placed
    from ..objects.clearance import _link
    if fp.Status not in (Status.interference, Status.containment):
        raise ValueError(f"clearance.make_overlap: '{fp.Label}' is {fp.Status}: its inputs do not overlap")
    inputs = [_link(fp.Object1), _link(fp.Object2)]
    if inputs[0][0] is None:
        raise ValueError(f"clearance.make_overlap: '{fp.Label}' measures a point, which has no volume")
    shapes = [placed(obj, [s for s in subs if s]) for obj, subs in inputs]
    fuzzy = max(fp.Tolerance.Value if fp.Tolerance.Value > 0 else 1e-6 * max(s.BoundBox.DiagonalLength for s in shapes),
                1e-7)
    try:
        return common_solid(shapes[0], shapes[1], fuzzy)
    except RuntimeError as exc:
        raise RuntimeError(f"clearance.make_overlap: the Boolean common of '{fp.Label}' {exc}") from exc


def common_solid(a, b, fuzzy):
    """OCCT's Boolean common of two placed shapes with a fuzzy value; RuntimeError
    ('failed: ...' or 'left no solid') where it gives no solid."""
    try:
        common = a.common(b, fuzzy)
    except Exception as exc:  # noqa: BLE001 - OCCT's failure, worded for the user
        raise RuntimeError(f"failed: {exc}") from exc
    if common.isNull() or not common.Solids:
        raise RuntimeError("left no solid")
    return common


def make_overlap(fp, name="Overlap"):
    """A Part::Feature holding the overlap of an interfering Clearance object's inputs
    (overlap_shape), drawn red and half transparent, beside fp (in its group); returns
    it. Its Label gives the volume. One undo step; nothing is added on an error."""
    common = overlap_shape(fp)
    doc = fp.Document
    doc.openTransaction("Show overlap")
    try:
        obj = doc.addObject("Part::Feature", name)
        obj.Shape = common
        obj.Label = f"Overlap {fp.Label.removeprefix('Clearance ')} ({common.Volume:.6g} mm3)"
        for group in fp.InList:
            if group.isDerivedFrom("App::DocumentObjectGroup"):
                group.addObject(obj)
        if FreeCAD.GuiUp:
            obj.ViewObject.ShapeColor = OVERLAP_COLOR
            obj.ViewObject.Transparency = 40
            if "OnTopWhenSelected" in obj.ViewObject.PropertiesList:  # seen through the parts when selected
                obj.ViewObject.OnTopWhenSelected = "Enabled"
        doc.recompute()
    except Exception:
        doc.abortTransaction()
        raise
    doc.commitTransaction()
    return obj
