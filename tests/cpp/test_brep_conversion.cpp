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
#include <BRepClass_FaceClassifier.hxx>
#include <BRepTools.hxx>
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
#include <random>
#include <set>

#include "brep/model_from_shape.h"
#include "query/grid_plan.h"
#include "brep/read_shape.h"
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

}  // namespace clearance::test
