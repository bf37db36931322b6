// Certified distance against oracles: closed forms (spheres, planes, the
// centre of a sphere), dense sampling of the exact surfaces (lower <= sampled
// minimum), OCCT evaluation of the witnesses at the returned (u, v), and
// BRepExtrema_DistShapeShape (our upper <= its distance + tolerance).
#include <BRepAdaptor_Curve.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRep_Builder.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Circ.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>

#include <chrono>
#include <functional>

#include "clearance/devices.h"
#include "clearance/distance.h"
#include "clearance/trims.h"
#include "query/refinement/patch.h"
#include "compute_util.h"

namespace clearance::test {

namespace {

gp_Trsf to_trsf(const compute::Motion& m) {
  gp_Trsf t;
  t.SetValues(m[0], m[1], m[2], m[9], m[3], m[4], m[5], m[10], m[6], m[7], m[8], m[11]);
  return t;
}

struct Placed {
  TopoDS_Shape shape;          // the OCCT shape at its placement
  std::shared_ptr<Body> body;  // prepared, placed
};

Placed place(const TopoDS_Shape& s, const compute::Motion& m, const std::string& device = "") {
  Placed p;
  p.body = prepare_on(brep::model_from_shape(s), device);
  set_placement(*p.body, m);
  p.shape = BRepBuilderAPI_Transform(s, to_trsf(m), true).Shape();
  return p;
}

const compute::Motion kIdentity{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};

compute::Motion translation(double x, double y, double z) { return {1, 0, 0, 0, 1, 0, 0, 0, 1, x, y, z}; }

// The witness evaluated by OCCT on the original face at the returned (u, v), placed.
gp_Pnt occt_point(const Placed& p, const Witness& w) {
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(p.shape, TopAbs_FACE, faces);
  const TopoDS_Face f = TopoDS::Face(faces(w.face_id));
  return BRep_Tool::Surface(f)->Value(w.uv.x, w.uv.y);
}

// The witness lies in OCCT's face: the model's face is trimmed by polylines within
// their loop's deviation of the exact pcurves (clearance/model.h), so a witness of the
// model lies inside OCCT's face or that close to its edge (brep/witness_check.h moves
// it onto the face for the user).
bool occt_inside(const Placed& p, const Witness& w) {
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(p.shape, TopAbs_FACE, faces);
  const Face& f = p.body->model().faces[w.face];
  double deviation = 0;
  for (const TrimLoop& l : f.loops) deviation = std::max(deviation, l.deviation);
  // (s, t) to (u, v): the map's stretch over the face (1 for planes and B-splines).
  const Vec2 a = f.param_map.to_original({w.st.x - 1e-6, w.st.y - 1e-6}), b = f.param_map.to_original({w.st.x + 1e-6, w.st.y + 1e-6});
  const double stretch = std::max(std::fabs(b.x - a.x), std::fabs(b.y - a.y)) / 2e-6;
  const double tol = std::max(1e-6, 1.01 * deviation * stretch);
  const TopAbs_State s = BRepClass_FaceClassifier(TopoDS::Face(faces(w.face_id)), gp_Pnt2d(w.uv.x, w.uv.y), tol).State();
  return s == TopAbs_IN || s == TopAbs_ON;
}

double dist(const Vec3& a, const gp_Pnt& b) { return std::hypot(a.x - b.X(), a.y - b.Y(), a.z - b.Z()); }

// A witness that names an edge lies on it at the returned t.
void expect_on_edge(const Placed& p, const Witness& w) {
  if (!w.edge_id) return;
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(p.shape, TopAbs_EDGE, edges);
  const gp_Pnt q = BRepAdaptor_Curve(TopoDS::Edge(edges(w.edge_id))).Value(w.t);
  EXPECT_LE(dist(w.point, q), 1e-7 * (1 + p.body->model().size)) << "Edge" << w.edge_id;
}

// Every certificate check that does not need a closed form.
// `converges`: the case must reach the tolerance. Minima on curved trim edges
// do not yet (the refinement converges there only linearly); their certificate
// must still hold.
void check_result(const std::string& name, const DistanceResult& r, const Placed* a, const Placed& b,
                  bool converges = true, double brep_extrema = NAN) {
  SCOPED_TRACE(name);
  EXPECT_LE(r.lower, r.upper);
  if (converges) {
    EXPECT_TRUE(r.tolerance_reached) << r.stop_reason() << " gap " << r.upper - r.lower << " tol " << r.tolerance;
    EXPECT_LE(r.upper - r.lower, r.tolerance * (1 + 1e-9));
  }
  EXPECT_NEAR(norm(r.w1.point - r.w2.point), r.upper, 1e-12 * (1 + r.upper));
  // The witnesses lie on the original faces at the returned (u, v), inside them.
  const double scale = 1e-9 * (1 + b.body->model().size);
  EXPECT_LE(dist(r.w2.point, occt_point(b, r.w2)), scale);
  EXPECT_TRUE(occt_inside(b, r.w2)) << "Face" << r.w2.face_id << " at (" << r.w2.uv.x << ", " << r.w2.uv.y << ")";
  expect_on_edge(b, r.w2);
  if (a) {
    EXPECT_LE(dist(r.w1.point, occt_point(*a, r.w1)), scale);
    EXPECT_TRUE(occt_inside(*a, r.w1)) << "Face" << r.w1.face_id << " at (" << r.w1.uv.x << ", " << r.w1.uv.y << ")";
    expect_on_edge(*a, r.w1);
    double value = brep_extrema;
    if (std::isnan(value)) {
      BRepExtrema_DistShapeShape ext(a->shape, b.shape);
      ASSERT_TRUE(ext.IsDone());
      value = ext.Value();
    }
    EXPECT_LE(r.upper, value + r.tolerance) << "above BRepExtrema";
    EXPECT_LE(r.lower, value + 1e-9 * (1 + value)) << "lower above a distance BRepExtrema's points realise";
    if (r.upper < value - r.tolerance)
      std::printf("  %s: ours %.9g below BRepExtrema %.9g\n", name.c_str(), r.upper, value);
  }
}

}  // namespace

TEST(Distance, TwoSpheres) {
  const TopoDS_Shape s1 = BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 0), 5).Shape();
  const TopoDS_Shape s2 = BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 0), 3).Shape();
  for (const std::string& device : available_devices()) {
    const Placed a = place(s1, kIdentity, device), b = place(s2, translation(7, 6, -2), device);
    const DistanceResult r = distance(*a.body, *b.body);
    const double exact = std::sqrt(49.0 + 36 + 4) - 8;
    EXPECT_LE(r.lower, exact + 1e-12);
    EXPECT_GE(r.upper, exact - 1e-12);
    check_result("spheres on " + device, r, &a, b);
  }
}

TEST(Distance, ASeedStartsTheSearchAndChangesNoAnswer) {
  // Two spheres: the answer from the last witnesses as a seed (after a small move), from a
  // seed on the far sides, and from a seed naming no face, all certified and alike.
  const TopoDS_Shape s1 = BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 0), 5).Shape();
  const TopoDS_Shape s2 = BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 0), 3).Shape();
  const Placed a = place(s1, kIdentity, "cpu"), b = place(s2, translation(7, 6, -2), "cpu");
  const DistanceResult first = distance(*a.body, *b.body);
  set_placement(*b.body, translation(7.1, 6, -2));
  const double exact = std::sqrt(7.1 * 7.1 + 36 + 4) - 8;
  DistanceRequest seeded;
  seeded.seed_face_a = first.w1.face, seeded.seed_st_a = first.w1.st;
  seeded.seed_face_b = first.w2.face, seeded.seed_st_b = first.w2.st;
  DistanceRequest far = seeded;
  far.seed_st_a = {1 - first.w1.st.x, 1 - first.w1.st.y};
  DistanceRequest none = seeded;
  none.seed_face_a = 99;  // no such face: no seed
  const DistanceResult plain = distance(*a.body, *b.body);
  for (const DistanceRequest* req : {&seeded, &far, &none}) {
    const DistanceResult r = distance(*a.body, *b.body, *req);
    EXPECT_LE(r.lower, exact + 1e-12);
    EXPECT_GE(r.upper, exact - 1e-12);
    EXPECT_TRUE(r.tolerance_reached);
    EXPECT_NEAR(r.upper, plain.upper, plain.tolerance);
  }
  // The seeded query's first search is the seed's: it starts from the witnesses' faces.
  EXPECT_GE(distance(*a.body, *b.body, seeded).stats.polishes, 1);
}

TEST(Distance, LeftOutFacesBoundTheLowerBound) {
  // A box whose model lost a face (as when a face cannot be converted): the face's
  // box, 0.3 from the other body where the rest is 5 away, holds the lower bound
  // down, and the result says it could not see there. Far away, it changes nothing.
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(10, 10, 10).Shape();
  for (const double gap : {0.3, 50.0}) {
    Model m = brep::model_from_shape(box);
    m.faces.pop_back();  // Face6, z = 10
    m.failed.push_back({"Face6", "left out for the test", {0, 0, 10}, {10, 10, 10 + 5 - gap}});
    const auto a = prepare_on(m, "");
    const Placed b = place(BRepPrimAPI_MakeBox(10, 10, 10).Shape(), translation(0, 0, 15));
    const DistanceResult r = distance(*a, *b.body);
    if (gap < 5) {
      EXPECT_LE(r.lower, gap + 1e-12);
      EXPECT_FALSE(r.tolerance_reached);
      EXPECT_EQ(r.stop, StopReason::faces_left_out);
    } else {
      EXPECT_TRUE(r.tolerance_reached) << r.stop_reason();
      EXPECT_NEAR(r.lower, 5.0, r.tolerance);
    }
  }
  // An element whose box is unknown (infinite) leaves nothing certified above 0.
  Model m = brep::model_from_shape(box);
  m.failed.push_back({"Face7", "no box either"});
  const Placed b = place(BRepPrimAPI_MakeBox(10, 10, 10).Shape(), translation(0, 0, 15));
  EXPECT_EQ(distance(*prepare_on(m, ""), *b.body).lower, 0.0);
}

TEST(Distance, ParallelPlanes) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(10, 10, 10).Shape();
  const Placed a = place(box, kIdentity), b = place(box, translation(3, 4, 10.25));
  const DistanceResult r = distance(*a.body, *b.body);
  EXPECT_LE(r.lower, 0.25);
  EXPECT_GE(r.upper, 0.25 - 1e-12);
  check_result("stacked boxes", r, &a, b);
}

TEST(Distance, PointToSphere) {
  const Placed s = place(BRepPrimAPI_MakeSphere(gp_Pnt(1, 2, 3), 4).Shape(), kIdentity);
  struct Case { Vec3 p; double d; const char* what; };
  const Case cases[] = {{{1, 2, 30}, 23, "far"}, {{1, 2, 7.5}, 0.5, "near"}, {{1, 2, 3}, 4, "centre: every point is closest"},
                        {{1 + 4 / std::sqrt(3.0), 2 + 4 / std::sqrt(3.0), 3 + 4 / std::sqrt(3.0)}, 0, "on the surface"}};
  for (const Case& c : cases) {
    // At the centre every surface point is a minimum: refining the whole sphere to
    // 1e-6 would take millions of patches, so that case asks for 1e-4.
    DistanceRequest req;
    if (c.d == 4) req.relative_tolerance = 1e-4;
    const DistanceResult r = distance(c.p, *s.body, req);
    EXPECT_LE(r.lower, c.d + 1e-12) << c.what;
    EXPECT_GE(r.upper, c.d - 1e-12) << c.what;
    check_result(c.what, r, nullptr, s);
    EXPECT_EQ(r.w1.face, -1);
  }
}

TEST(Distance, PointToCylinderAxis) {
  const Placed s = place(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 2, 10).Shape(), kIdentity);
  const DistanceResult r = distance(Vec3{0, 0, 5}, *s.body);  // on the axis: a circle of minima
  EXPECT_LE(r.lower, 2.0 + 1e-12);
  EXPECT_GE(r.upper, 2.0 - 1e-12);
  check_result("cylinder axis", r, nullptr, s);
}

TEST(Distance, FreeformPairsAgainstDenseSampling) {
  // Generated freeform faces against each other at several placements.
  const auto shapes = generated_shapes();
  std::vector<TopoDS_Shape> picks;
  for (const auto& s : shapes)
    if (s.name == "bspline" || s.name == "bspline_rational_part" || s.name == "bezier_rational" || s.name == "revolution" ||
        s.name == "filleted_block")
      picks.push_back(s.shape);
  std::mt19937 rng(4);
  int cases = 0;
  for (size_t i = 0; i < picks.size(); ++i)
    for (size_t j = 0; j < picks.size(); ++j) {
      const compute::Motion m = random_motion(rng, 60);
      const Placed a = place(picks[i], kIdentity), b = place(picks[j], m);
      const DistanceResult r = distance(*a.body, *b.body);
      check_result("freeform " + std::to_string(i) + "-" + std::to_string(j), r, &a, b);
      // Dense sampling of both bodies' exact surfaces: an upper bound of the true minimum.
      double sampled = INFINITY;
      std::vector<Vec3> pb;
      for (size_t fi = 0; fi < b.body->model().faces.size(); ++fi)
        for (int u = 0; u <= 40; ++u)
          for (int v = 0; v <= 40; ++v) {
            const auto& s = b.body->model().faces[fi].surface;
            const Vec2 st{s.u_min() + (s.u_max() - s.u_min()) * u / 40, s.v_min() + (s.v_max() - s.v_min()) * v / 40};
            if (inside_trims(b.body->model().faces[fi], st)) pb.push_back(placed_point(*b.body, int(fi), st.x, st.y));
          }
      for (size_t fi = 0; fi < a.body->model().faces.size(); ++fi)
        for (int u = 0; u <= 40; ++u)
          for (int v = 0; v <= 40; ++v) {
            const auto& s = a.body->model().faces[fi].surface;
            const Vec2 st{s.u_min() + (s.u_max() - s.u_min()) * u / 40, s.v_min() + (s.v_max() - s.v_min()) * v / 40};
            if (!inside_trims(a.body->model().faces[fi], st)) continue;
            const Vec3 p = placed_point(*a.body, int(fi), st.x, st.y);
            for (const Vec3& q : pb) sampled = std::min(sampled, norm(p - q));
          }
      EXPECT_LE(r.lower, sampled + 1e-12) << "lower above a sampled distance";
      ++cases;
    }
  EXPECT_EQ(cases, 25);
}

}  // namespace clearance::test

namespace clearance::test {

namespace {

std::vector<TopoDS_Shape> solids_of(const TopoDS_Shape& s) {
  std::vector<TopoDS_Shape> out;
  for (TopExp_Explorer e(s, TopAbs_SOLID); e.More(); e.Next()) out.push_back(e.Current());
  return out;
}

double seconds(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One pair at one placement: the certificate checks, and a table row against BRepExtrema.
void solid_pair(const std::string& name, const TopoDS_Shape& s1, const TopoDS_Shape& s2, const compute::Motion& m2,
                bool strict = true) {
  const Placed a = place(s1, kIdentity), b = place(s2, m2);
  DistanceResult r;
  DistanceRequest req;
  req.max_pairs = 250'000;  // bounds the test's time; a pair that needs more says so below
  const double ours = seconds([&] { r = distance(*a.body, *b.body, req); });
  double ext = 0;
  const double theirs = seconds([&] { ext = BRepExtrema_DistShapeShape(a.shape, b.shape).Value(); });
  std::printf("  %-34s ours [%.9g, %.9g] %7.3f s  BRepExtrema %.9g %7.3f s  %s%s\n", name.c_str(), r.lower, r.upper,
              ours, ext, theirs, r.upper < ext - r.tolerance ? "ours lower " : "",
              r.tolerance_reached ? "" : ("(" + r.stop_reason() + ")").c_str());
  // Known limit: planar faces with curved trims facing each other keep the trim
  // polylines' allowance in their bound and may stop at the cap within a few
  // tolerances; everything else must meet the tolerance.
  const bool capped = !r.tolerance_reached && (r.stop == StopReason::traversal_pair_cap || r.stop == StopReason::refinement_pair_cap);
  if (capped && strict) {
    EXPECT_LE(r.upper - r.lower, 4 * r.tolerance) << name << ": " << r.stop_reason();
  }
  check_result(name, r, &a, b, strict && !capped, ext);
}

}  // namespace

// The oracle suite on real solids: every bundled one-solid model against a copy
// of itself in random placements, 51 in all: certified to the tolerance,
// witnesses on the faces, at or below BRepExtrema (the cases where BRepExtrema
// is above ours are printed).
TEST(Distance, BundledSolidsAgainstMovedCopies) {
  std::mt19937 rng(11);
  int placements = 0;
  for (const std::string& path : bundled_model_files()) {
    const TopoDS_Shape shape = brep::read_shape_file(path);
    const auto solids = solids_of(shape);
    if (solids.size() != 1) continue;
    const Model m = brep::model_from_shape(shape);
    for (int k = 0; k < 17; ++k, ++placements) {
      compute::Motion motion = random_motion(rng, 0.6 * m.size);
      solid_pair(path.substr(path.find("data/") + 5) + " #" + std::to_string(k), shape, shape, motion);
    }
  }
  EXPECT_GE(placements, 50);
}

// Every level of both traversals and every refinement round on the OpenCL device
// (device_min_pairs = 0), whose tables each backend holds once per traversal and whose
// patches once per refinement: the same certified intervals as on the host, at
// placements that move the bodies between queries.
TEST(Distance, DeviceLevelsAndRoundsAgreeWithTheHost) {
  if (list_devices().devices.size() < 2) GTEST_SKIP() << "no OpenCL device here";
  const auto shapes = generated_shapes();
  const Model a = brep::model_from_shape(shapes[0].shape), b = brep::model_from_shape(shapes[7].shape);
  const auto da = prepare_on(a, "opencl"), db = prepare_on(b, "opencl");
  const auto ca = prepare_on(a, "cpu"), cb = prepare_on(b, "cpu");
  DistanceRequest on_device, on_host;
  on_device.device_min_pairs = 0;
  on_device.tolerance = on_host.tolerance = 1e-9 * (a.size + b.size);  // tight: the patches split
  long rounds = 0;
  std::mt19937 rng(4);
  for (int k = 0; k < 4; ++k) {
    const compute::Motion m = random_motion(rng, 0.8 * (a.size + b.size));
    set_placement(*db, m);
    set_placement(*cb, m);
    const DistanceResult x = distance(*da, *db, on_device), y = distance(*ca, *cb, on_host);
    EXPECT_TRUE(x.tolerance_reached && y.tolerance_reached) << k;
    EXPECT_LE(x.lower, y.upper) << k;
    EXPECT_LE(y.lower, x.upper) << k;
    EXPECT_NEAR(x.upper, y.upper, x.tolerance) << k;
    EXPECT_GT(x.stats.pairs_per_level.size(), 1u) << "the traversal went below its first level";
    EXPECT_GT(x.stats.pairs_bounded, 0) << k;
    EXPECT_EQ(x.stats.pairs_bounded, y.stats.pairs_bounded) << k;
    rounds += x.stats.refinements;
  }
  EXPECT_GT(rounds, 0) << "the refinement split on the device";
}

// Needs ../shared/models beside the checkout; skipped without it.
TEST(Distance, SharedSolidPairs) {
  const std::string dir = std::string(CLEARANCE_SHARED_MODELS);
  const char* files[] = {"OCCT/Ball.brep", "OCCT/CrankArm.brep", "gmsh/wrenchnut.stp"};
  if (shared_model_files().empty()) GTEST_SKIP() << "../shared/models not present";
  for (const char* f : files) {
    const auto solids = solids_of(brep::read_shape_file(dir + "/" + f));
    ASSERT_EQ(solids.size(), 2u) << f;
    // As modelled: parts seated in each other (a ball in its socket) are continua of
    // minima, which may stop at a cap; certified all the same.
    solid_pair(std::string(f) + " as modelled", solids[0], solids[1], kIdentity, false);
  }
}


// Issue 25, item 8: a shaft (radius 5) through a collar (a tube of inner radius 6),
// both in one STEP file as FreeCAD writes them. Padded from sketches (a prism of a
// circle, of a ring), their cylinders come back with u from -4.1e-13, which left
// them out of the models (the distance was then certified above 0 only); made as
// cylinders, or mirrored (left-handed frames), they must measure the same 1.0.
TEST(Distance, ShaftThroughCollarFromStep) {
  auto disc = [](double r, double z) {
    const TopoDS_Edge circle = BRepBuilderAPI_MakeEdge(gp_Circ(gp_Ax2(gp_Pnt(0, 0, z), gp_Dir(0, 0, 1)), r)).Edge();
    return BRepBuilderAPI_MakeFace(BRepBuilderAPI_MakeWire(circle).Wire()).Face();
  };
  const TopoDS_Shape padded_shaft = BRepPrimAPI_MakePrism(disc(5, -20), gp_Vec(0, 0, 60)).Shape();
  const TopoDS_Shape padded_collar = BRepPrimAPI_MakePrism(BRepAlgoAPI_Cut(disc(10, 0), disc(6, 0)).Shape(), gp_Vec(0, 0, 20)).Shape();
  const TopoDS_Shape shaft = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -20), gp_Dir(0, 0, 1)), 5, 60).Shape();
  const TopoDS_Shape collar = BRepAlgoAPI_Cut(BRepPrimAPI_MakeCylinder(10, 20).Shape(),
                                              BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -10), gp_Dir(0, 0, 1)), 6, 40).Shape()).Shape();
  gp_Trsf mirror;
  mirror.SetMirror(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(1, 0, 0)));
  auto mirrored = [&](const TopoDS_Shape& s) { return BRepBuilderAPI_Transform(s, mirror, true).Shape(); };
  struct Case {
    std::string name;
    TopoDS_Shape a, b;
  };
  const std::vector<Case> cases = {{"padded", padded_shaft, padded_collar},
                                   {"cylinders", shaft, collar},
                                   {"padded_mirrored", mirrored(padded_shaft), mirrored(padded_collar)}};
  for (const Case& c : cases) {
    TopoDS_Compound both;
    BRep_Builder builder;
    builder.MakeCompound(both);
    builder.Add(both, c.a);
    builder.Add(both, c.b);
    const std::vector<TopoDS_Shape> solids = brep::solids_of(step_round_trip(both, "shaft_collar_" + c.name));
    ASSERT_EQ(solids.size(), 2u) << c.name;
    for (const auto& [name, solid] : {std::pair{c.name + " (in memory)", std::pair{c.a, c.b}},
                                      std::pair{c.name + " (STEP)", std::pair{solids[0], solids[1]}}}) {
      for (const TopoDS_Shape& part : {solid.first, solid.second})
        for (const ElementIssue& f : brep::model_from_shape(part).failed)
          ADD_FAILURE() << name << ": " << f.element << " left out: " << f.reason;
      const Placed a = place(solid.first, kIdentity), b = place(solid.second, kIdentity);
      const DistanceResult r = distance(*a.body, *b.body);
      EXPECT_NE(r.stop, StopReason::faces_left_out) << name;
      EXPECT_LE(r.lower, 1.0 + 1e-12) << name;
      EXPECT_GE(r.upper, 1.0 - 1e-12) << name;
      EXPECT_NEAR(r.lower, 1.0, r.tolerance) << name;
      check_result(name, r, &a, b);
    }
  }
}

}  // namespace clearance::test
