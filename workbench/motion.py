"""Motion: a rigid motion of one parameter t in [start, end], applied on top of a
part's own placement, and the bound on how fast it moves the part's points.

A sweep (clearance.sweep) certifies the minimum distance over the whole range from
queries at a few parameters. What makes that possible is the speed bound: where no
point of the moving part moves faster than L per unit of t, the distance changes by
at most L |t - s| between parameters t and s, so

    d(t) >= max(lower(a) - L (t - a), lower(b) - L (b - t))   for a <= t <= b,

and the minimum over [a, b] is at least (lower(a) + lower(b) - L (b - a)) / 2.

For a rigid motion x(t) = R(t) x + p(t) the speed of a point is |w(t) x R(t)(x - c) + v(t)|
for any centre c the rotation runs about: at most |v| + |w| r, where r is the point's
distance from the rotation's axis. So (per unit of t):

    rotation about an axis, t in degrees:  L = (pi / 180) r_max            (r_max from the axis)
    translation along a unit direction:    L = 1
    screw, pitch mm a turn, t in degrees:  L = sqrt(((pi / 180) r_max)^2 + (pitch / 360)^2)
    keyframes (path), per segment:         L = angle r_c + |displacement of the centre|

r_max is the largest distance from the axis of a corner of a box holding the part
(distance from a line is convex, so no point of the box is farther), r_c the same
from the part's centre. All plain Python: the 12 numbers of x' = R x + t (R
row-major, then t), as Body.set_placement takes them.
"""

import math

from .shapes import InputError

IDENTITY = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0)


def _vec(v, what):
    try:
        out = tuple(float(x) for x in (v.x, v.y, v.z)) if hasattr(v, "x") else tuple(float(x) for x in v)
    except (TypeError, ValueError) as exc:
        raise InputError(f"clearance.Motion: {what} must be a vector of 3 numbers") from exc
    if len(out) != 3 or any(not math.isfinite(x) for x in out):
        raise InputError(f"clearance.Motion: {what} must be 3 finite numbers, got {v!r}")
    return out


def _unit(v, what):
    n = math.sqrt(sum(x * x for x in v))
    if not n > 0:
        raise InputError(f"clearance.Motion: {what} is a zero vector")
    return tuple(x / n for x in v)


def compose(a, b):
    """The motion a after b (x -> a(b(x))), both as 12 numbers."""
    r = [sum(a[3 * i + k] * b[3 * k + j] for k in range(3)) for i in range(3) for j in range(3)]
    t = [sum(a[3 * i + k] * b[9 + k] for k in range(3)) + a[9 + i] for i in range(3)]
    return tuple(r + t)


def apply(m, p):
    """The point p moved by m."""
    return tuple(m[3 * i] * p[0] + m[3 * i + 1] * p[1] + m[3 * i + 2] * p[2] + m[9 + i] for i in range(3))


def _rotation(axis, angle):
    """Row-major rotation by angle (radians) about the unit axis (Rodrigues)."""
    x, y, z = axis
    c, s = math.cos(angle), math.sin(angle)
    k = 1 - c
    return (c + x * x * k, x * y * k - z * s, x * z * k + y * s,
            y * x * k + z * s, c + y * y * k, y * z * k - x * s,
            z * x * k - y * s, z * y * k + x * s, c + z * z * k)


def _about(center, rotation, shift=(0.0, 0.0, 0.0)):
    """x -> rotation (x - center) + center + shift, as 12 numbers."""
    moved = [sum(rotation[3 * i + k] * center[k] for k in range(3)) for i in range(3)]
    return tuple(rotation) + tuple(center[i] - moved[i] + shift[i] for i in range(3))


def _quaternion(m):
    """The unit quaternion (w, x, y, z) of a row-major rotation (Shepperd's method)."""
    trace = m[0] + m[4] + m[8]
    if trace > 0:
        s = 2 * math.sqrt(trace + 1)
        q = (0.25 * s, (m[7] - m[5]) / s, (m[2] - m[6]) / s, (m[3] - m[1]) / s)
    elif m[0] > m[4] and m[0] > m[8]:
        s = 2 * math.sqrt(1 + m[0] - m[4] - m[8])
        q = ((m[7] - m[5]) / s, 0.25 * s, (m[1] + m[3]) / s, (m[2] + m[6]) / s)
    elif m[4] > m[8]:
        s = 2 * math.sqrt(1 + m[4] - m[0] - m[8])
        q = ((m[2] - m[6]) / s, (m[1] + m[3]) / s, 0.25 * s, (m[5] + m[7]) / s)
    else:
        s = 2 * math.sqrt(1 + m[8] - m[0] - m[4])
        q = ((m[3] - m[1]) / s, (m[2] + m[6]) / s, (m[5] + m[7]) / s, 0.25 * s)
    n = math.sqrt(sum(x * x for x in q))
    return tuple(x / n for x in q)


def _quaternion_matrix(q):
    w, x, y, z = q
    return (1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y))


def _is_rotation(m):
    for i in range(3):
        for j in range(3):
            d = sum(m[3 * i + k] * m[3 * j + k] for k in range(3))
            if abs(d - (1.0 if i == j else 0.0)) > 1e-9:
                return False
    det = (m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]))
    return det > 0


def _slerp(q0, q1, s):
    d = min(1.0, sum(a * b for a, b in zip(q0, q1)))
    angle = math.acos(d)
    if angle < 1e-12:
        return q0
    w0, w1 = math.sin((1 - s) * angle) / math.sin(angle), math.sin(s * angle) / math.sin(angle)
    return tuple(w0 * a + w1 * b for a, b in zip(q0, q1))


def _angle_between(q0, q1):
    """The angle (radians) of the rotation taking q0 to q1."""
    return 2 * math.acos(min(1.0, abs(sum(a * b for a, b in zip(q0, q1)))))


def corners(box):
    lo, hi = box[:3], box[3:]
    return [(x, y, z) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]


def _distance_from_line(p, center, axis):
    d = [p[i] - center[i] for i in range(3)]
    along = sum(d[i] * axis[i] for i in range(3))
    return math.sqrt(max(0.0, sum(x * x for x in d) - along * along))


class Motion:
    """A rigid motion of a parameter t from `start` to `end`, applied on top of the
    moving part's own (global) placement. Build one with Motion.rotation, .translation,
    .screw, .path or .from_axis; matrix(t) gives its 12 numbers at t, speed(box, t0, t1)
    the bound on its points' speed per unit of t over [t0, t1]."""

    def __init__(self, kind, start, end, unit, matrix, speed, center=(0.0, 0.0, 0.0), axis=None, pitch=0.0):
        self.kind, self.start, self.end, self.unit = kind, float(start), float(end), unit
        self._matrix, self._speed = matrix, speed
        # What it was made from (a path has neither axis nor pitch): a document keeps these.
        self.center, self.axis, self.pitch = center, axis, pitch
        if not (math.isfinite(self.start) and math.isfinite(self.end)) or self.start == self.end:
            raise InputError(f"clearance.Motion: the range [{start}, {end}] is empty or not finite")

    def __repr__(self):
        return f"<clearance.Motion {self.kind} from {self.start:g} to {self.end:g} {self.unit}>"

    def matrix(self, t):
        """The motion at parameter t: the 12 numbers of x' = R x + t."""
        return self._matrix(float(t))

    def speed(self, box, t0=None, t1=None):
        """An upper bound on the speed (mm per unit of t) over [t0, t1] (default the whole
        range) of every point inside box (xmin, ymin, zmin, xmax, ymax, zmax), the box
        holding the part at its own placement, before the motion."""
        lo, hi = sorted((self.start if t0 is None else t0, self.end if t1 is None else t1))
        return self._speed(box, lo, hi)

    @staticmethod
    def rotation(center, axis, start, end):
        """About the line through center along axis, by t degrees (right-handed)."""
        center, axis = _vec(center, "center"), _unit(_vec(axis, "axis"), "axis")

        def speed(box, t0, t1):
            return math.radians(1.0) * max(_distance_from_line(p, center, axis) for p in corners(box))
        return Motion("rotation", start, end, "degrees",
                      lambda t: _about(center, _rotation(axis, math.radians(t))), speed, center, axis)

    @staticmethod
    def translation(direction, start, end):
        """Along direction (made a unit vector), by t mm."""
        direction = _unit(_vec(direction, "direction"), "direction")
        return Motion("translation", start, end, "mm",
                      lambda t: (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0) + tuple(t * x for x in direction),
                      lambda box, t0, t1: 1.0, axis=direction)

    @staticmethod
    def screw(center, axis, start, end, pitch):
        """About the line through center along axis by t degrees, advancing along the
        axis by pitch mm a turn (360 degrees): a thread's motion."""
        center, axis = _vec(center, "center"), _unit(_vec(axis, "axis"), "axis")
        pitch = float(pitch)
        if not math.isfinite(pitch):
            raise InputError("clearance.Motion.screw: the pitch must be a finite number")

        def speed(box, t0, t1):
            r = max(_distance_from_line(p, center, axis) for p in corners(box))
            return math.hypot(math.radians(1.0) * r, pitch / 360.0)  # the turn's speed is across the axis
        return Motion("screw", start, end, "degrees",
                      lambda t: _about(center, _rotation(axis, math.radians(t)), tuple(pitch * t / 360.0 * a for a in axis)),
                      speed, center, axis, pitch)

    @staticmethod
    def path(placements, center=None):
        """Through keyframes (FreeCAD.Placements or 12 numbers each, applied on top of the
        part's own placement), t from 0 at the first to n - 1 at the last. Between two
        keyframes `center` (a sweep takes the middle of the moving part's box where it
        is None) moves on a straight line and the rotation turns at a steady rate about
        it (spherical-linear)."""
        from .shapes import placement_motion
        frames = [tuple(placement_motion(p)) for p in placements]
        if len(frames) < 2:
            raise InputError("clearance.Motion.path: it takes at least two placements")
        for k, m in enumerate(frames):
            if not _is_rotation(m[:9]):
                raise InputError(f"clearance.Motion.path: placement {k} is not a rigid motion")
        quats = [_quaternion(m[:9]) for m in frames]
        for k in range(1, len(quats)):  # the shorter way round
            if sum(a * b for a, b in zip(quats[k - 1], quats[k])) < 0:
                quats[k] = tuple(-x for x in quats[k])
        c = (0.0, 0.0, 0.0) if center is None else _vec(center, "center")

        def segment(t):
            k = min(max(int(math.floor(t)), 0), len(frames) - 2)
            return k, t - k

        def matrix(t):
            k, s = segment(t)
            rot = _quaternion_matrix(_slerp(quats[k], quats[k + 1], s))
            at = [apply(frames[j], c) for j in (k, k + 1)]  # where the keyframes put the centre
            return _about(c, rot, tuple((1 - s) * at[0][i] + s * at[1][i] - c[i] for i in range(3)))

        def speed(box, t0, t1):
            r = max(math.dist(p, c) for p in corners(box))
            return max(_angle_between(quats[k], quats[k + 1]) * r + math.dist(apply(frames[k], c), apply(frames[k + 1], c))
                       for k in range(segment(t0)[0], segment(t1)[0] + 1))

        motion = Motion("path", 0, len(frames) - 1, "keyframes", matrix, speed, center)
        motion.placements = frames
        return motion

    def read_from(self, zero):
        """This motion with its parameter read from another zero: at t it moves by
        t - zero (a joint's motion reads t as the joint's angle or length, zero being
        where the joint stands now). Ranges, speeds and kinds are unchanged."""
        inner = self._matrix
        motion = Motion(self.kind, self.start, self.end, self.unit, lambda t: inner(t - zero), self._speed,
                        self.center, self.axis, self.pitch)
        motion.zero = float(zero)
        return motion

    def for_box(self, box):
        """This motion for a part held by box: a path without a centre turns about the
        middle of the box; every other motion is itself."""
        if self.kind == "path" and self.center is None:
            return Motion.path(self.placements, center=tuple(0.5 * (box[i] + box[i + 3]) for i in range(3)))
        return self

    @staticmethod
    def from_axis(element, start, end, kind="rotation", pitch=0.0):
        """A motion about or along the axis of a cylindrical face (a hinge pin's) or a
        straight edge, as given (a Part.Face or Part.Edge, in global coordinates):
        kind "rotation" (t in degrees), "translation" (t in mm along it) or "screw"."""
        center, axis = axis_of(element)
        if kind == "rotation":
            return Motion.rotation(center, axis, start, end)
        if kind == "translation":
            return Motion.translation(axis, start, end)
        if kind == "screw":
            return Motion.screw(center, axis, start, end, pitch)
        raise InputError(f"clearance.Motion.from_axis: kind must be rotation, translation or screw, not {kind!r}")


def axis_of(element):
    """(a point on it, its direction) of a cylindrical face's axis or a straight edge."""
    surface = getattr(element, "Surface", None)
    if surface is not None and hasattr(surface, "Axis") and hasattr(surface, "Radius") and hasattr(surface, "Center"):
        return _vec(surface.Center, "the cylinder's centre"), _vec(surface.Axis, "the cylinder's axis")
    curve = getattr(element, "Curve", None)
    if curve is not None and type(curve).__name__ in ("Line", "LineSegment"):
        a, b = element.Vertexes[0].Point, element.Vertexes[-1].Point
        return _vec(a, "the edge's start"), _vec(b - a, "the edge's direction")
    raise InputError("clearance.Motion.from_axis: expected a cylindrical face or a straight edge, "
                     f"got {type(element).__name__}")
