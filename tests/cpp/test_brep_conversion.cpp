// The brep adapter on generated shapes (every surface type), the bundled
// models and, when present, every model in ../shared/models:
//  - our NURBS at random (s, t) lies on OCCT's exact surface at the mapped
//    (u, v), within 1e-9 of the model size; where the conversion keeps the
//    parametrization (B-spline, Bezier, plane) the map is the identity;
//  - our trim polygons classify random UV points like BRepClass_FaceClassifier
//    everywhere outside the recorded deviation band. Where that classifier
//    disagrees, a second OCCT classifier (BRepTopAdaptor_FClass2d) decides:
//    BRepClass_FaceClassifier misjudges some badly scaled faces
//    (gmsh/wing_fuselage.step Face2: u spans 1, v spans 380).
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <gp_Circ.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepTools.hxx>
#include <Geom_Circle.hxx>
#include <Geom_ConicalSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_Line.hxx>
#include <Geom_SphericalSurface.hxx>
#include <Geom_SurfaceOfLinearExtrusion.hxx>
#include <Geom_SurfaceOfRevolution.hxx>
#include <Geom_ToroidalSurface.hxx>
#include <TopExp_Explorer.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Vertex.hxx>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>
#include <set>

#include "brep/model_from_shape.h"
#include "prepare/grid_plan.h"
#include "clearance/shape_io.h"
#include "clearance/trims.h"
#include "models.h"
#include "occt_oracle.h"

namespace clearance::test {

namespace {

constexpr int kSurfaceSamples = 200;
constexpr int kTrimSamples = 200;
constexpr double kRelativeTolerance = 1e-9;

struct Report {
  int faces = 0, converted = 0, trim_points = 0, second_opinions = 0;
  long tighter_segments = 0;  // trim segments whose own bound is under a quarter of their loop's
  double max_deviation = 0;  // relative to the model size
};

bool keeps_parametrization(const std::string& type) {
  return type == "BSpline" || type == "Bezier" || type == "Plane";
}

Report check_model(const std::string& name, const TopoDS_Shape& shape) {
  Report r;
  const Model m = brep::model_from_shape(shape);
  for (const ElementIssue& f : m.failed) ADD_FAILURE() << name << " " << f.element << " not converted: " << f.reason;
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  EXPECT_EQ(m.face_count, faces.Extent());
  r.faces = m.face_count;
  r.converted = int(m.faces.size());
  const double tol = kRelativeTolerance * m.size;
  std::mt19937 rng(2024);

  for (const Face& f : m.faces) {
    const TopoDS_Face face = TopoDS::Face(faces(f.id));
    const Handle(Geom_Surface) exact = BRep_Tool::Surface(face);
    const NurbsSurface& s = f.surface;
    const std::string where = name + " Face" + std::to_string(f.id) + " (" + f.surface_type + ")";
    // An offset of a freeform surface, a swept offset curve: no exact NURBS; they are
    // approximated in their own parameters and say so, with an allowance that holds.
    const bool approximated = f.approximated;
    EXPECT_TRUE(f.param_map.exact) << where;
    if (!approximated) {
      EXPECT_LE(f.conversion_deviation, tol) << where;
      EXPECT_EQ(f.allowance, 0.0) << where;
    } else {
      EXPECT_TRUE(f.surface_type == "Offset" || f.surface_type == "Extrusion" || f.surface_type == "Revolution") << where;
      EXPECT_GE(f.allowance, f.conversion_deviation) << where;
      EXPECT_LE(f.allowance, 1e-8 * m.size) << where << ": a loose approximation";
      EXPECT_TRUE(f.param_map.u.spans.empty() && f.param_map.v.spans.empty()) << where << ": not in its own parameters";
    }
    if (keeps_parametrization(f.surface_type)) {
      EXPECT_TRUE(f.param_map.u.spans.empty() && f.param_map.v.spans.empty()) << where << ": map is not the identity";
    }

    std::uniform_real_distribution<double> ru(s.u_min(), s.u_max()), rv(s.v_min(), s.v_max());
    double worst = 0;
    for (int k = 0; k < kSurfaceSamples; ++k) {
      const double a = ru(rng), b = rv(rng);
      const Vec2 uv = f.param_map.to_original({a, b});
      const Vec3 ours = evaluate(s, a, b);
      const double d = gap(ours, exact->Value(uv.x, uv.y).XYZ());
      worst = std::max(worst, d);
      if (keeps_parametrization(f.surface_type)) {  // same (u, v), same point
        EXPECT_LE(gap(ours, exact->Value(a, b).XYZ()), tol) << where;
      }
    }
    EXPECT_LE(worst, approximated ? f.allowance : tol) << where << ": NURBS leaves the exact surface";
    r.max_deviation = std::max(r.max_deviation, worst / m.size);

    // Trims against OCCT's classifier, outside the band where the polyline may differ.
    double u0, u1, v0, v1;
    BRepTools::UVBounds(face, u0, u1, v0, v1);
    const double mu = 0.05 * (u1 - u0), mv = 0.05 * (v1 - v0);
    std::uniform_real_distribution<double> tu(u0 - mu, u1 + mu), tv(v0 - mv, v1 + mv);
    double band = 0;
    for (const TrimLoop& l : f.loops) {
      band = std::max(band, l.deviation);
      // One bound per segment, each within the loop's (CellTrims checks that the clipped
      // cells they give still hold the face).
      EXPECT_EQ(l.deviations.size(), l.points.size()) << where;
      for (double d : l.deviations) {
        EXPECT_TRUE(d >= 0 && d <= l.deviation) << where << ": segment bound " << d << " against " << l.deviation;
        r.tighter_segments += d < 0.25 * l.deviation;
      }
    }
    band += 1e-7 * std::hypot(s.u_max() - s.u_min(), s.v_max() - s.v_min());
    int disagree = 0;
    for (int k = 0; k < kTrimSamples; ++k) {
      const gp_Pnt2d uv(tu(rng), tv(rng));
      const Vec2 st = f.param_map.from_original({uv.X(), uv.Y()});
      if (distance_to_trims(f, st) <= band) continue;
      BRepClass_FaceClassifier classifier(face, uv, 1e-9);
      const TopAbs_State state = classifier.State();
      if (state == TopAbs_ON) continue;
      ++r.trim_points;
      const bool ours = inside_trims(f, st);
      if ((state == TopAbs_IN) != ours) {
        ++r.second_opinions;
        const TopAbs_State second = BRepTopAdaptor_FClass2d(face, 1e-9).Perform(uv);
        if (second == TopAbs_ON || (second == TopAbs_IN) == ours) continue;
        if (++disagree <= 3)
          ADD_FAILURE() << where << ": at (u,v)=(" << uv.X() << "," << uv.Y() << ") OCCT says "
                        << (state == TopAbs_IN ? "IN" : "OUT") << ", trims say the opposite";
      }
    }
  }
  std::printf("  %-36s faces %4d  converted %4d  max deviation %.1e of size  trim points %6d (%d second opinions)\n",
              name.c_str(), r.faces, r.converted, r.max_deviation, r.trim_points, r.second_opinions);
  return r;
}

}  // namespace

TEST(BrepConversion, GeneratedShapesOfEverySurfaceType) {
  std::set<std::string> types;
  for (const NamedShape& s : generated_shapes()) {
    const Report r = check_model(s.name, s.shape);
    EXPECT_EQ(r.converted, r.faces) << s.name;
    for (const Face& f : brep::model_from_shape(s.shape).faces) types.insert(f.surface_type);
  }
  for (const char* t : {"Plane", "Cylinder", "Cone", "Sphere", "Torus", "Revolution", "Extrusion", "Offset",
                        "Bezier", "BSpline"})
    EXPECT_TRUE(types.count(t)) << "no generated face of type " << t;
}

TEST(BrepConversion, BundledModels) {
  const auto files = bundled_model_files();
  ASSERT_GE(files.size(), 3u) << "tests/data should hold the bundled models";
  long tighter = 0;
  for (const std::string& path : files)
    tighter += check_model(path.substr(path.find("tests/data")), brep::read_shape_file(path)).tighter_segments;
  EXPECT_GT(tighter, 100) << "every trim segment as loose as its loop's worst";
}

// Needs ../shared/models beside the checkout; skipped without it.
TEST(BrepConversion, SharedModels) {
  const auto files = shared_model_files();
  if (files.empty()) GTEST_SKIP() << "../shared/models not present";
  int faces = 0, converted = 0;
  for (const std::string& path : files) {
    const Report r = check_model(path.substr(path.find("models/") + 7), brep::read_shape_file(path));
    faces += r.faces;
    converted += r.converted;
  }
  std::printf("  all shared models: %d faces, %d converted\n", faces, converted);
  EXPECT_EQ(faces, converted);
}

TEST(BrepConversion, EdgeIdsFollowMapShapes) {
  const TopoDS_Shape box = generated_shapes().front().shape;
  const Model m = brep::model_from_shape(box);
  EXPECT_EQ(m.face_count, 6);
  EXPECT_EQ(m.edge_count, 12);
  std::set<int> seen;
  for (const Face& f : m.faces) {
    EXPECT_EQ(f.loops.size(), 1u);
    EXPECT_EQ(f.edges.size(), 4u);
    for (const EdgeUse& e : f.edges) {
      EXPECT_GE(e.edge_id, 1);
      EXPECT_LE(e.edge_id, 12);
      seen.insert(e.edge_id);
      EXPECT_EQ(e.t.size(), e.st.size());
    }
  }
  EXPECT_EQ(seen.size(), 12u);  // every edge is used, each by two faces
}

// Edges no face uses and loose vertices become surfaces constant along t:
// S(s, t) = C(t(s)) for the edge's curve C, with its ids and its ends' vertices,
// and a grid one cell wide along t.
TEST(BrepConversion, FreeEdgesAndVerticesStandAsCurves) {
  const TopoDS_Shape shape = free_elements_shape();
  const Model m = brep::model_from_shape(shape);
  TopTools_IndexedMapOfShape edges, vertices;
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  TopExp::MapShapes(shape, TopAbs_VERTEX, vertices);
  for (const ElementIssue& f : m.failed) ADD_FAILURE() << f.element << " not converted: " << f.reason;
  ASSERT_EQ(m.faces.size(), size_t(edges.Extent() + 1));
  std::mt19937 rng(7);
  for (const Face& f : m.faces) {
    EXPECT_EQ(f.id, 0);
    EXPECT_TRUE(f.loops.empty());
    const GridPlan plan = plan_grid(f, 1e-6 * m.size, 0, 4, 1 << 16);
    EXPECT_EQ(plan.vs.size(), 2u) << element_name(f) << ": one cell along t";
    const NurbsSurface& s = f.surface;
    std::uniform_real_distribution<double> ps(s.u_min(), s.u_max());
    if (f.free_vertex) {
      EXPECT_EQ(plan.us.size(), 2u);
      const gp_Pnt p = BRep_Tool::Pnt(TopoDS::Vertex(vertices(f.free_vertex)));
      EXPECT_LT(norm(evaluate(s, ps(rng), s.v_max()) - Vec3{p.X(), p.Y(), p.Z()}), 1e-12);
      continue;
    }
    ASSERT_GE(f.free_edge, 1);
    const TopoDS_Edge edge = TopoDS::Edge(edges(f.free_edge));
    ASSERT_EQ(f.edges.size(), 1u);
    EXPECT_EQ(f.edges[0].vertex_first, vertices.FindIndex(TopExp::FirstVertex(edge, false)));
    EXPECT_EQ(f.edges[0].vertex_last, vertices.FindIndex(TopExp::LastVertex(edge, false)));
    double t0, t1;
    const Handle(Geom_Curve) curve = BRep_Tool::Curve(edge, t0, t1);
    EXPECT_NEAR(f.param_map.u.to_original(s.u_min()), t0, 1e-12 * (1 + std::fabs(t0))) << element_name(f);
    EXPECT_NEAR(f.param_map.u.to_original(s.u_max()), t1, 1e-12 * (1 + std::fabs(t1))) << element_name(f);
    // Where no law maps s to t (the hyperbola; the offset curve, approximated), the
    // shape is checked by projection against the recorded deviation.
    EXPECT_LT(f.conversion_deviation, 1e-6 * m.size) << element_name(f);
    for (int k = 0; k < 50; ++k) {
      const double x = ps(rng);
      const Vec3 a = evaluate(s, x, s.v_min()), b = evaluate(s, x, s.v_max());
      EXPECT_EQ(norm(a - b), 0.0) << element_name(f) << ": not constant along t";
      if (f.param_map.exact) {
        const gp_Pnt c = curve->Value(f.param_map.u.to_original(x));
        EXPECT_LT(norm(a - Vec3{c.X(), c.Y(), c.Z()}), kRelativeTolerance * m.size) << element_name(f);
      } else {
        GeomAPI_ProjectPointOnCurve proj(gp_Pnt(a.x, a.y, a.z), curve, t0, t1);
        ASSERT_GT(proj.NbPoints(), 0) << element_name(f);
        EXPECT_LE(proj.LowerDistance(), f.conversion_deviation + 1e-12 * m.size) << element_name(f);
      }
    }
  }
}

TEST(BrepConversion, SeamAndDegenerateEdgesAreMarked) {
  const Model sphere = brep::model_from_shape(generated_shapes()[3].shape);
  ASSERT_EQ(sphere.faces.size(), 1u);
  int seams = 0, degenerate = 0;
  for (const EdgeUse& e : sphere.faces[0].edges) { seams += e.seam; degenerate += e.degenerate; }
  EXPECT_EQ(seams, 2);       // the seam edge, used once on each side
  EXPECT_EQ(degenerate, 2);  // the two poles
  EXPECT_TRUE(sphere.faces[0].loops[0].outer);
}


namespace {

// The face's parameter range, wrapped in its periodic directions, lies in our
// surface's domain mapped to the original (u, v), up to the rounding of the
// range's ends: nothing of the face is left out of the NURBS.
void expect_domain_covers(const std::string& where, const TopoDS_Face& face, const Face& f) {
  const Handle(Geom_Surface) exact = BRep_Tool::Surface(face);
  double u0, u1, v0, v1;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  const double a0 = f.param_map.u.to_original(f.surface.u_min()), a1 = f.param_map.u.to_original(f.surface.u_max());
  const double b0 = f.param_map.v.to_original(f.surface.v_min()), b1 = f.param_map.v.to_original(f.surface.v_max());
  auto covers = [&](const char* dir, bool periodic, double period, double lo, double hi, double x0, double x1) {
    const double rounding = 1e-12 * std::max({1.0, std::fabs(x0), std::fabs(x1)});
    if (periodic && hi - lo >= period - rounding) return;  // a whole period
    EXPECT_LE(lo, x0 + rounding) << where << ": " << dir << " from " << x0 << " but ours from " << lo;
    EXPECT_GE(hi, x1 - rounding) << where << ": " << dir << " to " << x1 << " but ours to " << hi;
  };
  Standard_Real U1, U2, V1, V2;
  exact->Bounds(U1, U2, V1, V2);
  // Bounded directions: the face may not reach past the surface (a sphere's poles).
  covers("u", exact->IsUPeriodic(), exact->IsUPeriodic() ? exact->UPeriod() : 0, a0, a1, std::max(u0, U1), std::min(u1, U2));
  covers("v", exact->IsVPeriodic(), exact->IsVPeriodic() ? exact->VPeriod() : 0, b0, b1, std::max(v0, V1), std::min(v1, V2));
}

// Frames an elementary surface can stand in: as built, its axis reversed, and
// left-handed (gp_Ax3::Direct() false: u turns clockwise about the axis).
std::vector<std::pair<std::string, gp_Ax3>> frames() {
  const gp_Pnt o(1, -2, 3);
  gp_Ax3 left(o, gp_Dir(0, 0, 1), gp_Dir(1, 0, 0));
  left.YReverse();
  gp_Ax3 left_down(o, gp_Dir(0, 0, -1), gp_Dir(1, 0, 0));
  left_down.YReverse();
  return {{"direct", gp_Ax3(o, gp_Dir(0, 0, 1), gp_Dir(1, 0, 0))},
          {"reversed_axis", gp_Ax3(o, gp_Dir(0, 0, -1), gp_Dir(1, 0, 0))},
          {"left_handed", left},
          {"left_handed_reversed_axis", left_down},
          {"tilted_left_handed", gp_Ax3(o, gp_Dir(1, 1, 2), gp_Dir(1, -1, 0)).Mirrored(gp_Ax2(o, gp_Dir(0, 1, 0)))}};
}

}  // namespace

// Periodic directions whose range sits a rounding's worth off the period, as
// STEP files written by FreeCAD come back (issue 25, item 8: a full cylinder's
// u from -4e-13, its axis reversed; OCCT's segmentation of the closed B-spline
// at a cut that close to its seam failed with NCollection_Array2::Allocate), on
// surfaces in direct, reversed and left-handed frames. Every face converts, exactly,
// and the NURBS covers it.
TEST(BrepConversion, PeriodicRangesARoundingOffThePeriod) {
  const double P = 2 * M_PI, r = 4e-13;
  // u ranges: full periods off by a rounding at either end, shifted by a period,
  // starting a rounding off an interior knot of the closed conversion, and part ones.
  const std::vector<std::pair<double, double>> us = {
      {-r, P},         {-r, P - r},         {r, P + r},          {0, P + r},     {r, P},
      {-1e-13, P},     {-P - r, -r},        {P - r, 2 * P},      {P / 3 - r, P / 3 + P}, {2 * P / 3 + r, 2 * P / 3 + P},
      {-r, M_PI / 2},  {M_PI / 2, P + r},   {1.0, 1.0 + P}};
  struct Kind {
    std::string name;
    std::function<Handle(Geom_Surface)(const gp_Ax3&)> make;
    double v0, v1;
  };
  const std::vector<Kind> kinds = {
      {"cylinder", [](const gp_Ax3& a) { return Handle(Geom_Surface)(new Geom_CylindricalSurface(a, 5)); }, 0, 20},
      {"cone", [](const gp_Ax3& a) { return Handle(Geom_Surface)(new Geom_ConicalSurface(a, 0.3, 5)); }, -10.44, 0},
      {"cone_negative_angle", [](const gp_Ax3& a) { return Handle(Geom_Surface)(new Geom_ConicalSurface(a, -0.3, 5)); }, 0, 10},
      {"sphere", [](const gp_Ax3& a) { return Handle(Geom_Surface)(new Geom_SphericalSurface(a, 5)); }, -M_PI / 2 - r, M_PI / 2 + r},
      {"sphere_band", [](const gp_Ax3& a) { return Handle(Geom_Surface)(new Geom_SphericalSurface(a, 5)); }, -0.5, 1.0},
      {"torus", [](const gp_Ax3& a) { return Handle(Geom_Surface)(new Geom_ToroidalSurface(a, 10, 2)); }, -r, P},
      {"torus_part_v", [](const gp_Ax3& a) { return Handle(Geom_Surface)(new Geom_ToroidalSurface(a, 10, 2)); }, 0.5, 2.5},
      {"revolution", [](const gp_Ax3& a) {
         const Handle(Geom_Curve) line = new Geom_Line(gp_Pnt(a.Location().XYZ() + 4 * a.XDirection().XYZ()), gp_Dir(a.XDirection().XYZ() + a.Direction().XYZ()));
         return Handle(Geom_Surface)(new Geom_SurfaceOfRevolution(line, a.Axis()));
       }, 0, 6},
      {"extruded_circle", [](const gp_Ax3& a) {
         const Handle(Geom_Curve) circle = new Geom_Circle(gp_Ax2(a.Location(), a.Direction(), a.XDirection()), 5);
         return Handle(Geom_Surface)(new Geom_SurfaceOfLinearExtrusion(circle, a.Direction()));
       }, -10, 0},
  };
  for (const auto& [frame_name, frame] : frames())
    EXPECT_EQ(frame.Direct(), frame_name.find("left") == std::string::npos) << frame_name;
  int faces = 0;
  for (const Kind& k : kinds)
    for (const auto& [frame_name, frame] : frames())
      for (const auto& [u0, u1] : us) {
        char range[96];
        std::snprintf(range, sizeof range, " u [%.3g, %.17g]", u0, u1);
        const std::string where = k.name + " " + frame_name + range;
        const Handle(Geom_Surface) surface = k.make(frame);
        BRepBuilderAPI_MakeFace make(surface, u0, u1, k.v0, k.v1, 1e-7);
        if (!make.IsDone()) { ADD_FAILURE() << where << ": OCCT made no face"; continue; }
        const TopoDS_Face face = make.Face();
        const Report rep = check_model(where, face);
        ++faces;
        if (rep.converted != 1) continue;
        const Model m = brep::model_from_shape(face);
        expect_domain_covers(where, face, m.faces[0]);
        // Torus: the v direction as well, the same rounding off.
        if (k.name == "torus") {
          const TopoDS_Face turned = BRepBuilderAPI_MakeFace(surface, M_PI / 4, M_PI / 2, u0, u1, 1e-7).Face();
          if (check_model(where + " (as v)", turned).converted == 1)
            expect_domain_covers(where + " (as v)", turned, brep::model_from_shape(turned).faces[0]);
        }
      }
  EXPECT_GT(faces, 500);
}

// Shapes as FreeCAD makes them, written to STEP and read back (FreeCAD's STEP
// export is OCCT's STEPControl_Writer): cones whose axis the writer turns over come
// back with u from -4.1e-13 (2 pi less the file's rounded 6.28318530718), cylinders
// with u to 6.28318530718, a filleted box's sphere corners with v from a rounding
// below -pi/2. Every face converts exactly, as the shape did before the round trip.
TEST(BrepConversion, StepRoundTripOfFreeCADShapes) {
  std::vector<NamedShape> shapes;
  shapes.push_back({"cylinder", BRepPrimAPI_MakeCylinder(5, 20).Shape()});
  shapes.push_back({"cylinder_placed", BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(1, 2, 3), gp_Dir(0.4255, -0.4255, 0.7986), gp_Dir(0.7, 0.7, 0)), 5, 20).Shape()});
  shapes.push_back({"cylinder_down", BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, -1)), 5, 20).Shape()});
  shapes.push_back({"tube", BRepAlgoAPI_Cut(BRepPrimAPI_MakeCylinder(10, 20).Shape(),
                                            BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -5), gp_Dir(0, 0, 1)), 3, 30).Shape()).Shape()});
  shapes.push_back({"cone_narrowing", BRepPrimAPI_MakeCone(5, 2, 10).Shape()});
  shapes.push_back({"cone_widening", BRepPrimAPI_MakeCone(2, 5, 10).Shape()});
  shapes.push_back({"cone_to_apex", BRepPrimAPI_MakeCone(5, 0, 10).Shape()});
  shapes.push_back({"sphere", BRepPrimAPI_MakeSphere(5).Shape()});
  shapes.push_back({"sphere_part", BRepPrimAPI_MakeSphere(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, -1)), 5, -M_PI / 4, M_PI / 3, 1.5 * M_PI).Shape()});
  shapes.push_back({"torus", BRepPrimAPI_MakeTorus(10, 2).Shape()});
  shapes.push_back({"torus_down", BRepPrimAPI_MakeTorus(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, -1)), 10, 2).Shape()});
  {
    BRepBuilderAPI_MakePolygon profile(gp_Pnt(3, 0, 0), gp_Pnt(6, 0, 2), gp_Pnt(4, 0, 8), true);
    const TopoDS_Face section = BRepBuilderAPI_MakeFace(profile.Wire()).Face();
    shapes.push_back({"revolved_profile", BRepPrimAPI_MakeRevol(section, gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, -1))).Shape()});
  }
  {
    const TopoDS_Shape box = BRepPrimAPI_MakeBox(10, 20, 30).Shape();
    BRepFilletAPI_MakeFillet fillet(box);
    for (TopExp_Explorer e(box, TopAbs_EDGE); e.More(); e.Next()) fillet.Add(2, TopoDS::Edge(e.Current()));
    shapes.push_back({"box_with_fillets", fillet.Shape()});
  }
  {
    // A pad with a pocketed hole and its top edges rounded.
    const TopoDS_Shape pad = BRepAlgoAPI_Cut(BRepPrimAPI_MakeBox(40, 30, 10).Shape(),
                                             BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(20, 15, 10), gp_Dir(0, 0, -1)), 4, 10).Shape()).Shape();
    BRepFilletAPI_MakeFillet fillet(pad);
    for (TopExp_Explorer e(pad, TopAbs_EDGE); e.More(); e.Next()) {
      Standard_Real a, b;
      const Handle(Geom_Curve) c = BRep_Tool::Curve(TopoDS::Edge(e.Current()), a, b);
      if (!c.IsNull() && c->Value(a).Z() > 9.99 && c->Value(b).Z() > 9.99 && c->IsKind(STANDARD_TYPE(Geom_Line)))
        fillet.Add(1, TopoDS::Edge(e.Current()));
    }
    shapes.push_back({"pad_with_hole", fillet.Shape()});
  }
  {
    // Mirrored: left-handed frames before the file.
    gp_Trsf mirror;
    mirror.SetMirror(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)));
    shapes.push_back({"cylinder_mirrored", BRepBuilderAPI_Transform(BRepPrimAPI_MakeCylinder(5, 20).Shape(), mirror, true).Shape()});
    shapes.push_back({"cone_mirrored", BRepBuilderAPI_Transform(BRepPrimAPI_MakeCone(5, 2, 10).Shape(), mirror, true).Shape()});
  }
  {
    // PartDesign-like: a padded circle, a padded ring, a pocket, revolved rectangles.
    auto disc = [](double r, const gp_Pnt& centre, const gp_Dir& normal = gp_Dir(0, 0, 1)) {
      const TopoDS_Edge circle = BRepBuilderAPI_MakeEdge(gp_Circ(gp_Ax2(centre, normal), r)).Edge();
      return BRepBuilderAPI_MakeFace(BRepBuilderAPI_MakeWire(circle).Wire()).Face();
    };
    const gp_Pnt o(0, 0, 0);
    shapes.push_back({"padded_circle", BRepPrimAPI_MakePrism(disc(5, o), gp_Vec(0, 0, 20)).Shape()});
    const TopoDS_Shape ring = BRepAlgoAPI_Cut(disc(10, o), disc(6, o)).Shape();
    shapes.push_back({"padded_ring", BRepPrimAPI_MakePrism(ring, gp_Vec(0, 0, 20)).Shape()});
    shapes.push_back({"pocketed_block", BRepAlgoAPI_Cut(BRepPrimAPI_MakeBox(30, 30, 10).Shape(),
                                                        BRepPrimAPI_MakePrism(disc(4, gp_Pnt(15, 15, 10), gp_Dir(0, 0, -1)), gp_Vec(0, 0, -10)).Shape()).Shape()});
    BRepBuilderAPI_MakePolygon tube(gp_Pnt(3, 0, 0), gp_Pnt(5, 0, 0), gp_Pnt(5, 0, 20), gp_Pnt(3, 0, 20), true);
    const TopoDS_Face section = BRepBuilderAPI_MakeFace(tube.Wire()).Face();
    shapes.push_back({"revolved_tube_down", BRepPrimAPI_MakeRevol(section, gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, -1))).Shape()});
    shapes.push_back({"revolved_tube_up", BRepPrimAPI_MakeRevol(section, gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1))).Shape()});
  }
  // Part.Cylinder().toShape(-1e-13, 2 pi, 0, 20): a face from the surface, its range off the period.
  shapes.push_back({"cylinder_face_off_period",
                    BRepBuilderAPI_MakeFace(new Geom_CylindricalSurface(gp_Ax3(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 5), -1e-13, 2 * M_PI, 0, 20, 1e-7).Face()});
  int off_period = 0, from_below = 0;
  for (const NamedShape& s : shapes) {
    const TopoDS_Shape back = step_round_trip(s.shape, s.name);
    TopTools_IndexedMapOfShape before, after;
    TopExp::MapShapes(s.shape, TopAbs_FACE, before);
    TopExp::MapShapes(back, TopAbs_FACE, after);
    EXPECT_EQ(after.Extent(), before.Extent()) << s.name << ": the round trip lost faces";
    const Report r = check_model(s.name + " (STEP)", back);
    EXPECT_EQ(r.converted, r.faces) << s.name;
    const Model m = brep::model_from_shape(back);
    for (const Face& f : m.faces) {
      const TopoDS_Face face = TopoDS::Face(after(f.id));
      expect_domain_covers(s.name + " (STEP) Face" + std::to_string(f.id), face, f);
      double u0, u1, v0, v1;
      BRepTools::UVBounds(face, u0, u1, v0, v1);
      const Handle(Geom_Surface) g = BRep_Tool::Surface(face);
      if (g->IsUPeriodic() && u1 - u0 > g->UPeriod() - 1e-9 && (u0 != 0 || u1 != g->UPeriod())) {
        ++off_period;
        from_below += u0 < 0;
        std::printf("    %s Face%d: %s u [%.17g, %.17g]\n", s.name.c_str(), f.id, f.surface_type.c_str(), u0, u1);
      }
    }
  }
  // The round trip still makes the ranges this test is about (a newer OCCT may not).
  EXPECT_GT(off_period, 0) << "no face came back with its range off the period";
  EXPECT_GT(from_below, 0) << "no face came back with its range from below 0";
}

}  // namespace clearance::test
