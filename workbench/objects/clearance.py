"""The Clearance object: one measured pair in a document, kept up to date.

A FeaturePython with links to its two inputs (whole objects, faces, a vertex,
or a fixed query point), the tolerance and the minimum acceptable clearance,
and the certified result as read-only properties. It recomputes when an
input's shape or placement changes (doc.recompute(); in the GUI also live while
a part is dragged), survives save and reload, and needs no view provider, so
it works in freecadcmd. Prepared bodies are cached by the input's local shape,
so a move costs the refit and the traversal only.

This module imports the compiled library only when a pair is measured, so a
document with Clearance objects still opens when the library is missing.
Making one: clearance.make.clearance.make_clearance.
"""

import time

import FreeCAD
from FreeCAD import Qt
import Part

from .. import settings
from ..document import chain_of, element_shape
from .base import CLEARANCE, Proxy, read_property

QT_TRANSLATE_NOOP = Qt.QT_TRANSLATE_NOOP  # marks strings for translation; FreeCAD translates at display


# (name, type, tooltip) of the result properties, all read-only; the tooltips are
# literals inside QT_TRANSLATE_NOOP, where the translation tools find them.
RESULTS = [
    ("Distance", "App::PropertyDistance",
     QT_TRANSLATE_NOOP("App::Property", "The distance: the certified upper bound (Point1 to Point2) when the "
                                        "tolerance was met (ToleranceReached), else the certified lower bound")),
    ("Lower", "App::PropertyDistance",
     QT_TRANSLATE_NOOP("App::Property", "Certified lower bound of the minimum distance")),
    ("Upper", "App::PropertyDistance",
     QT_TRANSLATE_NOOP("App::Property", "Certified upper bound of the minimum distance (= Distance)")),
    ("Point1", "App::PropertyVectorDistance",
     QT_TRANSLATE_NOOP("App::Property", "Closest point on the first input (global coordinates)")),
    ("Point2", "App::PropertyVectorDistance",
     QT_TRANSLATE_NOOP("App::Property", "Closest point on the second input (global coordinates)")),
    ("Element1", "App::PropertyString",
     QT_TRANSLATE_NOOP("App::Property", "Element of the first input holding Point1 (FaceN, EdgeN, VertexN)")),
    ("Element2", "App::PropertyString",
     QT_TRANSLATE_NOOP("App::Property", "Element of the second input holding Point2 (FaceN, EdgeN, VertexN)")),
    ("UV1", "App::PropertyFloatList",
     QT_TRANSLATE_NOOP("App::Property", "Parameters of Point1: (u, v) on its face, as Face.valueAt takes them")),
    ("UV2", "App::PropertyFloatList",
     QT_TRANSLATE_NOOP("App::Property", "Parameters of Point2: (u, v) on its face, as Face.valueAt takes them")),
    ("DepthLower", "App::PropertyDistance",
     QT_TRANSLATE_NOOP("App::Property", "With MeasureDepth, interfering solids: certified lower bound of how far "
                                        "Object1 must move along DepthDirection to come free; 0 otherwise")),
    ("DepthUpper", "App::PropertyDistance",
     QT_TRANSLATE_NOOP("App::Property", "The same, certified upper bound: moved this far, or more, it is free")),
    ("DepthDirection", "App::PropertyVector",
     QT_TRANSLATE_NOOP("App::Property", "The direction of the depth: the axis along which the inputs' boxes part "
                                        "soonest")),
    ("Status", "App::PropertyString",
     QT_TRANSLATE_NOOP("App::Property", "clear, contact, interference, containment, undetermined (stopped early, "
                                                         "neither contact nor a gap shown), or error")),
    ("Passes", "App::PropertyBool",
     QT_TRANSLATE_NOOP("App::Property", "The pair meets MinimumClearance (never with interference)")),
    ("ToleranceReached", "App::PropertyBool",
     QT_TRANSLATE_NOOP("App::Property", "Upper - Lower met the tolerance")),
    ("StopReason", "App::PropertyString",
     QT_TRANSLATE_NOOP("App::Property", "Why the refinement stopped, or the error")),
    ("Theorem1Bound", "App::PropertyFloat",
     QT_TRANSLATE_NOOP("App::Property", "The paper's distance bound K at the prepared resolution")),
    ("Theorem2Bound", "App::PropertyFloat",
     QT_TRANSLATE_NOOP("App::Property", "The paper's closest-point radius sqrt(4 K d + K^2)")),
    ("UpdateTime", "App::PropertyFloat",
     QT_TRANSLATE_NOOP("App::Property", "Milliseconds the last update took")),
    ("Device", "App::PropertyString",
     QT_TRANSLATE_NOOP("App::Property", "Compute device of the last update")),
    ("Warnings", "App::PropertyStringList",
     QT_TRANSLATE_NOOP("App::Property", "What the result cannot vouch for: faces left out, an invalid input")),
]


def _link(value):
    """(object, [subs]) of a PropertyLinkSub value, or (None, [])."""
    if not value:
        return None, []
    obj, subs = value[0], value[1] if len(value) > 1 else ()
    if isinstance(subs, str):
        subs = [subs]
    return obj, [s for s in subs if s]


def part_label(value):
    """The label of what a PropertyLinkSub value names: the object its path ends at
    ('Post' for (Assembly, ['Post.'])), the linked object itself without a path."""
    obj, subs = _link(value)
    if obj is None:
        return "-"
    prefix = _split(subs[0])[0] if subs else ""
    if prefix:
        leaf = obj.getSubObject(prefix, retType=1)
        if leaf is not None:
            return leaf.Label
    return obj.Label


def _split(sub):
    """('Part.Box.', 'Face3') of a sub-element path."""
    cut = sub.rfind(".") + 1
    return sub[:cut], sub[cut:]


def element_name(obj, subs, element):
    """The name, in obj's own terms, of `element` (FaceN / EdgeN / VertexN of the
    measured shape). Whole objects keep their names. For sub-element inputs the
    measured shape is theirs, numbered as TopExp::MapShapes numbers a compound:
    FaceK is the K-th selected face, and EdgeK / VertexK are found among the
    selected elements' edges / vertices, then named as the object's (an edge
    of a selected Face3 of a box is named as the box's)."""
    if not element or not subs:
        return element or ""
    if len(subs) == 1 and not _split(subs[0])[1]:  # a whole object inside a container: 'Part.Box.'
        return subs[0] + element
    kind = next(k for k in ("Face", "Edge", "Vertex") if element.startswith(k))
    index = int(element[len(kind):])
    plural = kind + ("es" if kind == "Vertex" else "s")
    seen = []  # (sub-shape, container prefix, leaf object's shape), in measured order
    for sub in subs:
        prefix, name = _split(sub)
        if not name:
            return element
        whole = Part.getShape(obj, prefix) if prefix else Part.getShape(obj)
        for e in getattr(element_shape(whole, name), plural):
            if not any(e.isSame(x[0]) for x in seen):
                seen.append((e, prefix, whole))
    if not 1 <= index <= len(seen):
        return element
    item, prefix, whole = seen[index - 1]
    for i, e in enumerate(getattr(whole, plural)):
        if e.isSame(item):
            return f"{prefix}{kind}{i + 1}"
    return element


def follow_chain(fp, links):
    """fp.Chain: the objects whose placement moves the inputs (links: PropertyLinkSub
    values), so that moving a container, a link or an array recomputes fp
    (doc.recompute())."""
    holders = {o.Name for o in fp.InListRecursive}  # a container holding this object: no cycle
    chain = {}
    for link in links:
        obj, subs = _link(link)
        if obj is None:
            continue
        try:
            found = chain_of(obj, subs)
        except Exception:  # noqa: BLE001 - an input being rebuilt: the chain follows at execute
            continue
        for o in found:
            if o.Document.Name == fp.Document.Name and o.Name not in holders and o.Name != obj.Name:
                chain[o.Name] = o
    if sorted(chain) != sorted(o.Name for o in fp.Chain):
        fp.Chain = list(chain.values())


class ClearancePair(Proxy):
    """Proxy of a Clearance object (App::FeaturePython)."""

    Type = CLEARANCE

    def ensure_properties(self, fp):
        def add(kind, name, group, tip):
            return self.add_property(fp, kind, name, group, tip)
        add("App::PropertyLinkSubGlobal", "Object1", "Input",
            QT_TRANSLATE_NOOP("App::Property", "First input: an object, or faces / a vertex of it; empty: QueryPoint"))
        add("App::PropertyLinkSubGlobal", "Object2", "Input",
            QT_TRANSLATE_NOOP("App::Property", "Second input: an object, or faces of it"))
        add("App::PropertyVectorDistance", "QueryPoint", "Input",
            QT_TRANSLATE_NOOP("App::Property", "Fixed point measured against Object2 when Object1 is empty"))
        if add("App::PropertyLength", "Tolerance", "Input",
               QT_TRANSLATE_NOOP("App::Property",
                                 "Certified tolerance on Upper - Lower; 0: the preference (relative to the pair's size)")):
            fp.Tolerance = 0.0
        add("App::PropertyLength", "MinimumClearance", "Input",
            QT_TRANSLATE_NOOP("App::Property", "Smallest acceptable distance; below it the pair fails"))
        if add("App::PropertyFloat", "TimeLimit", "Input",
               QT_TRANSLATE_NOOP("App::Property",
                                 "Seconds an update may refine before reporting its interval as it stands; 0: no limit")):
            fp.TimeLimit = settings.time_limit()
        add("App::PropertyBool", "MeasureDepth", "Input",
            QT_TRANSLATE_NOOP("App::Property", "Interfering solids: also how deep they go into each other (DepthLower, "
                                               "DepthUpper; certified, a few dozen queries per update)"))
        add("App::PropertyBool", "Fastener", "Input",
            QT_TRANSLATE_NOOP("App::Property", "One input is a fastener: the pair passes unless it interferes"))
        if add("App::PropertyBool", "Live", "Input",
               QT_TRANSLATE_NOOP("App::Property", "Update while an input moves (GUI)")):
            fp.Live = True
        if add("App::PropertyLinkListGlobal", "Chain", "Input",
               QT_TRANSLATE_NOOP("App::Property", "Every object whose placement moves an input (containers, links, "
                                                  "arrays): a change of one recomputes this object")):
            fp.setEditorMode("Chain", 2)
        for name, kind, tip in RESULTS:
            if add(kind, name, "Result", tip):
                fp.setEditorMode(name, 1)  # read-only in the property editor

    def _side(self, link, point=None):
        """(value, placement) for api.distance: what the input measures (a PlacedInput: its
        local shape, placed) or a point."""
        from ..shapes import placed_input  # needs the compiled library: only when a pair is measured
        obj, subs = _link(link)
        if obj is None:
            if point is None:
                raise ValueError("Object2 is empty")
            return (point.x, point.y, point.z), None
        found = placed_input(obj, subs)
        if found.point is not None:
            return found.point, None
        return found, None

    def onChanged(self, fp, prop):
        if prop in ("Object1", "Object2") and "Chain" in fp.PropertiesList:
            self.follow_chain(fp)

    def follow_chain(self, fp):
        follow_chain(fp, (fp.Object1, fp.Object2))

    def execute(self, fp):
        t0 = time.perf_counter()
        if "Chain" in fp.PropertiesList:
            self.follow_chain(fp)
        try:
            from .. import api  # the compiled library: only when a pair is measured
            a, pa = self._side(fp.Object1, read_property(fp, "QueryPoint"))
            b, pb = self._side(fp.Object2)
            # A part dragged or driven by a joint moves a little between recomputes: the
            # query starts from the last one's witnesses when the inputs are the same.
            inputs = tuple((o.Document.Name, o.Name, tuple(subs)) if o else None
                           for o, subs in (_link(fp.Object1), _link(fp.Object2)))
            last = getattr(self, "_last", None)
            tolerance = read_property(fp, "Tolerance").Value
            r = api.distance(a, b, tolerance=tolerance if tolerance > 0 else None,
                             relative_tolerance=settings.relative_tolerance(), placement1=pa, placement2=pb,
                             device=settings.device(), time_limit=fp.TimeLimit if fp.TimeLimit > 0 else None,
                             memory_budget_mb=settings.memory_budget_mb() or None,
                             depth=getattr(fp, "MeasureDepth", False),
                             start=last[1] if last and last[0] == inputs else None)
            self._last = (inputs, r)
        except Exception as exc:
            self.fail(fp, exc)
            raise RuntimeError(f"{fp.Label}: {exc}") from exc
        self.apply(fp, r, time.perf_counter() - t0)

    def apply(self, fp, r, seconds):
        """Writes a clearance.Result into the result properties."""
        o1, s1 = _link(fp.Object1)
        o2, s2 = _link(fp.Object2)
        fp.Lower = r.lower
        fp.Upper = r.upper
        fp.Point1 = FreeCAD.Vector(*r.point1)
        fp.Point2 = FreeCAD.Vector(*r.point2)
        fp.Element1 = element_name(o1, s1, r.element1) if o1 else ""
        fp.Element2 = element_name(o2, s2, r.element2) if o2 else ""
        fp.UV1 = list(r.uv1) if r.uv1 else []
        fp.UV2 = list(r.uv2) if r.uv2 else []
        fp.ToleranceReached = r.tolerance_reached
        fp.StopReason = r.stop_reason
        fp.Theorem1Bound = r.theorem1_bound
        fp.Theorem2Bound = r.theorem2_bound
        depth = getattr(r, "depth", None)
        fp.DepthLower, fp.DepthUpper = depth if depth else (0.0, 0.0)
        fp.DepthDirection = FreeCAD.Vector(*r.depth_direction) if depth else FreeCAD.Vector()
        fp.Device = r.stats.get("device", "")
        fp.Warnings = list(r.warnings)
        for w in r.warnings:
            FreeCAD.Console.PrintWarning(f"Clearance: {fp.Label}: {w}\n")
        from .. import verdict  # the compiled library's rule: only with a result to judge
        fp.Passes = verdict.passes(r.status, r.lower, read_property(fp, "MinimumClearance").Value, r.upper, r.tolerance,
                                   getattr(fp, "Fastener", False))
        fp.Status = r.status
        fp.UpdateTime = 1000.0 * seconds
        # A pair only decided (its interval did not meet the tolerance) shows its certified
        # lower bound, never its upper bound (the label reads ">= Lower").
        fp.Distance = r.upper if r.tolerance_reached else r.lower  # last: the view provider redraws on it

    def fail(self, fp, exc):
        fp.Status = "error"  # Status.error's word: this module imports no compiled code (documents open without it)
        fp.StopReason = str(exc)
        fp.Passes = False
        FreeCAD.Console.PrintError(f"Clearance: {fp.Label}: {exc}\n")
