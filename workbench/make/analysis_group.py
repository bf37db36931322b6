"""The analysis kept in the document: its group (clearance.objects.analysis_group),
made when missing, holding a Clearance object per measured pair and the table
of every pair."""

import json

import FreeCAD

from ..objects.analysis_group import AnalysisGroup
from ..objects.base import ANALYSIS_GROUP, is_clearance, type_of
from ..objects.clearance import ClearancePair
from ..options import Kept


def analysis_group(doc, create=True):
    """The document's analysis group (settings, exclusions, results), made when missing."""
    for obj in doc.Objects:
        if type_of(obj) == ANALYSIS_GROUP:
            return obj
    if not create:
        return None
    group = doc.addObject("App::DocumentObjectGroupPython", "ClearanceAnalysis")
    AnalysisGroup(group)
    group.Label = "Clearance analysis"
    if FreeCAD.GuiUp:
        group.ViewObject.Proxy = 0  # the plain group look
    return group


def keep_in_document(results, doc, objects=Kept.measured):
    """Replaces the analysis group's Clearance objects with one per measured
    pair (those passed on their boxes alone get none; objects="failing": only
    the pairs that fail; "none": no objects), holding its result (no recompute
    needed), and keeps the table of every pair in the group's `Results` (JSON;
    box-passed pairs counted, not listed). objects: a clearance.Kept or its
    word. One undo step. Returns the group."""
    kept = _kept(objects)
    doc.openTransaction("Clearance analysis")
    try:
        group = analysis_group(doc)
        for old in [o for o in group.Group if is_clearance(o)]:
            doc.removeObject(old.Name)
        group.Proxy.ensure_properties(group)
        rows = [p.as_dict() for p in results if p.result is None or p.measured]
        group.Results = json.dumps({"pairs": rows, "clear_by_boxes": sum(1 for p in results if p.result and not p.measured),
                                    "failed": sum(1 for p in results if not p.passes)})
        for p in results:
            if p.result is None or not p.measured or not kept.keeps(p):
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
                from ..viewproviders.clearance import ViewProviderClearance
                ViewProviderClearance(fp.ViewObject)
            fp.purgeTouched()
    except Exception:
        doc.abortTransaction()
        raise
    doc.commitTransaction()
    return group


def _kept(objects):
    """keep_in_document's objects= as a Kept (a Kept, or its word)."""
    try:
        return Kept(objects)
    except ValueError:
        raise ValueError(f"keep_in_document: objects is 'measured', 'failing' or 'none', not {objects!r}") from None
