// Per-span second-derivative bounds hold against dense sampling of the exact
// derivatives, in both norms, on random rational and polynomial surfaces.
#include <gtest/gtest.h>

#include <algorithm>

#include "clearance/nurbs.h"
#include "compute_util.h"
#include "model/elementary_bounds.h"
#include "models.h"

namespace clearance::test {

namespace {
void check_bounds(const NurbsSurface& s, const std::vector<SpanBounds>& pieces, int samples, int& checked) {
  for (const SpanBounds& b : pieces) {
    for (int i = 0; i <= samples; ++i)
      for (int j = 0; j <= samples; ++j) {
        // Stay inside the open span: at its ends the one-sided derivative of the neighbour applies.
        const double u = b.u0 + (b.u1 - b.u0) * (0.001 + 0.998 * i / samples);
        const double v = b.v0 + (b.v1 - b.v0) * (0.001 + 0.998 * j / samples);
        const SurfaceDerivatives d = evaluate_derivatives(s, u, v);
        auto slack = [](double x) { return 1e-9 * (1.0 + x); };
        ASSERT_LE(norm(d.duu), b.norm_uu + slack(b.norm_uu));
        ASSERT_LE(norm(d.duv), b.norm_uv + slack(b.norm_uv));
        ASSERT_LE(norm(d.dvv), b.norm_vv + slack(b.norm_vv));
        const Vec3 a = abs(d.duu), c = abs(d.duv), e = abs(d.dvv);
        ASSERT_LE(a.x, b.axis_uu.x + slack(b.axis_uu.x)); ASSERT_LE(a.y, b.axis_uu.y + slack(b.axis_uu.y));
        ASSERT_LE(a.z, b.axis_uu.z + slack(b.axis_uu.z));
        ASSERT_LE(c.x, b.axis_uv.x + slack(b.axis_uv.x)); ASSERT_LE(c.y, b.axis_uv.y + slack(b.axis_uv.y));
        ASSERT_LE(c.z, b.axis_uv.z + slack(b.axis_uv.z));
        ASSERT_LE(e.x, b.axis_vv.x + slack(b.axis_vv.x)); ASSERT_LE(e.y, b.axis_vv.y + slack(b.axis_vv.y));
        ASSERT_LE(e.z, b.axis_vv.z + slack(b.axis_vv.z));
        ++checked;
      }
  }
}
}  // namespace

TEST(DerivativeBounds, HoldOnRandomSurfaces) {
  std::mt19937 rng(11);
  int checked = 0;
  for (int n = 0; n < 400; ++n) {
    const NurbsSurface s = random_surface(rng, 7, n % 2 == 0);
    check_bounds(s, second_derivative_bounds(s), 12, checked);
  }
  EXPECT_GT(checked, 100000);
}

TEST(DerivativeBounds, ExactForAQuadraticPolynomial) {
  // z = u^2 + 3uv - v^2 as a degree 2x2 Bezier patch: second derivatives are constant.
  NurbsSurface s;
  s.degree_u = s.degree_v = 2;
  s.count_u = s.count_v = 3;
  s.knots_u = s.knots_v = {0, 0, 0, 1, 1, 1};
  // Bezier net of f(u,v) = u^2 + 3uv - v^2 on [0,1]^2 (coefficients by blossoming).
  const double z[3][3] = {{0, 0, -1}, {0, 0.75, 0.5}, {1, 2.5, 3}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s.poles.push_back({i / 2.0, j / 2.0, z[i][j], 1.0});
  // Each piece of the span (second_derivative_bounds cuts spans) bounds them exactly.
  const auto bounds = second_derivative_bounds(s);
  ASSERT_EQ(bounds.size(), 16u);  // four pieces along each direction
  for (const SpanBounds& b : bounds) {
    EXPECT_NEAR(b.axis_uu.z, 2.0, 1e-12);
    EXPECT_NEAR(b.axis_uv.z, 3.0, 1e-12);
    EXPECT_NEAR(b.axis_vv.z, 2.0, 1e-12);
    EXPECT_NEAR(b.norm_uv, 3.0, 1e-12);
    EXPECT_NEAR(b.axis_uu.x, 0.0, 1e-12);
  }
  const SurfaceDerivatives d = evaluate_derivatives(s, 0.3, 0.6);
  EXPECT_NEAR(d.p.z, 0.09 + 0.54 - 0.36, 1e-12);
}

// A ruled face from a straight edge (v = 0) to a parabola (v = 1): S_uu = 4 v along z.
// The straight direction is cut too, and the piece at the straight edge bounds S_uu by
// its own largest v (a line of minima along that edge meets the tolerance without its
// patches' K taking the parabola's curvature). An extrusion of the parabola has the
// same S_uu on every line across v: that direction is not cut.
TEST(DerivativeBounds, ARuledFaceIsCutAcrossItsStraightDirection) {
  auto ruled = [](bool extrusion) {
    NurbsSurface s;
    s.degree_u = 2;
    s.degree_v = 1;
    s.count_u = 3;
    s.count_v = 2;
    s.knots_u = {0, 0, 0, 1, 1, 1};
    s.knots_v = {0, 0, 1, 1};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 2; ++j) s.poles.push_back({i / 2.0, double(j), (extrusion || j == 1) && i == 1 ? 1.0 : 0.0, 1.0});
    return s;
  };
  int checked = 0;
  const NurbsSurface face = ruled(false), extruded = ruled(true);
  const auto cut = second_derivative_bounds(face), kept = second_derivative_bounds(extruded);
  ASSERT_EQ(cut.size(), 16u);
  ASSERT_EQ(kept.size(), 4u);
  for (const SpanBounds& b : cut) EXPECT_NEAR(b.norm_uu, 4 * b.v1, 1e-12) << "v in [" << b.v0 << ", " << b.v1 << "]";
  for (const SpanBounds& b : kept) EXPECT_NEAR(b.norm_uu, 4.0, 1e-12);
  check_bounds(face, cut, 12, checked);
  check_bounds(extruded, kept, 12, checked);
  EXPECT_GT(checked, 3000);
}

TEST(DerivativeBounds, RejectNonPositiveWeights) {
  std::mt19937 rng(5);
  NurbsSurface s = random_surface(rng, 3, true);
  s.poles[2].w = 0.0;
  EXPECT_THROW(second_derivative_bounds(s), std::invalid_argument);
}

TEST(DerivativeBounds, SplitSpansKeepsTheSurface) {
  std::mt19937 rng(21);
  for (int n = 0; n < 100; ++n) {
    const NurbsSurface s = random_surface(rng, 5, n % 2 == 0);
    const NurbsSurface r = split_spans(s, 1 + n % 4, 1 + (n / 4) % 3);
    ASSERT_TRUE(validate(r).empty()) << validate(r);
    for (int i = 0; i <= 10; ++i)
      for (int j = 0; j <= 10; ++j) {
        const double u = s.u_min() + (s.u_max() - s.u_min()) * i / 10, v = s.v_min() + (s.v_max() - s.v_min()) * j / 10;
        ASSERT_LE(norm(evaluate(r, u, v) - evaluate(s, u, v)), 1e-11 * (1 + norm(evaluate(s, u, v))));
      }
  }
}

TEST(DerivativeBounds, PiecesTightenUnevenRationalBounds) {
  // Weights 0.05 .. 20 over one bicubic span: the span's own bound divides by the
  // smallest weight everywhere; the pieces' nets do far better.
  const NurbsSurface s = uneven_weights_surface();
  const auto pieces = second_derivative_bounds(s);
  ASSERT_GT(pieces.size(), 1u);
  const SpanBounds whole = knot_span_bounds(s).front();
  double worst = 0, sampled = 0;
  for (const SpanBounds& b : pieces) worst = std::max(worst, b.norm_uu);
  for (int i = 0; i <= 100; ++i)
    for (int j = 0; j <= 100; ++j) sampled = std::max(sampled, norm(evaluate_derivatives(s, i / 100.0, j / 100.0).duu));
  EXPECT_LE(worst, 0.25 * whole.norm_uu) << "pieces " << worst << ", span " << whole.norm_uu << ", sampled " << sampled;
  int checked = 0;
  check_bounds(s, pieces, 40, checked);
  EXPECT_GT(checked, 1000);
}

// The closed forms of the cylinders, cones, spheres and tori of the generated and
// bundled models hold against the exact derivatives, and are tight: over the pieces,
// the median bound is within 1.5x of the largest sampled |S_ss|, where the control
// net's is looser.
TEST(DerivativeBounds, ElementarySurfacesInClosedForm) {
  int checked = 0, faces = 0;
  std::vector<double> closed, net;  // bound over the sampled maximum, per piece
  for (const auto& [name, model] : test_models(false))
    for (const Face& face : model.faces) {
      if (face.analytic.kind == Analytic::Kind::none || face.analytic.kind == Analytic::Kind::plane) continue;
      SCOPED_TRACE(name + " Face" + std::to_string(face.id));
      const std::vector<SpanBounds> coarse = second_derivative_bounds(face.surface);
      std::vector<SpanBounds> tight = coarse;
      tighten_elementary_bounds(face, tight);
      check_bounds(face.surface, tight, 8, checked);
      ++faces;
      for (size_t i = 0; i < tight.size(); ++i) {
        const SpanBounds& b = tight[i];
        double most = 0;
        for (int x = 0; x <= 8; ++x)
          for (int y = 0; y <= 8; ++y)
            most = std::max(most, norm(evaluate_derivatives(face.surface, b.u0 + (b.u1 - b.u0) * (0.001 + 0.998 * x / 8),
                                                            b.v0 + (b.v1 - b.v0) * (0.001 + 0.998 * y / 8)).duu));
        if (most > 0) {
          closed.push_back(b.norm_uu / most);
          net.push_back(coarse[i].norm_uu / most);
        }
      }
    }
  EXPECT_GT(faces, 10);
  EXPECT_GT(checked, 10000);
  ASSERT_FALSE(closed.empty());
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  EXPECT_LE(median(closed), 1.5);
  EXPECT_LT(median(closed), median(net));
}

}  // namespace clearance::test
