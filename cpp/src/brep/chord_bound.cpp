#include "brep/chord_bound.h"

#include <Geom2dConvert.hxx>
#include <Geom2dConvert_BSplineCurveToBezierCurve.hxx>
#include <Geom2d_BezierCurve.hxx>
#include <Geom2d_Circle.hxx>
#include <Geom2d_Ellipse.hxx>
#include <Geom2d_Hyperbola.hxx>
#include <Geom2d_Line.hxx>
#include <Geom2d_Parabola.hxx>
#include <Geom2d_TrimmedCurve.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt2d.hxx>
#include <algorithm>
#include <cmath>

#include "model/plane_geometry.h"

namespace clearance::brep {

namespace {

// Probes per interval and safety factor where no bound is proven.
constexpr int kProbes = 32;
constexpr double kProbeFactor = 2.0;
// Relative rounding of the bounds' own arithmetic.
constexpr double kRounding = 1e-12;

Vec2 value(const Handle(Geom2d_Curve)& c, double t) {
  const gp_Pnt2d p = c->Value(t);
  return {p.X(), p.Y()};
}

// De Casteljau at x of homogeneous control points: the left part stays in P, the right goes to R.
void split(std::vector<Vec3>& P, double x, std::vector<Vec3>& R) {
  const size_t n = P.size();
  R.assign(n, {});
  std::vector<Vec3> q = P;
  for (size_t r = 0; r < n; ++r) {
    P[r] = q[0];
    R[n - 1 - r] = q[n - 1 - r];
    for (size_t i = 0; i + 1 < n - r; ++i) q[i] = (1 - x) * q[i] + x * q[i + 1];
  }
}

}  // namespace

ChordBound::ChordBound(const Handle(Geom2d_Curve)& curve, double first, double last) : curve_(curve) {
  Handle(Geom2d_Curve) c = curve;
  while (auto t = Handle(Geom2d_TrimmedCurve)::DownCast(c)) c = t->BasisCurve();
  breaks_ = {first, last};
  if (c->IsKind(STANDARD_TYPE(Geom2d_Line))) {
    kind_ = Kind::line;
  } else if (auto ci = Handle(Geom2d_Circle)::DownCast(c)) {
    kind_ = Kind::circle;
    a_ = ci->Radius();
  } else if (auto el = Handle(Geom2d_Ellipse)::DownCast(c)) {
    kind_ = Kind::ellipse;
    a_ = el->MajorRadius();
  } else if (auto hy = Handle(Geom2d_Hyperbola)::DownCast(c)) {
    kind_ = Kind::hyperbola;
    a_ = hy->MajorRadius();
    b_ = hy->MinorRadius();
  } else if (auto pa = Handle(Geom2d_Parabola)::DownCast(c)) {
    if (pa->Focal() > 0) { kind_ = Kind::parabola; a_ = pa->Focal(); }
  } else if (c->IsKind(STANDARD_TYPE(Geom2d_BSplineCurve)) || c->IsKind(STANDARD_TYPE(Geom2d_BezierCurve))) {
    // Both keep their parameter through these conversions: pieces are knot spans.
    Handle(Geom2d_BSplineCurve) bs = Geom2dConvert::CurveToBSplineCurve(c);
    if (bs->IsPeriodic()) {
      bs = Handle(Geom2d_BSplineCurve)::DownCast(bs->Copy());
      bs->SetNotPeriodic();
    }
    Geom2dConvert_BSplineCurveToBezierCurve conv(bs);
    TColStd_Array1OfReal knots(1, conv.NbArcs() + 1);
    conv.Knots(knots);
    for (int k = 1; k <= conv.NbArcs(); ++k) {
      const Handle(Geom2d_BezierCurve) arc = conv.Arc(k);
      std::vector<Vec3> P;
      for (int i = 1; i <= arc->NbPoles(); ++i) {
        const gp_Pnt2d p = arc->Pole(i);
        const double w = arc->Weight(i);
        P.push_back({w * p.X(), w * p.Y(), w});
      }
      pieces_.push_back(std::move(P));
    }
    for (int k = knots.Lower(); k <= knots.Upper(); ++k) knots_.push_back(knots(k));
    // The whole interval must lie in the pieces' range (to rounding: edge ranges end on
    // knots a few ulps off): otherwise probe.
    const double eps = knots_.empty() ? 0 : 1e-9 * (knots_.back() - knots_.front());
    if (!knots_.empty() && knots_.front() <= std::min(first, last) + eps && knots_.back() >= std::max(first, last) - eps) {
      kind_ = Kind::bezier;
      for (double k : knots_)
        if (k > std::min(first, last) && k < std::max(first, last)) breaks_.push_back(k);
      std::sort(breaks_.begin(), breaks_.end());
      if (first > last) std::reverse(breaks_.begin(), breaks_.end());
    }
  }
}

Vec2 ChordBound::at(double t) const { return value(curve_, t); }

double ChordBound::uv(double ta, double tb, Vec2& lo, Vec2& hi, bool* on_chord) const {
  return uv(ta, tb, at(ta), at(tb), lo, hi, on_chord);
}

double ChordBound::st(double ta, double tb, const ParamMap& map, bool* straight) const {
  return st(ta, tb, at(ta), at(tb), map, straight);
}

double ChordBound::uv(double ta, double tb, Vec2 a, Vec2 b, Vec2& lo, Vec2& hi, bool* on_chord) const {
  if (on_chord) *on_chord = kind_ == Kind::line;
  lo = {std::min(a.x, b.x), std::min(a.y, b.y)};
  hi = {std::max(a.x, b.x), std::max(a.y, b.y)};
  const double dt = std::fabs(tb - ta);
  double dev = 0;
  switch (kind_) {
    case Kind::line: dev = 0; break;
    case Kind::circle: dev = dt < M_PI ? a_ * (1 - std::cos(0.5 * dt)) : 2 * a_; break;
    case Kind::ellipse: dev = a_ * dt * dt / 8; break;
    case Kind::hyperbola: {
      // |c''|^2 = a^2 cosh^2 t + b^2 sinh^2 t grows with |t|: its largest at an end.
      const double m = std::max(std::fabs(ta), std::fabs(tb));
      dev = std::hypot(a_ * std::cosh(m), b_ * std::sinh(m)) * dt * dt / 8;
      break;
    }
    case Kind::parabola: dev = dt * dt / (16 * a_); break;
    case Kind::bezier: {
      // The piece holding [ta, tb] (segments start at knots), cut down to it.
      const double t0 = std::min(ta, tb), t1 = std::max(ta, tb);
      size_t k = std::upper_bound(knots_.begin(), knots_.end(), 0.5 * (t0 + t1)) - knots_.begin();
      k = std::clamp<size_t>(k, 1, pieces_.size()) - 1;
      const double k0 = knots_[k], k1 = knots_[k + 1];
      std::vector<Vec3> P = pieces_[k], R;
      const double x1 = std::clamp((t1 - k0) / (k1 - k0), 0.0, 1.0);
      if (x1 < 1) split(P, x1, R);  // P: [k0, t1]
      const double x0 = x1 > 0 ? std::clamp((t0 - k0) / (t1 - k0), 0.0, 1.0) : 0;
      if (x0 > 0) { split(P, x0, R); P = R; }  // P: [t0, t1]
      for (const Vec3& h : P) {
        if (!(h.z > 0)) { dev = INFINITY; break; }
        const Vec2 p{h.x / h.z, h.y / h.z};
        dev = std::max(dev, segment_distance(p, a, b));
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
      }
      // Collinear to rounding: the piece is its chord.
      if (on_chord) *on_chord = dev <= 1e-15 * (std::fabs(a.x) + std::fabs(a.y) + std::fabs(b.x) + std::fabs(b.y));
      return dev * (1 + kRounding);
    }
    case Kind::probed:
      for (int k = 1; k < kProbes; ++k) {
        const Vec2 p = value(curve_, ta + (tb - ta) * k / kProbes);
        dev = std::max(dev, segment_distance(p, a, b));
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
      }
      dev *= kProbeFactor;
      break;
  }
  dev *= 1 + kRounding;  // the evaluation's own rounding is the queries' margin (1e-13 of the size)
  lo = {lo.x - dev, lo.y - dev};  // the curve lies within dev of the chord
  hi = {hi.x + dev, hi.y + dev};
  return dev;
}

double ChordBound::st(double ta, double tb, Vec2 a, Vec2 b, const ParamMap& map, bool* straight) const {
  if (straight) *straight = false;
  Vec2 lo, hi;
  bool on_chord = false;
  const double dev = uv(ta, tb, a, b, lo, hi, &on_chord);
  if (!std::isfinite(dev)) return dev;
  const Vec2 A = map.from_original(a), B = map.from_original(b);
  double du1, du2, dv1, dv2;
  bool su, sv;
  map.u.inverse_derivative_bounds(lo.x, hi.x, du1, du2, su);
  map.v.inverse_derivative_bounds(lo.y, hi.y, dv1, dv2, sv);
  if (su && sv) {
    // The mapped chord g(x) = (s(u(x)), t(v(x))), x in [0, 1], strays from the (s, t)
    // chord by at most 1/8 of its second derivative across it: with n the chord's
    // unit normal, |n . g''| <= (|dT| |s''| du^2 + |dS| |t''| dv^2) / L. Monotone in
    // both coordinates, g stays in the chord's box, so the line's distance is the segment's.
    const double dS = B.x - A.x, dT = B.y - A.y, L = std::hypot(dS, dT);
    const double du = b.x - a.x, dv = b.y - a.y;
    const double across = std::fabs(dT) * du * du * du2 + std::fabs(dS) * dv * dv * dv2;
    const double bend = L > 0 ? across / (8 * L) : 0.0;
    if (straight) *straight = on_chord && across == 0;
    return (std::max(du1, dv1) * dev + bend) * (1 + kRounding);
  }
  // The map's slope jumps in the box: the mapped box holds the mapped curve.
  double worst = 0;
  for (const Vec2 c : {Vec2{lo.x, lo.y}, Vec2{hi.x, lo.y}, Vec2{lo.x, hi.y}, Vec2{hi.x, hi.y}})
    worst = std::max(worst, segment_distance(map.from_original(c), A, B));
  return worst * (1 + kRounding);
}

}  // namespace clearance::brep
