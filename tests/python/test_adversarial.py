"""Adversarial geometry (headless): the certificate must hold where conversions
approximate, trims have features narrower than any sampling step, parameters
are badly scaled and coordinates are large. Each case is checked against two
oracles, OCCT's distToShape and dense samples of both shapes (points of the
faces and edges, so their closest pair is at or above the true minimum): the lower bound is at or below both, and each witness lies on the
element it names. The time limit only keeps the suite short: an interval that
stops early must hold as well as one that meets the tolerance. One case reads
AS1 from ../shared/models and skips without it."""

import math
import os
import random
import unittest

import numpy

import FreeCAD
import Part

import clearance
from documents import AS1

V = FreeCAD.Vector
TIME_LIMIT = 20.0


def samples(shape, n=32):
    """Points on the shape: a grid over each face's parameters (inside its trims),
    points along its edges, its vertices. Scale-free, unlike a mesh's deflection."""
    pts = []
    for f in shape.Faces:
        u0, u1, v0, v1 = f.ParameterRange
        for i in range(n + 1):
            for j in range(n + 1):
                u, v = u0 + (u1 - u0) * i / n, v0 + (v1 - v0) * j / n
                if f.isPartOfDomain(u, v):
                    pts.append(f.valueAt(u, v))
    for e in shape.Edges:
        if not e.Degenerated:
            pts.extend(e.discretize(Number=4 * n))
    pts.extend(v.Point for v in shape.Vertexes)
    return numpy.array([(p.x, p.y, p.z) for p in pts])


def closest_pair(a, b):
    """The smallest distance between two point sets, in chunks."""
    best = math.inf
    for i in range(0, len(a), 512):
        d = numpy.sqrt(((a[i:i + 512, None, :] - b[None, :, :]) ** 2).sum(axis=2))
        best = min(best, float(d.min()))
    return best


def distance_to_element(shape, name, p):
    """How far p lies from element `name` of shape: OCCT's extrema, or, where those
    fail to converge (badly scaled parameters), the face's own projection of p."""
    element = shape.getElement(name)
    d = element.distToShape(Part.Vertex(p))[0]
    if name.startswith("Face"):
        try:
            u, v = element.Surface.parameter(p)
            q = element.valueAt(u, v)
            # In the face's own parameters: the 3D classifier misjudges badly scaled ones.
            if element.isPartOfDomain(u, v):
                d = min(d, (q - p).Length)
        except Exception:  # a surface OCCT cannot project onto: distToShape stands
            pass
    return d


class AdversarialTest(unittest.TestCase):
    def check(self, a, b, **kw):
        """Measures a against b (shapes or a point) and checks the certificate."""
        r = clearance.distance(a, b, time_limit=TIME_LIMIT, **kw)
        shapes = [x for x in (a, b) if isinstance(x, Part.Shape)]
        size = max(s.BoundBox.DiagonalLength for s in shapes)
        magnitude = max(max(abs(s.BoundBox.XMin), abs(s.BoundBox.XMax), abs(s.BoundBox.YMin), abs(s.BoundBox.YMax),
                            abs(s.BoundBox.ZMin), abs(s.BoundBox.ZMax)) for s in shapes)
        slack = 1e-12 * (size + magnitude)
        self.assertLessEqual(0.0, r.lower, r)
        self.assertLessEqual(r.lower, r.upper + slack, r)
        self.assertAlmostEqual((r.point1 - r.point2).Length, r.upper, delta=slack + 1e-12 * r.upper)
        oracle = a.distToShape(b)[0] if len(shapes) == 2 else shapes[0].distToShape(Part.Vertex(a if isinstance(a, V) else b))[0]
        self.assertLessEqual(r.lower, oracle + slack, f"{r}: above OCCT's {oracle}")
        if len(shapes) == 2:
            pts = [samples(s) for s in (a, b)]
        else:
            p = a if isinstance(a, V) else b
            pts = [samples(shapes[0], 64), numpy.array([(p.x, p.y, p.z)])]
        sampled = closest_pair(*pts)
        self.assertLessEqual(r.lower, sampled + slack, f"{r}: above the samples' {sampled}")
        # The witnesses lie on the elements they name (within rounding of their coordinates).
        on = 1e-3 * r.tolerance + 1e-12 * (size + magnitude)
        for shape, element, point in ((a, r.element1, r.point1), (b, r.element2, r.point2)):
            if isinstance(shape, Part.Shape):
                self.assertIsNotNone(element, r)
                self.assertLessEqual(distance_to_element(shape, element, point), on, f"{r}: witness off {element}")
        # Before the move onto the shape, a witness of the model lies within the
        # approximation's allowance or a trim polyline's deviation: a small multiple of the tolerance.
        self.assertLessEqual(max(r.witness_offsets), 10 * r.tolerance, r)
        return r, oracle, sampled


class ConversionsTest(AdversarialTest):
    """Surfaces with no exact NURBS form, or no law between the NURBS's parameters and theirs."""

    def bspline(self, mults=(4, 4), amplitude=1.5):
        n = sum(mults) - 4
        poles = [[V(i, j, (amplitude if i == n // 2 else 0) + 0.2 * math.sin(j)) for j in range(4)] for i in range(n)]
        s = Part.BSplineSurface()
        s.buildFromPolesMultsKnots(poles, list(mults), [4, 4], list(range(len(mults))), [0, 1], False, False, 3, 3)
        return s

    def test_offsets_of_bsplines(self):
        for mults in ((4, 4), (4, 1, 4), (4, 2, 4)):  # C-infinity, C2 and C1 (its offset has a curvature crease)
            for d in (0.5, -0.8):
                with self.subTest(mults=mults, offset=d):
                    face = Part.OffsetSurface(self.bspline(mults), d).toShape()
                    bb = face.BoundBox
                    r, _, _ = self.check(V(bb.Center.x + 0.3, bb.Center.y, bb.ZMax + 0.25), face)
                    self.assertTrue(r.tolerance_reached, r)
                    self.assertTrue(any("approximated" in w for w in r.warnings), r.warnings)
                    self.check(face, Part.makeSphere(0.4, V(bb.Center.x + 0.3, bb.Center.y, bb.ZMax + 0.5)))

    def test_offsets_of_elementary_surfaces(self):
        for name, surface in (("cylinder", Part.Cylinder()), ("sphere", Part.Sphere()), ("cone", Part.Cone())):
            with self.subTest(name):
                face = Part.OffsetSurface(surface, 0.3).toShape(0.2, 2.5, 0.1, 0.9)
                bb = face.BoundBox
                r, _, _ = self.check(face, Part.makeBox(0.5, 0.5, 0.5, V(bb.XMax + 0.2, bb.Center.y, bb.Center.z)))
                self.assertEqual(r.warnings, [], "an offset of an elementary surface is elementary: exact")

    def curves(self):
        h = Part.Hyperbola()
        h.MajorRadius, h.MinorRadius = 3, 2
        p = Part.Parabola()
        p.Focal = 1.5
        bezier = Part.BezierCurve()
        bezier.setPoles([V(0, 0, 0), V(2, 3, 0), V(4, -2, 0), V(6, 1, 0)])
        bs = Part.BSplineCurve([V(0, 0, 0), V(3, 2, 0), V(6, -1, 0), V(9, 1, 0)])
        return {
            "line": Part.makeLine(V(0, 0, 0), V(6, 2, 0)),
            "circle arc": Part.Edge(Part.Circle(V(0, 0, 0), V(0, 0, 1), 4), 0.3, 2.5),
            "ellipse arc": Part.Edge(Part.Ellipse(V(0, 0, 0), 5, 2), 0.4, 2.8),
            "hyperbola": Part.Edge(h, -1.5, 1.3),
            "parabola": Part.Edge(p, -3, 2.5),
            "bezier": bezier.toShape(),
            "bspline": bs.toShape(),
            "offset curve": Part.Edge(Part.OffsetCurve(bs, 0.5, V(0, 0, 1))),
        }

    def test_extrusions_of_every_curve(self):
        for name, edge in self.curves().items():
            with self.subTest(name):
                face = edge.extrude(V(0, 0.4, 5))
                bb = face.BoundBox
                mid = edge.valueAt(0.5 * (edge.FirstParameter + edge.LastParameter))
                self.check(face, Part.makeSphere(0.3, mid + V(0.2, 0.7, 2.5)))
                self.check(face, Part.makeBox(1, 1, 1, V(bb.XMax + 0.15, bb.YMin, bb.ZMin + 1)))

    def test_revolutions_of_every_curve(self):
        for name, edge in self.curves().items():
            with self.subTest(name):
                moved = edge.copy()
                moved.translate(V(12, 0, 0))  # clear of the axis
                face = moved.revolve(V(0, 0, 0), V(0, 1, 0), 250)
                bb = face.BoundBox
                self.check(face, Part.makeSphere(0.5, V(bb.XMax + 0.9, bb.Center.y, bb.Center.z)))

    def test_hyperbola_with_a_hole(self):
        """No affine or circular law maps a hyperbola's NURBS parameter onto its own:
        its hole (in the original parameters) used to land elsewhere on ours."""
        h = Part.Hyperbola()
        h.MajorRadius, h.MinorRadius = 3, 2
        face = Part.Edge(h, -1.5, 1.5).extrude(V(0, 0, 10)).cut(Part.makeCylinder(1, 20, V(-5, 0, 5), V(1, 0, 0)))
        r, oracle, _ = self.check(V(2.5, 0, 5), face)
        self.assertAlmostEqual(r.upper, oracle, delta=r.tolerance + 1e-9)
        # The point lies on the drill's axis: the minimum is all along the hole's rim, where
        # the sweep runs about 2 per unit of its parameter. Trims within 1e-6 of the
        # parameter box alone stray 1.5e-5 there, over the query's tolerance (1.4e-5).
        self.assertTrue(r.tolerance_reached, r)

    def test_uneven_rational_weights(self):
        s = Part.BSplineSurface()
        poles = [[V(i, j, 0.3 * ((i + j) % 3)) for j in range(4)] for i in range(4)]
        weights = [[[0.05, 1, 20, 2][(i + 2 * j) % 4] for j in range(4)] for i in range(4)]
        s.buildFromPolesMultsKnots(poles, [4, 4], [4, 4], [0, 1], [0, 1], False, False, 3, 3, weights)
        r, _, _ = self.check(V(1.5, 1.5, 2), s.toShape())
        self.assertTrue(r.tolerance_reached, r)
        # Against a ball the four pieces a span left K so loose that nothing pruned: the
        # traversal went to its pair cap with [0, 1.24]. The pieces grow with the weights'
        # spread (nurbs/derivative_bounds.cpp).
        r, _, _ = self.check(Part.makeSphere(0.4, V(1.5, 1.5, 2)), s.toShape())
        self.assertTrue(r.tolerance_reached, r)

    def test_crease_at_a_c0_knot(self):
        poles = [[V(i, j, (1.5 if i == 3 else 0) + 0.2 * math.sin(j)) for j in range(4)] for i in range(7)]
        s = Part.BSplineSurface()
        s.buildFromPolesMultsKnots(poles, [4, 3, 4], [4, 4], [0, 1, 2], [0, 1], False, False, 3, 3)
        face = s.toShape()
        r, _, _ = self.check(V(3.1, 1.5, 1.9), face)
        self.assertTrue(r.tolerance_reached, r)
        self.check(face, Part.makeSphere(0.3, V(3.4, 1.4, 2.1)))

    def test_knot_ranges_of_any_scale(self):
        """The same B-spline face with u knots over [0, 1], [0, 1e3] and [0, 1e5]: one answer."""
        results = []
        for scale in (1.0, 1e3, 1e5):
            poles = [[V(i, j, 0.8 * math.sin(i) * math.cos(j)) for j in range(5)] for i in range(5)]
            s = Part.BSplineSurface()
            s.buildFromPolesMultsKnots(poles, [4, 1, 4], [4, 1, 4], [0, 0.5 * scale, scale], [0, 0.5, 1], False, False, 3, 3)
            with self.subTest(scale=scale):
                r, _, _ = self.check(V(2.2, 1.7, 1.5), s.toShape())
                self.assertTrue(r.tolerance_reached, r)
                results.append(r)
                self.check(s.toShape(), Part.makeSphere(0.5, V(2.5, 2.1, 1.4)))
        for r in results[1:]:
            self.assertAlmostEqual(r.upper, results[0].upper, delta=2 * r.tolerance)


class TrimsTest(AdversarialTest):
    """Trim features narrower than any sampling step, and periodic seams."""

    def spike_face(self, width, degree1=True):
        if degree1:  # the spike lives in 2e-5 of the edge's parameter range: uniform probes skip it
            c = Part.BSplineCurve()
            c.buildFromPolesMultsKnots([V(10, 10, 0), V(5 + width, 10, 0), V(5, 30, 0), V(5 - width, 10, 0), V(0, 10, 0)],
                                       [2, 1, 1, 1, 2], [0, 0.5, 0.50001, 0.50002, 1], False, 1)
            top = c.toShape()
        else:
            top = Part.makePolygon([V(10, 10, 0), V(5 + width, 10, 0), V(5, 30, 0), V(5 - width, 10, 0), V(0, 10, 0)])
        return Part.Face(Part.Wire([Part.makeLine(V(0, 0, 0), V(10, 0, 0)), Part.makeLine(V(10, 0, 0), V(10, 10, 0)),
                                    top, Part.makeLine(V(0, 10, 0), V(0, 0, 0))]))

    def test_thin_spikes(self):
        for width in (1e-2, 1e-4):
            for degree1 in (True, False):
                with self.subTest(width=width, bspline=degree1):
                    face = self.spike_face(width, degree1)
                    r, _, _ = self.check(V(5, 30.5, 0), face)
                    self.assertLess(r.lower, 0.5 + 1e-9, r)
                    r, _, _ = self.check(face, Part.makeBox(4, 4, 4, V(3, 30.5, -2)))
                    self.assertLess(r.lower, 0.5 + 1e-9, r)

    def test_sliver(self):
        """A face 1e-4 wide and 20 long, reaching toward the point."""
        sliver = Part.Face(Part.makePolygon([V(0, 0, 0), V(20, 0, 0), V(20, 1e-4, 0), V(0, 1e-4, 0), V(0, 0, 0)]))
        plate = Part.Face(Part.makePolygon([V(-5, -5, 0), V(0, -5, 0), V(0, 5, 0), V(-5, 5, 0), V(-5, -5, 0)]))
        shape = plate.fuse(sliver)
        r, _, _ = self.check(V(20.3, 0, 0.1), shape)
        self.assertLess(r.lower, math.hypot(0.3, 0.1) + 1e-9)

    @unittest.skipUnless(os.path.isfile(AS1), "needs ../shared/models (AS1)")
    def test_holed_plates_apart(self):
        """Issue 30: AS1's l-bracket lifted 7 above its plate. Both have holes (walls as
        B-splines: no elementary surface to bound them whole) whose rims face each other
        7 apart all round, and cell by cell the gap closed only linearly: it stopped at
        the pair cap with [6.99963, 7]. The faces' control nets' boxes bound every such
        face pair at once."""
        solids = Part.read(AS1).Solids
        plate, bracket = solids[10], solids[9].copy()
        bracket.translate(V(0, 0, 7))
        r, oracle, _ = self.check(bracket, plate)
        self.assertEqual(r.stop_reason, "tolerance met", r)
        self.assertAlmostEqual(r.upper, 7.0, delta=r.tolerance)
        self.assertLessEqual(r.lower, oracle)

    def test_periodic_seams(self):
        cyl = Part.makeCylinder(2, 5)  # the seam lies at u = 0, along +x
        self.check(cyl, Part.makeBox(1, 1, 1, V(2.4, -0.5, 2)))
        sphere = Part.makeSphere(2)
        self.check(sphere, Part.makeBox(1, 1, 1, V(2.3, -0.5, -0.5)))
        torus = Part.makeTorus(4, 1)
        self.check(torus, Part.makeSphere(0.5, V(5.8, 0, 0)))


def scale_matrix(scale):
    m = FreeCAD.Matrix()
    m.scale(scale, scale, scale)
    return m


class ScaleTest(AdversarialTest):
    """Shapes far from the origin, and tiny or huge shapes."""

    def pair(self):
        poles = [[V(i, j, 0.6 * math.sin(i) * math.cos(j)) for j in range(4)] for i in range(4)]
        s = Part.BSplineSurface()
        s.buildFromPolesMultsKnots(poles, [4, 4], [4, 4], [0, 1], [0, 1], False, False, 3, 3)
        return [Part.makeCylinder(1, 5), Part.makeCylinder(1, 5, V(2.01, 0.3, 0), V(0.1, 0, 1)),
                s.toShape(), Part.makeSphere(0.7, V(1.4, 1.6, 1.9))]

    def test_far_from_the_origin(self):
        for offset in (V(1e6, 1e6, 0), V(-1e6, 3e5, 1e6)):
            shapes = self.pair()
            for s in shapes:
                s.translate(offset)
            with self.subTest(offset=offset):
                r, _, _ = self.check(shapes[0], shapes[1])
                self.assertTrue(r.tolerance_reached, r)
                self.check(shapes[2], shapes[3])

    def test_holed_bspline_large_and_far(self):
        """Issue 30: a B-spline face with a hole, 3000 long or 1e4 or 1e6 from the origin, against
        spheres over it: the face classifier's tolerance was a length taken as one of (u, v),
        so a witness inside the hole passed as on the face and the upper bound fell below
        the true distance. The witnesses must lie on the trimmed face."""
        rng = random.Random(1)
        for scale, offset in ((1e3, V(0, 0, 0)), (1.0, V(1e4, 1e4, 0)), (1.0, V(1e6, -1e6, 3e5))):
            face = self.pair()[2].transformGeometry(scale_matrix(scale))
            face = face.cut(Part.makeCylinder(0.5 * scale, 4 * scale, V(1.5 * scale, 1.5 * scale, -2 * scale))).Faces[0]
            face.translate(offset)
            for k in range(4):
                centre = offset + V(scale * (1.5 + rng.uniform(-0.4, 0.4)), scale * (1.5 + rng.uniform(-0.4, 0.4)),
                                    scale * rng.uniform(0.3, 2))
                with self.subTest(scale=scale, offset=offset, k=k):
                    r, _, _ = self.check(face, Part.makeSphere(0.1 * scale, centre))
                    # Within the tolerance, or a hair over where a witness moved onto its face.
                    self.assertLessEqual(r.upper - r.lower, 2 * r.tolerance, r)

    def test_exact_conversion_far_from_the_origin(self):
        """A small sphere 1e6 from the origin converts as exactly as at it (a rational
        biquadratic): its evaluation rounds by about 1e-10 there, which once made the
        exact conversion count as inexact and the sphere an approximation of degree 9
        with a thousand poles, K of 1e5 and a useless interval."""
        near = clearance.describe(Part.makeSphere(0.1, V(1, 1, 1)))["faces"][0]
        for offset in (V(3e5, -3e5, 1e5), V(1e6, -1e6, 3e5)):
            far = clearance.describe(Part.makeSphere(0.1, offset))["faces"][0]
            with self.subTest(offset=offset):
                self.assertEqual((far["degree"], far["poles"], far["rational"]), (near["degree"], near["poles"], True))
                self.assertLess(far["conversion_deviation"], 1e-14 * offset.Length * 10)

    def test_tiny_and_huge(self):
        for scale in (1e-3, 1e4):
            shapes = [s.transformGeometry(scale_matrix(scale)) for s in self.pair()]
            with self.subTest(scale=scale):
                r, _, _ = self.check(shapes[0], shapes[1])
                self.assertTrue(r.tolerance_reached, r)
                self.check(shapes[2], shapes[3])


if __name__ == "__main__":
    unittest.main()
