"""Clearance objects and the analysis, headless (freecadcmd and /usr/bin/python3):
each kind of object, recompute after a move, save and reload, the analysis of
the demo assembly with exclusions, CSV / JSON export, early stops."""

import csv
import importlib.util
import json
import math
import os
import tempfile
import unittest

import FreeCAD
import Part

import clearance
from clearance.make.analysis_group import analysis_group
from clearance.objects import base
from clearance.objects.analysis_group import exclusions_from_strings, exclusions_to_strings

V = FreeCAD.Vector
HERE = os.path.dirname(os.path.abspath(__file__))
DEMO = os.path.join(HERE, "..", "..", "tools", "make_demo_assembly.py")


def witness_ok(test, obj, fp):
    """Point1/Point2 lie on the named elements at the returned parameters."""
    for link, element, uv, point in ((fp.Object1, fp.Element1, fp.UV1, fp.Point1),
                                     (fp.Object2, fp.Element2, fp.UV2, fp.Point2)):
        if not link or not element:
            continue
        shape = Part.getShape(link[0])
        e = shape.getElement(element)
        test.assertLess(e.distToShape(Part.Vertex(point))[0], 1e-7, element)
    test.assertAlmostEqual((fp.Point1 - fp.Point2).Length, fp.Distance.Value, delta=1e-9)


class ObjectsTest(unittest.TestCase):
    def setUp(self):
        self.doc = FreeCAD.newDocument("ClearanceObjects")
        self.box = self.doc.addObject("Part::Box", "Box")
        self.cyl = self.doc.addObject("Part::Cylinder", "Cyl")
        self.cyl.Placement.Base = V(20, 5, 0)
        self.doc.recompute()

    def tearDown(self):
        FreeCAD.closeDocument(self.doc.Name)

    def test_each_kind(self):
        solid = clearance.make_clearance(self.box, self.cyl)
        self.assertAlmostEqual(solid.Distance.Value, 8.0, delta=1e-6)
        self.assertLessEqual(solid.Lower.Value, 8.0 + 1e-9)
        self.assertEqual((solid.Status, solid.Passes), ("clear", True))
        witness_ok(self, self.box, solid)

        # The box's far face (x = 0) against the cylinder's side (x >= 18).
        face = clearance.make_clearance((self.box, ["Face1"]), (self.cyl, ["Face1"]))
        self.assertAlmostEqual(face.Distance.Value, 18.0, delta=1e-6)
        # The closest points form a segment across both faces: a witness may sit on
        # one of the faces' edges, and is named so; either way it belongs to the face.
        for obj, element in ((self.box, face.Element1), (self.cyl, face.Element2)):
            f1 = obj.Shape.getElement("Face1")
            self.assertTrue(element == "Face1" or any(obj.Shape.getElement(element).isSame(x)
                                                     for x in f1.Edges + f1.Vertexes), element)
        self.assertLess((self.box.Shape.getElement("Face1").valueAt(*face.UV1) - face.Point1).Length, 1e-7)
        witness_ok(self, self.box, face)

        point = V(20, 5, 20)
        fixed = clearance.make_clearance(point, self.cyl)
        exact = self.cyl.Shape.distToShape(Part.Vertex(point))[0]
        self.assertAlmostEqual(fixed.Distance.Value, exact, delta=1e-6)
        self.assertEqual(fixed.Element1, "")
        witness_ok(self, None, fixed)

        vertex = clearance.make_clearance((self.box, ["Vertex1"]), (self.cyl, ["Face1"]))
        exact = self.cyl.Shape.Faces[0].distToShape(Part.Vertex(self.box.Shape.Vertexes[0].Point))[0]
        self.assertAlmostEqual(vertex.Distance.Value, exact, delta=1e-6)

        # An edge (x = 10, z = 0, along y) to the cylinder's side, and a wire object
        # to the box: edges are measured as curves and named in their object's terms.
        edge = clearance.make_clearance((self.box, ["Edge8"]), (self.cyl, ["Face1"]))
        self.assertAlmostEqual(edge.Distance.Value, 8.0, delta=1e-6)
        self.assertEqual(edge.Element1, "Edge8")
        witness_ok(self, self.box, edge)
        wire = self.doc.addObject("Part::Feature", "Wire")
        wire.Shape = Part.makePolygon([V(0, 0, 30), V(5, 0, 30), V(5, 5, 13)])
        self.doc.recompute()
        path = clearance.make_clearance(wire, self.box)
        self.assertAlmostEqual(path.Distance.Value, 3.0, delta=1e-6)
        self.assertEqual((path.Element1, path.Element2, path.Status), ("Vertex3", "Face6", "clear"))
        witness_ok(self, wire, path)

        # The minimum clearance decides Passes; the status stays geometric.
        solid.MinimumClearance = 9.0
        self.doc.recompute()
        self.assertEqual((solid.Status, solid.Passes), ("clear", False))

    def test_recompute_after_moves(self):
        fp = clearance.make_clearance(self.box, self.cyl)
        self.cyl.Placement.Base = V(30, 5, 0)
        self.doc.recompute()
        self.assertAlmostEqual(fp.Distance.Value, 18.0, delta=1e-6)
        self.cyl.Placement.Base = V(11, 5, 0)  # radius 2: overlaps the box
        self.doc.recompute()
        self.assertEqual(fp.Status, "interference")
        self.assertFalse(fp.Passes)
        self.assertEqual(fp.Lower.Value, 0.0)
        # An App::Part moving its content moves the measured part.
        part = self.doc.addObject("App::Part", "Holder")
        ball = self.doc.addObject("Part::Sphere", "Ball")
        ball.Radius = 1
        ball.Placement.Base = V(5, 5, 20)
        part.addObject(ball)
        self.doc.recompute()
        top = clearance.make_clearance((self.box, ["Face6"]), (part, ["Ball."]))
        self.assertAlmostEqual(top.Distance.Value, 9.0, delta=1e-5)
        part.Placement.Base = V(0, 0, 10)
        self.doc.recompute()
        self.assertAlmostEqual(top.Distance.Value, 19.0, delta=1e-5)

    def test_save_and_reload(self):
        fp = clearance.make_clearance((self.box, ["Face2"]), self.cyl, minimum_clearance=2.5)
        path = os.path.join(tempfile.mkdtemp(), "objects.FCStd")
        self.doc.saveAs(path)
        name, distance = fp.Name, fp.Distance.Value
        FreeCAD.closeDocument(self.doc.Name)
        self.doc = FreeCAD.openDocument(path)
        fp = self.doc.getObject(name)
        self.assertTrue(base.is_clearance(fp))
        self.assertAlmostEqual(fp.Distance.Value, distance, delta=1e-12)
        self.assertEqual((fp.Object1[0].Name, tuple(fp.Object1[1])), ("Box", ("Face2",)))
        self.assertEqual(fp.MinimumClearance.Value, 2.5)
        self.doc.getObject("Cyl").Placement.Base = V(15, 5, 0)
        self.doc.recompute()
        self.assertAlmostEqual(fp.Distance.Value, 3.0, delta=1e-6)

    def test_documents_naming_the_old_modules_restore(self):
        """Documents store each proxy's module and class: one saved before the
        objects/ layout (clearance.feature.ClearancePair, clearance.analysis.AnalysisGroup,
        clearance.gui.view_provider.ViewProviderClearance) opens with the same classes."""
        import zipfile
        from clearance import analysis, feature
        from clearance.objects.analysis_group import AnalysisGroup
        from clearance.objects.clearance import ClearancePair
        self.assertIs(feature.ClearancePair, ClearancePair)
        self.assertIs(analysis.AnalysisGroup, AnalysisGroup)
        fp = clearance.make_clearance((self.box, ["Face2"]), self.cyl)
        clearance.keep_in_document([], self.doc)
        new = os.path.join(tempfile.mkdtemp(), "new.FCStd")
        self.doc.saveAs(new)
        name, distance = fp.Name, fp.Distance.Value
        FreeCAD.closeDocument(self.doc.Name)
        old = os.path.join(os.path.dirname(new), "old.FCStd")
        with zipfile.ZipFile(new) as z, zipfile.ZipFile(old, "w") as out:
            for item in z.infolist():
                data = z.read(item.filename)
                if item.filename == "Document.xml":
                    text = data.decode("utf-8")
                    for now, before in (('module="clearance.objects.clearance"', 'module="clearance.feature"'),
                                        ('module="clearance.objects.analysis_group"', 'module="clearance.analysis"')):
                        self.assertIn(now, text)
                        text = text.replace(now, before)
                    data = text.encode("utf-8")
                out.writestr(item, data)
        self.doc = FreeCAD.openDocument(old)
        fp = self.doc.getObject(name)
        self.assertIsInstance(fp.Proxy, ClearancePair)
        self.assertTrue(base.is_clearance(fp))
        self.assertAlmostEqual(fp.Distance.Value, distance, delta=1e-12)
        group = analysis_group(self.doc, create=False)
        self.assertIsInstance(group.Proxy, AnalysisGroup)
        self.doc.getObject("Cyl").Placement.Base = V(15, 5, 0)
        self.doc.recompute()
        self.assertAlmostEqual(fp.Distance.Value, distance - 5.0, delta=1e-6)
        if FreeCAD.GuiUp:  # the view provider's old path, for GuiDocument.xml
            from clearance.gui import view_provider
            from clearance.viewproviders.clearance import ViewProviderClearance
            self.assertIs(view_provider.ViewProviderClearance, ViewProviderClearance)

    def test_bad_inputs_leave_nothing_behind(self):
        self.doc.UndoMode = 1  # as in the GUI: the aborted transaction removes the half-made object
        before = len(self.doc.Objects)
        with self.assertRaises(ValueError):
            clearance.make_clearance(self.box, self.box)
        with self.assertRaises(TypeError):
            clearance.make_clearance("not an object", self.box)
        empty = self.doc.addObject("Part::Feature", "Empty")
        empty.Shape = Part.Compound([])
        with self.assertRaisesRegex(ValueError, "no faces, edges or vertices"):
            clearance.make_clearance(empty, self.box)
        self.assertEqual(len(self.doc.Objects), before + 1)  # the empty compound only

    def test_show_overlap(self):
        """Issue 30: make_overlap adds the common solid of an interfering pair (the box 10 cubed
        and a cylinder of radius 2 sunk 3 into it, inside a container that moves both), with its
        volume, in one undo step; a clear pair has none to show."""
        self.doc.UndoMode = 1
        part = self.doc.addObject("App::Part", "Assembly")
        part.addObject(self.box)
        part.addObject(self.cyl)
        part.Placement.Base = V(100, 0, 0)
        self.cyl.Placement.Base = V(5, 5, 7)
        self.doc.recompute()
        fp = clearance.make_clearance(self.box, self.cyl)
        self.assertEqual(fp.Status, "interference")
        self.assertEqual(fp.DepthUpper.Value, 0.0)  # not asked for
        fp.MeasureDepth = True
        self.doc.recompute()
        # The box comes free of the cylinder (sunk 3 into its top) lowered 3, along -z.
        self.assertLessEqual(fp.DepthLower.Value, 3.0)
        self.assertGreaterEqual(fp.DepthUpper.Value, 3.0)
        self.assertLess(fp.DepthUpper.Value - fp.DepthLower.Value, 1e-3)
        self.assertEqual(tuple(fp.DepthDirection), (0.0, 0.0, -1.0))
        obj = clearance.make_overlap(fp)
        expected = math.pi * 2 ** 2 * 3
        self.assertAlmostEqual(obj.Shape.Volume, expected, delta=1e-6 * expected)
        self.assertAlmostEqual(obj.Shape.BoundBox.XMin, 103.0, delta=1e-6)  # where the container puts them
        self.assertIn(f"{expected:.6g} mm3", obj.Label)
        name = obj.Name
        self.doc.undo()
        self.assertIsNone(self.doc.getObject(name))
        self.cyl.Placement.Base = V(20, 5, 0)
        self.doc.recompute()
        with self.assertRaisesRegex(ValueError, "do not overlap"):
            clearance.make_overlap(fp)

    def test_early_stop_keeps_a_certified_interval(self):
        a, b = Part.makeSphere(2), Part.makeSphere(3, V(10, 1, 0))
        exact = (V(10, 1, 0)).Length - 5
        r = clearance.distance(a, b, cancel=lambda: True)
        self.assertEqual(r.stop_reason, "cancelled")
        self.assertLessEqual(r.lower, exact + 1e-9)
        self.assertGreaterEqual(r.upper, exact - 1e-9)
        r = clearance.distance(a, b, time_limit=1e-9)
        self.assertEqual(r.stop_reason, "time limit")
        self.assertLessEqual(r.lower, exact + 1e-9)


class MissingLibraryTest(unittest.TestCase):
    def test_document_opens_without_the_compiled_module(self):
        """A copy of the package without _core: the document still opens with its
        results, and a recompute reports the missing library instead of crashing."""
        import shutil
        import subprocess
        tmp = tempfile.mkdtemp()
        package = os.path.dirname(clearance.__file__)
        shutil.copytree(package, os.path.join(tmp, "clearance"),
                        ignore=lambda d, names: [n for n in names if n.startswith("_core")])
        doc = FreeCAD.newDocument("Missing")
        box, ball = doc.addObject("Part::Box", "Box"), doc.addObject("Part::Sphere", "Ball")
        ball.Placement.Base = V(20, 5, 5)
        doc.recompute()
        clearance.make_clearance(box, ball)
        path = os.path.join(tmp, "missing.FCStd")
        doc.saveAs(path)
        FreeCAD.closeDocument(doc.Name)
        script = (
            "import sys; sys.path.insert(0, %r); sys.path.append('/usr/lib/freecad/lib')\n"
            "import clearance; print('missing:', bool(clearance.MISSING))\n"
            "import FreeCAD, Part\n"
            "doc = FreeCAD.openDocument(%r); fp = doc.getObject('Clearance')\n"
            "print('kept:', round(fp.Distance.Value, 6), fp.Status)\n"
            "doc.getObject('Ball').Placement.Base = FreeCAD.Vector(30, 5, 5); doc.recompute()\n"
            "print('after:', fp.Status, '|', fp.StopReason)\n" % (tmp, path))
        out = subprocess.run(["/usr/bin/python3", "-c", script], capture_output=True, text=True, timeout=120)
        self.assertIn("missing: True", out.stdout, out.stderr)
        self.assertIn("kept: 5.0 clear", out.stdout, out.stderr)
        self.assertRegex(out.stdout, r"after: error \| .*compiled module clearance/_core is missing", out.stderr)


class AnalysisTest(unittest.TestCase):
    """The demo assembly of the main job: a pin in a hole with 0.5 clearance, a block
    on the plate (contact), a rod through the block (interference), a cap above."""

    @classmethod
    def setUpClass(cls):
        spec = importlib.util.spec_from_file_location("make_demo_assembly", DEMO)
        demo = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(demo)
        cls.path = os.path.join(tempfile.mkdtemp(), "demo.FCStd")
        demo.main(cls.path)

    def setUp(self):
        self.doc = FreeCAD.openDocument(self.path)

    def tearDown(self):
        FreeCAD.closeDocument(self.doc.Name)

    def pairs(self, results):
        return {frozenset((p.object1.Name, p.object2.Name)): p for p in results}

    def test_violations_exclusions_and_export(self):
        results = clearance.analyze(self.doc.Objects, minimum_clearance=1.0, time_limit=5)
        self.assertEqual(len(results), 10)
        distances = [p.distance for p in results]
        self.assertEqual(distances, sorted(distances))
        # Pairs whose boxes are 1 or more apart pass on them (lower: the gap), and are listed last.
        boxed = [p for p in results if not p.measured]
        self.assertTrue(boxed and all(p.passes and p.result.lower >= 1.0 and p.distance == float("inf") for p in boxed))
        self.assertEqual(results[-len(boxed):], boxed)
        by = self.pairs(results)
        failing = {k for k, p in by.items() if not p.passes}
        self.assertEqual(failing, {frozenset(("Plate", "Pin")), frozenset(("Block", "Plate")),
                                   frozenset(("Block", "Rod"))})
        self.assertEqual(by[frozenset(("Block", "Rod"))].status, "interference")
        self.assertEqual(by[frozenset(("Block", "Plate"))].status, "contact")
        pin = by[frozenset(("Plate", "Pin"))].result
        self.assertLessEqual(pin.lower, 0.5 + 1e-9)
        self.assertAlmostEqual(pin.upper, 0.5, delta=1e-6)

        out = tempfile.mkdtemp()
        clearance.export_csv(results, os.path.join(out, "r.csv"))
        clearance.export_json(results, os.path.join(out, "r.json"))
        with open(os.path.join(out, "r.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 10)
        measured = [p for p in results if p.measured]
        self.assertEqual(float(rows[len(measured) - 1]["distance"]), measured[-1].distance)
        self.assertEqual(rows[-1]["distance"], "")  # passed on the boxes: not measured
        self.assertEqual(float(rows[-1]["lower"]), results[-1].result.lower)
        self.assertEqual(sum(r["passes"] == "False" for r in rows), 3)
        with open(os.path.join(out, "r.json")) as f:
            data = json.load(f)
        self.assertEqual(data["failed"], 3)
        self.assertEqual({(r["label1"], r["label2"]) for r in data["pairs"]},
                         {(p.object1.Label, p.object2.Label) for p in results})

        rest = clearance.analyze(self.doc.Objects, exclude=["Rod", ("Block", "Plate")], time_limit=5)
        names = set(self.pairs(rest))
        self.assertEqual(len(rest), 5)  # 4 objects: 6 pairs, less one
        self.assertNotIn(frozenset(("Block", "Plate")), names)
        self.assertFalse(any("Rod" in k for k in names))

        against = clearance.analyze([self.doc.getObject("Cap")], against=self.doc.Objects)
        self.assertEqual(len(against), 4)
        self.assertTrue(all(p.object1.Name == "Cap" and p.passes for p in against))

    def test_decisions_and_all_distances(self):
        """The same verdicts whether pairs are decided at the minimum or measured to the
        tolerance; a fit exactly at its specification (the pin, 0.5 all round) passes a
        minimum of 0.5, at the limit, and fails one a tolerance above it."""
        for minimum in (0.0, 0.5, 1.0):
            decided = self.pairs(clearance.analyze(self.doc.Objects, minimum_clearance=minimum, time_limit=10))
            full = self.pairs(clearance.analyze(self.doc.Objects, minimum_clearance=minimum, time_limit=10,
                                                all_distances=True))
            self.assertTrue(all(p.measured for p in full.values()))
            for k, p in full.items():
                self.assertEqual(decided[k].passes, p.passes, (minimum, k, decided[k], p))
                self.assertLessEqual(decided[k].result.lower, p.result.upper + 1e-9)
        pin = self.pairs(clearance.analyze(self.doc.Objects, minimum_clearance=0.5, time_limit=30))[
            frozenset(("Plate", "Pin"))]
        self.assertTrue(pin.passes and pin.at_limit, pin)  # decided: lower within the tolerance below 0.5
        self.assertGreaterEqual(pin.result.lower, 0.5 - pin.result.tolerance)
        self.assertLessEqual(pin.result.lower, 0.5 + 1e-12)
        above = self.pairs(clearance.analyze(self.doc.Objects, minimum_clearance=0.5 + 1e-3, time_limit=30))[
            frozenset(("Plate", "Pin"))]
        self.assertFalse(above.passes, above)

    def test_kept_in_the_document(self):
        results = clearance.analyze([self.doc.getObject(n) for n in ("Block", "Rod", "Cap")])
        group = clearance.keep_in_document(results, self.doc)
        # The Cap's pairs pass on their boxes: counted in the table, no objects for them.
        self.assertEqual(len(group.Group), 1)
        table = json.loads(group.Results)
        self.assertEqual((len(table["pairs"]), table["clear_by_boxes"], table["failed"]), (1, 2, 1))
        kept = {o.Label: o for o in group.Group}
        rod = next(o for o in kept.values() if {o.Object1[0].Name, o.Object2[0].Name} == {"Block", "Rod"})
        self.assertEqual(rod.Status, "interference")
        group.Exclusions = exclusions_to_strings(["Cap", ("Block", "Rod")])
        self.assertEqual(list(group.Exclusions), ["Cap", "Block|Rod"])  # the stored form saved documents hold
        self.assertEqual(exclusions_from_strings(group.Exclusions), ["Cap", clearance.Exclusion("Rod", "Block")])
        # Exclusions, and the objects they name, store as their names.
        self.assertEqual(exclusions_to_strings([clearance.Exclusion(self.doc.getObject("Block"), "Rod"),
                                                self.doc.getObject("Cap")]), ["Block|Rod", "Cap"])
        # Analysing again replaces the pairs, in one undo step.
        clearance.keep_in_document(clearance.analyze([self.doc.getObject(n) for n in ("Block", "Rod", "Cap")],
                                                    all_distances=True), self.doc)
        self.assertEqual(len(group.Group), 3)
        clearance.keep_in_document(results[:1], self.doc)
        self.assertEqual(len(group.Group), 1)
        # Objects for the failing pairs only, or none: the table stays whole.
        every = clearance.analyze([self.doc.getObject(n) for n in ("Plate", "Pin", "Block")], minimum_clearance=0.3,
                                  all_distances=True)
        clearance.keep_in_document(every, self.doc, objects="failing")
        self.assertEqual(len(group.Group), sum(1 for p in every if not p.passes))
        self.assertEqual(len(group.Group), 1)  # the block on the plate; the pin's 0.5 passes 0.3
        clearance.keep_in_document(every, self.doc, objects="none")
        self.assertEqual((len(group.Group), len(json.loads(group.Results)["pairs"])), (0, 3))
        # The enum, as the words: the same choices.
        clearance.keep_in_document(every, self.doc, objects=clearance.Kept.failing)
        self.assertEqual(len(group.Group), 1)
        clearance.keep_in_document(every, self.doc, objects=clearance.Kept.measured)
        self.assertEqual(len(group.Group), 3)
        clearance.keep_in_document(every, self.doc, objects=clearance.Kept.none)
        self.assertEqual(len(group.Group), 0)
        for wrong in ("some", None, 1):
            with self.assertRaisesRegex(ValueError, "objects is 'measured', 'failing' or 'none'"):
                clearance.keep_in_document(every, self.doc, objects=wrong)

    def test_group_restores(self):
        """The group reopens as itself, with its table; a file from before the table
        (no Results property) gains it on restore."""
        group = clearance.keep_in_document(clearance.analyze([self.doc.getObject(n) for n in ("Block", "Rod")]),
                                           self.doc)
        group.removeProperty("Results")  # as an older version wrote it
        path = os.path.join(tempfile.mkdtemp(), "kept.FCStd")
        self.doc.saveAs(path)
        FreeCAD.closeDocument(self.doc.Name)
        self.doc = FreeCAD.openDocument(path)
        group = analysis_group(self.doc, create=False)
        self.assertIsNotNone(group)
        self.assertEqual(group.Proxy.Type, base.ANALYSIS_GROUP)
        self.assertIn("Results", group.PropertiesList)
        self.assertEqual(len(group.Group), 1)
        clearance.keep_in_document(clearance.analyze([self.doc.getObject(n) for n in ("Block", "Rod")]), self.doc)
        self.assertEqual(json.loads(group.Results)["failed"], 1)

    def test_report_pictures(self):
        """The analysis's HTML report: a row per pair, a picture per failing pair."""
        results = clearance.analyze(self.doc.Objects, minimum_clearance=1.0, time_limit=5)
        folder = tempfile.mkdtemp()
        page = open(clearance.export_report(results, folder), encoding="utf-8").read()
        self.assertEqual(page.count("<tr class="), len(results))
        failing = [p for p in results if not p.passes]
        pictures = sorted(f for f in os.listdir(folder) if f.endswith(".png"))
        self.assertEqual(len(pictures), len(failing))
        for p in failing:
            self.assertIn(p.label, page)

    def test_report_pictures_show_the_overlap(self):
        """Issue 30: the picture of an interfering pair (the rod through the block) draws their
        common solid, its volume in the legend (clearance-check --report and the analysis's)."""
        from clearance import pair_picture
        drawn = []
        render = pair_picture.render

        def spy(path, *args, **kw):
            drawn.append((kw.get("overlap"), kw.get("overlap_label")))
            return render(path, *args, **kw)

        pair_picture.render = spy
        try:
            results = clearance.analyze(self.doc.Objects, minimum_clearance=1.0, time_limit=5)
            clearance.export_report(results, tempfile.mkdtemp())
        finally:
            pair_picture.render = render
        rod = self.pairs(results)[frozenset(("Rod", "Block"))]
        self.assertEqual(rod.status, "interference")
        shown = [(mesh, label) for mesh, label in drawn if mesh]
        self.assertEqual(len(shown), 1, drawn)
        points, triangles = shown[0][0]
        self.assertGreater(len(triangles), 10)
        volume = float(shown[0][1].split()[1])
        exact = self.doc.getObject("Rod").Shape.common(self.doc.getObject("Block").Shape).Volume
        self.assertAlmostEqual(volume, exact, delta=1e-5 * exact)


if __name__ == "__main__":
    unittest.main()
