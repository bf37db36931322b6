"""Preferences > Clearance: compute device (the OpenCL devices found, plus the
CPU backend), default tolerance, time limit of a GUI update, memory budget,
and the status colours."""

from FreeCAD import Qt
from PySide import QtGui

from .. import devices, settings
from ..enums import Status
from ..verdict import UNDER_MINIMUM


translate = Qt.translate


class PreferencesPage:
    def __init__(self, parent=None):
        self.form = QtGui.QWidget(parent)
        self.form.setWindowTitle(translate("Clearance", "Clearance"))
        layout = QtGui.QFormLayout(self.form)
        self.device = QtGui.QComboBox()
        self.device.setToolTip(translate("Clearance", "Where the parallel work runs; needs a restart of queries "
                                                      "already prepared"))
        layout.addRow(translate("Clearance", "Compute device"), self.device)
        self.tolerance = QtGui.QLineEdit()
        self.tolerance.setToolTip(translate("Clearance", "Certified tolerance on upper - lower, relative to the "
                                                         "pair's size"))
        layout.addRow(translate("Clearance", "Default relative tolerance"), self.tolerance)
        self.time_limit = QtGui.QDoubleSpinBox()
        self.time_limit.setRange(0, 3600)
        self.time_limit.setSuffix(" s")
        self.time_limit.setToolTip(translate("Clearance", "New Clearance objects stop refining after this long "
                                                          "(0: no limit); the interval stays certified"))
        layout.addRow(translate("Clearance", "Time limit per update"), self.time_limit)
        self.memory = QtGui.QSpinBox()
        self.memory.setRange(0, 1 << 20)
        self.memory.setSuffix(" MiB")
        self.memory.setSpecialValueText(translate("Clearance", "library default (256 MiB)"))
        layout.addRow(translate("Clearance", "Memory budget per body and query"), self.memory)
        self.colors = {}
        for kind in (Status.interference, Status.contact, UNDER_MINIMUM, Status.undetermined, Status.clear):
            button = QtGui.QPushButton()
            button.clicked.connect(lambda checked=False, k=kind: self.pick(k))
            self.colors[kind] = [button, settings.color(kind)]
            layout.addRow(translate("Clearance", kind.replace("_", " ").capitalize() + " colour"), button)

    def _show(self, kind):
        button, rgb = self.colors[kind]
        r, g, b = (int(255 * c) for c in rgb)
        button.setStyleSheet(f"background-color: rgb({r}, {g}, {b})")

    def pick(self, kind):
        rgb = self.colors[kind][1]
        c = QtGui.QColorDialog.getColor(QtGui.QColor.fromRgbF(*rgb), self.form)
        if c.isValid():
            self.colors[kind][1] = (c.redF(), c.greenF(), c.blueF())
            self._show(kind)

    def loadSettings(self):
        self.device.clear()
        self.device.addItem(translate("Clearance", "Default (PoCL, else CPU)"), "")
        found, notice = devices()
        for i, d in enumerate(found):
            if d["platform"] == "CPU backend":
                self.device.addItem(f"CPU backend: {d['name']}", "cpu")
            else:
                self.device.addItem(f"{d['platform']}: {d['name']} [{d['type']}]", f"opencl:{i}")
        current = settings.device() or ""
        index = self.device.findData(current)
        self.device.setCurrentIndex(max(index, 0))
        self.tolerance.setText(f"{settings.relative_tolerance():g}")
        self.time_limit.setValue(settings.time_limit())
        self.memory.setValue(settings.memory_budget_mb())
        for kind in self.colors:
            self.colors[kind][1] = settings.color(kind)
            self._show(kind)

    def saveSettings(self):
        try:
            tol = float(self.tolerance.text())
        except ValueError:
            tol = settings.relative_tolerance()
        settings.save(device=self.device.currentData() or "", relative_tolerance=tol,
                      time_limit=self.time_limit.value(), memory_budget_mb=self.memory.value())
        for kind, (_, rgb) in self.colors.items():
            settings.set_color(kind, rgb)
