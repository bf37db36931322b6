#include "brep/trim_polylines.h"

#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom2d_Line.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>
#include <algorithm>
#include <cmath>

#include "clearance/errors.h"

namespace clearance::brep {

namespace {

constexpr int kMaxDepth = 14;  // at most 2^14 segments per initial segment

double chord_distance(Vec2 p, Vec2 a, Vec2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double f = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  f = std::clamp(f, 0.0, 1.0);
  return std::hypot(p.x - a.x - f * dx, p.y - a.y - f * dy);
}

struct Sampler {
  const Handle(Geom2d_Curve)& curve;
  const ParamMap& map;
  double tolerance;
  Vec2 at(double t) const {
    const gp_Pnt2d p = curve->Value(t);
    return map.from_original({p.X(), p.Y()});
  }
  // Appends samples in (ta, tb]; splits while an interior probe leaves the chord.
  void refine(double ta, Vec2 a, double tb, Vec2 b, int depth, EdgeUse& e) const {
    double worst = 0;
    for (double f : {0.25, 0.5, 0.75}) worst = std::max(worst, chord_distance(at(ta + f * (tb - ta)), a, b));
    if (worst > tolerance && depth < kMaxDepth) {
      const double tm = 0.5 * (ta + tb);
      const Vec2 m = at(tm);
      refine(ta, a, tm, m, depth + 1, e);
      refine(tm, m, tb, b, depth + 1, e);
      return;
    }
    // Measured deviation of the final segment, on finer probes than the split test.
    for (int k = 1; k < 8; ++k) e.deviation = std::max(e.deviation, chord_distance(at(ta + k * (tb - ta) / 8), a, b));
    e.t.push_back(tb);
    e.st.push_back(b);
  }
};

EdgeUse sample_edge(const TopoDS_Edge& edge, const TopoDS_Face& face, const ParamMap& map,
                    double tolerance, int edge_id) {
  double first, last;
  const Handle(Geom2d_Curve) curve = BRep_Tool::CurveOnSurface(edge, face, first, last);
  if (curve.IsNull()) throw InputError("Edge" + std::to_string(edge_id) + " has no curve on the face (pcurve)");
  EdgeUse e;
  e.edge_id = edge_id;
  e.seam = BRep_Tool::IsClosed(edge, face);
  e.degenerate = BRep_Tool::Degenerated(edge);
  const Sampler sampler{curve, map, tolerance};
  const int initial = curve->IsKind(STANDARD_TYPE(Geom2d_Line)) ? 2 : 16;
  e.t.push_back(first);
  e.st.push_back(sampler.at(first));
  for (int i = 0; i < initial; ++i) {
    const double ta = first + (last - first) * i / initial, tb = first + (last - first) * (i + 1) / initial;
    sampler.refine(ta, e.st.back(), tb, sampler.at(tb), 0, e);
  }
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

}  // namespace

void build_trims(const TopoDS_Face& face, const TopTools_IndexedMapOfShape& edge_ids,
                 const TopTools_IndexedMapOfShape& vertex_ids, double tolerance, Face& out) {
  const TopoDS_Wire outer = BRepTools::OuterWire(face);
  for (TopExp_Explorer wx(face, TopAbs_WIRE); wx.More(); wx.Next()) {
    const TopoDS_Wire wire = TopoDS::Wire(wx.Current());
    // Oriented polylines of the wire's edges, in the direction the wire runs.
    std::vector<std::vector<Vec2>> pieces;
    std::vector<uint8_t> piece_exact;  // the piece's polyline is its pcurve (straight in (s, t))
    TrimLoop loop;
    loop.outer = wire.IsSame(outer);
    for (const TopoDS_Edge& edge : wire_edges(wire, face)) {
      EdgeUse e = sample_edge(edge, face, out.param_map, tolerance, edge_ids.FindIndex(edge));
      // The edge's FORWARD vertex sits at its first parameter, the REVERSED one at its last.
      e.vertex_first = vertex_ids.FindIndex(TopExp::FirstVertex(edge, false));
      e.vertex_last = vertex_ids.FindIndex(TopExp::LastVertex(edge, false));
      std::vector<Vec2> piece = e.st;
      if (edge.Orientation() == TopAbs_REVERSED) std::reverse(piece.begin(), piece.end());
      loop.deviation = std::max(loop.deviation, e.deviation);
      piece_exact.push_back(e.deviation <= 1e-14 * std::max(1.0, std::fabs(piece.front().x) + std::fabs(piece.front().y)));
      pieces.push_back(std::move(piece));
      out.edges.push_back(std::move(e));
    }
    if (pieces.empty()) continue;
    // Chain the pieces end to end, nearest start first; the gaps count as deviation.
    std::vector<bool> used(pieces.size(), false);
    size_t cur = 0;
    used[0] = true;
    loop.points = pieces[0];
    loop.exact.assign(pieces[0].size() - 1, piece_exact[0]);
    for (size_t n = 1; n < pieces.size(); ++n) {
      const Vec2 end = loop.points.back();
      size_t best = 0;
      bool flip = false;
      double best_d = INFINITY;
      for (size_t k = 0; k < pieces.size(); ++k) {
        if (used[k]) continue;
        if (dist(end, pieces[k].front()) < best_d) { best_d = dist(end, pieces[k].front()); best = k; flip = false; }
        if (dist(end, pieces[k].back()) < best_d) { best_d = dist(end, pieces[k].back()); best = k; flip = true; }
      }
      used[best] = true;
      cur = best;
      std::vector<Vec2>& piece = pieces[cur];
      if (flip) std::reverse(piece.begin(), piece.end());
      loop.deviation = std::max(loop.deviation, best_d);
      loop.exact.push_back(best_d == 0 ? piece_exact[cur] : 0);  // the joint to this piece
      loop.points.insert(loop.points.end(), piece.begin() + 1, piece.end());
      loop.exact.insert(loop.exact.end(), piece.size() - 2, piece_exact[cur]);
    }
    loop.deviation = std::max(loop.deviation, dist(loop.points.back(), loop.points.front()));
    if (loop.points.size() > 1 && dist(loop.points.back(), loop.points.front()) == 0) {
      loop.points.pop_back();  // the closing segment is then the last piece's last one
    } else {
      loop.exact.push_back(0);  // a gap closed by a straight segment: not on the face's edge
    }
    if (loop.outer) out.loops.insert(out.loops.begin(), std::move(loop));
    else out.loops.push_back(std::move(loop));
  }
}

}  // namespace clearance::brep
