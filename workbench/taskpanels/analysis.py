"""The clearance analysis task panel (Resources/ui/analysis.ui): settings and
exclusions stored in the document's analysis group, a cancellable run with a
progress bar, the results table sorted by distance, a click on a row selects
the pair and shows its closest points, objects coloured by their worst status
while the panel is open, CSV / JSON export and an HTML report with pictures."""

import FreeCAD
from FreeCAD import Qt
import FreeCADGui
from PySide import QtCore, QtGui

from .. import exports, progress, resources, settings
from ..gui import console
from ..make.analysis_group import analysis_group
from ..objects.analysis_group import exclusions_from_strings
from ..options import Exclusion
from ..enums import Status
from ..pairs import distance_shown
from ..result import depth_text
from ..verdict import UNDER_MINIMUM

# The table's order of colour classes (verdict.color_class): the worst first.
ORDER = {Status.interference: 0, Status.containment: 0, Status.error: 1, Status.undetermined: 2, UNDER_MINIMUM: 2,
         Status.contact: 3, Status.clear: 4}


translate = Qt.translate


def _link_key(link):
    """A Clearance input (object, [subname]) as a key: the object and its path."""
    subs = link[1] if len(link) > 1 else ()
    subs = [subs] if isinstance(subs, str) else list(subs or ())
    return (link[0].Name, subs[0] if subs else "")


class AnalysisPanel:
    current = None  # the open panel, for scripts and tests

    def __init__(self, doc, selected):
        AnalysisPanel.current = self
        self.doc = doc
        self.selected = list(selected)
        self.results = []
        self.cancelled = False
        self.running = False
        self.colors = {}  # Name -> original ShapeColor, restored on close
        self.form = FreeCADGui.PySideUic.loadUi(resources.ui("analysis"))
        self.form.setWindowIcon(QtGui.QIcon(resources.icon("Clearance_Analysis")))
        f = self.form
        group = analysis_group(doc, create=False)
        f.minimumClearance.setValue(group.MinimumClearance.Value if group else 0.0)
        f.tolerance.setText(f"{group.RelativeTolerance if group else settings.relative_tolerance():g}")
        f.mode.setCurrentIndex(1 if group and group.AgainstRest else 0)
        for e in (group.Exclusions if group else []):
            f.exclusions.addItem(e)
        f.fasteners.setText(", ".join(getattr(group, "Fasteners", []) or []))
        f.components.setChecked(bool(getattr(group, "Components", False)))
        f.includeHidden.setChecked(bool(getattr(group, "IncludeHidden", False)))
        if not self.selected and group:
            self.selected = [o for o in group.Selection if o is not None]
        f.run.clicked.connect(self.run)
        f.cancel.clicked.connect(self.cancel)
        f.excludeObjects.clicked.connect(self.exclude_selected)
        f.excludePair.clicked.connect(self.exclude_pair)
        f.removeExclusion.clicked.connect(lambda: [f.exclusions.takeItem(f.exclusions.row(i))
                                                   for i in f.exclusions.selectedItems()])
        f.results.itemSelectionChanged.connect(self.show_row)
        f.exportCsv.clicked.connect(lambda: self.export_dialog("csv"))
        f.exportJson.clicked.connect(lambda: self.export_dialog("json"))
        f.exportReport.clicked.connect(self.report_dialog)
        f.results.horizontalHeader().setStretchLastSection(True)
        f.summary.setText(translate("Clearance", "{} objects selected").format(len(self.selected))
                          if self.selected else translate("Clearance", "No selection: every part of the document"))

    # --- settings ---------------------------------------------------------
    def exclusions(self):
        return [self.form.exclusions.item(i).text() for i in range(self.form.exclusions.count())]

    def exclude_selected(self):
        for s in FreeCADGui.Selection.getSelection():
            if s.Name not in self.exclusions():
                self.form.exclusions.addItem(s.Name)

    def exclude_pair(self):
        sel = FreeCADGui.Selection.getSelection()
        if len(sel) == 2:
            self.form.exclusions.addItem(Exclusion(sel[0], sel[1]).format())

    def store_settings(self, group):
        group.MinimumClearance = self.form.minimumClearance.value()
        group.RelativeTolerance = self.relative_tolerance()
        group.AgainstRest = self.form.mode.currentIndex() == 1
        group.Exclusions = self.exclusions()
        group.Fasteners = self.fasteners()
        group.Components = self.form.components.isChecked()
        group.IncludeHidden = self.form.includeHidden.isChecked()
        group.Selection = self.selected

    def fasteners(self):
        return [p.strip() for p in self.form.fasteners.text().split(",") if p.strip()]

    def relative_tolerance(self):
        try:
            return max(float(self.form.tolerance.text()), 1e-15)
        except ValueError:
            return settings.relative_tolerance()

    # --- running ------------------------------------------------------------
    def run(self):
        """Runs the analysis through the Python console (echoed, recorded in a macro:
        the clearance.analyze and keep_in_document calls that replay it headless),
        showing its progress here (offered to its progress=True: clearance.progress)."""
        f = self.form
        doc = f"FreeCAD.getDocument({self.doc.Name!r})"
        args = [console.expression(self.selected) if self.selected else f"{doc}.Objects"]
        if self.selected and f.mode.currentIndex() == 1:  # the selection against the rest of the document
            args.append(f"against={doc}.Objects")
        args.append(f"minimum_clearance={f.minimumClearance.value()!r}")
        if self.exclusions():
            exclude = [e.as_tuple() if isinstance(e, Exclusion) else e for e in exclusions_from_strings(self.exclusions())]
            args.append(f"exclude={exclude!r}")  # as a user writes it: names and (a, b) tuples
        if self.fasteners():
            args.append(f"fasteners={self.fasteners()!r}")
        if f.components.isChecked():
            args.append("components=True")
        if f.includeHidden.isChecked():
            args.append("include_hidden=True")
        args += [f"relative_tolerance={self.relative_tolerance()!r}", f"time_limit={settings.time_limit() or None!r}",
                 "progress=True"]
        self.cancelled = False
        self.running = True
        for w in (f.run, f.exportCsv, f.exportJson, f.exportReport):
            w.setEnabled(False)
        f.cancel.setEnabled(True)
        try:
            with progress.shown_by(self.show_progress, self.cancel_requested):
                self.results = console.run(f"analysis_results = clearance.analyze({', '.join(args)})",
                                           f"clearance.keep_in_document(analysis_results, {doc})")["analysis_results"]
        except Exception as exc:  # noqa: BLE001 - reported; the document is unchanged
            FreeCAD.Console.PrintError(f"Clearance analysis: {exc}\n")
            self.results = []
        finally:
            self.running = False
            for w in (f.run, f.exportCsv, f.exportJson, f.exportReport):
                w.setEnabled(True)
            f.cancel.setEnabled(False)
        group = analysis_group(self.doc)
        self.doc.openTransaction("Clearance analysis settings")
        self.store_settings(group)
        self.doc.commitTransaction()
        self.fill_table()
        self.paint()
        failed = sum(1 for p in self.results if not p.passes)
        note = translate("Clearance", " (cancelled)") if self.cancelled else ""
        f.summary.setText(translate("Clearance", "{} pairs, {} failing{}").format(len(self.results), failed, note))
        FreeCAD.Console.PrintMessage(f"Clearance analysis: {len(self.results)} pairs, {failed} failing{note}\n")

    def show_progress(self, done, total, label):
        self.form.progress.setMaximum(max(total, 1))
        self.form.progress.setValue(done)
        self.form.summary.setText(label)
        QtGui.QApplication.processEvents()

    def cancel_requested(self):
        QtGui.QApplication.processEvents()  # lets the Cancel button be pressed during a long pair
        return self.cancelled

    def cancel(self):
        self.cancelled = True

    def fill_table(self):
        table = self.form.results
        table.setRowCount(len(self.results))
        for row, p in enumerate(self.results):
            r = p.result
            if r is not None and not p.measured:  # passed on the parts' boxes alone
                cells = [p.label, distance_shown(p.row), f"[{r.lower:.6g}, -]", p.verdict,
                         translate("Clearance", "boxes apart"), "0"]
            else:
                cells = [p.label,
                         distance_shown(p.row) if r else "",
                         f"[{r.lower:.6g}, {r.upper:.6g}]" if r else "",
                         p.verdict.replace("_", " ") + ("" if p.passes else " - fails")
                         + (translate("Clearance", " (at the limit)") if p.at_limit else "")
                         + (f", {depth_text(r.depth)}" if r is not None and getattr(r, "depth", None) else ""),
                         f"{r.element1}/{r.element2}" if r else p.error,
                         f"{1000 * p.seconds:.0f}"]
            rgb = settings.color(p.verdict)
            for col, text in enumerate(cells):
                item = QtGui.QTableWidgetItem(text)
                if col == 3:
                    item.setBackground(QtGui.QColor.fromRgbF(*rgb, 0.6))
                table.setItem(row, col, item)
        table.resizeColumnsToContents()

    def pair_objects(self):
        """The Clearance objects of the results, by pair."""
        group = analysis_group(self.doc, create=False)
        out = {}
        for fp in (group.Group if group else []):
            link1, link2 = fp.Object1, fp.Object2
            if link1 and link2:
                out[(_link_key(link1), _link_key(link2))] = fp
        return out

    def show_row(self):
        rows = {i.row() for i in self.form.results.selectedItems()}
        if not rows:
            return
        p = self.results[min(rows)]
        objects = self.pair_objects()
        for key, fp in objects.items():
            fp.Visibility = key == (_link_key(p.object1.link()), _link_key(p.object2.link()))
        FreeCADGui.Selection.clearSelection()
        for part in (p.object1, p.object2):
            top, subs = part.link()
            FreeCADGui.Selection.addSelection(top, subs[0] if subs else "")

    def paint(self):
        """Colours each object by its worst status (restored when the panel closes)."""
        worst = {}
        for p in self.results:
            for obj in (p.object1.obj, p.object2.obj):
                if obj.Name not in worst or ORDER[p.verdict] < ORDER[worst[obj.Name][1]]:
                    worst[obj.Name] = (obj, p.verdict)
        for name, (obj, verdict) in worst.items():
            vo = getattr(obj, "ViewObject", None)
            if vo is None or not hasattr(vo, "ShapeColor"):
                continue
            self.colors.setdefault(name, vo.ShapeColor)
            vo.ShapeColor = settings.color(verdict)

    def restore_colors(self):
        for name, color in self.colors.items():
            obj = self.doc.getObject(name)
            if obj is not None and getattr(obj, "ViewObject", None) is not None:
                obj.ViewObject.ShapeColor = color
        self.colors = {}

    # --- export ----------------------------------------------------------------
    def export(self, kind, path):
        (exports.export_csv if kind == "csv" else exports.export_json)(self.results, path)
        FreeCAD.Console.PrintMessage(f"Clearance analysis: wrote {path}\n")

    def export_dialog(self, kind):
        pattern = "CSV (*.csv)" if kind == "csv" else "JSON (*.json)"
        path, _ = QtGui.QFileDialog.getSaveFileName(self.form, translate("Clearance", "Export clearance results"),
                                                    f"clearance.{kind}", pattern)
        if path:
            self.export(kind, path)

    def report(self, folder):
        page = exports.export_report(self.results, folder, title=f"Clearance analysis of {self.doc.Label}")
        FreeCAD.Console.PrintMessage(f"Clearance analysis: wrote {page}\n")
        return page

    def report_dialog(self):
        folder = QtGui.QFileDialog.getExistingDirectory(self.form, translate("Clearance", "Folder for the clearance report"))
        if folder:
            QtGui.QApplication.setOverrideCursor(QtGui.QCursor(QtCore.Qt.WaitCursor))
            try:
                self.report(folder)
            finally:
                QtGui.QApplication.restoreOverrideCursor()

    # --- task dialog ---------------------------------------------------------
    def getStandardButtons(self):
        return 0x00200000  # Close

    def reject(self):
        if self.running:
            self.cancelled = True
            return False
        self.restore_colors()
        AnalysisPanel.current = None
        FreeCADGui.Control.closeDialog()
        return True

    def accept(self):
        return self.reject()
