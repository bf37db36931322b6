"""Clearance analysis of many parts: every pair among the given objects, or the
given objects against others; results sorted by distance, exported to CSV or
JSON or an HTML report with pictures, and kept in the document as Clearance objects in a group that also
remembers the analysis settings and exclusions.

    results = clearance.analyze(doc.Objects, minimum_clearance=0.5)
    clearance.export_csv(results, "clearance.csv")
"""

import csv
import json

import FreeCAD
from FreeCAD import Qt

from . import settings
from .pairs import INF, BoxResult, distance_shown, pair_row

GROUP_TYPE = "Clearance::Analysis"
QT_TRANSLATE_NOOP = Qt.QT_TRANSLATE_NOOP  # marks strings for translation; FreeCAD translates at display


class PairResult:
    """One analysed pair: object1, object2 (clearance.document.DocumentPart:
    `.name` its label path), the clearance.Result (a clearance.pairs.BoxResult
    when the parts' boxes alone show that it passes; None on an error, with the
    message in `error`), whether it passes the minimum clearance, and the
    seconds it took. `fastener`: one of the parts is a fastener (it passes
    unless it interferes)."""

    def __init__(self, object1, object2, result, minimum_clearance, seconds, error="", fastener=False):
        self.object1, self.object2, self.result, self.error, self.seconds = object1, object2, result, error, seconds
        self.minimum_clearance, self.fastener = minimum_clearance, fastener
        self.row = pair_row(object1.name, object2.name, result, minimum_clearance, seconds, error, fastener)
        self.status = self.row["status"]
        self.passes, self.verdict, self.at_limit = self.row["passes"], self.row["verdict"], self.row["at_limit"]

    @property
    def distance(self):
        """The measured distance (the certified upper bound of an interval that met
        the tolerance); None for a pair only decided (see `lower`), infinite when
        only the boxes were looked at."""
        if not self.result:
            return INF
        return self.row["distance"] if self.measured else INF

    @property
    def lower(self):
        return self.row["lower"]

    @property
    def measured(self):
        """Whether the pair was measured (not passed on its parts' boxes alone)."""
        return self.result is not None and not isinstance(self.result, BoxResult)

    @property
    def label(self):
        return f"{self.object1.name} - {self.object2.name}"

    def sort_key(self):
        """Errors last; measured pairs by their certified lower bound, then box-passed pairs by their boxes' gap."""
        return (self.result is None, not self.measured, self.result.lower if self.result else 0.0)

    def as_dict(self):
        """The pair as the reports take it (clearance.pairs.pair_row), with the parts' names."""
        row = dict(self.row)
        row.update(object1=self.object1.name, object2=self.object2.name)
        return row

    def __repr__(self):
        if not self.result:
            return f"<clearance.PairResult {self.label}: error: {self.error}>"
        if not self.measured:
            return f"<clearance.PairResult {self.label}: clear, boxes {self.result.lower:.6g} apart>"
        shown = distance_shown(self.row)
        return (f"<clearance.PairResult {self.label}: {self.status} {shown} "
                f"[{self.result.lower:.6g}, {self.result.upper:.6g}]{'' if self.passes else ' FAIL'}"
                f"{' (at the limit)' if self.at_limit else ''}>")


def parts(source, include_hidden=False):
    """The parts of a document or of a selection (clearance.document.parts).
    Raises clearance.InputError naming every object the walk could not
    evaluate (a broken link, a shape FreeCAD cannot make): no part goes
    missing without a word."""
    from .core import InputError
    from .document import parts as document_parts
    errors = []
    found = document_parts(source, include_hidden, errors)
    if errors:
        raise InputError("clearance: " + "; ".join(f"{name}: {why}" for name, why in errors))
    return found


def _name(x):
    return x if isinstance(x, str) else getattr(x, "Name", str(x))


def pairs_to_check(objects, against=None, exclude=(), components=False):
    """The (a, b) part pairs an analysis measures, exclusions applied. exclude:
    globs on part names, objects, and 2-tuples of them (a pair left out).
    components: only pairs between different top-level components (a
    sub-assembly is one component; clearance.document.component_names)."""
    from .document import named_by
    singles = [e for e in exclude or () if not (isinstance(e, (tuple, list)) and len(e) == 2)]
    pairs_out = [e for e in exclude or () if isinstance(e, (tuple, list)) and len(e) == 2]

    def kept(ps):
        return [p for p in ps if not any(named_by(p, e) for e in singles)]

    objects = kept(objects)
    if against is None:
        pairs = [(objects[i], objects[j]) for i in range(len(objects)) for j in range(i + 1, len(objects))]
    else:
        chosen = {p.where for p in objects}  # by their place in the tree: names of two walks may differ (#N)
        others = [p for p in kept(against) if p.where not in chosen]
        pairs = [(a, b) for a in objects for b in others]
    if components:
        from .document import component_names
        everyone = objects + (others if against is not None else [])
        of = dict(zip((p.where for p in everyone), component_names(everyone)))
        pairs = [(a, b) for a, b in pairs if of[a.where] != of[b.where]]

    def skipped(a, b):
        return any((named_by(a, x) and named_by(b, y)) or (named_by(a, y) and named_by(b, x))
                   for x, y in pairs_out)
    return [(a, b) for a, b in pairs if not skipped(a, b)]


def analyze(objects, against=None, minimum_clearance=0.0, exclude=(), tolerance=None, relative_tolerance=None,
            device=None, time_limit=None, progress=None, cancel=None, all_distances=False, jobs=1, client=None,
            include_hidden=False, components=False, fasteners=()):
    """Certified clearance of every pair among the parts of `objects` (or of each
    of them against each part of `against`), sorted by distance (errors last).

    objects, against: a document, its Objects, or a selection of objects; their
    parts are what clearance.document.parts finds (bodies, Part features, link
    and array elements, the solids of a merged import, placed through every
    container and link; containers are never parts, hidden objects are left out
    unless include_hidden). Parts that are one shape share one preparation.

    Pairs whose parts' boxes lie at least `minimum_clearance` apart (and apart at
    all) pass without a query: their result is a clearance.pairs.BoxResult whose
    `lower` is the boxes' gap. The others are decided at the minimum clearance
    (clearance.distance's minimum_clearance), and those that fail are measured to
    the tolerance. all_distances=True measures every pair to the tolerance instead.

    exclude: globs on part names (label paths such as 'Assembly/Bolts[2]', or
    their last label such as 'nut*'), objects (every part under them), and
    (a, b) pairs of these to skip. components=True treats each sub-assembly
    as one component: only pairs between the top-level components are checked.
    fasteners: globs (as exclude) or objects (a group of them) naming fasteners,
    and "auto" for the Fasteners workbench's objects and objects with a true
    `Fastener` property: a pair with one passes unless it interferes (a bolt's
    contact with its hole passes at any minimum clearance, its interference
    still fails).
    tolerance / relative_tolerance / device / time_limit (seconds per pair): as
    clearance.distance, defaulting to the preferences. progress(done, total, label)
    is called before each measured pair; cancel() returning True stops the analysis
    (the pairs not measured are reported with the error "not done"). progress=True
    shows it where the user is: the open analysis panel (whose Cancel then stops
    it), else FreeCAD's status bar, else the console. jobs > 1 measures that many
    pairs at once (threads; same results, same order); progress and cancel are then
    called from this thread as pairs finish. client: a Dask distributed Client;
    the pairs are then measured on its cluster (clearance.cluster), with the same
    answers, and cancel is not polled."""
    from . import api
    from .document import instances
    from .pairs import check, instance_items
    from .shapes import placement_motion
    if progress is True:
        progress, shown_cancel = _progress_where_the_user_is()
        cancel = cancel or shown_cancel
    found = parts(objects, include_hidden)
    others = parts(against, include_hidden) if against is not None else None
    todo = pairs_to_check(found, others, exclude, components)
    rel = relative_tolerance if relative_tolerance is not None else settings.relative_tolerance()
    device = device if device is not None else settings.device()
    time_limit = time_limit if time_limit is not None else settings.time_limit()
    budget = settings.memory_budget_mb() or None

    index, used = {}, []
    for part in [p for pair in todo for p in pair]:
        if part.where not in index:
            index[part.where] = len(used)
            used.append(part)

    def prepare(f, shape, twin):
        # Through the prepared-body cache: a second analysis of unchanged parts prepares nothing.
        return api.prepared(used[f].shape, device, ("analysis", used[f].where, twin), budget)

    items = instance_items([(p.name, placement_motion(p.placement)) for p in used], instances(used),
                           lambda f: api.read(used[f].shape), prepare)

    pairs = [(index[a.where], index[b.where]) for a, b in todo]
    # With jobs > 1 the queries run on other threads: cancel (which may touch the GUI) is polled here, between pairs.
    request = {"tolerance": tolerance, "relative_tolerance": rel, "time_limit": time_limit,
               "cancel": cancel if jobs <= 1 else None,
               "memory_budget_mb": budget}

    def report(done, total, failed, k):
        if progress:
            progress(done, total, f"{todo[k][0].name} - {todo[k][1].name}" if k is not None else "")

    if client is not None:
        from . import cluster
        outcome = cluster.check(client, items, pairs, [it.shape for it in items], minimum_clearance, request,
                                all_distances, progress=report, device=device)
    else:
        outcome = check(items, pairs, minimum_clearance, request, all_distances, progress=report, cancel=cancel,
                        jobs=jobs)
    from .document import is_fastener
    results = [PairResult(a, b, r, minimum_clearance, seconds, error,
                          fastener=is_fastener(a, fasteners) or is_fastener(b, fasteners))
               for (a, b), (r, seconds, error) in zip(todo, outcome)]
    results.sort(key=PairResult.sort_key)
    return results


def _progress_where_the_user_is():
    """(progress, cancel) for progress=True: the open analysis panel's bar and
    Cancel button, else the status bar, else a console line per tenth."""
    if FreeCAD.GuiUp:
        from .gui.analysis_panel import AnalysisPanel
        panel = AnalysisPanel.current
        if panel is not None and panel.running:
            return panel.show_progress, panel.cancel_requested
        import FreeCADGui
        from PySide import QtGui

        def status(done, total, label):
            FreeCADGui.getMainWindow().statusBar().showMessage(f"Clearance analysis: {done}/{total} {label}")
            QtGui.QApplication.processEvents()
        return status, None
    shown = set()

    def console(done, total, label):
        tenth = 10 * done // max(total, 1)
        if tenth not in shown:
            shown.add(tenth)
            FreeCAD.Console.PrintMessage(f"Clearance analysis: {done}/{total} pairs measured\n")
    return console, None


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


def export_report(results, folder, title="Clearance analysis"):
    """Writes folder/index.html: the table of every pair and a picture of each
    failing pair around its closest points (clearance.html_report). Returns the page."""
    from .html_report import write_report
    objects = {o.name: o for p in results for o in (p.object1, p.object2)}
    shapes = {}

    def shape(label):  # in the document's frame, as the results' points are
        if label not in shapes:
            shapes[label] = objects[label].global_shape()
        return shapes[label]

    def mesh(label):
        s = shape(label)
        points, triangles = s.tessellate(max(1e-3 * s.BoundBox.DiagonalLength, 1e-9))
        return [(v.x, v.y, v.z) for v in points], triangles

    def box(label):
        b = shape(label).BoundBox
        return (b.XMin, b.YMin, b.ZMin, b.XMax, b.YMax, b.ZMax)

    minimum = results[0].minimum_clearance if results else 0.0
    return write_report(folder, [p.as_dict() for p in results], minimum, mesh, box, title=title)


class AnalysisGroup:
    """Proxy of the group that keeps an analysis's Clearance objects, its
    settings and its table of results (App::DocumentObjectGroupPython)."""

    def __init__(self, fp):
        self.Type = GROUP_TYPE
        fp.Proxy = self
        self.ensure_properties(fp)
        fp.RelativeTolerance = settings.relative_tolerance()

    @staticmethod
    def ensure_properties(fp):
        """Adds any property this version knows and the group lacks (older files)."""
        for kind, name, tip in (
                ("App::PropertyLength", "MinimumClearance", QT_TRANSLATE_NOOP("App::Property", "Smallest acceptable distance")),
                ("App::PropertyFloat", "RelativeTolerance", QT_TRANSLATE_NOOP("App::Property", "Certified tolerance, relative")),
                ("App::PropertyBool", "AgainstRest", QT_TRANSLATE_NOOP(
                    "App::Property", "Selection against the rest of the document (else: the selection among itself)")),
                ("App::PropertyLinkListGlobal", "Selection", QT_TRANSLATE_NOOP("App::Property", "The objects analysed")),
                ("App::PropertyStringList", "Exclusions", QT_TRANSLATE_NOOP(
                    "App::Property", "Objects ('Name') and pairs ('Name1|Name2') left out")),
                ("App::PropertyStringList", "Fasteners", QT_TRANSLATE_NOOP(
                    "App::Property", "Patterns of the parts that are fasteners ('auto': the Fasteners workbench's "
                                     "objects): their pairs pass unless they interfere")),
                ("App::PropertyBool", "Components", QT_TRANSLATE_NOOP(
                    "App::Property", "Sub-assemblies as components: only pairs between the top-level components")),
                ("App::PropertyBool", "IncludeHidden", QT_TRANSLATE_NOOP(
                    "App::Property", "Check hidden objects too")),
                ("App::PropertyString", "Results", QT_TRANSLATE_NOOP(
                    "App::Property", "The last analysis: every measured pair (JSON), and how many passed on their boxes"))):
            if name not in fp.PropertiesList:
                fp.addProperty(kind, name, "Analysis", tip)
        fp.setEditorMode("Results", 1)  # read-only in the property editor

    def onDocumentRestored(self, fp):
        self.Type = GROUP_TYPE
        self.ensure_properties(fp)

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


def keep_in_document(results, doc, objects="measured"):
    """Replaces the analysis group's Clearance objects with one per measured
    pair (those passed on their boxes alone get none; objects="failing": only
    the pairs that fail; "none": no objects), holding its result (no recompute
    needed), and keeps the table of every pair in the group's `Results` (JSON;
    box-passed pairs counted, not listed). One undo step. Returns the group."""
    if objects not in ("measured", "failing", "none"):
        raise ValueError(f"keep_in_document: objects is 'measured', 'failing' or 'none', not {objects!r}")
    from .feature import ClearancePair, is_clearance
    doc.openTransaction("Clearance analysis")
    try:
        group = analysis_group(doc)
        for old in [o for o in group.Group if is_clearance(o)]:
            doc.removeObject(old.Name)
        AnalysisGroup.ensure_properties(group)
        rows = [p.as_dict() for p in results if p.result is None or p.measured]
        group.Results = json.dumps({"pairs": rows, "clear_by_boxes": sum(1 for p in results if p.result and not p.measured),
                                    "failed": sum(1 for p in results if not p.passes)})
        for p in results:
            if p.result is None or not p.measured or objects == "none" or (objects == "failing" and p.passes):
                continue
            fp = doc.addObject("App::FeaturePython", "Clearance")
            ClearancePair(fp)
            fp.Object1 = p.object1.link()
            fp.Object2 = p.object2.link()
            fp.MinimumClearance = p.minimum_clearance
            fp.Fastener = p.fastener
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
