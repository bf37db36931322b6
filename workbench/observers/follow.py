"""Placements set without a recompute's notice, followed: FreeCAD 1.0's Assembly
solver sets the placements of the parts it moves and clears their touched flags, so
a `doc.recompute()` after `assembly.solve()` (or after a joint's change, which
solves) would leave the Clearance objects and sweeps on those parts as they were.
This observer touches each Clearance object and sweep whose inputs, or anything
placing them, changed placement, so the next recompute updates it: headless
(freecadcmd, /usr/bin/python3) and in the GUI, where the live observer (live.py)
also updates the Live ones at once (a listener here). Installed by the first
Clearance object or sweep made or restored in a session, or by the workbench."""

import FreeCAD

from ..objects.base import SWEEP, is_clearance, type_of

PLACEMENTS = ("Placement", "PlacementList")


def measures(fp):
    """Whether fp is a Clearance object or a sweep: what follows its inputs' placements."""
    return is_clearance(fp) or type_of(fp) == SWEEP


def inputs(fp):
    """The names of the objects fp depends on, containers included (a moved App::Part
    moves what it holds), and every object of its Chain (links, arrays, link groups
    along its inputs' paths)."""
    out = {o.Name for o in getattr(fp, "Chain", None) or [] if o is not None}
    for prop in ("Object1", "Object2", "Moving", "Fixed"):
        link = getattr(fp, prop, None)
        if link and link[0] is not None:
            obj = link[0]
            out.add(obj.Name)
            for sub in (link[1] if len(link) > 1 else ()) or ():
                for name in sub.split(".")[:-1]:
                    if obj.Document.getObject(name) is not None:
                        out.add(name)
            for parent in obj.InListRecursive:
                out.add(parent.Name)
    return out


# Told of every move after the touch: callables (document, [Clearance objects and
# sweeps it moves]); the GUI's live updates are one (live.py), so one observer scans.
_listeners = []
_observer = None


def moved_by(obj):
    """The Clearance objects and sweeps whose inputs obj's placement moves."""
    return [fp for fp in obj.Document.Objects if measures(fp) and obj.Name in inputs(fp)]


class FollowObserver:
    def slotChangedObject(self, obj, prop):
        if prop not in PLACEMENTS or measures(obj):
            return
        doc = obj.Document
        if getattr(doc, "Restoring", False):  # a document opening sets every placement: nothing moved
            return
        affected = moved_by(obj)
        for fp in affected:
            if "Touched" not in fp.State:
                fp.touch()
        for listener in _listeners:
            listener(doc, affected)


def start(listener=None):
    """Installs the observer once per session, and listener (once) beside it."""
    global _observer
    if _observer is None:
        _observer = FollowObserver()
        FreeCAD.addDocumentObserver(_observer)
    if listener is not None and listener not in _listeners:
        _listeners.append(listener)
