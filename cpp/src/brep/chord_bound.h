// How far a pcurve strays from its chords, proven: the trim polylines' deviation
// (TrimLoop::deviation) rests on it, and through it every boundary cell's
// classification band and clipped bound. A sampling rule that only probes a few
// points per segment misses a feature narrower than its step (a thin spike of a
// degree-1 B-spline edge); these bounds cannot:
//  - B-spline and Bezier pcurves: the curve over a parameter interval inside one
//    knot span lies in the convex hull of that piece's control points (positive
//    weights), found by de Casteljau subdivision of its Bezier form; segments start
//    at every knot, so an interval never straddles one;
//  - lines: 0; circles: the sagitta; ellipses, hyperbolas, parabolas: (1/8) dt^2
//    max |c''| over the interval, in closed form;
//  - anything else (an offset pcurve): measured on probes, with a safety factor.
#pragma once

#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_Curve.hxx>
#include <vector>

#include "clearance/param_map.h"
#include "clearance/vec.h"

namespace clearance::brep {

class ChordBound {
 public:
  ChordBound(const Handle(Geom2d_Curve)& curve, double first, double last);

  // Parameters where segments must start: the ends and the knots between them.
  const std::vector<double>& breaks() const { return breaks_; }

  // Bound, in the surface's (u, v), of the distance from c([ta, tb]) to the chord
  // c(ta) c(tb); lo / hi: a box holding c([ta, tb]) and the chord. `on_chord`: the
  // curve is the chord there (a line, or a B-spline piece whose control points all
  // lie on it), the bound being rounding only.
  double uv(double ta, double tb, Vec2& lo, Vec2& hi, bool* on_chord = nullptr) const;

  // The same bound in our (s, t), through the separable map (u -> s, v -> t):
  // the map's stretch times the (u, v) bound plus the bend of the mapped chord
  // (the part of its second derivative across the chord); where the map's slope
  // jumps inside the box, the distance of the mapped box's corners from the (s, t)
  // chord instead. `straight`: the piece is a line in (s, t) (a straight pcurve
  // that the map keeps straight, as along an axis).
  double st(double ta, double tb, const ParamMap& map, bool* straight = nullptr) const;

  // The same two with the curve's points at ta and tb, in (u, v), given: a sampler
  // that halves intervals has them already (evaluating the pcurve is most of the work).
  double uv(double ta, double tb, Vec2 a, Vec2 b, Vec2& lo, Vec2& hi, bool* on_chord = nullptr) const;
  double st(double ta, double tb, Vec2 a, Vec2 b, const ParamMap& map, bool* straight = nullptr) const;
  // The curve's point at t, in (u, v).
  Vec2 at(double t) const;

  bool proven() const { return kind_ != Kind::probed; }

 private:
  enum class Kind { line, circle, ellipse, hyperbola, parabola, bezier, probed };
  Handle(Geom2d_Curve) curve_;
  Kind kind_ = Kind::probed;
  double a_ = 0, b_ = 0;            // radii (circle, ellipse, hyperbola), focal length (parabola)
  std::vector<double> breaks_;
  // Bezier pieces of a B-spline pcurve: knots[k] .. knots[k + 1] holds piece k,
  // its homogeneous control points (w x, w y, w).
  std::vector<double> knots_;
  std::vector<std::vector<Vec3>> pieces_;
};

}  // namespace clearance::brep
