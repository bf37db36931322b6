// The refinement's split (query/refinement/patch.h split_patch): quarters with K / 4, or,
// following the deviation, halves across the direction K comes from. Whatever the
// split, dense samples of each piece lie within its K of its two triangles (the
// certificate the refinement's bounds rest on), the pieces tile their parent, and a
// half's K is at most 3/8 of its parent's, so that every split makes progress. An
// extrusion is halved across its profile only; a pair of extrusions facing each other
// along a line of equal distance meets the tolerance, and so does a thin cylinder strip
// beside a trimmed plane (U_Joint_2, where halves chosen for the strip's size, not its
// K, never shortened it and the refinement ran into its pair cap).
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <Bnd_Box.hxx>
#include <gp_Ax1.hxx>
#include <gp_Trsf.hxx>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "brep/prepared_shape.h"
#include "clearance/distance.h"
#include "clearance/measure.h"
#include "compute_util.h"
#include "query/side.h"

namespace clearance::test {

namespace {

constexpr double kLocal[5] = {0.0, 0.23, 0.5, 0.77, 1.0};

// How far the piece's surface strays from its triangles beyond its K (<= 0 when it holds).
double excess(const Body& body, const Patch& p) {
  const NurbsSurface& s = body.model().faces[p.face].surface;
  const compute::Motion& m = body.placement();
  double worst = -INFINITY;
  for (double a : kLocal)
    for (double b : kLocal) {
      const Vec3 x = place(m, evaluate(s, p.rect.s0 + a * (p.rect.s1 - p.rect.s0), p.rect.t0 + b * (p.rect.t1 - p.rect.t0)));
      const double slack = 1e-12 * (1 + norm(x));
      worst = std::max(worst, norm(x - interpolant(p.corner[0], p.corner[1], p.corner[2], p.corner[3], a, b)) - p.k - slack);
    }
  return worst;
}

double area(const ParamRect& r) { return (r.s1 - r.s0) * (r.t1 - r.t0); }

// A cubic profile in the xy-plane drawn along z: degree 3 x 1, each row of poles the
// first shifted by the same vector.
Model extrusion(double x0, double facing) {
  Face f;
  f.id = 1;
  f.surface_type = "BSpline";
  NurbsSurface& s = f.surface;
  s.degree_u = 3, s.degree_v = 1, s.count_u = 4, s.count_v = 2;
  s.knots_u = {0, 0, 0, 0, 1, 1, 1, 1};
  s.knots_v = {0, 0, 1, 1};
  const double ys[4] = {0, 3, 6, 9}, xs[4] = {0, facing * 2.5, facing * 2.5, 0};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 2; ++j) s.poles.push_back({x0 + xs[i], ys[i], 8.0 * j, 1});
  Model m;
  m.faces.push_back(f);
  m.face_count = 1;
  m.size = std::hypot(2.5, 9.0, 8.0);
  return m;
}

// Splits p `depth` times over, following the deviation or not, checking every piece.
void check_splits(const Body& body, const BodySide& side, const Patch& p, bool follow, int depth, int& halves, int& quarters) {
  Patch out[4];
  const int n = side.split(p, out, follow);
  ASSERT_TRUE(n == 2 || n == 4) << n;
  (n == 2 ? halves : quarters)++;
  EXPECT_TRUE(follow || n == 4) << "only a split that follows the deviation halves";
  double covered = 0;
  for (int k = 0; k < n; ++k) {
    const Patch& q = out[k];
    EXPECT_LE(excess(body, q), 0.0) << "face " << q.face << ": a sample farther than K from its triangles";
    EXPECT_GE(q.rect.s0, p.rect.s0);
    EXPECT_LE(q.rect.s1, p.rect.s1);
    EXPECT_GE(q.rect.t0, p.rect.t0);
    EXPECT_LE(q.rect.t1, p.rect.t1);
    EXPECT_LE(q.k, (n == 2 ? 0.375 : 0.25) * p.k * (1 + 1e-9)) << "a split that does not lower K enough";
    covered += area(q.rect);
    if (depth > 1) check_splits(body, side, q, follow, depth - 1, halves, quarters);
  }
  EXPECT_NEAR(covered, area(p.rect), 1e-12 * area(p.rect)) << "the pieces do not tile their parent";
}

}  // namespace

TEST(PatchSplit, EveryPieceHoldsItsK) {
  const Model m = random_model(12, 17, 5);
  const auto body = prepare_on(m, "cpu");
  const BodySide side(*body);
  int halves = 0, quarters = 0;
  for (size_t fi = 0; fi < m.faces.size(); ++fi) {
    const compute::FaceTable& f = body->tables().faces[fi];
    for (int li : {0, f.nu * f.nv / 2, f.nu * f.nv - 1}) {
      const Patch p = side.leaf_patch(f.node + li);
      ASSERT_EQ(p.face, int(fi));
      if (!(p.k > 0)) continue;
      EXPECT_LE(excess(*body, p), 0.0);
      for (bool follow : {false, true}) check_splits(*body, side, p, follow, 3, halves, quarters);
    }
  }
  EXPECT_GT(quarters, 0);
  EXPECT_GT(halves, 0) << "no random face was halved: the rule never picks halves";
}

TEST(PatchSplit, AnExtrusionIsHalvedAcrossItsProfile) {
  const auto body = prepare_on(extrusion(0, 1), "cpu");
  const BodySide side(*body);
  const compute::FaceTable& f = body->tables().faces[0];
  for (int li = 0; li < f.nu * f.nv; ++li) {
    const Patch p = side.leaf_patch(f.node + li);
    ASSERT_GT(p.k, 0);
    Patch out[4];
    ASSERT_EQ(side.split(p, out, true), 2);
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(out[k].rect.t0, p.rect.t0);  // along the extrusion it stays whole
      EXPECT_EQ(out[k].rect.t1, p.rect.t1);
      EXPECT_LE(excess(*body, out[k]), 0.0);
    }
    EXPECT_EQ(side.split(p, out, false), 4);
  }
}

// Two extruded profiles bulging towards each other: their tops are parallel lines 1 apart,
// the whole length of the extrusion (a line of minima).
TEST(PatchSplit, FacingExtrusionsMeetTheTolerance) {
  const auto a = prepare_on(extrusion(0, 1), "cpu"), b = prepare_on(extrusion(2 * 1.875 + 1, -1), "cpu");
  DistanceRequest r;
  r.tolerance = 1e-7;
  const DistanceResult d = distance(*a, *b, r);
  EXPECT_TRUE(d.tolerance_reached) << d.stop_reason();
  // The profile's top: x(u) = 7.5 u (1 - u) peaks at 1.875 for u = 1/2.
  EXPECT_LE(d.lower, 1.0 + 1e-12);
  EXPECT_GE(d.upper, 1.0 - 1e-12);
  EXPECT_NEAR(d.upper, 1.0, 1e-7);
}

// Needs ../shared/models beside the checkout; skipped without it. U_Joint_2 beside its
// copy, as the benchmark's moving part at steps 0 and 26: a line of minima between ruled
// B-spline faces, then a cylinder beside a trimmed plane.
TEST(PatchSplit, UJointBesideItsCopyMeetsTheTolerance) {
  const std::filesystem::path file = std::filesystem::path(CLEARANCE_SHARED_MODELS) / "gmsh/U_Joint_2.stp";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "../shared/models not present";
  const TopoDS_Shape shape = brep::read_shape_file(file.string());
  Bnd_Box box;
  BRepBndLib::Add(shape, box, false);
  const double size = std::sqrt(box.SquareExtent());
  PrepareOptions o;
  o.device = "cpu";
  const auto a = brep::prepare_shape(shape, o), b = brep::prepare_shape(shape, o);
  for (int step : {0, 26}) {
    const double f = step / 199.0;
    gp_Trsf turn, shift;
    turn.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 0.6 * f);
    shift.SetTranslation(gp_Vec(size * (0.9 - 0.3 * f), 0.2 * size * std::sin(4 * f), 0.05 * size));
    const gp_Trsf t = shift * turn;
    compute::Motion m;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m[3 * r + c] = t.Value(r + 1, c + 1);
      m[9 + r] = t.Value(r + 1, 4);
    }
    set_placement(*b->body, m);
    const brep::Measurement x = brep::measure(*a, *b, DistanceRequest{}, false);
    EXPECT_TRUE(x.distance.tolerance_reached) << "step " << step << ": " << x.distance.stop_reason();
    const double occt = BRepExtrema_DistShapeShape(shape, BRepBuilderAPI_Transform(shape, t, true).Shape()).Value();
    EXPECT_LE(x.distance.lower, occt + 1e-9) << "step " << step;  // OCCT's distance is realised: the minimum is no more
  }
}

}  // namespace clearance::test
