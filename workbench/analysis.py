"""Clearance analysis of many parts: every pair among the given objects, or the
given objects against others; results sorted by distance, exported to CSV or
JSON, and kept in the document as Clearance objects in a group that also
remembers the analysis settings and exclusions.

    results = clearance.analyze(doc.Objects, minimum_clearance=0.5)
    clearance.export_csv(results, "clearance.csv")
"""

import csv
import json
import time

import FreeCAD

from . import settings

GROUP_TYPE = "Clearance::Analysis"


class PairResult:
    """One analysed pair: object1, object2, the clearance.Result (None on
    error, with the message in `error`), whether it passes the minimum
    clearance, and the seconds it took."""

    def __init__(self, object1, object2, result, minimum_clearance, seconds, error=""):
        self.object1, self.object2, self.result, self.error, self.seconds = object1, object2, result, error, seconds
        self.minimum_clearance = minimum_clearance
        status = result.status if result else "error"
        self.status = status
        self.passes = settings.passes(status, result.lower if result else 0.0, minimum_clearance)
        self.verdict = settings.verdict(status, result.lower if result else 0.0, minimum_clearance)

    @property
    def distance(self):
        return self.result.distance if self.result else float("inf")

    @property
    def label(self):
        return f"{self.object1.Label} - {self.object2.Label}"

    def as_dict(self):
        r = self.result
        return {"object1": self.object1.Name, "label1": self.object1.Label,
                "object2": self.object2.Name, "label2": self.object2.Label,
                "distance": r.distance if r else None, "lower": r.lower if r else None,
                "upper": r.upper if r else None, "status": self.status, "passes": self.passes,
                "minimum_clearance": self.minimum_clearance,
                "element1": r.element1 if r else None, "element2": r.element2 if r else None,
                "point1": list(r.point1) if r else None, "point2": list(r.point2) if r else None,
                "tolerance_reached": r.tolerance_reached if r else False,
                "stop_reason": r.stop_reason if r else self.error, "seconds": self.seconds,
                "warnings": r.warnings if r else []}

    def __repr__(self):
        if not self.result:
            return f"<clearance.PairResult {self.label}: error: {self.error}>"
        return (f"<clearance.PairResult {self.label}: {self.status} {self.distance:.6g} "
                f"[{self.result.lower:.6g}, {self.result.upper:.6g}]{'' if self.passes else ' FAIL'}>")


def _passive_parent(p):
    """A parent that holds or measures an object without consuming it as a feature's input."""
    from .feature import is_clearance
    return (p.isDerivedFrom("App::DocumentObjectGroup") or p.isDerivedFrom("App::Part")
            or p.isDerivedFrom("App::Origin") or p.isDerivedFrom("App::Link") or is_clearance(p))


def parts(doc_or_objects):
    """The objects that are parts of an assembly: those with a non-empty shape
    holding a solid, shell or face, that are not a feature's input (a Cut's
    tool, a Body's features), not containers, not Clearance objects."""
    objects = doc_or_objects.Objects if hasattr(doc_or_objects, "Objects") else list(doc_or_objects)
    out = []
    for obj in objects:
        shape = getattr(obj, "Shape", None)
        if shape is None or shape.isNull() or not shape.Faces:
            continue
        if obj.isDerivedFrom("App::Part") or obj.isDerivedFrom("PartDesign::Feature") \
                or obj.isDerivedFrom("App::DocumentObjectGroup"):
            continue
        if any(not _passive_parent(p) for p in obj.InList):
            continue
        out.append(obj)
    return out


def _name(x):
    return x if isinstance(x, str) else x.Name


def _excluded(exclude):
    """(objects, pairs) named by exclude: objects or names, and 2-tuples of them."""
    objects, pairs = set(), set()
    for e in exclude or ():
        if isinstance(e, (tuple, list)) and len(e) == 2:
            pairs.add(frozenset((_name(e[0]), _name(e[1]))))
        else:
            objects.add(_name(e))
    return objects, pairs


def pairs_to_check(objects, against=None, exclude=()):
    """The (a, b) object pairs an analysis measures, exclusions applied."""
    skip_objects, skip_pairs = _excluded(exclude)
    objects = [o for o in objects if o.Name not in skip_objects]
    if against is None:
        pairs = [(objects[i], objects[j]) for i in range(len(objects)) for j in range(i + 1, len(objects))]
    else:
        others = [o for o in against if o.Name not in skip_objects and o not in objects]
        pairs = [(a, b) for a in objects for b in others]
    return [(a, b) for a, b in pairs if frozenset((a.Name, b.Name)) not in skip_pairs]


def analyze(objects, against=None, minimum_clearance=0.0, exclude=(), tolerance=None, relative_tolerance=None,
            device=None, time_limit=None, progress=None, cancel=None):
    """Certified clearance of every pair among `objects` (or of each of them
    against each of `against`), sorted by distance (errors last).

    exclude: objects (or names) to leave out, and (a, b) pairs to skip.
    tolerance / relative_tolerance / device / time_limit: as clearance.distance,
    defaulting to the preferences. progress(done, total, label) is called
    before each pair; cancel() returning True stops the analysis (the pairs done
    so far are returned). Each object is prepared once, whatever its pairs."""
    from . import api
    from .shapes import placed_input
    objects = parts(objects)
    against = parts(against) if against is not None else None
    todo = pairs_to_check(objects, against, exclude)
    rel = relative_tolerance if relative_tolerance is not None else settings.relative_tolerance()
    device = device if device is not None else settings.device()
    prepared = {}  # Name -> (body, placement) or the error message

    def body_of(obj):
        if obj.Name not in prepared:
            try:
                found = placed_input(obj)
                # Through the query cache: a second analysis of unchanged parts prepares nothing.
                body = api._prepared(found[1], device, obj.Name, settings.memory_budget_mb() or None)
                prepared[obj.Name] = (body, found[2])
            except Exception as exc:  # noqa: BLE001 - reported per pair, the analysis goes on
                prepared[obj.Name] = str(exc)
        return prepared[obj.Name]

    results = []
    for k, (a, b) in enumerate(todo):
        if cancel and cancel():
            break
        if progress:
            progress(k, len(todo), f"{a.Label} - {b.Label}")
        t0 = time.perf_counter()
        ba, bb = body_of(a), body_of(b)
        if isinstance(ba, str) or isinstance(bb, str):
            error = ba if isinstance(ba, str) else bb
            results.append(PairResult(a, b, None, minimum_clearance, 0.0, error))
            continue
        try:
            r = api.distance(ba[0], bb[0], tolerance=tolerance, relative_tolerance=rel, placement1=ba[1],
                             placement2=bb[1], time_limit=time_limit, cancel=cancel,
                             memory_budget_mb=settings.memory_budget_mb() or None)
            results.append(PairResult(a, b, r, minimum_clearance, time.perf_counter() - t0))
        except Exception as exc:  # noqa: BLE001
            results.append(PairResult(a, b, None, minimum_clearance, time.perf_counter() - t0, str(exc)))
    if progress:
        progress(len(results), len(todo), "")
    results.sort(key=lambda p: (p.result is None, p.distance))
    return results


CSV_COLUMNS = ["label1", "label2", "distance", "lower", "upper", "status", "passes", "minimum_clearance",
               "element1", "element2", "tolerance_reached", "stop_reason", "seconds", "object1", "object2"]


def export_csv(results, path):
    """Writes the results table as CSV (one row per pair, CSV_COLUMNS)."""
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_COLUMNS, extrasaction="ignore")
        w.writeheader()
        for p in results:
            w.writerow(p.as_dict())


def export_json(results, path):
    """Writes {"pairs": [...], "failed": N} as JSON."""
    rows = [p.as_dict() for p in results]
    with open(path, "w") as f:
        json.dump({"pairs": rows, "failed": sum(1 for r in rows if not r["passes"])}, f, indent=2)


class AnalysisGroup:
    """Proxy of the group that keeps an analysis's Clearance objects and its
    settings (App::DocumentObjectGroupPython)."""

    def __init__(self, fp):
        self.Type = GROUP_TYPE
        fp.Proxy = self
        fp.addProperty("App::PropertyLength", "MinimumClearance", "Analysis", "Smallest acceptable distance")
        fp.addProperty("App::PropertyFloat", "RelativeTolerance", "Analysis", "Certified tolerance, relative")
        fp.addProperty("App::PropertyBool", "AgainstRest", "Analysis",
                       "Selection against the rest of the document (else: the selection among itself)")
        fp.addProperty("App::PropertyLinkListGlobal", "Selection", "Analysis", "The objects analysed")
        fp.addProperty("App::PropertyStringList", "Exclusions", "Analysis",
                       "Objects ('Name') and pairs ('Name1|Name2') left out")
        fp.RelativeTolerance = settings.relative_tolerance()

    def dumps(self):
        return None

    def loads(self, state):
        self.Type = GROUP_TYPE

    __getstate__ = dumps
    __setstate__ = loads


def exclusions_from_strings(items):
    """Exclusions as analyze() takes them, from the group's strings."""
    out = []
    for s in items:
        out.append(tuple(s.split("|", 1)) if "|" in s else s)
    return out


def exclusions_to_strings(exclude):
    return [f"{_name(e[0])}|{_name(e[1])}" if isinstance(e, (tuple, list)) else _name(e) for e in exclude]


def analysis_group(doc, create=True):
    """The document's analysis group (settings, exclusions, results), made when missing."""
    for obj in doc.Objects:
        if getattr(getattr(obj, "Proxy", None), "Type", None) == GROUP_TYPE:
            return obj
    if not create:
        return None
    group = doc.addObject("App::DocumentObjectGroupPython", "ClearanceAnalysis")
    AnalysisGroup(group)
    group.Label = "Clearance analysis"
    if FreeCAD.GuiUp:
        group.ViewObject.Proxy = 0  # the plain group look
    return group


def keep_in_document(results, doc, settings_from=None):
    """Replaces the analysis group's Clearance objects with one per analysed
    pair, holding its result (no recompute needed). One undo step. Returns the group."""
    from .feature import ClearancePair, is_clearance
    doc.openTransaction("Clearance analysis")
    try:
        group = analysis_group(doc)
        for old in [o for o in group.Group if is_clearance(o)]:
            doc.removeObject(old.Name)
        for p in results:
            if p.result is None:
                continue
            fp = doc.addObject("App::FeaturePython", "Clearance")
            ClearancePair(fp)
            fp.Object1 = (p.object1, [])
            fp.Object2 = (p.object2, [])
            fp.MinimumClearance = p.minimum_clearance
            fp.Label = f"Clearance {p.label}"
            fp.Proxy.apply(fp, p.result, p.seconds)
            group.addObject(fp)
            if FreeCAD.GuiUp:
                from .gui.view_provider import ViewProviderClearance
                ViewProviderClearance(fp.ViewObject)
            fp.purgeTouched()
    except Exception:
        doc.abortTransaction()
        raise
    doc.commitTransaction()
    return group
