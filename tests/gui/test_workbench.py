"""GUI check under Xvfb, run as a macro: `freecad tests/gui/test_workbench.py`.

FreeCAD starts with the addon installed; the Clearance workbench activates and
shows its toolbar and menu; each command runs on a prepared selection and
makes the right Clearance object; a moved part updates its Clearance object
live; the analysis panel opens, runs, fills its table and exports; the
preferences page lists the devices. Screenshots of each step go to
$CLEARANCE_GUI_OUT (gui-*.png) and are checked not to be blank; the report view
must show no error. Results go to $CLEARANCE_GUI_OUT/gui-result.txt; the
process ends with os._exit, since FreeCAD's window does not close by itself.
"""

import csv
import json
import os
import sys
import traceback

import FreeCAD
import FreeCADGui
import Part
from PySide import QtCore, QtGui

OUT = os.environ.get("CLEARANCE_GUI_OUT", "/tmp/clearance-gui")
# The checkout (tools/make_demo_assembly.py): tools/test.sh says where; a macro may have no __file__.
ROOT = os.environ.get("CLEARANCE_SOURCE") or os.path.join(os.path.dirname(os.path.abspath(globals().get("__file__", "."))), "..", "..")
os.makedirs(OUT, exist_ok=True)
V = FreeCAD.Vector
checks = []
uncaught = []
sys.excepthook = lambda *exc: uncaught.append("".join(traceback.format_exception(*exc)))


def check(name, ok, detail=""):
    checks.append((name, bool(ok), detail))


def settle():
    for _ in range(5):
        QtGui.QApplication.processEvents()


def not_blank(path):
    """The image exists and is not one flat colour."""
    img = QtGui.QImage(path)
    if img.isNull():
        return False
    colors = {img.pixel(x, y) for x in range(0, img.width(), 7) for y in range(0, img.height(), 7)}
    return len(colors) > 20


def fit_to_parts(view, aspect, fill=0.85):
    """Fit all, then centre the camera on the visible shapes' box and zoom until it
    fills `fill` of an image of the given width/height (Fit all fits the box's
    sphere to the window, which leaves a flat assembly a third of a wide picture)."""
    from pivy import coin
    view.fitAll()
    settle()
    box = FreeCAD.BoundBox()
    for obj in FreeCAD.ActiveDocument.Objects:  # top-level objects; an App::Part's shape holds its children, placed
        if obj.Visibility and not any(p.isDerivedFrom("App::Part") for p in obj.InList):
            shape = Part.getShape(obj)
            # FreeCAD 1.0 gives an origin's axes and planes a shape, far larger than the parts.
            if not shape.isNull() and shape.Faces and shape.BoundBox.DiagonalLength < 1e9:
                box.add(shape.BoundBox)
    camera = view.getCameraNode()
    if not box.isValid() or not hasattr(camera, "height"):
        return
    turn = camera.orientation.getValue()
    right, up, back = (turn.multVec(coin.SbVec3f(*axis)) for axis in ((1, 0, 0), (0, 1, 0), (0, 0, 1)))
    corners = [coin.SbVec3f(x, y, z) for x in (box.XMin, box.XMax) for y in (box.YMin, box.YMax)
               for z in (box.ZMin, box.ZMax)]
    across = [c.dot(right) for c in corners]
    along = [c.dot(up) for c in corners]
    centre = coin.SbVec3f(box.Center.x, box.Center.y, box.Center.z)
    depth = (camera.position.getValue() - centre).dot(back)
    camera.position.setValue(centre + back * depth)
    # An image wider than tall shows `height` vertically and aspect * height across.
    camera.height.setValue(max(max(along) - min(along), (max(across) - min(across)) / aspect) / fill)
    settle()


def view_shot(name):
    view = FreeCADGui.ActiveDocument.ActiveView
    view.viewIsometric()
    fit_to_parts(view, 900 / 600)
    path = os.path.join(OUT, f"gui-{name}.png")
    view.saveImage(path, 900, 600, "White")
    check(f"screenshot {name} not blank", not_blank(path), path)
    return path


def window_shot(name):
    """The main window as it shows. FreeCAD 1.0's 3D view is an OpenGL widget that a
    window grab leaves blank: the view is rendered offscreen at its size and painted
    where it sits (on 0.20 the same picture over itself)."""
    settle()
    path = os.path.join(OUT, f"gui-{name}.png")
    mw = FreeCADGui.getMainWindow()
    shot = mw.grab()
    area = mw.findChild(QtGui.QMdiArea)
    sub = area.activeSubWindow() if area is not None else None
    doc = FreeCADGui.ActiveDocument
    if sub is not None and sub.widget() is not None and doc is not None and hasattr(doc.ActiveView, "saveImage"):
        widget = sub.widget()
        at, size = widget.mapTo(mw, QtCore.QPoint(0, 0)), widget.size()
        rendered = os.path.join(OUT, f".view-{name}.png")
        doc.ActiveView.saveImage(rendered, size.width(), size.height(), "Current")
        painter = QtGui.QPainter(shot)
        painter.drawImage(at, QtGui.QImage(rendered))
        painter.end()
        os.remove(rendered)
    shot.save(path)
    check(f"screenshot {name} not blank", not_blank(path), path)
    return path


def select(*items):
    FreeCADGui.Selection.clearSelection()
    for obj, sub, point in items:
        if point is None:
            FreeCADGui.Selection.addSelection(obj.Document.Name, obj.Name, sub)
        else:
            FreeCADGui.Selection.addSelection(obj.Document.Name, obj.Name, sub, point.x, point.y, point.z)
    settle()


def new_clearances(doc, before):
    return [o for o in doc.Objects if o.Name not in before and o.Name.startswith("Clearance")
            and "Status" in o.PropertiesList]


def run_command(doc, name):
    before = {o.Name for o in doc.Objects}
    active = FreeCADGui.Command.get(name).isActive() if hasattr(FreeCADGui, "Command") else True
    check(f"{name} active on its selection", active)
    FreeCADGui.runCommand(name)
    settle()
    made = new_clearances(doc, before)
    check(f"{name} made one Clearance object", len(made) == 1, str([o.Name for o in made]))
    return made[0] if made else None


def console_lines():
    """The commands echoed in the Python console, in order."""
    edits = [w for w in FreeCADGui.getMainWindow().findChildren(QtGui.QPlainTextEdit) if w.objectName() == "Python console"]
    text = edits[0].toPlainText() if edits else ""
    return [line[4:] for line in text.splitlines() if line.startswith(">>> ")]


REPLAY = """
import sys
import FreeCAD
FreeCAD.openDocument(sys.argv[-2])
with open(sys.argv[-1]) as f:
    lines = f.read().splitlines()
for line in lines:
    exec(line)
    if line.startswith("clearance_object ="):
        print("made", repr(clearance_object.Distance.Value), clearance_object.Status, flush=True)
    if line.startswith("analysis_results ="):
        print("analysis", len(analysis_results), sorted(p.status for p in analysis_results), flush=True)
"""


def replay_headless(doc, lines):
    """Runs the echoed lines in freecadcmd on the saved document: what a recorded macro does."""
    import subprocess
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, doc.Name + ".FCStd")  # the same document name as in the lines
        doc.saveCopy(path)
        script, macro = os.path.join(tmp, "replay.py"), os.path.join(tmp, "macro.py")
        with open(script, "w") as f:
            f.write(REPLAY)
        with open(macro, "w") as f:
            f.write("\n".join(lines))
        p = subprocess.run(["freecadcmd", script, path, macro], capture_output=True, text=True, timeout=300)
        return p.stdout + p.stderr


def run():
    # Script commands echoed in the Python console, as a user who learns the API from it sees them.
    macro_params = FreeCAD.ParamGet("User parameter:BaseApp/Preferences/Macro")
    echo_before = macro_params.GetBool("ScriptToPyConsole", False)
    macro_params.SetBool("ScriptToPyConsole", True)
    try:
        check("workbench registered", "ClearanceWorkbench" in FreeCADGui.listWorkbenches(),
              ", ".join(sorted(FreeCADGui.listWorkbenches())))
        FreeCADGui.activateWorkbench("ClearanceWorkbench")
        settle()
        wb = FreeCADGui.activeWorkbench()
        check("workbench active", wb.name() == "ClearanceWorkbench", wb.name())
        mw = FreeCADGui.getMainWindow()
        bars = [t for t in mw.findChildren(QtGui.QToolBar) if t.windowTitle() == "Clearance"]
        check("toolbar shown", bars and bars[0].isVisible(), str([t.windowTitle() for t in bars]))
        actions = [a.text() for t in bars for a in t.actions()]
        for text in ("Point to face", "Face clearance", "Solid clearance", "Clearance analysis...", "Clearance sweep"):
            check(f"'{text}' on the toolbar", text in actions, str(actions))
        menus = [m.title() for m in mw.menuBar().findChildren(QtGui.QMenu)]
        check("menu present", "Clearance" in menus, str(menus))
        from clearance.commands import about
        text = about.about_text()
        import clearance
        check("About names version and device", clearance.__version__ in text and "CPU backend" in text, text)

        # The main job's demo assembly: a plate with a pin in its hole (0.5 clearance), a
        # block on the plate (contact), a rod through the block (interference), and its
        # cap moved into an App::Part 8 higher, so that container placements count.
        doc = FreeCAD.newDocument("ClearanceGui")
        import importlib.util
        spec = importlib.util.spec_from_file_location("make_demo_assembly", os.path.join(ROOT, "tools", "make_demo_assembly.py"))
        demo = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(demo)
        plate, pin, block, rod, cap = demo.build(doc)
        holder = doc.addObject("App::Part", "Holder")
        holder.Placement.Base = V(0, 0, 8)
        holder.addObject(cap)
        doc.recompute()
        # A combo view wide enough for the analysis table.
        for dock in mw.findChildren(QtGui.QDockWidget):
            if dock.objectName() == "Combo View":
                mw.resizeDocks([dock], [640], QtCore.Qt.Horizontal)
        window_shot("workbench")

        # Face clearance: the plate's top face and the cap (inside the App::Part, 12 above it).
        top = next(f"Face{i + 1}" for i, f in enumerate(plate.Shape.Faces)
                   if abs(f.CenterOfMass.z - 5) < 1e-9 and f.Area > 100)
        select((plate, top, None), (holder, "Cap.Face1", None))
        fc = run_command(doc, "Clearance_FaceClearance")
        if fc:
            check("face clearance: plate top to the cap in the Part is 12", abs(fc.Distance.Value - 12) < 1e-4
                  and fc.Status == "clear" and fc.Element1 == top, f"{fc.Distance} {fc.Status} {fc.Element1}")
            view_shot("face-clearance")
            # One undo step takes the object back, redo brings it again.
            name = fc.Name
            doc.undo()
            settle()
            check("undo removes the new Clearance object", doc.getObject(name) is None)
            doc.redo()
            settle()
            fc = doc.getObject(name)
            check("redo brings it back", fc is not None and abs(fc.Distance.Value - 12) < 1e-4)
            if fc:
                fc.Visibility = False

        # Point to face: a vertex of the block against the rod's side.
        select((rod, "Face1", None), (block, "Vertex2", None))
        pf = run_command(doc, "Clearance_PointFace")
        if pf:
            vertex = block.Shape.Vertexes[1].Point
            side = rod.Shape.Faces[0]
            exact = side.distToShape(Part.Vertex(vertex))[0]
            check("point to face matches OCCT on a cylinder", abs(pf.Distance.Value - exact) < 1e-4 and
                  pf.Lower.Value <= exact + 1e-9, f"{pf.Distance} vs {exact}")
            view_shot("point-to-face")
            pf.Visibility = False

        # Face clearance between two edges: one of the block, a curved one of the cap in the App::Part.
        rim = next(f"Edge{i + 1}" for i, e in enumerate(cap.Shape.Edges) if not e.Degenerated and e.Curve.TypeId == "Part::GeomCircle")
        select((block, "Edge1", None), (holder, "Cap." + rim, None))
        ec = run_command(doc, "Clearance_FaceClearance")
        if ec:
            e1 = Part.getShape(block, "Edge1", needSubElement=True)
            e2 = Part.getShape(holder, "Cap." + rim, needSubElement=True)
            exact = e1.distToShape(e2)[0]
            check("edge clearance matches OCCT, witnesses named as edges or vertices",
                  ec.Lower.Value <= exact + 1e-9 and abs(ec.Distance.Value - exact) < 1e-4
                  and all(e.split(".")[-1].startswith(("Edge", "Vertex")) for e in (ec.Element1, ec.Element2)),
                  f"{ec.Distance} vs {exact}; {ec.Element1} - {ec.Element2}")
            view_shot("edge-clearance")
            ec.Visibility = False

        # Solid clearance: the pin in the plate's hole: 0.5 all round.
        select((pin, "Face1", None), (plate, "", None))
        sc = run_command(doc, "Clearance_SolidClearance")
        if sc:
            check("solid clearance: pin in hole is 0.5, clear", abs(sc.Distance.Value - 0.5) < 1e-5
                  and sc.Status == "clear", f"{sc.Distance} {sc.Status}")
            view_shot("solid-clearance")

            # Live: moving the pin updates its Clearance object without a recompute.
            pin.Placement.Base = V(15.3, 20, -5)
            settle()
            check("live update after a move", abs(sc.Distance.Value - 0.2) < 1e-5, f"{sc.Distance}")
            status = mw.statusBar().currentMessage()
            check("update time in the status bar", "Clearance updated in" in status, status)
            pin.Placement.Base = V(15, 20, -5)
            settle()

            # Double-click opens the edit panel; OK applies through the console in one undo step.
            FreeCADGui.ActiveDocument.setEdit(sc, 0)
            settle()
            from clearance.taskpanels.edit_clearance import EditPanel
            editor = EditPanel.current
            check("double-click edit opens the edit panel", editor is not None and FreeCADGui.Control.activeDialog())
            if editor:
                window_shot("edit-panel")
                editor.minimum.setValue(0.6)
                editor.accept()
                settle()
                check("edit: minimum clearance 0.6 applied, the 0.5 pin now fails",
                      abs(sc.MinimumClearance.Value - 0.6) < 1e-12 and not sc.Passes and EditPanel.current is None
                      and not FreeCADGui.Control.activeDialog(), f"{sc.MinimumClearance} {sc.Passes}")
                check("edit echoed in the console", any(line.endswith(".MinimumClearance = 0.6") for line in console_lines()),
                      str(console_lines()[-5:]))
                doc.undo()
                settle()
                check("undo takes the edit back", sc.MinimumClearance.Value == 0 and sc.Passes, f"{sc.MinimumClearance}")
            sc.Visibility = False

        # Show overlap: the rod through the block, their common solid in red (one undo step).
        rod_block = clearance.make_clearance(doc.getObject("Rod"), doc.getObject("Block"))
        rod_block.MeasureDepth = True
        doc.recompute()
        settle()
        label = list(rod_block.ViewObject.Proxy.text.getField("string").getValues())
        check("the label says how deep an interference goes", label and "mm deep" in label[0]
              and rod_block.DepthUpper.Value > 0, str(label))
        select((rod_block, "", None))
        active = FreeCADGui.Command.get("Clearance_ShowOverlap").isActive()
        check("Clearance_ShowOverlap active on an interfering Clearance object", active)
        before = {o.Name for o in doc.Objects}
        FreeCADGui.runCommand("Clearance_ShowOverlap")
        settle()
        shown = [o for o in doc.Objects if o.Name not in before and o.Name.startswith("Overlap")]
        check("show overlap adds one red solid with its volume", len(shown) == 1 and shown[0].Shape.Volume > 0
              and shown[0].ViewObject.ShapeColor[0] > 0.8 and "mm3" in shown[0].Label,
              str([(o.Label, o.Shape.Volume) for o in shown]))
        if shown:
            check("the overlap is selected (drawn on top)",
                  [o.Name for o in FreeCADGui.Selection.getSelection()] == [shown[0].Name])
            FreeCADGui.Selection.clearSelection()
            block = doc.getObject("Block")
            block.Visibility = False  # the overlap lies inside the block: seen with it hidden
            view_shot("overlap")
            block.Visibility = True
            doc.undo()
            settle()
            check("undo takes the overlap back", not [o for o in doc.Objects if o.Name.startswith("Overlap")])
        doc.removeObject(rod_block.Name)
        select((doc.getObject("Plate"), "", None))
        check("Clearance_ShowOverlap inactive without an interfering Clearance object",
              not FreeCADGui.Command.get("Clearance_ShowOverlap").isActive())

        check_sweep(doc, holder)

        # The analysis panel on everything.
        FreeCADGui.Selection.clearSelection()
        FreeCADGui.runCommand("Clearance_Analysis")
        settle()
        from clearance.taskpanels import analysis as analysis_panel
        panel = analysis_panel.AnalysisPanel.current
        check("analysis panel open", panel is not None and FreeCADGui.Control.activeDialog())
        if panel:
            panel.form.minimumClearance.setValue(1.0)
            panel.run()
            settle()
            rows = panel.form.results.rowCount()
            check("analysis table filled (5 parts: 10 pairs)", rows == 10, str(rows))
            statuses = {(p.object1.Name, p.object2.Name): p.status for p in panel.results}
            found = {tuple(sorted(k)): v for k, v in statuses.items()}
            check("analysis: rod interferes with block", found.get(("Block", "Rod")) == "interference", str(found))
            check("analysis: block touches plate", found.get(("Block", "Plate")) == "contact", str(found))
            panel.form.results.selectRow(0)
            settle()
            window_shot("analysis-panel")
            view_shot("analysis-view")
            csv_path, json_path = os.path.join(OUT, "analysis.csv"), os.path.join(OUT, "analysis.json")
            panel.export("csv", csv_path)
            panel.export("json", json_path)
            with open(csv_path) as f:
                rows_csv = list(csv.DictReader(f))
            with open(json_path) as f:
                data = json.load(f)
            check("CSV and JSON exports hold every pair", len(rows_csv) == 10 and len(data["pairs"]) == 10,
                  f"{len(rows_csv)} {len(data['pairs'])}")
            page = panel.report(os.path.join(OUT, "analysis-report"))
            html = open(page, encoding="utf-8").read()
            failing_with_points = sum(1 for p in panel.results if not p.passes and p.result and p.result.point1)
            pictures = [f for f in os.listdir(os.path.dirname(page)) if f.endswith(".png")]
            check("HTML report: every pair in its table, a picture per failing pair",
                  html.count("<tr class=") == 10 and len(pictures) == failing_with_points > 0
                  and all(not_blank(os.path.join(os.path.dirname(page), f)) for f in pictures),
                  f"{html.count('<tr class=')} rows, {pictures}, {failing_with_points} failing")
            from clearance.make.analysis_group import analysis_group
            group = analysis_group(doc, create=False)
            measured = sum(1 for p in panel.results if p.measured)
            kept = json.loads(group.Results) if group is not None else {}
            check("results kept in a group: an object per measured pair, the table of all",
                  group is not None and 0 < measured < 10 and len(group.Group) == measured
                  and len(kept["pairs"]) == measured and kept["clear_by_boxes"] == 10 - measured,
                  f"{group and len(group.Group)} objects, {measured} measured, {kept.get('clear_by_boxes')} by boxes")
            # Exclusions from the selection, remembered in the document; a cancelled run.
            select((doc.getObject("Rod"), "", None))
            panel.form.excludeObjects.click()
            check("exclusion added from the selection", panel.exclusions() == ["Rod"], str(panel.exclusions()))
            panel.form.fasteners.setText("Pin")  # the pin (0.5 in its hole, under the minimum of 1) as a fastener
            panel.run()
            settle()
            check("excluded object left out (6 pairs)", panel.form.results.rowCount() == 6,
                  str(panel.form.results.rowCount()))
            check("exclusions stored in the group", list(analysis_group(doc).Exclusions) == ["Rod"])
            pin = [p for p in panel.results if {p.object1.Name, p.object2.Name} == {"Plate", "Pin"}]
            check("a fastener's pair passes; the fasteners stored in the group",
                  pin and pin[0].passes and pin[0].fastener and list(analysis_group(doc).Fasteners) == ["Pin"],
                  str(pin))
            panel.form.fasteners.setText("")
            QtCore.QTimer.singleShot(0, panel.form.cancel.click)
            panel.run()
            settle()
            # The near pairs are left "not done"; the pairs the boxes decided before any query stay decided.
            check("cancel stops the run", "cancelled" in panel.form.summary.text()
                  and any(p.error.startswith("not done") for p in panel.results),
                  f"{panel.form.results.rowCount()} {panel.form.summary.text()}")
            panel.reject()
            settle()

        # Every command went through the console: the echo is the macro a recording makes,
        # and it replays headless with the same answers.
        lines = console_lines()
        made = [line for line in lines if line.startswith("clearance_object = clearance.make_clearance(")]
        analyses = [line for line in lines if line.startswith("analysis_results = clearance.analyze(")]
        check("commands echoed in the console (4 measurements, 3 analyses)", len(made) == 4 and len(analyses) == 3,
              "\n".join(lines[-30:]))
        if made and analyses:
            imports = [line for line in lines if line in ("import FreeCAD", "import clearance")]
            check("the console echo imports clearance", "import clearance" in imports, str(lines[:10]))
            out = replay_headless(doc, imports + made + analyses[:1])
            got = [line.split() for line in out.splitlines() if line.startswith("made ")]
            gui = [fc, pf, ec, sc]
            check("the echoed commands replay headless with the same distances",
                  len(got) == 4 and all(o is not None and abs(float(g[1]) - o.Distance.Value) < 1e-6 and g[2] == o.Status
                                        for g, o in zip(got, gui)), out[-1500:])
            check("the echoed analysis replays headless: 10 pairs", any(line.startswith("analysis 10 ")
                                                                        for line in out.splitlines()), out[-1500:])

        check_as1_imports()
        check_assembly()
        check_old_module_paths(doc)

        # Preferences page.
        from clearance.gui.preferences_page import PreferencesPage
        page = PreferencesPage()
        page.loadSettings()
        check("preferences list the CPU backend", any("CPU backend" in page.device.itemText(i)
                                                      for i in range(page.device.count())))
        page.form.resize(520, 300)
        page.form.show()
        settle()
        path = os.path.join(OUT, "gui-preferences.png")
        page.form.grab().save(path)
        check("screenshot preferences not blank", not_blank(path), path)
        page.form.hide()
    except Exception:
        check("no exception", False, traceback.format_exc())
    macro_params.SetBool("ScriptToPyConsole", echo_before)  # the user's setting back
    report = mw_report_text()
    check("no error in the report view", "Traceback" not in report and "Clearance:" not in
          "\n".join(line for line in report.splitlines() if "rror" in line), report[-2000:])
    check("no uncaught exception", not uncaught, "\n".join(uncaught))
    failed = [c for c in checks if not c[1]]
    with open(os.path.join(OUT, "gui-result.txt"), "w") as f:
        for name, ok, detail in checks:
            f.write(f"{'ok  ' if ok else 'FAIL'} {name}" + ("" if ok else f": {detail}") + "\n")
        f.write(f"gui: {len(checks) - len(failed)} passed, {len(failed)} failed\n")
    os._exit(0 if checks and not failed else 1)


AS1 = os.path.join(ROOT, "..", "shared", "models", "gmsh", "as1-tu-203.stp")


def check_assembly():
    """FreeCAD 1.0's Assembly workbench: the analysis panel on an Assembly with a grounded
    base, a post and a lever on a revolute joint (tests/python/documents.py) measures the
    three parts and never the joints; its screenshots. FreeCAD 0.20 has no Assembly
    workbench: nothing to check there (the Python suite skips its joint tests, saying so)."""
    from clearance.freecad_versions import assembly_utilities
    if assembly_utilities() is None:
        return
    sys.path.insert(0, os.path.join(ROOT, "tests", "python"))
    from documents import HingeAssembly
    from clearance.taskpanels import analysis as analysis_panel
    before = FreeCAD.ActiveDocument
    doc = FreeCAD.newDocument("HingeAssembly")
    FreeCAD.setActiveDocument(doc.Name)
    h = HingeAssembly(doc)
    settle()
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.runCommand("Clearance_Analysis")
    settle()
    panel = analysis_panel.AnalysisPanel.current
    check("assembly: analysis panel open", panel is not None)
    if panel:
        panel.form.minimumClearance.setValue(2.5)  # the lever's 2 mm fail it: measured, drawn
        panel.run()
        settle()
        pairs = {frozenset((p.object1.name, p.object2.name)): p for p in panel.results}
        check("assembly: three parts, three pairs, no joint among them",
              set(pairs) == {frozenset(("Assembly/Base", "Assembly/Lever")), frozenset(("Assembly/Base", "Assembly/Post")),
                             frozenset(("Assembly/Lever", "Assembly/Post"))}, str(list(pairs)))
        lever = pairs.get(frozenset(("Assembly/Base", "Assembly/Lever")))
        exact = h.lever.Shape.distToShape(h.base.Shape)[0]
        check("assembly: the lever 2 mm above the base, as OCCT says",
              lever is not None and lever.result.lower <= exact + 1e-7 <= lever.result.upper + 1e-4 and abs(exact - 2) < 1e-6,
              f"{lever and (lever.result.lower, lever.result.upper)} {exact}")
        check("assembly: the lever's two pairs fail 2.5, the base and the post pass",
              sorted(p.passes for p in panel.results) == [False, False, True], str([p.passes for p in panel.results]))
        panel.form.results.selectRow(0)
        settle()
        view = FreeCADGui.ActiveDocument.ActiveView
        view.viewIsometric()
        fit_to_parts(view, 860 / 900)
        window_shot("assembly-analysis")
        FreeCADGui.Control.closeDialog()
        settle()
    # Clearance sweep on the hinge and the post: the lever through the joint's range.
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(h.hinge)
    FreeCADGui.Selection.addSelection(h.post)
    check("assembly: Clearance_Sweep active on a joint and a part", FreeCADGui.Command.get("Clearance_Sweep").isActive())
    FreeCADGui.runCommand("Clearance_Sweep")
    settle()
    sweeps = [o for o in doc.Objects if getattr(o, "Joint", None) is h.hinge]
    check("assembly: the sweep keeps the joint, the lever past the post, minimum as OCCT's",
          len(sweeps) == 1 and sweeps[0].Status == "clear" and 1.78 < sweeps[0].Lower.Value <= 1.8011,
          str([(o.Label, o.Status, o.Lower) for o in sweeps]))
    if FreeCADGui.Control.activeDialog():
        window_shot("assembly-sweep")
        FreeCADGui.Control.closeDialog()
        settle()
    FreeCAD.closeDocument(doc.Name)
    if before is not None:
        FreeCAD.setActiveDocument(before.Name)
    settle()


def check_sweep(doc, holder):
    """Clearance sweep: the cap (in the App::Part) turned about the pin's axis past the
    rod; its closest approach is over the rod's end, 5.5 apart (the cap's 3 and the
    rod's 1.5 off a height difference of 10)."""
    import math
    pin, rod, cap = doc.getObject("Pin"), doc.getObject("Rod"), doc.getObject("Cap")
    select((holder, "Cap.", None), (rod, "", None), (pin, "Face1", None))
    check("Clearance_Sweep active on moving part, fixed part and axis",
          FreeCADGui.Command.get("Clearance_Sweep").isActive())
    before = {o.Name for o in doc.Objects}
    FreeCADGui.runCommand("Clearance_Sweep")
    settle()
    made = [o for o in doc.Objects if o.Name not in before and o.Name.startswith("Sweep")]
    check("Clearance_Sweep made one sweep object", len(made) == 1, str([o.Name for o in made]))
    if not made:
        return
    fp = made[0]
    turn = 2 * math.degrees(math.atan2(10, 35))  # from the cap over to the rod's end, clockwise seen from +z
    check("the sweep's minimum is 5.5 over the rod's end, between sampling steps",
          fp.Status == "clear" and fp.Lower.Value <= 5.5 + 1e-9 <= fp.Upper.Value + 2e-9
          and abs(fp.At - (360 - turn if fp.Axis.z > 0 else turn)) < 0.5,
          f"{fp.Status} [{fp.Lower}, {fp.Upper}] at {fp.At}, axis {fp.Axis}")
    from clearance.taskpanels.sweep import SweepPanel
    panel = SweepPanel.current
    check("the sweep's panel opens with its profile plotted", panel is not None and panel.picture is not None
          and not panel.plot.pixmap().isNull())
    if panel is None:
        return
    panel.minimum.setValue(6.0)
    panel.sweep()
    settle()
    check("a minimum clearance of 6 is first crossed before the closest approach",
          len(fp.FirstBelow) == 2 and fp.FirstBelow[1] < fp.At and not fp.Passes, str(list(fp.FirstBelow)))
    home = FreeCAD.Placement(cap.Placement)

    def same(p, q, tol):
        return max(abs(a - b) for a, b in zip(p.toMatrix().A, q.toMatrix().A)) < tol
    t = panel.show_at(0.5 * (panel.picture._left + panel.picture._right))
    settle()
    moved = cap.getGlobalPlacement().Base
    radius = math.hypot(moved.x - 15, moved.y - 20)
    check("clicking the plot turns the cap about the pin's axis to that parameter",
          t is not None and not same(cap.Placement, home, 1e-9) and abs(radius - math.hypot(35, 10)) < 1e-6
          and abs(moved.z - 20) < 1e-9, f"t={t} {moved} r={radius}")
    window_shot("sweep-panel")
    panel.move_to(fp.At)  # the cap at its closest approach, the sweep's witnesses drawn
    view_shot("sweep")
    FreeCADGui.Control.activeDialog() and panel.accept()
    settle()
    check("OK puts the cap back", same(cap.Placement, home, 1e-12), str(cap.Placement))
    fp.ViewObject.Visibility = False


def check_old_module_paths(doc):
    """A document saved before the objects/ and viewproviders/ layout names
    clearance.feature and clearance.gui.view_provider: it opens with its
    Clearance objects drawn by their view provider."""
    import tempfile
    import zipfile
    from clearance.viewproviders.clearance import ViewProviderClearance
    with tempfile.TemporaryDirectory() as tmp:
        new, old = os.path.join(tmp, "new.FCStd"), os.path.join(tmp, "old.FCStd")
        doc.saveCopy(new)
        renamed = {"Document.xml": ('module="clearance.objects.clearance"', 'module="clearance.feature"'),
                   "GuiDocument.xml": ('module="clearance.viewproviders.clearance"', 'module="clearance.gui.view_provider"')}
        seen = []
        with zipfile.ZipFile(new) as z, zipfile.ZipFile(old, "w") as out:
            for item in z.infolist():
                data = z.read(item.filename)
                if item.filename in renamed:
                    now, before = renamed[item.filename]
                    text = data.decode("utf-8")
                    seen.append(now in text)
                    data = text.replace(now, before).encode("utf-8")
                out.writestr(item, data)
        reopened = FreeCAD.openDocument(old)
        settle()
        try:
            kept = [o for o in reopened.Objects if getattr(getattr(o, "Proxy", None), "Type", None) == "Clearance::Pair"]
            drawn = [o for o in kept if isinstance(getattr(o.ViewObject, "Proxy", None), ViewProviderClearance)]
            check("a document naming the old module paths opens, its Clearance objects drawn",
                  seen == [True, True] and kept and len(drawn) == len(kept), f"{seen} {len(kept)} {len(drawn)}")
        finally:
            FreeCAD.closeDocument(reopened.Name)
            FreeCAD.setActiveDocument(doc.Name)
            settle()


def check_as1_imports():
    """AS1 (needs ../shared/models; left out without it) imported the ways FreeCAD
    imports STEP (App::Parts, link groups; Import.insert needs the GUI), each
    analysed in the document and by clearance-check on the saved .FCStd, and
    the .stp read directly: the same 18 parts (the same product names, FreeCAD's
    numeric suffixes and array indices aside), 32 contacts, no interference."""
    import contextlib
    import io
    import re

    import ImportGui

    import clearance
    from clearance import cli
    if not os.path.isfile(AS1):
        return
    prefs = FreeCAD.ParamGet("User parameter:BaseApp/Preferences/Mod/Import")
    step = FreeCAD.ParamGet("User parameter:BaseApp/Preferences/Mod/Import/hSTEP")
    before = (prefs.GetBool("UseLinkGroup", True), step.GetBool("ReadShapeCompoundMode", True))

    def product(name):  # 'as1/l-bracket-assembly001[1]/nut-bolt-assembly003/nut005' -> 'nut'
        return re.sub(r"(\d{3})?(\[\d+\])?$", "", name.rsplit("/", 1)[-1])

    def cli_rows(path):
        out = io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(io.StringIO()):
            code = cli.main([path, "--json"])
        data = json.loads(out.getvalue())
        return code, data["pairs"]

    code, rows = cli_rows(AS1)
    direct = sorted(product(p.name) for p in clearance.read_named_parts(AS1))
    check("AS1 read directly: 18 parts named by product, 32 contacts",
          code == 0 and len(direct) == 18 and sum(r["status"] == "contact" for r in rows) == 32,
          f"{code} {direct} {sum(r['status'] == 'contact' for r in rows)}")
    try:
        # FreeCAD's defaults (link groups, compound merge) make one compound of the 18 solids: its
        # solids are the parts, named SolidN (a merged compound keeps no product names).
        for mode, link_groups, merge in (("App::Part", False, False), ("LinkGroup", True, False),
                                         ("merged", True, True)):
            prefs.SetBool("UseLinkGroup", link_groups)
            step.SetBool("ReadShapeCompoundMode", merge)
            doc = FreeCAD.newDocument("AS1")
            ImportGui.insert(AS1, doc.Name)
            doc.recompute()
            found = clearance.document.parts(doc)
            results = clearance.analyze(doc, minimum_clearance=0.0)
            contacts = sum(p.status == "contact" for p in results)
            bad = [p.label for p in results if p.status in ("interference", "containment")]
            names = sorted(product(p.name) for p in found)
            compounds = [o for o in doc.Objects if o.TypeId == "Part::Feature" and len(o.Shape.Solids) == 18]
            same = len(compounds) == 1 if mode == "merged" else names == direct
            check(f"AS1 imported with {mode}: 18 parts, {'one compound' if mode == 'merged' else 'the same products'}, "
                  "32 contacts, no interference",
                  len(found) == 18 and same and contacts == 32 and not bad,
                  f"{len(found)} parts {names} {contacts} contacts {bad}")
            path = os.path.join(OUT, f"as1-{mode.replace('::', '')}.FCStd")
            doc.saveAs(path)
            FreeCAD.closeDocument(doc.Name)
            code, rows = cli_rows(path)
            check(f"clearance-check on AS1 imported with {mode}: 32 contacts, exit 0",
                  code == 0 and sum(r["status"] == "contact" for r in rows) == 32,
                  f"{code} {sum(r['status'] == 'contact' for r in rows)}")
    finally:
        prefs.SetBool("UseLinkGroup", before[0])
        step.SetBool("ReadShapeCompoundMode", before[1])


def mw_report_text():
    edits = [w for w in FreeCADGui.getMainWindow().findChildren(QtGui.QTextEdit) if w.objectName() == "Report view"]
    return edits[0].toPlainText() if edits else ""


QtCore.QTimer.singleShot(1500, run)
