"""What users pass as a shape, turned into what the core reads.

Accepted: a Part.Shape, a document object with a Shape (in global
coordinates: the placements of its containers and links applied, see
clearance.document.placed), or a path to a STEP, IGES or BREP file. Shapes
cross into C++ as BREP strings.
"""

import os
from typing import NamedTuple, Optional

from .core import InputError
from .document import placed, split_placement


class PlacedInput(NamedTuple):
    """What a document object measures: a shape in its own frame and the placement
    that puts it in the document (global = placement * shape), or a single point
    (global coordinates; shape and placement None)."""
    shape: object = None        # Part.Shape
    placement: object = None    # FreeCAD.Placement
    point: Optional[tuple] = None


def _is_shape(obj):
    return hasattr(obj, "exportBrepToString") and hasattr(obj, "isNull")


def _is_document_object(obj):
    return hasattr(obj, "TypeId") and hasattr(obj, "Document")


def resolve(obj, what="shape"):
    """Returns ('shape', Part.Shape) or ('file', path); raises TypeError / InputError."""
    if isinstance(obj, (str, os.PathLike)):
        path = os.fspath(obj)
        if not os.path.isfile(path):
            raise FileNotFoundError(f"clearance: no such file: {path}")
        return "file", path
    if _is_document_object(obj):
        import FreeCAD  # noqa: F401  (FreeCAD before Part, or Part may crash)
        shape = placed(obj)
        label = getattr(obj, "Label", obj.Name)
        if shape.isNull():
            raise InputError(f"clearance: object '{label}' has no shape")
        return "shape", shape
    if _is_shape(obj):
        if obj.isNull():
            raise InputError(f"clearance: the {what} is empty (a null Part.Shape)")
        return "shape", obj
    raise TypeError(
        f"clearance: expected a Part.Shape, a document object with a Shape, or the path "
        f"of a STEP/IGES/BREP file as {what}; got {type(obj).__name__}")


def to_source(obj, what="shape"):
    """Returns ('brep', text) or ('file', path): what the compiled module reads."""
    kind, value = resolve(obj, what)
    return ("brep", value.exportBrepToString()) if kind == "shape" else (kind, value)


def as_point(obj):
    """(x, y, z) floats when obj is a point (FreeCAD.Vector, a 3-sequence of
    numbers, or a shape that is a single vertex), else None."""
    if _is_shape(obj) and not obj.isNull() and obj.ShapeType == "Vertex":
        obj = obj.Point  # a vertex is measured as the point it is
    if hasattr(obj, "x") and hasattr(obj, "y") and hasattr(obj, "z") and not hasattr(obj, "TypeId") \
            and not hasattr(obj, "exportBrepToString"):
        p = (float(obj.x), float(obj.y), float(obj.z))
    elif isinstance(obj, (tuple, list)) and len(obj) == 3 and all(isinstance(v, (int, float)) for v in obj):
        p = tuple(float(v) for v in obj)
    else:
        return None
    if any(v != v or v in (float("inf"), float("-inf")) for v in p):
        raise InputError(f"clearance: the point {p} has a NaN or infinite coordinate")
    return p


def placement_motion(placement):
    """A FreeCAD.Placement (or Matrix, or the 12 numbers themselves) as the 12
    numbers of x' = R x + t: R row-major, then t."""
    if placement is None:
        return [1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]
    if isinstance(placement, (list, tuple)) and len(placement) == 12:
        out = [float(v) for v in placement]
    else:
        m = placement.toMatrix() if hasattr(placement, "toMatrix") else placement
        if not hasattr(m, "A11"):
            raise TypeError(f"clearance: expected a FreeCAD.Placement, got {type(placement).__name__}")
        out = [m.A11, m.A12, m.A13, m.A21, m.A22, m.A23, m.A31, m.A32, m.A33, m.A14, m.A24, m.A34]
    if any(v != v or v in (float("inf"), float("-inf")) for v in out):
        raise InputError("clearance: the placement has a NaN or infinite number")
    return out


def motion_placement(m):
    """The 12 numbers of x' = R x + t as a FreeCAD.Placement (placement_motion's inverse)."""
    import FreeCAD
    return FreeCAD.Placement(FreeCAD.Matrix(*m[0:3], m[9], *m[3:6], m[10], *m[6:9], m[11], 0, 0, 0, 1))


def placed_input(obj, subs=()):
    """What a document object (or its sub-elements, e.g. ['Face3']) measures, as a
    PlacedInput: a local shape and its global placement, or the point of a single
    vertex. Wherever obj sits (App::Parts, link groups, links, arrays: see
    clearance.document.placed), and subs may be paths such as 'Part.Box.Face3'
    from obj. The placement is split off so that moving the object leaves the
    local shape, and so its prepared body, unchanged."""
    import FreeCAD
    import Part
    label = getattr(obj, "Label", "?")
    subs = [s for s in (subs or ()) if s]
    if len(subs) == 1 and subs[0].split(".")[-1].startswith("Vertex"):
        vertex = placed(obj, subs)
        if vertex.isNull() or not vertex.Vertexes:
            raise InputError(f"clearance: '{label}' has no {subs[0]}")
        p = vertex.Vertexes[0].Point
        return PlacedInput(point=(p.x, p.y, p.z))
    parts = [placed(obj, [s]) for s in subs] if subs else [placed(obj)]
    for s, name in zip(parts, subs or [""]):
        if s.isNull():
            raise InputError(f"clearance: '{label}' has no shape{' ' + name if name else ''}")
    if len(parts) == 1:
        return PlacedInput(*split_placement(parts[0]))
    return PlacedInput(Part.Compound(parts), FreeCAD.Placement())
