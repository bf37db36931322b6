"""Never "clear" when parts interfere (headless). Oracles: OCCT's Boolean common
(a volume the two share) and the exact geometry of boxes and balls. Compounds
are judged solid by solid; interference is decided from the geometry (a point
strictly inside both), never from a volume threshold; faces that could not be
converted are bounded by their boxes, so they cannot hide a contact."""

import unittest

import FreeCAD
import Part

import clearance

V = FreeCAD.Vector


class CompoundsTest(unittest.TestCase):
    def test_a_ball_inside_a_box_in_a_compound(self):
        """The compound's box is not inside the other's: only one of its solids is."""
        compound = Part.Compound([Part.makeBox(3, 3, 3, V(20, 0, 0)), Part.makeSphere(1, V(5, 5, 5)),
                                  Part.makeSphere(1, V(30, 0, 0))])
        box = Part.makeBox(10, 10, 10)
        r = clearance.distance(compound, box, overlap_volume=True)
        self.assertEqual(r.status, "containment", r)
        self.assertAlmostEqual(r.overlap_volume, compound.common(box).Volume, places=6)
        self.assertAlmostEqual(r.overlap_volume, 4 / 3 * 3.141592653589793, places=3)
        r = clearance.distance(box, compound)  # either side
        self.assertEqual(r.status, "containment", r)

    def test_every_solid_of_a_compound(self):
        plate = Part.makeBox(100, 100, 10)
        far = Part.makeBox(5, 5, 5, V(300, 0, 0))
        cases = {
            "interference": Part.makeBox(2, 2, 20, V(10, 10, 5)),   # pushed 5 mm in
            "contact": Part.makeBox(2, 2, 20, V(10, 10, 10)),       # resting on the top
            "containment": Part.makeSphere(2, V(50, 50, 5)),        # inside, apart from its faces
        }
        for status, solid in cases.items():
            with self.subTest(status):
                r = clearance.distance(Part.Compound([far, solid]), plate)
                self.assertEqual(r.status, status, r)


class InterferenceTest(unittest.TestCase):
    def test_a_thin_stud_pushed_into_a_plate(self):
        """1.25 mm^3 in common: far below tolerance x size^2 on a 100 mm plate, and interference."""
        plate = Part.makeBox(100, 100, 10)
        stud = Part.makeBox(0.5, 0.5, 20, V(50, 50, 5))
        r = clearance.distance(stud, plate, overlap_volume=True)
        self.assertEqual(r.status, "interference", r)
        self.assertAlmostEqual(r.overlap_volume, stud.common(plate).Volume, places=9)
        self.assertAlmostEqual(r.overlap_volume, 1.25, places=9)
        # A stud 1e-3 mm in, still more than the tolerance: interference; resting on it: contact.
        r = clearance.distance(Part.makeBox(0.5, 0.5, 20, V(50, 50, 10 - 1e-3)), plate)
        self.assertEqual(r.status, "interference", r)
        r = clearance.distance(Part.makeBox(0.5, 0.5, 20, V(50, 50, 10)), plate)
        self.assertEqual(r.status, "contact", r)

    def test_touching_balls_and_boxes(self):
        box = Part.makeBox(10, 10, 10)
        self.assertEqual(clearance.distance(Part.makeSphere(2, V(5, 5, 12)), box).status, "contact")
        self.assertEqual(clearance.distance(Part.makeSphere(2, V(5, 5, 11.5)), box).status, "interference")
        self.assertEqual(clearance.distance(Part.makeBox(10, 10, 10, V(10, 0, 0)), box).status, "contact")


class ConversionTest(unittest.TestCase):
    def test_a_scaled_ball_converts(self):
        """transformGeometry leaves a B-spline whose u range starts at -4.4e-15."""
        m = FreeCAD.Matrix()
        m.scale(2, 2, 2)
        ball = Part.makeSphere(1, V(7.3, 7.2, 0.4)).transformGeometry(m)
        self.assertEqual(clearance.describe(ball)["failed"], [])
        box = Part.makeBox(5, 5, 5, V(18, 12, -2))
        r = clearance.distance(ball, box)
        self.assertEqual(r.warnings, [])
        self.assertLessEqual(r.lower, ball.distToShape(box)[0] + 1e-9)
        self.assertAlmostEqual(r.upper, ball.distToShape(box)[0], delta=r.tolerance)
        for x, status in ((16.6, "contact"), (15.6, "interference")):
            r = clearance.distance(ball, Part.makeBox(5, 5, 5, V(x, 11.9, -2)))
            self.assertEqual(r.status, status, r)

    def test_a_face_left_out_cannot_hide_a_contact(self):
        """A face that cannot be converted (a zero-width strip) is bounded by its box: here
        the box touches the other part, so the result cannot be clear, nor certified."""
        strip = Part.BSplineSurface().toShape(0.5, 0.5, 0, 1)  # empty parameter domain
        moved = strip.copy()
        moved.translate(V(0, 0, 10))  # the strip: x = 0.5, y = 0 .. 1, z = 10
        ball = Part.makeSphere(1, V(30, 0, 0))
        compound = Part.Compound([ball, moved])
        self.assertEqual([f["name"] for f in clearance.describe(compound)["failed"]], ["Face2"])
        box = Part.makeBox(2, 2, 2, V(-0.5, -0.5, 9.5))  # around the strip
        r = clearance.distance(compound, box)
        self.assertNotEqual(r.status, "clear", r)
        self.assertEqual(r.lower, 0.0, r)
        self.assertFalse(r.tolerance_reached, r)
        self.assertEqual(r.stop_reason, "faces left out")
        self.assertTrue(any("Face2 could not be converted" in w for w in r.warnings), r.warnings)
        # Far from the strip, its box does not matter: certified, and clear.
        r = clearance.distance(compound, Part.makeBox(2, 2, 2, V(33, -1, -1)))
        self.assertEqual(r.status, "clear", r)
        self.assertTrue(r.tolerance_reached, r)
        self.assertAlmostEqual(r.upper, 2.0, delta=r.tolerance)


if __name__ == "__main__":
    unittest.main()
