"""The analysis group: the document's record of a clearance analysis (its
Clearance objects, settings, exclusions and table of results). Made and filled
by clearance.make.analysis_group."""

from FreeCAD import Qt

from .. import settings
from ..options import Exclusion, format_exclusion
from .base import ANALYSIS_GROUP, Proxy

QT_TRANSLATE_NOOP = Qt.QT_TRANSLATE_NOOP  # marks strings for translation; FreeCAD translates at display


class AnalysisGroup(Proxy):
    """Proxy of the group that keeps an analysis's Clearance objects, its
    settings and its table of results (App::DocumentObjectGroupPython)."""

    Type = ANALYSIS_GROUP

    def __init__(self, fp):
        super().__init__(fp)
        fp.RelativeTolerance = settings.relative_tolerance()

    def ensure_properties(self, fp):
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
            self.add_property(fp, kind, name, "Analysis", tip)
        fp.setEditorMode("Results", 1)  # read-only in the property editor


def exclusions_from_strings(items):
    """The group's Exclusions strings as analyze() takes them: "A|B" an
    Exclusion, "A" its name (clearance.options.Exclusion.parse)."""
    return [Exclusion.parse(s) for s in items]


def exclusions_to_strings(exclude):
    """analyze()'s exclude as the group stores it: pairs (Exclusions or 2-tuples)
    "A|B", objects by their Name."""
    return [format_exclusion(e) for e in exclude]
