"""Assemblies as FreeCAD users build them: nested App::Parts, links (in the
document and across two saved documents), link arrays with and without
ShowElement, link groups, a merged multi-solid import, PartDesign bodies and
hidden objects. Every entry point (distance, make_clearance, analyze, the
Clearance object's recompute, clearance-check on the saved .FCStd) must give
OCCT's answers on the parts' global shapes. The AS1 tests read
../shared/models and skip without it."""

import contextlib
import io
import json
import os
import subprocess
import tempfile
import unittest

import FreeCAD
import Part

import clearance
from clearance.freecad_versions import attach
from clearance import cli, document, pairs
from documents import AS1, link_array

V = FreeCAD.Vector
HERE = os.path.dirname(os.path.abspath(__file__))


def occt(a, b):
    """OCCT's distance between two global shapes (the peer every entry point must agree with)."""
    return a.distToShape(b)[0]


def run_cli(*args):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = cli.main(list(args))
    return code, out.getvalue(), err.getvalue()


class AssemblyDocuments(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.doc = FreeCAD.newDocument("Assemblies")

    def tearDown(self):
        for name in list(FreeCAD.listDocuments()):
            if name.startswith(("Assemblies", "Library")):
                FreeCAD.closeDocument(name)
        self.tmp.cleanup()

    def box(self, name, at, size=10, parent=None):
        b = self.doc.addObject("Part::Box", name)
        b.Length = b.Width = b.Height = size
        b.Placement.Base = at
        if parent is not None:
            parent.addObject(b)
        return b

    def nested(self):
        """Two levels of placed App::Parts: Box1 in SubAsm in Assembly, 2.0 from
        Box2 (in Assembly) and 3.0 from Top (at the document's top)."""
        d = self.doc
        asm = d.addObject("App::Part", "Assembly")
        asm.Placement = FreeCAD.Placement(V(100, 0, 0), FreeCAD.Rotation(V(0, 0, 1), 90))
        sub = d.addObject("App::Part", "SubAsm")
        asm.addObject(sub)
        sub.Placement.Base = V(0, 50, 0)
        b1 = self.box("Box1", V(0, 0, 0), parent=sub)
        self.box("Box2", V(0, 62, 0), parent=asm)   # 2.0 from Box1 along Assembly's y
        top = self.box("Top", V(0, 0, 0))
        d.recompute()
        # Box1 sits at global x in [50, 60] after the 90-degree turn; Top 3.0 away in z.
        g1 = document.placed(b1)
        top.Placement.Base = V(g1.BoundBox.XMin, g1.BoundBox.YMin, g1.BoundBox.ZMax + 3.0)
        d.recompute()
        return asm, sub, b1, top

    def save(self, doc, name):
        path = os.path.join(self.tmp.name, name)
        doc.saveAs(path)
        return path

    def test_nested_parts_every_entry_point(self):
        asm, sub, b1, top = self.nested()
        found = {p.name: p for p in clearance.document.parts(self.doc)}
        self.assertEqual(sorted(found), ["Assembly/Box2", "Assembly/SubAsm/Box1", "Top"])
        g = {n: p.global_shape() for n, p in found.items()}
        self.assertAlmostEqual(occt(g["Assembly/SubAsm/Box1"], g["Assembly/Box2"]), 2.0, delta=1e-9)
        self.assertAlmostEqual(occt(g["Assembly/SubAsm/Box1"], g["Top"]), 3.0, delta=1e-9)
        # distance() on the objects themselves, placed through both App::Parts.
        r = clearance.distance(b1, self.doc.getObject("Box2"))
        self.assertAlmostEqual(r.upper, 2.0, delta=1e-6)
        self.assertLessEqual(r.lower, 2.0 + 1e-9)
        # analyze(): every pair as OCCT sees it, and the failing set at 2.5.
        results = clearance.analyze(self.doc, minimum_clearance=2.5, all_distances=True)
        for p in results:
            self.assertAlmostEqual(p.result.upper, occt(g[p.object1.name], g[p.object2.name]), delta=1e-6, msg=p.label)
        failing = {frozenset((p.object1.name, p.object2.name)) for p in results if not p.passes}
        self.assertEqual(failing, {frozenset(("Assembly/SubAsm/Box1", "Assembly/Box2"))})
        # The CLI on the saved document: the same pairs, the same failures.
        path = self.save(self.doc, "Assemblies.FCStd")
        code, out, _ = run_cli(path, "--json", "--min-clearance", "2.5", "--all-distances")
        rows = json.loads(out)["pairs"]
        self.assertEqual(code, 1)
        self.assertEqual({frozenset((r["a"], r["b"])) for r in rows if not r["ok"]}, failing)
        for r in rows:
            self.assertAlmostEqual(r["upper"], occt(g[r["a"]], g[r["b"]]), delta=1e-6)

    def test_clearance_object_follows_its_containers(self):
        asm, sub, b1, top = self.nested()
        fp = clearance.make_clearance(b1, self.doc.getObject("Box2"))
        self.assertAlmostEqual(fp.Distance.Value, 2.0, delta=1e-6)
        fp.Live = False
        sub.Placement = FreeCAD.Placement(V(0, 51, 0), FreeCAD.Rotation())  # the sub-assembly: 1 closer to Box2
        self.doc.recompute()
        self.assertAlmostEqual(fp.Distance.Value, 1.0, delta=1e-6)
        asm.Placement = FreeCAD.Placement(V(0, 0, 0), asm.Placement.Rotation)  # the whole assembly moves
        self.doc.recompute()
        self.assertAlmostEqual(fp.Distance.Value, 1.0, delta=1e-6)
        # The witnesses are global: on the parts where FreeCAD shows them.
        for point, part in ((fp.Point1, b1), (fp.Point2, self.doc.getObject("Box2"))):
            self.assertLess(document.placed(part).distToShape(Part.Vertex(point))[0], 1e-7)

    def test_links_and_arrays(self):
        d = self.doc
        src = self.box("Source", V(0, 0, 0))
        src.Visibility = False  # a hidden link source: never a part
        d.recompute()
        link = d.addObject("App::Link", "Link")
        link.LinkedObject = src
        link.Placement.Base = V(0, 0, 14)  # 4.0 above the first element
        arr = link_array(d, "Bolts", src, [V(0, 0, 0), V(15, 0, 0), V(23, 0, 0)])  # element 2 overlaps 1 by 2 mm
        for show in (False, True):
            if arr.ShowElement != show:
                arr.ShowElement = show
                d.recompute()
            found = clearance.document.parts(d)
            names = sorted(p.name for p in found)
            self.assertEqual(names, ["Bolts[0]", "Bolts[1]", "Bolts[2]", "Link"], f"ShowElement={show}")
            g = {p.name: p.global_shape() for p in found}
            results = clearance.analyze(d, all_distances=True)
            self.assertEqual(len(results), 6)
            for p in results:
                exact = occt(g[p.object1.name], g[p.object2.name])
                if exact > 0:
                    self.assertAlmostEqual(p.result.upper, exact, delta=1e-6, msg=p.label)
                    self.assertEqual(p.status, "clear", p.label)
            bad = {p.label for p in results if p.status == "interference"}
            self.assertEqual(bad, {"Bolts[1] - Bolts[2]"}, (show, [(p.name, p.placement.Base) for p in found]))
            # clearance-check on the saved document: the same interference, the same distances.
            code, out, _ = run_cli(self.save(d, "Assemblies.FCStd"), "--json", "--all-distances")
            rows = json.loads(out)["pairs"]
            self.assertEqual(code, 1)
            self.assertEqual({f"{r['a']} - {r['b']}" for r in rows if r["status"] == "interference"},
                             {"Bolts[1] - Bolts[2]"})
            for r in rows:
                if r["status"] == "clear":
                    self.assertAlmostEqual(r["upper"], occt(g[r["a"]], g[r["b"]]), delta=1e-6)
        # The four instances are one shape: one preparation.
        self.assertEqual(len(set(document.instances(found))), 1)

    def test_kept_objects_measure_the_same_parts(self):
        """keep_in_document's Clearance objects point at the parts through their paths:
        recomputed, each gives the analysis's distance, and follows its containers."""
        asm, sub, b1, top = self.nested()
        link_array(self.doc, "Row", self.doc.getObject("Top"), [V(0, -30 - 14 * i, 0) for i in range(2)])
        results = clearance.analyze(self.doc, all_distances=True)
        group = clearance.keep_in_document(results, self.doc)
        kept = {o.Label: o for o in group.Group}
        self.assertEqual(len(kept), len(results))
        for p in results:
            fp = kept[f"Clearance {p.label}"]
            fp.touch()
        self.doc.recompute()
        for p in results:
            fp = kept[f"Clearance {p.label}"]
            self.assertEqual(fp.Status, p.status, p.label)
            self.assertAlmostEqual(fp.Distance.Value, p.result.upper, delta=1e-6, msg=p.label)
        inner = kept["Clearance Assembly/SubAsm/Box1 - Assembly/Box2"]
        self.assertIn("SubAsm", [o.Name for o in inner.Chain])
        sub.Placement = FreeCAD.Placement(V(0, 51, 0), FreeCAD.Rotation())
        self.doc.recompute()
        self.assertAlmostEqual(inner.Distance.Value, 1.0, delta=1e-6)

    def test_link_to_another_saved_document(self):
        self.save(self.doc, "Assemblies.FCStd")  # FreeCAD links across saved documents only
        lib = FreeCAD.newDocument("Library")
        part = lib.addObject("App::Part", "Bracket")
        part.Placement.Base = V(0, 0, 5)
        b = lib.addObject("Part::Box", "Plate")
        part.addObject(b)
        lib.recompute()
        lib_path = self.save(lib, "Library.FCStd")
        self.box("Base", V(0, 0, -20))
        link = self.doc.addObject("App::Link", "BracketLink")
        link.LinkedObject = part
        link.Placement.Base = V(0, 0, -2)  # the link's placement replaces Bracket's: the plate at z in [-2, 8]
        self.doc.recompute()
        found = {p.name: p for p in clearance.document.parts(self.doc)}
        self.assertEqual(sorted(found), ["Base", "BracketLink/Plate"])
        exact = occt(found["Base"].global_shape(), found["BracketLink/Plate"].global_shape())
        self.assertAlmostEqual(exact, 8.0, delta=1e-9)  # 8 above Base's top (-10)
        r = clearance.analyze(self.doc, all_distances=True)[0]
        self.assertAlmostEqual(r.result.upper, exact, delta=1e-6)
        # A link to that link (a chain across the documents): placed by both links.
        again = self.doc.addObject("App::Link", "Again")
        again.LinkedObject = link
        again.Placement.Base = V(40, 0, 0)
        self.doc.recompute()
        found = {p.name: p for p in clearance.document.parts(self.doc)}
        self.assertIn("Again/Plate", found)
        shown = Part.getShape(again, "Plate.")  # where FreeCAD shows it
        self.assertLess(found["Again/Plate"].global_shape().BoundBox.Center.distanceToPoint(shown.BoundBox.Center), 1e-9)
        for p in clearance.analyze(self.doc, all_distances=True):
            self.assertAlmostEqual(p.result.upper, occt(found[p.object1.name].global_shape(),
                                                        found[p.object2.name].global_shape()), delta=1e-6)
        self.doc.removeObject("Again")
        self.doc.recompute()
        path = self.save(self.doc, "Assemblies.FCStd")
        self.assertTrue(os.path.isfile(lib_path))
        code, out, _ = run_cli(path, "--json", "--all-distances")
        rows = json.loads(out)["pairs"]
        self.assertEqual(code, 0)
        self.assertEqual(len(rows), 1)
        self.assertAlmostEqual(rows[0]["upper"], exact, delta=1e-6)

    def test_link_group_and_hidden_objects(self):
        d = self.doc
        group = d.addObject("App::LinkGroup", "SubAssembly")
        group.Placement.Base = V(0, 0, 30)
        a = self.box("A", V(0, 0, 0))
        b = self.box("B", V(12, 0, 0))
        group.setLink([a, b])
        a.Visibility = b.Visibility = False  # as FreeCAD's import leaves them: the group shows them
        self.box("Ground", V(0, 0, 0))
        ghost = self.box("Ghost", V(3, 3, 3))  # hidden, and inside Ground
        ghost.Visibility = False
        d.recompute()
        names = sorted(p.name for p in clearance.document.parts(d))
        self.assertNotIn("SubAssembly", names)  # a container is never a part
        self.assertEqual(len([n for n in names if n.startswith("SubAssembly/")]), 2, names)
        self.assertIn("Ground", names)
        self.assertNotIn("Ghost", names)
        results = clearance.analyze(d, all_distances=True)
        self.assertTrue(all(p.status == "clear" for p in results), results)
        shown = clearance.analyze(d, all_distances=True, include_hidden=True)
        self.assertTrue(any(p.status in ("interference", "containment") for p in shown), shown)
        # Inside the group, A and B are 2.0 apart, wherever the group sits.
        pair = [p for p in results if p.object1.name.startswith("SubAssembly/") and p.object2.name.startswith("SubAssembly/")]
        self.assertEqual(len(pair), 1)
        self.assertAlmostEqual(pair[0].result.upper, 2.0, delta=1e-6)
        # Sub-assemblies as components: the pair inside the group is not checked.
        components = clearance.analyze(d, all_distances=True, components=True)
        self.assertEqual(len(components), 2)
        # clearance-check: the same parts, hidden ones on request only.
        path = self.save(d, "Assemblies.FCStd")
        code, out, _ = run_cli(path, "--json", "--all-distances")
        self.assertEqual((code, len(json.loads(out)["pairs"])), (0, 3))
        code, out, _ = run_cli(path, "--json", "--all-distances", "--include-hidden")
        self.assertEqual(code, 1)  # Ghost inside Ground
        code, out, _ = run_cli(path, "--json", "--all-distances", "--components")
        self.assertEqual(len(json.loads(out)["pairs"]), 2)

    def test_partdesign_body_and_merged_compound(self):
        d = self.doc
        body = d.addObject("PartDesign::Body", "Body")
        pad = d.addObject("PartDesign::AdditiveBox", "Pad")
        body.addObject(pad)
        body.Placement.Base = V(0, 0, 20)
        merged = d.addObject("Part::Feature", "Import")  # a merged STEP import: one compound of solids
        merged.Shape = Part.Compound([Part.makeBox(10, 10, 10), Part.makeBox(10, 10, 10, V(5, 0, 0))])
        d.recompute()
        found = {p.name: p for p in clearance.document.parts(d)}
        self.assertEqual(sorted(found), ["Body", "Import/Solid1", "Import/Solid2"])  # features in a body: never parts
        results = clearance.analyze(d, all_distances=True)
        g = {n: p.global_shape() for n, p in found.items()}
        for p in results:
            exact = occt(g[p.object1.name], g[p.object2.name])
            if exact > 0:
                self.assertAlmostEqual(p.result.upper, exact, delta=1e-6, msg=p.label)
        overlap = [p for p in results if {p.object1.name, p.object2.name} == {"Import/Solid1", "Import/Solid2"}]
        self.assertEqual(overlap[0].status, "interference")
        # clearance-check (a fresh /usr/bin/python3, as the installed command runs) restores the body too.
        path = self.save(d, "Assemblies.FCStd")
        p = subprocess.run(["/usr/bin/python3", "-m", "clearance.cli", path, "--json", "--all-distances"],
                           capture_output=True, text=True, timeout=600)
        code, rows = p.returncode, json.loads(p.stdout)["pairs"]
        self.assertEqual(sorted({x for r in rows for x in (r["a"], r["b"])}), sorted(found))
        self.assertEqual(code, 1)

    def test_step_parts_named_by_their_products(self):
        """A STEP assembly written by FreeCAD's exporter: clearance-check names its parts
        by product path, so globs on product names work; the names are FreeCAD's labels."""
        asm = self.doc.addObject("App::Part", "Asm")
        asm.Label = "bracket-assembly"
        for label, at in (("bolt", V(0, 0, 0)), ("nut", V(12, 0, 0)), ("nut", V(24, 0, 0))):
            b = self.box(label.capitalize(), at, parent=asm)
            b.Label = label
        self.doc.recompute()
        import Import
        path = os.path.join(self.tmp.name, "asm.step")
        Import.export([asm], path)
        names = [p.name for p in clearance.read_named_parts(path)]
        self.assertEqual(names, ["bracket-assembly/bolt", "bracket-assembly/nut", "bracket-assembly/nut001"])
        code, out, _ = run_cli(path, "--json", "--all-distances")
        self.assertEqual({frozenset((r["a"], r["b"])) for r in json.loads(out)["pairs"]},
                         {frozenset(p) for p in (names[:2], names[1:], names[::2])})
        code, out, err = run_cli(path, "--json", "--all-distances", "--exclude", "nut*")  # both nuts left out
        self.assertEqual(code, 2)
        self.assertIn("needs at least two parts to check, found 1", err)

    def test_references_consumers_and_groups(self):
        """A sketch attached to a part's face, or an expression, leaves the part a part;
        a Cut consumes its inputs; a group inside an App::Part holds its member once;
        a broken link is named, never dropped."""
        d = self.doc
        plate = self.box("Plate", V(0, 0, 0))
        sketch = d.addObject("Sketcher::SketchObject", "Sketch")
        attach(sketch, [(plate, "Face6")], "FlatFace")
        block = self.box("Block", V(5, 5, 5))  # interferes with the plate
        block.setExpression("Length", "Plate.Length")
        base, tool = self.box("CutBase", V(0, 0, 40)), self.box("CutTool", V(5, 0, 40))
        cut = d.addObject("Part::Cut", "Cut")
        cut.Base, cut.Tool = base, tool
        asm = d.addObject("App::Part", "Asm")
        asm.Placement.Base = V(0, 100, 0)
        grp = d.addObject("App::DocumentObjectGroup", "Grp")
        asm.addObject(grp)
        self.box("Member", V(0, 0, 0), parent=grp)
        d.recompute()
        names = sorted(p.name for p in clearance.document.parts(d))
        self.assertEqual(names, ["Asm/Grp/Member", "Block", "Cut", "Plate"])
        results = clearance.analyze(d, minimum_clearance=0.5)
        self.assertEqual([p.label for p in results if p.status == "interference"], ["Plate - Block"])
        # A link whose source is gone: analyze and clearance-check name it.
        lib = FreeCAD.newDocument("Library")
        src = lib.addObject("Part::Box", "Source")
        lib.recompute()
        self.save(d, "Assemblies.FCStd")
        self.save(lib, "Library.FCStd")
        link = d.addObject("App::Link", "Lost")
        link.LinkedObject = src
        d.recompute()
        path = self.save(d, "Assemblies.FCStd")
        FreeCAD.closeDocument(lib.Name)
        os.remove(os.path.join(self.tmp.name, "Library.FCStd"))
        with self.assertRaises(clearance.InputError) as raised:
            clearance.analyze(d)
        self.assertIn("Lost", str(raised.exception))
        FreeCAD.closeDocument(d.Name)
        code, _, err = run_cli(path)
        self.assertEqual(code, 2)
        self.assertIn("Lost", err)

    def test_kept_solid_of_a_merged_compound_stays_a_solid(self):
        """A Clearance object kept for a solid of a merged compound measures that solid
        (containment stays containment when it is recomputed)."""
        merged = self.doc.addObject("Part::Feature", "Merged")
        merged.Shape = Part.Compound([Part.makeBox(10, 10, 10), Part.makeBox(2, 2, 2, V(4, 4, 4))])
        self.doc.recompute()
        results = clearance.analyze(self.doc, all_distances=True)
        self.assertEqual([p.status for p in results], ["containment"])
        group = clearance.keep_in_document(results, self.doc)
        fp = group.Group[0]
        fp.touch()
        self.doc.recompute()
        self.assertEqual((fp.Status, fp.Passes), ("containment", False))

    def test_cli_names_objects_that_do_not_restore(self):
        self.box("Box", V(0, 0, 0))
        self.box("Other", V(20, 0, 0))
        self.doc.recompute()
        path = self.save(self.doc, "Assemblies.FCStd")
        import zipfile
        broken = os.path.join(self.tmp.name, "broken.FCStd")
        with zipfile.ZipFile(path) as src, zipfile.ZipFile(broken, "w") as dst:
            for item in src.infolist():
                data = src.read(item.filename)
                if item.filename == "Document.xml":
                    data = data.replace(b'type="Part::Box" name="Other"', b'type="NoSuch::Feature" name="Other"')
                dst.writestr(item, data)
        code, _, err = run_cli(broken)
        self.assertEqual(code, 2)
        self.assertIn("Other (NoSuch::Feature)", err)

    def test_decided_pairs_show_their_lower_bound(self):
        self.box("A", V(0, 0, 0))
        ball = self.doc.addObject("Part::Sphere", "Ball")  # its box overlaps A's; the ball is 1.93 from A
        ball.Radius = 5
        ball.Placement.Base = V(14, 14, 14)
        self.doc.recompute()
        results = clearance.analyze(self.doc, minimum_clearance=0.5)
        p = results[0]
        self.assertTrue(p.measured and p.passes)
        if not p.result.tolerance_reached:  # decided at the minimum: never its upper bound as a distance
            self.assertIsNone(p.as_dict()["distance"])
            self.assertFalse(p.at_limit)
            self.assertTrue(repr(p).count(">= "), repr(p))

    def test_exclusions_fasteners_and_baseline(self):
        asm, sub, b1, top = self.nested()
        results = clearance.analyze(self.doc, minimum_clearance=2.5, exclude=["Box2"])
        self.assertTrue(all("Box2" not in p.label for p in results))
        results = clearance.analyze(self.doc, minimum_clearance=2.5, exclude=["Assembly/SubAsm/*"])
        self.assertTrue(all("Box1" not in p.label for p in results))
        fastened = clearance.analyze(self.doc, minimum_clearance=2.5, fasteners=["Box2"])
        self.assertTrue(all(p.passes for p in fastened), fastened)
        self.assertEqual({p.label for p in fastened if p.fastener}, {p.label for p in fastened if "Box2" in p.label})
        self.assertEqual(len([p for p in fastened if p.fastener]), 2)
        self.assertFalse(any(p.passes for p in clearance.analyze(self.doc, minimum_clearance=2.5, fasteners=["auto"])
                             if p.label == "Assembly/SubAsm/Box1 - Assembly/Box2"))
        box2 = self.doc.getObject("Box2")
        box2.addProperty("App::PropertyBool", "Fastener", "Clearance", "A fastener: its pairs pass unless it interferes")
        box2.Fastener = True
        self.assertTrue(all(p.passes for p in clearance.analyze(self.doc, minimum_clearance=2.5, fasteners=["auto"])))
        # A fastener that interferes still fails.
        sub.Placement = FreeCAD.Placement(V(0, 55, 0), FreeCAD.Rotation())
        self.doc.recompute()
        crossing = clearance.analyze(self.doc, minimum_clearance=2.5, fasteners=["auto"])
        self.assertEqual([p.status for p in crossing if not p.passes], ["interference"])
        sub.Placement = FreeCAD.Placement(V(0, 50, 0), FreeCAD.Rotation())
        self.doc.recompute()
        path = self.save(self.doc, "Assemblies.FCStd")
        before = os.path.join(self.tmp.name, "before.json")
        code, out, _ = run_cli(path, "--json", "--min-clearance", "2.5")
        self.assertEqual(code, 1)
        with open(before, "w") as f:
            f.write(out)
        code, out, _ = run_cli(path, "--json", "--min-clearance", "2.5", "--baseline", before)
        self.assertEqual(code, 0)  # the one failure is known
        data = json.loads(out)
        self.assertEqual(data["new_failures"], 0)
        self.assertEqual([r["baseline"] for r in data["pairs"] if not r["ok"]], ["existing"])
        code, out, _ = run_cli(path, "--json", "--min-clearance", "3.5", "--baseline", before)
        self.assertEqual(code, 1)  # Box1 - Top (3.0) fails anew
        self.assertEqual(json.loads(out)["new_failures"], 1)
        code, out, _ = run_cli(path, "--min-clearance", "1.5", "--baseline", before)
        self.assertEqual(code, 0)
        self.assertIn("1 resolved", out)


@unittest.skipUnless(os.path.isfile(AS1), "needs ../shared/models (AS1)")
class AS1Imported(unittest.TestCase):
    """AS1 as FreeCAD's link-group and App::Part imports lay it out (built here
    from the file's own solids the way the importers nest them is not possible
    headless: Import.insert needs the GUI, so the GUI suite imports it); here the
    .stp read directly and a merged compound of its solids."""

    def test_merged_compound_and_file_agree(self):
        doc = FreeCAD.newDocument("AssembliesAS1")
        try:
            obj = doc.addObject("Part::Feature", "as1")
            obj.Shape = Part.read(AS1)
            doc.recompute()
            results = clearance.analyze(doc, minimum_clearance=0.0)
            self.assertEqual(len({x for p in results for x in (p.object1.name, p.object2.name)} |
                                 {p.name for p in clearance.document.parts(doc)}), 18)
            contacts = sorted(p.label for p in results if p.status == "contact")
            self.assertEqual(len(contacts), 32)
            self.assertFalse([p for p in results if p.status in ("interference", "containment")])
        finally:
            FreeCAD.closeDocument(doc.Name)
        code, out, _ = run_cli(AS1, "--json")
        data = json.loads(out)
        self.assertEqual(sum(1 for r in data["pairs"] if r["status"] == "contact"), 32)
        self.assertEqual(data["failed"], 0)
        # Every verdict from the core (issue 30): bolts and the rod in their holes too, by
        # the shell separator on the file's B-spline cylinders.
        self.assertEqual({r["classified_by"] for r in data["pairs"]}, {"core"})
        # The file's 18 solids are instances of 5 products: each prepared once, placed per instance.
        named = clearance.read_named_parts(AS1)
        self.assertEqual((len(named), len({p.instance_of for p in named})), (18, 5))
        self.assertLessEqual(data["prepared_shapes"], 5)
        # Each instance where OCCT's plain reader puts the file's solids, one for one.
        plain = [s.box for s in clearance.read_parts(AS1)]
        for p in named:
            moved = pairs.placed_box(p.shape.box, p.placement)
            match = [b for b in plain if all(abs(x - y) < 1e-6 for x, y in zip(b, moved))]
            self.assertEqual(len(match), 1, (p.name, moved))
            plain.remove(match[0])
