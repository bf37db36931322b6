#include "query/bounds/continuum.h"

#include <algorithm>
#include <cmath>

#include "clearance/nurbs.h"
#include "model/even_odd.h"
#include "compute/motion.h"
#include "query/bounds/triangle_distance.h"

namespace clearance {

namespace {

using Kind = Analytic::Kind;


Analytic placed(const Analytic& a, const compute::Motion& m) {
  Analytic p = a;
  p.origin = place(m, a.origin);
  p.axis = rotate(m, a.axis);
  return p;
}

// The axes' misalignment: |a - s b| with s = +-1 the closer sign (0 for parallel axes).
double tilt(const Vec3& a, const Vec3& b, double& s) {
  s = dot(a, b) >= 0 ? 1.0 : -1.0;
  return norm(a - s * b);
}

// Distance from point p to the line through o along unit d: the kernels' to_line.
double to_line(const Vec3& p, const Vec3& o, const Vec3& d) { return compute::to_line(d3_of(p), d3_of(o), d3_of(d)); }

}  // namespace

double continuum_floor(const Analytic& a0, const compute::Motion& ma, const Analytic& b0, const compute::Motion& mb,
                       double scale, double magnitude) {
  if (a0.kind == Kind::none || a0.kind != b0.kind) return 0.0;
  const Analytic a = placed(a0, ma), b = placed(b0, mb);
  const double hair = 1e-9 * scale;  // what rounding may leave of an exact relation
  double s = 1, floor = 0, slack = 0;
  // How far the relation is off, as a bound on how much the 1-Lipschitz function
  // varies over the other face: misalignment times the scene's reach, plus offsets.
  const double reach = scale + magnitude + norm(a.origin) + norm(b.origin);
  switch (a.kind) {
    case Kind::plane: {  // height along the normal
      slack = tilt(a.axis, b.axis, s) * reach;
      floor = std::fabs(dot(a.axis, b.origin - a.origin));
      break;
    }
    case Kind::cylinder: return 0.0;  // axial_floor: coaxial or not
    case Kind::sphere:  // distance to the centre: exact for any two spheres
      return std::max(0.0, std::fabs(a.radius - b.radius) - norm(a.origin - b.origin)) * (1 - 1e-12);
    case Kind::torus: {  // distance to the core circle
      slack = tilt(a.axis, b.axis, s) * reach + norm(a.origin - b.origin) + std::fabs(a.radius - b.radius);
      floor = std::fabs(a.minor - b.minor);
      break;
    }
    case Kind::cone: {  // signed offset across the generators: h = rho cos(angle) - n z sin(angle)
      slack = tilt(a.axis, b.axis, s) * reach + to_line(b.origin, a.origin, a.axis) +
              std::fabs(a.angle - b.angle) * reach;
      if (a.nappe * s != b.nappe) return 0.0;  // opening the other way: not parallel
      floor = std::fabs(dot(a.axis, b.origin - a.origin)) * std::sin(a.angle);
      break;
    }
    case Kind::none: return 0.0;
  }
  if (!(slack <= hair)) return 0.0;  // not the relation, only near it: nothing is constant
  return std::max(0.0, floor - slack) * (1 - 1e-12);
}

namespace {

// The range of a cylinder's, cone's or torus' face's distance to its own axis: a
// cylinder's radius; on a cone tan(angle) times the height above the apex, which is
// linear, so its range over the face's control points (the surface lies in their hull)
// holds it; a torus' tube's, at most its net's farthest (the distance is convex).
bool radius_range(const Face& f, double& lo, double& hi) {
  const Analytic& a = f.analytic;
  if (a.kind == Kind::cylinder) {
    lo = hi = a.radius;
    return true;
  }
  if (a.kind == Kind::torus) {  // its tube spans R - r .. R + r, a face of it no more than its net
    lo = std::max(0.0, a.radius - a.minor), hi = a.radius + a.minor;
    double net = 0;
    for (const Vec4& q : f.surface.poles) {
      if (!(q.w > 0)) return true;
      net = std::max(net, to_line(Vec3{q.x / q.w, q.y / q.w, q.z / q.w}, a.origin, a.axis));
    }
    hi = std::min(hi, net);
    return true;
  }
  if (a.kind != Kind::cone || f.surface.poles.empty()) return false;
  double h0 = INFINITY, h1 = -INFINITY;
  for (const Vec4& q : f.surface.poles) {
    if (!(q.w > 0)) return false;
    const double h = a.nappe * dot(a.axis, Vec3{q.x / q.w, q.y / q.w, q.z / q.w} - a.origin);
    h0 = std::min(h0, h);
    h1 = std::max(h1, h);
  }
  lo = std::tan(a.angle) * std::max(0.0, h0);
  hi = std::tan(a.angle) * std::max(0.0, h1);
  return std::isfinite(lo) && std::isfinite(hi);
}

}  // namespace

double axial_floor(const Face& x, const compute::Motion& mx, const Face& y, const compute::Motion& my, double scale,
                   double magnitude) {
  // The kinds first: the ranges scan a cone's or torus' poles, for every face pair asked.
  auto axial = [](Kind k) { return k == Kind::cylinder || k == Kind::cone || k == Kind::torus; };
  if (!axial(x.analytic.kind) || !axial(y.analytic.kind)) return 0.0;
  const Analytic a = placed(x.analytic, mx), b = placed(y.analytic, my);
  double s;
  const double reach = scale + magnitude + norm(a.origin) + norm(b.origin);
  if (!(tilt(a.axis, b.axis, s) * reach <= 1e-9 * scale)) return 0.0;  // not parallel: e varies along them
  double xlo, xhi, ylo, yhi;
  if (!radius_range(x, xlo, xhi) || !radius_range(y, ylo, yhi)) return 0.0;
  // A point of x lies rho_x from x's axis, which lies e from y's: rho_y over x spans
  // [the least |e - rho_x|, xhi + e].
  const double e = to_line(a.origin, b.origin, b.axis);
  const double lo = e > xhi ? e - xhi : e < xlo ? xlo - e : 0.0, hi = xhi + e;
  const double gap = std::max(ylo - hi, lo - yhi);
  const double slack = tilt(a.axis, b.axis, s) * reach + 1e-12 * reach + x.allowance + y.allowance;
  return std::max(0.0, gap - slack) * (1 - 1e-12);
}

NetBox placed_net(const NetBox& local, const compute::Motion& m) {
  if (local.empty()) return {};
  NetBox box;
  for (int c = 0; c < 8; ++c) {
    const Vec3 p = place(m, {c & 1 ? local.hi[0] : local.lo[0], c & 2 ? local.hi[1] : local.lo[1],
                             c & 4 ? local.hi[2] : local.lo[2]});
    const double x[3] = {p.x, p.y, p.z};
    for (int k = 0; k < 3; ++k) {
      box.lo[k] = std::min(box.lo[k], x[k]);
      box.hi[k] = std::max(box.hi[k], x[k]);
    }
  }
  return box;
}

double net_floor(const Face& x, const NetBox& net_x, const Face& y, const NetBox& net_y) {
  if (net_x.empty() || net_y.empty()) return 0.0;
  double g2 = 0, reach = 0;
  for (int k = 0; k < 3; ++k) {
    const double g = std::max({0.0, net_x.lo[k] - net_y.hi[k], net_y.lo[k] - net_x.hi[k]});
    g2 += g * g;
    reach = std::max({reach, std::fabs(net_x.lo[k]), std::fabs(net_x.hi[k]), std::fabs(net_y.lo[k]), std::fabs(net_y.hi[k])});
  }
  // Less the approximations' allowances and what an exact conversion measured off;
  // the poles' placing rounds by a hair of the coordinates.
  const double off = x.allowance + y.allowance + x.conversion_deviation + y.conversion_deviation;
  return std::max(0.0, std::sqrt(g2) - off - 1e-12 * reach) * (1 - 1e-12);
}

compute::SurfaceRecord surface_record(const Analytic& a0, const compute::Motion& m) {
  static_assert(int(Kind::none) == SURFACE_NONE && int(Kind::plane) == SURFACE_PLANE &&
                    int(Kind::cylinder) == SURFACE_CYLINDER && int(Kind::sphere) == SURFACE_SPHERE &&
                    int(Kind::cone) == SURFACE_CONE && int(Kind::torus) == SURFACE_TORUS,
                "the kernels' surface kinds are Analytic's");
  const Analytic a = placed(a0, m);
  compute::SurfaceRecord r{};
  r.origin[0] = a.origin.x; r.origin[1] = a.origin.y; r.origin[2] = a.origin.z;
  r.axis[0] = a.axis.x; r.axis[1] = a.axis.y; r.axis[2] = a.axis.z;
  r.radius = a.radius;
  r.minor = a.minor;
  r.angle = a.angle;
  r.kind = int(a.kind);
  r.nappe = a.nappe;
  return r;
}

double sphere_floor(const Analytic& a, const compute::Motion& ma, const Analytic& b, const compute::Motion& mb) {
  if (a.kind != Kind::sphere || b.kind == Kind::none) return 0.0;
  const Analytic s = placed(a, ma);
  return std::max(0.0, point_floor(b, mb, s.origin) - s.radius) * (1 - 1e-12);
}

double point_floor(const Analytic& a, const compute::Motion& ma, const Vec3& p) {
  if (a.kind == Kind::none) return 0.0;
  const compute::SurfaceRecord s = surface_record(a, ma);
  return compute::surface_point_floor(&s, d3_of(p));
}

bool nearest_on_surface(const Analytic& a0, const compute::Motion& ma, const Vec3& q, Vec3& out) {
  const Analytic a = placed(a0, ma);
  auto unit = [](const Vec3& v, Vec3& u) {
    const double n = norm(v);
    if (!(n > 0)) return false;
    u = (1 / n) * v;
    return true;
  };
  Vec3 u;
  switch (a.kind) {
    case Kind::plane: out = q - dot(q - a.origin, a.axis) * a.axis; return true;
    case Kind::sphere:
      if (!unit(q - a.origin, u)) return false;
      out = a.origin + a.radius * u;
      return true;
    case Kind::cylinder: {
      const Vec3 foot = a.origin + dot(q - a.origin, a.axis) * a.axis;
      if (!unit(q - foot, u)) return false;
      out = foot + a.radius * u;
      return true;
    }
    case Kind::torus: {  // the nearest point of the core circle, then out along the minor radius
      const Vec3 w = q - a.origin, flat = w - dot(w, a.axis) * a.axis;
      Vec3 r;
      if (!unit(flat, r)) return false;
      const Vec3 core = a.origin + a.radius * r;
      if (!unit(q - core, u)) return false;
      out = core + a.minor * u;
      return true;
    }
    case Kind::cone: {  // the foot on the generator in q's half-plane through the axis
      const Vec3 w = q - a.origin;
      Vec3 r;
      if (!unit(w - dot(w, a.axis) * a.axis, r)) return false;  // on the axis
      const Vec3 g = std::sin(a.angle) * r + (a.nappe * std::cos(a.angle)) * a.axis;  // unit, away from the apex
      const double t = dot(w, g);
      if (!(t > 0)) return false;  // nearest the apex, or across it: no single nearest point on the nappe
      out = a.origin + t * g;
      return true;
    }
    default: return false;
  }
}

double triangle_floor(const Analytic& a, const compute::Motion& ma, const Vec3 tri[3]) {
  if (a.kind != Kind::plane && a.kind != Kind::cylinder && a.kind != Kind::sphere) return 0.0;
  const compute::SurfaceRecord s = surface_record(a, ma);
  const compute::D3 t[3] = {d3_of(tri[0]), d3_of(tri[1]), d3_of(tri[2])};
  return compute::surface_triangle_floor(&s, t);
}

namespace {

// Even-odd crossings of the ray from q along +s with a closed polygon.
int crossings(const std::vector<Vec2>& poly, const Vec2& q) {
  int n = 0;
  for (size_t i = 0, m = poly.size(); i < m; ++i) {
    const Vec2 &a = poly[i], &b = poly[(i + 1) % m];
    if (crosses_ray(a, b, q)) ++n;
  }
  return n;
}

// The face's polygon loops (with their trim data), or its rectangle where it has none.
struct RegionLoop {
  const std::vector<Vec2>* points;
  const TrimLoop* trim;  // null for the rectangle
};

// The region_floor of one planar face against one other surface, step by step: the
// face's affine map, the other surface's centre in the plane, then the range of the
// distance from that centre over the region's boundary.
class RegionFloor {
 public:
  RegionFloor(const Face& f, const compute::Motion& mf, const Analytic& other0, const compute::Motion& mo,
              double scale, double magnitude)
      : f_(f), mf_(mf), plane_(placed(f.analytic, mf)), other_(placed(other0, mo)), scale_(scale),
        magnitude_(magnitude) {}

  // Whether the face's map (s, t) -> P is affine: P00 + (s - s0) U + (t - t0) V, placed.
  bool affine_map() {
    const NurbsSurface& S = f_.surface;
    s0_ = S.u_min(), s1_ = S.u_max(), t0_ = S.v_min(), t1_ = S.v_max();
    p00_ = at(s0_, t0_), U_ = (1 / (s1_ - s0_)) * (at(s1_, t0_) - p00_), V_ = (1 / (t1_ - t0_)) * (at(s0_, t1_) - p00_);
    return norm(at(s1_, t1_) - (p00_ + (s1_ - s0_) * U_ + (t1_ - t0_) * V_)) <= 1e-12 * (scale_ + magnitude_);
  }

  // The centre of the other surface's distance function, in the plane: a sphere's
  // centre projected, or where a cylinder's or a cone's axis, normal to the plane, meets it.
  // False for a slanted axis, whose distance is not radial in the plane.
  bool centre() {
    n_ = plane_.axis;
    slack_ = 1e-12 * (scale_ + magnitude_);
    c_ = other_.origin - dot(other_.origin - plane_.origin, n_) * n_;
    z_ = dot(c_ - other_.origin, other_.axis);  // a cone: the plane's height above its apex
    if (other_.kind == Kind::sphere) {
      h_ = std::fabs(dot(other_.origin - plane_.origin, n_));
    } else {
      const double tilt = norm(cross(other_.axis, n_));
      if (!(tilt <= 1e-9)) return false;
      slack_ += tilt * (scale_ + magnitude_ + norm(other_.origin));  // the distance function's drift over the face
    }
    return true;
  }

  // c in (s, t): U, V span the plane. False where they do not.
  bool centre_in_parameters() {
    uu_ = dot(U_, U_), uv_ = dot(U_, V_), vv_ = dot(V_, V_);
    const double det = uu_ * vv_ - uv_ * uv_;
    if (!(det > 0)) return false;
    const Vec3 w = c_ - p00_;
    q_ = {s0_ + (vv_ * dot(w, U_) - uv_ * dot(w, V_)) / det, t0_ + (uu_ * dot(w, V_) - uv_ * dot(w, U_)) / det};
    return true;
  }

  // The region: inside the loops (even-odd), or the whole rectangle without loops.
  void collect_loops() {
    double deviation = 0;
    for (const TrimLoop& l : f_.loops) {
      loops_.push_back({&l.points, &l});
      deviation = std::max(deviation, l.deviation);
    }
    rectangle_ = {{s0_, t0_}, {s1_, t0_}, {s1_, t1_}, {s0_, t1_}};
    if (loops_.empty()) loops_.push_back({&rectangle_, nullptr});
    stretch_ = deviation * (std::sqrt(uu_) + std::sqrt(vv_));  // a polyline's deviation, in the plane
    // Circles in (s, t) stay circles in the plane where the map is conformal.
    conformal_ = std::fabs(uu_ - vv_) <= 1e-12 * uu_ && std::fabs(uv_) <= 1e-12 * uu_;
    level_ = other_.kind == Kind::cone ? 0.0 : other_.radius;
  }

  // The floor is at most the distance function's gap to the level at any point of the
  // region: at a few of its boundary's vertices first, before the scan over all. True
  // where those already lie within `needed`.
  bool probes_within(double needed) const {
    constexpr size_t kProbes = 16;
    double cap = INFINITY;
    for (const RegionLoop& loop : loops_)
      for (size_t i = 0, m = loop.points->size(); i < m; i += std::max<size_t>(1, m / kProbes))
        cap = std::min(cap, std::fabs(value(norm(in_plane((*loop.points)[i]) - c_)) - level_));
    return cap <= needed;
  }

  // The range of rho over the region's boundary, loop by loop; false as soon as it
  // holds the level (the bound is 0 then, whatever the other segments do).
  bool scan_boundary(bool stop_at_level = true) {
    for (const RegionLoop& loop : loops_) {
      const std::vector<Vec2>& points = *loop.points;
      inside_ += crossings(points, q_);
      const TrimLoop* l = loop.trim;
      Vec3 b = in_plane(points[0]);
      for (size_t i = 0, m = points.size(); i < m; ++i) {
        const Vec3 a = b;
        b = in_plane(points[(i + 1) % m]);
        const int arc = l && i < l->arc.size() ? l->arc[i] : -1;
        if (arc >= 0 && conformal_) add_arc(l->circles[arc], arc < int(l->circle_deviations.size()) ? l->circle_deviations[arc] : 0.0, a, b);
        else add_segment(l && i < l->exact.size() && l->exact[i], a, b);
        if (stop_at_level && spans_level()) return false;
      }
    }
    return true;
  }

  // The range of rho over the region itself (after the whole boundary's scan): from 0
  // where the centre lies inside, else from the boundary's least (no boundary comes
  // nearer the centre, so neither does the region), to the boundary's greatest (rho is
  // convex); grown by the drift allowed.
  void rho_range(double& lo, double& hi) const {
    lo = inside_ % 2 || rho_min_ <= stretch_ ? 0.0 : std::max(0.0, rho_min_ - slack_);
    hi = rho_max_ + slack_;
  }

  // The floor from the range: the gap between the level and the function's values.
  double floor() {
    // The polygon's parity is the region's wherever c is farther from the boundary than
    // the polylines stray.
    if (inside_ % 2 || rho_min_ <= stretch_) rho_min_ = 0.0;
    const double lo = value(rho_min_), hi = value(rho_max_);
    const double d = lo > level_ ? lo - level_ : hi < level_ ? level_ - hi : 0.0;
    return std::max(0.0, d - slack_) * (1 - 1e-12);
  }

 private:
  Vec3 at(double u, double v) const {
    const Vec3 p = evaluate(f_.surface, u, v);
    return place(mf_, p);
  }
  Vec3 in_plane(Vec2 st) const { return p00_ + (st.x - s0_) * U_ + (st.y - t0_) * V_; }

  // The 1-Lipschitz function over the region, increasing in rho, and its value on the
  // surface (level_): rho and the radius for a cylinder, hypot(h, rho) and the radius for a
  // sphere, the offset across the generators rho cos(a) - n z sin(a) and 0 for a cone.
  double value(double rho) const {
    if (other_.kind == Kind::sphere) return std::hypot(h_, rho);
    if (other_.kind == Kind::cone) return compute::cone_offset(other_.angle, other_.nappe, rho, z_);
    return rho;
  }
  bool spans_level() const { return value(std::max(rho_min_, 0.0)) <= level_ && value(rho_max_) >= level_; }

  // The distance from c to segment ab (the foot clamped to it).
  double to_segment(const Vec3& a, const Vec3& b) const {
    const Vec3 e = b - a;
    const double len2 = dot(e, e), f = len2 > 0 ? std::clamp(dot(c_ - a, e) / len2, 0.0, 1.0) : 0.0;
    return norm(c_ - (a + f * e));
  }

  // The exact curve is the short arc of a circle from a to b (within `deviation` of it,
  // in (s, t)): the distance from c over it is least (greatest) towards (away from) c
  // when the arc spans that direction, else at an end.
  void add_arc(const Vec3& circle, double deviation, const Vec3& a, const Vec3& b) {
    const Vec3 centre = in_plane({circle.x, circle.y});
    const double radius = circle.z * std::sqrt(uu_), d = norm(c_ - centre);
    const Vec3 ea = a - centre, eb = b - centre;
    auto spans = [&](const Vec3& x) {
      const double side = dot(cross(ea, eb), n_);
      return dot(cross(ea, x), n_) * side >= 0 && dot(cross(x, eb), n_) * side >= 0 && dot(x, ea + eb) > 0;
    };
    const double ends_min = std::min(norm(a - c_), norm(b - c_)), ends_max = std::max(norm(a - c_), norm(b - c_));
    const double off = deviation * std::sqrt(uu_);
    rho_min_ = std::min(rho_min_, (d == 0 || spans(c_ - centre) ? std::fabs(d - radius) : ends_min) - off);
    rho_max_ = std::max(rho_max_, (d == 0 || !spans(centre - c_) ? ends_max : d + radius) + off);
  }

  // A polyline segment, grown by the polylines' deviation unless its pcurve is straight
  // (exact: the segment itself).
  void add_segment(bool exact, const Vec3& a, const Vec3& b) {
    const double grow = exact ? 0.0 : stretch_;
    rho_min_ = std::min(rho_min_, to_segment(a, b) - grow);
    rho_max_ = std::max(rho_max_, std::max(norm(a - c_), norm(b - c_)) + grow);
  }

  const Face& f_;
  const compute::Motion& mf_;
  const Analytic plane_, other_;
  const double scale_, magnitude_;
  double s0_ = 0, s1_ = 0, t0_ = 0, t1_ = 0;
  Vec3 p00_, U_, V_;               // the face's affine map
  Vec3 n_, c_;                     // the plane's normal, the centre in the plane
  double h_ = 0, z_ = 0, slack_ = 0;  // the sphere centre's height, the cone's apex height, the drift allowed
  double uu_ = 0, uv_ = 0, vv_ = 0;   // U and V's Gram matrix
  Vec2 q_;                         // c in (s, t)
  std::vector<RegionLoop> loops_;
  std::vector<Vec2> rectangle_;
  double stretch_ = 0, level_ = 0;
  bool conformal_ = false;
  int inside_ = 0;
  double rho_min_ = INFINITY, rho_max_ = 0;  // distances from c over the region's boundary
};

// The face and the other surface are of the kinds region_floor handles: a proven-trimmed
// affine plane, without free edges, against a sphere, cylinder or cone.
bool region_kinds(const Face& f, const Analytic& other) {
  const NurbsSurface& S = f.surface;
  if (f.analytic.kind != Kind::plane || f.free_edge || f.free_vertex) return false;
  if (other.kind != Kind::cylinder && other.kind != Kind::sphere && other.kind != Kind::cone) return false;
  if (S.degree_u != 1 || S.degree_v != 1 || S.count_u != 2 || S.count_v != 2 || S.rational) return false;
  for (const TrimLoop& l : f.loops)
    if (!l.proven || l.points.size() < 3) return false;
  return true;
}

}  // namespace

double region_floor(const Face& f, const compute::Motion& mf, const Analytic& other0, const compute::Motion& mo,
                    double scale, double magnitude, double needed, bool* skipped) {
  if (!region_kinds(f, other0)) return 0.0;
  RegionFloor region(f, mf, other0, mo, scale, magnitude);
  if (!region.affine_map() || !region.centre() || !region.centre_in_parameters()) return 0.0;
  region.collect_loops();
  if (needed > -INFINITY && region.probes_within(needed)) {
    if (skipped) *skipped = true;
    return 0.0;
  }
  if (!region.scan_boundary()) return 0.0;
  return region.floor();
}

bool region_rho_range(const Face& f, const compute::Motion& mf, const Vec3& origin, const Vec3& axis, double scale,
                      double magnitude, double& lo, double& hi) {
  Analytic line;
  line.kind = Kind::cylinder;
  line.origin = origin;
  line.axis = axis;
  const compute::Motion identity{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  if (!region_kinds(f, line)) return false;
  RegionFloor region(f, mf, line, identity, scale, magnitude);
  if (!region.affine_map() || !region.centre() || !region.centre_in_parameters()) return false;
  region.collect_loops();
  region.scan_boundary(false);
  region.rho_range(lo, hi);
  return true;
}

}  // namespace clearance
