#include "clearance/param_map.h"

#include <algorithm>
#include <cmath>

namespace clearance {

namespace {

double forward(const ParamSpan& sp, double s) {
  const double ms = 0.5 * (sp.s0 + sp.s1), hs = 0.5 * (sp.s1 - sp.s0);
  const double mu = 0.5 * (sp.u0 + sp.u1), hu = 0.5 * (sp.u1 - sp.u0);
  const double x = (s - ms) / hs;  // -1 .. 1 on the span
  if (sp.law == ParamLaw::affine) return mu + x * hu;
  return mu + 2.0 * std::atan(x * std::tan(0.5 * hu));
}

double inverse(const ParamSpan& sp, double u) {
  const double ms = 0.5 * (sp.s0 + sp.s1), hs = 0.5 * (sp.s1 - sp.s0);
  const double mu = 0.5 * (sp.u0 + sp.u1), hu = 0.5 * (sp.u1 - sp.u0);
  if (sp.law == ParamLaw::affine) return ms + hs * (u - mu) / hu;
  return ms + hs * std::tan(0.5 * (u - mu)) / std::tan(0.5 * hu);
}

// The span that holds x (by s or by u); outside the range, the end span extends.
template <class Key>
const ParamSpan& locate(const std::vector<ParamSpan>& spans, double x, Key key) {
  auto it = std::upper_bound(spans.begin(), spans.end(), x,
                             [&](double a, const ParamSpan& sp) { return a < key(sp); });
  return it == spans.begin() ? spans.front() : *(it - 1);
}

}  // namespace

double ParamMap1D::to_original(double s) const {
  if (spans.empty()) return s;
  return forward(locate(spans, s, [](const ParamSpan& sp) { return sp.s0; }), s);
}

double ParamMap1D::from_original(double u) const {
  if (spans.empty()) return u;
  return inverse(locate(spans, u, [](const ParamSpan& sp) { return sp.u0; }), u);
}

}  // namespace clearance
