"""clearance.distance and clearance-check, headless: every argument kind,
classification, placements, the JSON schema, exit codes and bad input."""

import json
import os
import subprocess
import sys
import tempfile
import unittest

import FreeCAD
import Part

import clearance

HERE = os.path.dirname(os.path.abspath(__file__))


def check(test, r, exact, shapes=()):
    test.assertLessEqual(r.lower, exact + 1e-9)
    test.assertGreaterEqual(r.upper, exact - 1e-9)
    test.assertAlmostEqual((r.point1 - r.point2).Length, r.upper, delta=1e-9 * (1 + r.upper))
    # Every named element holds its witness at the returned parameters.
    for shape, element, face, uv, t, point in zip(shapes, (r.element1, r.element2), (r.face1, r.face2),
                                                  (r.uv1, r.uv2), (r.t1, r.t2), (r.point1, r.point2)):
        if face:
            test.assertLess((shape.getElement(face).valueAt(*uv) - point).Length, 1e-7)
        if element and element.startswith("Edge"):
            test.assertLess((shape.getElement(element).valueAt(t) - point).Length, 1e-7)
        if element and element.startswith("Vertex"):
            test.assertLess((shape.getElement(element).Point - point).Length, 1e-9)


class DistanceTest(unittest.TestCase):
    def test_shapes_points_objects_and_files(self):
        box = Part.makeBox(10, 10, 10)
        ball = Part.makeSphere(3, FreeCAD.Vector(20, 5, 5))
        r = clearance.distance(box, ball)
        check(self, r, 7.0)
        self.assertTrue(r.tolerance_reached, r.stop_reason)
        self.assertEqual(r.status, "clear")
        self.assertEqual((r.element1, r.element2), ("Face2", "Face1"))
        # The witness lies on the named face at the returned (u, v).
        self.assertLess((box.Faces[1].valueAt(*r.uv1) - r.point1).Length, 1e-9)
        self.assertLess((ball.Faces[0].valueAt(*r.uv2) - r.point2).Length, 1e-9)
        check(self, clearance.distance(FreeCAD.Vector(5, 5, 30), box), 20.0)
        rp = clearance.distance(box, (5, 5, -3))
        check(self, rp, 3.0)
        self.assertIsNone(rp.element2)
        doc = FreeCAD.newDocument("ClearanceDistance")
        try:
            b = doc.addObject("Part::Box", "Box")
            b.Placement.Base = FreeCAD.Vector(0, 0, 15)
            doc.recompute()
            check(self, clearance.distance(box, b), 5.0)
        finally:
            FreeCAD.closeDocument(doc.Name)
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "ball.brep")
            ball.exportBrep(path)
            check(self, clearance.distance(box, path), 7.0)

    def test_witness_at_a_vertex(self):
        box = Part.makeBox(10, 10, 10)
        r = clearance.distance(box, Part.makeSphere(1, FreeCAD.Vector(13, 14, 15)))
        check(self, r, 50 ** 0.5 - 1, (box,))
        self.assertTrue(r.element1.startswith("Vertex"), r.element1)
        self.assertEqual(box.getElement(r.element1).Point, FreeCAD.Vector(10, 10, 10))
        r = clearance.distance(box, FreeCAD.Vector(13, 5, 15))  # over an edge's middle
        check(self, r, 34 ** 0.5, (box,))
        self.assertTrue(r.element1.startswith("Edge"), r.element1)

    def test_model_tolerance(self):
        """The shapes' own tolerance at the witnesses is reported, and a tolerance asked for below it is
        warned about: the certificate is of the faces as given."""
        box = Part.makeBox(10, 10, 10)
        loose = Part.makeBox(10, 10, 10, FreeCAD.Vector(12, 0, 0))
        loose.fixTolerance(0.01)  # OCCT's tolerance of every vertex, edge and face: 0.01
        r = clearance.distance(box, box.copy().translated(FreeCAD.Vector(12, 0, 0)))
        self.assertLess(r.model_tolerance, 1e-6)
        self.assertEqual(r.warnings, [])
        r = clearance.distance(box, loose)
        self.assertAlmostEqual(r.model_tolerance, 0.01, delta=1e-12)
        self.assertEqual(len(r.warnings), 1, r.warnings)
        self.assertIn("own tolerance", r.warnings[0])
        self.assertEqual(r.as_dict()["model_tolerance"], r.model_tolerance)
        r = clearance.distance(box, loose, tolerance=0.05)  # coarser than the model: nothing to warn of
        self.assertEqual(r.warnings, [])
        self.assertAlmostEqual(r.distance, 2.0, delta=0.05)

    def test_placements_and_prepared_bodies(self):
        box, ball = Part.makeBox(10, 10, 10), Part.makeSphere(3, FreeCAD.Vector(20, 5, 5))
        moved = FreeCAD.Placement(FreeCAD.Vector(-5, 0, 0), FreeCAD.Rotation())
        check(self, clearance.distance(box, ball, placement2=moved), 2.0)
        a, b = clearance.prepare(box), clearance.prepare(ball)
        for dx in (0, -2, -4):
            p = FreeCAD.Placement(FreeCAD.Vector(dx, 0, 0), FreeCAD.Rotation())
            check(self, clearance.distance(a, b, placement2=p), 7.0 + dx)
        turned = FreeCAD.Placement(FreeCAD.Vector(0, 0, 0), FreeCAD.Rotation(FreeCAD.Vector(0, 0, 1), 90))
        r = clearance.distance(a, b, placement2=turned)  # the ball goes to (-5, 20, 5)
        check(self, r, 125 ** 0.5 - 3.0)             # nearest box point (0, 10, 5)
        self.assertIn("time_total", r.stats)
        self.assertGreater(len(r.stats["pairs_per_level"]), 0)
        self.assertIn("device", r.stats)

    def test_minimum_on_a_curved_edge(self):
        # A tilted disc's rim is closest to the plate below: the witness is a point of the rim.
        plate = Part.makeBox(40, 40, 2, FreeCAD.Vector(-20, -20, -2))
        disc = Part.makeCylinder(5, 1, FreeCAD.Vector(0, 0, 3), FreeCAD.Vector(0.3, 0, 1))
        r = clearance.distance(plate, disc)
        exact = 3 - 5 * (0.09 / 1.09) ** 0.5  # lowest point of the bottom rim above the plate's top z = 0
        check(self, r, exact, (plate, disc))

    def test_classification(self):
        box = Part.makeBox(10, 10, 10)
        self.assertEqual(clearance.distance(box, Part.makeBox(5, 5, 5, FreeCAD.Vector(10, 0, 0))).status, "contact")
        r = clearance.distance(box, Part.makeBox(5, 5, 5, FreeCAD.Vector(8, 8, 8)), overlap_volume=True)
        self.assertEqual(r.status, "interference")
        self.assertAlmostEqual(r.overlap_volume, 8.0, places=6)
        # A cutter crossing the part with no vertex of either inside the other.
        bar = Part.makeBox(30, 2, 2, FreeCAD.Vector(-10, 4, 4))
        self.assertEqual(clearance.distance(box, bar).status, "interference")
        r = clearance.distance(box, Part.makeSphere(2, FreeCAD.Vector(3, 3, 3)), relative_tolerance=1e-4)
        self.assertEqual(r.status, "containment")
        self.assertGreater(r.lower, 0)

    def test_classified_in_the_core_and_depth(self):
        """Issue 30: the core decides (classified_by "core"), with a point inside both for an
        interference; depth=True gives the certified translation depth: a stud pressed 5 into
        a plate comes free 5 up, or 20.5 along x; no depth unless asked for and interfering."""
        plate = Part.makeBox(40, 40, 10, FreeCAD.Vector(-20, -20, -10))
        stud = Part.makeCylinder(0.5, 8, FreeCAD.Vector(0, 0, -5))
        r = clearance.distance(stud, plate, depth=True)
        self.assertEqual((r.status, r.classified_by), ("interference", "core"))
        self.assertTrue(plate.isInside(r.inner_point, 0, False) and stud.isInside(r.inner_point, 0, False))
        self.assertGreater(r.inner_depth, r.tolerance)
        lower, upper = r.depth
        self.assertLessEqual(lower, 5.0)
        self.assertGreaterEqual(upper, 5.0)
        self.assertLessEqual(upper - lower, r.tolerance)
        self.assertEqual(tuple(r.depth_direction), (0.0, 0.0, 1.0))
        self.assertIn("5 mm deep", repr(r))
        self.assertEqual(r.as_dict()["depth"], [lower, upper])
        along_x = clearance.distance(stud, plate, depth=True, depth_direction=FreeCAD.Vector(2, 0, 0)).depth
        self.assertLessEqual(along_x[0], 20.5)
        self.assertGreaterEqual(along_x[1], 20.5)
        self.assertIsNone(clearance.distance(stud, plate).depth)
        self.assertIsNone(clearance.distance(stud, Part.makeBox(1, 1, 1, FreeCAD.Vector(5, 0, 0)), depth=True).depth)
        resting = clearance.distance(Part.makeBox(1, 1, 1), plate)
        self.assertEqual((resting.status, resting.classified_by), ("contact", "core"))

    def test_bad_input_kinds(self):
        box = Part.makeBox(1, 1, 1)
        with self.assertRaises(FileNotFoundError):
            clearance.distance(box, "/no/such/file.step")
        with self.assertRaisesRegex(TypeError, "expected a Part.Shape"):
            clearance.distance(box, 42)
        with self.assertRaisesRegex(TypeError, "at least one"):
            clearance.distance((0, 0, 0), (1, 1, 1))
        with self.assertRaisesRegex(clearance.InputError, "NaN"):
            clearance.distance(box, (float("nan"), 0, 0))
        with self.assertRaisesRegex(clearance.InputError, "empty"):
            clearance.distance(box, Part.Shape())
        with self.assertRaisesRegex(TypeError, "Placement"):
            clearance.distance(box, (5, 5, 5), placement1="up")


class CheckCommandTest(unittest.TestCase):
    def run_check(self, *args):
        p = subprocess.run([sys.executable if os.path.basename(sys.executable).startswith("python") else "/usr/bin/python3",
                            "-m", "clearance.cli", *args], capture_output=True, text=True, timeout=600)
        return p.returncode, p.stdout, p.stderr

    def test_files_exit_codes_and_json(self):
        with tempfile.TemporaryDirectory() as tmp:
            a, b = os.path.join(tmp, "a.brep"), os.path.join(tmp, "b.step")
            Part.makeBox(10, 10, 10).exportBrep(a)
            Part.makeBox(5, 5, 5, FreeCAD.Vector(13, 0, 0)).exportStep(b)
            code, out, err = self.run_check(a, b)
            self.assertEqual(code, 0, err)
            self.assertIn("clear", out)
            code, out, _ = self.run_check(a, b, "--min-clearance", "5")
            self.assertEqual(code, 1)
            self.assertIn("FAIL", out)
            # Boxes 3 apart decide a minimum of 0 without a query; --all-distances measures.
            code, out, _ = self.run_check(a, b, "--json")
            self.assertEqual(code, 0)
            self.assertEqual((json.loads(out)["pairs"], json.loads(out)["passed_on_boxes"]), ([], 1))
            code, out, _ = self.run_check(a, b, "--json", "--list-boxed")
            pair = json.loads(out)["pairs"][0]
            self.assertEqual((pair["status"], pair["stop_reason"], pair["distance"], pair["measured"]),
                             ("clear", "boxes apart", None, False))
            self.assertGreater(pair["lower"], 2.9)
            self.assertLessEqual(pair["lower"], 3.0)
            code, out, _ = self.run_check(a, b, "--json", "--absolute-tolerance", "1e-7", "--all-distances")
            self.assertEqual(code, 0)
            data = json.loads(out)
            pair = data["pairs"][0]
            for key in ("a", "b", "ok", "distance", "lower", "upper", "status", "point1", "point2", "element1",
                        "element2", "uv1", "uv2", "tolerance", "tolerance_reached", "stop_reason", "stats"):
                self.assertIn(key, pair)
            self.assertAlmostEqual(pair["distance"], 3.0, delta=1e-6)
            self.assertLessEqual(pair["upper"] - pair["lower"], 1e-7 * 1.000001)
            self.assertEqual(data["failed"], 0)
            # Crossing surfaces read 0, whatever rounding their witnesses' distance holds.
            c = os.path.join(tmp, "c.brep")
            Part.makeBox(10, 10, 10, FreeCAD.Vector(5, 2, 2)).exportBrep(c)
            code, out, _ = self.run_check(a, c)
            self.assertEqual(code, 1, out)
            row = next(line for line in out.splitlines() if "interference" in line)
            self.assertEqual(row.split()[3], "0", row)
            # --depth: how far a must move to come free of c, along -x (their boxes part soonest there).
            code, out, _ = self.run_check(a, c, "--depth")
            self.assertIn("5 mm deep", out)
            code, out, _ = self.run_check(a, c, "--depth", "--json")
            pair = json.loads(out)["pairs"][0]
            self.assertEqual((pair["depth_direction"], pair["classified_by"]), ([-1.0, 0.0, 0.0], "core"))
            self.assertLessEqual(pair["depth"][0], 5.0)
            self.assertGreaterEqual(pair["depth"][1], 5.0)

    def test_many_parts_folders_and_exclusions(self):
        """A folder of files and a file with many solids; --exclude; a pin exactly at
        its specification is at the limit; the progress line when asked for."""
        with tempfile.TemporaryDirectory() as tmp:
            plate = Part.makeBox(20, 20, 5).cut(Part.makeCylinder(2.5, 5, FreeCAD.Vector(10, 10, 0)))
            plate.exportStep(os.path.join(tmp, "plate.step"))
            Part.makeCylinder(2, 10, FreeCAD.Vector(10, 10, -2)).exportBrep(os.path.join(tmp, "pin.brep"))
            Part.Compound([Part.makeBox(2, 2, 2, FreeCAD.Vector(40 + 5 * k, 0, 0)) for k in range(3)]).exportStep(
                os.path.join(tmp, "blocks.step"))
            code, out, err = self.run_check(tmp, "--min-clearance", "0.5", "--progress", "always", "--list-boxed")
            self.assertEqual(code, 0, out + err)
            self.assertIn("10 pairs", out)                       # 5 parts
            self.assertIn("at the limit", out)                   # the pin: 0.5 all round
            self.assertIn("blocks.step/", out)                  # a file's parts named by its product tree
            self.assertIn("/Solid3", out)
            self.assertIn("pairs measured", err)
            code, out, err = self.run_check(tmp, "--min-clearance", "0.6", "--exclude", "blocks*", "--json")
            self.assertEqual(code, 1, err)
            data = json.loads(out)
            self.assertEqual(len(data["pairs"]), 1)
            self.assertEqual(data["failed"], 1)
            self.assertAlmostEqual(data["pairs"][0]["upper"], 0.5, delta=1e-5)

    def test_jobs_give_the_serial_answers(self):
        """--jobs 4 runs pairs at once on bodies shared between pairs (a plate with
        three pins and its neighbours): every pair's answer equals the serial run's."""
        with tempfile.TemporaryDirectory() as tmp:
            holes = [(5, 5, 2.5), (15, 5, 2.0), (10, 14, 3.0)]
            plate = Part.makeBox(20, 20, 4)
            for x, y, r in holes:
                plate = plate.cut(Part.makeCylinder(r, 4, FreeCAD.Vector(x, y, 0)))
            plate.exportStep(os.path.join(tmp, "plate.step"))
            for n, (x, y, r) in enumerate(holes):
                Part.makeCylinder(r - 0.1 * (n + 1), 8, FreeCAD.Vector(x, y, -2)).exportBrep(os.path.join(tmp, f"pin{n}.brep"))
            Part.makeBox(5, 5, 5, FreeCAD.Vector(20.5, 0, 0)).exportBrep(os.path.join(tmp, "block.brep"))
            Part.makeSphere(2, FreeCAD.Vector(10, 10, 6.2)).exportBrep(os.path.join(tmp, "ball.brep"))
            runs = []
            for jobs in ("1", "4"):
                code, out, err = self.run_check(tmp, "--min-clearance", "0.5", "--json", "--jobs", jobs, "--all-distances")
                self.assertEqual(code, 1, err)
                runs.append({(p["a"], p["b"]): (p["status"], p["lower"], p["upper"], p["element1"], p["element2"],
                                                p["point1"], p["point2"]) for p in json.loads(out)["pairs"]})
            self.assertEqual(len(runs[0]), 15)
            self.assertEqual(runs[0], runs[1])
            code, _, err = self.run_check(tmp, "--jobs", "0")
            self.assertEqual(code, 2)
            self.assertIn("--jobs", err)

    def test_junit_and_report(self):
        """--junit: one testcase per pair, valid against the JUnit schema, a failure with
        the interval for each failing pair; --report: the table of every pair and a
        picture of each failing one showing both parts and the red segment."""
        import xml.etree.ElementTree as ET
        with tempfile.TemporaryDirectory() as tmp:
            plate = Part.makeBox(20, 20, 5).cut(Part.makeCylinder(2.5, 5, FreeCAD.Vector(10, 10, 0)))
            plate.exportStep(os.path.join(tmp, "plate.step"))
            Part.makeCylinder(2.2, 10, FreeCAD.Vector(10, 10, -2)).exportBrep(os.path.join(tmp, "pin.brep"))  # 0.3 all round
            Part.makeBox(4, 4, 4, FreeCAD.Vector(18, 18, 3)).exportBrep(os.path.join(tmp, "block.brep"))    # cuts the plate
            Part.makeSphere(2, FreeCAD.Vector(60, 0, 0)).exportBrep(os.path.join(tmp, "ball.brep"))          # far away
            junit, report = os.path.join(tmp, "check.xml"), os.path.join(tmp, "report")
            code, out, err = self.run_check(*(os.path.join(tmp, f) for f in ("plate.step", "pin.brep", "block.brep", "ball.brep")),
                                            "--min-clearance", "0.5", "--junit", junit, "--report", report)
            self.assertEqual(code, 1, out + err)
            schema = os.path.join(HERE, "junit.xsd")
            v = subprocess.run(["xmllint", "--noout", "--schema", schema, junit], capture_output=True, text=True)
            self.assertEqual(v.returncode, 0, v.stderr)
            suite = ET.parse(junit).getroot().find("testsuite")
            cases = {c.get("name"): c for c in suite.findall("testcase")}
            self.assertEqual(len(cases), 6)                      # every pair, box-passed ones included
            failing = {n for n, c in cases.items() if c.find("failure") is not None}
            self.assertEqual(failing, {"plate.step - pin.brep", "plate.step - block.brep"})
            self.assertEqual(suite.get("failures"), "2")
            message = cases["plate.step - pin.brep"].find("failure").get("message")
            lower, upper = (float(x) for x in message.split("[")[1].split("]")[0].split(","))
            self.assertLessEqual(lower, 0.3 + 1e-9)
            self.assertGreaterEqual(upper, 0.3 - 1e-9)
            self.assertEqual(cases["plate.step - block.brep"].find("failure").get("type"), "interference")
            page = open(os.path.join(report, "index.html"), encoding="utf-8").read()
            self.assertEqual(page.count("<tr class="), 6)
            pictures = sorted(f for f in os.listdir(report) if f.endswith(".png"))
            self.assertEqual(pictures, ["pair-1.png", "pair-2.png"])
            import matplotlib.image
            for name in pictures:
                self.assertIn(f"src='{name}'", page)
                rgb = matplotlib.image.imread(os.path.join(report, name))[:, :, :3]
                r, g, b = rgb[:, :, 0], rgb[:, :, 1], rgb[:, :, 2]
                # Both parts' colours (blue, orange) and the segment's red, not just the legend.
                self.assertGreater(((b > r + 0.15) & (b > 0.3)).sum(), 2000, name)
                self.assertGreater(((r > b + 0.2) & (g > 0.3) & (g < r)).sum(), 2000, name)
                self.assertGreater(((r > 0.6) & (g < 0.2) & (b < 0.2)).sum(), 30, name)

    def test_fcstd_assembly_and_errors(self):
        with tempfile.TemporaryDirectory() as tmp:
            doc = FreeCAD.newDocument("ClearanceCheck")
            base = doc.addObject("Part::Box", "Base")
            pin = doc.addObject("Part::Cylinder", "Pin")
            pin.Radius, pin.Height = 2, 20
            pin.Placement.Base = FreeCAD.Vector(5, 5, 5)  # crosses the base
            ball = doc.addObject("Part::Sphere", "Ball")
            ball.Placement.Base = FreeCAD.Vector(30, 5, 5)
            doc.recompute()
            path = os.path.join(tmp, "assembly.FCStd")
            doc.saveAs(path)
            FreeCAD.closeDocument(doc.Name)
            code, out, err = self.run_check(path)
            self.assertEqual(code, 1, err)                 # the pin interferes with the base
            self.assertIn("interference", out)
            self.assertIn("3 pairs", out)
            bad = os.path.join(tmp, "bad.step")
            with open(bad, "w") as f:
                f.write("garbage\n")
            code, _, err = self.run_check(bad, bad)
            self.assertEqual(code, 2)
            self.assertIn("cannot read", err)
            code, _, err = self.run_check(os.path.join(tmp, "missing.step"), bad)
            self.assertEqual(code, 2)
            self.assertIn("no such file", err)


if __name__ == "__main__":
    unittest.main()
