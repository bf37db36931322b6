"""Live clearance: while a part moves (placement edits, the Transform dragger,
an assembly solver setting placements), the Clearance objects measuring it
update at once, without waiting for a document recompute. Changes are
coalesced: one update per event-loop turn, whatever the number of placement
changes. The update time shows in the status bar."""

import time

import FreeCAD
import FreeCADGui
from PySide import QtCore

from ..objects.base import is_clearance
from ..result import distance_text
from . import install_once
from .follow import inputs



class LiveObserver:
    def __init__(self):
        self.pending = {}  # document name -> clearance object names
        self.busy = False

    def slotChangedObject(self, obj, prop):
        # Placements (an array's elements: PlacementList); shape changes come with a recompute, which updates us.
        if self.busy or prop not in ("Placement", "PlacementList"):
            return
        if is_clearance(obj):
            return
        doc = obj.Document
        names = self.pending.setdefault(doc.Name, set())
        before = len(names)
        for fp in doc.Objects:
            if is_clearance(fp) and getattr(fp, "Live", True) and obj.Name in inputs(fp):
                names.add(fp.Name)
        if len(names) > before:
            QtCore.QTimer.singleShot(0, self.flush)

    def flush(self):
        pending, self.pending = self.pending, {}
        if not pending or self.busy:
            return
        self.busy = True
        t0 = time.perf_counter()
        done = []
        try:
            for doc_name, names in pending.items():
                doc = FreeCAD.getDocument(doc_name) if doc_name in FreeCAD.listDocuments() else None
                for name in names:
                    fp = doc.getObject(name) if doc else None
                    if fp is None:
                        continue
                    try:
                        fp.Proxy.execute(fp)
                        fp.purgeTouched()
                        done.append(fp)
                    except Exception as exc:  # noqa: BLE001 - already reported by the object
                        FreeCAD.Console.PrintLog(f"Clearance live update: {exc}\n")
        finally:
            self.busy = False
        if done:
            ms = 1000 * (time.perf_counter() - t0)
            text = ", ".join(f"{fp.Label}: {distance_text(fp.Status, fp.Distance.Value, fp.Lower.Value, fp.ToleranceReached)}"
                             f" ({fp.Status})"
                             for fp in done[:3])
            FreeCADGui.getMainWindow().statusBar().showMessage(f"Clearance updated in {ms:.1f} ms - {text}", 4000)


def start():
    """Installs the observer once per session."""
    return install_once(LiveObserver)
