// Continua of minima: the bound for a whole face pair (query/bounds/continuum.h) holds
// against dense samples of both faces, is refused where the distance is not
// constant along them, and lets a pin in its hole, a ball in its socket, stacked
// plates and nested cones meet the tolerance; decisions at a minimum clearance
// (DistanceRequest::minimum_clearance) agree with the full interval.
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <gtest/gtest.h>

#include <random>

#include "brep/model_from_shape.h"
#include "clearance/distance.h"
#include "compute_util.h"
#include "fits.h"
#include "query/bounds/continuum.h"
#include "query/refinement/patch.h"

namespace clearance::test {

namespace {

const compute::Motion kIdentity{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};

std::shared_ptr<Body> body(const TopoDS_Shape& s) { return prepare_on(brep::model_from_shape(s), "cpu"); }

// The least distance of `samples` random sample pairs of two faces' whole surfaces, y
// placed by m: at or above their distance, which the floors must not exceed.
double sampled_distance(const Face& x, const Face& y, const compute::Motion& m, std::mt19937& rng, int samples = 4000) {
  double d = INFINITY;
  std::uniform_real_distribution<double> su(x.surface.u_min(), x.surface.u_max()), sv(x.surface.v_min(), x.surface.v_max());
  std::uniform_real_distribution<double> tu(y.surface.u_min(), y.surface.u_max()), tv(y.surface.v_min(), y.surface.v_max());
  for (int k = 0; k < samples; ++k)
    d = std::min(d, norm(evaluate(x.surface, su(rng), sv(rng)) - moved(m, evaluate(y.surface, tu(rng), tv(rng)))));
  return d;
}

}  // namespace

// nearest_on_surface: the point it gives lies on the whole surface, at the surface's
// distance from q (point_floor is that distance for every kind), for the planes,
// cylinders, spheres, tori and cones of the fits, at random points and placements.
TEST(Continuum, NearestPointsOnEveryKind) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-15, 15);
  int kinds = 0, checked = 0;
  for (const Fit& f : fits())
    for (const TopoDS_Shape& shape : {f.outer, f.inner}) {
      const Model m = brep::model_from_shape(shape);
      for (const Face& face : m.faces) {
        if (face.analytic.kind == Analytic::Kind::none) continue;
        kinds |= 1 << int(face.analytic.kind);
        for (int k = 0; k < 50; ++k) {
          const compute::Motion mo = random_motion(rng, 10);
          const Vec3 q{u(rng), u(rng), u(rng)};
          Vec3 out;
          if (!nearest_on_surface(face.analytic, mo, q, out)) continue;
          ++checked;
          EXPECT_NEAR(point_floor(face.analytic, mo, out), 0.0, 1e-9) << f.name;
          EXPECT_NEAR(norm(q - out), point_floor(face.analytic, mo, q), 1e-9) << f.name;
        }
      }
    }
  EXPECT_EQ(kinds, 0b111110);  // plane, cylinder, sphere, cone, torus
  EXPECT_GT(checked, 500);
}

TEST(Continuum, FitsMeetTheTolerance) {
  for (const Fit& f : fits()) {
    SCOPED_TRACE(f.name);
    const auto a = body(f.outer), b = body(f.inner);
    const DistanceResult r = distance(*a, *b);
    EXPECT_TRUE(r.tolerance_reached) << r.stop_reason() << " [" << r.lower << ", " << r.upper << "]";
    EXPECT_LE(r.lower, f.gap + 1e-12);
    EXPECT_NEAR(r.upper, f.gap, r.tolerance + 1e-9);
  }
}

TEST(Continuum, FloorsHoldOnSamplesAndAreRefusedOffAxis) {
  // Every face pair of every fit: the floor is at or below the faces' sampled distance.
  std::mt19937 rng(3);
  int floors = 0;
  for (const Fit& f : fits()) {
    const Model ma = brep::model_from_shape(f.outer), mb = brep::model_from_shape(f.inner);
    for (const Face& x : ma.faces)
      for (const Face& y : mb.faces) {
        const double floor = std::max(continuum_floor(x.analytic, kIdentity, y.analytic, kIdentity, 30, 10),
                                      axial_floor(x, kIdentity, y, kIdentity, 30, 10));
        if (floor <= 0) continue;
        ++floors;
        const double sampled = sampled_distance(x, y, kIdentity, rng, 2000);
        EXPECT_LE(floor, sampled + 1e-12) << f.name << " " << element_name(x) << "/" << element_name(y);
      }
  }
  EXPECT_GE(floors, 5);
  // An axis shifted by 1e-3 (still parallel): the pin off centre, 1e-3 nearer on one
  // side. Tilted by 1e-3, the distance to one axis spans more than the gap: no floor.
  const Model pin = brep::model_from_shape(fits()[0].inner), hole = brep::model_from_shape(fits()[0].outer);
  const Face* p = nullptr;
  const Face* h = nullptr;
  for (const Face& f : pin.faces) if (f.analytic.kind == Analytic::Kind::cylinder) p = &f;
  for (const Face& f : hole.faces) if (f.analytic.kind == Analytic::Kind::cylinder) h = &f;
  ASSERT_TRUE(p && h);
  EXPECT_NEAR(axial_floor(*h, kIdentity, *p, kIdentity, 30, 10), 0.5, 1e-9);
  const compute::Motion shifted{1, 0, 0, 0, 1, 0, 0, 0, 1, 1e-3, 0, 0};
  EXPECT_NEAR(axial_floor(*h, kIdentity, *p, shifted, 30, 10), 0.5 - 1e-3, 1e-9);
  const double c = std::cos(1e-3), s = std::sin(1e-3);
  const compute::Motion tilted{c, 0, s, 0, 1, 0, -s, 0, c, 0, 0, 0};
  EXPECT_EQ(axial_floor(*h, kIdentity, *p, tilted, 30, 10), 0.0);
  // A point on a cylinder's axis, at a sphere's centre: its distance to the whole surface.
  EXPECT_NEAR(point_floor(p->analytic, kIdentity, Vec3{0, 0, 3}), 2.0, 1e-11);
}

namespace {

// A bore of radius 2.5 through a block 10 high with a 45-degree chamfer at its top (a
// cone face from radius 2.5 to 3.5), and a pin of radius 2 standing in it.
TopoDS_Shape chamfered_bore() {
  const TopoDS_Shape block = BRepPrimAPI_MakeBox(gp_Pnt(-10, -10, 0), 20, 20, 10).Shape();
  const TopoDS_Shape bore = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -5), gp_Dir(0, 0, 1)), 2.5, 20).Shape();
  const TopoDS_Shape chamfer = BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(0, 0, 9), gp_Dir(0, 0, 1)), 2.5, 3.5, 1).Shape();
  return BRepAlgoAPI_Cut(BRepAlgoAPI_Cut(block, bore).Shape(), chamfer).Shape();
}

TopoDS_Shape pin() { return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -5), gp_Dir(0, 0, 1)), 2, 20).Shape(); }

}  // namespace

TEST(Continuum, AxialFloorsHoldOffCentre) {
  // The bore's and chamfer's faces against the pin's and the cone-in-a-cone fit's, moved
  // along and about a parallel axis by random amounts (off centre, and out of the bore
  // altogether): every floor is at or below the faces' sampled distance, and the pin's
  // against the bore is the gap R - r - e while the pin stays inside.
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> off(-6, 6), turn(-M_PI, M_PI), lift(-3, 3);
  const Model bore = brep::model_from_shape(chamfered_bore());
  const std::vector<Model> movers = {brep::model_from_shape(pin()), brep::model_from_shape(fits()[3].inner)};
  int floors = 0, cones = 0, tight = 0;
  for (int n = 0; n < 60; ++n) {
    const double th = turn(rng), c = std::cos(th), sn = std::sin(th);
    const Vec3 t{n < 20 ? 0.02 * off(rng) : off(rng), off(rng) * (n < 20 ? 0.02 : 1), lift(rng)};
    const compute::Motion m{c, -sn, 0, sn, c, 0, 0, 0, 1, t.x, t.y, t.z};
    const double e = std::hypot(t.x, t.y);
    for (const Model& mover : movers)
      for (const Face& x : bore.faces)
        for (const Face& y : mover.faces) {
          const double floor = axial_floor(x, kIdentity, y, m, 30, 10);
          if (floor <= 0) continue;
          ++floors;
          cones += x.analytic.kind == Analytic::Kind::cone || y.analytic.kind == Analytic::Kind::cone;
          const double sampled = sampled_distance(x, y, m, rng, 3000);
          ASSERT_LE(floor, sampled + 1e-12) << element_name(x) << "/" << element_name(y) << " e " << e;
          if (&mover == &movers[0] && x.analytic.kind == Analytic::Kind::cylinder && y.analytic.kind == Analytic::Kind::cylinder &&
              e < 0.5) {
            EXPECT_NEAR(floor, 0.5 - e, 1e-9);
            ++tight;
          }
        }
  }
  EXPECT_GE(floors, 60);
  EXPECT_GE(cones, 20);
  EXPECT_GE(tight, 15);
}

TEST(Continuum, SphereAndTorusFloorsHoldOnSamples) {
  // A ball against a torus ring, a shaft and a box's faces, moved at random (rotations
  // too): the sphere's floor (the other surface's distance from its centre, less its
  // radius) is at or below the sampled distance. A shaft through the ring, off its axis
  // by e: the axial floor is the tube's inner gap R - r - rs - e.
  std::mt19937 rng(31);
  const Model ball = brep::model_from_shape(BRepPrimAPI_MakeSphere(1.0).Shape());
  const Model ring = brep::model_from_shape(BRepPrimAPI_MakeTorus(6.0, 1.5).Shape());
  const Model shaft = brep::model_from_shape(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -5), gp_Dir(0, 0, 1)), 2.0, 10).Shape());
  const Model box = brep::model_from_shape(BRepPrimAPI_MakeBox(gp_Pnt(-3, -3, -3), 6, 6, 6).Shape());
  int positive = 0;
  for (int n = 0; n < 40; ++n) {
    const compute::Motion m = random_motion(rng, 12);
    for (const Model* other : {&ring, &shaft, &box, &ball})
      for (const Face& y : other->faces) {
        const double floor = sphere_floor(ball.faces[0].analytic, m, y.analytic, kIdentity);
        ASSERT_LE(floor, sampled_distance(y, ball.faces[0], m, rng) + 1e-12) << element_name(y);
        positive += floor > 0;
      }
  }
  EXPECT_GE(positive, 40);
  // The ball straight over the ring's tube: exact, the sampled distance only above it.
  const compute::Motion over{1, 0, 0, 0, 1, 0, 0, 0, 1, 6, 0, 4};
  const double exact = 4 - 1.5 - 1.0;
  EXPECT_NEAR(sphere_floor(ball.faces[0].analytic, over, ring.faces[0].analytic, kIdentity), exact, 1e-10);
  EXPECT_LT(sampled_distance(ring.faces[0], ball.faces[0], over, rng) - exact, 0.2);
  int tight = 0;
  for (int n = 0; n < 30; ++n) {
    std::uniform_real_distribution<double> off(-1.2, 1.2), lift(-8, 8);
    const Vec3 t{off(rng), off(rng), n < 15 ? 0.0 : lift(rng)};
    const compute::Motion m{1, 0, 0, 0, 1, 0, 0, 0, 1, t.x, t.y, t.z};
    for (const Face& y : shaft.faces) {
      const double floor = axial_floor(ring.faces[0], kIdentity, y, m, 30, 10);
      ASSERT_LE(floor, sampled_distance(ring.faces[0], y, m, rng) + 1e-12) << element_name(y);
      if (y.analytic.kind == Analytic::Kind::cylinder) {
        EXPECT_NEAR(floor, std::max(0.0, 6 - 1.5 - 2 - std::hypot(t.x, t.y)), 1e-9);
        ++tight;
      }
    }
  }
  EXPECT_EQ(tight, 30);
}

TEST(Continuum, NetFloorsHoldOnSamples) {
  // Every face pair of the fits and of the chamfered bore against the pin, one side moved
  // by random motions (rotations too, where the placed box of the box is looser): the
  // gap of their control nets' boxes is at or below the faces' sampled distance, and
  // positive for pairs well apart.
  std::mt19937 rng(5);
  std::vector<std::pair<Model, Model>> pairs;
  for (const Fit& f : fits()) pairs.push_back({brep::model_from_shape(f.outer), brep::model_from_shape(f.inner)});
  pairs.push_back({brep::model_from_shape(chamfered_bore()), brep::model_from_shape(pin())});
  int positive = 0, checked = 0;
  for (const auto& [ma, mb] : pairs)
    for (int n = 0; n < 6; ++n) {
      const compute::Motion m = random_motion(rng, 12);
      for (const Face& x : ma.faces)
        for (const Face& y : mb.faces) {
          const double floor = net_floor(x, placed_net(net_box(x), kIdentity), y, placed_net(net_box(y), m));
          const double sampled = sampled_distance(x, y, m, rng, 400);
          ASSERT_LE(floor, sampled + 1e-12) << element_name(x) << "/" << element_name(y);
          positive += floor > 0;
          ++checked;
        }
    }
  EXPECT_GT(checked, 200);
  EXPECT_GT(positive, checked / 10);
}

TEST(Continuum, PinOffCentreInAChamferedBoreMeetsTheTolerance) {
  // Off centre by 0.3, the pin's closest points run the bore's whole height along one
  // line: cell by cell the gap closes only with K. The axial floors settle the bore and
  // its chamfer at once, within three rounds.
  const auto hole = body(chamfered_bore()), p = body(pin());
  set_placement(*p, {1, 0, 0, 0, 1, 0, 0, 0, 1, 0.3, 0, 0});
  DistanceRequest q;
  q.max_refinements = 3;
  const DistanceResult r = distance(*hole, *p, q);
  EXPECT_TRUE(r.tolerance_reached) << r.stop_reason() << " [" << r.lower << ", " << r.upper << "]";
  EXPECT_LE(r.lower, 0.2 + 1e-12);
  EXPECT_NEAR(r.upper, 0.2, r.tolerance + 1e-9);
}

TEST(Continuum, TriangleFloorsHoldOnSamples) {
  // Random triangles against a plane, a cylinder and a sphere: the floor is at or below
  // the distance of every sampled point of the triangle to the whole surface.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> c(-4, 4);
  Analytic plane, cylinder, sphere;
  plane.kind = Analytic::Kind::plane; plane.origin = {0.3, -0.2, 1}; plane.axis = {0, 0.6, 0.8};
  cylinder.kind = Analytic::Kind::cylinder; cylinder.origin = {1, 0, 0}; cylinder.axis = {0, 0, 1}; cylinder.radius = 2;
  sphere.kind = Analytic::Kind::sphere; sphere.origin = {0, 1, -1}; sphere.radius = 2.5;
  const auto exact = [](const Analytic& a, const Vec3& q) { return point_floor(a, kIdentity, q) / (1 - 1e-12); };
  int positive = 0;
  for (int n = 0; n < 3000; ++n) {
    const Vec3 t[3] = {{c(rng), c(rng), c(rng)}, {c(rng), c(rng), c(rng)}, {c(rng), c(rng), c(rng)}};
    for (const Analytic* a : {&plane, &cylinder, &sphere}) {
      const double floor = triangle_floor(*a, kIdentity, t);
      positive += floor > 0;
      for (int i = 0; i <= 12; ++i)
        for (int j = 0; i + j <= 12; ++j) {
          const Vec3 q = t[0] + (i / 12.0) * (t[1] - t[0]) + (j / 12.0) * (t[2] - t[0]);
          ASSERT_LE(floor, exact(*a, q) + 1e-12);
        }
    }
  }
  EXPECT_GT(positive, 1000);
}

TEST(Continuum, PatchFloorsAskedAboveALevelAgreeWithTheWholeScan) {
  // A patch against a whole surface with `needed`: either the full floor, or 0 where the
  // full floor is at or below `needed` (one of its points lies that near already).
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> c(-4, 4), k(0, 0.3);
  Analytic cylinder, sphere, plane;
  cylinder.kind = Analytic::Kind::cylinder; cylinder.origin = {1, 0, 0}; cylinder.axis = {0, 0, 1}; cylinder.radius = 2;
  sphere.kind = Analytic::Kind::sphere; sphere.origin = {0, 1, -1}; sphere.radius = 2.5;
  plane.kind = Analytic::Kind::plane; plane.origin = {0.3, -0.2, 1}; plane.axis = {0, 0.6, 0.8};
  int skipped = 0, kept = 0;
  for (int n = 0; n < 3000; ++n) {
    Patch p;
    const Vec3 o{c(rng), c(rng), c(rng)};
    for (Vec3& x : p.corner) x = o + 0.25 * Vec3{c(rng), c(rng), c(rng)};
    p.k = k(rng);
    for (const Analytic* a : {&cylinder, &sphere, &plane}) {
      const double full = patch_surface_floor(p, *a, kIdentity);
      const double needed = full + 0.5 * c(rng);
      const double asked = patch_surface_floor(p, *a, kIdentity, needed);
      if (asked == full) ++kept;
      else {
        ++skipped;
        EXPECT_EQ(asked, 0.0);
        EXPECT_LE(full, needed);
      }
    }
  }
  EXPECT_GT(skipped, 500);
  EXPECT_GT(kept, 500);
}

TEST(Continuum, RegionFloorsHoldOnTheTrimmedRegion) {
  // A plate's top face with a hole (radius 2.5 at (3, 4)) and a cylinder's cap (a disk,
  // radius 2 at the origin) against cylinders normal to them and spheres: the floor is
  // at or below the distance of every sampled point of the exact region to the whole
  // surface, and tight where the axis is the hole's (a pin: R - r) or the cap's.
  const TopoDS_Shape plate = BRepAlgoAPI_Cut(BRepPrimAPI_MakeBox(gp_Pnt(-5, -5, 0), 16, 16, 5).Shape(),
                                             BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(3, 4, -1), gp_Dir(0, 0, 1)), 2.5, 8).Shape()).Shape();
  const TopoDS_Shape disk = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 2, 5).Shape();
  auto top = [](const Model& m) -> const Face& {
    for (const Face& f : m.faces)
      if (f.analytic.kind == Analytic::Kind::plane && std::fabs(evaluate(f.surface, f.surface.u_min(), f.surface.v_min()).z - 5) < 1e-9)
        return f;
    throw std::runtime_error("no top face");
  };
  const Model pm = brep::model_from_shape(plate), dm = brep::model_from_shape(disk);
  struct Case {
    const Face* face;
    bool (*in)(double x, double y);  // the exact region at z = 5
    Analytic other;
    double expect;  // the tight value, or -1
  };
  auto cylinder = [](double x, double y, double r) {
    Analytic a; a.kind = Analytic::Kind::cylinder; a.origin = {x, y, -3}; a.axis = {0, 0, 1}; a.radius = r; return a;
  };
  auto sphere = [](double x, double y, double z, double r) {
    Analytic a; a.kind = Analytic::Kind::sphere; a.origin = {x, y, z}; a.radius = r; return a;
  };
  auto cone = [](double x, double y, double z, int nappe, double angle) {
    Analytic a; a.kind = Analytic::Kind::cone; a.origin = {x, y, z}; a.axis = {0, 0, 1}; a.angle = angle; a.nappe = nappe; return a;
  };
  auto in_plate = [](double x, double y) { return std::hypot(x - 3, y - 4) >= 2.5 && std::fabs(x - 3) <= 8 && std::fabs(y - 3) <= 8; };
  auto in_disk = [](double x, double y) { return std::hypot(x, y) <= 2; };
  const std::vector<Case> cases = {
      {&top(pm), in_plate, cylinder(3, 4, 2.0), 0.5},           // the pin
      {&top(pm), in_plate, cylinder(3.3, 4, 2.0), -1},          // off its axis
      {&top(pm), in_plate, cylinder(3, 4, 2.6), -1},            // larger than the hole
      {&top(pm), in_plate, sphere(3, 4, 6.5, 1.0), std::hypot(1.5, 2.5) - 1.0},  // a ball over the hole
      {&top(pm), in_plate, sphere(2, 4.5, 7.0, 1.0), -1},
      {&top(dm), in_disk, cylinder(0, 0, 2.4), 0.4},            // a ring around the cap
      {&top(dm), in_disk, cylinder(0.2, 0.1, 2.4), -1},
      {&top(dm), in_disk, sphere(0, 0, 9, 1.5), 4 - 1.5},
      {&top(pm), in_plate, cone(3, 4, 2, 1, M_PI / 6), 2.5 * std::cos(M_PI / 6) - 3 * std::sin(M_PI / 6)},  // a cone in the hole
      {&top(pm), in_plate, cone(3.2, 4, 2, 1, M_PI / 6), -1},
      {&top(dm), in_disk, cone(0, 0, 9, -1, M_PI / 6), 4 * std::sin(M_PI / 6) - 2 * std::cos(M_PI / 6)},  // the cap in a conical hole
  };
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-5, 11);
  int positive = 0;
  for (size_t n = 0; n < cases.size(); ++n) {
    const Case& c = cases[n];
    const double floor = region_floor(*c.face, kIdentity, c.other, kIdentity, 30, 20);
    positive += floor > 0;
    double sampled = INFINITY;
    for (int k = 0; k < 200000; ++k) {
      const double x = u(rng), y = u(rng);
      if (!c.in(x, y)) continue;
      const Vec3 p{x, y, 5};
      double d = c.other.kind == Analytic::Kind::sphere ? std::fabs(norm(p - c.other.origin) - c.other.radius)
                                                        : std::fabs(std::hypot(x - c.other.origin.x, y - c.other.origin.y) - c.other.radius);
      if (c.other.kind == Analytic::Kind::cone) {  // to the nappe: across the generator, or to the apex
        const Vec3 w = p - c.other.origin;
        const double z = w.z, rho = std::hypot(w.x, w.y), a = c.other.angle, n = c.other.nappe;
        d = rho * std::sin(a) + n * z * std::cos(a) > 0 ? std::fabs(rho * std::cos(a) - n * z * std::sin(a)) : norm(w);
      }
      sampled = std::min(sampled, d);
    }
    EXPECT_LE(floor, sampled + 1e-12) << "case " << n;
    if (c.expect >= 0) {
      EXPECT_NEAR(floor, c.expect, 1e-9) << "case " << n;
    }
    // Needed below the floor: the whole floor. Needed at the sampled distance or above:
    // no floor can exceed it, and the scan is skipped.
    bool skipped = false;
    EXPECT_EQ(region_floor(*c.face, kIdentity, c.other, kIdentity, 30, 20, floor - 1e-9, &skipped), floor) << "case " << n;
    EXPECT_FALSE(skipped) << "case " << n;
    if (std::isfinite(sampled)) {
      const double skip_at = std::max(floor, sampled + 0.5);  // coarse samples: a margin above them
      EXPECT_EQ(region_floor(*c.face, kIdentity, c.other, kIdentity, 30, 20, skip_at, &skipped), 0.0) << "case " << n;
      EXPECT_TRUE(skipped) << "case " << n;
    }
  }
  EXPECT_GE(positive, 8);
  // A tilted axis has no radial distance in the plane: no floor.
  Analytic tilted = cylinder(3, 4, 2.0);
  tilted.axis = {std::sin(1e-3), 0, std::cos(1e-3)};
  EXPECT_EQ(region_floor(top(pm), kIdentity, tilted, kIdentity, 30, 20), 0.0);
}

TEST(Continuum, DecisionsAgreeWithTheInterval) {
  // The pin in its hole (0.5 all round) decided at several minimum clearances; a far pair
  // decided by its boxes' distance in the traversal.
  const Fit pin = fits()[0];
  const auto a = body(pin.outer), b = body(pin.inner);
  const DistanceResult full = distance(*a, *b);
  for (const double x : {0.0, 0.3, 0.5, 0.5 + 1e-3, 1.0}) {
    DistanceRequest req;
    req.minimum_clearance = x;
    const DistanceResult r = distance(*a, *b, req);
    SCOPED_TRACE(x);
    EXPECT_LE(r.lower, full.upper + 1e-12);
    EXPECT_GE(r.upper, full.lower - 1e-12);
    const Decision expected = x - full.tolerance <= 0.5 ? Decision::passes : Decision::fails;  // within the tolerance of 0.5: passes
    EXPECT_EQ(r.decision, expected) << r.stop_reason() << " [" << r.lower << ", " << r.upper << "]";
  }
  const auto far = body(BRepBuilderAPI_Transform(pin.inner, gp_Trsf(), true).Shape());
  compute::Motion away = kIdentity;
  away[9] = 100;
  set_placement(*far, away);
  DistanceRequest req;
  req.minimum_clearance = 1;
  const DistanceResult r = distance(*a, *far, req);
  EXPECT_EQ(r.decision, Decision::passes);
  EXPECT_GE(r.lower, 1.0 - r.tolerance);  // decided to within the tolerance
  EXPECT_LE(r.lower, 100.0);
}

}  // namespace clearance::test
