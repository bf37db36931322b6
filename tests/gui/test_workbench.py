"""GUI check under Xvfb, run as a macro: `freecad tests/gui/test_workbench.py`.

FreeCAD starts with the addon installed, the Clearance workbench activates and
shows its toolbar and menu, the About text names the version and a compute
device, and a screenshot of a document is written. Results go to
$CLEARANCE_GUI_OUT/gui-result.txt; the process ends with os._exit, since
FreeCAD's window does not close by itself.
"""

import os
import traceback

import FreeCAD
import FreeCADGui
from PySide import QtCore, QtGui

OUT = os.environ.get("CLEARANCE_GUI_OUT", "/tmp/clearance-gui")
os.makedirs(OUT, exist_ok=True)
checks = []


def check(name, ok, detail=""):
    checks.append((name, bool(ok), detail))


def run():
    try:
        check("workbench registered", "ClearanceWorkbench" in FreeCADGui.listWorkbenches(),
              ", ".join(sorted(FreeCADGui.listWorkbenches())))
        FreeCADGui.activateWorkbench("ClearanceWorkbench")
        QtGui.QApplication.processEvents()
        wb = FreeCADGui.activeWorkbench()
        check("workbench active", wb.name() == "ClearanceWorkbench", wb.name())
        mw = FreeCADGui.getMainWindow()
        bars = [t for t in mw.findChildren(QtGui.QToolBar) if t.windowTitle() == "Clearance"]
        check("toolbar shown", bars and bars[0].isVisible(), str([t.windowTitle() for t in bars]))
        actions = [a.text() for t in bars for a in t.actions()]
        check("About on the toolbar", "About Clearance" in actions, str(actions))
        menus = [m.title() for m in mw.menuBar().findChildren(QtGui.QMenu)]
        check("menu present", "Clearance" in menus, str(menus))
        from clearance.commands import about
        text = about.about_text()
        import clearance
        check("About names version and device", clearance.__version__ in text and "CPU backend" in text, text)

        doc = FreeCAD.newDocument("ClearanceGui")
        doc.addObject("Part::Box", "Box")
        cyl = doc.addObject("Part::Cylinder", "Cylinder")
        cyl.Placement.Base = FreeCAD.Vector(20, 5, 0)
        doc.recompute()
        view = FreeCADGui.ActiveDocument.ActiveView
        view.viewIsometric()
        view.fitAll()
        QtGui.QApplication.processEvents()
        shot = os.path.join(OUT, "gui-workbench.png")
        mw.grab().save(shot)  # whole window: toolbar and 3D view
        view.saveImage(os.path.join(OUT, "gui-view.png"), 800, 600, "White")
        check("screenshot written", os.path.getsize(shot) > 10000, shot)
    except Exception:
        check("no exception", False, traceback.format_exc())
    failed = [c for c in checks if not c[1]]
    with open(os.path.join(OUT, "gui-result.txt"), "w") as f:
        for name, ok, detail in checks:
            f.write(f"{'ok  ' if ok else 'FAIL'} {name}" + ("" if ok else f": {detail}") + "\n")
        f.write(f"gui: {len(checks) - len(failed)} passed, {len(failed)} failed\n")
    os._exit(0 if checks and not failed else 1)


QtCore.QTimer.singleShot(1500, run)
