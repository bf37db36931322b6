#include "brep/model_from_shape.h"

#include <BRepBndLib.hxx>
#include <BRepTools.hxx>
#include <Geom_ConicalSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_OffsetSurface.hxx>
#include <Geom_Plane.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom_SphericalSurface.hxx>
#include <Geom_ToroidalSurface.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "brep/free_elements.h"
#include "compute/cpu/parallel.h"
#include "clearance/shape_io.h"
#include "brep/surface_to_nurbs.h"
#include "brep/trim_polylines.h"
#include "clearance/errors.h"

namespace clearance::brep {

namespace {

void refuse_loose(const Face& f, double size) {
  if (f.allowance <= kMaxAllowance * size) return;
  char why[200];
  std::snprintf(why, sizeof why, "%s could only be approximated within %.3g (over %.0e of the model's size)",
                f.surface_type.c_str(), f.allowance, kMaxAllowance);
  throw InputError(why);
}

Vec3 vec(const gp_XYZ& p) { return {p.X(), p.Y(), p.Z()}; }

// The elementary surface a face lies on (query/bounds/continuum.h), from its exact OCCT
// form (an offset of one is one of the same kind); none for any other.
Analytic analytic_of(const TopoDS_Face& f) {
  Analytic a;
  Handle(Geom_Surface) s = BRep_Tool::Surface(f);  // with the face's location
  while (auto t = Handle(Geom_RectangularTrimmedSurface)::DownCast(s)) s = t->BasisSurface();
  if (auto o = Handle(Geom_OffsetSurface)::DownCast(s)) {
    if (o->Surface().IsNull()) return a;
    s = o->Surface();
  }
  if (auto p = Handle(Geom_Plane)::DownCast(s)) {
    a.kind = Analytic::Kind::plane;
    a.origin = vec(p->Location().XYZ());
    a.axis = vec(p->Axis().Direction().XYZ());
  } else if (auto c = Handle(Geom_CylindricalSurface)::DownCast(s)) {
    a.kind = Analytic::Kind::cylinder;
    a.origin = vec(c->Location().XYZ());
    a.axis = vec(c->Axis().Direction().XYZ());
    a.radius = c->Radius();
  } else if (auto sp = Handle(Geom_SphericalSurface)::DownCast(s)) {
    a.kind = Analytic::Kind::sphere;
    a.origin = vec(sp->Location().XYZ());
    a.radius = sp->Radius();
  } else if (auto t = Handle(Geom_ToroidalSurface)::DownCast(s)) {
    a.kind = Analytic::Kind::torus;
    a.origin = vec(t->Location().XYZ());
    a.axis = vec(t->Axis().Direction().XYZ());
    a.radius = t->MajorRadius();
    a.minor = t->MinorRadius();
  } else if (auto k = Handle(Geom_ConicalSurface)::DownCast(s)) {
    const double angle = std::fabs(k->SemiAngle());
    if (!(angle > 0 && angle < M_PI / 2)) return a;
    a.kind = Analytic::Kind::cone;
    a.origin = vec(k->Apex().XYZ());
    a.axis = vec(k->Axis().Direction().XYZ());
    a.angle = angle;
    // The nappe the face lies on: where a point inside its parameter bounds is.
    double u0, u1, v0, v1;
    BRepTools::UVBounds(f, u0, u1, v0, v1);
    const gp_Pnt q = s->Value(0.5 * (u0 + u1), 0.5 * (v0 + v1));
    const Vec3 d = vec(q.XYZ()) - a.origin;
    a.nappe = dot(d, a.axis) >= 0 ? 1 : -1;
  }
  return a;
}

Face convert_face(const TopoDS_Face& f, int id, const TopTools_IndexedMapOfShape& edges,
                  const TopTools_IndexedMapOfShape& vertices, double size, double map_tolerance) {
  const Handle(Geom_Surface) surface = BRep_Tool::Surface(f);
  if (surface.IsNull()) throw InputError("face has no surface");
  Face face;
  face.id = id;
  face.surface_type = surface_type_name(surface);
  face.reversed = f.Orientation() == TopAbs_REVERSED;
  double u0, u1, v0, v1;
  BRepTools::UVBounds(f, u0, u1, v0, v1);
  ConvertedSurface c = surface_to_nurbs(surface, u0, u1, v0, v1, map_tolerance);
  face.surface = std::move(c.nurbs);
  face.param_map = std::move(c.map);
  face.conversion_deviation = c.deviation;
  face.approximated = c.approximated;
  face.allowance = c.allowance;
  refuse_loose(face, size);
  if (!face.approximated) face.analytic = analytic_of(f);
  const double diag = std::hypot(face.surface.u_max() - face.surface.u_min(),
                                 face.surface.v_max() - face.surface.v_min());
  build_trims(f, edges, vertices, {kTrimTolerance * diag, kTrimLength * size}, face);
  return face;
}

// The box of an element left out, grown by its tolerance; infinite when OCCT cannot tell.
void element_box(const TopoDS_Shape& element, ElementIssue& issue) {
  Vec3 lo, hi;
  if (holding_box(element, lo, hi)) { issue.lo = lo; issue.hi = hi; }
}

Model convert_shape(const TopoDS_Shape& shape) {
  if (shape.IsNull()) throw InputError("the shape is empty (null)");
  TopTools_IndexedMapOfShape faces, edges, vertices;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  TopExp::MapShapes(shape, TopAbs_VERTEX, vertices);
  // Edges no face uses, and vertices no edge uses, are measured as what they are.
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces, vertex_edges;
  TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  TopExp::MapShapesAndAncestors(shape, TopAbs_VERTEX, TopAbs_EDGE, vertex_edges);
  std::vector<int> free_edges, free_vertices;
  for (int i = 1; i <= edges.Extent(); ++i)
    if (edge_faces.FindFromKey(edges(i)).IsEmpty()) free_edges.push_back(i);
  for (int i = 1; i <= vertices.Extent(); ++i)
    if (vertex_edges.FindFromKey(vertices(i)).IsEmpty()) free_vertices.push_back(i);
  if (faces.Extent() == 0 && free_edges.empty() && free_vertices.empty())
    throw InputError("the shape has no faces, edges or vertices (an empty compound)");

  Model model;
  model.face_count = faces.Extent();
  model.edge_count = edges.Extent();
  Bnd_Box box;
  BRepBndLib::Add(shape, box, false);
  model.size = box.IsVoid() ? 0.0 : std::sqrt(box.SquareExtent());
  if (!std::isfinite(model.size)) throw InputError("the shape's bounding box is not finite (NaN or infinite coordinates)");
  const double scale = model.size > 0 ? model.size : 1.0;
  double magnitude = 0;
  if (!box.IsVoid()) {
    double x0, y0, z0, x1, y1, z1;
    box.Get(x0, y0, z0, x1, y1, z1);
    magnitude = std::max({std::fabs(x0), std::fabs(y0), std::fabs(z0), std::fabs(x1), std::fabs(y1), std::fabs(z1)});
  }
  const double map_tolerance = kMapTolerance * scale + kMapRounding * magnitude;

  // Converts one element; one that fails is reported with its box and left out.
  auto attempt = [&](const std::string& name, const TopoDS_Shape& element, auto&& convert, Face& out, ElementIssue& issue) {
    issue = {name, ""};
    try {
      out = convert();
      return true;
    } catch (const Standard_Failure& e) {
      issue.reason = std::string("OCCT: ") + e.DynamicType()->Name() + ": " + e.GetMessageString();
    } catch (const std::exception& e) {
      issue.reason = e.what();
    }
    element_box(element, issue);
    return false;
  };
  auto add = [&](const std::string& name, const TopoDS_Shape& element, auto&& convert) {
    Face f;
    ElementIssue issue;
    if (attempt(name, element, convert, f, issue)) model.faces.push_back(std::move(f));
    else model.failed.push_back(issue);
  };
  // The faces side by side on the thread pool (each reads the shape and writes its own
  // slot; OCCT's geometry is safe to read from several threads), kept in their order.
  const int n = faces.Extent();
  std::vector<Face> converted(n);
  std::vector<ElementIssue> issues(n);
  std::vector<uint8_t> ok(n, 0);
  compute::parallel_for(n, [&](int k) {
    const int i = k + 1;
    ok[k] = attempt("Face" + std::to_string(i), faces(i),
                    [&] { return convert_face(TopoDS::Face(faces(i)), i, edges, vertices, scale, map_tolerance); },
                    converted[k], issues[k]);
  }, 1);
  for (int k = 0; k < n; ++k) {
    if (ok[k]) model.faces.push_back(std::move(converted[k]));
    else model.failed.push_back(std::move(issues[k]));
  }
  for (int i : free_edges)
    add("Edge" + std::to_string(i), edges(i), [&] {
      Face f = free_edge_face(TopoDS::Edge(edges(i)), i, vertices, map_tolerance);
      refuse_loose(f, scale);
      return f;
    });
  for (int i : free_vertices)
    add("Vertex" + std::to_string(i), vertices(i), [&] { return free_vertex_face(TopoDS::Vertex(vertices(i)), i); });
  return model;
}

}  // namespace

Model model_from_shape(const TopoDS_Shape& shape) {
  // Per-face failures are listed below; one in the whole-shape steps (maps, the
  // bounding box of a damaged shape) is the shape's.
  try {
    return convert_shape(shape);
  } catch (const Standard_Failure& e) {
    throw InputError(std::string("the shape is invalid: OCCT: ") + e.DynamicType()->Name() + ": " + e.GetMessageString());
  }
}

}  // namespace clearance::brep
