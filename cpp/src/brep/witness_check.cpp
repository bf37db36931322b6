#include "brep/witness_check.h"

#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <Geom_Curve.hxx>
#include <Geom_Surface.hxx>
#include <Geom2d_Curve.hxx>
#include <Standard_Failure.hxx>
#include <TopoDS.hxx>
#include <cmath>

#include "compute/motion.h"

namespace clearance::brep {

namespace {

// The body's placement and its inverse: the check works in the shape's own frame.
gp_Pnt to_local(const compute::Motion& m, const Vec3& p) {
  const Vec3 q = unplace(m, p);
  return {q.x, q.y, q.z};
}
Vec3 to_world(const compute::Motion& m, const gp_Pnt& q) { return place(m, {q.X(), q.Y(), q.Z()}); }

// The nearest point of a face to p (local frame), by OCCT's extrema; it is a
// point of the face whatever its accuracy. Names the edge or vertex it lies on.
bool nearest_on_face(const PreparedShape& s, const TopoDS_Face& face, const gp_Pnt& p, gp_Pnt& q, Witness& w) {
  BRepExtrema_DistShapeShape ext(BRepBuilderAPI_MakeVertex(p).Vertex(), face);
  if (!ext.IsDone() || ext.NbSolution() < 1) return false;
  q = ext.PointOnShape2(1);
  w.edge_id = w.vertex_id = 0;
  const TopoDS_Shape support = ext.SupportOnShape2(1);
  switch (ext.SupportTypeShape2(1)) {
    case BRepExtrema_IsInFace: {
      double u, v;
      ext.ParOnFaceS2(1, u, v);
      w.uv = {u, v};
      break;
    }
    case BRepExtrema_IsOnEdge: {
      double t, first, last;
      ext.ParOnEdgeS2(1, t);
      const TopoDS_Edge edge = TopoDS::Edge(support);
      const Handle(Geom2d_Curve) pc = BRep_Tool::CurveOnSurface(edge, face, first, last);
      if (!pc.IsNull()) w.uv = {pc->Value(t).X(), pc->Value(t).Y()};
      w.edge_id = s.edges.FindIndex(edge);
      w.t = t;
      break;
    }
    case BRepExtrema_IsVertex:
      w.vertex_id = s.vertices.FindIndex(support);
      break;
  }
  return true;
}

// Moves w onto its element of s; returns how far it lay from it.
double settle(const PreparedShape& s, Witness& w) {
  if (w.face < 0) return 0;  // a query point
  const Face& f = model_of(*s.body).faces[w.face];
  const compute::Motion& m = placement_of(*s.body);
  const gp_Pnt p = to_local(m, w.point);
  gp_Pnt q = p;
  if (f.free_vertex) {
    q = BRep_Tool::Pnt(TopoDS::Vertex(s.vertices(f.free_vertex)));
  } else if (f.free_edge) {
    double first, last;
    const Handle(Geom_Curve) c = BRep_Tool::Curve(TopoDS::Edge(s.edges(f.free_edge)), first, last);
    if (c.IsNull()) return 0;
    q = c->Value(w.t);
    if (f.approximated && !w.vertex_id) {  // t came by projection; take the curve's nearest point
      GeomAPI_ProjectPointOnCurve proj(p, c, first, last);
      if (proj.NbPoints() > 0 && proj.LowerDistance() < p.Distance(q)) {
        w.t = proj.LowerDistanceParameter();
        q = proj.NearestPoint();
      }
    }
  } else {
    const TopoDS_Face face = TopoDS::Face(s.faces(f.id));
    const Handle(Geom_Surface) surface = BRep_Tool::Surface(face);  // with the face's location
    // The classifier's tolerance is one of (u, v), not of length: a hair of the face's
    // parameter box. (A length there let a witness 7.7e-4 inside the hole of a face
    // 3000 long per unit of u pass as on the face, and the upper bound fall below the
    // true distance.)
    const std::array<double, 4>& b = s.uv_bounds[f.id - 1];  // faces(f.id)'s, made with s
    const double tol = 1e-12 * std::max(std::hypot(b[1] - b[0], b[3] - b[2]), 1e-300);
    BRepClass_FaceClassifier in(face, gp_Pnt2d(w.uv.x, w.uv.y), tol);
    if (in.State() == TopAbs_IN || in.State() == TopAbs_ON) {
      q = surface->Value(w.uv.x, w.uv.y);
    } else if (!nearest_on_face(s, face, p, q, w)) {
      return 0;  // OCCT cannot tell: the witness stays as the model has it
    }
    w.st = f.param_map.from_original(w.uv);
  }
  const double offset = p.Distance(q);
  w.point = to_world(m, q);
  return offset;
}

}  // namespace

WitnessCheck check_witnesses(const PreparedShape* a, const PreparedShape& b, DistanceResult& r) {
  WitnessCheck c;
  try {
    if (a) c.offset[0] = settle(*a, r.w1);
    c.offset[1] = settle(b, r.w2);
  } catch (const Standard_Failure&) {
    // OCCT failed on this face: the witnesses stay the model's
  }
  const bool was_reached = r.tolerance_reached;
  r.upper = norm(r.w1.point - r.w2.point);
  r.tolerance_reached = r.upper - r.lower <= r.tolerance;
  if (was_reached && !r.tolerance_reached) r.stop = StopReason::witness_moved;
  return c;
}

}  // namespace clearance::brep
