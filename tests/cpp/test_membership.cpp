// The classification in the core (clearance/membership.h): ray-parity membership
// against OCCT's classifier on solids away from their surfaces, and the pair proofs
// (interference by a common inner point, containment, clear) on pairs whose class is
// known by construction, none of them ever clear when they touch or overlap.
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepClass3d_SolidClassifier.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "clearance/measure.h"
#include "clearance/membership.h"
#include "clearance/shape_io.h"
#include "compute/motion.h"
#include "models.h"
#include "prepare/body.h"

namespace clearance::test {

namespace {

std::shared_ptr<brep::PreparedShape> prepared(const TopoDS_Shape& s) { return brep::prepare_shape(s, {}); }

TopoDS_Shape moved(const TopoDS_Shape& s, double x, double y, double z) {
  gp_Trsf t;
  t.SetTranslation(gp_Vec(x, y, z));
  return BRepBuilderAPI_Transform(s, t, true).Shape();
}

struct Tally {
  int agree = 0, undetermined = 0, disagree = 0, floor_dropped = 0;
};

// Random points in the shape's box, grown a fifth: those farther than 1e-3 of the size
// from the surface (certified by the core) compared with BRepClass3d.
Tally compare_with_occt(const brep::PreparedShape& s, int points, unsigned seed) {
  Tally t;
  Vec3 lo, hi;
  if (!placed_faces_box(*s.body, lo, hi)) return t;
  const Vec3 grow = 0.1 * (hi - lo);
  lo = lo - grow;
  hi = hi + grow;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const double margin = 1e-3 * model_of(*s.body).size;
  for (int k = 0; k < points; ++k) {
    const Vec3 p{lo.x + u(rng) * (hi.x - lo.x), lo.y + u(rng) * (hi.y - lo.y), lo.z + u(rng) * (hi.z - lo.z)};
    DistanceRequest q;
    q.minimum_clearance = 2 * margin;
    if (distance(p, *s.body, q).decision != Decision::passes) continue;
    BRepClass3d_SolidClassifier c(s.shape, gp_Pnt(p.x, p.y, p.z), 1e-7);
    const Membership m = membership(*s.body, p);
    // The vote taken in two steps (a screen, then the proof from its rays) is the same
    // vote; with a floor below the point's distance it decides the same, or not at all.
    MembershipVote steps(*s.body, p), floored(*s.body, p, margin);
    steps.run(3, 1);
    EXPECT_EQ(steps.run(6, 2), m);
    const Membership f = floored.run(6, 2);
    if (f != m) {
      EXPECT_EQ(f, Membership::undetermined);
      ++t.floor_dropped;
    }
    if (m == Membership::undetermined) ++t.undetermined;
    else if ((m == Membership::inside) == (c.State() == TopAbs_IN)) ++t.agree;
    else {
      ++t.disagree;
      ADD_FAILURE() << "membership of (" << p.x << ", " << p.y << ", " << p.z << ") differs from OCCT's";
    }
  }
  return t;
}

}  // namespace

TEST(Membership, AgreesWithOcctOnGeneratedAndBundledSolids) {
  std::vector<TopoDS_Shape> shapes;
  for (const NamedShape& s : generated_shapes()) shapes.push_back(s.shape);
  for (const std::string& f : bundled_model_files()) shapes.push_back(brep::read_shape_file(f));
  Tally all;
  int solids = 0;
  for (size_t i = 0; i < shapes.size(); ++i) {
    const auto s = prepared(shapes[i]);
    if (!s->faces_bound_solids) continue;
    ++solids;
    const Tally t = compare_with_occt(*s, 60, unsigned(i));
    all.agree += t.agree;
    all.undetermined += t.undetermined;
    all.disagree += t.disagree;
    all.floor_dropped += t.floor_dropped;
  }
  std::printf("membership on %d solids: %d agree with OCCT, %d undetermined, %d differ\n", solids, all.agree,
              all.undetermined, all.disagree);
  EXPECT_GE(solids, 8);
  EXPECT_EQ(all.disagree, 0);
  EXPECT_GT(all.agree, 300);
  EXPECT_LE(all.undetermined * 50, all.agree) << "more than 2% undetermined";
  EXPECT_LE(all.floor_dropped * 50, all.agree) << "the floor dropped more than 2%";
}

TEST(Membership, FollowsThePlacementAndRefusesTheSurface) {
  const auto s = prepared(BRepPrimAPI_MakeBox(10, 20, 30).Shape());
  EXPECT_EQ(membership(*s->body, {5, 10, 15}), Membership::inside);
  EXPECT_EQ(membership(*s->body, {15, 10, 15}), Membership::outside);
  EXPECT_EQ(membership(*s->body, {5, 10, 30}), Membership::undetermined);  // on its top face
  // In the plane of a plate's top face, in its hole: every ray leaves the plane there.
  const TopoDS_Shape plate = BRepAlgoAPI_Cut(BRepPrimAPI_MakeBox(20, 20, 5).Shape(),
                                             BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(10, 10, -1), gp_Dir(0, 0, 1)), 3, 7).Shape())
                                 .Shape();
  const auto holed = prepared(plate);
  EXPECT_EQ(membership(*holed->body, {10, 10, 5}), Membership::outside);
  EXPECT_EQ(membership(*holed->body, {11, 9, 0}), Membership::outside);
  EXPECT_EQ(membership(*holed->body, {2, 3, 5}), Membership::undetermined);  // on the top face
  EXPECT_EQ(membership(*s->body, {NAN, 0, 0}), Membership::undetermined);
  set_placement(*s->body, {0, -1, 0, 1, 0, 0, 0, 0, 1, 100, 0, 0});  // a quarter turn about z, then 100 along x
  EXPECT_EQ(membership(*s->body, {95, 5, 15}), Membership::inside);
  EXPECT_EQ(membership(*s->body, {5, 10, 15}), Membership::outside);
}

namespace {

brep::Measurement measured(const TopoDS_Shape& a, const TopoDS_Shape& b) {
  return brep::measure(*prepared(a), *prepared(b), {}, false);
}

bool inside_shape(const TopoDS_Shape& s, const Vec3& p) {
  return BRepClass3d_SolidClassifier(s, gp_Pnt(p.x, p.y, p.z), 1e-7).State() == TopAbs_IN;
}

}  // namespace

// Interference proven by a point inside both, deeper than the tolerance: boxes pushed
// 5 into each other, a copy on itself, a stud pressed 5 and 0.001 into a plate.
TEST(ContactProof, InterferenceHasACommonInnerPoint) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(10, 10, 10).Shape();
  const TopoDS_Shape plate = BRepPrimAPI_MakeBox(gp_Pnt(-20, -20, -10), 40, 40, 10).Shape();
  auto stud = [](double pressed) {
    return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -pressed), gp_Dir(0, 0, 1)), 0.5, 8).Shape();
  };
  const struct {
    const char* name;
    TopoDS_Shape a, b;
  } cases[] = {{"boxes 5 deep", box, moved(box, 5, 3, 2)},
               {"a copy on itself", box, box},
               {"stud 5 into a plate", stud(5), plate},
               {"stud 0.001 into a plate", stud(0.001), plate}};
  for (const auto& c : cases) {
    const brep::Measurement m = measured(c.a, c.b);
    EXPECT_EQ(m.classification.status, ContactStatus::interference) << c.name;
    EXPECT_TRUE(m.classification.by_core) << c.name;
    EXPECT_GT(m.classification.depth, m.distance.tolerance) << c.name;
    const Vec3 p = m.classification.inner_point;
    EXPECT_TRUE(inside_shape(c.a, p) && inside_shape(c.b, p)) << c.name << " (" << p.x << ", " << p.y << ", " << p.z << ")";
  }
}

// Apart: a face inside the other is containment, either way round; otherwise clear.
// Touching across a plane is contact, proven in the core; so is a pin fitted in its
// hole, which no plane separates (the shell separator, PinsInHolesByTheShell).
TEST(ContactProof, ContainmentClearAndContact) {
  const TopoDS_Shape big = BRepPrimAPI_MakeBox(gp_Pnt(-10, -10, -10), 20, 20, 20).Shape();
  const TopoDS_Shape small = BRepPrimAPI_MakeBox(gp_Pnt(-1, -1, -1), 2, 2, 2).Shape();
  const TopoDS_Shape hollow = BRepAlgoAPI_Cut(big, BRepPrimAPI_MakeBox(gp_Pnt(-5, -5, -5), 10, 10, 10).Shape()).Shape();
  for (const auto& [a, b, status, name] :
       {std::tuple{small, big, ContactStatus::containment, "small in big"},
        std::tuple{big, small, ContactStatus::containment, "big around small"},
        std::tuple{small, hollow, ContactStatus::clear, "small in the hollow's void"},
        std::tuple{small, moved(small, 5, 0, 0), ContactStatus::clear, "apart"},
        std::tuple{small, moved(small, 2, 0.5, 0), ContactStatus::contact, "face to face"},
        std::tuple{moved(small, 0.3, 2, 11), big, ContactStatus::contact, "resting on a big face"}}) {
    const brep::Measurement m = measured(a, b);
    EXPECT_EQ(m.classification.status, status) << name;
    EXPECT_TRUE(m.classification.by_core) << name;
  }
  const TopoDS_Shape block = BRepPrimAPI_MakeBox(gp_Pnt(-5, -5, 0), 10, 10, 10).Shape();
  const gp_Ax2 up(gp_Pnt(0, 0, -2), gp_Dir(0, 0, 1));
  const TopoDS_Shape holed = BRepAlgoAPI_Cut(block, BRepPrimAPI_MakeCylinder(up, 2.5, 20).Shape()).Shape();
  const brep::Measurement pin = measured(BRepPrimAPI_MakeCylinder(up, 2.5, 20).Shape(), holed);
  EXPECT_EQ(pin.classification.status, ContactStatus::contact);
  EXPECT_TRUE(pin.classification.by_core);
}

namespace {

TopoDS_Shape fused(const TopoDS_Shape& a, const TopoDS_Shape& b) {
  ShapeUpgrade_UnifySameDomain unify(BRepAlgoAPI_Fuse(a, b).Shape());
  unify.Build();
  return unify.Shape();
}

TopoDS_Shape nurbs(const TopoDS_Shape& s) { return BRepBuilderAPI_NurbsConvert(s).Shape(); }

}  // namespace

// A pin in its hole touches along a cylinder, where no plane keeps the two apart: the
// shell separator (query/membership/shell_separator.h) proves the contact in the
// core, for OCCT's cylinders and for the rational B-splines a STEP exporter writes
// (recognized with their deviation, model/surface_fit.h): a pin through a block, a
// bolt whose head rests on it, a nut on a long pin, a nut on a bolt's shank, a pin at
// the bottom of a blind hole. A pin a thousandth too thick, off the hole's axis, or
// pressed into the hole's bottom, interferes: never contact, never clear.
TEST(ContactProof, PinsInHolesByTheShell) {
  const TopoDS_Shape block = BRepPrimAPI_MakeBox(gp_Pnt(-5, -5, 0), 10, 10, 10).Shape();
  auto cylinder = [](double r, double x, double z, double h) {
    return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, 0, z), gp_Dir(0, 0, 1)), r, h).Shape();
  };
  const TopoDS_Shape holed = BRepAlgoAPI_Cut(block, cylinder(2.5, 0, -2, 20)).Shape();
  auto bolt = [&](double r, double x) { return fused(cylinder(r, x, -6, 16), cylinder(4, x, 10, 2)); };
  const TopoDS_Shape nut = BRepAlgoAPI_Cut(cylinder(5, 0, -5, 3), cylinder(2.5, 0, -6, 5)).Shape();
  const TopoDS_Shape blind = BRepAlgoAPI_Cut(block, cylinder(2.5, 0, 4, 10)).Shape();  // a hole's bottom at z 4
  for (bool converted : {false, true}) {
    auto as = [&](const TopoDS_Shape& s) { return converted ? nurbs(s) : s; };
    const struct {
      const char* name;
      TopoDS_Shape a, b;
      bool touching;
    } cases[] = {{"pin through a block", cylinder(2.5, 0, -2, 20), holed, true},
                 {"bolt resting on the block", bolt(2.5, 0), holed, true},
                 {"nut on a long pin", cylinder(2.5, 0, -8, 20), nut, true},
                 {"nut on a bolt's shank", bolt(2.5, 0), nut, true},
                 {"pin at the bottom of a blind hole", cylinder(2.5, 0, 4, 10), blind, true},
                 {"pin pressed 0.01 into a blind hole's bottom", cylinder(2.5, 0, 3.99, 10), blind, false},
                 {"pin a thousandth thick", cylinder(2.501, 0, -2, 20), holed, false},
                 {"pin off the axis", cylinder(2.5, 1e-3, -2, 20), holed, false},
                 {"bolt a thousandth thick", bolt(2.501, 0), holed, false}};
    for (const auto& c : cases) {
      const std::string name = std::string(c.name) + (converted ? " (B-splines)" : "");
      const brep::Measurement m = measured(as(c.a), as(c.b));
      if (c.touching) {
        EXPECT_EQ(m.classification.status, ContactStatus::contact) << name;
        EXPECT_TRUE(m.classification.by_core) << name;
      } else {
        EXPECT_EQ(m.classification.status, ContactStatus::interference) << name;
      }
    }
  }
}

// A pin pressed sideways into a bore a little wider than itself overlaps it in a
// crescent a few hundredths deep and some millimetres wide along the bore: every
// straight line from where the two cylinders cross leaves it at once. The core finds
// its inside on the faces themselves (the pin's point deepest behind the bore's face):
// interference, proven with a common inner point, not left to OCCT. So for their
// B-spline forms.
TEST(ContactProof, ACrescentOfAPinPressedIntoItsBore) {
  const TopoDS_Shape block = BRepPrimAPI_MakeBox(gp_Pnt(-5, -5, 0), 10, 10, 10).Shape();
  auto cylinder = [](double r, double x, double z, double h) {
    return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, 0, z), gp_Dir(0, 0, 1)), r, h).Shape();
  };
  const TopoDS_Shape bored = BRepAlgoAPI_Cut(block, cylinder(2.52, 0, -2, 20)).Shape();
  for (bool converted : {false, true})
    for (double off : {0.03, 0.05, 0.1}) {
      const std::string name = "pin " + std::to_string(off) + " off the bore's axis" + (converted ? " (B-splines)" : "");
      const TopoDS_Shape pin = cylinder(2.5, off, -2, 20);
      const brep::Measurement m = converted ? measured(nurbs(pin), nurbs(bored)) : measured(pin, bored);
      EXPECT_EQ(m.classification.status, ContactStatus::interference) << name;
      EXPECT_TRUE(m.classification.by_core) << name;
      const Vec3 p = m.classification.inner_point;
      EXPECT_TRUE(inside_shape(pin, p) && inside_shape(bored, p)) << name << " (" << p.x << ", " << p.y << ", " << p.z << ")";
    }
}

// The translation depth, against depths worked out by hand: a stud pressed 5 and
// 0.001 into a plate comes free 5 and 0.001 up (the direction the boxes part
// soonest); a cube sunk to its centre in a plate tilted 30 degrees comes free lifted
// 1 + tan 30 (its lowest corner is (sin 30 + cos 30) below the plane, which a lift of
// s raises by s cos 30).
TEST(ContactProof, TranslationDepthByHand) {
  const TopoDS_Shape plate = BRepPrimAPI_MakeBox(gp_Pnt(-20, -20, -10), 40, 40, 10).Shape();
  auto stud = [](double pressed) {
    return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -pressed), gp_Dir(0, 0, 1)), 0.5, 8).Shape();
  };
  gp_Trsf tilt;
  tilt.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(1, 0, 0)), M_PI / 6);
  const TopoDS_Shape tilted = BRepBuilderAPI_Transform(plate, tilt, true).Shape();
  const TopoDS_Shape cube = BRepPrimAPI_MakeBox(gp_Pnt(-1, -1, -1), 2, 2, 2).Shape();
  const struct {
    const char* name;
    TopoDS_Shape a, b;
    Vec3 direction;
    double depth;
  } cases[] = {{"stud 5 into a plate", stud(5), plate, {0, 0, 0}, 5},
               {"stud 0.001 into a plate", stud(0.001), plate, {0, 0, 0}, 0.001},
               {"cube in a tilted plate", cube, tilted, {0, 0, 1}, 1 + std::tan(M_PI / 6)}};
  for (const auto& c : cases) {
    const auto a = prepared(c.a), b = prepared(c.b);
    const brep::Measurement m = brep::measure(*a, *b, {}, false, &c.direction);
    ASSERT_EQ(m.classification.status, ContactStatus::interference) << c.name;
    const Depth& d = m.depth;
    ASSERT_TRUE(d.interferes) << c.name;
    EXPECT_TRUE(d.tolerance_reached) << c.name << ": [" << d.lower << ", " << d.upper << "]";
    EXPECT_LE(d.lower, c.depth) << c.name;
    EXPECT_GE(d.upper, c.depth) << c.name;
    EXPECT_LE(d.upper - d.lower, d.tolerance) << c.name;
    EXPECT_NEAR(d.direction.z, 1.0, 1e-12) << c.name;
    std::printf("%s: depth [%.9g, %.9g] along (%g, %g, %g), %d queries\n", c.name, d.lower, d.upper, d.direction.x,
                d.direction.y, d.direction.z, d.queries);
  }
  // Not interfering: no depth.
  const auto a = prepared(cube), b = prepared(moved(cube, 3, 0, 0));
  const Vec3 any{0, 0, 0};
  EXPECT_FALSE(brep::measure(*a, *b, {}, false, &any).depth.interferes);
}

// The overlap on request: the common volume of interfering and nested solids, within
// 1e-6 of the exact one (boxes pushed 5, 7 and 8 into each other: 5 x 7 x 8; a box
// inside another: its own); a Boolean stopped at its time limit says so.
TEST(Overlap, VolumeOnRequestAndItsTimeLimit) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(10, 10, 10).Shape();
  const TopoDS_Shape small = BRepPrimAPI_MakeBox(gp_Pnt(2, 3, 4), 2, 3, 4).Shape();
  for (const auto& [b, volume] : {std::pair{moved(box, 5, 3, 2), 5.0 * 7 * 8}, std::pair{small, 24.0}}) {
    const brep::Measurement m = brep::measure(*prepared(box), *prepared(b), {}, true);
    EXPECT_TRUE(m.classification.by_core);
    EXPECT_NEAR(m.classification.overlap_volume, volume, 1e-6 * volume);
    EXPECT_EQ(m.classification.overlap_problem, "");
  }
  EXPECT_LT(brep::measure(*prepared(box), *prepared(moved(box, 11, 0, 0)), {}, true).classification.overlap_volume, 0);
  DistanceRequest hurried;
  hurried.time_limit = 1e-9;
  const brep::Measurement m = brep::measure(*prepared(box), *prepared(moved(box, 5, 3, 2)), hurried, true);
  EXPECT_EQ(m.classification.status, ContactStatus::interference);
  EXPECT_LT(m.classification.overlap_volume, 0);
  EXPECT_NE(m.classification.overlap_problem.find("stopped"), std::string::npos) << m.classification.overlap_problem;
}

}  // namespace clearance::test
