"""Clearance: certified minimum distance and clearance between trimmed NURBS
faces and solids, for FreeCAD.

    import clearance
    clearance.describe(shape)      # per-face NURBS summary of a shape or file
    clearance.devices()            # compute devices found
    body = clearance.prepare(shape)  # grids, bounds, hierarchy on a device; body.summary
    body = clearance.prepared(shape) # the same through a cache of recent inputs
    parts = clearance.read_parts("assembly.step")  # one Shape per solid: .box, .prepare(), .tessellate()
    named = clearance.read_named_parts("assembly.step")  # per solid: product path, local Shape, placement, instance_of
    clearance.document.parts(doc)  # the parts of a FreeCAD document, placed (containers, links, arrays)
    r = clearance.distance(a, b)   # certified [r.lower, r.upper], witnesses, status
    s = clearance.sweep(a, b, clearance.Motion.rotation((0, 0, 0), (0, 0, 1), 0, 90))  # the minimum over a motion
    j = clearance.joint_motion(joint)   # FreeCAD 1.0: an Assembly joint's part, and its motion through its range
    fp = clearance.make_clearance(obj1, (obj2, ['Face3']))  # a Clearance object in the document
    results = clearance.analyze(doc.Objects, minimum_clearance=0.5)   # every pair, sorted

Works in FreeCAD's GUI console, in freecadcmd scripts, and in /usr/bin/python3
(after sys.path.append('/usr/lib/freecad/lib') when passing Part shapes).
"""

from .options import Exclusion, Kept  # plain Python: an analysis's pair exclusions, keep_in_document's objects=

try:
    from .api import (Body, DeviceError, InputError, Result, Shape, describe, devices, distance, prepare, prepared,
                      read, read_named_parts, read_parts, version)
    from .enums import Decision, Status, StopReason  # a result's words, as enums that are also their words
    from .exports import export_csv, export_json, export_report
    from .motion import Motion
    from .sweep import SweepResult, sweep
    from . import assembly
    from .assembly import JointMotion, joint_motion
    __version__ = version()
except ImportError as _missing:
    # The compiled library is missing: the package still imports, so that a document
    # holding Clearance objects opens (their results kept, updates failing with this message).
    MISSING = str(_missing)

    class InputError(ValueError):
        pass

    class DeviceError(RuntimeError):
        pass

    def _unavailable(*args, **kwargs):
        raise ImportError(MISSING)

    describe = devices = distance = prepare = prepared = read = read_named_parts = read_parts = version = _unavailable
    export_csv = export_json = export_report = sweep = joint_motion = _unavailable
    Result = Body = Shape = Decision = Status = StopReason = Motion = SweepResult = JointMotion = assembly = None
    __version__ = "unavailable"
else:
    MISSING = ""
__all__ = ["Body", "Decision", "DeviceError", "InputError", "Result", "Shape", "Status", "StopReason", "describe",
           "devices", "distance", "Motion", "sweep", "SweepResult", "joint_motion", "JointMotion", "prepare", "prepared", "read", "read_named_parts", "read_parts", "version",
           "make_clearance", "make_overlap", "make_sweep", "analyze", "keep_in_document", "Exclusion", "Kept", "export_csv", "export_report",
           "export_json", "__version__"]


# The document-level API needs FreeCAD: imported on first use, so that plain
# python3 can `import clearance` without FreeCAD on its path.
def make_clearance(a, b, minimum_clearance=0.0, tolerance=None, name="Clearance", group=None):
    from .make.clearance import make_clearance as make
    return make(a, b, minimum_clearance=minimum_clearance, tolerance=tolerance, name=name, group=group)


def make_sweep(moving, fixed, motion, minimum_clearance=0.0, tolerance=None, name="Sweep", group=None):
    from .make.sweep import make_sweep as make
    return make(moving, fixed, motion, minimum_clearance=minimum_clearance, tolerance=tolerance, name=name,
                group=group)


def make_overlap(clearance_object, name="Overlap"):
    from .make.overlap import make_overlap as make
    return make(clearance_object, name=name)


def analyze(objects, against=None, minimum_clearance=0.0, exclude=(), **options):
    from .analysis import analyze as run
    return run(objects, against=against, minimum_clearance=minimum_clearance, exclude=exclude, **options)


def keep_in_document(results, doc, objects=Kept.measured):
    from .make.analysis_group import keep_in_document as keep
    return keep(results, doc, objects=objects)


make_clearance.__doc__ = "A Clearance object measuring a against b; see clearance.make.clearance.make_clearance."
make_sweep.__doc__ = ("A Clearance sweep in the document: moving past fixed through a motion, the minimum over the "
                      "range certified; see clearance.make.sweep.make_sweep.")
make_overlap.__doc__ = ("The overlap of an interfering Clearance object's inputs as a red object; "
                        "see clearance.make.overlap.make_overlap.")
analyze.__doc__ = "Certified clearance of every pair; see clearance.analysis.analyze."
keep_in_document.__doc__ = ("The analysis kept in the document (a group, its table); "
                            "see clearance.make.analysis_group.keep_in_document.")
