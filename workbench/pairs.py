"""Many pairs at once, as an assembly check needs them: a broadphase over the
parts' boxes (two boxes further apart than the minimum clearance are a
certified pass: their gap bounds the parts' distance from below), then for
each pair left a certified decision (the query stops as soon as its lower
bound reaches the minimum or its upper bound falls below it), and the full
interval only for the pairs that fail. Shared by clearance.analyze() and
clearance-check; results come in the order of the pairs asked for.
"""

import math
import threading
import time

INF = float("inf")


class Item:
    """One part of a check: a name and label, a box holding it (world
    coordinates, (xmin, ymin, zmin, xmax, ymax, zmax), or None when unknown),
    and how to get its prepared body and placement (motion: 12 numbers, x' = R x + t)
    when a pair needs it; preparing happens at most once."""

    def __init__(self, name, label, box, prepare, motion=None, shape=None):
        self.name, self.label, self.box = name, label, box
        self._prepare, self.motion = prepare, motion
        self._body, self.error, self._lock = None, "", threading.Lock()
        self.prepare_seconds, self.memory_bytes = 0.0, 0  # what preparing it took (the benchmark's stages)
        self.shape = shape  # the unprepared clearance.Shape, where known (pictures, a cluster's workers)

    def body(self):
        """The prepared body, placed at the item's motion, or None (with the reason in
        `error`). The placement is set once, here: a check's queries then only read
        the body, so pairs sharing it can run at once (check(jobs=N))."""
        with self._lock:
            if self._body is None and not self.error:
                try:
                    from .shapes import placement_motion
                    t0 = time.perf_counter()
                    body = self._prepare()
                    body.set_placement(placement_motion(self.motion))
                    self.prepare_seconds += time.perf_counter() - t0
                    self.memory_bytes = max(self.memory_bytes, body.summary.memory_bytes)
                    self._body = body
                except Exception as exc:  # noqa: BLE001 - reported per pair, the check goes on
                    self.error = str(exc) or type(exc).__name__
        return self._body

    def release(self):
        """Drops the prepared body (its last pair is done): memory follows the pairs in flight."""
        with self._lock:
            self._body = None


def placed_box(box, motion):
    """The box holding a local box after the motion (its eight corners moved)."""
    if box is None or motion is None:
        return box
    lo, hi = box[:3], box[3:]
    xs = []
    for c in range(8):
        p = (hi[0] if c & 1 else lo[0], hi[1] if c & 2 else lo[1], hi[2] if c & 4 else lo[2])
        xs.append(tuple(motion[3 * k] * p[0] + motion[3 * k + 1] * p[1] + motion[3 * k + 2] * p[2] + motion[9 + k]
                        for k in range(3)))
    # Grown by a hair for the rounding of the motion.
    hair = 1e-12 * max(1.0, max(abs(v) for x in xs for v in x))
    return tuple(min(x[k] for x in xs) - hair for k in range(3)) + tuple(max(x[k] for x in xs) + hair for k in range(3))


def box_gap(a, b):
    """The distance between two boxes: a lower bound of anything inside them (0 when unknown)."""
    if a is None or b is None:
        return 0.0
    g = [max(0.0, a[k] - b[3 + k], b[k] - a[3 + k]) for k in range(3)]
    return math.sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2])


def decided_by_boxes(gap, minimum_clearance):
    """Boxes apart and at least the minimum clearance apart: the pair passes. Boxes
    that touch decide nothing, even for a minimum of 0 (the parts may interfere)."""
    return gap > 0 and gap >= minimum_clearance


def near_pairs(boxes, minimum_clearance):
    """Index pairs (i < j) their boxes do not decide (decided_by_boxes): sweep and
    prune along x, then the exact box gap. A None box is near everything."""
    unknown = [i for i, b in enumerate(boxes) if b is None]
    known = sorted((i for i, b in enumerate(boxes) if b is not None), key=lambda i: boxes[i][0])
    near = set()
    for n, i in enumerate(known):
        bi = boxes[i]
        for j in known[n + 1:]:
            if decided_by_boxes(boxes[j][0] - bi[3], minimum_clearance):
                break  # sorted by xmin: every later box starts further away along x
            if not decided_by_boxes(box_gap(bi, boxes[j]), minimum_clearance):
                near.add((min(i, j), max(i, j)))
    for i in unknown:
        for j in range(len(boxes)):
            if j != i:
                near.add((min(i, j), max(i, j)))
    return near


class BoxResult:
    """A pair decided by its parts' boxes alone: `lower` is their gap, a
    certified lower bound of the distance, which is not measured further."""

    status = "clear"
    upper = distance = INF
    tolerance = 0.0
    tolerance_reached = False
    stop_reason = "boxes apart"
    decision = "pass"
    element1 = element2 = point1 = point2 = face1 = face2 = uv1 = uv2 = t1 = t2 = None
    overlap_volume = None
    theorem1_bound = theorem2_bound = 0.0
    witness_offsets = (0.0, 0.0)
    model_tolerance = None
    warnings = ()
    stats = None
    __slots__ = ("lower",)  # a large assembly holds hundreds of thousands of these

    def __init__(self, lower):
        self.lower = lower

    def as_dict(self):
        return {"distance": None, "lower": self.lower, "upper": None, "tolerance": None, "tolerance_reached": False,
                "stop_reason": self.stop_reason, "status": self.status, "decision": self.decision,
                "point1": None, "point2": None, "element1": None, "element2": None, "warnings": []}

    def __repr__(self):
        return f"<clearance.BoxResult clear: boxes {self.lower:.9g} apart>"


# What a pair's row holds when its result does not say (a pair passed on its boxes, or not measured).
_BLANK_ROW = {"distance": None, "lower": None, "upper": None, "tolerance": None, "tolerance_reached": False,
              "stop_reason": "", "status": "error", "decision": None, "point1": None, "point2": None,
              "element1": None, "element2": None, "face1": None, "face2": None, "uv1": None, "uv2": None,
              "t1": None, "t2": None, "overlap_volume": None, "model_tolerance": None, "stats": {}, "warnings": []}


def pair_row(label1, label2, result, minimum_clearance, seconds=0.0, error=""):
    """One pair as every table takes it (clearance-check's JSON, JUnit, HTML, the
    analysis's table): the labels, the result's fields (Result.as_dict), the verdict
    at the minimum clearance; `error` set (and `passes` False) when the pair was
    not measured."""
    from .settings import at_limit, passes
    row = dict(_BLANK_ROW)
    row.update(result.as_dict() if result is not None else {"stop_reason": error})
    status, lower, upper, tolerance = row["status"], row["lower"], row["upper"], row["tolerance"] or 0.0
    row.update(label1=label1, label2=label2, minimum_clearance=minimum_clearance, seconds=seconds,
               passes=result is not None and passes(status, lower, minimum_clearance, upper, tolerance),
               at_limit=result is not None and status == "clear" and at_limit(lower, upper, minimum_clearance, tolerance),
               measured=result is not None and not isinstance(result, BoxResult),
               warnings=list(row["warnings"]), error=error if result is None else "")
    return row


def failing(result, minimum_clearance):
    """A measured result below the minimum clearance or interfering (None: not measured)."""
    from .settings import passes
    return result is not None and not passes(result.status, result.lower, minimum_clearance, result.upper,
                                             result.tolerance)


def broadphase(parts, pairs, minimum_clearance, all_distances):
    """(out, near): out[k] is (BoxResult, 0, "") for each pair k its parts' boxes
    decide (None for the others), near the indices k of the pairs left to measure,
    in order. With all_distances the boxes decide nothing."""
    out = [None] * len(pairs)
    if all_distances:
        return out, list(range(len(pairs)))
    near = []
    for k, (i, j) in enumerate(pairs):
        gap = box_gap(parts[i].box, parts[j].box)
        if decided_by_boxes(gap, minimum_clearance):
            out[k] = (BoxResult(gap), 0.0, "")
        else:
            near.append(k)
    return out, near


def measure_pair(a, b, request, minimum_clearance, all_distances):
    """One near pair of Items: (result, seconds, error). Decided at the minimum
    clearance (or measured to the tolerance with all_distances), and measured to
    the tolerance when it fails."""
    from .api import distance
    t0 = time.perf_counter()
    ba, bb = a.body(), b.body()
    if ba is None or bb is None:
        return None, 0.0, (a if ba is None else b).error
    try:
        # The placements the bodies already have (Item.body): setting them changes nothing.
        placed = dict(request, placement1=a.motion, placement2=b.motion)
        r = distance(ba, bb, minimum_clearance=None if all_distances else minimum_clearance, **placed)
        if r.decision == "fail":  # the failing pairs get their whole interval
            r = distance(ba, bb, **placed)
        return r, time.perf_counter() - t0, ""
    except Exception as exc:  # noqa: BLE001 - reported per pair, the check goes on
        return None, time.perf_counter() - t0, str(exc)


def check(parts, pairs, minimum_clearance=0.0, request=None, all_distances=False, progress=None, cancel=None,
          jobs=1):
    """Checks the index pairs of `parts`: [(result, seconds, error)] in the order of
    `pairs` (result None on an error). With all_distances the boxes decide nothing
    and every pair is measured to the tolerance; otherwise pairs whose boxes are
    at least `minimum_clearance` apart pass as BoxResults, the others are decided
    at the minimum clearance, and those that fail are measured to the tolerance.
    progress(done, total, failed, k) is called as pairs are measured (done of the
    total pairs to measure are, `failed` of them below the minimum or interfering;
    k the pair measured next, or just measured with jobs > 1) and once at the end
    with k None; cancel() returning True stops (the pairs left get the error "not
    done"). jobs > 1 measures that many pairs at once on a pool of threads (the
    core releases the GIL; each part's body is prepared and placed once, then
    only read); the results are the same as with one, in the same order. A
    part's body is dropped after its last pair."""
    request = dict(request or {})
    out, order = broadphase(parts, pairs, minimum_clearance, all_distances)

    # Pairs left per part: a part's body goes when its last pair is done (1000 parts of
    # 0.7 MiB each need not all be held at once).
    left = {}
    for k in order:
        for i in pairs[k]:
            left[i] = left.get(i, 0) + 1
    counting = threading.Lock()

    def measure(k):
        result = measure_pair(parts[pairs[k][0]], parts[pairs[k][1]], request, minimum_clearance, all_distances)
        with counting:
            for i in pairs[k]:
                left[i] -= 1
                if left[i] == 0:
                    parts[i].release()
        return result

    def fails(result):
        return failing(result[0], minimum_clearance)

    failed = 0
    if jobs <= 1:
        for n, k in enumerate(order):
            if progress:
                progress(n, len(order), failed, k)
            if cancel and cancel():
                for m in order[n:]:
                    out[m] = (None, 0.0, "not done (cancelled)")
                break
            out[k] = measure(k)
            failed += fails(out[k])
    else:
        from concurrent.futures import ThreadPoolExecutor, as_completed
        with ThreadPoolExecutor(max_workers=jobs) as pool:
            running = {pool.submit(measure, k): k for k in order}
            for n, done in enumerate(as_completed(running)):
                k = running[done]
                out[k] = done.result()
                failed += fails(out[k])
                if progress:
                    progress(n + 1, len(order), failed, k)
                if cancel and cancel():
                    for f in running:
                        f.cancel()
                    break
        for k in order:
            if out[k] is None:
                out[k] = (None, 0.0, "not done (cancelled)")
    if progress:
        progress(len(order), len(order), failed, None)
    return out
