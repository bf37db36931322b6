"""Many pairs at once, as an assembly check needs them: a broadphase over the
parts' boxes (two boxes further apart than the minimum clearance are a
certified pass: their gap bounds the parts' distance from below), then for
each pair left a certified decision (the query stops as soon as its lower
bound reaches the minimum or its upper bound falls below it), and the full
interval only for the pairs that fail. Shared by clearance.analyze() and
clearance-check; results come in the order of the pairs asked for.
"""

import contextlib
import math
import threading
import time
from concurrent.futures import ThreadPoolExecutor, as_completed

from .enums import Decision, Status
from .result import distance_text
from .options import QueryOptions
from .verdict import at_limit, color_class, passes

INF = float("inf")


class Preparation:
    """One shape's prepared body, made when a pair first needs it and shared by
    every part that is this shape (instances: array elements, links to one
    source, STEP instances of one product), each placed at its own motion.
    A preparation used by one part is placed once and then only read, so its
    pairs can run at once; a shared one is placed per query, under its lock."""

    def __init__(self, prepare, twin=None):
        self._prepare, self._twin_prepare = prepare, twin  # twin: how to make the second body, if not prepare
        self.body_, self.error, self.lock = None, "", threading.RLock()
        self.shared = False
        self.twin = None  # a second body of the same shape, for a pair of two of its instances
        self.prepare_seconds, self.memory_bytes = 0.0, 0  # what preparing it took (the benchmark's stages)

    def body(self):
        """The prepared body, or None (with the reason in `error`)."""
        with self.lock:
            if self.body_ is None and not self.error:
                try:
                    t0 = time.perf_counter()
                    body = self._prepare()
                    self.prepare_seconds += time.perf_counter() - t0
                    self.memory_bytes = max(self.memory_bytes, body.summary.memory_bytes)
                    self.body_ = body
                except Exception as exc:  # noqa: BLE001 - reported per pair, the check goes on
                    self.error = str(exc) or type(exc).__name__
        return self.body_

    def second(self):
        """The twin preparation (made once): two instances of one shape in one query."""
        with self.lock:
            if self.twin is None:
                self.twin = Preparation(self._twin_prepare or self._prepare)
                self.twin.shared = True
            return self.twin

    def release(self):
        """Drops the prepared body (its last pair is done): memory follows the pairs in flight."""
        with self.lock:
            self.body_ = None
            if self.twin is not None:
                self.twin.release()


class Item:
    """One part of a check: a name and label, a box holding it (world
    coordinates, (xmin, ymin, zmin, xmax, ymax, zmax), or None when unknown),
    its motion (12 numbers, x' = R x + t) and the Preparation of its shape,
    which instances of one shape share; preparing happens at most once."""

    def __init__(self, name, label, box, prepare, motion=None, shape=None, preparation=None):
        self.name, self.label, self.box, self.motion = name, label, box, motion
        self.preparation = preparation if preparation is not None else Preparation(prepare)
        self.shape = shape  # the unprepared clearance.Shape, where known (pictures, a cluster's workers)
        self.fastener = False  # a fastener's pairs pass unless they interfere (clearance-check --fastener)

    @property
    def error(self):
        return self.preparation.error

    @error.setter
    def error(self, text):
        self.preparation.error = text

    def body(self):
        """The prepared body placed at the item's motion, or None (the reason in `error`).
        An unshared body is placed once, here; a shared one by each query (measure_pair)."""
        body = self.preparation.body()
        if body is not None and not self.preparation.shared:
            try:
                from .shapes import placement_motion  # the compiled library: see measure_pair
                body.set_placement(placement_motion(self.motion))
            except Exception as exc:  # noqa: BLE001 - a placement that is no rigid motion
                self.preparation.error = str(exc)
                return None
        return body

    def release(self):
        self.preparation.release()


def instance_items(parts, first, shape_of, prepare_of):
    """Items for parts, a (name, motion) each, where first[k] is the first part that
    is part k's shape (instances share it): shape_of(f) gives shape f's clearance.Shape
    (its box, what travels to a cluster) and prepare_of(f, shape, twin) its prepared
    body (twin: the second body, for a pair of two instances), each asked once per
    shape. A part that cannot be read becomes an Item with its error (reported per pair)."""
    items, made = [], {}
    for k, (name, motion) in enumerate(parts):
        f = first[k]
        try:
            if f not in made:
                shape = shape_of(f)
                made[f] = (shape, Preparation((lambda f, s: lambda: prepare_of(f, s, False))(f, shape),
                                              twin=(lambda f, s: lambda: prepare_of(f, s, True))(f, shape)))
            shape, preparation = made[f]
            items.append(Item(name, name, placed_box(shape.box, motion), None, motion, shape=shape,
                              preparation=preparation))
        except Exception as exc:  # noqa: BLE001 - reported per pair, the check goes on
            broken = Item(name, name, None, None)
            broken.error = str(exc) or type(exc).__name__
            items.append(broken)
    return items


def share(items):
    """Marks the preparations that several items use as shared (placed per query)."""
    count = {}
    for it in items:
        count[id(it.preparation)] = count.get(id(it.preparation), 0) + 1
    for it in items:
        it.preparation.shared = it.preparation.shared or count[id(it.preparation)] > 1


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

    status = Status.clear
    upper = distance = INF
    tolerance = 0.0
    tolerance_reached = False
    stop_reason = "boxes apart"
    decision = Decision.passes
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
              "stop_reason": "", "status": Status.error, "decision": None, "point1": None, "point2": None,
              "element1": None, "element2": None, "face1": None, "face2": None, "uv1": None, "uv2": None,
              "t1": None, "t2": None, "overlap_volume": None, "model_tolerance": None, "stats": {}, "warnings": [],
              "classified_by": None, "overlap_problem": None, "inner_point": None, "inner_depth": None,
              "depth": None, "depth_direction": None}


def pair_row(label1, label2, result, minimum_clearance, seconds=0.0, error="", fastener=False):
    """One pair as every table takes it (clearance-check's JSON, JUnit, HTML, the
    analysis's table): the labels, the result's fields (Result.as_dict), the verdict
    at the minimum clearance; `error` set (and `passes` False) when the pair was
    not measured. A pair only decided (its interval did not meet the tolerance)
    has no `distance` (None): its certified `lower` is what it shows (">= lower"),
    never its upper bound. fastener: one part is a fastener, and the pair passes
    unless it interferes."""
    row = dict(_BLANK_ROW)
    row.update(result.as_dict() if result is not None else {"stop_reason": error})
    status, lower, upper, tolerance = row["status"], row["lower"], row["upper"], row["tolerance"] or 0.0
    if not row["tolerance_reached"]:
        row["distance"] = None
    ok = result is not None and passes(status, lower, minimum_clearance, upper, tolerance, fastener)
    row.update(label1=label1, label2=label2, minimum_clearance=minimum_clearance, seconds=seconds, passes=ok,
               at_limit=result is not None and status == Status.clear and at_limit(lower, upper, minimum_clearance, tolerance),
               verdict=color_class(status, ok) if result is not None else str(Status.error),
               fastener=fastener, measured=result is not None and not isinstance(result, BoxResult),
               warnings=list(row["warnings"]), error=error if result is None else "")
    return row


def distance_shown(row):
    """A row's distance as a reader takes it (result.distance_text): a row's
    distance is None where its interval did not meet the tolerance."""
    return distance_text(row["status"], row["distance"], row["lower"], row["distance"] is not None)


def failing(result, minimum_clearance):
    """A measured result below the minimum clearance or interfering (None: not measured)."""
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
    the tolerance when it fails. Shared preparations are held, in a fixed order,
    while they are placed and queried."""
    # The compiled library only when a pair is measured: the reports (pair_row) and
    # analysis.py, which old documents' analysis groups import, need this module without it.
    from .api import distance
    t0 = time.perf_counter()
    pa, pb = a.preparation, b.preparation
    if pa is pb:
        pb = pa.second()
    held = sorted((p for p in (pa, pb) if p.shared), key=id)
    with contextlib.ExitStack() as stack:
        for p in held:
            stack.enter_context(p.lock)
        ba = a.body()
        bb = b.body() if pb is b.preparation else pb.body()
        if ba is None or bb is None:
            return None, 0.0, (pa if ba is None else pb).error
        try:
            # Unshared bodies already have their placements (Item.body): setting them changes nothing.
            placed = dict(QueryOptions.of(request).as_kwargs(), placement1=a.motion, placement2=b.motion)
            # Asked of the query that measures the pair, not of the decision before it.
            depth, overlap = placed.pop("depth"), placed.pop("overlap")
            r = distance(ba, bb, minimum_clearance=None if all_distances else minimum_clearance,
                         depth=depth and all_distances, overlap=overlap and all_distances, **placed)
            if r.decision == Decision.fails:  # the failing pairs get their whole interval
                r = distance(ba, bb, depth=depth, overlap=overlap, **placed)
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
    core releases the GIL; each shape's body is prepared once, a part's own body
    placed once and then only read, a shared one placed per query under its
    lock); the results are the same as with one, in the same order. A shape's
    body is dropped after its last pair."""
    request = QueryOptions.of(request)
    out, order = broadphase(parts, pairs, minimum_clearance, all_distances)

    # Pairs left per shape: its body goes when its last pair is done (1000 parts of
    # 0.7 MiB each need not all be held at once).
    share(parts)
    left = {}
    for k in order:
        for i in pairs[k]:
            left[id(parts[i].preparation)] = left.get(id(parts[i].preparation), 0) + 1
    counting = threading.Lock()

    def measure(k):
        result = measure_pair(parts[pairs[k][0]], parts[pairs[k][1]], request, minimum_clearance, all_distances)
        with counting:
            for i in pairs[k]:
                key = id(parts[i].preparation)
                left[key] -= 1
                if left[key] == 0:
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
