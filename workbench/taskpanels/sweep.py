"""The task panel of a Clearance sweep (made by the Clearance sweep command, or a
double-click on one): the motion (kind, axis, range), the minimum clearance, a
Sweep button, and the profile plotted (profile_plot): the certified band of the
distance against the parameter, the minimum, the minimum clearance and the first
parameter below it marked. Clicking the plot moves the moving part there, to see
it; OK applies the settings through the Python console (one undo step each time it
sweeps) and puts the part back; Cancel puts it back (what Sweep applied stays:
undo takes it back)."""

import FreeCAD
from FreeCAD import Qt
import FreeCADGui
from PySide import QtCore, QtGui

from .. import resources
from ..gui import console
from ..objects.clearance import _link, part_label
from ..objects.sweep import KINDS, motion_of
from ..profile_plot import render
from ..shapes import motion_placement

translate = Qt.translate


class _Plot(QtGui.QLabel):
    """The profile's picture; a click calls back with the pixel column."""

    def __init__(self, clicked):
        super().__init__()
        self.clicked = clicked
        self.setAlignment(QtCore.Qt.AlignLeft | QtCore.Qt.AlignTop)
        self.setCursor(QtCore.Qt.CrossCursor)

    def mousePressEvent(self, event):
        self.clicked(event.pos().x())


def _vector_row(v):
    boxes = []
    row = QtGui.QHBoxLayout()
    for x in (v.x, v.y, v.z):
        b = QtGui.QDoubleSpinBox()
        b.setDecimals(6)
        b.setRange(-1e9, 1e9)
        b.setValue(x)
        row.addWidget(b)
        boxes.append(b)
    return row, boxes


class SweepPanel:
    current = None  # the open panel, for scripts and tests

    def __init__(self, fp):
        SweepPanel.current = self
        self.fp = fp
        top, subs = _link(fp.Moving)
        # The object whose Placement moves it: the sub-object a container path names.
        self.moving = top.getSubObject(subs[0], 1) if top is not None and subs and subs[0].endswith(".") else top
        self.home = self.moving.Placement if self.moving is not None else None  # put back on OK / Cancel
        self.shown_at = None
        self.picture = None
        self.form = QtGui.QWidget()
        self.form.setWindowTitle(translate("Clearance", "Clearance sweep"))
        self.form.setWindowIcon(QtGui.QIcon(resources.icon("Clearance_Sweep")))
        layout = QtGui.QFormLayout(self.form)
        layout.addRow(translate("Clearance", "Moving"), QtGui.QLabel(part_label(fp.Moving)))
        layout.addRow(translate("Clearance", "Past"), QtGui.QLabel(part_label(fp.Fixed)))
        self.kind = QtGui.QComboBox()
        self.kind.addItems(KINDS)
        self.kind.setCurrentIndex(KINDS.index(fp.MotionKind))
        layout.addRow(translate("Clearance", "Motion"), self.kind)
        row, self.center = _vector_row(fp.Center)
        layout.addRow(translate("Clearance", "Through"), row)
        row, self.axis = _vector_row(fp.Axis)
        layout.addRow(translate("Clearance", "Axis"), row)
        joint = getattr(fp, "Joint", None)
        if joint is not None:  # the joint's axis, From and To its angle or length
            layout.addRow(translate("Clearance", "Joint"), QtGui.QLabel(f"{joint.Label} ({joint.JointType})"))
            for box in self.center + self.axis:
                box.setEnabled(False)
        self.start, self.end, self.pitch, self.minimum = (QtGui.QDoubleSpinBox() for _ in range(4))
        for box, value, suffix in ((self.start, fp.Start, ""), (self.end, fp.End, ""),
                                   (self.pitch, fp.Pitch.Value, " mm"), (self.minimum, fp.MinimumClearance.Value, " mm")):
            box.setDecimals(4)
            if box in (self.start, self.end):
                box.setRange(-1e9, 1e9)
            else:
                box.setRange(0.0, 1e9)
            box.setSuffix(suffix)
            box.setValue(value)
        layout.addRow(translate("Clearance", "From"), self.start)
        layout.addRow(translate("Clearance", "To"), self.end)
        layout.addRow(translate("Clearance", "Pitch (screw)"), self.pitch)
        layout.addRow(translate("Clearance", "Minimum clearance"), self.minimum)
        self.button = QtGui.QPushButton(translate("Clearance", "Sweep"))
        self.button.clicked.connect(self.sweep)
        layout.addRow("", self.button)
        self.plot = _Plot(self.show_at)
        layout.addRow(self.plot)
        self.summary = QtGui.QLabel("")
        self.summary.setWordWrap(True)
        layout.addRow(self.summary)
        self.redraw()

    def settings(self):
        """(property, Python expression) of the panel's values that differ from the object's."""
        fp, out = self.fp, []
        if KINDS[self.kind.currentIndex()] != fp.MotionKind:
            out.append(("MotionKind", repr(KINDS[self.kind.currentIndex()])))
        for prop, boxes in (("Center", self.center), ("Axis", self.axis)):
            v = FreeCAD.Vector(*(b.value() for b in boxes))
            if (v - getattr(fp, prop)).Length > 1e-12:
                out.append((prop, f"FreeCAD.Vector({v.x!r}, {v.y!r}, {v.z!r})"))
        for prop, box, old in (("Start", self.start, fp.Start), ("End", self.end, fp.End),
                               ("Pitch", self.pitch, fp.Pitch.Value),
                               ("MinimumClearance", self.minimum, fp.MinimumClearance.Value)):
            if abs(box.value() - old) > 1e-12 * max(1.0, abs(old)):
                out.append((prop, repr(box.value())))
        return out

    def sweep(self):
        """Applies the settings and sweeps again (in the panel's undo step)."""
        self.put_back()
        doc, changes = self.fp.Document, self.settings()
        target = f"FreeCAD.getDocument({doc.Name!r}).getObject({self.fp.Name!r})"
        doc.openTransaction("Clearance sweep")
        try:
            console.run(*[f"{target}.{prop} = {value}" for prop, value in changes], f"{target}.recompute()")
        except Exception as exc:  # noqa: BLE001 - reported; the panel stays open
            doc.abortTransaction()
            self.summary.setText(str(exc))
            return False
        doc.commitTransaction()
        self.redraw()
        return True

    def redraw(self):
        fp = self.fp
        unit = "mm" if fp.MotionKind == "Translation" else "deg"
        if fp.Status in ("", "error") or not fp.ProfileT:
            self.summary.setText(fp.StopReason or translate("Clearance", "Not swept yet"))
            self.plot.clear()
            return
        self.picture = render(list(fp.ProfileT), list(fp.ProfileLower), list(fp.ProfileUpper),
                              fp.MinimumClearance.Value, list(fp.FirstBelow) or None, fp.At, self.shown_at, unit)
        pixmap = QtGui.QPixmap()
        pixmap.loadFromData(self.picture.png, "PNG")
        self.plot.setPixmap(pixmap)
        first = (translate("Clearance", "first below {:g} mm in [{:.6g}, {:.6g}] {}").format(
            fp.MinimumClearance.Value, fp.FirstBelow[0], fp.FirstBelow[1], unit) if len(fp.FirstBelow) == 2
            else translate("Clearance", "never below {:g} mm").format(fp.MinimumClearance.Value))
        self.summary.setText(translate("Clearance", "{}: minimum in [{:.6g}, {:.6g}] mm at {:.6g} {}; {}; {} queries, "
                                       "{:.0f} ms. Click the plot to move the part there.").format(
            fp.Status, fp.Lower.Value, fp.Upper.Value, fp.At, unit, first, fp.Queries, fp.UpdateTime))

    def show_at(self, x):
        """Moves the moving part to the parameter under pixel column x (the document is
        not recomputed: the sweep's result stays that of the part's own placement)."""
        t = self.picture.parameter_at(x) if self.picture else None
        if t is None or self.moving is None:
            return None
        self.move_to(t)
        return t

    def move_to(self, t):
        """The moving part at parameter t: its own placement, moved globally by the
        motion (through its containers: local = own . G^-1 . M . G)."""
        motion = motion_placement(motion_of(self.fp).matrix(t))
        glob = self.moving.getGlobalPlacement() if hasattr(self.moving, "getGlobalPlacement") else self.home
        own_global = glob.multiply(self.moving.Placement.inverse()).multiply(self.home)  # the part at home
        self.moving.Placement = self.home.multiply(own_global.inverse()).multiply(motion).multiply(own_global)
        self.shown_at = t
        self._untouch()
        self.redraw()

    def put_back(self):
        if self.moving is not None and self.shown_at is not None:
            self.moving.Placement = self.home
            self.shown_at = None
            self._untouch()

    def _untouch(self):
        # Shown only: nothing to recompute (the sweep's inputs are as they were).
        for obj in (self.moving, self.fp):
            if hasattr(obj, "purgeTouched"):
                obj.purgeTouched()

    def accept(self):
        ok = self.sweep() if self.settings() else True
        if not ok:
            return False
        self.put_back()
        self.close()
        return True

    def reject(self):
        self.put_back()
        self.close()
        return True

    def close(self):
        SweepPanel.current = None
        FreeCADGui.ActiveDocument.resetEdit()
