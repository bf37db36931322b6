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
