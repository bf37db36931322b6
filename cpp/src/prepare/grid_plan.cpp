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

// In double: a tiny h over a long domain asks for more cells than an int holds
// (found by fuzzing), and the caps below only compare the count.
double cells_along(const std::vector<double>& breaks, double h) {
  double n = 0;
  for (size_t i = 0; i + 1 < breaks.size(); ++i) n += std::max(1.0, std::ceil((breaks[i + 1] - breaks[i]) / h - 1e-9));
  return n;
}

std::vector<double> lines_along(const std::vector<double>& breaks, double h) {
  std::vector<double> out{breaks.front()};
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    const int m = std::max(1, int(std::ceil((breaks[i + 1] - breaks[i]) / h - 1e-9)));
    for (int k = 1; k <= m; ++k) out.push_back(k == m ? breaks[i + 1] : breaks[i] + (breaks[i + 1] - breaks[i]) * k / m);
  }
  return out;
}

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
  double M1 = 0, M2 = 0, M3 = 0;  // over the spans that meet the domain
  for (const SpanBounds& b : plan.spans)
    if (b.u1 > s0 && b.u0 < s1 && b.v1 > t0 && b.v0 < t1) {
      M1 = std::max(M1, b.norm_uu); M2 = std::max(M2, b.norm_uv); M3 = std::max(M3, b.norm_vv);
    }
  const std::vector<double> bu = c0_breaks(s.knots_u, s.degree_u, s0, s1);
  const std::vector<double> bv = c0_breaks(s.knots_v, s.degree_v, t0, t1);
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
  while (cells_along(bu, hu) * cells_along(bv, hv) > max_cells) {  // the extent rule yields to the cap
    if ((s1 - s0) / hu > (t1 - t0) / hv) hu *= 2; else hv *= 2;
  }
  for (;;) {
    const double K = (hu * hu * M1 + 2 * hu * hv * M2 + hv * hv * M3) / 8;  // eq. 4
    if (!(K > target)) break;
    const double cu = hu * hu * M1 + hu * hv * M2, cv = hv * hv * M3 + hu * hv * M2;
    const double nhu = cu >= cv ? hu / 2 : hu, nhv = cu >= cv ? hv : hv / 2;
    if (cells_along(bu, nhu) * cells_along(bv, nhv) > max_cells) break;
    hu = nhu;
    hv = nhv;
  }
  plan.us = lines_along(bu, hu);
  plan.vs = lines_along(bv, hv);
  return plan;
}

}  // namespace clearance
