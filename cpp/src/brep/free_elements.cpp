#include "brep/free_elements.h"

#include <BRep_Tool.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <GeomConvert_ApproxCurve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_OffsetCurve.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <Geom_SurfaceOfLinearExtrusion.hxx>
#include <TopExp.hxx>
#include <TopoDS.hxx>
#include <cmath>

#include "brep/surface_to_nurbs.h"
#include "clearance/errors.h"
#include "compute/motion.h"

namespace clearance::brep {

namespace {
constexpr int kDeviationSamples = 2000;
}  // namespace

Face free_edge_face(const TopoDS_Edge& edge, int edge_id, const TopTools_IndexedMapOfShape& vertices, double tolerance) {
  if (BRep_Tool::Degenerated(edge)) {  // a point in space (a sphere's pole): measured as its vertex
    const TopoDS_Vertex v = TopExp::FirstVertex(edge);
    if (v.IsNull()) throw InputError("edge is degenerate and has no vertex");
    return free_vertex_face(v, vertices.FindIndex(v));
  }
  double first, last;
  const Handle(Geom_Curve) curve = BRep_Tool::Curve(edge, first, last);  // with the edge's location applied
  if (curve.IsNull()) throw InputError("edge has no 3D curve");
  // An offset curve has no exact NURBS form: approximate it tightly first (OCCT's
  // own conversion of its extrusion stops near 1e-6 of the size), and let the
  // deviation measured below say how close it is.
  Handle(Geom_Curve) source = curve;
  bool approximated = false;
  double approximation_error = 0;  // as OCCT's approximation reports it
  Handle(Geom_Curve) basis = curve;
  while (auto t = Handle(Geom_TrimmedCurve)::DownCast(basis)) basis = t->BasisCurve();
  if (basis->IsKind(STANDARD_TYPE(Geom_OffsetCurve))) {
    GeomConvert_ApproxCurve approx(new Geom_TrimmedCurve(curve, first, last), tolerance, GeomAbs_C2, 200, 9);
    if (!approx.HasResult()) throw InputError("offset curve could not be approximated by NURBS");
    source = approx.Curve();
    approximated = true;
    approximation_error = approx.MaxError();
  }
  // The curve extruded a unit along z, converted like a face (exact NURBS, and
  // the map from our s to the edge's t, half-angle spans for conics included),
  // then its poles collapsed onto the curve's row: S(s, t) = C(s) for every t.
  const Handle(Geom_Surface) extrusion = new Geom_SurfaceOfLinearExtrusion(source, gp_Dir(0, 0, 1));
  ConvertedSurface c = surface_to_nurbs(extrusion, first, last, 0, 1, tolerance);
  NurbsSurface& s = c.nurbs;
  for (int i = 0; i < s.count_u; ++i)
    for (int j = 1; j < s.count_v; ++j) s.poles[size_t(i) * s.count_v + j] = s.pole(i, 0);

  Face f;
  f.free_edge = edge_id;
  f.surface_type = "Edge";
  f.surface = std::move(s);
  f.param_map = std::move(c.map);
  f.conversion_deviation = c.deviation;  // measured along t = 0, where the extrusion is the curve
  f.approximated = approximated || c.approximated;
  f.allowance = c.allowance;
  if (approximated) f.param_map.exact = false;  // the map was fitted to the approximation
  if (!f.param_map.exact) {
    // An approximated offset curve: its parameter only nears the edge's, so the
    // deviation through the map says little of the shape; measure it by projection.
    // The witnesses' t is then found the same way (exact_edge_parameter).
    f.conversion_deviation = 0;
    for (int k = 0; k <= kDeviationSamples; ++k) {
      const double x = f.surface.u_min() + (f.surface.u_max() - f.surface.u_min()) * k / kDeviationSamples;
      const Vec3 p = evaluate(f.surface, x, f.surface.v_min());
      GeomAPI_ProjectPointOnCurve proj(gp_Pnt(p.x, p.y, p.z), curve, first, last);
      double d = INFINITY;
      if (proj.NbPoints() > 0) d = proj.LowerDistance();
      for (const double t : {first, last}) {  // the ends, which a projection may not report
        const gp_Pnt q = curve->Value(t);
        d = std::min(d, std::hypot(p.x - q.X(), p.y - q.Y(), p.z - q.Z()));
      }
      f.conversion_deviation = std::max(f.conversion_deviation, d);
    }
    f.allowance = std::max(f.allowance, kAllowanceFactor * std::max(f.conversion_deviation, approximation_error));
  }
  EdgeUse e;  // the edge itself, for the names of its ends
  e.edge_id = edge_id;
  e.t = {first, last};
  e.st = {{f.surface.u_min(), f.surface.v_min()}, {f.surface.u_max(), f.surface.v_min()}};
  // The FORWARD vertex sits at the first parameter, the REVERSED one at the last.
  e.vertex_first = vertices.FindIndex(TopExp::FirstVertex(edge, false));
  e.vertex_last = vertices.FindIndex(TopExp::LastVertex(edge, false));
  f.edges.push_back(std::move(e));
  return f;
}

void exact_edge_parameter(const PreparedShape& prepared, Witness& w) {
  if (w.face < 0 || w.vertex_id) return;
  const Face& f = model_of(*prepared.body).faces[w.face];
  if (!f.free_edge || f.param_map.exact) return;
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(prepared.shape, TopAbs_EDGE, edges);
  double first, last;
  const Handle(Geom_Curve) curve = BRep_Tool::Curve(TopoDS::Edge(edges(f.free_edge)), first, last);
  if (curve.IsNull()) return;
  const auto& m = placement_of(*prepared.body);  // the witness is placed: back to the shape's frame
  const Vec3 q = unplace(m, w.point);
  const gp_Pnt local(q.x, q.y, q.z);
  GeomAPI_ProjectPointOnCurve proj(local, curve, first, last);
  if (proj.NbPoints() > 0) w.t = proj.LowerDistanceParameter();
}

Face free_vertex_face(const TopoDS_Vertex& vertex, int vertex_id) {
  const gp_Pnt p = BRep_Tool::Pnt(vertex);
  if (!std::isfinite(p.X()) || !std::isfinite(p.Y()) || !std::isfinite(p.Z()))
    throw InputError("vertex has a NaN or infinite coordinate");
  Face f;
  f.free_vertex = vertex_id;
  f.surface_type = "Vertex";
  NurbsSurface& s = f.surface;
  s.degree_u = s.degree_v = 1;
  s.count_u = s.count_v = 2;
  s.knots_u = s.knots_v = {0, 0, 1, 1};
  s.poles.assign(4, Vec4{p.X(), p.Y(), p.Z(), 1});
  return f;
}

}  // namespace clearance::brep
