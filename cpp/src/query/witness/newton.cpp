#include "query/witness/newton.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "clearance/trims.h"
#include "prepare/grid_plan.h"
#include "compute/motion.h"
#include "query/refinement/patch.h"

namespace clearance {

namespace {

struct Eval {
  Vec3 p, du, dv, duu, duv, dvv;
};

Eval eval(const PolishPoint& q) {
  if (!q.body) return {q.point, {}, {}, {}, {}, {}};
  const SurfaceDerivatives d = evaluate_derivatives(q.body->model().faces[q.face].surface, q.st.x, q.st.y);
  const auto& m = q.body->placement();
  return {place(m, d.p), rotate(m, d.du), rotate(m, d.dv),
          rotate(m, d.duu), rotate(m, d.duv), rotate(m, d.dvv)};
}

// Where Newton may take q: its face's trim box (face_domain, made once per body) within
// q's own region.
ParamRect box_of(const PolishPoint& q) {
  const auto& d = q.body->trims().domains[q.face];
  const ParamRect& r = q.region;
  const double s0 = std::max(d[0], r.s0), s1 = std::min(d[1], r.s1), t0 = std::max(d[2], r.t0), t1 = std::min(d[3], r.t1);
  return {s0, std::max(s0, s1), t0, std::max(t0, t1)};
}

void clamp_to_face(PolishPoint& q) {
  if (!q.body) return;
  const auto b = box_of(q);
  q.st = {std::clamp(q.st.x, b.s0, b.s1), std::clamp(q.st.y, b.t0, b.t1)};
}

// Solves the n x n system A x = b (n <= 4) by Gaussian elimination with pivoting.
bool solve(int n, double A[4][4], double b[4], double x[4]) {
  for (int c = 0; c < n; ++c) {
    int p = c;
    for (int r = c + 1; r < n; ++r)
      if (std::fabs(A[r][c]) > std::fabs(A[p][c])) p = r;
    if (!(std::fabs(A[p][c]) > 1e-300)) return false;
    std::swap(A[p], A[c]);
    std::swap(b[p], b[c]);
    for (int r = c + 1; r < n; ++r) {
      const double f = A[r][c] / A[c][c];
      for (int k = c; k < n; ++k) A[r][k] -= f * A[c][k];
      b[r] -= f * b[c];
    }
  }
  for (int r = n - 1; r >= 0; --r) {
    double s = b[r];
    for (int k = r + 1; k < n; ++k) s -= A[r][k] * x[k];
    x[r] = s / A[r][r];
  }
  return true;
}

}  // namespace

double polish_pair(PolishPoint& a, PolishPoint& b, int iterations) {
  Eval ea = eval(a), eb = eval(b);
  double f = dot(ea.p - eb.p, ea.p - eb.p), lambda = 1e-9;
  for (int it = 0; it < iterations; ++it) {
    // Unknowns: (s_a, t_a) when a is a surface, (s_b, t_b) when b is. The Hessian of
    // |r|^2 / 2, r = a - b, is J^T J plus r against each side's second derivatives:
    // Gauss-Newton alone overshoots along a curved surface by about its distance over
    // its radius (a point 18 from a cylinder of radius 2: a step ten times too long),
    // and damping then crawls; with the curvature term, Newton steps straight there.
    Vec3 J[4];
    double C[4][4] = {};  // the curvature term
    int n = 0;
    const Vec3 r = ea.p - eb.p;
    if (a.body) {
      C[n][n] = dot(r, ea.duu); C[n][n + 1] = C[n + 1][n] = dot(r, ea.duv); C[n + 1][n + 1] = dot(r, ea.dvv);
      J[n++] = ea.du; J[n++] = ea.dv;
    }
    if (b.body) {
      C[n][n] = -dot(r, eb.duu); C[n][n + 1] = C[n + 1][n] = -dot(r, eb.duv); C[n + 1][n + 1] = -dot(r, eb.dvv);
      J[n++] = -1.0 * eb.du; J[n++] = -1.0 * eb.dv;
    }
    if (n == 0) break;
    double A[4][4], g[4], x[4];
    double scale = 0;
    for (int i = 0; i < n; ++i) scale = std::max(scale, dot(J[i], J[i]));
    for (int i = 0; i < n; ++i) {
      const double jj = dot(J[i], J[i]);
      for (int j = 0; j < n; ++j) A[i][j] = dot(J[i], J[j]) + C[i][j];
      // Marquardt's scaling: each unknown damped by its own J^T J, so that the step does
      // not depend on the parameters' scale (knots over [0, 1e5] or [0, 1]). Where the
      // curvature makes the Hessian indefinite (a saddle), damping grows until the step
      // goes down.
      A[i][i] += lambda * (jj > 1e-300 * scale ? jj : (scale > 0 ? scale : 1.0));
      g[i] = -dot(J[i], r);
    }
    // A parameter on an edge of its box that the descent would push across is held
    // there (its row and column taken out): the step then goes along the edge, where
    // clamping the whole step would have lost it (two grid corners at their domains'
    // corners stalled thirty iterations so).
    {
      int k = 0;
      for (const PolishPoint* q : {&a, &b}) {
        if (!q->body) continue;
        const auto box = box_of(*q);
        const double at[2] = {q->st.x, q->st.y};
        for (int d = 0; d < 2; ++d, ++k)
          if ((at[d] <= box.lo(d) && g[k] < 0) || (at[d] >= box.hi(d) && g[k] > 0)) {
            for (int j = 0; j < n; ++j) A[k][j] = A[j][k] = 0;
            A[k][k] = 1;
            g[k] = 0;
          }
      }
    }
    if (!solve(n, A, g, x)) break;
    PolishPoint na = a, nb = b;
    int k = 0;
    if (a.body) { na.st = {a.st.x + x[0], a.st.y + x[1]}; k = 2; clamp_to_face(na); }
    if (b.body) { nb.st = {b.st.x + x[k], b.st.y + x[k + 1]}; clamp_to_face(nb); }
    const Eval fa = eval(na), fb = eval(nb);
    const double nf = dot(fa.p - fb.p, fa.p - fb.p);
    if (nf < f) {
      a = na; b = nb; ea = fa; eb = fb;
      const double gain = f - nf;
      f = nf;
      lambda = std::max(lambda * 0.3, 1e-12);
      if (gain <= 1e-30 + 1e-15 * f) break;  // a rounding's worth of the squared distance
    } else {
      lambda *= 10;
      if (lambda > 1e6) break;
    }
  }
  a.point = ea.p;
  b.point = eb.p;
  return std::sqrt(f);
}

namespace {

bool on_its_face(const PolishPoint& q) { return !q.body || on_face(q.body->model().faces[q.face], q.body->trims().index[q.face], q.st); }

// Moves `off` onto its face's boundary, to the point nearest `other`, near where it left
// the face: from the trim polygon's segment nearest to it in (s, t), along the polygon
// while the distance keeps falling (a minimum along an edge may lie many short segments
// away). Every candidate is a point of the face's edge: a polyline vertex (a sample of
// the exact pcurve), or any point of a straight, exact segment.
bool to_boundary(PolishPoint& off, const Vec3& other) {
  const TrimIndex& trims = off.body->trims().index[off.face];
  const std::vector<TrimSegment>& segs = trims.segments();
  if (segs.empty()) return false;
  const size_t k = size_t(trims.nearest(off.st));
  double best_d = INFINITY;
  Vec2 best_st = off.st;
  auto at = [](const TrimSegment& g, double f) { return Vec2{g.a.x + f * (g.b.x - g.a.x), g.a.y + f * (g.b.y - g.a.y)}; };
  auto gap = [&](Vec2 st) { return norm(placed_point(*off.body, off.face, st.x, st.y) - other); };
  // The segment's best candidate, offered; true when it beat the best so far.
  auto visit = [&](const TrimSegment& g) {
    const double before = best_d;
    auto consider = [&](Vec2 st) {
      if (const double d = gap(st); d < best_d) { best_d = d; best_st = st; }
    };
    consider(g.a);
    consider(g.b);
    if (g.exact) {
      double lo = 0, hi = 1;  // golden section on the straight segment
      constexpr double r = 0.6180339887498949;
      double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo), f1 = gap(at(g, x1)), f2 = gap(at(g, x2));
      for (int it = 0; it < 40 && hi - lo > 1e-12; ++it) {
        if (f1 < f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - r * (hi - lo); f1 = gap(at(g, x1)); }
        else { lo = x1; x1 = x2; f1 = f2; x2 = lo + r * (hi - lo); f2 = gap(at(g, x2)); }
      }
      consider(at(g, f1 < f2 ? x1 : x2));
    }
    return best_d < before;
  };
  visit(segs[k]);
  // Along the polygon both ways, segment by segment while each improves: neighbours are
  // the adjacent entries that share an end (a loop's segments run in order).
  for (int dir : {-1, 1}) {
    size_t m = k;
    for (;;) {
      const size_t next = m + dir;
      if (next >= segs.size()) break;
      const bool joined = dir > 0 ? segs[next].a.x == segs[m].b.x && segs[next].a.y == segs[m].b.y
                                  : segs[next].b.x == segs[m].a.x && segs[next].b.y == segs[m].a.y;
      if (!joined || !visit(segs[next])) break;
      m = next;
    }
  }
  off.st = best_st;
  off.point = placed_point(*off.body, off.face, off.st.x, off.st.y);
  return true;
}

// A point that Newton left on an exact trim segment (a face's straight edge) a hair from
// one of the segment's ends, where the distance is flat: the end instead, when no
// farther than rounding. The ends are the edge's own samples (its vertices, a line's
// midpoint), so the witness is named as the edge's or the vertex's point.
void snap_to_samples(PolishPoint& q, const PolishPoint& other, double& d) {
  if (!q.body) return;
  const TrimSegment* g = q.body->trims().index[q.face].exact_at(q.st, on_trim_eps(q.body->model().faces[q.face]));
  if (!g) return;  // inside the face, or on a curved trim
  for (const Vec2 end : {g->a, g->b}) {
    const Vec3 p = placed_point(*q.body, q.face, end.x, end.y);
    if (const double dn = norm(p - other.point); dn <= d * (1 + 1e-15)) {
      q.st = end;
      q.point = p;
      d = dn;
      return;
    }
  }
}

}  // namespace

bool polish_on_faces(PolishPoint& a, PolishPoint& b, double& d) {
  d = polish_pair(a, b);
  bool ok_a = on_its_face(a), ok_b = on_its_face(b);
  auto done = [&] {
    snap_to_samples(a, b, d);
    snap_to_samples(b, a, d);
    return true;
  };
  if (ok_a && ok_b) return done();
  if (!ok_a) ok_a = to_boundary(a, b.point);
  if (!ok_b) ok_b = to_boundary(b, a.point);
  if (!(ok_a && ok_b)) return false;
  d = norm(a.point - b.point);
  for (int turn = 0; turn < 6; ++turn) {
    const double start = d;
    for (int k = 0; k < 2; ++k) {
      PolishPoint& mover = k ? a : b;
      const PolishPoint& held = k ? b : a;
      if (!mover.body) continue;
      PolishPoint moved = mover;
      PolishPoint fixed{nullptr, held.face, held.st, held.point};
      double dn = polish_pair(fixed, moved);
      if (!on_its_face(moved)) {
        if (!to_boundary(moved, held.point)) continue;
        dn = norm(moved.point - held.point);
      }
      if (dn < d) { mover = moved; d = dn; }
    }
    if (!(d < start * (1 - 1e-12))) break;
  }
  return done();
}

}  // namespace clearance
