"""Placements set without a recompute's notice, followed: FreeCAD 1.0's Assembly
solver sets the placements of the parts it moves and clears their touched flags, so
a `doc.recompute()` after `assembly.solve()` (or after a joint's change, which
solves) would leave the Clearance objects and sweeps on those parts as they were.
This observer touches each Clearance object and sweep whose inputs, or anything
placing them, changed placement, so the next recompute updates it: headless
(freecadcmd, /usr/bin/python3) and in the GUI, where the live observer (live.py)
also updates the Live ones at once. Installed by the first Clearance object or
sweep made or restored in a session."""

from ..objects.base import SWEEP, is_clearance, type_of
from . import install_once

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


class FollowObserver:
    def slotChangedObject(self, obj, prop):
        if prop not in PLACEMENTS or measures(obj):
            return
        doc = obj.Document
        if getattr(doc, "Restoring", False):  # a document opening sets every placement: nothing moved
            return
        for fp in doc.Objects:
            if measures(fp) and "Touched" not in fp.State and obj.Name in inputs(fp):
                fp.touch()


def start():
    """Installs the observer once per session."""
    return install_once(FollowObserver)
