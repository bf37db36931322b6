"""The task panel that edits a Clearance object (double-click, or Edit in its
context menu): its two inputs (taken from the selection), minimum clearance,
tolerance, time limit and live updates. OK applies the changes through the
Python console (echoed, recorded in a macro) in one undo step and recomputes."""

import FreeCAD
from FreeCAD import Qt
import FreeCADGui
from PySide import QtGui

from .. import resources
from ..gui import console

translate = Qt.translate


def _describe(link, point=None):
    if link and link[0] is not None:
        subs = [s for s in (link[1] if len(link) > 1 else ()) if s]
        return link[0].Label + (": " + ", ".join(subs) if subs else "")
    if point is not None:
        return translate("Clearance", "point ({:.6g}, {:.6g}, {:.6g})").format(point.x, point.y, point.z)
    return translate("Clearance", "(empty)")


class EditPanel:
    current = None  # the open panel, for scripts and tests

    def __init__(self, fp):
        EditPanel.current = self
        self.fp = fp
        self.links = {"Object1": None, "Object2": None}  # a new (object, [subs]) from the selection
        self.form = QtGui.QWidget()
        self.form.setWindowTitle(translate("Clearance", "Edit clearance"))
        self.form.setWindowIcon(QtGui.QIcon(resources.icon("Clearance_Object")))
        layout = QtGui.QFormLayout(self.form)
        self.labels = {}
        for prop, title in (("Object1", translate("Clearance", "First input")),
                            ("Object2", translate("Clearance", "Second input"))):
            row = QtGui.QHBoxLayout()
            label = QtGui.QLabel(_describe(getattr(fp, prop), fp.QueryPoint if prop == "Object1" else None))
            button = QtGui.QPushButton(translate("Clearance", "From selection"))
            button.setToolTip(translate("Clearance", "Use the selected object, or its selected faces or vertex"))
            button.clicked.connect(lambda checked=False, p=prop: self.take_selection(p))
            row.addWidget(label, 1)
            row.addWidget(button)
            layout.addRow(title, row)
            self.labels[prop] = label
        self.minimum = QtGui.QDoubleSpinBox()
        self.minimum.setDecimals(6)
        self.minimum.setRange(0.0, 1e9)
        self.minimum.setSuffix(" mm")
        self.minimum.setValue(fp.MinimumClearance.Value)
        layout.addRow(translate("Clearance", "Minimum clearance"), self.minimum)
        self.tolerance = QtGui.QLineEdit(f"{fp.Tolerance.Value:g}")
        self.tolerance.setToolTip(translate("Clearance", "Certified tolerance in mm; 0: the preference, relative to the size"))
        layout.addRow(translate("Clearance", "Tolerance (0: preference)"), self.tolerance)
        self.time_limit = QtGui.QDoubleSpinBox()
        self.time_limit.setRange(0.0, 1e6)
        self.time_limit.setSuffix(" s")
        self.time_limit.setValue(fp.TimeLimit)
        self.time_limit.setToolTip(translate("Clearance", "Seconds an update may refine; 0: no limit"))
        layout.addRow(translate("Clearance", "Time limit"), self.time_limit)
        self.live = QtGui.QCheckBox(translate("Clearance", "Update while an input moves"))
        self.live.setChecked(fp.Live)
        layout.addRow("", self.live)
        self.message = QtGui.QLabel("")
        layout.addRow("", self.message)

    def take_selection(self, prop):
        sel = FreeCADGui.Selection.getSelectionEx("", 0)
        if not sel:
            self.message.setText(translate("Clearance", "Select an object, or faces of it, first"))
            return
        s = sel[0]
        self.links[prop] = (s.Object, [n for n in s.SubElementNames if n])
        self.labels[prop].setText(_describe(self.links[prop]))
        self.message.setText("")

    def changes(self):
        """(property, Python expression) of what differs from the object now."""
        fp, out = self.fp, []
        for prop, link in self.links.items():
            if link is not None:
                out.append((prop, console.expression(link)))
        try:
            tolerance = max(0.0, float(self.tolerance.text()))
        except ValueError:
            tolerance = fp.Tolerance.Value
        for prop, new, old in (("MinimumClearance", self.minimum.value(), fp.MinimumClearance.Value),
                               ("Tolerance", tolerance, fp.Tolerance.Value),
                               ("TimeLimit", self.time_limit.value(), fp.TimeLimit)):
            if abs(new - old) > 1e-12 * max(1.0, abs(old)):
                out.append((prop, repr(new)))
        if self.live.isChecked() != fp.Live:
            out.append(("Live", repr(self.live.isChecked())))
        return out

    def accept(self):
        doc = self.fp.Document
        changes = self.changes()
        if changes:
            target = f"FreeCAD.getDocument({doc.Name!r}).getObject({self.fp.Name!r})"
            doc.openTransaction("Edit clearance")
            try:
                console.run(*[f"{target}.{prop} = {value}" for prop, value in changes],
                            f"FreeCAD.getDocument({doc.Name!r}).recompute()")
            except Exception as exc:  # noqa: BLE001 - reported; the panel stays open
                doc.abortTransaction()
                self.message.setText(str(exc))
                FreeCAD.Console.PrintError(f"Clearance: {self.fp.Label}: {exc}\n")
                return False
            doc.commitTransaction()
        self.close()
        return True

    def reject(self):
        self.close()
        return True

    def close(self):
        EditPanel.current = None
        FreeCADGui.ActiveDocument.resetEdit()
