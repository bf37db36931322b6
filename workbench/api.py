"""The Python API: thin functions over the compiled core."""

from .core import InputError, _core
from .shapes import to_source

__all__ = ["InputError", "describe", "devices", "version"]


def version():
    """The library version, e.g. '0.1.0'."""
    return _core.__version__


def describe(shape):
    """Per-face summary of a shape's conversion to trimmed NURBS.

    `shape` is a Part.Shape, a document object, or a STEP/IGES/BREP path.
    Returns a dict: 'faces' (one dict per converted face: name, surface_type,
    degree, poles, rational, trim_loops, holes, edges, trim_deviation,
    conversion_deviation, parametrization_kept), 'failed' (faces that could not
    be converted, with the reason), 'face_count', 'edge_count', 'size' (bounding
    box diagonal) and 'max_deviation'.
    """
    kind, value = to_source(shape)
    if kind == "file":
        return _core.describe_file(value)
    return _core.describe_brep(value)


def devices():
    """(devices, notice): the OpenCL devices found, then the CPU backend (a list
    of dicts with platform, name, type, version), and why no OpenCL device is
    listed when there is none."""
    return _core.devices()
