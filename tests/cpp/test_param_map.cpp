// The half-angle law reproduces a rational quadratic arc's angle, and both
// laws invert exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "clearance/nurbs.h"
#include "clearance/param_map.h"

namespace clearance::test {

namespace {

// A conic arc over s in [-h, h] as one rational quadratic (end poles P[0], P[2], the
// tangents' meeting point P[1] with weight w), extruded along z as a degree 2x1 surface.
NurbsSurface conic_strip(double h, const Vec3 P[3], double w) {
  NurbsSurface s;
  s.degree_u = 2; s.degree_v = 1; s.count_u = 3; s.count_v = 2;
  s.knots_u = {-h, -h, -h, h, h, h};
  s.knots_v = {0, 0, 1, 1};
  const double W[3] = {1, w, 1};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) s.poles.push_back({W[i] * P[i].x, W[i] * P[i].y, W[i] * j, W[i]});
  s.rational = true;
  return s;
}

}  // namespace

TEST(ParamMap, HalfAngleLawIsTheArcAngle) {
  // A unit circle arc from -a to a as a rational quadratic (weights 1, cos a, 1),
  // embedded as a degree 2x1 surface with knots [-a, a] in s.
  const double a = 1.1;
  const Vec3 P[3] = {{std::cos(a), -std::sin(a), 0}, {1 / std::cos(a), 0, 0}, {std::cos(a), std::sin(a), 0}};
  const NurbsSurface s = conic_strip(a, P, std::cos(a));
  ParamMap1D map{{{-a, a, -a, a, ParamLaw::half_angle}}};
  for (int k = 0; k <= 20; ++k) {
    const double t = -a + 2 * a * k / 20;
    const Vec3 p = evaluate(s, t, 0.5);
    EXPECT_NEAR(std::atan2(p.y, p.x), map.to_original(t), 1e-14);
    EXPECT_NEAR(map.from_original(map.to_original(t)), t, 1e-13);
  }
}

TEST(ParamMap, SpansAreLocatedAndInverted) {
  ParamMap1D map{{{0, 1, 0, 2, ParamLaw::affine}, {1, 3, 2, 2.5, ParamLaw::half_angle}, {3, 4, 2.5, 4, ParamLaw::affine}}};
  for (double s = 0; s <= 4; s += 0.125) EXPECT_NEAR(map.from_original(map.to_original(s)), s, 1e-13) << s;
  EXPECT_NEAR(map.to_original(1.0), 2.0, 1e-14);  // breakpoints map onto breakpoints
  EXPECT_NEAR(map.to_original(3.0), 2.5, 1e-14);
  EXPECT_NEAR(map.to_original(0.5), 1.0, 1e-14);
  EXPECT_EQ(ParamMap1D{}.to_original(0.37), 0.37);  // empty map: identity
}

TEST(ParamMap, HyperbolicLawIsTheHyperbolasParameter) {
  // x = a cosh u, y = b sinh u for u in [-h, h], as OCCT converts it: one rational
  // quadratic arc with weights 1, cosh h, 1 (Convert_HyperbolaToBSplineCurve).
  const double h = 1.3, a = 3, b = 2;
  // The middle pole: where the end tangents meet, (a / cosh h, 0).
  const Vec3 P[3] = {{a * std::cosh(h), -b * std::sinh(h), 0}, {a / std::cosh(h), 0, 0}, {a * std::cosh(h), b * std::sinh(h), 0}};
  const NurbsSurface s = conic_strip(h, P, std::cosh(h));
  ParamMap1D map{{{-h, h, -h, h, ParamLaw::hyperbolic}}};
  for (int k = 0; k <= 20; ++k) {
    const double t = -h + 2 * h * k / 20;
    const Vec3 p = evaluate(s, t, 0.5);
    EXPECT_NEAR(std::asinh(p.y / b), map.to_original(t), 1e-13);
    EXPECT_NEAR(p.x, a * std::cosh(map.to_original(t)), 1e-12);
    EXPECT_NEAR(map.from_original(map.to_original(t)), t, 1e-13);
  }
}

// The maps of the derivative-bound tests: identity, affine and half-angle spans mixed,
// half-angle joints, and the hyperbolic law.
const std::vector<ParamMap1D>& test_maps() {
  static const std::vector<ParamMap1D> maps = {
      ParamMap1D{},
      ParamMap1D{{{0, 1, 0, 2, ParamLaw::affine}, {1, 3, 2, 2.5, ParamLaw::half_angle}, {3, 4, 2.5, 4, ParamLaw::affine}}},
      ParamMap1D{{{-1, 1, -1.4, 1.4, ParamLaw::half_angle}, {1, 3, 1.4, 4.2, ParamLaw::half_angle}}},
      ParamMap1D{{{-2, 2, -2.5, 2.5, ParamLaw::hyperbolic}}}};
  return maps;
}

// bounds(x0, x1, d1, d2, smooth) against finite differences of f over intervals
// sliding across [lo, hi].
template <class F, class B>
void expect_derivative_bounds(const F& f, const B& bounds, double lo = -2.4, double hi = 2.0) {
  for (int trial = 0; trial < 200; ++trial) {
    const double w = (hi - lo) / 15 * (1 + (trial % 37) / 30.0);
    const double x0 = lo + 1e-3 + (hi - lo - w - 2e-3) * trial / 200, x1 = x0 + w;
    double d1, d2;
    bool smooth;
    bounds(x0, x1, d1, d2, smooth);
    const double e = 1e-4;
    for (int k = 1; k < 50; ++k) {
      const double x = x0 + (x1 - x0) * k / 50;
      const double f1 = (f(x + e) - f(x - e)) / (2 * e);
      EXPECT_LE(std::fabs(f1), d1 * (1 + 1e-6) + 1e-9) << "at " << x;
      if (smooth) {
        const double f2 = (f(x + e) - 2 * f(x) + f(x - e)) / (e * e);
        EXPECT_LE(std::fabs(f2), d2 * (1 + 1e-4) + 1e-4) << "at " << x;
      }
    }
  }
}

TEST(ParamMap, InverseDerivativeBoundsHold) {
  // |ds/du| and |d2s/du2| of the inverse maps.
  for (const ParamMap1D& m : test_maps())
    expect_derivative_bounds([&](double u) { return m.from_original(u); },
                             [&](double a, double b, double& d1, double& d2, bool& sm) { m.inverse_derivative_bounds(a, b, d1, d2, sm); });
}

TEST(ParamMap, DerivativeBoundsHold) {
  // |du/ds| and |d2u/ds2| of the maps (the elementary surfaces' closed-form K), and tight:
  // on one span, within 1% of the largest finite difference.
  for (const ParamMap1D& m : test_maps())  // within the spans: the hyperbolic law ends at its span's ends
    expect_derivative_bounds([&](double x) { return m.to_original(x); },
                             [&](double a, double b, double& d1, double& d2, bool& sm) { m.derivative_bounds(a, b, d1, d2, sm); },
                             m.spans.empty() ? -2.4 : m.spans.front().s0, m.spans.empty() ? 2.0 : m.spans.back().s1);
  const ParamMap1D arc{{{-1, 1, -0.7, 0.7, ParamLaw::half_angle}}};
  double d1, d2, f1 = 0, f2 = 0;
  bool smooth;
  arc.derivative_bounds(-1, 1, d1, d2, smooth);
  for (int k = 0; k <= 200; ++k) {
    const double x = -1 + k / 100.0, e = 1e-4;
    f1 = std::max(f1, std::fabs(arc.to_original(x + e) - arc.to_original(x - e)) / (2 * e));
    f2 = std::max(f2, std::fabs(arc.to_original(x + e) - 2 * arc.to_original(x) + arc.to_original(x - e)) / (e * e));
  }
  EXPECT_TRUE(smooth);
  EXPECT_LE(d1, 1.01 * f1);
  EXPECT_LE(d2, 1.01 * f2);
}

}  // namespace clearance::test
