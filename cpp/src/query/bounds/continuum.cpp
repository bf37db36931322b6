#include "query/bounds/continuum.h"

#include <algorithm>
#include <cmath>

#include "clearance/nurbs.h"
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

// Distance from point p to the line through o along unit d.
double to_line(const Vec3& p, const Vec3& o, const Vec3& d) { return norm(cross(p - o, d)); }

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
    case Kind::cylinder: {  // distance to the axis
      slack = tilt(a.axis, b.axis, s) * reach + to_line(b.origin, a.origin, a.axis);
      floor = std::fabs(a.radius - b.radius);
      break;
    }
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
    if ((a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y)) ++n;
  }
  return n;
}

}  // namespace

double region_floor(const Face& f, const compute::Motion& mf, const Analytic& other0, const compute::Motion& mo,
                    double scale, double magnitude, double needed, bool* skipped) {
  const NurbsSurface& S = f.surface;
  if (f.analytic.kind != Kind::plane || f.free_edge || f.free_vertex) return 0.0;
  if (other0.kind != Kind::cylinder && other0.kind != Kind::sphere && other0.kind != Kind::cone) return 0.0;
  if (S.degree_u != 1 || S.degree_v != 1 || S.count_u != 2 || S.count_v != 2 || S.rational) return 0.0;
  for (const TrimLoop& l : f.loops)
    if (!l.proven || l.points.size() < 3) return 0.0;
  const Analytic plane = placed(f.analytic, mf), other = placed(other0, mo);
  // The face's map (s, t) -> P is affine: P00 + (s - s0) U + (t - t0) V, placed.
  auto at = [&](double u, double v) {
    const Vec3 p = evaluate(S, u, v);
    return place(mf, p);
  };
  const double s0 = S.u_min(), s1 = S.u_max(), t0 = S.v_min(), t1 = S.v_max();
  const Vec3 p00 = at(s0, t0), U = (1 / (s1 - s0)) * (at(s1, t0) - p00), V = (1 / (t1 - t0)) * (at(s0, t1) - p00);
  if (!(norm(at(s1, t1) - (p00 + (s1 - s0) * U + (t1 - t0) * V)) <= 1e-12 * (scale + magnitude))) return 0.0;
  // The centre of the other surface's distance function, in the plane: a sphere's
  // centre projected, or where a cylinder's or a cone's axis, normal to the plane, meets it.
  const Vec3 n = plane.axis;
  double h = 0, slack = 1e-12 * (scale + magnitude);
  Vec3 c = other.origin - dot(other.origin - plane.origin, n) * n;
  const double z = dot(c - other.origin, other.axis);  // a cone: the plane's height above its apex
  if (other.kind == Kind::sphere) {
    h = std::fabs(dot(other.origin - plane.origin, n));
  } else {
    const double tilt = norm(cross(other.axis, n));
    if (!(tilt <= 1e-9)) return 0.0;  // a slanted axis: its distance is not radial in the plane
    slack += tilt * (scale + magnitude + norm(other.origin));  // the distance function's drift over the face
  }
  // c in (s, t): U, V span the plane.
  const double uu = dot(U, U), uv = dot(U, V), vv = dot(V, V), det = uu * vv - uv * uv;
  if (!(det > 0)) return 0.0;
  const Vec3 w = c - p00;
  const Vec2 q{s0 + (vv * dot(w, U) - uv * dot(w, V)) / det, t0 + (uu * dot(w, V) - uv * dot(w, U)) / det};
  // The region: inside the loops (even-odd), or the whole rectangle without loops.
  struct Loop {
    const std::vector<Vec2>* points;
    const TrimLoop* trim;
  };
  std::vector<Loop> loops;
  double deviation = 0;
  for (const TrimLoop& l : f.loops) {
    loops.push_back({&l.points, &l});
    deviation = std::max(deviation, l.deviation);
  }
  const std::vector<Vec2> rectangle{{s0, t0}, {s1, t0}, {s1, t1}, {s0, t1}};
  if (loops.empty()) loops.push_back({&rectangle, nullptr});
  const double stretch = deviation * (std::sqrt(uu) + std::sqrt(vv));  // a polyline's deviation, in the plane
  // Circles in (s, t) stay circles in the plane where the map is conformal.
  const bool conformal = std::fabs(uu - vv) <= 1e-12 * uu && std::fabs(uv) <= 1e-12 * uu;
  auto in_plane = [&](Vec2 st) { return p00 + (st.x - s0) * U + (st.y - t0) * V; };
  int inside = 0;
  double rho_min = INFINITY, rho_max = 0;  // distances from c over the region's boundary
  // The 1-Lipschitz function over the region, increasing in rho, and its value on the
  // surface: rho and the radius for a cylinder, hypot(h, rho) and the radius for a
  // sphere, the offset across the generators rho cos(a) - n z sin(a) and 0 for a cone.
  auto value = [&](double rho) {
    if (other.kind == Kind::sphere) return std::hypot(h, rho);
    if (other.kind == Kind::cone) return compute::cone_offset(other.angle, other.nappe, rho, z);
    return rho;
  };
  const double level = other.kind == Kind::cone ? 0.0 : other.radius;
  // The floor is at most the distance function's gap to the level at any point of the
  // region: at a few of its boundary's vertices first, before the scan over all.
  if (needed > -INFINITY) {
    constexpr size_t kProbes = 16;
    double cap = INFINITY;
    for (const Loop& loop : loops)
      for (size_t i = 0, m = loop.points->size(); i < m; i += std::max<size_t>(1, m / kProbes))
        cap = std::min(cap, std::fabs(value(norm(in_plane((*loop.points)[i]) - c)) - level));
    if (cap <= needed) {
      if (skipped) *skipped = true;
      return 0.0;
    }
  }
  // Once the range holds the level, the bound is 0 whatever the other segments do.
  auto spans_level = [&] { return value(std::max(rho_min, 0.0)) <= level && value(rho_max) >= level; };
  // The distance from c to segment ab (the foot clamped to it).
  auto to_segment = [&](const Vec3& a, const Vec3& b) {
    const Vec3 e = b - a;
    const double len2 = dot(e, e), f = len2 > 0 ? std::clamp(dot(c - a, e) / len2, 0.0, 1.0) : 0.0;
    return norm(c - (a + f * e));
  };
  for (const Loop& loop : loops) {
    const std::vector<Vec2>& points = *loop.points;
    inside += crossings(points, q);
    const TrimLoop* l = loop.trim;
    Vec3 b = in_plane(points[0]);
    for (size_t i = 0, m = points.size(); i < m; ++i) {
      const Vec3 a = b;
      b = in_plane(points[(i + 1) % m]);
      const int arc = l && i < l->arc.size() ? l->arc[i] : -1;
      if (arc >= 0 && conformal) {
        // The exact curve is the short arc of a circle from a to b: the distance from c
        // over it is least (greatest) towards (away from) c when the arc spans that
        // direction, else at an end.
        const Vec3 centre = in_plane({l->circles[arc].x, l->circles[arc].y});
        const double radius = l->circles[arc].z * std::sqrt(uu), d = norm(c - centre);
        const Vec3 ea = a - centre, eb = b - centre;
        auto spans = [&](const Vec3& x) {
          const double side = dot(cross(ea, eb), n);
          return dot(cross(ea, x), n) * side >= 0 && dot(cross(x, eb), n) * side >= 0 && dot(x, ea + eb) > 0;
        };
        const double ends_min = std::min(norm(a - c), norm(b - c)), ends_max = std::max(norm(a - c), norm(b - c));
        rho_min = std::min(rho_min, d == 0 || spans(c - centre) ? std::fabs(d - radius) : ends_min);
        rho_max = std::max(rho_max, d == 0 || !spans(centre - c) ? ends_max : d + radius);
        if (spans_level()) return 0.0;
        continue;
      }
      const bool exact = l && i < l->exact.size() && l->exact[i];  // a straight pcurve: the segment itself
      const double grow = exact ? 0.0 : stretch;
      rho_min = std::min(rho_min, to_segment(a, b) - grow);
      rho_max = std::max(rho_max, std::max(norm(a - c), norm(b - c)) + grow);
      if (spans_level()) return 0.0;
    }
  }
  // The polygon's parity is the region's wherever c is farther from the boundary than
  // the polylines stray.
  if (inside % 2 || rho_min <= stretch) rho_min = 0.0;
  const double lo = value(rho_min), hi = value(rho_max);
  const double d = lo > level ? lo - level : hi < level ? level - hi : 0.0;
  return std::max(0.0, d - slack) * (1 - 1e-12);
}

}  // namespace clearance
