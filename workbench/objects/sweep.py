"""The Clearance sweep object: a part moved through a range (a rotation about an
axis, a translation along it, or a screw) against a fixed part, with the certified
minimum over the whole range (clearance.sweep), the first parameter below the
minimum clearance, and the profile, kept in the document and recomputed when an
input changes (its shape, placement, or a container's or link's placement).

Like the Clearance object it needs no view provider and imports the compiled
library only when it measures. Making one: clearance.make.sweep.make_sweep.
"""

import time

import FreeCAD
from FreeCAD import Qt

from .. import settings
from .base import SWEEP, Proxy
from .clearance import _link, follow_chain

QT_TRANSLATE_NOOP = Qt.QT_TRANSLATE_NOOP
KINDS = ["Rotation", "Translation", "Screw"]

RESULTS = [
    ("Lower", "App::PropertyDistance",
     QT_TRANSLATE_NOOP("App::Property", "Certified lower bound of the minimum distance over the whole range")),
    ("Upper", "App::PropertyDistance",
     QT_TRANSLATE_NOOP("App::Property", "Certified upper bound of it: the distance of Point1 and Point2 at At")),
    ("At", "App::PropertyFloat",
     QT_TRANSLATE_NOOP("App::Property", "The parameter (degrees, or mm for a translation) where Upper is attained")),
    ("Point1", "App::PropertyVectorDistance",
     QT_TRANSLATE_NOOP("App::Property", "Closest point on the moving part at At (global coordinates)")),
    ("Point2", "App::PropertyVectorDistance",
     QT_TRANSLATE_NOOP("App::Property", "Closest point on the fixed part at At (global coordinates)")),
    ("FirstBelow", "App::PropertyFloatList",
     QT_TRANSLATE_NOOP("App::Property", "(t_lo, t_hi): the first parameter where the distance reaches "
                                        "MinimumClearance lies between them; empty: it never does")),
    ("Status", "App::PropertyString",
     QT_TRANSLATE_NOOP("App::Property", "The worst along the range: clear, contact, interference, undetermined, "
                                        "or error")),
    ("Passes", "App::PropertyBool",
     QT_TRANSLATE_NOOP("App::Property", "The minimum over the range meets MinimumClearance")),
    ("ToleranceReached", "App::PropertyBool",
     QT_TRANSLATE_NOOP("App::Property", "Upper - Lower met the tolerance")),
    ("StopReason", "App::PropertyString",
     QT_TRANSLATE_NOOP("App::Property", "Why the sweep stopped, or the error")),
    ("Queries", "App::PropertyInteger",
     QT_TRANSLATE_NOOP("App::Property", "Distance queries the sweep took")),
    ("ProfileT", "App::PropertyFloatList",
     QT_TRANSLATE_NOOP("App::Property", "The parameters queried, in order")),
    ("ProfileLower", "App::PropertyFloatList",
     QT_TRANSLATE_NOOP("App::Property", "The certified lower bound of the distance at each of ProfileT")),
    ("ProfileUpper", "App::PropertyFloatList",
     QT_TRANSLATE_NOOP("App::Property", "The certified upper bound of the distance at each of ProfileT")),
    ("UpdateTime", "App::PropertyFloat",
     QT_TRANSLATE_NOOP("App::Property", "Milliseconds the last sweep took")),
]


def motion_of(fp):
    """The clearance.Motion fp's inputs describe: its joint's through Start..End (the
    joint's angle or length) where it has one, else its kind about or along its axis."""
    from ..motion import Motion
    if getattr(fp, "Joint", None) is not None:
        from ..assembly import joint_motion
        along = "translation" if fp.MotionKind == "Translation" else "rotation"
        return joint_motion(fp.Joint, along, fp.Start, fp.End).motion
    center, axis = fp.Center, fp.Axis
    if fp.MotionKind == "Rotation":
        return Motion.rotation(center, axis, fp.Start, fp.End)
    if fp.MotionKind == "Translation":
        return Motion.translation(axis, fp.Start, fp.End)
    return Motion.screw(center, axis, fp.Start, fp.End, fp.Pitch.Value)


class ClearanceSweep(Proxy):
    """Proxy of a Clearance sweep (App::FeaturePython)."""

    Type = SWEEP

    def ensure_properties(self, fp):
        def add(kind, name, group, tip):
            return self.add_property(fp, kind, name, group, tip)
        add("App::PropertyLinkSubGlobal", "Moving", "Input",
            QT_TRANSLATE_NOOP("App::Property", "The part that moves, from its own placement"))
        add("App::PropertyLinkSubGlobal", "Fixed", "Input", QT_TRANSLATE_NOOP("App::Property", "The part it moves past"))
        if add("App::PropertyEnumeration", "MotionKind", "Motion",
               QT_TRANSLATE_NOOP("App::Property", "Rotation about the axis (degrees), translation along it (mm), or "
                                                  "a screw (degrees, advancing Pitch a turn)")):
            fp.MotionKind = KINDS
        add("App::PropertyLinkGlobal", "Joint", "Motion",
            QT_TRANSLATE_NOOP("App::Property", "An Assembly joint (FreeCAD 1.0): the motion is the joint's, "
                              "Start..End its angle (degrees) or length (mm); Center and Axis then unused"))
        add("App::PropertyVectorDistance", "Center", "Motion",
            QT_TRANSLATE_NOOP("App::Property", "A point on the axis (global coordinates)"))
        if add("App::PropertyVector", "Axis", "Motion",
               QT_TRANSLATE_NOOP("App::Property", "The axis's direction, or the translation's")):
            fp.Axis = FreeCAD.Vector(0, 0, 1)
        add("App::PropertyFloat", "Start", "Motion",
            QT_TRANSLATE_NOOP("App::Property", "The range's start (degrees, or mm for a translation)"))
        if add("App::PropertyFloat", "End", "Motion", QT_TRANSLATE_NOOP("App::Property", "The range's end")):
            fp.End = 360.0
        add("App::PropertyLength", "Pitch", "Motion",
            QT_TRANSLATE_NOOP("App::Property", "A screw's advance along its axis per turn"))
        add("App::PropertyLength", "MinimumClearance", "Input",
            QT_TRANSLATE_NOOP("App::Property", "Smallest acceptable distance over the range; the first parameter "
                                               "below it is bracketed (FirstBelow)"))
        add("App::PropertyLength", "Tolerance", "Input",
            QT_TRANSLATE_NOOP("App::Property", "Certified tolerance on Upper - Lower; 0: 1e-4 of the pair's size"))
        if add("App::PropertyFloat", "ParameterTolerance", "Input",
               QT_TRANSLATE_NOOP("App::Property", "How closely FirstBelow is bracketed; 0: 1e-4 of the range")):
            fp.ParameterTolerance = 0.0
        if add("App::PropertyFloat", "TimeLimit", "Input",
               QT_TRANSLATE_NOOP("App::Property", "Seconds a sweep may take before it reports its bounds as they "
                                                  "stand; 0: no limit")):
            fp.TimeLimit = 30.0
        if add("App::PropertyLinkListGlobal", "Chain", "Input",
               QT_TRANSLATE_NOOP("App::Property", "Every object whose placement moves an input: a change of one "
                                                  "recomputes this object")):
            fp.setEditorMode("Chain", 2)
        for name, kind, tip in RESULTS:
            if add(kind, name, "Result", tip):
                fp.setEditorMode(name, 1)

    def onChanged(self, fp, prop):
        if prop in ("Moving", "Fixed") and "Chain" in fp.PropertiesList:
            follow_chain(fp, (fp.Moving, fp.Fixed))

    def execute(self, fp):
        t0 = time.perf_counter()
        follow_chain(fp, (fp.Moving, fp.Fixed))
        try:
            from ..sweep import sweep  # the compiled library: only when it measures
            from ..shapes import placed_input
            sides = []
            for link, what in ((fp.Moving, "Moving"), (fp.Fixed, "Fixed")):
                obj, subs = _link(link)
                if obj is None:
                    raise ValueError(f"{what} is empty")
                found = placed_input(obj, subs)
                if found.point is not None:
                    raise ValueError(f"{what} is a point; a sweep moves and passes shapes")
                sides.append(found)
            s = sweep(sides[0].shape, sides[1].shape, motion_of(fp),
                      minimum_clearance=fp.MinimumClearance.Value,
                      tolerance=fp.Tolerance.Value if fp.Tolerance.Value > 0 else None,
                      parameter_tolerance=fp.ParameterTolerance if fp.ParameterTolerance > 0 else None,
                      time_limit=fp.TimeLimit if fp.TimeLimit > 0 else None, device=settings.device(),
                      placement1=sides[0].placement, placement2=sides[1].placement)
        except Exception as exc:
            fp.Status, fp.StopReason, fp.Passes = "error", str(exc), False
            FreeCAD.Console.PrintError(f"Clearance: {fp.Label}: {exc}\n")
            raise RuntimeError(f"{fp.Label}: {exc}") from exc
        self.apply(fp, s, time.perf_counter() - t0)

    @staticmethod
    def apply(fp, s, seconds):
        """Writes a clearance.SweepResult into the result properties."""
        from .. import verdict
        fp.Lower, fp.Upper, fp.At = s.lower, s.upper, s.at
        fp.Point1, fp.Point2 = FreeCAD.Vector(*s.point1), FreeCAD.Vector(*s.point2)
        fp.FirstBelow = list(s.first_below) if s.first_below else []
        fp.ToleranceReached, fp.StopReason, fp.Queries = s.tolerance_reached, str(s.stop_reason), s.queries
        fp.ProfileT = [p[0] for p in s.profile]
        fp.ProfileLower = [p[1] for p in s.profile]
        fp.ProfileUpper = [p[2] for p in s.profile]
        fp.Passes = s.status == "clear" and verdict.passes(s.status, s.lower, fp.MinimumClearance.Value, s.upper,
                                                          s.tolerance)
        fp.UpdateTime = 1000.0 * seconds
        fp.Status = s.status  # last: a view provider redraws on it
