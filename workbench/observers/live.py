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
from . import follow


class LiveObserver:
    def __init__(self):
        self.pending = {}  # document name -> clearance object names
        self.busy = False

    def moved(self, doc, affected):
        """follow.py's listener: affected (the Clearance objects and sweeps a placement
        change moves) updated on the next event-loop turn, the Live Clearance objects."""
        if self.busy:
            return
        names = self.pending.setdefault(doc.Name, set())
        before = len(names)
        names.update(fp.Name for fp in affected if is_clearance(fp) and getattr(fp, "Live", True))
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


_observer = None


def start():
    """Installs the live updates once per session, as a listener of follow.py's observer."""
    global _observer
    if _observer is None:
        _observer = LiveObserver()
        follow.start(_observer.moved)
    return _observer
