"""Bad input, degenerate geometry and scale (headless): each case ends in a
certified result (checked against the exact answer) or a specific error."""

import os
import tempfile
import unittest

import FreeCAD
import Part

import clearance

V = FreeCAD.Vector
HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.environ.get("CLEARANCE_TEST_DATA") or os.path.join(HERE, "..", "data")


class BadInputTest(unittest.TestCase):
    def setUp(self):
        self.box = Part.makeBox(10, 10, 10)

    def certified(self, r, exact):
        self.assertLessEqual(r.lower, exact + 1e-9 * max(1.0, exact))
        self.assertGreaterEqual(r.upper, exact - 1e-9 * max(1.0, exact))
        self.assertAlmostEqual((r.point1 - r.point2).Length, r.upper, delta=1e-9 * max(1.0, r.upper))

    def box_distance(self, p):
        """Exact distance from point p to self.box, [0, 10]^3."""
        d = [max(0.0, -c, c - 10.0) for c in (p.x, p.y, p.z)]
        return (d[0] ** 2 + d[1] ** 2 + d[2] ** 2) ** 0.5

    def test_shapes_without_faces(self):
        with self.assertRaisesRegex(clearance.InputError, "empty"):
            clearance.distance(Part.Shape(), self.box)
        with self.assertRaisesRegex(clearance.InputError, "no faces, edges or vertices"):
            clearance.distance(Part.Compound([]), self.box)
        # A vertex is measured as its point.
        r = clearance.distance(Part.Vertex(V(3, 4, 20)), self.box)
        self.certified(r, 10.0)
        self.assertEqual((r.element1, r.element2), (None, "Face6"))

    def test_wires_and_edges(self):
        """Edges no face uses are measured as the curves they are. Oracle: the exact
        distance to the box at 20001 points along each edge, which can only be at
        or above the true minimum; the witness must lie on its edge at its t."""
        hyperbola = Part.Hyperbola()
        hyperbola.MajorRadius, hyperbola.MinorRadius, hyperbola.Center = 3, 2, V(3, 4, 14)
        edges = {
            "line": Part.makeLine(V(0, 0, 20), V(5, 0, 20)),
            "polygon": Part.makePolygon([V(-4, 3, 16), V(5, -6, 13), V(14, 5, 12.5)]),
            "circle": Part.makeCircle(3, V(5, 5, 15), V(1, 1, 1)),
            "arc": Part.Edge(Part.Circle(V(5, 5, 25), V(0, 1, 0), 12), 3.5, 6.0),
            "ellipse": Part.Ellipse(V(5, 5, 17), 8, 3).toShape(),
            "bspline": Part.BSplineCurve([V(-5, -5, 14), V(0, 3, 11), V(5, 8, 16), V(12, 12, 12)]).toShape(),
            "bspline through": Part.BSplineCurve([V(-5, 5, 5), V(5, 12, 5), V(15, 5, 5)]).toShape(),
            # No parameter law maps our s to the hyperbola's t: t comes by projection.
            "hyperbola": Part.Edge(hyperbola, -1.2, 0.9),
        }
        for name, shape in edges.items():
            with self.subTest(name):
                r = clearance.distance(shape, self.box)
                sampled = min(self.box_distance(e.valueAt(e.FirstParameter + (e.LastParameter - e.FirstParameter) * i / 20000))
                              for e in shape.Edges for i in range(20001))
                self.assertTrue(r.tolerance_reached, r)
                self.assertLessEqual(r.lower, sampled + 1e-12)
                self.assertLessEqual(r.upper, sampled + r.tolerance)
                self.assertLess(self.box_distance(r.point2), 1e-9)
                self.assertLessEqual(self.box_distance(r.point1), r.upper + 1e-9)
                self.assertAlmostEqual((r.point1 - r.point2).Length, r.upper, delta=1e-9)
                self.assertRegex(r.element1, r"^(Edge|Vertex)\d+$")
                self.assertLess(shape.getElement(r.element1).distToShape(Part.Vertex(r.point1))[0], 1e-9)
                if r.element1.startswith("Edge"):
                    self.assertLess((shape.getElement(r.element1).valueAt(r.t1) - r.point1).Length, 1e-9)
                self.assertEqual(r.status, "interference" if name == "bspline through" else "clear")
        # Edge to edge, and a point to an edge: against BRepExtrema.
        circle, arc = edges["circle"], edges["arc"]
        r = clearance.distance(circle, arc)
        self.assertLessEqual(r.lower, circle.distToShape(arc)[0] + 1e-12)
        self.assertTrue(r.tolerance_reached)
        for element in (r.element1, r.element2):
            self.assertRegex(element, r"^(Edge1|Vertex[12])$")
        r = clearance.distance(V(5, 5, 30), circle)
        self.certified(r, circle.distToShape(Part.Vertex(V(5, 5, 30)))[0])
        # A degenerate edge (a sphere's pole) is the point it collapses to.
        pole = next(e for e in Part.makeSphere(2, V(5, 5, 20)).Edges if e.Degenerated)
        r = clearance.distance(pole, self.box)
        self.certified(r, self.box_distance(pole.Vertexes[0].Point))
        self.assertEqual(r.element1, "Vertex1")
        # Loose vertices in a compound: each measured as its point.
        r = clearance.distance(Part.Compound([Part.Vertex(V(1, 2, 13)), Part.Vertex(V(4, 4, 12))]), self.box)
        self.certified(r, 2.0)
        self.assertEqual(r.element1, "Vertex2")

    def test_inside_a_solid(self):
        """A shell, wire or point inside a solid is contained; one that passes into
        it interferes; one that only lies on its boundary is in contact."""
        cases = [
            (Part.makePolygon([V(2, 2, 2), V(8, 2, 2), V(8, 8, 5)]), "containment", 2.0),
            (Part.makeLine(V(5, 5, -5), V(5, 5, 15)), "interference", 0.0),
            (Part.makeLine(V(0, 0, 10), V(10, 10, 10)), "contact", 0.0),
            (Part.makePlane(4, 4, V(3, 3, 5)), "containment", 3.0),
            (Part.makePlane(20, 20, V(-5, -5, 5)), "interference", 0.0),
            (Part.makePlane(4, 4, V(3, 3, 10)), "contact", 0.0),
            (V(5, 5, 5), "containment", 5.0),
            # Loose vertices, one on the boundary and one inside: interference.
            (Part.Compound([Part.Vertex(V(5, 5, 10)), Part.Vertex(V(5, 5, 5))]), "interference", 0.0),
            (V(5, 5, 10), "contact", 0.0),
        ]
        for shape, status, exact in cases:
            with self.subTest(status=status, exact=exact):
                r = clearance.distance(shape, self.box)
                self.certified(r, exact)
                self.assertEqual(r.status, status)

    def test_open_shell_and_non_manifold_solid(self):
        shell = Part.Shell(self.box.Faces[:5])  # no top face: the sphere sees the rim
        self.certified(clearance.distance(shell, Part.makeSphere(1, V(5, 5, 15))), 50 ** 0.5 - 1)
        touching = self.box.fuse(Part.makeBox(10, 10, 10, V(10, 10, 0)))  # two boxes sharing an edge
        self.certified(clearance.distance(touching, Part.makeSphere(1, V(30, 5, 5))), 125 ** 0.5 - 1)

    def test_singular_points(self):
        self.certified(clearance.distance(Part.makeSphere(5), V(0, 0, 9)), 4.0)      # over the pole
        self.certified(clearance.distance(Part.makeCone(5, 0, 10), V(0, 0, 12)), 2.0)  # over the apex
        r = clearance.distance(Part.makeSphere(5), V(0, 0, 0))  # every point is closest: may stop at a cap
        self.certified(r, 5.0)

    def test_nan_and_infinite_numbers(self):
        for p in ((float("nan"), 0, 0), (0, float("inf"), 0)):
            with self.assertRaisesRegex(clearance.InputError, "NaN or infinite"):
                clearance.distance(self.box, p)
        with self.assertRaisesRegex(clearance.InputError, "NaN or infinite"):
            clearance.distance(self.box, self.box.copy(),
                               placement2=FreeCAD.Placement(V(float("nan"), 0, 0), FreeCAD.Rotation()))
        body = clearance.prepare(self.box)
        with self.assertRaisesRegex(clearance.InputError, "not a rigid motion"):
            body.set_placement([2, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0])  # a scaling

    def test_scales(self):
        for s in (1e5, 1e-3):
            r = clearance.distance(Part.makeBox(s, s, s), Part.makeSphere(0.1 * s, V(2 * s, 0.5 * s, 0.5 * s)))
            self.certified(r, 0.9 * s)
            self.assertTrue(r.tolerance_reached, r.stop_reason)
            self.assertLessEqual(r.upper - r.lower, 1e-6 * 3 * s)

    def test_identical_and_coincident(self):
        r = clearance.distance(self.box, self.box.copy())
        self.assertEqual((r.status, r.lower), ("interference", 0.0))
        r = clearance.distance(self.box, Part.makeBox(10, 10, 10, V(10, 0, 0)))  # one face in common
        self.assertEqual((r.status, r.lower), ("contact", 0.0))

    def test_unreadable_files(self):
        d = tempfile.mkdtemp()
        with open(os.path.join(DATA, "NIST_MBE_PMI_11.stp")) as f:
            head = f.read()[:3000]
        with open(os.path.join(d, "truncated.step"), "w") as f:
            f.write(head)
        open(os.path.join(d, "empty.brep"), "w").close()
        for name in ("truncated.step", "empty.brep"):
            with self.assertRaisesRegex(clearance.InputError, "cannot read"):
                clearance.distance(os.path.join(d, name), self.box)

    def test_degenerate_and_invalid_faces(self):
        with self.assertRaisesRegex(clearance.InputError, "no convertible faces"):
            clearance.distance(Part.Plane().toShape(0, 1, 0, 0), self.box)  # zero area
        bow = Part.Face(Part.makePolygon([V(0, 0, 20), V(10, 10, 20), V(10, 0, 20), V(0, 10, 20), V(0, 0, 20)]))
        self.assertFalse(bow.isValid())
        r = clearance.distance(bow, self.box)  # a self-intersecting face: measured as given, and said so
        self.certified(r, 10.0)
        self.assertTrue(any("BRepCheck" in w for w in r.warnings), r.warnings)
        self.assertIn("warning", repr(r))
        self.assertEqual(clearance.distance(self.box, Part.makeSphere(1, V(5, 5, 20))).warnings, [])


if __name__ == "__main__":
    unittest.main()
