#include "brep/classify.h"

#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Common.hxx>
#include <BRepBndLib.hxx>
#include <BRepClass3d_SolidClassifier.hxx>
#include <BRepClass3d_SolidExplorer.hxx>
#include <BRepGProp.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <Geom_Curve.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopoDS.hxx>
#include <algorithm>

#include "brep/overlap.h"
#include "brep/prepared_shape.h"
#include "clearance/membership.h"

namespace clearance::brep {

namespace {

// Inner points tried per common piece: faces, and depths halving from half the
// piece's thinnest extent down to twice the tolerance.
constexpr int kFacesPerPiece = 32, kDepths = 40;

bool has_solid(const TopoDS_Shape& s) { return TopExp_Explorer(s, TopAbs_SOLID).More(); }

// Is point p strictly inside some solid of s, farther than tol from its boundary?
bool inside_solid(const TopoDS_Shape& s, const gp_Pnt& p, double tol) {
  for (TopExp_Explorer e(s, TopAbs_SOLID); e.More(); e.Next()) {
    BRepClass3d_SolidClassifier c(e.Current(), p, tol);
    if (c.State() == TopAbs_IN) return true;
  }
  return false;
}

// A point of a shape: a vertex, or a point inside one of its faces.
bool point_of(const TopoDS_Shape& s, gp_Pnt& p) {
  TopExp_Explorer v(s, TopAbs_VERTEX);
  if (v.More()) { p = BRep_Tool::Pnt(TopoDS::Vertex(v.Current())); return true; }
  double u, w;
  for (TopExp_Explorer f(s, TopAbs_FACE); f.More(); f.Next())
    if (BRepClass3d_SolidExplorer::FindAPointInTheFace(TopoDS::Face(f.Current()), p, u, w)) return true;
  return false;
}

Bnd_Box box_of(const TopoDS_Shape& s) {
  Bnd_Box b;
  BRepBndLib::Add(s, b, false);
  return b;
}

bool box_within(const Bnd_Box& in, const Bnd_Box& out) {
  if (in.IsVoid() || out.IsVoid()) return false;
  double a[6], b[6];
  in.Get(a[0], a[1], a[2], a[3], a[4], a[5]);
  out.Get(b[0], b[1], b[2], b[3], b[4], b[5]);
  return a[0] >= b[0] && a[1] >= b[1] && a[2] >= b[2] && a[3] <= b[3] && a[4] <= b[4] && a[5] <= b[5];
}

// The connected pieces a compound is made of, each measured as one: its solids, the
// faces no solid holds, the edges no face holds, the vertices no edge holds.
std::vector<TopoDS_Shape> pieces(const TopoDS_Shape& s) {
  std::vector<TopoDS_Shape> out;
  for (TopExp_Explorer e(s, TopAbs_SOLID); e.More(); e.Next()) out.push_back(e.Current());
  for (TopExp_Explorer e(s, TopAbs_FACE, TopAbs_SOLID); e.More(); e.Next()) out.push_back(e.Current());
  for (TopExp_Explorer e(s, TopAbs_EDGE, TopAbs_FACE); e.More(); e.Next()) out.push_back(e.Current());
  for (TopExp_Explorer e(s, TopAbs_VERTEX, TopAbs_EDGE); e.More(); e.Next()) out.push_back(e.Current());
  return out;
}

// The world box of a prepared body's faces: the union of its placed hierarchy roots
// (outward-rounded, grown by K), so it holds the whole shape.
Bnd_Box hull_of(const PreparedShape& s) {
  Bnd_Box b;
  Vec3 lo, hi;
  if (placed_faces_box(*s.body, lo, hi)) b.Update(lo.x, lo.y, lo.z, hi.x, hi.y, hi.z);
  return b;
}

// Apart (the surfaces farther than tol): does a piece of `inner` lie inside a solid of
// `outer`? Each piece is wholly inside or wholly outside, since no boundary crosses:
// one point of it decides, and only for pieces whose box lies in that solid's box. A
// piece whose point lies outside `outer_hull` (a box holding all of `outer`) cannot be
// inside: then no box is computed (OCCT's boxes of curved faces cost milliseconds, a
// moving part pays them at every update).
bool contains_a_piece(const TopoDS_Shape& outer, const Bnd_Box& outer_hull, const TopoDS_Shape& inner, double tol) {
  std::vector<std::pair<TopoDS_Shape, Bnd_Box>> solids;
  for (const TopoDS_Shape& piece : pieces(inner)) {
    gp_Pnt p;
    if (!point_of(piece, p) || (!outer_hull.IsVoid() && outer_hull.IsOut(p))) continue;
    if (solids.empty())
      for (TopExp_Explorer e(outer, TopAbs_SOLID); e.More(); e.Next()) solids.push_back({e.Current(), box_of(e.Current())});
    if (solids.empty()) return false;
    const Bnd_Box pb = box_of(piece);
    for (const auto& [solid, sb] : solids)
      if (box_within(pb, sb) && inside_solid(solid, p, tol)) return true;
  }
  return false;
}

double volume_of(const TopoDS_Shape& s) {
  GProp_GProps props;
  BRepGProp::VolumeProperties(s, props);
  return props.Mass();
}

// Two solids interfere when some point lies strictly inside both, farther than tol
// from both boundaries: decided from the geometry, not from a volume threshold (which
// grows with the model and let a 0.5 mm stud pushed 5 mm into a plate pass as
// contact). Candidates come from their Boolean common: from a point inside each
// face of each common piece, steps along the inward normal at depths halving from
// half the piece's thinnest extent. Touching solids leave a common of zero or
// tolerance thickness, where no step reaches a point farther than tol inside both.
// `volume`: the common's volume, when asked. A failed Boolean counts as interference.
bool interfere(const TopoDS_Shape& a, const TopoDS_Shape& b, double tol, double* volume) {
  BRepAlgoAPI_Common common(a, b);
  if (!common.IsDone()) return true;  // unknown: never call it contact for sure
  const TopoDS_Shape c = common.Shape();
  if (volume) *volume = std::max(0.0, volume_of(c));
  for (TopExp_Explorer pe(c, TopAbs_SOLID); pe.More(); pe.Next()) {
    const TopoDS_Shape piece = pe.Current();
    const Bnd_Box pb = box_of(piece);
    if (pb.IsVoid()) continue;
    double x0, y0, z0, x1, y1, z1;
    pb.Get(x0, y0, z0, x1, y1, z1);
    const double thinnest = std::min({x1 - x0, y1 - y0, z1 - z0});
    int faces = 0;
    for (TopExp_Explorer fe(piece, TopAbs_FACE); fe.More() && faces < kFacesPerPiece; fe.Next(), ++faces) {
      const TopoDS_Face f = TopoDS::Face(fe.Current());
      gp_Pnt p;
      double u, v;
      if (!BRepClass3d_SolidExplorer::FindAPointInTheFace(f, p, u, v)) continue;
      BRepLProp_SLProps props(BRepAdaptor_Surface(f), u, v, 1, 1e-9);
      if (!props.IsNormalDefined()) continue;
      gp_Dir n = props.Normal();  // the surface's normal; the face's outward one when FORWARD
      if (f.Orientation() != TopAbs_REVERSED) n.Reverse();  // now inward
      double h = 0.5 * thinnest;
      for (int k = 0; k < kDepths && h > 2 * tol; ++k, h *= 0.5) {
        const gp_Pnt q = p.Translated(h * gp_Vec(n));
        if (inside_solid(a, q, tol) && inside_solid(b, q, tol)) return true;
      }
    }
  }
  return false;
}

// Does a shape without solids (a shell, a wire) pass into the solid, not just
// along its boundary? The pieces the two have in common (BRepAlgoAPI_Common
// keeps those on the boundary too) are tested at one inner point each.
bool passes_inside(const TopoDS_Shape& solid, const TopoDS_Shape& other, double tol) {
  BRepAlgoAPI_Common common(solid, other);
  if (!common.IsDone()) return true;  // unknown: never call it contact for sure
  for (TopExp_Explorer e(common.Shape(), TopAbs_FACE); e.More(); e.Next()) {
    gp_Pnt p;
    double u, v;
    if (BRepClass3d_SolidExplorer::FindAPointInTheFace(TopoDS::Face(e.Current()), p, u, v) && inside_solid(solid, p, tol))
      return true;
  }
  for (TopExp_Explorer e(common.Shape(), TopAbs_EDGE); e.More(); e.Next()) {
    double t0, t1;
    const Handle(Geom_Curve) c = BRep_Tool::Curve(TopoDS::Edge(e.Current()), t0, t1);
    if (!c.IsNull() && inside_solid(solid, c->Value(0.5 * (t0 + t1)), tol)) return true;
  }
  for (TopExp_Explorer e(common.Shape(), TopAbs_VERTEX); e.More(); e.Next())  // loose vertices too
    if (inside_solid(solid, BRep_Tool::Pnt(TopoDS::Vertex(e.Current())), tol)) return true;
  return false;
}

// Without a solid on either side there is no inside: only clear or contact.
// With one, a piece of the other side inside it is containment when apart, and
// interference when touching: two solids share an inner point; a shell, wire or
// loose vertex has a point strictly inside (passes_inside). A point (a null `a`,
// the point is r.w1) is contained or not. Compounds are judged piece by piece.
Classification classify_pair(const PreparedShape* a, const PreparedShape& b, const DistanceResult& r, bool want_volume) {
  Classification c;
  const bool touching = r.lower <= r.tolerance;
  const bool solid_a = a && has_solid(a->shape), solid_b = has_solid(b.shape);
  if (!solid_a && !solid_b) {
    c.status = touching ? ContactStatus::contact : ContactStatus::clear;
    return c;
  }
  const double tol = std::max(r.tolerance, 1e-7);
  const TopoDS_Shape sb = placed_shape(b), sa = a ? placed_shape(*a) : TopoDS_Shape();
  if (!a) {  // a point: inside a solid, on its boundary, or apart
    const Vec3 p = r.w1.point;
    c.status = touching ? ContactStatus::contact : inside_solid(sb, gp_Pnt(p.x, p.y, p.z), tol) ? ContactStatus::containment : ContactStatus::clear;
    return c;
  }
  double volume = -1;
  if (!touching) {
    const bool contained = (solid_b && contains_a_piece(sb, hull_of(b), sa, tol)) ||
                           (solid_a && contains_a_piece(sa, hull_of(*a), sb, tol));
    c.status = contained ? ContactStatus::containment : ContactStatus::clear;
    if (contained && want_volume && solid_a && solid_b) {
      const Overlap o = common_volume(sa, sb, tol, 30);
      c.overlap_volume = o.volume;
      c.overlap_problem = o.problem;
    }
    return c;
  }
  if (solid_a && solid_b) {
    c.status = interfere(sa, sb, tol, want_volume ? &volume : nullptr) ? ContactStatus::interference : ContactStatus::contact;
    if (want_volume) c.overlap_volume = std::max(volume, 0.0);
    return c;
  }
  // A shell or a wire against a solid: does some of it lie inside?
  c.status = passes_inside(solid_a ? sa : sb, solid_a ? sb : sa, tol) ? ContactStatus::interference : ContactStatus::contact;
  return c;
}

// The core can judge a side whose faces close around its solids, or one without solids.
bool core_can_judge(const PreparedShape& s) { return !s.has_solid || s.faces_bound_solids; }

// The core's verdict from the certified model (clearance/membership.h), or false
// where it has none. OCCT then decides as before (classify_pair).
bool classify_in_core(const PreparedShape* a, const PreparedShape& b, const DistanceResult& r, bool want_volume,
                      double volume_seconds, Classification& c) {
  if (!core_can_judge(b) || (a && !core_can_judge(*a))) return false;
  if (!a) {  // a point: apart and inside, or apart and outside (touching is contact, below)
    if (r.lower <= r.tolerance) return false;
    const Membership m = b.has_solid ? membership(*b.body, r.w1.point) : Membership::outside;
    if (m == Membership::undetermined) return false;
    c.status = m == Membership::inside ? ContactStatus::containment : ContactStatus::clear;
    c.by_core = true;
    return true;
  }
  const ContactProof p = decide_contact(*a->body, a->has_solid, *b.body, b.has_solid, r);
  if (p.status == ContactStatus::undetermined) return false;
  c.status = p.status;
  c.by_core = true;
  if (p.status == ContactStatus::interference) {
    c.inner_point = p.point;
    c.depth = p.depth;
  }
  // The common volume, asked for: a measure of the overlap, not part of the verdict.
  if (want_volume && a->has_solid && b.has_solid &&
      (c.status == ContactStatus::interference || c.status == ContactStatus::containment)) {
    const Overlap o = common_volume(placed_shape(*a), placed_shape(b), std::max(r.tolerance, 1e-7), volume_seconds);
    c.overlap_volume = o.volume;
    c.overlap_problem = o.problem;
  }
  return true;
}

}  // namespace

Classification classify(const PreparedShape* a, const PreparedShape& b, const DistanceResult& r, bool want_volume,
                        double volume_seconds) {
  Classification c;
  try {
    if (!classify_in_core(a, b, r, want_volume, volume_seconds, c)) c = classify_pair(a, b, r, want_volume);
  } catch (const Standard_Failure& e) {
    // OCCT could not classify: touching may be interference, apart may be containment.
    c.status = r.lower > r.tolerance ? ContactStatus::undetermined : ContactStatus::interference;
  }
  // A query that stopped early with lower <= tolerance < upper has not shown
  // that the two touch: nothing of one inside the other, and no gap proven.
  if (c.status == ContactStatus::contact && !r.tolerance_reached && r.upper > r.tolerance) c.status = ContactStatus::undetermined;
  return c;
}

}  // namespace clearance::brep
