"""FreeCAD 1.0's Assembly workbench, built headless as a user would: an Assembly
holding a grounded base, a post and a lever on a revolute joint, and a slider.

The analysis measures the parts and never the joints; a live Clearance object
follows when the assembly's solver moves the lever; a joint's motion is the
joint's own angle or length (the workbench's measure of it), and a sweep through
its range agrees with OCCT at fine steps. Skipped on FreeCAD 0.20 (Debian 12),
which has no Assembly workbench; tools/test.sh runs it on Debian 13 with FreeCAD 1.0.
"""

import json
import math
import os
import subprocess
import tempfile
import unittest

import FreeCAD
import Part

import clearance
from clearance import document
from clearance.freecad_versions import assembly_utilities
from clearance.shapes import motion_placement
from documents import HingeAssembly

V = FreeCAD.Vector
UTILS = assembly_utilities()


@unittest.skipIf(UTILS is None, "no Assembly workbench on this FreeCAD (0.20): run on Debian 13 with FreeCAD 1.0")
class JointsTest(unittest.TestCase):
    def setUp(self):
        self.doc = FreeCAD.newDocument("Joints")
        self.h = HingeAssembly(self.doc)
        self.asm, self.base, self.post, self.lever, self.hinge = (
            self.h.asm, self.h.base, self.h.post, self.h.lever, self.h.hinge)

    def tearDown(self):
        FreeCAD.closeDocument(self.doc.Name)

    def occt(self, a, b):
        return a.Shape.distToShape(b.Shape)[0]  # both in the assembly's frame

    def in_assembly(self, m):
        """A motion's matrix (global) as a placement in the assembly's frame, where its
        parts' Placement and Shape are."""
        a = self.asm.Placement
        return a.inverse().multiply(motion_placement(m)).multiply(a)

    def test_parts_are_the_solids_never_the_joints(self):
        names = sorted(p.name for p in document.parts(self.doc))
        self.assertEqual(names, ["Assembly/Base", "Assembly/Lever", "Assembly/Post"])
        self.assertTrue(clearance.assembly.is_assembly(self.asm))
        self.assertTrue(clearance.assembly.is_joint(self.hinge))
        self.assertFalse(clearance.assembly.is_joint(self.lever))
        # The lever hangs 2 mm above the base, where the solver put it.
        self.assertAlmostEqual(self.occt(self.lever, self.base), 2.0, delta=1e-7)

    def test_analysis_of_an_assembly(self):
        results = clearance.analyze([self.asm], minimum_clearance=1.0)
        self.assertEqual(len(results), 3)
        by = {frozenset((p.object1.name, p.object2.name)): p.result for p in results}
        lever, base, post = (getattr(self, n) for n in ("lever", "base", "post"))
        for (a, b) in ((lever, base), (lever, post), (base, post)):
            r = by[frozenset((f"Assembly/{a.Label}", f"Assembly/{b.Label}"))]
            d = self.occt(a, b)
            self.assertLessEqual(r.lower, d + 1e-7, (a.Label, b.Label))
            self.assertGreaterEqual(r.upper, d - 1e-4, (a.Label, b.Label))
        # Boxes 2 apart decide the lever and the base clear at 1 mm; measured, they are 2 apart.
        self.assertGreaterEqual(by[frozenset(("Assembly/Lever", "Assembly/Base"))].lower, 1.0)
        measured = clearance.analyze([self.asm], minimum_clearance=1.0, all_distances=True)
        lever = [p.result for p in measured if {p.object1.name, p.object2.name} == {"Assembly/Lever", "Assembly/Base"}]
        self.assertAlmostEqual(lever[0].upper, 2.0, delta=1e-4)
        self.assertLessEqual(lever[0].lower, 2.0 + 1e-7)

    def test_the_live_object_follows_the_solver(self):
        fp = clearance.make_clearance(self.lever, self.base)
        self.doc.recompute()
        self.assertAlmostEqual(fp.Upper, 2.0, delta=1e-4)
        # A user lifts the joint's first connector: the solver moves the lever, the object follows.
        self.hinge.Offset1 = FreeCAD.Placement(V(0, 0, 7), FreeCAD.Rotation())
        self.asm.solve()
        self.doc.recompute()
        self.assertAlmostEqual(self.occt(self.lever, self.base), 7.0, delta=1e-6)
        self.assertLessEqual(fp.Lower, 7.0 + 1e-7)
        self.assertGreaterEqual(fp.Upper, 7.0 - 1e-4)
        self.assertAlmostEqual(fp.Upper, 7.0, delta=1e-3)

    def test_a_revolute_joints_motion_is_its_angle(self):
        self.hinge.EnableAngleMin, self.hinge.AngleMin = True, -60.0
        self.hinge.EnableAngleMax, self.hinge.AngleMax = True, 120.0
        jm = clearance.joint_motion(self.hinge)
        self.assertIs(jm.moving, self.lever)  # the base is grounded
        self.assertIs(jm.fixed, self.base)
        self.assertEqual((jm.motion.start, jm.motion.end, jm.motion.unit), (-60.0, 120.0, "degrees"))
        here = FreeCAD.Placement(self.lever.Placement)
        for t in (-60.0, -10.0, 0.0, 35.0, 120.0):
            self.lever.Placement = self.in_assembly(jm.motion.matrix(t)).multiply(here)
            self.assertAlmostEqual(math.degrees(UTILS.getJointXYAngle(self.hinge)), t, delta=1e-6)
            moved = FreeCAD.Placement(self.lever.Placement)
            self.asm.solve()  # the joint holds there: the solver leaves the lever where it is
            self.assertTrue(moved.isSame(self.lever.Placement, 1e-5), t)
            self.lever.Placement = here
        # Unlimited: a full turn.
        self.hinge.EnableAngleMin = self.hinge.EnableAngleMax = False
        full = clearance.joint_motion(self.hinge).motion
        self.assertEqual((full.start, full.end), (-180.0, 180.0))
        with self.assertRaises(clearance.InputError):
            clearance.joint_motion(self.hinge, along="translation")  # a revolute joint does not slide
        with self.assertRaises(clearance.InputError):
            clearance.joint_motion(self.lever)  # not a joint

    def test_a_sweep_through_the_joints_range_matches_occt(self):
        self.hinge.EnableAngleMin, self.hinge.AngleMin = True, -30.0
        self.hinge.EnableAngleMax, self.hinge.AngleMax = True, 90.0
        jm = clearance.joint_motion(self.hinge)
        s = clearance.sweep(jm.moving, self.post, jm.motion, relative_tolerance=1e-5)
        self.assertTrue(s.tolerance_reached, s)
        here = FreeCAD.Placement(self.lever.Placement)
        steps = []
        for k in range(0, 241):  # every half degree
            t = -30.0 + 0.5 * k
            moved = Part.Shape(self.lever.Shape)
            moved.Placement = self.in_assembly(jm.motion.matrix(t)).multiply(here)
            steps.append((moved.distToShape(self.post.Shape)[0], t))
        occt, at = min(steps)
        # The certified minimum is at or below every configuration OCCT measured, and
        # its upper bound is a configuration's distance: within what half a degree moves.
        self.assertLessEqual(s.lower, occt + 1e-7)
        bb = self.lever.Shape.BoundBox
        speed = jm.motion.speed((bb.XMin, bb.YMin, bb.ZMin, bb.XMax, bb.YMax, bb.ZMax))
        self.assertGreaterEqual(s.upper, occt - speed * 0.25 - 1e-6)
        self.assertLess(abs(s.at - at), 1.0, (s.at, at))
        self.assertLess(s.lower, 2.0)  # the lever's tip passes the post, 42 - 40.2 from it
        self.assertTrue(self.lever.Placement.isSame(here, 1e-12))  # the document is left as it was

    def test_a_sweep_object_on_the_joint(self):
        """make_sweep keeps the joint: its range is the joint's angle, so turning the
        lever by hand leaves the answer where it was (in the joint's terms), and the
        sweep recomputes when the lever moves."""
        self.hinge.EnableAngleMin, self.hinge.AngleMin = True, -30.0
        self.hinge.EnableAngleMax, self.hinge.AngleMax = True, 90.0
        jm = clearance.joint_motion(self.hinge)
        fp = clearance.make_sweep(jm.moving, self.post, jm)
        self.assertIs(fp.Joint, self.hinge)
        self.assertEqual((fp.Start, fp.End, fp.MotionKind), (-30.0, 90.0, "Rotation"))
        self.assertEqual(fp.Status, "clear")
        self.assertLessEqual(fp.Lower.Value, 1.8011)  # OCCT's minimum at 2-degree steps: 1.80101 at -6
        self.assertGreater(fp.Lower.Value, 1.78)  # within the default tolerance, 1e-4 of the size
        before = (fp.Lower.Value, fp.At)
        here = FreeCAD.Placement(self.lever.Placement)
        self.lever.Placement = self.in_assembly(jm.motion.matrix(40.0)).multiply(here)  # the joint at 40 degrees
        self.assertIn("Touched", fp.State)  # followed
        self.doc.recompute()
        self.assertAlmostEqual(fp.Lower.Value, before[0], delta=0.01)
        self.assertAlmostEqual(fp.At, before[1], delta=2.0)
        self.lever.Placement = here

    def test_slider_and_cylindrical_joints(self):
        slide = self.h.box("Slide", (6, 6, 6), V(0, 40, 0))
        self.doc.recompute()
        slider = self.h.joint("Slider", "Slider", (self.base, "Face4", (0, 20, 0)), (slide, "Face3", (0, 0, 0)))
        self.doc.recompute()
        with self.assertRaises(clearance.InputError):
            clearance.joint_motion(slider)  # an unlimited slide has no range of its own
        slider.EnableLengthMin, slider.LengthMin = True, 3.0
        slider.EnableLengthMax, slider.LengthMax = True, 25.0
        jm = clearance.joint_motion(slider)
        self.assertIs(jm.moving, slide)
        self.assertEqual((jm.motion.kind, jm.motion.unit), ("translation", "mm"))
        here = FreeCAD.Placement(slide.Placement)
        for t in (3.0, 10.0, 25.0):
            slide.Placement = self.in_assembly(jm.motion.matrix(t)).multiply(here)
            self.assertAlmostEqual(UTILS.getJointDistance(slider), t, delta=1e-6)
        slide.Placement = here
        s = clearance.sweep(jm.moving, self.base, jm.motion, relative_tolerance=1e-5)
        self.assertAlmostEqual(s.upper, 3.0, delta=1e-3)  # nearest at the lower limit
        self.assertLessEqual(s.lower, 3.0 + 1e-7)
        self.hinge.JointType = "Cylindrical"
        self.assertEqual(clearance.joint_motion(self.hinge).motion.kind, "rotation")
        self.assertEqual(clearance.joint_motion(self.hinge, along="translation", start=0, end=5).motion.kind,
                         "translation")

    def test_the_cli_on_a_saved_assembly(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "hinge.FCStd")
            self.doc.saveAs(path)
            # A fresh /usr/bin/python3, as the installed command runs.
            out = subprocess.run(["/usr/bin/python3", "-m", "clearance.cli", path, "--all-distances", "--json"],
                                 capture_output=True, text=True, timeout=300)
            self.assertEqual(out.returncode, 0, out.stderr)
            rows = json.loads(out.stdout)["pairs"]
            names = sorted(tuple(sorted((r["a"], r["b"]))) for r in rows)
            self.assertEqual(names, [("Assembly/Base", "Assembly/Lever"), ("Assembly/Base", "Assembly/Post"),
                                     ("Assembly/Lever", "Assembly/Post")])
            # --joint: the lever through the hinge's range (a full turn), against each other part.
            out = subprocess.run(["/usr/bin/python3", "-m", "clearance.cli", path, "--joint", "Hinge", "--json",
                                  "--all-distances", "--min-clearance", "1"], capture_output=True, text=True, timeout=300)
            self.assertIn(out.returncode, (0, 1), out.stderr)
            data = json.loads(out.stdout)
            self.assertEqual(data["moving"], "Assembly/Lever")
            rows = {r["fixed"]: r for r in data["pairs"]}
            self.assertEqual(set(rows), {"Assembly/Base", "Assembly/Post"})
            self.assertLessEqual(rows["Assembly/Base"]["lower"], 2.0 + 1e-7)  # 2 mm above it all round
            self.assertGreaterEqual(rows["Assembly/Base"]["upper"], 2.0 - 1e-7)
            self.assertLess(rows["Assembly/Post"]["lower"], 2.0)
            bad = subprocess.run(["/usr/bin/python3", "-m", "clearance.cli", path, "--joint", "Nothing"],
                                 capture_output=True, text=True, timeout=300)
            self.assertEqual(bad.returncode, 2)
            self.assertIn("the joints are: Hinge", bad.stderr)
