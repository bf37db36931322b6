#include "brep/trim_polylines.h"

#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_Circle.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom2d_Line.hxx>
#include <Geom2d_TrimmedCurve.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>
#include <algorithm>
#include <cmath>

#include "brep/chord_bound.h"
#include "clearance/errors.h"
#include "clearance/nurbs.h"
#include "model/surface_fit.h"

namespace clearance::brep {

namespace {

constexpr int kMaxDepth = 14;  // at most 2^14 segments per initial segment

// |S_s| + |S_t| at (s, t), clamped into the surface's domain: what a deviation in (s, t)
// there becomes in 3D, near enough to choose a split by.
double speed_at(const NurbsSurface& s, double u, double v) {
  const SurfaceDerivatives d = evaluate_derivatives(s, std::clamp(u, s.u_min(), s.u_max()), std::clamp(v, s.v_min(), s.v_max()));
  return norm(d.du) + norm(d.dv);
}

// |S_s| + |S_t| at most over a 5 x 5 grid of a face's surface, doubled, asked once
// and only when a trim needs it: where a deviation times this meets the length
// tolerance, the local speed need not be asked.
class TopSpeed {
 public:
  explicit TopSpeed(const NurbsSurface& s) : s_(s) {}
  double operator()() {
    if (top_ >= 0) return top_;
    top_ = 0;
    for (int i = 0; i <= 4; ++i)
      for (int j = 0; j <= 4; ++j)
        top_ = std::max(top_, speed_at(s_, s_.u_min() + (s_.u_max() - s_.u_min()) * i / 4,
                                       s_.v_min() + (s_.v_max() - s_.v_min()) * j / 4));
    top_ = std::isfinite(top_) ? 2 * top_ : INFINITY;
    return top_;
  }

 private:
  const NurbsSurface& s_;
  double top_ = -1;
};

// Samples a pcurve in our (s, t): segments start at the ends and knots
// (ChordBound::breaks) and halve while their proven deviation exceeds the tolerance.
struct Sampler {
  const ParamMap& map;
  const ChordBound& bound;
  const NurbsSurface& surface;
  TrimTolerance tolerance;
  TopSpeed& top_speed;
  // Fine: within the (s, t) tolerance, and within the length tolerance at the surface's
  // speed at the chord's middle (the bounds carry the proven deviation in (s, t),
  // whatever the speed says).
  bool fine(double dev, Vec2 a, Vec2 b) const {
    if (!(dev <= tolerance.st)) return false;
    if (dev == 0 || dev * top_speed() <= tolerance.length) return true;
    const Vec2 m = map.from_original({0.5 * (a.x + b.x), 0.5 * (a.y + b.y)});
    return dev * speed_at(surface, m.x, m.y) <= tolerance.length;
  }
  // Appends samples in (ta, tb]; a, b: the pcurve's points there, in (u, v).
  void refine(double ta, double tb, Vec2 a, Vec2 b, int depth, EdgeUse& e, bool& straight) const {
    bool line = false;
    const double dev = bound.st(ta, tb, a, b, map, &line);
    if (!fine(dev, a, b) && depth < kMaxDepth) {
      const double tm = 0.5 * (ta + tb);
      const Vec2 m = bound.at(tm);
      refine(ta, tm, a, m, depth + 1, e, straight);
      refine(tm, tb, m, b, depth + 1, e, straight);
      return;
    }
    if (!std::isfinite(dev))  // a control point with a non-positive weight, a NaN: nothing bounds the curve
      throw InputError("Edge" + std::to_string(e.edge_id) + ": its curve on the face has no bounded deviation from its chords");
    straight = straight && line;
    e.deviation = std::max(e.deviation, dev);
    e.deviations.push_back(dev);
    e.t.push_back(tb);
    e.st.push_back(map.from_original(b));
  }
};

// A rational B-spline pcurve that is a circle (a STEP file's drilled hole): the curve
// as a NURBS of ours, recognized with its proven deviation (model/surface_fit.h),
// which the bounds that use its arcs carry.
bool bspline_circle(Handle(Geom2d_BSplineCurve) b, Vec3& circle, double& deviation) {
  if (!b->IsRational()) return false;
  if (b->IsPeriodic()) {  // the same curve, its knots clamped
    b = Handle(Geom2d_BSplineCurve)::DownCast(b->Copy());
    b->SetNotPeriodic();
  }
  NurbsSurface s;
  s.degree_u = b->Degree();
  s.count_u = b->NbPoles();
  s.count_v = 1;
  s.knots_v = {0.0, 1.0};
  s.rational = true;
  const TColStd_Array1OfReal& knots = b->KnotSequence();
  for (int i = knots.Lower(); i <= knots.Upper(); ++i) s.knots_u.push_back(knots(i));
  if (int(s.knots_u.size()) != s.count_u + s.degree_u + 1) return false;
  for (int i = 1; i <= s.count_u; ++i) {
    const gp_Pnt2d p = b->Pole(i);
    const double w = b->Weight(i);
    s.poles.push_back({w * p.X(), w * p.Y(), 0.0, w});
  }
  return fit_circle(s, circle, deviation);
}

// The circle (s, t, radius) a pcurve lies on, where our parameters are the face's own
// (an identity map keeps circles circles); false otherwise.
bool pcurve_circle(Handle(Geom2d_Curve) curve, const ParamMap& map, Vec3& circle, double& deviation) {
  if (!map.u.spans.empty() || !map.v.spans.empty()) return false;
  while (curve->IsKind(STANDARD_TYPE(Geom2d_TrimmedCurve))) curve = Handle(Geom2d_TrimmedCurve)::DownCast(curve)->BasisCurve();
  if (const Handle(Geom2d_Circle) c = Handle(Geom2d_Circle)::DownCast(curve)) {
    circle = {c->Location().X(), c->Location().Y(), c->Radius()};
    deviation = 0;
    return true;
  }
  const Handle(Geom2d_BSplineCurve) b = Handle(Geom2d_BSplineCurve)::DownCast(curve);
  return !b.IsNull() && bspline_circle(b, circle, deviation);
}

EdgeUse sample_edge(const TopoDS_Edge& edge, const TopoDS_Face& face, const Face& out,
                    TrimTolerance tolerance, TopSpeed& top_speed, int edge_id, bool& straight, bool& proven, bool& on_circle, Vec3& circle, double& circle_deviation) {
  double first, last;
  const Handle(Geom2d_Curve) curve = BRep_Tool::CurveOnSurface(edge, face, first, last);
  if (curve.IsNull()) throw InputError("Edge" + std::to_string(edge_id) + " has no curve on the face (pcurve)");
  const ParamMap& map = out.param_map;
  on_circle = pcurve_circle(curve, map, circle, circle_deviation);
  EdgeUse e;
  e.edge_id = edge_id;
  e.seam = BRep_Tool::IsClosed(edge, face);
  e.degenerate = BRep_Tool::Degenerated(edge);
  const ChordBound bound(curve, first, last);
  proven = bound.proven();
  // A circle's arcs are exact where a plane's holes are decided (query/bounds/continuum.h):
  // its polyline need not follow it closer than before (a plate with many holes stays as cheap).
  if (on_circle) tolerance.length = INFINITY;
  const Sampler sampler{map, bound, out.surface, tolerance, top_speed};
  // Lines need no more than their ends (two segments keep a midpoint for the polish's
  // snap); curves start from 16 segments, and at every knot.
  const bool line = curve->IsKind(STANDARD_TYPE(Geom2d_Line));
  std::vector<double> starts = bound.breaks();
  const int initial = line ? 2 : 16;
  if (int(starts.size()) - 1 < initial) {
    starts.clear();
    for (int i = 0; i <= initial; ++i) starts.push_back(first + (last - first) * i / initial);
    for (double k : bound.breaks()) starts.push_back(k);
    std::sort(starts.begin(), starts.end());
    starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
  }
  std::vector<Vec2> at;
  for (double t : starts) at.push_back(bound.at(t));
  e.t.push_back(starts.front());
  e.st.push_back(map.from_original(at.front()));
  straight = true;
  for (size_t i = 0; i + 1 < starts.size(); ++i) sampler.refine(starts[i], starts[i + 1], at[i], at[i + 1], 0, e, straight);
  return e;
}

double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The wire's edges in traversal order with their orientation. BRepTools_WireExplorer
// orders connected wires; when it skips edges, fall back to the stored order and
// let the chaining below put the polylines end to end.
std::vector<TopoDS_Edge> wire_edges(const TopoDS_Wire& wire, const TopoDS_Face& face) {
  std::vector<TopoDS_Edge> ordered, stored;
  for (BRepTools_WireExplorer ex(wire, face); ex.More(); ex.Next()) ordered.push_back(ex.Current());
  for (TopoDS_Iterator it(wire); it.More(); it.Next())
    if (it.Value().ShapeType() == TopAbs_EDGE) stored.push_back(TopoDS::Edge(it.Value()));
  return ordered.size() == stored.size() ? ordered : stored;
}

// A wire's edges as oriented polylines, in the direction the wire runs, before chaining.
struct WirePieces {
  std::vector<std::vector<Vec2>> points;
  std::vector<std::vector<double>> deviations;  // per segment of each piece
  std::vector<uint8_t> exact;                   // the piece's polyline is its pcurve (straight in (s, t))
  std::vector<int> arc;                         // the piece's circle in loop.circles, or -1
  bool empty() const { return points.empty(); }
};

// A joint bridging a gap, or the segment closing one: the loop's whole deviation,
// set once that is known (close_loop).
constexpr double kLoopDeviation = -1;

// Samples the wire's edges into pieces (appending their EdgeUses to out.edges); the
// loop takes their circles, whether all are proven, and their deviation.
WirePieces sample_wire(const TopoDS_Wire& wire, const TopoDS_Face& face, const TopTools_IndexedMapOfShape& edge_ids,
                       const TopTools_IndexedMapOfShape& vertex_ids, TrimTolerance tolerance, TopSpeed& top_speed,
                       Face& out, TrimLoop& loop) {
  WirePieces pieces;
  for (const TopoDS_Edge& edge : wire_edges(wire, face)) {
    bool straight = false, proven = true, on_circle = false;
    Vec3 circle;
    double circle_deviation = 0;
    EdgeUse e = sample_edge(edge, face, out, tolerance, top_speed, edge_ids.FindIndex(edge), straight, proven,
                            on_circle, circle, circle_deviation);
    pieces.arc.push_back(on_circle ? int(loop.circles.size()) : -1);
    if (on_circle) loop.circles.push_back(circle), loop.circle_deviations.push_back(circle_deviation);
    loop.proven = loop.proven && proven;
    // The edge's FORWARD vertex sits at its first parameter, the REVERSED one at its last.
    e.vertex_first = vertex_ids.FindIndex(TopExp::FirstVertex(edge, false));
    e.vertex_last = vertex_ids.FindIndex(TopExp::LastVertex(edge, false));
    std::vector<Vec2> piece = e.st;
    std::vector<double> dev = e.deviations;
    if (edge.Orientation() == TopAbs_REVERSED) {
      std::reverse(piece.begin(), piece.end());
      std::reverse(dev.begin(), dev.end());
    }
    pieces.deviations.push_back(std::move(dev));
    loop.deviation = std::max(loop.deviation, e.deviation);
    pieces.exact.push_back(straight);
    pieces.points.push_back(std::move(piece));
    out.edges.push_back(std::move(e));
  }
  return pieces;
}

// Chains the pieces end to end into the loop, nearest start first; the gaps count as deviation.
void chain_pieces(WirePieces& pieces, TrimLoop& loop) {
  std::vector<bool> used(pieces.points.size(), false);
  size_t cur = 0;
  used[0] = true;
  loop.points = pieces.points[0];
  loop.exact.assign(pieces.points[0].size() - 1, pieces.exact[0]);
  loop.arc.assign(pieces.points[0].size() - 1, pieces.arc[0]);
  loop.deviations = pieces.deviations[0];
  for (size_t n = 1; n < pieces.points.size(); ++n) {
    const Vec2 end = loop.points.back();
    size_t best = 0;
    bool flip = false;
    double best_d = INFINITY;
    for (size_t k = 0; k < pieces.points.size(); ++k) {
      if (used[k]) continue;
      const std::vector<Vec2>& candidate = pieces.points[k];
      if (dist(end, candidate.front()) < best_d) { best_d = dist(end, candidate.front()); best = k; flip = false; }
      if (dist(end, candidate.back()) < best_d) { best_d = dist(end, candidate.back()); best = k; flip = true; }
    }
    used[best] = true;
    cur = best;
    std::vector<Vec2>& piece = pieces.points[cur];
    const std::vector<double>& dev = pieces.deviations[cur];
    if (flip) std::reverse(piece.begin(), piece.end());
    loop.deviation = std::max(loop.deviation, best_d);
    loop.exact.push_back(best_d == 0 ? pieces.exact[cur] : 0);  // the joint to this piece
    loop.deviations.push_back(best_d == 0 ? dev[0] : kLoopDeviation);
    loop.deviations.insert(loop.deviations.end(), dev.begin() + 1, dev.end());
    loop.arc.push_back(best_d == 0 ? pieces.arc[cur] : -1);
    loop.points.insert(loop.points.end(), piece.begin() + 1, piece.end());
    loop.exact.insert(loop.exact.end(), piece.size() - 2, pieces.exact[cur]);
    loop.arc.insert(loop.arc.end(), piece.size() - 2, pieces.arc[cur]);
  }
}

// Closes the chained loop: its last point onto its first where they meet, else a
// straight closing segment; then the loop's deviation, over every segment, stands in
// for the joints' (kLoopDeviation).
void close_loop(TrimLoop& loop) {
  loop.deviation = std::max(loop.deviation, dist(loop.points.back(), loop.points.front()));
  // A closed wire's ends meet, up to the rounding of its pcurve's parameter (a full circle).
  const Vec2 end = loop.points.back();
  const double rounding = 1e-13 * std::max({1.0, std::fabs(end.x), std::fabs(end.y)});
  if (loop.points.size() > 1 && dist(end, loop.points.front()) <= rounding) {
    loop.points.pop_back();  // the closing segment is then the last piece's last one
    loop.deviations.back() += dist(end, loop.points.front());
  } else {
    loop.exact.push_back(0);  // a gap closed by a straight segment: not on the face's edge
    loop.arc.push_back(-1);
    loop.deviations.push_back(kLoopDeviation);
  }
  for (double d : loop.deviations) loop.deviation = std::max(loop.deviation, d);  // the closing rounding on top
  for (double& d : loop.deviations)
    if (d == kLoopDeviation) d = loop.deviation;
  if (loop.circles.empty()) loop.arc.clear();
}

}  // namespace

void build_trims(const TopoDS_Face& face, const TopTools_IndexedMapOfShape& edge_ids,
                 const TopTools_IndexedMapOfShape& vertex_ids, TrimTolerance tolerance, Face& out) {
  const TopoDS_Wire outer = BRepTools::OuterWire(face);
  TopSpeed top_speed(out.surface);
  for (TopExp_Explorer wx(face, TopAbs_WIRE); wx.More(); wx.Next()) {
    const TopoDS_Wire wire = TopoDS::Wire(wx.Current());
    TrimLoop loop;
    loop.outer = wire.IsSame(outer);
    WirePieces pieces = sample_wire(wire, face, edge_ids, vertex_ids, tolerance, top_speed, out, loop);
    if (pieces.empty()) continue;
    chain_pieces(pieces, loop);
    close_loop(loop);
    if (loop.outer) out.loops.insert(out.loops.begin(), std::move(loop));
    else out.loops.push_back(std::move(loop));
  }
}

}  // namespace clearance::brep
