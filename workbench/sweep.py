"""sweep: the certified minimum distance between a moving part and a fixed one over
the whole continuous range of a Motion, not at sampled steps.

Queries at parameters t_i give certified [lower_i, upper_i]. Between neighbours a and
b the distance is at least (lower_a + lower_b - L (b - a)) / 2, L the motion's speed
bound over [a, b] (motion.py): that interval's lower bound. The minimum over the range
lies between the least interval lower bound and the least upper bound (a distance
realised by two points on the shapes at that parameter). The work is adaptive, in the
manner of Piyavskii and Shubert's global search for a Lipschitz function: the interval
whose lower bound is lowest is split at its middle, until every interval's bound is
within the tolerance of the best upper bound. A new query only has to show that its
lower bound is high enough to settle both halves, so it is a decision query at that
threshold (the core stops as soon as it passes or fails), which is far cheaper than
refining it to the tolerance.

With a minimum clearance, the first parameter where the distance reaches it is
bracketed first: the leftmost interval whose bound falls to it is split until a query
in it fails (upper <= minimum clearance + tolerance) within parameter_tolerance of
everything before, all of which is certified above it.

Status: interference where some query interferes; contact where the least upper bound
is within the tolerance of 0 (the parts touch somewhere along the range), after the
intervals that may touch are searched at parameter_tolerance for an interference (one
at least L parameter_tolerance deep is found); clear where the least lower bound is
above the tolerance; undetermined otherwise (a stop before the end).
"""

import time

from .enums import Decision, Status, StopReason
from .motion import Motion, apply, compose, corners

# The most queries one sweep runs before it stops with its certified bounds as they stand.
MAX_QUERIES = 20000


class SweepResult:
    """A sweep's answer. lower <= min over the range of the distance <= upper, to the
    tolerance; `at` the parameter where upper is attained, point1/point2 the witnesses
    there; first_below (t_lo, t_hi) or None: the distance stays above minimum_clearance
    on [start, t_lo] and reaches it (within the tolerance) at t_hi; status the worst
    along the range; profile [(t, lower, upper)] of every query, in order of t;
    tolerance_reached, stop_reason ("tolerance met", "time limit", "cancelled", "query
    cap"); queries, time (s); speed: the motion's speed bound L (mm per unit of t)."""

    def __init__(self, **fields):
        self.__dict__.update(fields)

    def as_dict(self):
        d = dict(self.__dict__)
        d["point1"], d["point2"] = list(self.point1), list(self.point2)
        d["profile"] = [list(p) for p in self.profile]
        d["first_below"] = list(self.first_below) if self.first_below else None
        return d

    def __repr__(self):
        first = f", first below at [{self.first_below[0]:.6g}, {self.first_below[1]:.6g}]" if self.first_below else ""
        reach = "" if self.tolerance_reached else f", {self.stop_reason}"
        return (f"<clearance.SweepResult {self.status}: minimum in [{self.lower:.9g}, {self.upper:.9g}] at "
                f"t = {self.at:.6g}{first}{reach}; {self.queries} queries>")


class _Sample:
    __slots__ = ("t", "lower", "upper", "tolerance", "result")

    def __init__(self, t, result):
        self.t, self.lower, self.upper, self.result = t, max(0.0, result.lower), result.upper, result
        self.tolerance = result.tolerance


def sweep(moving, fixed, motion, minimum_clearance=None, tolerance=None, relative_tolerance=1e-4,
          parameter_tolerance=None, time_limit=None, cancel=None, device=None, memory_budget_mb=None,
          placement1=None, placement2=None, progress=None, decide=False):
    """Certified minimum distance between `moving`, moved by `motion` (a clearance.Motion)
    on top of its own placement, and `fixed`, over the motion's whole range.

    moving, fixed: what distance() takes (Part.Shapes, document objects, paths,
    prepared bodies); placement1/2 place them on top of their own placement, as
    in distance() (a prepared body's own placement is the identity). tolerance: absolute, default relative_tolerance times the
    diagonal of both parts' box. minimum_clearance: also bracket the first parameter
    where the distance reaches it (first_below), to parameter_tolerance (default 1e-4
    of the range). time_limit (s) and cancel (a callable returning True to stop) end
    the sweep early with its bounds certified as they stand (tolerance_reached False).
    progress: a callable (fraction done 0..1, text), called now and then.
    decide=True (with a minimum clearance): only pass or fail is wanted, so a range
    certified above the minimum clearance all along stops there (stop_reason
    "decided", the minimum known only to be above it); a failing one is still
    measured to the tolerance. Returns a SweepResult."""
    from .api import _body, as_point, distance
    from .shapes import placement_motion
    if not isinstance(motion, Motion):
        raise TypeError("clearance.sweep: motion must be a clearance.Motion (Motion.rotation, .translation, ...)")
    began = time.perf_counter()
    if as_point(moving) is not None or as_point(fixed) is not None:
        raise TypeError("clearance.sweep: both parts must be shapes, not points")
    body_a, base_a = _body(moving, placement1, device, "a", memory_budget_mb)
    body_b, base_b = _body(fixed, placement2, device, "b", memory_budget_mb)
    base_a, base_b = tuple(placement_motion(base_a)), placement_motion(base_b)
    local = body_a.local_box
    if local is None:
        raise ValueError("clearance.sweep: the moving part has no extent")
    placed = [apply(base_a, p) for p in corners(local)]
    box = tuple(min(p[i] for p in placed) for i in range(3)) + tuple(max(p[i] for p in placed) for i in range(3))
    motion = motion.for_box(box)
    span = motion.end - motion.start
    ptol = abs(span) * 1e-4 if parameter_tolerance is None else float(parameter_tolerance)
    if not ptol > 0:
        raise ValueError("clearance.sweep: parameter_tolerance must be positive")
    deadline = None if time_limit is None else began + float(time_limit)

    def query(t, tq, threshold=None, near=None):
        """The distance at t; near: a sample whose witnesses start the search (a neighbour's)."""
        r = distance(body_a, body_b, tolerance=tq, placement1=compose(motion.matrix(t), base_a),
                     placement2=base_b, minimum_clearance=threshold, device=device,
                     time_limit=None if deadline is None else max(1e-3, deadline - time.perf_counter()),
                     start=None if near is None else near.result)
        return _Sample(t, r)

    # The sweep's tolerance is the one a query at the start gets (the default: relative to
    # both parts' box); its queries take half, the speed bound's slack the other half.
    samples = [_Sample(motion.start, distance(body_a, body_b, tolerance=tolerance, relative_tolerance=relative_tolerance,
                                              placement1=compose(motion.matrix(motion.start), base_a),
                                              placement2=base_b, device=device))]
    tol = samples[0].result.tolerance
    tq = 0.5 * tol
    samples.append(query(motion.end, tq))
    steady = None if motion.kind == "path" else motion.speed(box)
    # The bracket's queries: fine enough to show a distance below the minimum clearance
    # an eighth of the parameter tolerance past the first contact.
    tb = min(tq, 0.125 * motion.speed(box) * ptol)

    def speed(x, y):
        return steady if steady is not None else motion.speed(box, x.t, y.t)

    def bound(x, y, v):  # the certified lower bound over [x.t, y.t], at speed bound v
        return 0.5 * (x.lower + y.lower - v * abs(y.t - x.t))

    # Over [samples[i].t, samples[i + 1].t]: the speed bound and the distance's lower bound.
    speeds = [speed(samples[0], samples[1])]
    bounds = [bound(samples[0], samples[1], speeds[0])]

    def replace(j, sample):  # sample j queried again, more finely
        samples[j] = sample
        for k in (j - 1, j):
            if 0 <= k < len(bounds):
                bounds[k] = bound(samples[k], samples[k + 1], speeds[k])
    upper = min(s.upper for s in samples)
    interfering = any(s.result.status == Status.interference for s in samples)
    m = None if minimum_clearance is None else float(minimum_clearance)
    first_below, stop, touch_searched = None, StopReason.tolerance_met, False
    if m is not None and samples[0].upper <= m + tol:
        first_below = (motion.start, motion.start)
    while True:
        pick, threshold = None, None
        if m is not None and first_below is None:  # the first interval that may reach the minimum clearance
            i = next((i for i, lb in enumerate(bounds) if lb <= m), None)
            if i is not None:
                x, y = samples[i], samples[i + 1]
                width = abs(y.t - x.t)
                vague = next((j for j in (i, i + 1) if samples[j].lower <= m < samples[j].upper
                              and samples[j].tolerance > tb), None)
                if x.upper <= m:
                    first_below = (x.t, x.t)
                elif width <= ptol and (y.upper <= m or width <= ptol / 16 and y.upper <= m + tb):
                    first_below = tuple(sorted((x.t, y.t)))
                elif vague is not None:  # an end that the bracket's finer queries may decide
                    replace(vague, query(samples[vague].t, tb, near=samples[vague]))
                    upper = min(upper, samples[vague].upper)
                    interfering = interfering or samples[vague].result.status == Status.interference
                    continue
                else:
                    pick, threshold = i, m
        if pick is None and decide and m is not None and first_below is None and min(bounds) > m:
            stop = StopReason.decided  # certified above the minimum clearance all along: it passes
            break
        if pick is None:
            worst = bounds.index(min(bounds))
            if max(0.0, bounds[worst]) < upper - tol:
                pick, threshold = worst, upper - tol
            elif upper <= tol and not interfering and not touch_searched:
                # They touch: what may touch is searched at parameter_tolerance for an interference.
                pick = next((i for i, lb in enumerate(bounds)
                             if lb <= tol and abs(samples[i + 1].t - samples[i].t) > ptol), None)
                touch_searched = pick is None
        if pick is None:
            break
        if len(samples) >= MAX_QUERIES:
            stop = "query cap"
            break
        if deadline is not None and time.perf_counter() > deadline:
            stop = StopReason.time_limit
            break
        if cancel is not None and cancel():
            stop = StopReason.cancelled
            break
        rough = next((j for j in (pick, pick + 1) if samples[j].result.stop_reason == StopReason.decided), None)
        if rough is not None:
            # An end known only as a decision (at another threshold): to the tolerance
            # first, rather than splitting the interval for want of it.
            bracket = threshold is m and m is not None and first_below is None
            replace(rough, query(samples[rough].t, tb if bracket else tq, near=samples[rough]))
            upper = min(upper, samples[rough].upper)
            interfering = interfering or samples[rough].result.status == Status.interference
            continue
        x, y = samples[pick], samples[pick + 1]
        half = 0.5 * abs(y.t - x.t)
        near = x if x.upper <= y.upper else y  # its witnesses start the middle's search
        # Both halves are settled once the middle's lower bound reaches this (see bound()).
        need = None if threshold is None else 2 * threshold + speeds[pick] * half - min(x.lower, y.lower)
        if threshold is m and m is not None and first_below is None and half <= ptol:
            s = query(0.5 * (x.t + y.t), tb, near=near)  # near the first contact: to show it, not only decide
        elif need is not None and need > 0.5 * (x.upper + y.upper):
            # The decision would likely fail (the middle is not expected above the ends'
            # mean), and a failed one is queried again: to the tolerance at once.
            s = query(0.5 * (x.t + y.t), tq, near=near)
        else:
            s = query(0.5 * (x.t + y.t), tq, None if need is None else max(need, 0.0) + tq, near=near)
            if need is not None and s.result.decision != Decision.passes:
                # Below the threshold: a point worth knowing to the tolerance (a failed
                # decision's lower bound is too loose for its neighbours to settle on).
                s = query(s.t, tq, near=s)
        samples.insert(pick + 1, s)
        speeds[pick:pick + 1] = [speed(x, s), speed(s, y)]
        bounds[pick:pick + 1] = [bound(x, s, speeds[pick]), bound(s, y, speeds[pick + 1])]
        upper = min(upper, s.upper)
        interfering = interfering or s.result.status == Status.interference
        if progress is not None and len(samples) % 50 == 0:
            progress(min(0.99, len(samples) / 2000),
                     f"{len(samples)} queries, minimum in [{max(0.0, min(bounds)):.6g}, {upper:.6g}]")

    best = min(samples, key=lambda s: s.upper)
    lower = min(max(0.0, min(bounds)), best.upper)
    statuses = {s.result.status for s in samples}
    if Status.interference in statuses:
        status = Status.interference
    elif best.upper <= tol or Status.contact in statuses:
        status = Status.contact
    elif lower > tol:
        status = Status.clear
    else:
        status = Status.undetermined
    reached = stop is StopReason.tolerance_met and best.upper - lower <= tol * (1 + 1e-9)
    return SweepResult(lower=lower, upper=best.upper, tolerance=tol, at=best.t, point1=best.result.point1,
                       point2=best.result.point2, element1=best.result.element1, element2=best.result.element2,
                       first_below=first_below, minimum_clearance=m, status=status,
                       profile=[(s.t, s.lower, s.upper) for s in samples], tolerance_reached=reached,
                       stop_reason=stop, queries=len(samples), time=time.perf_counter() - began,
                       speed=motion.speed(box), parameter_tolerance=ptol, motion=repr(motion))
