// The trim polylines' deviation is proven, not sampled: ChordBound's bound holds
// against dense samples of every pcurve type over random intervals, in (u, v) and
// through the half-angle and hyperbolic maps in (s, t); and a trim feature narrower
// than any sampling step (a spike in 2e-5 of its edge's parameter range) is in
// the polyline.
#include <BRepTools.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_BezierCurve.hxx>
#include <Geom2d_Circle.hxx>
#include <Geom2d_Ellipse.hxx>
#include <Geom2d_Hyperbola.hxx>
#include <Geom2d_Line.hxx>
#include <Geom2d_OffsetCurve.hxx>
#include <Geom2d_Parabola.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt2d.hxx>
#include <TopoDS.hxx>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "brep/chord_bound.h"
#include "brep/model_from_shape.h"
#include "models.h"

namespace clearance::test {

namespace {

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double f = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  f = std::clamp(f, 0.0, 1.0);
  return std::hypot(p.x - a.x - f * dx, p.y - a.y - f * dy);
}

struct Curve {
  const char* name;
  Handle(Geom2d_Curve) c;
  double first, last;
};

std::vector<Curve> curves() {
  const gp_Ax22d frame(gp_Pnt2d(0.3, -0.2), gp_Dir2d(1, 0.4));
  TColgp_Array1OfPnt2d p(1, 6);
  TColStd_Array1OfReal w(1, 6);
  for (int i = 1; i <= 6; ++i) { p(i) = gp_Pnt2d(i, std::sin(2.0 * i)); w(i) = 0.3 + 0.5 * (i % 3); }
  TColStd_Array1OfReal k(1, 3);
  TColStd_Array1OfInteger m(1, 3);
  k(1) = 0; k(2) = 0.3; k(3) = 1; m(1) = 4; m(2) = 2; m(3) = 4;
  Handle(Geom2d_BSplineCurve) spline = new Geom2d_BSplineCurve(p, k, m, 3);
  Handle(Geom2d_BSplineCurve) rational = new Geom2d_BSplineCurve(p, w, k, m, 3);
  TColgp_Array1OfPnt2d q(1, 4);
  for (int i = 1; i <= 4; ++i) q(i) = gp_Pnt2d(i * 0.7, (i % 2) * 1.3);
  return {{"line", new Geom2d_Line(gp_Pnt2d(0.1, 0.2), gp_Dir2d(1, 2)), -1, 2},
          {"circle", new Geom2d_Circle(frame, 1.7), 0.2, 5.9},
          {"ellipse", new Geom2d_Ellipse(frame, 2.5, 0.9), -1, 4},
          {"hyperbola", new Geom2d_Hyperbola(frame, 1.5, 0.8), -1.8, 1.4},
          {"parabola", new Geom2d_Parabola(frame, 0.6), -2, 3},
          {"bspline", spline, 0, 1},
          {"rational bspline", rational, 0.1, 0.95},
          {"bezier", new Geom2d_BezierCurve(q), 0, 1},
          {"offset", new Geom2d_OffsetCurve(spline, 0.2), 0, 1}};
}

}  // namespace

TEST(ChordBounds, HoldOnEveryCurveTypeAndMap) {
  std::mt19937 rng(7);
  // Maps: the identity, half-angle spans (circular directions: arcs of at most a
  // quarter turn, as OCCT converts them, over the curves' whole range), a hyperbolic one.
  ParamMap1D arcs;
  for (int k = 0; k < 8; ++k) arcs.spans.push_back({-4 + 1.5 * k, -2.5 + 1.5 * k, -4 + 1.5 * k, -2.5 + 1.5 * k, ParamLaw::half_angle});
  const std::vector<ParamMap> maps = {ParamMap{}, ParamMap{arcs, ParamMap1D{}}, ParamMap{ParamMap1D{}, arcs},
                                      ParamMap{ParamMap1D{}, ParamMap1D{{{-4, 4, -4, 4, ParamLaw::hyperbolic}}}}};
  int checked = 0;
  for (const Curve& c : curves()) {
    const brep::ChordBound bound(c.c, c.first, c.last);
    for (int trial = 0; trial < 40; ++trial) {
      std::uniform_real_distribution<double> r(c.first, c.last);
      double ta = r(rng), tb = r(rng);
      if (ta > tb) std::swap(ta, tb);
      // Segments never straddle a knot: cut the interval at the first break inside it.
      for (double k : bound.breaks())
        if (k > ta && k < tb) { tb = k; break; }
      if (!(tb > ta)) continue;
      Vec2 lo, hi;
      const double dev = bound.uv(ta, tb, lo, hi);
      const gp_Pnt2d A = c.c->Value(ta), B = c.c->Value(tb);
      for (const ParamMap& map : maps) {
        const double dev_st = bound.st(ta, tb, map);
        const Vec2 As = map.from_original({A.X(), A.Y()}), Bs = map.from_original({B.X(), B.Y()});
        for (int k = 0; k <= 200; ++k) {
          const gp_Pnt2d x = c.c->Value(ta + (tb - ta) * k / 200);
          const double slack = 1e-12 * (1 + std::fabs(x.X()) + std::fabs(x.Y()));
          ASSERT_LE(segment_distance({x.X(), x.Y()}, {A.X(), A.Y()}, {B.X(), B.Y()}), dev + slack) << c.name;
          ASSERT_TRUE(x.X() >= lo.x - slack && x.X() <= hi.x + slack && x.Y() >= lo.y - slack && x.Y() <= hi.y + slack) << c.name;
          const Vec2 xs = map.from_original({x.X(), x.Y()});
          ASSERT_LE(segment_distance(xs, As, Bs), dev_st + 1e-11 * (1 + std::fabs(xs.x) + std::fabs(xs.y)))
              << c.name << " through a map";
          ++checked;
        }
      }
    }
    EXPECT_EQ(bound.proven(), std::string(c.name) != "offset") << c.name;
  }
  EXPECT_GT(checked, 50000);
}

TEST(ChordBounds, BSplineSegmentsStartAtKnots) {
  const Curve spline = curves()[5];
  const brep::ChordBound bound(spline.c, spline.first, spline.last);
  ASSERT_EQ(bound.breaks().size(), 3u);  // 0, the knot 0.3, 1
  EXPECT_EQ(bound.breaks()[1], 0.3);
}

TEST(ChordBounds, AThinSpikeIsInThePolyline) {
  // plane_with_spike: the spike's tip (5, 30) lives in 2e-5 of its edge's parameter
  // range, between any two of 16 uniform samples; the polyline must reach it.
  for (const NamedShape& s : generated_shapes()) {
    if (s.name != "plane_with_spike") continue;
    const Model m = brep::model_from_shape(s.shape);
    ASSERT_EQ(m.faces.size(), 1u);
    double top = -INFINITY;  // in 3D: the plane's own (u, v) is another frame
    for (const TrimLoop& l : m.faces[0].loops)
      for (const Vec2& p : l.points) top = std::max(top, evaluate(m.faces[0].surface, p.x, p.y).y);
    EXPECT_NEAR(top, 30.0, 1e-9);
    return;
  }
  FAIL() << "plane_with_spike is missing from the generated shapes";
}

}  // namespace clearance::test
