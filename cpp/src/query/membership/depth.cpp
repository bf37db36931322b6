// The translation depth of two interfering solids (clearance/membership.h): bisection
// between a distance at which the core proved interference and one from which the
// moved body certifiably stays apart.
#include <algorithm>
#include <cmath>

#include "clearance/membership.h"
#include "compute/motion.h"
#include "prepare/body.h"

namespace clearance {

namespace {

// Steps of the walk that shows a body stays apart, before it gives up: the certified
// distance at each step carries it at least that far (a point moves exactly s).
constexpr int kMaxSteps = 400;
constexpr int kMaxBisections = 64;

struct Box3 {
  Vec3 lo, hi;
};

Box3 box_of(const Body& b) {
  Box3 x;
  if (!placed_faces_box(b, x.lo, x.hi)) x = {{0, 0, 0}, {0, 0, 0}};
  return x;
}

// The least s >= 0 from which box a moved by s u and box b stay apart: along some
// axis where u moves a away from b, the gap opens and only grows.
double boxes_part_at(const Box3& a, const Box3& b, const Vec3& u) {
  const double* alo = &a.lo.x;
  const double* ahi = &a.hi.x;
  const double* blo = &b.lo.x;
  const double* bhi = &b.hi.x;
  const double* d = &u.x;
  double best = INFINITY;
  for (int k = 0; k < 3; ++k) {
    if (d[k] > 1e-12) best = std::min(best, std::max(0.0, (bhi[k] - alo[k]) / d[k]));
    if (d[k] < -1e-12) best = std::min(best, std::max(0.0, (blo[k] - ahi[k]) / d[k]));
  }
  return best;
}

class Walk {
 public:
  Walk(Body& moving, const compute::Motion& start, bool solid_a, const Body& fixed, bool solid_b,
       const DistanceRequest& request, const Vec3& u, Depth& out)
      : a_(moving), start_(start), solid_a_(solid_a), b_(fixed), solid_b_(solid_b), request_(request), u_(u), out_(out) {}

  void refine(const DistanceRequest& r) { request_ = r; }

  DistanceResult at(double s) {
    compute::Motion m = start_;
    m[9] += s * u_.x;
    m[10] += s * u_.y;
    m[11] += s * u_.z;
    set_placement(a_, m);
    ++out_.queries;
    return distance(a_, b_, request_);
  }

  bool interferes_at(double s) {
    const DistanceResult r = at(s);
    if (r.lower > r.tolerance) return false;
    return decide_contact(a_, solid_a_, b_, solid_b_, r).status == ContactStatus::interference;
  }

  // Apart for every distance from s up to `parted` (where the boxes part, and beyond)?
  // Each certified distance d keeps them apart over the next d.
  bool apart_from(double s, double parted) {
    for (int step = 0; step < kMaxSteps; ++step) {
      if (s >= parted) return true;
      const DistanceResult r = at(s);
      if (!(r.lower > 0)) return false;
      s += 0.9 * r.lower;
    }
    return false;
  }

 private:
  Body& a_;
  compute::Motion start_;
  bool solid_a_;
  const Body& b_;
  bool solid_b_;
  DistanceRequest request_;
  Vec3 u_;
  Depth& out_;
};

}  // namespace

Depth translation_depth(const Body& a, bool solid_a, const Body& b, bool solid_b, const DistanceRequest& request,
                        Vec3 direction) {
  Depth out;
  const Box3 ba = box_of(a), bb = box_of(b);
  if (!(norm(direction) > 0)) {
    double best = INFINITY;
    for (int k = 0; k < 6; ++k) {
      Vec3 u{0, 0, 0};
      (&u.x)[k / 2] = k % 2 ? -1 : 1;
      const double s = boxes_part_at(ba, bb, u);
      if (s < best) best = s, direction = u;
    }
  }
  out.direction = (1 / norm(direction)) * direction;
  // A private copy to move: a and its placement stay as they are for everyone else.
  const std::shared_ptr<Body> copy = prepare(model_of(a), a.options());
  Walk walk(*copy, placement_of(a), solid_a, b, solid_b, request, out.direction, out);
  const DistanceResult here = walk.at(0);
  out.tolerance = here.tolerance;
  if (here.lower > here.tolerance || decide_contact(*copy, solid_a, b, solid_b, here).status != ContactStatus::interference)
    return out;  // not proven to interfere: no depth to speak of
  out.interferes = true;
  const double tol = out.tolerance;
  // Near the depth the overlap, or the gap, is thinner than the tolerance: the queries
  // there run finer, so that a sixteenth of it still proves one or the other.
  DistanceRequest fine = request;
  fine.tolerance = tol / 16;
  walk.refine(fine);
  // Beyond where the boxes part (with a hair for their rounding) nothing meets.
  const double parted = boxes_part_at(ba, bb, out.direction) + tol;
  out.upper = parted;
  // Bisection; where the middle is within a finer tolerance of the depth (neither the
  // overlap nor the gap can be proven there), a nudge either way settles it.
  for (int k = 0; k < kMaxBisections && out.upper - out.lower > tol; ++k) {
    const double mid = 0.5 * (out.lower + out.upper), nudge = 4 * fine.tolerance;
    if (walk.interferes_at(mid)) {
      out.lower = mid;
    } else if (const double from = std::min(mid + fine.tolerance, out.upper); walk.apart_from(from, parted)) {
      out.upper = from;
    } else if (mid + nudge < out.upper && walk.apart_from(mid + nudge, parted)) {
      out.upper = mid + nudge;
    } else if (mid - nudge > out.lower && walk.interferes_at(mid - nudge)) {
      out.lower = mid - nudge;
    } else {
      break;  // no proof either way here (a sliding contact, or a re-entry further on)
    }
  }
  out.tolerance_reached = out.upper - out.lower <= tol;
  return out;
}

}  // namespace clearance
