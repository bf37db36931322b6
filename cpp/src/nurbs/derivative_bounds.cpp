// Per-span bounds of the second partial derivatives (docs/ARCHITECTURE.md, "Deviation bound K").
//
// Derivatives of the homogeneous surface P(u,v) are B-splines whose control
// points are differences of the net (Piegl & Tiller eq. 3.8); on one span they
// lie in the convex hull of the few control points that act there. For a
// rational S = P / w the quotient rule gives
//   S_u  = (P_u - w_u S) / w
//   S_uu = (P_uu - 2 w_u S_u - w_uu S) / w
//   S_uv = (P_uv - w_u S_v - w_v S_u - w_uv S) / w
// and each term is bounded by the derivative nets of P and w, with w >= the
// smallest weight on the span. S is taken relative to the span's centre point
// (P shifted by w * c) so that |S| is the span's radius, not its distance from
// the origin: that keeps the bound tight far from the origin.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "clearance/nurbs.h"

namespace clearance {

namespace {

// Pieces per knot span and direction, the most for a rational span whose weights
// spread widely, and the most pieces per face (memory: 48 bytes of table each).
constexpr int kPieces = 4, kMostRationalPieces = 32;
constexpr double kMaxPieces = 4096;

// A local window of control points, [i][j] at v[i * nj + j]: flat, so that a span's
// nets cost one allocation each, not one per row (the preparation made millions).
struct Net {
  int ni = 0, nj = 0;
  std::vector<Vec4> v;
  Net() = default;
  Net(int i, int j) : ni(i), nj(j), v(size_t(i) * size_t(j)) {}
  Vec4& at(int i, int j) { return v[size_t(i) * nj + j]; }
  const Vec4& at(int i, int j) const { return v[size_t(i) * nj + j]; }
};

// One derivative step of a local net along u (dir 0) or v (dir 1):
// Q'_i = (deg - d + 1) (Q_{i+1} - Q_i) / (U[g + deg + 1] - U[g + d]), g the global index.
Net differentiate(const Net& Q, int dir, const std::vector<double>& U, int degree, int first, int order) {
  const int n = dir == 0 ? Q.ni - 1 : Q.nj - 1;
  Net R(dir == 0 ? n : Q.ni, dir == 0 ? Q.nj : n);
  for (int a = 0; a < n; ++a) {
    const int g = first + a;
    const double span = U[g + degree + 1] - U[g + order];
    const double f = span > 0 ? (degree - order + 1) / span : 0.0;  // empty span: basis is zero
    for (int b = 0; b < (dir == 0 ? Q.nj : Q.ni); ++b) {
      const Vec4& q1 = dir == 0 ? Q.at(a + 1, b) : Q.at(b, a + 1);
      const Vec4& q0 = dir == 0 ? Q.at(a, b) : Q.at(b, a);
      Vec4& r = dir == 0 ? R.at(a, b) : R.at(b, a);
      r = {f * (q1.x - q0.x), f * (q1.y - q0.y), f * (q1.z - q0.z), f * (q1.w - q0.w)};
    }
  }
  return R;
}

struct NetBound {
  Vec3 axis;         // per-coordinate max |.| of the spatial part
  double norm = 0;   // max Euclidean norm of the spatial part
  double w = 0;      // max |.| of the weight part
};

NetBound bound(const Net& Q) {
  NetBound b;
  for (const Vec4& q : Q.v) {
    b.axis = max(b.axis, abs(q.xyz()));
    b.norm = std::max(b.norm, norm(q.xyz()));
    b.w = std::max(b.w, std::fabs(q.w));
  }
  return b;
}

// Is s, along direction dir (0: u), a translation of one curve: every row of poles
// across dir the first one moved by the same step, at the same weights? Then its
// derivatives along the other direction are the same on every line across dir.
bool extruded(const NurbsSurface& s, int dir) {
  const int n = dir == 0 ? s.count_u : s.count_v, m = dir == 0 ? s.count_v : s.count_u;
  auto at = [&](int i, int j) { return dir == 0 ? s.pole(i, j) : s.pole(j, i); };  // i along dir
  double scale = 0;
  for (const Vec4& q : s.poles) scale = std::max(scale, std::fabs(q.x) + std::fabs(q.y) + std::fabs(q.z));
  const double eps = 1e-12 * (scale + 1);
  for (int i = 1; i < n; ++i) {
    const Vec4 a0 = at(i - 1, 0), b0 = at(i, 0);
    const Vec3 step = (1 / b0.w) * b0.xyz() - (1 / a0.w) * a0.xyz();
    for (int j = 0; j < m; ++j) {
      const Vec4 a = at(i - 1, j), b = at(i, j);
      const Vec3 d = (1 / b.w) * b.xyz() - (1 / a.w) * a.xyz();
      if (a.w != b.w || !(norm(d - step) <= eps)) return false;
    }
  }
  return true;
}

// Pieces for a rational surface: the quotient's bound divides by a span's smallest
// weight, and the shorter a piece the closer its weights lie together; four more per
// doubling of the weights' spread beyond two (a patch with weights from 0.05 to 20 kept
// K hundreds of times the surface's with four, and its queries went to the pair cap;
// OCCT's conics spread theirs by sqrt 2 at most).
int rational_pieces(const NurbsSurface& s) {
  double lo = INFINITY, hi = 0;
  for (const Vec4& q : s.poles) lo = std::min(lo, q.w), hi = std::max(hi, q.w);
  const double spread = hi / lo;
  if (!(spread > 2)) return kPieces;
  return std::min(kMostRationalPieces, kPieces * int(std::ceil(std::log2(spread))));
}

int spans(const std::vector<double>& knots, int degree, int count) {
  int n = 0;
  for (int k = degree; k < count; ++k) n += knots[k] < knots[k + 1];
  return n;
}

}  // namespace

std::vector<SpanBounds> knot_span_bounds(const NurbsSurface& s) {
  const int p = s.degree_u, q = s.degree_v;
  for (const Vec4& P : s.poles)
    if (!(P.w > 0)) throw std::invalid_argument("NURBS surface has a non-positive weight");
  std::vector<SpanBounds> out;
  for (int k = p; k < s.count_u; ++k) {
    if (!(s.knots_u[k] < s.knots_u[k + 1])) continue;
    for (int l = q; l < s.count_v; ++l) {
      if (!(s.knots_v[l] < s.knots_v[l + 1])) continue;
      SpanBounds b;
      b.u0 = s.knots_u[k]; b.u1 = s.knots_u[k + 1];
      b.v0 = s.knots_v[l]; b.v1 = s.knots_v[l + 1];
      const Vec3 c = evaluate(s, 0.5 * (b.u0 + b.u1), 0.5 * (b.v0 + b.v1));

      // The span's window of control points, shifted so that S is relative to c.
      const int fu = k - p, fv = l - q;
      Net W(p + 1, q + 1);
      double wmin = INFINITY;
      Vec3 s_axis;
      double s_norm = 0;
      for (int i = 0; i <= p; ++i)
        for (int j = 0; j <= q; ++j) {
          const Vec4& P = s.pole(fu + i, fv + j);
          W.at(i, j) = {P.x - P.w * c.x, P.y - P.w * c.y, P.z - P.w * c.z, P.w};
          const Vec3 rel = (1.0 / P.w) * W.at(i, j).xyz();  // S - c is a convex combination of these
          s_axis = max(s_axis, abs(rel));
          s_norm = std::max(s_norm, norm(rel));
          wmin = std::min(wmin, P.w);
        }
      // The derivative nets, each from the one before it (a derivative of an order above
      // the degree vanishes: an empty bound).
      const Net Wu = p >= 1 ? differentiate(W, 0, s.knots_u, p, fu, 1) : Net();
      const Net Wv = q >= 1 ? differentiate(W, 1, s.knots_v, q, fv, 1) : Net();
      const NetBound Pu = bound(Wu), Pv = bound(Wv);
      const NetBound Puu = p >= 2 ? bound(differentiate(Wu, 0, s.knots_u, p, fu, 2)) : NetBound{};
      const NetBound Puv = p >= 1 && q >= 1 ? bound(differentiate(Wu, 1, s.knots_v, q, fv, 1)) : NetBound{};
      const NetBound Pvv = q >= 2 ? bound(differentiate(Wv, 1, s.knots_v, q, fv, 2)) : NetBound{};

      const double iw = 1.0 / wmin;
      // First derivatives, then second, in both norms (same formula, other magnitudes).
      const double su_n = iw * (Pu.norm + Pu.w * s_norm);
      const double sv_n = iw * (Pv.norm + Pv.w * s_norm);
      const Vec3 su_a = iw * (Pu.axis + Pu.w * s_axis);
      const Vec3 sv_a = iw * (Pv.axis + Pv.w * s_axis);
      b.norm_uu = iw * (Puu.norm + 2 * Pu.w * su_n + Puu.w * s_norm);
      b.norm_uv = iw * (Puv.norm + Pu.w * sv_n + Pv.w * su_n + Puv.w * s_norm);
      b.norm_vv = iw * (Pvv.norm + 2 * Pv.w * sv_n + Pvv.w * s_norm);
      b.axis_uu = iw * (Puu.axis + (2 * Pu.w) * su_a + Puu.w * s_axis);
      b.axis_uv = iw * (Puv.axis + Pu.w * sv_a + Pv.w * su_a + Puv.w * s_axis);
      b.axis_vv = iw * (Pvv.axis + (2 * Pv.w) * sv_a + Pvv.w * s_axis);
      out.push_back(b);
    }
  }
  return out;
}

std::vector<SpanBounds> second_derivative_bounds(const NurbsSurface& s) {
  const std::vector<SpanBounds> coarse = knot_span_bounds(s);  // also checks the weights
  // Pieces per span: a piece's net bounds its own second derivatives, which change
  // along a span (a refined patch near a line of minima takes its piece's, not the
  // span's largest); a rational net bounds its quotient loosely besides (the smallest
  // weight divides everything), and cutting the span brings each piece's weights
  // together. A direction of degree 1 is straight along itself; the second derivatives
  // along the other direction do not change across it where the face is an extrusion
  // (a cylinder), and are not cut there. Where they do (a ruled face's S_ss grows from
  // its straight edge to its curved one) it is cut too: a piece at the straight edge
  // bounds them small, where a line of minima may run along it (U_Joint_2 beside its copy).
  const int su = spans(s.knots_u, s.degree_u, s.count_u), sv = spans(s.knots_v, s.degree_v, s.count_v);
  const bool cut_u = s.degree_u > 1 || !extruded(s, 0), cut_v = s.degree_v > 1 || !extruded(s, 1);
  int pieces = s.rational ? rational_pieces(s) : kPieces;
  while (pieces > 1 && double(su) * sv * (cut_u ? pieces : 1) * (cut_v ? pieces : 1) > kMaxPieces) --pieces;
  const int pu = cut_u ? pieces : 1, pv = cut_v ? pieces : 1;
  if (pu * pv == 1) return coarse;
  std::vector<SpanBounds> fine = knot_span_bounds(split_spans(s, pu, pv));
  // Both bounds hold on a piece: keep the smaller of each.
  size_t c = 0;
  for (size_t i = 0; i < fine.size(); ++i) {
    SpanBounds& f = fine[i];
    const SpanBounds* parent = nullptr;
    for (size_t k = 0; k < coarse.size() && !parent; ++k) {
      const SpanBounds& b = coarse[(c + k) % coarse.size()];  // usually the same or the next span
      if (f.u0 >= b.u0 && f.u1 <= b.u1 && f.v0 >= b.v0 && f.v1 <= b.v1) { parent = &b; c = (c + k) % coarse.size(); }
    }
    if (!parent) continue;
    auto tight = [](Vec3 a, const Vec3& b) { return Vec3{std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)}; };
    f.axis_uu = tight(f.axis_uu, parent->axis_uu);
    f.axis_uv = tight(f.axis_uv, parent->axis_uv);
    f.axis_vv = tight(f.axis_vv, parent->axis_vv);
    f.norm_uu = std::min(f.norm_uu, parent->norm_uu);
    f.norm_uv = std::min(f.norm_uv, parent->norm_uv);
    f.norm_vv = std::min(f.norm_vv, parent->norm_vv);
  }
  return fine;
}

}  // namespace clearance
