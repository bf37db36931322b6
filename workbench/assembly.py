"""FreeCAD 1.0's Assembly workbench: its assemblies, their joints, and a joint's motion.

An Assembly (`Assembly::AssemblyObject`) is an App::Part: the document walk
(document.py) takes it as a container of parts and links. Its joint group, joints,
grounded joints, views and bills of materials have no shape and are never parts.

A joint joins two joint coordinate systems (JCS), each a placement attached to one
part (Reference1/Placement1 and Reference2/Placement2). A revolute joint turns the
second about the first's Z axis, a slider moves it along that axis, a cylindrical
joint does both. `joint_motion` gives the motion of the part the solver would move
through the joint's range (its limits where they are set): the angle between the
two JCS' X axes about the first's Z axis, in degrees, or their distance along it, in
mm, as the Assembly workbench measures them (UtilsAssembly.getJointXYAngle and
getJointDistance). This module is the one place that knows the workbench: FreeCAD
0.20 has none, and there nothing here is ever an assembly or a joint.
"""

import math

from .freecad_versions import assembly_utilities
from .motion import Motion
from .shapes import InputError

ASSEMBLY_TYPE = "Assembly::AssemblyObject"
ROTATING = ("Revolute", "Cylindrical")
SLIDING = ("Slider", "Cylindrical")


def is_assembly(obj):
    return obj.TypeId == ASSEMBLY_TYPE


def is_joint(obj):
    """A joint or a grounded joint of an assembly (scripted objects of JointObject.py)."""
    proxy = getattr(obj, "Proxy", None)
    return type(proxy).__module__ == "JointObject" if proxy is not None else False


def _assembly_of(joint):
    for parent in joint.InList:  # the joint group, whose parent is the assembly
        for above in [parent] + list(parent.InList):
            if is_assembly(above):
                return above
    raise InputError(f"clearance: the joint {joint.Label} is in no assembly")


def _z(placement):
    import FreeCAD
    return placement.Rotation.multVec(FreeCAD.Vector(0, 0, 1))


class JointMotion:
    """What a joint moves: `moving` (the part the solver moves: the second reference's,
    unless that one is grounded), `fixed` (the other), and `motion`, a clearance.Motion
    applied on top of the moving part's placement, whose parameter is the joint's own
    angle (degrees) or length (mm), from its lower to its upper limit."""

    def __init__(self, joint, moving, fixed, motion, current):
        self.joint, self.moving, self.fixed, self.motion, self.current = joint, moving, fixed, motion, current

    def __repr__(self):
        return f"<clearance.JointMotion {self.joint.Label}: {self.moving.Label} against {self.fixed.Label}, {self.motion}>"


def joint_motion(joint, along=None, start=None, end=None):
    """The motion of a revolute, slider or cylindrical joint through its range.

    along: "rotation" or "translation" (a cylindrical joint does both; default rotation).
    start, end: the range of the joint's angle (degrees) or length (mm); default its
    limits where set (Enable/AngleMin..., LengthMin...), a full turn -180..180 for an
    unlimited rotation. An unlimited slide has no default and asks for them."""
    UtilsAssembly = assembly_utilities()
    kind = getattr(joint, "JointType", None)
    if UtilsAssembly is None or not is_joint(joint) or kind is None:
        raise InputError(f"clearance: {joint.Label} is not an Assembly joint")
    along = along or ("rotation" if kind in ROTATING else "translation")
    if along not in ("rotation", "translation"):
        raise InputError(f"clearance: along must be rotation or translation, not {along!r}")
    if (along == "rotation" and kind not in ROTATING) or (along == "translation" and kind not in SLIDING):
        raise InputError(f"clearance: a {kind} joint has no {along} (revolute and cylindrical joints turn, "
                         "slider and cylindrical joints slide)")
    if not getattr(joint, "Activated", True):
        raise InputError(f"clearance: the joint {joint.Label} is deactivated")
    assembly = _assembly_of(joint)
    part1 = UtilsAssembly.getMovingPart(assembly, joint.Reference1)
    part2 = UtilsAssembly.getMovingPart(assembly, joint.Reference2)
    if part1 is None or part2 is None:
        raise InputError(f"clearance: the joint {joint.Label} does not join two parts")
    jcs1 = UtilsAssembly.getJcsGlobalPlc(joint.Placement1, joint.Reference1)
    axis = _z(jcs1)
    if along == "rotation":
        current = math.degrees(UtilsAssembly.getJointXYAngle(joint))
        lo = joint.AngleMin if getattr(joint, "EnableAngleMin", False) else -180.0
        hi = joint.AngleMax if getattr(joint, "EnableAngleMax", False) else 180.0
    else:
        current = UtilsAssembly.getJointDistance(joint)
        lo = joint.LengthMin if getattr(joint, "EnableLengthMin", False) else None
        hi = joint.LengthMax if getattr(joint, "EnableLengthMax", False) else None
    lo = lo if start is None else start
    hi = hi if end is None else end
    if lo is None or hi is None:
        raise InputError(f"clearance: the slide of {joint.Label} has no limits: give start and end (mm)")
    # The second part moves unless it is grounded; moving the first by the opposite
    # amount turns (or slides) the joint the same way.
    moving, fixed, sign = part2, part1, 1.0
    if assembly.isPartGrounded(part2) and not assembly.isPartGrounded(part1):
        moving, fixed, sign = part1, part2, -1.0
    direction = sign * axis
    # The motion's t is the joint's angle or length; at t = current the parts stand as now.
    if along == "rotation":
        c = jcs1.Base
        motion = Motion.rotation((c.x, c.y, c.z), (direction.x, direction.y, direction.z), lo, hi)
    else:
        motion = Motion.translation((direction.x, direction.y, direction.z), lo, hi)
    return JointMotion(joint, moving, fixed, motion.read_from(current), current)
