#include "query/membership/shell_separator.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "clearance/membership.h"
#include "compute/motion.h"
#include "model/plane_geometry.h"
#include "query/bounds/continuum.h"
#include "query/membership/outward_normal.h"
#include "query/side.h"

namespace clearance {

namespace {

constexpr double kParallel = 1e-9;  // |u1 x u2| of axes taken as parallel
constexpr int kMaxSeparators = 6;   // coaxial pin-hole pairs tried per body pair
constexpr int kMaxPlanes = 6;       // planes normal to the axis tried with each

const Analytic* cylinder_of(const Face& f) {
  if (f.analytic.kind == Analytic::Kind::cylinder) return &f.analytic;
  if (f.fit.kind == Analytic::Kind::cylinder) return &f.fit;
  return nullptr;
}

bool boxes_meet(const compute::Box& x, const compute::Box& y, double grow) {
  for (int k = 0; k < 3; ++k)
    if (x.lo[k] > y.hi[k] + grow || y.lo[k] > x.hi[k] + grow) return false;
  return true;
}

// A face on a cylinder, placed, with the side its solid lies on.
struct Cylinder {
  int face = -1;
  Vec3 origin, axis;
  double radius = 0, deviation = 0;
  bool pin = false;  // the solid inside it (its outward normal points away from the axis)
  compute::Box box;
};

std::vector<Cylinder> cylinders(const Body& b) {
  BodySide side(b);
  std::vector<Cylinder> out;
  for (int root : side.roots()) {
    const int fi = side.face_of_node(root);
    const Analytic* c = cylinder_of(b.model().faces[fi]);
    Witness w;
    Vec3 p;
    if (!c || !side.rep(root, p, w.face, w.st)) continue;
    Cylinder y;
    y.face = fi;
    y.origin = place(b.placement(), c->origin);
    y.axis = unit(rotate(b.placement(), c->axis));
    y.radius = c->radius;
    y.deviation = c->deviation;
    y.box = side.boxes()[root];
    const Vec3 d = p - y.origin;
    const double s = dot(outward_normal(b, w), d - dot(d, y.axis) * y.axis);
    if (s == 0) continue;
    y.pin = s > 0;
    out.push_back(y);
  }
  return out;
}

// The separator's axis: heights z along it, and the plane across it.
struct Frame {
  Vec3 o, u, e1, e2;
  Frame(const Vec3& origin, const Vec3& axis) : o(origin), u(axis) {
    e1 = unit(cross(u, std::fabs(u.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0}));
    e2 = cross(u, e1);
  }
  double z(const Vec3& x) const { return dot(u, x - o); }
  Vec2 across(const Vec3& x) const { return {dot(x - o, e1), dot(x - o, e2)}; }
  Vec3 at(double z, double r, const Vec3& e) const { return o + z * u + r * e; }
};

// The distance from (0, 0) to the points' convex hull: 0 inside it.
double hull_distance(std::vector<Vec2> p) {
  std::vector<Vec2> h;
  convex_hull(p, h);
  if (h.empty()) return INFINITY;
  const Vec2 origin{0, 0};
  double d = segment_distance(origin, h[0], h[0]);
  bool inside = h.size() >= 3;
  for (size_t i = 0; i < h.size(); ++i) {
    const Vec2 &a = h[i], &b = h[(i + 1) % h.size()];
    d = std::min(d, segment_distance(origin, a, b));
    inside = inside && cross(a, b, origin) > 0;  // counter-clockwise: the origin left of every edge
  }
  return inside ? 0.0 : d;
}

// A face's range of rho (distance to the axis) and of z, over the whole face.
struct Range {
  double rho_lo = INFINITY, rho_hi = 0, z_lo = INFINITY, z_hi = -INFINITY;
};

Range face_range(const Body& b, int fi, const Frame& F, double scale, double magnitude) {
  const Face& f = b.model().faces[fi];
  Range r;
  // The face lies in its control net's convex hull (positive weights: prepare checks):
  // z is linear, rho convex, and the hull seen along the axis bounds rho from below.
  std::vector<Vec2> q;
  double reach = norm(F.o);
  for (const Vec4& pole : f.surface.poles) {
    const Vec3 x = place(b.placement(), {pole.x / pole.w, pole.y / pole.w, pole.z / pole.w});
    r.z_lo = std::min(r.z_lo, F.z(x)), r.z_hi = std::max(r.z_hi, F.z(x));
    q.push_back(F.across(x));
    r.rho_hi = std::max(r.rho_hi, std::hypot(q.back().x, q.back().y));
    reach = std::max(reach, norm(x));
  }
  r.rho_lo = hull_distance(q);
  if (const Analytic* c = cylinder_of(f)) {
    // On a cylinder parallel to the axis: its radius, give or take its deviation and how
    // far its axis strays from ours over the face's heights.
    const Vec3 co = place(b.placement(), c->origin), cu = unit(rotate(b.placement(), c->axis));
    const double tilt = norm(cross(cu, F.u));
    if (tilt <= kParallel && dot(cu, F.u) != 0) {
      double e = 0;
      for (double z : {r.z_lo, r.z_hi}) {
        const Vec2 a = F.across(co + ((z - F.z(co)) / dot(cu, F.u)) * cu);
        e = std::max(e, std::hypot(a.x, a.y));
      }
      e += tilt * (c->radius + r.z_hi - r.z_lo);
      r.rho_lo = std::max(r.rho_lo, c->radius - c->deviation - e);
      r.rho_hi = std::min(r.rho_hi, c->radius + c->deviation + e);
    }
  } else if (f.analytic.kind == Analytic::Kind::plane) {
    double lo, hi;  // a plane normal to the axis: from its trims (a hole's rim at R)
    if (region_rho_range(f, b.placement(), F.o, F.u, scale, magnitude, lo, hi))
      r.rho_lo = std::max(r.rho_lo, lo), r.rho_hi = std::min(r.rho_hi, hi);
  }
  const double grow = double(b.tables().faces[fi].eval_margin) + f.allowance + 1e-12 * reach;
  r.rho_lo -= grow, r.rho_hi += grow, r.z_lo -= grow, r.z_hi += grow;
  return r;
}

// One solid's faces against the frame.
struct Solid {
  const Body* body = nullptr;
  std::vector<Range> faces;
  double rho_max = 0, z_lo = INFINITY, z_hi = -INFINITY;  // the whole solid's
  compute::Box box;
};

Solid solid_in(const Body& b, const Frame& F, double scale, double magnitude) {
  Solid s;
  s.body = &b;
  s.box = BodySide(b).world_box();
  for (size_t fi = 0; fi < b.model().faces.size(); ++fi) {
    s.faces.push_back(face_range(b, int(fi), F, scale, magnitude));
    s.rho_max = std::max(s.rho_max, s.faces.back().rho_hi);
    s.z_lo = std::min(s.z_lo, s.faces.back().z_lo), s.z_hi = std::max(s.z_hi, s.faces.back().z_hi);
  }
  return s;
}

// The plane across the axis: f = sign (zc - z) >= 0 on the holed solid's side.
struct Plane {
  double sign = 0, zc = 0;
  double hi(const Range& r) const { return sign > 0 ? zc - r.z_lo : r.z_hi - zc; }
  double lo(const Range& r) const { return sign > 0 ? zc - r.z_hi : r.z_lo - zc; }
};

// Planar faces normal to the axis near the other solid: where a head rests on a plate.
// O's face with outward normal s u leaves O where s (zc - z) >= 0; I's, I where
// s (zc - z) >= 0, so O on the other side.
void planes_of(const Body& x, bool holed, const compute::Box& other, const Frame& F, double tol, std::vector<Plane>& out) {
  BodySide side(x);
  for (int root : side.roots()) {
    const int fi = side.face_of_node(root);
    if (x.model().faces[fi].analytic.kind != Analytic::Kind::plane || !boxes_meet(side.boxes()[root], other, tol)) continue;
    Witness w;
    Vec3 p;
    if (!side.rep(root, p, w.face, w.st)) continue;
    const Vec3 n = outward_normal(x, w);
    if (!(norm(cross(n, F.u)) <= kParallel)) continue;
    const Plane plane{(dot(n, F.u) > 0) == holed ? 1.0 : -1.0, F.z(p)};
    const bool seen = std::any_of(out.begin(), out.end(), [&](const Plane& q) {
      return q.sign == plane.sign && std::fabs(q.zc - plane.zc) <= 0.5 * tol; });
    if (!seen && int(out.size()) < kMaxPlanes) out.push_back(plane);
  }
}

// The region W: rho < rmax, and z0 < z < z1 for a slab.
struct Region {
  double rmax = 0, z0 = -INFINITY, z1 = INFINITY;
  bool slab = false;
  bool meets(const Range& r) const { return r.rho_lo < rmax && (!slab || (r.z_hi > z0 && r.z_lo < z1)); }
};

class Proof {
 public:
  Proof(const Frame& F, double R, const Solid& I, const Solid& O, double tol, int& tests)
      : F_(F), R_(R), I_(I), O_(O), tol_(tol), tests_(tests) {}

  // W holds `held` whole (I or O), with a plane or without, as a tube or cut by a slab.
  // With a plane, g = min(rho - R, f) (I within the cylinder or beyond the plane: a head
  // on a plate), or with `cup` g = max(rho - R, f) (I within the cylinder and beyond the
  // plane: a pin at the bottom of a blind hole), f >= 0 on O's side of the plane.
  bool holds(const Solid& held, const Plane* plane, bool slab, bool cup = false) {
    auto pick = [cup](double x, double y) { return cup ? std::max(x, y) : std::min(x, y); };
    const double margin = 2 * tol_;
    Region W;
    W.rmax = held.rho_max + margin;
    W.slab = slab;
    if (slab) W.z0 = held.z_lo - margin, W.z1 = held.z_hi + margin;
    double eI = 0, eO = 0;
    for (const Range& r : I_.faces)
      if (W.meets(r)) eI = std::max(eI, plane ? pick(r.rho_hi - R_, plane->hi(r)) : r.rho_hi - R_);
    for (const Range& r : O_.faces)
      if (W.meets(r)) eO = std::max(eO, plane ? -pick(r.rho_lo - R_, plane->lo(r)) : R_ - r.rho_lo);
    const double limit = (plane ? std::sqrt(2.0) : 2.0) * tol_ * (1 - 1e-9);
    // R beyond the tolerance too: a ball near the axis (where rho turns back) then still
    // reaches below -eO, down the plane (max) or at the axis (min).
    if (!(eI + eO <= limit) || !(W.rmax > R_ + eI) || !(R_ - eO > 2 * tol_)) return false;
    if (!slab) return true;  // both regions unbounded: they reach outside either solid
    // Bounded regions: one point of each outside its solid. Heights beyond the held
    // solid's are outside it; others need the box, or a membership test.
    const double zs[2] = {W.z0 + 0.5 * margin, W.z1 - 0.5 * margin};
    const double rm = 0.5 * (R_ + eI + W.rmax);
    std::vector<Vec3> in_o, in_i;  // points of O's region (the hole), of I's (the annulus)
    for (double z : zs) {
      in_o.push_back(F_.at(z, 0, F_.e1));
      for (const Vec3& e : {F_.e1, -1.0 * F_.e1, F_.e2, -1.0 * F_.e2}) in_i.push_back(F_.at(z, rm, e));
    }
    return any_outside(O_, &held == &O_, in_o) && any_outside(I_, &held == &I_, in_i);
  }

 private:
  bool any_outside(const Solid& s, bool held, const std::vector<Vec3>& points) {
    if (held) return true;  // every point is at a height beyond the solid's
    for (const Vec3& p : points)
      if (!box_contains(s.box, p)) return true;
    for (size_t k = 0; k < points.size() && k < 2; ++k) {
      ++tests_;
      if (membership(*s.body, points[k]) == Membership::outside) return true;
    }
    return false;
  }

  const Frame& F_;
  double R_;
  const Solid &I_, &O_;
  double tol_;
  int& tests_;
};

bool usable(const Body& b) {
  if (!b.model().failed.empty()) return false;
  for (const Face& f : b.model().faces)
    if (f.free_edge || f.free_vertex) return false;
  return true;
}

}  // namespace

bool separated_by_shell(const Body& a, const Body& b, double tol, int& membership_tests) {
  if (!(tol > 0) || !usable(a) || !usable(b)) return false;
  const double scale = a.model().size + b.model().size;
  const compute::Box box_a = BodySide(a).world_box(), box_b = BodySide(b).world_box();
  double magnitude = 0;
  for (const compute::Box* x : {&box_a, &box_b})
    for (int k = 0; k < 3; ++k) magnitude = std::max({magnitude, std::fabs(double(x->lo[k])), std::fabs(double(x->hi[k]))});
  const std::vector<Cylinder> ca = cylinders(a), cb = cylinders(b);
  std::vector<std::pair<Vec3, Vec3>> tried;  // frames (origin, axis) already tried
  int separators = 0;
  for (int swap = 0; swap < 2; ++swap) {
    const Body &pin_body = swap ? b : a, &hole_body = swap ? a : b;
    const std::vector<Cylinder> &pins = swap ? cb : ca, &holes = swap ? ca : cb;
    for (const Cylinder& h : holes) {
      if (h.pin) continue;
      for (const Cylinder& p : pins) {
        if (!p.pin || !(norm(cross(p.axis, h.axis)) <= kParallel)) continue;
        const Vec3 d = p.origin - h.origin;
        const double off = norm(d - dot(d, h.axis) * h.axis), slack = 4 * tol + p.deviation + h.deviation;
        if (!(off <= slack) || !(std::fabs(p.radius - h.radius) <= slack) || !boxes_meet(p.box, h.box, tol)) continue;
        const bool seen = std::any_of(tried.begin(), tried.end(), [&](const auto& t) {
          const Vec3 e = h.origin - t.first;
          return norm(cross(t.second, h.axis)) <= kParallel && norm(e - dot(e, h.axis) * h.axis) <= tol; });
        if (seen || separators++ >= kMaxSeparators) continue;
        tried.push_back({h.origin, h.axis});
        const Frame F(h.origin, h.axis);
        const Solid I = solid_in(pin_body, F, scale, magnitude), O = solid_in(hole_body, F, scale, magnitude);
        Proof proof(F, h.radius, I, O, tol, membership_tests);
        std::vector<Plane> planes;
        planes_of(hole_body, true, I.box, F, tol, planes);
        planes_of(pin_body, false, O.box, F, tol, planes);
        for (const Solid* held : {&I, &O}) {
          if (proof.holds(*held, nullptr, false) || proof.holds(*held, nullptr, true)) return true;
          for (const Plane& q : planes)
            if (proof.holds(*held, &q, false) || proof.holds(*held, &q, false, true)) return true;
        }
      }
    }
  }
  return false;
}

}  // namespace clearance
