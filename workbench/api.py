"""The Python API: thin functions over the compiled core."""

from .core import DeviceError, InputError, _core
from .shapes import to_source

__all__ = ["DeviceError", "InputError", "describe", "devices", "prepare", "version"]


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


def prepare(shape, device=None, deviation_target=None, memory_budget_mb=None):
    """A prepared body: each face evaluated on a grid fine enough that its
    surface deviation bound K meets `deviation_target` (relative to the model
    size, default 1e-3), with trim classes, the AABB hierarchy and voxels, on
    the compute device. Reuse it across queries; moving it costs a refit.

    `device`: "cpu", "opencl", "opencl:N" or part of a device name (see
    devices()); default: $CLEARANCE_DEVICE, else PoCL, else the CPU backend.
    `memory_budget_mb`: the most the prepared arrays may take (default 256, or
    $CLEARANCE_MEMORY_BUDGET_MB); the grids coarsen to fit.
    `body.summary` gives faces, cells, boundary cells, memory and stage times.
    """
    kind, value = to_source(shape)
    options = {"device": device, "deviation_target": deviation_target, "memory_budget_mb": memory_budget_mb}
    if kind == "file":
        return _core.prepare_file(value, options)
    return _core.prepare_brep(value, options)
