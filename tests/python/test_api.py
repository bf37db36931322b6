"""The Python API headless: import, describe() on the bundled models and on
Part shapes, and clear exceptions for bad input. Runs under freecadcmd and
under /usr/bin/python3 (where FreeCAD is imported from /usr/lib/freecad/lib)."""

import glob
import os
import tempfile
import unittest

import FreeCAD  # noqa: F401  (before Part: importing Part first can crash the interpreter)
import Part

import clearance

HERE = os.path.dirname(os.path.abspath(__file__))
# tests/data in a checkout; clearance_tests/data when installed with the addon.
DATA = os.environ.get("CLEARANCE_TEST_DATA") or next(
    (d for d in (os.path.join(HERE, "data"), os.path.join(HERE, "..", "data")) if os.path.isdir(d)), "")
MODELS = sorted(p for p in glob.glob(os.path.join(DATA, "*"))
                if os.path.splitext(p)[1].lower() in (".step", ".stp", ".iges", ".igs", ".brep"))


class ImportTest(unittest.TestCase):
    def test_version_and_devices(self):
        self.assertRegex(clearance.__version__, r"^\d+\.\d+\.\d+$")
        found, notice = clearance.devices()
        self.assertEqual(found[-1]["platform"], "CPU backend")
        if len(found) == 1:
            self.assertTrue(notice, "no OpenCL device and no reason given")


class DescribeTest(unittest.TestCase):
    def test_bundled_models_match_part(self):
        self.assertGreaterEqual(len(MODELS), 3, f"bundled models missing in {DATA}")
        for path in MODELS:
            with self.subTest(model=os.path.basename(path)):
                summary = clearance.describe(path)
                shape = Part.read(path)
                self.assertEqual(summary["face_count"], len(shape.Faces))
                self.assertEqual(summary["edge_count"], len(shape.Edges))
                self.assertEqual(summary["failed"], [])
                self.assertEqual([f["name"] for f in summary["faces"]],
                                 [f"Face{i + 1}" for i in range(len(shape.Faces))])
                self.assertLess(summary["max_deviation"], 1e-9 * summary["size"])
                # The same shape through a BREP string gives the same faces
                # (deviations differ in the last bits: the string rounds coordinates).
                structure = lambda faces: [{k: v for k, v in f.items() if "deviation" not in k} for f in faces]
                self.assertEqual(structure(clearance.describe(shape)["faces"]), structure(summary["faces"]))

    def test_surface_types_degrees_and_trims(self):
        cyl = Part.makeCylinder(5, 10)
        s = clearance.describe(cyl)
        types = sorted(f["surface_type"] for f in s["faces"])
        self.assertEqual(types, ["Cylinder", "Plane", "Plane"])
        side = next(f for f in s["faces"] if f["surface_type"] == "Cylinder")
        self.assertTrue(side["rational"])            # circles are rational quadratic arcs
        self.assertEqual(side["degree"][0], 2)
        self.assertFalse(side["parametrization_kept"])
        self.assertEqual(side["trim_loops"], 1)
        plate = Part.makeBox(40, 30, 5).cut(Part.makeCylinder(4, 20, FreeCAD.Vector(20, 15, -5)))
        top = [f for f in clearance.describe(plate)["faces"] if f["surface_type"] == "Plane" and f["holes"] == 1]
        self.assertEqual(len(top), 2)                # top and bottom faces have the hole

    def test_document_object_with_placement(self):
        doc = FreeCAD.newDocument("ClearanceDescribe")
        try:
            box = doc.addObject("Part::Box", "Box")
            box.Placement.Base = FreeCAD.Vector(1000, 0, 0)
            doc.recompute()
            s = clearance.describe(box)
            self.assertEqual(s["face_count"], 6)
            self.assertGreater(s["size"], 17.0)      # diagonal of the 10 mm box, wherever it is
        finally:
            FreeCAD.closeDocument(doc.Name)


class TypedCoreTest(unittest.TestCase):
    """The compiled module's request, answer, witness and body summary are classes
    with named, typed fields; the public API reads and caches without it."""

    def test_request_measurement_witness_summary(self):
        from clearance import _core
        rq = _core.Request(tolerance=1e-7, minimum_clearance=0.5, time_limit=3)
        self.assertEqual((rq.tolerance, rq.minimum_clearance, rq.time_limit, rq.relative_tolerance), (1e-7, 0.5, 3.0, 1e-6))
        self.assertEqual((_core.Request().tolerance, _core.Request().minimum_clearance), (None, None))
        with self.assertRaises(TypeError):
            _core.Request(tolerance="fine")
        a = clearance.read(Part.makeBox(1, 1, 1)).prepare()
        b = clearance.read(Part.makeBox(1, 1, 1, FreeCAD.Vector(3, 0.5, 0.5))).prepare()
        self.assertIsInstance(a, clearance.Body)
        self.assertIsInstance(a.summary, _core.BodySummary)
        self.assertEqual(a.summary.faces, 6)
        self.assertGreater(a.summary.times.total, 0)
        m = _core.distance(a, b, _core.Request(tolerance=1e-9))
        self.assertIsInstance(m, _core.Measurement)
        self.assertIsInstance(m.witness1, _core.Witness)
        self.assertLessEqual(m.lower, 2.0)
        self.assertAlmostEqual(m.upper, 2.0, delta=1e-9)
        self.assertEqual((m.status, m.decision, m.stop, m.overlap_volume),
                         (_core.Status.clear, _core.Decision.none, _core.StopReason.tolerance_met, None))
        self.assertEqual((str(m.status), m.stop_reason), ("clear", "tolerance met"))
        self.assertIsInstance(m.stats, _core.Stats)
        self.assertEqual(m.stats.backend, _core.BackendKind.cpu if m.stats.device == "CPU backend" else _core.BackendKind.opencl)
        self.assertEqual(m.stats["time_total"], m.stats.time_total)
        self.assertEqual(m.stats.as_dict()["leaf_pairs"], m.stats.leaf_pairs)
        self.assertAlmostEqual(m.witness1.point[0], 1.0, delta=1e-12)
        self.assertAlmostEqual(m.witness2.point[0], 3.0, delta=1e-12)
        self.assertGreater(m.witness1.face_id, 0)
        r = clearance.Result(m)
        self.assertEqual((r.point1[0], r.face1), (m.witness1.point[0], f"Face{m.witness1.face_id}"))
        # The Python result's words are enums that are also their words (user scripts, the JSON).
        self.assertIs(r.status, clearance.Status.clear)
        self.assertEqual((r.status, r.stop_reason, r.decision), ("clear", "tolerance met", None))
        decided = _core.distance(a, b, _core.Request(minimum_clearance=1.0))
        self.assertEqual((decided.decision, str(decided.decision)), (_core.Decision.passes, "pass"))
        self.assertEqual(clearance.Result(decided).decision, "pass")

    def test_the_one_pass_rule(self):
        # meets_minimum (C++, clearance/verdict.h) is the rule every caller takes.
        from clearance import _core
        S = _core.Status
        self.assertTrue(_core.meets_minimum(S.clear, 1.0, 1.1, 1.0, 1e-3))
        self.assertTrue(_core.meets_minimum(S.clear, 0.9995, 1.0, 1.0, 1e-3))   # decided at X within the tolerance
        self.assertFalse(_core.meets_minimum(S.clear, 0.9995, 0.9999, 1.0, 1e-3))  # its upper bound is below X
        self.assertFalse(_core.meets_minimum(S.undetermined, 0.9995, 1.0, 1.0, 1e-3))
        self.assertFalse(_core.meets_minimum(S.interference, 0.0, 0.0, 0.0, 1e-3))
        self.assertTrue(_core.meets_minimum(S.contact, 0.0, 0.0, 0.0, 1e-3))
        self.assertFalse(_core.meets_minimum(S.contact, 0.0, 0.0, 0.5, 1e-3))
        self.assertTrue(_core.meets_minimum(S.contact, 0.0, 0.0, 0.5, 1e-3, fastener=True))
        self.assertTrue(_core.at_limit(0.9995, 1.0, 1.0, 1e-3))
        self.assertFalse(_core.at_limit(0.99, 1.0, 1.0, 1e-3))  # wider than the tolerance: only decided

    def test_public_reading_and_cache(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "three.step")
            Part.Compound([Part.makeBox(1, 1, 1, FreeCAD.Vector(3 * k, 0, 0)) for k in range(3)]).exportStep(path)
            parts = clearance.read_parts(path)
            self.assertEqual(len(parts), 3)
            self.assertTrue(all(isinstance(p, clearance.Shape) for p in parts))
            self.assertAlmostEqual(parts[2].box[0], 6.0, delta=1e-6)
            shell = os.path.join(tmp, "shell.brep")
            Part.makeBox(1, 1, 1).Shells[0].exportBrep(shell)
            self.assertEqual(len(clearance.read_parts(shell)), 1)  # no solid: the whole shape
        box = Part.makeBox(2, 2, 2)
        first = clearance.prepared(box, device="cpu")
        self.assertIs(clearance.prepared(box, device="cpu"), first)           # the same shape: prepared once
        self.assertIsNot(clearance.prepared(box, device="cpu", key="other"), first)
        self.assertIs(clearance.prepared(first), first)
        self.assertIs(clearance.prepared(Part.Shape(box), device="cpu"), first)  # another handle, one location
        moved = Part.Shape(box)
        moved.Placement = FreeCAD.Placement(FreeCAD.Vector(5, 0, 0), FreeCAD.Rotation())
        elsewhere = clearance.prepared(moved, device="cpu")
        self.assertIsNot(elsewhere, first)                                      # another placement: its own
        alike = Part.Shape(box)
        alike.Placement = FreeCAD.Placement(FreeCAD.Vector(5, 0, 0), FreeCAD.Rotation())  # a new location, alike
        self.assertIs(clearance.prepared(alike, device="cpu"), elsewhere)
        self.assertIsNot(clearance.prepared(box.reversed(), device="cpu"), first)  # the other orientation


class PrepareTest(unittest.TestCase):
    def test_prepare_summary(self):
        plate = Part.makeBox(40, 30, 5).cut(Part.makeCylinder(8, 20, FreeCAD.Vector(20, 15, -5)))
        for device in ("cpu", None):
            body = clearance.prepare(plate, device=device)
            s = body.summary
            self.assertEqual(s.faces, len(plate.Faces))
            self.assertEqual(s.cells, s.inside_cells + s.boundary_cells + s.outside_cells)
            self.assertGreater(s.outside_cells, 0)        # cells inside the hole are culled
            self.assertGreater(s.boundary_cells, 0)
            self.assertGreater(s.memory_bytes, 0)
            self.assertGreater(s.times.total, 0)
            self.assertIn("faces", repr(body))
        self.assertEqual(clearance.prepare(plate, device="cpu").summary.device, "CPU backend")

    def test_query_memory_budget(self):
        """The candidate pairs of a query stay within memory_budget_mb: a pin in its
        hole (a continuum of minima, 0.5 all round) stops at the pair cap sooner,
        and still returns a certified interval. Both as B-splines (toNurbs): as
        cylinders, the continuum is certified whole and needs no pairs to speak of."""
        plate = Part.makeBox(20, 20, 10).cut(Part.makeCylinder(2.5, 10, FreeCAD.Vector(10, 10, 0))).toNurbs()
        pin = Part.makeCylinder(2.0, 10, FreeCAD.Vector(10, 10, 0)).toNurbs()
        small = clearance.distance(pin, plate, memory_budget_mb=2)
        larger = clearance.distance(pin, plate, memory_budget_mb=32)
        for r in (small, larger):
            self.assertIn("pair cap", r.stop_reason)
            self.assertLessEqual(r.lower, 0.5 + 1e-12)
            self.assertGreaterEqual(r.upper, 0.5 - 1e-12)
        self.assertLess(small.lower, larger.lower)  # the larger budget got further
        # Stopped with lower <= tolerance < upper: neither contact nor a gap is shown.
        self.assertEqual((small.lower, small.status), (0.0, "undetermined"))
        self.assertEqual(larger.status, "clear")

    def test_prepare_target_and_budget(self):
        cyl = Part.makeCylinder(5, 10)
        coarse = clearance.prepare(cyl, device="cpu", deviation_target=1e-2).summary
        fine = clearance.prepare(cyl, device="cpu", deviation_target=1e-4).summary
        self.assertGreater(fine.cells, coarse.cells)
        self.assertLessEqual(fine.max_k_dist, fine.deviation_target * 1.0001)
        small = clearance.prepare(cyl, device="cpu", deviation_target=1e-4, memory_budget_mb=0.5).summary
        self.assertLess(small.cells, fine.cells)       # the grid coarsened to fit the budget
        self.assertLessEqual(small.memory_bytes, 0.5 * 2 ** 20 * 1.5)

    def test_placement_refit(self):
        body = clearance.prepare(Part.makeBox(1, 1, 1), device="cpu")
        body.set_placement([1, 0, 0, 0, 1, 0, 0, 0, 1, 5, 0, 0])
        with self.assertRaises(TypeError):
            body.set_placement([1, 2, 3])

    def test_unknown_device(self):
        with self.assertRaisesRegex(clearance.DeviceError, "no OpenCL device matches"):
            clearance.prepare(Part.makeBox(1, 1, 1), device="no-such-device")


class BadInputTest(unittest.TestCase):
    def test_not_a_shape(self):
        with self.assertRaisesRegex(TypeError, "expected a Part.Shape"):
            clearance.describe(42)

    def test_empty_shape(self):
        with self.assertRaisesRegex(clearance.InputError, "empty"):
            clearance.describe(Part.Shape())
        with self.assertRaisesRegex(clearance.InputError, "no faces"):
            clearance.describe(Part.Compound([]))
        self.assertTrue(issubclass(clearance.InputError, ValueError))

    def test_missing_file(self):
        with self.assertRaisesRegex(FileNotFoundError, "no such file"):
            clearance.describe("/no/such/model.step")

    def test_unreadable_files(self):
        with tempfile.TemporaryDirectory() as tmp:
            for ext in ("step", "iges", "brep"):
                path = os.path.join(tmp, "garbage." + ext)
                with open(path, "w") as f:
                    f.write("not a CAD file\n")
                with self.assertRaisesRegex(clearance.InputError, "cannot read"):
                    clearance.describe(path)
            path = os.path.join(tmp, "model.txt")
            open(path, "w").close()
            with self.assertRaisesRegex(clearance.InputError, "unknown extension"):
                clearance.describe(path)


if __name__ == "__main__":
    unittest.main()
