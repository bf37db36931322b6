"""The minimum clearance over a motion (clearance.sweep), headless. Oracles: the
exact geometry of balls, boxes and a cylinder under each motion kind, whose minima
fall between the steps a discrete check would take, and OCCT's distToShape where the
geometry has no closed form (bisected for a first contact)."""

import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

import FreeCAD
import Part

import clearance
from clearance import Motion

V = FreeCAD.Vector


def ball(r, c):
    return Part.makeSphere(r, V(*c))


def minimum_of(f, lo, hi, steps=20000):
    """The minimum of a smooth function of one variable: a dense grid, then a golden
    section around its best point."""
    ts = [lo + (hi - lo) * k / steps for k in range(steps + 1)]
    k = min(range(len(ts)), key=lambda i: f(ts[i]))
    a, b = ts[max(k - 1, 0)], ts[min(k + 1, steps)]
    g = (math.sqrt(5) - 1) / 2
    for _ in range(100):
        c, d = b - g * (b - a), a + g * (b - a)
        if f(c) < f(d):
            b = d
        else:
            a = c
    return f(0.5 * (a + b)), 0.5 * (a + b)


class MotionTest(unittest.TestCase):
    def test_the_matrices_of_each_kind(self):
        r = Motion.rotation((1, 0, 0), (0, 0, 2), 0, 90)
        m = r.matrix(90)
        p = (m[0] * 2 + m[9], m[3] * 2 + m[10], m[6] * 2 + m[11])  # (2, 0, 0) turned about (1, 0, z)
        for got, want in zip(p, (1, 1, 0)):
            self.assertAlmostEqual(got, want, places=12)
        t = Motion.translation((0, 3, 4), 0, 10).matrix(5)
        self.assertEqual(t[9:], (0.0, 3.0, 4.0))
        s = Motion.screw((0, 0, 0), (0, 0, 1), 0, 720, 2.5).matrix(720)
        self.assertAlmostEqual(s[11], 5.0, places=12)
        self.assertAlmostEqual(s[0], 1.0, places=12)
        path = Motion.path([FreeCAD.Placement(), FreeCAD.Placement(V(10, 0, 0), FreeCAD.Rotation(V(0, 0, 1), 90))],
                           center=(0, 0, 0))
        end = path.matrix(1)
        want = FreeCAD.Placement(V(10, 0, 0), FreeCAD.Rotation(V(0, 0, 1), 90)).toMatrix()
        for got, w in zip(end, (want.A11, want.A12, want.A13, want.A21, want.A22, want.A23, want.A31, want.A32,
                                want.A33, want.A14, want.A24, want.A34)):
            self.assertAlmostEqual(got, w, places=12)
        half = path.matrix(0.5)
        self.assertAlmostEqual(half[0], math.cos(math.radians(45)), places=12)  # slerp: half way round
        self.assertAlmostEqual(half[9], 5.0, places=12)                          # the centre half way along

    def test_the_speed_bound_holds(self):
        """No point of the box moves farther between two parameters than the bound allows."""
        box = (-1.0, 2.0, 0.0, 3.0, 5.0, 4.0)
        corners = clearance.motion.corners(box)
        motions = [Motion.rotation((0.5, -1, 2), (1, 1, 0), -30, 60), Motion.translation((1, 2, 2), 0, 5),
                   Motion.screw((0, 0, 0), (0, 1, 0), 0, 400, 7.0),
                   Motion.path([FreeCAD.Placement(), FreeCAD.Placement(V(3, 0, 1), FreeCAD.Rotation(V(1, 0, 0), 70)),
                                FreeCAD.Placement(V(-2, 4, 0), FreeCAD.Rotation(V(0, 1, 1), -50))]).for_box(box)]
        for motion in motions:
            with self.subTest(motion.kind):
                speed = motion.speed(box)
                for k in range(200):
                    t0 = motion.start + (motion.end - motion.start) * k / 200
                    t1 = t0 + (motion.end - motion.start) / 200
                    for p in corners + [(1.0, 3.5, 2.0)]:
                        a, b = clearance.motion.apply(motion.matrix(t0), p), clearance.motion.apply(motion.matrix(t1), p)
                        self.assertLessEqual(math.dist(a, b), speed * (t1 - t0) * (1 + 1e-12), motion)

    def test_bad_motions_are_refused(self):
        with self.assertRaises(clearance.InputError):
            Motion.rotation((0, 0, 0), (0, 0, 0), 0, 90)
        with self.assertRaises(clearance.InputError):
            Motion.translation((1, 0, 0), 5, 5)
        with self.assertRaises(clearance.InputError):
            Motion.rotation((0, float("nan"), 0), (0, 0, 1), 0, 90)
        with self.assertRaises(clearance.InputError):
            Motion.path([FreeCAD.Placement()])
        with self.assertRaises(TypeError):
            clearance.sweep(Part.makeBox(1, 1, 1), Part.makeBox(1, 1, 1, V(5, 0, 0)), "a full turn")

    def test_an_axis_from_a_cylindrical_face_or_an_edge(self):
        pin = Part.makeCylinder(2, 10, V(5, 5, 0), V(0, 0, 1))
        face = next(f for f in pin.Faces if "Cylinder" in str(f.Surface))
        m = Motion.from_axis(face, 0, 180)
        p = clearance.motion.apply(m.matrix(180), (7, 5, 3))  # across the axis, half a turn
        for got, want in zip(p, (3, 5, 3)):
            self.assertAlmostEqual(got, want, places=9)
        edge = Part.makeLine(V(0, 0, 0), V(0, 0, 4))
        t = Motion.from_axis(edge, 0, 2, kind="translation").matrix(2)
        self.assertAlmostEqual(t[11], 2.0, places=12)
        with self.assertRaises(clearance.InputError):
            Motion.from_axis(Part.makeCircle(3), 0, 90)


class SweepTest(unittest.TestCase):
    def assertCertified(self, s, truth):
        self.assertLessEqual(s.lower, truth + 1e-9, s)
        self.assertGreaterEqual(s.upper, truth - 1e-9, s)
        self.assertLessEqual(s.upper - s.lower, s.tolerance * (1 + 1e-9), s)
        self.assertTrue(s.tolerance_reached, s)
        self.assertAlmostEqual((s.point1 - s.point2).Length, s.upper, delta=1e-9)

    def test_a_bar_swinging_past_a_pin(self):
        """The bar's end corner passes the pin at 20.66 degrees: 1-degree steps miss it."""
        bar = Part.makeBox(40, 2, 2, V(10, -1, -1))
        pin = Part.makeCylinder(3, 10, V(50, 20, -5))
        truth = math.hypot(50, 20) - math.hypot(50, 1) - 3  # the corner at radius |(50, 1)| aligned with the axis
        s = clearance.sweep(bar, pin, Motion.rotation((0, 0, 0), (0, 0, 1), 0, 90), relative_tolerance=1e-6)
        self.assertCertified(s, truth)
        self.assertEqual(s.status, "clear")
        self.assertTrue(abs(s.at - 20.6556) < 0.05 or abs(s.at - 22.9472) < 0.05, s.at)  # either corner
        stepped = min(self._rotated(bar, t).distToShape(pin)[0] for t in range(0, 91))
        self.assertGreater(stepped - truth, 3 * s.tolerance)  # what the steps report is too high
        self.assertLess(s.upper, stepped)

    @staticmethod
    def _rotated(shape, degrees):
        s = shape.copy()
        s.Placement = FreeCAD.Placement(V(), FreeCAD.Rotation(V(0, 0, 1), degrees))
        return s

    def test_a_ball_passing_a_ball(self):
        truth = 3 - 2  # the centre passes (5.37, 3, 0) at 3 from it
        s = clearance.sweep(ball(1, (0, 0, 0)), ball(1, (5.37, 3, 0)), Motion.translation((1, 0, 0), 0, 10),
                            minimum_clearance=1.5, parameter_tolerance=1e-3)
        self.assertCertified(s, truth)
        self.assertAlmostEqual(s.at, 5.37, delta=0.05)
        first = 5.37 - math.sqrt(3.5 ** 2 - 9)  # where the gap is 1.5
        lo, hi = s.first_below
        self.assertLessEqual(lo, first)
        self.assertGreaterEqual(hi, first)
        self.assertLessEqual(hi - lo, 1e-3)
        self.assertTrue(all(lower > 1.5 or t > lo for t, lower, _ in s.profile))  # nothing before proved below

    def test_a_screw_past_a_ball(self):
        c = (4.5 * math.cos(1.1), 4.5 * math.sin(1.1), 1.3)
        fixed = ball(0.5, c)

        def gap(t):  # the moving ball's centre on its helix, to the fixed one's
            a = math.radians(t)
            return math.dist((3 * math.cos(a), 3 * math.sin(a), 2 * t / 360), c) - 1.5
        truth, at = minimum_of(gap, 0, 720)
        s = clearance.sweep(ball(1, (3, 0, 0)), fixed, Motion.screw((0, 0, 0), (0, 0, 1), 0, 720, 2.0),
                            relative_tolerance=1e-6)
        self.assertCertified(s, truth)
        self.assertAlmostEqual(s.at, at, delta=1.0)

    def test_a_path_of_keyframes(self):
        """The centre runs (0,0,0) -> (10,0,0) -> (10,10,0); the fixed ball's centre is 2.7
        from the second leg, at t = 1.41."""
        path = Motion.path([FreeCAD.Placement(), FreeCAD.Placement(V(10, 0, 0), FreeCAD.Rotation(V(0, 0, 1), 40)),
                            FreeCAD.Placement(V(10, 10, 0), FreeCAD.Rotation(V(1, 0, 0), 60))])
        s = clearance.sweep(ball(1, (0, 0, 0)), ball(1, (7.3, 4.1, 0)), path, relative_tolerance=1e-6)
        self.assertCertified(s, 0.7)
        self.assertAlmostEqual(s.at, 1.41, delta=0.01)

    def test_a_bar_swinging_into_a_pin_interferes(self):
        """Contact first, then interference: the status is the worst, and the first contact
        is bracketed where bisection with OCCT finds it."""
        bar = Part.makeBox(40, 2, 2, V(10, -1, -1))
        pin = Part.makeCylinder(3, 10, V(30, 20, -5))
        s = clearance.sweep(bar, pin, Motion.rotation((0, 0, 0), (0, 0, 1), 0, 90), minimum_clearance=0,
                            parameter_tolerance=0.01)
        self.assertEqual(s.status, "interference", s)
        self.assertEqual(s.lower, 0.0)
        lo, hi = s.first_below
        self.assertLessEqual(hi - lo, 0.01)
        self.assertGreater(self._rotated(bar, lo).distToShape(pin)[0], 0)
        a, b = 0.0, hi  # OCCT's first contact, by bisection
        for _ in range(40):
            c = 0.5 * (a + b)
            a, b = (c, b) if self._rotated(bar, c).distToShape(pin)[0] > 1e-9 else (a, c)
        self.assertLessEqual(lo, b + 1e-6)
        self.assertGreaterEqual(hi, a - 1e-6)

    def test_a_time_limit_keeps_the_bounds(self):
        truth = 3 - 2
        s = clearance.sweep(ball(1, (0, 0, 0)), ball(1, (5.37, 3, 0)), Motion.translation((1, 0, 0), 0, 10),
                            relative_tolerance=1e-9, time_limit=0.2)
        self.assertFalse(s.tolerance_reached)
        self.assertEqual(s.stop_reason, "time limit")
        self.assertLessEqual(s.lower, truth + 1e-9)
        self.assertGreaterEqual(s.upper, truth - 1e-9)

    def test_document_objects_move_on_top_of_their_placement(self):
        doc = FreeCAD.newDocument("SweepObjects")
        try:
            part = doc.addObject("App::Part", "Part")
            part.Placement = FreeCAD.Placement(V(0, 0, 0), FreeCAD.Rotation(V(0, 0, 1), 90))
            moving = doc.addObject("Part::Sphere", "Moving")
            moving.Radius = 1
            moving.Placement.Base = V(0, -3, 0)  # inside the part: globally at (3, 0, 0)
            part.addObject(moving)
            fixed = doc.addObject("Part::Sphere", "Fixed")
            fixed.Radius = 1
            fixed.Placement.Base = V(-6, 0.5, 0)
            doc.recompute()
            s = clearance.sweep(moving, fixed, Motion.rotation((0, 0, 0), (0, 0, 1), 0, 360), relative_tolerance=1e-6)
            truth = math.hypot(6, 0.5) - 3 - 2  # the centre's circle of radius 3 and the fixed centre
            self.assertCertified(s, truth)
            self.assertAlmostEqual(s.at, 180 - math.degrees(math.atan2(0.5, 6)), delta=0.5)
        finally:
            FreeCAD.closeDocument(doc.Name)

    def test_a_sweep_kept_in_the_document(self):
        """make_sweep: about a hinge pin's face, the result in the document, recomputed
        when the fixed part moves, saved and reopened, and undone in one step."""
        doc = FreeCAD.newDocument("SweepKept")
        doc.UndoMode = 1
        try:
            pin = doc.addObject("Part::Cylinder", "Pin")
            pin.Radius, pin.Height = 1, 10
            pin.Placement.Base = V(0, 0, -5)
            arm = doc.addObject("Part::Sphere", "Arm")  # a ball on an arm 3 from the pin's axis
            arm.Radius = 1
            arm.Placement.Base = V(3, 0, 0)
            stop = doc.addObject("Part::Sphere", "Stop")
            stop.Radius = 1
            stop.Placement.Base = V(-6, 0.5, 0)
            doc.recompute()
            face = next(f for f in pin.Shape.Faces if "Cylinder" in type(f.Surface).__name__)
            fp = clearance.make_sweep(arm, stop, Motion.from_axis(face, 0, 360), minimum_clearance=0.5)
            truth = math.hypot(6, 0.5) - 3 - 2
            self.assertEqual(fp.Status, "clear", fp.StopReason)
            self.assertLessEqual(fp.Lower.Value, truth + 1e-9)
            self.assertGreaterEqual(fp.Upper.Value, truth - 1e-9)
            self.assertTrue(fp.Passes)
            self.assertEqual(list(fp.FirstBelow), [])
            self.assertEqual(len(fp.ProfileT), fp.Queries)
            stop.Placement.Base = V(-4.5, 0.5, 0)  # now it is hit: 4.53 from the axis, the ball's path at 3 +- 2
            doc.recompute()
            self.assertEqual(fp.Status, "interference")
            self.assertFalse(fp.Passes)
            self.assertEqual(len(fp.FirstBelow), 2)
            path = os.path.join(tempfile.mkdtemp(), "sweep.FCStd")
            doc.saveAs(path)
            name = fp.Name
            FreeCAD.closeDocument(doc.Name)
            doc = FreeCAD.openDocument(path)
            fp = doc.getObject(name)
            self.assertEqual(fp.Status, "interference")
            self.assertEqual(fp.Proxy.Type, "Clearance::Sweep")
            doc.getObject("Stop").Placement.Base = V(-6, 0.5, 0)
            doc.recompute()
            self.assertEqual(fp.Status, "clear")
        finally:
            FreeCAD.closeDocument(doc.Name)

    def test_the_profile_plot_maps_a_click_to_its_parameter(self):
        from clearance.profile_plot import render
        t = [0.0, 10.0, 20.0, 40.0]
        p = render(t, [3.0, 1.0, 0.5, 2.0], [3.1, 1.1, 0.6, 2.1], minimum_clearance=0.8, first_below=(12.0, 13.0), at=20.0)
        self.assertTrue(p.png.startswith(b"\x89PNG"))
        self.assertEqual((p.width, p.height), (560, 300))
        self.assertAlmostEqual(p.parameter_at(p._left), 0.0)
        self.assertAlmostEqual(p.parameter_at(p._right), 40.0)
        self.assertAlmostEqual(p.parameter_at(0.5 * (p._left + p._right)), 20.0)
        self.assertIsNone(p.parameter_at(p._right + 5))

    def test_make_sweep_refuses_what_it_cannot_keep(self):
        doc = FreeCAD.newDocument("SweepRefused")
        try:
            a = doc.addObject("Part::Box", "A")
            b = doc.addObject("Part::Box", "B")
            b.Placement.Base = V(5, 0, 0)
            doc.recompute()
            path = Motion.path([FreeCAD.Placement(), FreeCAD.Placement(V(1, 0, 0), FreeCAD.Rotation())])
            with self.assertRaisesRegex(ValueError, "path"):
                clearance.make_sweep(a, b, path)
            with self.assertRaisesRegex(ValueError, "against itself"):
                clearance.make_sweep(a, a, Motion.translation((1, 0, 0), 0, 1))
            self.assertEqual([o.Name for o in doc.Objects], ["A", "B"])
        finally:
            FreeCAD.closeDocument(doc.Name)


class SweepCommandTest(unittest.TestCase):
    """clearance-check --sweep, as a CI pipeline runs it."""

    def run_check(self, *args):
        python = sys.executable if os.path.basename(sys.executable).startswith("python") else "/usr/bin/python3"
        p = subprocess.run([python, "-m", "clearance.cli", *args], capture_output=True, text=True, timeout=600)
        return p.returncode, p.stdout, p.stderr

    def test_a_bar_turned_past_one_pin_and_into_another(self):
        with tempfile.TemporaryDirectory() as tmp:
            bar, pins = os.path.join(tmp, "bar.brep"), os.path.join(tmp, "pins.step")
            Part.makeBox(40, 2, 2, V(10, -1, -1)).exportBrep(bar)
            Part.Compound([Part.makeCylinder(3, 10, V(50, 20, -5)), Part.makeCylinder(3, 10, V(30, 20, -5))]).exportStep(pins)
            code, out, err = self.run_check(bar, pins, "--sweep", "bar.brep", "--rotate", "0,0,0:0,0,1:0:90", "--json",
                                            "--all-distances")
            self.assertEqual(code, 1, err)  # the second pin is hit
            rows = {r["fixed"].rsplit("/", 1)[-1]: r for r in json.loads(out)["pairs"]}
            near = rows["Solid1"]
            truth = math.hypot(50, 20) - math.hypot(50, 1) - 3
            self.assertLessEqual(near["lower"], truth + 1e-9)
            self.assertGreaterEqual(near["upper"], truth - 1e-9)
            self.assertEqual(near["status"], "clear")
            self.assertIsNone(near["first_below"])
            self.assertGreater(len(near["profile"]), 10)
            hit = rows["Solid2"]
            self.assertEqual(hit["status"], "interference")
            lo, hi = hit["first_below"]
            self.assertLess(lo, hi)
            self.assertFalse(hit["passes"])
            # Without --all-distances a pair certified above the minimum clearance all along
            # is decided there, not measured further.
            code, out, err = self.run_check(bar, pins, "--sweep", "bar.brep", "--rotate", "0,0,0:0,0,1:0:90", "--json",
                                            "--min-clearance", "0.5")
            self.assertEqual(code, 1, err)
            rows = {r["fixed"].rsplit("/", 1)[-1]: r for r in json.loads(out)["pairs"]}
            self.assertEqual(rows["Solid1"]["stop_reason"], "decided")
            self.assertTrue(rows["Solid1"]["passes"])
            self.assertGreaterEqual(rows["Solid1"]["lower"], 0.5 - rows["Solid1"]["tolerance"])
            self.assertLessEqual(rows["Solid1"]["lower"], truth + 1e-9)
            self.assertFalse(rows["Solid2"]["passes"])
            # the table, and the same sweep through keyframes: half way round, in two steps
            frames = os.path.join(tmp, "frames.json")
            with open(frames, "w") as f:
                json.dump([{"angle": 0}, {"axis": [0, 0, 1], "angle": 10}, {"axis": [0, 0, 1], "angle": 20}], f)
            code, out, err = self.run_check(bar, pins, "--sweep", "bar.brep", "--path", frames, "--exclude", "Solid2")
            self.assertEqual(code, 0, err + out)
            self.assertIn("clear", out)
            self.assertIn("never", out)
            code, _, err = self.run_check(bar, pins, "--sweep", "bar.brep", "--rotate", "0,0,0:0,0:0:90")
            self.assertEqual(code, 2)
            self.assertIn("the axis: expected 3 numbers", err)
            code, _, err = self.run_check(bar, pins, "--sweep", "nothing", "--rotate", "0,0,0:0,0,1:0:90")
            self.assertEqual(code, 2)
            self.assertIn("names 0 parts", err)
            code, _, err = self.run_check(bar, pins, "--rotate", "0,0,0:0,0,1:0:90")  # a motion, but no part to move
            self.assertEqual(code, 2)
            self.assertIn("--sweep", err)


if __name__ == "__main__":
    unittest.main()
