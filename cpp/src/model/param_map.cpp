#include "clearance/param_map.h"

#include <algorithm>
#include <cmath>

namespace clearance {

namespace {

struct Frame {  // a span's centres and half lengths
  double ms, hs, mu, hu;
};

Frame frame(const ParamSpan& sp) {
  return {0.5 * (sp.s0 + sp.s1), 0.5 * (sp.s1 - sp.s0), 0.5 * (sp.u0 + sp.u1), 0.5 * (sp.u1 - sp.u0)};
}

double forward(const ParamSpan& sp, double s) {
  const Frame f = frame(sp);
  const double x = (s - f.ms) / f.hs;  // -1 .. 1 on the span
  switch (sp.law) {
    case ParamLaw::affine: return f.mu + x * f.hu;
    case ParamLaw::half_angle: return f.mu + 2.0 * std::atan(x * std::tan(0.5 * f.hu));
    case ParamLaw::hyperbolic: return f.mu + 2.0 * std::atanh(x * std::tanh(0.5 * f.hu));
  }
  return s;
}

double inverse(const ParamSpan& sp, double u) {
  const Frame f = frame(sp);
  switch (sp.law) {
    case ParamLaw::affine: return f.ms + f.hs * (u - f.mu) / f.hu;
    case ParamLaw::half_angle: return f.ms + f.hs * std::tan(0.5 * (u - f.mu)) / std::tan(0.5 * f.hu);
    case ParamLaw::hyperbolic: return f.ms + f.hs * std::tanh(0.5 * (u - f.mu)) / std::tanh(0.5 * f.hu);
  }
  return u;
}

// |ds/du| and |d2s/du2| of one span's inverse at u. With y = (u - mu) / 2 and c = hs / (2 g(hu / 2)):
//   half_angle: s' = c sec^2 y,   s'' = c sec^2 y tan y
//   hyperbolic: s' = c sech^2 y,  s'' = -c sech^2 y tanh y
void inverse_derivatives(const ParamSpan& sp, double u, double& d1, double& d2) {
  d1 = d2 = 0;
  const Frame f = frame(sp);
  const double y = 0.5 * (u - f.mu);
  switch (sp.law) {
    case ParamLaw::affine:
      d1 = std::fabs(f.hs / f.hu);
      d2 = 0;
      return;
    case ParamLaw::half_angle: {
      const double c = std::fabs(f.hs / (2 * std::tan(0.5 * f.hu))), sec2 = 1 / (std::cos(y) * std::cos(y));
      d1 = c * sec2;
      d2 = c * sec2 * std::fabs(std::tan(y));
      return;
    }
    case ParamLaw::hyperbolic: {
      const double c = std::fabs(f.hs / (2 * std::tanh(0.5 * f.hu))), sech2 = 1 / (std::cosh(y) * std::cosh(y));
      d1 = c * sech2;
      d2 = c * sech2 * std::fabs(std::tanh(y));
      return;
    }
  }
}

// |du/ds| and |d2u/ds2| of one span's map at s. With x = (s - ms) / hs and g = tan or tanh of hu / 2:
//   half_angle: u' = 2 g / (hs (1 + x^2 g^2)),  u'' = -4 g^3 x / (hs^2 (1 + x^2 g^2)^2)
//   hyperbolic: u' = 2 g / (hs (1 - x^2 g^2)),  u'' =  4 g^3 x / (hs^2 (1 - x^2 g^2)^2)
void forward_derivatives(const ParamSpan& sp, double s, double& d1, double& d2) {
  const Frame f = frame(sp);
  const double x = (s - f.ms) / f.hs;
  switch (sp.law) {
    case ParamLaw::affine:
      d1 = std::fabs(f.hu / f.hs);
      d2 = 0;
      return;
    case ParamLaw::half_angle:
    case ParamLaw::hyperbolic: {
      const bool circle = sp.law == ParamLaw::half_angle;
      const double g = circle ? std::tan(0.5 * f.hu) : std::tanh(0.5 * f.hu);
      const double q = circle ? 1 + x * x * g * g : 1 - x * x * g * g;
      d1 = std::fabs(2 * g / (f.hs * q));
      d2 = std::fabs(4 * g * g * g * x / (f.hs * f.hs * q * q));
      return;
    }
  }
  d1 = 1;
  d2 = 0;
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

namespace {

// The bounds of |f'| and |f''| over x in [x0, x1] for a function given per span:
// f' and f'' at x (derivatives), the span's range in x (range) and where on it,
// besides its ends and centre, |f''| may peak (peak: an offset from the centre).
// Every span the interval meets counts, the end spans extended as the maps extend
// them; `smooth` is false where f' jumps at a joint inside the interval.
template <class Range, class Derivatives, class Peak>
void bound_over_spans(const std::vector<ParamSpan>& spans, double x0, double x1, Range range, Derivatives derivatives,
                      Peak peak, double& d1, double& d2, bool& smooth) {
  d1 = spans.empty() ? 1 : 0;
  d2 = 0;
  smooth = true;
  if (spans.empty()) return;
  if (x1 < x0) std::swap(x0, x1);
  double last_d1 = -1;
  for (size_t k = 0; k < spans.size(); ++k) {
    const ParamSpan& sp = spans[k];
    double lo, hi, centre;
    range(sp, lo, hi, centre);
    if (k == 0) lo = -INFINITY;
    if (k + 1 == spans.size()) hi = INFINITY;
    if (x1 < lo || x0 > hi) continue;
    const double a = std::max(x0, lo), b = std::min(x1, hi), off = peak(sp);
    const double probes[5] = {a, b, std::clamp(centre, a, b), std::clamp(centre + off, a, b), std::clamp(centre - off, a, b)};
    for (double x : probes) {
      double e1, e2;
      derivatives(sp, x, e1, e2);
      d1 = std::max(d1, e1);
      d2 = std::max(d2, e2);
    }
    if (last_d1 >= 0 && a > x0) {  // a joint inside the interval: does f' agree from both sides?
      double e1, e2;
      derivatives(sp, a, e1, e2);
      if (std::fabs(e1 - last_d1) > 1e-9 * std::max(e1, last_d1)) smooth = false;
    }
    double e1, e2;
    derivatives(sp, b, e1, e2);
    last_d1 = e1;
  }
  d1 *= 1 + 1e-12;
  d2 *= 1 + 1e-12;
}

}  // namespace

void ParamMap1D::inverse_derivative_bounds(double u0, double u1, double& d1, double& d2, bool& smooth) const {
  // On one span |s'| and |s''| are monotone in |y| but for the hyperbolic s'', which
  // peaks at |tanh y| = 1/sqrt(3).
  bound_over_spans(
      spans, u0, u1,
      [](const ParamSpan& sp, double& lo, double& hi, double& c) { lo = sp.u0; hi = sp.u1; c = frame(sp).mu; },
      inverse_derivatives, [](const ParamSpan&) { return 2 * std::atanh(1 / std::sqrt(3.0)); }, d1, d2, smooth);
}

void ParamMap1D::derivative_bounds(double s0, double s1, double& d1, double& d2, bool& smooth) const {
  // |u'| is monotone in |x| on a span, |u''| too but for the half-angle law's, which
  // peaks at |x| = 1 / (sqrt(3) tan(hu / 2)).
  bound_over_spans(
      spans, s0, s1,
      [](const ParamSpan& sp, double& lo, double& hi, double& c) { lo = sp.s0; hi = sp.s1; c = frame(sp).ms; },
      forward_derivatives,
      [](const ParamSpan& sp) {
        const Frame f = frame(sp);
        const double g = std::fabs(std::tan(0.5 * f.hu));
        return g > 0 ? f.hs / (std::sqrt(3.0) * g) : 0.0;
      },
      d1, d2, smooth);
}

}  // namespace clearance
