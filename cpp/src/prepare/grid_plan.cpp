#include "prepare/grid_plan.h"

#include <algorithm>
#include <cmath>

#include "model/elementary_bounds.h"

namespace clearance {

namespace {

// Domain pieces between C0 knots: [a0, a1], [a1, a2], ...
std::vector<double> c0_breaks(const std::vector<double>& knots, int degree, double lo, double hi) {
  std::vector<double> b{lo};
  for (size_t i = 0; i < knots.size();) {
    size_t j = i;
    while (j < knots.size() && knots[j] == knots[i]) ++j;
    if (int(j - i) >= degree && knots[i] > lo && knots[i] < hi) b.push_back(knots[i]);
    i = j;
  }
  b.push_back(hi);
  return b;
}

// One direction's columns: the intervals between the pieces' breakpoints
// (GridPlan::span_us; none where the bounds are not per piece) and the C0 knots,
// within the face's domain [c0.front(), c0.back()], each with the cell width it
// needs, halved from a common start, and its piece's index along that direction (-1: none).
struct Column {
  double a, b, h;
  int piece;
};

std::vector<Column> columns(const std::vector<double>& pieces, const std::vector<double>& c0, double h) {
  std::vector<double> at = c0;
  for (double x : pieces)
    if (x > c0.front() && x < c0.back()) at.push_back(x);
  std::sort(at.begin(), at.end());
  at.erase(std::unique(at.begin(), at.end()), at.end());
  std::vector<Column> out;
  for (size_t i = 0; i + 1 < at.size(); ++i) {
    const double mid = 0.5 * (at[i] + at[i + 1]);
    const int piece = pieces.size() < 2 ? -1
                      : int(std::clamp<std::ptrdiff_t>(std::upper_bound(pieces.begin(), pieces.end(), mid) - pieces.begin() - 1,
                                                       0, std::ptrdiff_t(pieces.size()) - 2));
    out.push_back({at[i], at[i + 1], h, piece});
  }
  return out;
}

// A run of columns side by side, with the same width, laid out as one stretch of even
// cells; its first and last columns.
struct Run {
  size_t first, last;
};

// In double: a tiny h over a long domain asks for more cells than an int holds
// (found by fuzzing), and the caps below only compare the count.
double cells_in(double a, double b, double h) { return std::max(1.0, std::ceil((b - a) / h - 1e-9)); }

// At least the cells that the runs will make.
double cells_along(const std::vector<Column>& cols) {
  double n = 0;
  for (const Column& c : cols) n += cells_in(c.a, c.b, c.h);
  return n;
}

std::vector<double> lines_along(const std::vector<Column>& cols, const std::vector<Run>& runs) {
  std::vector<double> out{cols.front().a};
  for (const Run& r : runs) {
    const double a = cols[r.first].a, b = cols[r.last].b;
    const int m = int(cells_in(a, b, cols[r.first].h));
    for (int k = 1; k <= m; ++k) out.push_back(k == m ? b : a + (b - a) * k / m);
  }
  return out;
}

// Eq. 4 for cells h by k under second-derivative bounds m.
double eq4(double h, double k, const double m[3]) { return (h * h * m[0] + 2 * h * k * m[1] + k * k * m[2]) / 8; }

}  // namespace

void face_domain(const Face& face, double& s0, double& s1, double& t0, double& t1) {
  const NurbsSurface& s = face.surface;
  if (face.loops.empty()) {
    s0 = s.u_min(); s1 = s.u_max(); t0 = s.v_min(); t1 = s.v_max();
    return;
  }
  s0 = t0 = INFINITY;
  s1 = t1 = -INFINITY;
  for (const TrimLoop& l : face.loops)
    for (const Vec2& p : l.points) {
      s0 = std::min(s0, p.x - l.deviation); s1 = std::max(s1, p.x + l.deviation);
      t0 = std::min(t0, p.y - l.deviation); t1 = std::max(t1, p.y + l.deviation);
    }
  s0 = std::max(s0, s.u_min()); s1 = std::min(s1, s.u_max());
  t0 = std::max(t0, s.v_min()); t1 = std::min(t1, s.v_max());
  if (!(s1 > s0) || !(t1 > t0)) { s0 = s.u_min(); s1 = s.u_max(); t0 = s.v_min(); t1 = s.v_max(); }
}

// Longest control polygon row along u (dir 0) or v: at least the length of the
// surface's iso-curves for polynomial faces, an estimate for rational ones.
double polygon_length(const NurbsSurface& s, int dir) {
  double best = 0;
  const int rows = dir == 0 ? s.count_v : s.count_u, n = dir == 0 ? s.count_u : s.count_v;
  for (int r = 0; r < rows; ++r) {
    double len = 0;
    for (int k = 0; k + 1 < n; ++k) {
      const Vec4& a = dir == 0 ? s.pole(k, r) : s.pole(r, k);
      const Vec4& b = dir == 0 ? s.pole(k + 1, r) : s.pole(r, k + 1);
      len += norm((1.0 / a.w) * a.xyz() - (1.0 / b.w) * b.xyz());
    }
    best = std::max(best, len);
  }
  return best;
}

GridPlan plan_grid(const Face& face, double target, double max_extent, int min_cells, int max_cells) {
  const NurbsSurface& s = face.surface;
  GridPlan plan;
  plan.spans = second_derivative_bounds(s);
  tighten_elementary_bounds(face, plan.spans);
  // The pieces' breakpoints (a tensor grid, u-major): every u0 and v0, and the last ends.
  for (const SpanBounds& b : plan.spans) { plan.span_us.push_back(b.u0); plan.span_vs.push_back(b.v0); }
  if (!plan.spans.empty()) { plan.span_us.push_back(plan.spans.back().u1); plan.span_vs.push_back(plan.spans.back().v1); }
  for (auto* v : {&plan.span_us, &plan.span_vs}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }

  double s0, s1, t0, t1;
  face_domain(face, s0, s1, t0, t1);
  // The C0 knots inside the domain, where runs of cells break.
  const std::vector<double> c0u = c0_breaks(s.knots_u, s.degree_u, s0, s1), c0v = c0_breaks(s.knots_v, s.degree_v, t0, t1);
  double hu = (s1 - s0) / std::max(1, min_cells), hv = (t1 - t0) / std::max(1, min_cells);
  const double lu = polygon_length(s, 0) * (s1 - s0) / (s.u_max() - s.u_min());
  const double lv = polygon_length(s, 1) * (t1 - t0) / (s.v_max() - s.v_min());
  if (max_extent > 0) {
    if (lu > max_extent) hu = std::min(hu, (s1 - s0) * max_extent / lu);
    if (lv > max_extent) hv = std::min(hv, (t1 - t0) * max_extent / lv);
  }
  // A direction the surface does not move along (a free edge's t, brep/free_elements.h) needs one cell.
  if (lu == 0) hu = s1 - s0;
  if (lv == 0) hv = t1 - t0;
  // The pieces form a tensor grid when the bounds are per piece; else one column each way, under
  // the largest bounds of the spans that meet the domain.
  const size_t nup = plan.span_us.size() > 1 ? plan.span_us.size() - 1 : 0;
  const size_t nvp = plan.span_vs.size() > 1 ? plan.span_vs.size() - 1 : 0;
  const bool pieces = nup * nvp > 0 && nup * nvp == plan.spans.size();
  std::vector<Column> cu = columns(pieces ? plan.span_us : std::vector<double>{}, c0u, hu);
  std::vector<Column> cv = columns(pieces ? plan.span_vs : std::vector<double>{}, c0v, hv);
  double M1 = 0, M2 = 0, M3 = 0;
  for (const SpanBounds& b : plan.spans)
    if (b.u1 > s0 && b.u0 < s1 && b.v1 > t0 && b.v0 < t1) {
      M1 = std::max(M1, b.norm_uu); M2 = std::max(M2, b.norm_uv); M3 = std::max(M3, b.norm_vv);
    }
  auto count = [&] { return cells_along(cu) * cells_along(cv); };
  if (double(cu.size()) * double(cv.size()) > max_cells) {  // more pieces than cells allowed: one grid, as if none
    cu = columns({}, c0u, hu);
    cv = columns({}, c0v, hv);
  }
  auto halve_all = [&](std::vector<Column>& c) { for (Column& x : c) x.h *= 2; };
  // The extent rule yields to the cap (down to a cell per column: C0 knots part them).
  for (double n = count(), was = INFINITY; n > max_cells && n < was; was = n, n = count()) {
    if ((s1 - s0) / cu[0].h > (t1 - t0) / cv[0].h) halve_all(cu); else halve_all(cv);
  }
  // The bounds of the pieces in columns i0..i1 by rows j0..j1, their largest.
  auto bounds = [&](size_t i0, size_t i1, size_t j0, size_t j1, double m[3]) {
    m[0] = m[1] = m[2] = 0;
    for (size_t i = i0; i <= i1; ++i)
      for (size_t j = j0; j <= j1; ++j) {
        const bool own = cu[i].piece >= 0 && cv[j].piece >= 0;
        const SpanBounds* b = own ? &plan.spans[cu[i].piece * nvp + cv[j].piece] : nullptr;
        m[0] = std::max(m[0], b ? b->norm_uu : M1), m[1] = std::max(m[1], b ? b->norm_uv : M2);
        m[2] = std::max(m[2], b ? b->norm_vv : M3);
      }
  };
  // Each piece asks its own column or row to be halved, whichever dominates its K
  // (eq. 4), until its K meets the target: a face whose bounds are large in one corner
  // (a rational face's small weight) refines there, not all over. Worst first, and no
  // further than the cap allows.
  struct Ask { double K; std::vector<Column>* cols; size_t i; };
  for (bool more = true; more;) {
    std::vector<Ask> asks;
    for (size_t i = 0; i < cu.size(); ++i)
      for (size_t j = 0; j < cv.size(); ++j) {
        double m[3];
        bounds(i, i, j, j, m);
        const double h = cu[i].h, k = cv[j].h, K = eq4(h, k, m);
        if (!(K > target)) continue;
        const bool along_u = h * h * m[0] + h * k * m[1] >= k * k * m[2] + h * k * m[1];
        asks.push_back({K, along_u ? &cu : &cv, along_u ? i : j});
      }
    std::sort(asks.begin(), asks.end(), [](const Ask& a, const Ask& b) { return a.K > b.K; });
    bool halved = false;
    std::vector<std::pair<std::vector<Column>*, size_t>> done;  // a column is halved once a round
    for (const Ask& a : asks) {
      if (std::find(done.begin(), done.end(), std::make_pair(a.cols, a.i)) != done.end()) continue;
      Column& c = (*a.cols)[a.i];
      c.h /= 2;
      if (count() > max_cells) { c.h *= 2; more = false; break; }
      done.emplace_back(a.cols, a.i);
      halved = true;
    }
    more = more && halved;
  }
  // Columns of one width side by side make one run of even cells where its cells still
  // meet the target (or do no worse than either column alone, at the cap) under the
  // bounds of all the pieces they then span, against every row; never across a C0 knot
  // (multiplicity >= degree), where the second derivative bound does not hold. Then
  // the rows, against the runs of columns: each block of cells meets it.
  auto merge = [&](const std::vector<Column>& cols, const std::vector<double>& c0, auto&& K_with) {
    std::vector<Run> out;
    for (size_t i = 0; i < cols.size(); ++i) {
      if (!out.empty()) {
        Run& r = out.back();
        if (cols[i].h == cols[r.first].h && !std::binary_search(c0.begin(), c0.end(), cols[i].a) &&
            K_with(r.first, i) <= std::max({target, K_with(r.first, r.last), K_with(i, i)})) {
          r.last = i;
          continue;
        }
      }
      out.push_back({i, i});
    }
    return out;
  };
  const std::vector<Run> ru = merge(cu, c0u, [&](size_t i0, size_t i1) {
    double worst = 0, m[3];
    for (size_t j = 0; j < cv.size(); ++j) bounds(i0, i1, j, j, m), worst = std::max(worst, eq4(cu[i0].h, cv[j].h, m));
    return worst;
  });
  const std::vector<Run> rv = merge(cv, c0v, [&](size_t j0, size_t j1) {
    double worst = 0, m[3];
    for (const Run& r : ru) bounds(r.first, r.last, j0, j1, m), worst = std::max(worst, eq4(cu[r.first].h, cv[j0].h, m));
    return worst;
  });
  plan.us = lines_along(cu, ru);
  plan.vs = lines_along(cv, rv);
  return plan;
}

}  // namespace clearance
