"""What users pass as a shape, turned into what the core reads.

Accepted: a Part.Shape, a document object with a Shape (App::Link and
App::Part placements applied through Part.getShape), or a path to a STEP, IGES
or BREP file. Shapes cross into C++ as BREP strings.
"""

import os

from .core import InputError


def _is_shape(obj):
    return hasattr(obj, "exportBrepToString") and hasattr(obj, "isNull")


def _is_document_object(obj):
    return hasattr(obj, "TypeId") and hasattr(obj, "Document")


def to_source(obj, what="shape"):
    """Returns ('brep', text) or ('file', path); raises TypeError / InputError."""
    if isinstance(obj, (str, os.PathLike)):
        path = os.fspath(obj)
        if not os.path.isfile(path):
            raise FileNotFoundError(f"clearance: no such file: {path}")
        return "file", path
    if _is_document_object(obj):
        import FreeCAD  # noqa: F401  (FreeCAD before Part, or Part may crash)
        import Part
        shape = Part.getShape(obj)
        label = getattr(obj, "Label", obj.Name)
        if shape.isNull():
            raise InputError(f"clearance: object '{label}' has no shape")
        return "brep", shape.exportBrepToString()
    if _is_shape(obj):
        if obj.isNull():
            raise InputError(f"clearance: the {what} is empty (a null Part.Shape)")
        return "brep", obj.exportBrepToString()
    raise TypeError(
        f"clearance: expected a Part.Shape, a document object with a Shape, or the path "
        f"of a STEP/IGES/BREP file as {what}; got {type(obj).__name__}")


def as_point(obj):
    """(x, y, z) floats when obj is a point (FreeCAD.Vector or a 3-sequence of numbers), else None."""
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
    """A FreeCAD.Placement (or Matrix) as the 12 numbers of x' = R x + t."""
    if placement is None:
        return [1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]
    m = placement.toMatrix() if hasattr(placement, "toMatrix") else placement
    if not hasattr(m, "A11"):
        raise TypeError(f"clearance: expected a FreeCAD.Placement, got {type(placement).__name__}")
    return [m.A11, m.A12, m.A13, m.A21, m.A22, m.A23, m.A31, m.A32, m.A33, m.A14, m.A24, m.A34]
