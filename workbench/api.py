"""The Python API: thin functions over the compiled core."""

from typing import NamedTuple

from .core import DeviceError, InputError, _core
from .options import PrepareOptions
from .result import Result
from .shapes import (PlacedInput, _is_document_object, as_point, motion_placement, placed_input, placement_motion,
                     resolve, to_source)

__all__ = ["Body", "DeviceError", "InputError", "NamedPart", "Result", "Shape", "describe", "devices", "distance",
           "prepare", "prepared", "read", "read_named_parts", "read_parts", "version"]

Body = _core.Body    # a prepared body: prepare(), prepared(), Shape.prepare()
Shape = _core.Shape  # an OCCT shape read in, not yet prepared: read(), read_parts()
common_piece = _core.common_piece  # the common solid of two placed Shapes, meshed: the report's pictures of interferences

# Prepared bodies of recent inputs, oldest first: (shape or path, the shape's placement
# matrix, (device, side, budget), body). A shape is found again by identity (the same
# OCCT shape, orientation and placement: _cached), so a moved part costs a refit only,
# not even a serialisation.
_CACHE = []
_CACHE_SIZE = 32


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
    return _prepare(*resolve(shape), PrepareOptions(device, deviation_target, memory_budget_mb))


def _prepare(kind, value, options):
    """The body of a resolved shape, prepared with `options` (PrepareOptions)."""
    if kind == "file":
        return _core.prepare_file(value, options.as_core())
    return _core.prepare_brep(value.exportBrepToString(), options.as_core())


def read(source):
    """The whole shape of a Part.Shape, a document object or a STEP/IGES/BREP file,
    read into the core and not yet prepared: a Shape with `.box`, `.prepare(options)`
    and `.tessellate()` (a mesh for pictures)."""
    kind, value = to_source(source)
    if kind == "file":
        return _core.read_file(value)
    return _core.read_brep(value)


def read_parts(path):
    """The parts of a STEP/IGES/BREP file as Shapes (see read()): one per solid, in
    file order, or the whole shape when it has no solid (shells, faces)."""
    return _core.read_solids_file(path) or [_core.read_file(path)]


class NamedPart(NamedTuple):
    """A part of a file: its name, its shape in its own frame (a Shape), the
    placement that puts it where the file does (12 numbers, x' = R x + t, as
    Body.set_placement takes them), and the index of the first part that is the
    same shape (its own index when none before is: instances of one product)."""
    name: str
    shape: object
    placement: list
    instance_of: int


def read_named_parts(path):
    """The parts of a STEP/IGES/BREP file as NamedParts, in file order: a STEP
    assembly's solids named by their product path ('as1/rod-assembly/nut[1]',
    '[k]' for a product held more than once), other files' solids 'SolidN' (''
    for a file of one part)."""
    return [NamedPart(*p) for p in _core.read_named_solids_file(path)]


def prepared(obj, device=None, key=None, memory_budget_mb=None):
    """A prepared body for obj (a Body itself, or anything prepare() takes), from a
    cache of the last 32: the same shape (same OCCT shape, location and orientation,
    or the same path) asked for with the same device, key and budget is prepared
    once, so moving a part costs a refit only. `key` tells apart uses that must not
    share a body (the two inputs of one query, two parts of one shape)."""
    return _prepared(obj, device, key, memory_budget_mb)


def _prepared(obj, device, key, memory_budget_mb, matrix=None):
    """prepared(); matrix: obj's own placement where the caller knows it (a local
    shape's identity), which then is not read (see _cached)."""
    if isinstance(obj, _core.Body):
        return obj
    kind, value = resolve(obj)
    key = (device, key, memory_budget_mb)
    body = _cached(kind, value, key, matrix)
    if body is not None:
        return body
    body = _prepare(kind, value, PrepareOptions(device=device, memory_budget_mb=memory_budget_mb))
    if len(_CACHE) >= _CACHE_SIZE:
        _CACHE.pop(0)
    if kind == "shape":  # a handle of its own (same OCCT shape): the caller may move its Part.Shape in place
        import Part
        value = Part.Shape(value)
    if kind != "file" and matrix is None:
        matrix = value.Placement.toMatrix()
    _CACHE.append((value, matrix, key, body))
    return body


def _cached(kind, value, key, matrix=None):
    """The cached body of a path, or of a shape: the same OCCT shape (isPartner) in the same
    orientation and placement. FreeCAD makes a new location each time a placement is set, so
    OCCT's isEqual fails for shapes placed alike and the placements' numbers tell. They are
    read once, and only where a cached shape could match, unless the caller gave them
    (`matrix`): the getter keeps about 80 bytes each time (FreeCAD 0.20 and 1.0), and a part
    dragged asks on every move."""
    for source, placed_at, k, body in _CACHE:
        if k != key or (kind == "file") != isinstance(source, str):
            continue
        if kind == "file":
            if source == value:
                return body
        elif source.isPartner(value) and source.Orientation == value.Orientation:
            if source.isSame(value):
                return body
            if matrix is None:
                matrix = value.Placement.toMatrix()
            if matrix == placed_at:
                return body
    return None


def _body(obj, placement, device, key, memory_budget_mb):
    """(prepared body, its placement) for obj as a query takes it. A document object (or
    what it measures, a PlacedInput, as a Clearance object resolves its inputs) is prepared
    as its local shape, placed globally (and by `placement` on top), so that moving it
    costs a refit only; that shape's own placement is the identity, and is not read back
    (see _cached)."""
    if not (_is_document_object(obj) or isinstance(obj, PlacedInput)):
        return _prepared(obj, device, key, memory_budget_mb), placement
    import FreeCAD  # a document's object: FreeCAD is there (the headless check has none)
    found = obj if isinstance(obj, PlacedInput) else placed_input(obj)
    if found.point is not None:
        return _prepared(found.point, device, key, memory_budget_mb), None
    if placement is None:
        placement = found.placement
    else:
        if isinstance(placement, (list, tuple)):
            placement = motion_placement(placement)
        placement = placement.multiply(found.placement)
    return _prepared(found.shape, device, key, memory_budget_mb, FreeCAD.Matrix()), placement


def distance(a, b, tolerance=None, relative_tolerance=1e-6, placement1=None, placement2=None, device=None,
             overlap_volume=False, time_limit=None, cancel=None, memory_budget_mb=None, minimum_clearance=None,
             depth=False, depth_direction=None, overlap=False, start=None):
    """Certified minimum distance between a and b.

    a, b: Part.Shape, document objects with a Shape, STEP/IGES/BREP paths,
    prepared bodies (prepare()), or points (FreeCAD.Vector or 3-tuples; not both).
    tolerance: absolute; default relative_tolerance (1e-6) times the diagonal of
    both bodies' box. placement1/2 (FreeCAD.Placement, or the 12 numbers of
    x' = R x + t) move a/b on top of their own placement without re-preparing them. overlap=True (or the older
    overlap_volume=True): the common volume of interfering or nested solids, r.overlap_volume, from OCCT's
    Boolean common with the tolerance as its fuzzy value, stopped after time_limit (default 30 s); a Boolean that
    fails or is stopped leaves r.overlap_volume None and says why in r.overlap_problem. The verdict never
    depends on it. time_limit (seconds) and cancel (a callable
    returning True to stop, polled between refinement rounds) end the query
    early: the interval is still certified, tolerance_reached is False and
    stop_reason says "time limit" or "cancelled". memory_budget_mb: as prepare(),
    for the bodies this call prepares, and the most the query's candidate pairs
    may take (default: up to 1M refined pairs, about 128 MiB, after at most 8M
    traversal pairs, about 512 MiB); a query that reaches it
    stops with its certified interval and stop_reason "pair cap ...".
    minimum_clearance: asks for a decision instead of the distance: the query stops
    as soon as its lower bound reaches it (r.decision "pass") or its upper bound falls
    below it ("fail"), with the certified interval as it stands then (stop_reason
    "decided"); far faster for parts far apart or interfering.
    depth=True: for interfering solids, r.depth = (lower, upper), certified, of how far
    a must move along depth_direction (a vector; default the axis along which their
    boxes part soonest, r.depth_direction) to come free of b. It costs a few dozen
    queries on a private copy of a. start: an earlier Result of the same two bodies (a part
    that moved a little): the search starts from its witnesses, which finds a near upper
    bound sooner; the answer is certified whatever it is. Returns a Result.
    """
    seed = getattr(start, "seed", None) if start is not None else None
    request = _core.Request(tolerance=tolerance, relative_tolerance=relative_tolerance, time_limit=time_limit,
                            minimum_clearance=minimum_clearance, memory_budget_mb=memory_budget_mb, cancel=cancel,
                            seed=seed)
    pa, pb = as_point(a), as_point(b)
    if pa is not None and pb is not None:
        raise TypeError("clearance.distance: at least one of a, b must be a shape")
    if pa is not None or pb is not None:
        point, other, placement = (pa, b, placement2) if pa is not None else (pb, a, placement1)
        body, placement = _body(other, placement, device, "b", memory_budget_mb)
        body.set_placement(placement_motion(placement))
        return Result(_core.distance_point(point, body, request), swap=pa is None)
    ba, placement1 = _body(a, placement1, device, "a", memory_budget_mb)
    bb, placement2 = _body(b, placement2, device, "b", memory_budget_mb)
    if ba is bb:
        raise ValueError("clearance.distance: a and b are the same prepared body; prepare the second one separately")
    ba.set_placement(placement_motion(placement1))
    bb.set_placement(placement_motion(placement2))
    direction = (0.0, 0.0, 0.0) if depth_direction is None else tuple(float(x) for x in depth_direction)
    return Result(_core.distance(ba, bb, request, overlap_volume or overlap, depth, direction))
