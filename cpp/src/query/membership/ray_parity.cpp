// Point membership by ray parity with certified crossings (clearance/membership.h;
// docs/ARCHITECTURE.md, "Classification in the core").
//
// Why a patch's crossings can be counted without finding them: project the patch
// along the ray's direction d onto the plane through the point q. Its surface S maps
// to f = P(S - q), the ray's crossings (with the whole line) to the zeros of f, and
// their signed count (+1 where d . (S_s x S_t) > 0) to the degree of f about 0. The
// two triangles L of the patch map to g = P(L - q), and |f - g| <= |S - L| <= K: where
// 0 lies farther than K from g's image of the patch's boundary (four straight
// segments between the projected corners), f and g have the same degree, which is
// the winding number of that quadrilateral about 0. A patch wholly in front of q
// along d holds only the ray's crossings; one wholly behind, none; one whose box the
// ray misses, none. Everything else is quartered (split_patch: K / 4, the trims'
// classes again) until it is decided, or the depth runs out and the ray is dropped.
#include "clearance/membership.h"

#include <algorithm>
#include <cmath>

#include "compute/motion.h"
#include "trims/trim_index.h"
#include "query/refinement/patch.h"
#include "query/side.h"

namespace clearance {

namespace {

// Patches are quartered at most this often below a leaf: a ray passing 1e-6 of a
// leaf's size from an edge is decided at depth ~10 (K falls 4x a level, the gap does not).
constexpr int kMaxDepth = 16;
// Patches one ray may look at: a ray grazing a face (running along it within K) would
// quarter it all the way down; it is dropped instead.
constexpr long kMaxPatches = 20000;

// Directions off every axis and every diagonal (CAD faces run along those): ray k is
// the k-th of a golden-angle spiral over the sphere.
Vec3 ray_direction(int k) {
  const double golden = 2.399963229728653;  // pi (3 - sqrt 5)
  const double z = 0.83 - 0.29 * k, r = std::sqrt(std::max(0.0, 1 - z * z)), a = 0.7 + golden * k;
  return {r * std::cos(a), r * std::sin(a), z};
}

struct Ray {
  Vec3 q, d, e1, e2;  // origin, unit direction, and e1 x e2 = d spanning the projection plane
  double scale;       // the coordinates' magnitude, for the rounding hair
};

Ray make_ray(const Vec3& q, const Vec3& d) {
  const Vec3 helper = std::fabs(d.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  Vec3 e1 = cross(helper, d);
  e1 = (1 / norm(e1)) * e1;
  return {q, d, e1, cross(d, e1), std::fabs(q.x) + std::fabs(q.y) + std::fabs(q.z)};
}

// Does the ray (t >= 0) meet the box [lo - g, hi + g]?
bool ray_meets(const Ray& r, const Vec3& lo, const Vec3& hi, double g) {
  double t0 = 0, t1 = INFINITY;
  const double o[3] = {r.q.x, r.q.y, r.q.z}, d[3] = {r.d.x, r.d.y, r.d.z};
  const double l[3] = {lo.x - g, lo.y - g, lo.z - g}, h[3] = {hi.x + g, hi.y + g, hi.z + g};
  for (int k = 0; k < 3; ++k) {
    if (!(l[k] <= h[k])) return true;  // NaN: cannot rule it out
    if (d[k] == 0) {
      if (o[k] < l[k] || o[k] > h[k]) return false;
      continue;
    }
    double a = (l[k] - o[k]) / d[k], b = (h[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1 * (1 + 1e-12) + 1e-300) return false;
  }
  return true;
}

bool ray_meets(const Ray& r, const compute::Box& b, double g) {
  return ray_meets(r, {b.lo[0], b.lo[1], b.lo[2]}, {b.hi[0], b.hi[1], b.hi[2]}, g);
}

// The winding number about the origin of the closed polygon a[0..3] in the plane, or
// false when the origin lies within `margin` of an edge.
bool winding(const Vec2 a[4], double margin, int& w) {
  w = 0;
  for (int i = 0; i < 4; ++i) {
    const Vec2 p = a[i], q = a[(i + 1) % 4];
    const double ex = q.x - p.x, ey = q.y - p.y, len2 = ex * ex + ey * ey;
    const double t = len2 > 0 ? std::clamp(-(p.x * ex + p.y * ey) / len2, 0.0, 1.0) : 0.0;
    const double cx = p.x + t * ex, cy = p.y + t * ey;
    if (!(cx * cx + cy * cy > margin * margin)) return false;
    const double side = p.x * q.y - p.y * q.x;  // > 0: the origin left of p -> q
    if (p.y <= 0 && q.y > 0 && side > 0) ++w;
    else if (q.y <= 0 && p.y > 0 && side < 0) --w;
  }
  return true;
}

class Counter {
 public:
  Counter(const Body& b, const Ray& r, double floor) : body_(b), side_(b), ray_(r), floor_(floor) {}

  // Adds the signed crossings of the ray with node n's surface inside the trims (exits
  // +1: along the face's outward normal); false when they cannot be decided.
  bool node(int n) {
    if (!ray_meets(ray_, side_.boxes()[n], hair(side_.boxes()[n]) + body_.allowance())) return true;
    const int fi = side_.face_of_node(n);
    if (n == body_.hierarchy().faces[fi].level_offset.back() && flat(body_.model().faces[fi]))
      return plane_crossing(fi);
    if (const int cell = side_.leaf_cell(n, fi); cell >= 0) {
      if (body_.grid().classes[cell] == CELL_OUTSIDE) return true;
      Patch p = side_.leaf_patch(n);
      const Face& face = body_.model().faces[fi];
      if (face.free_edge || face.free_vertex) return false;  // no side to it: not part of a closed surface
      int w = 0;
      if (!patch(p, double(body_.tables().faces[fi].eval_margin) + face.allowance, 0, w)) return false;
      sum_ += face.reversed ? -w : w;
      return true;
    }
    const auto& kids = body_.tables().children;
    for (int k = 0; k < 4; ++k)
      if (kids[4 * n + k] >= 0 && !node(kids[4 * n + k])) return false;
    return true;
  }

  int sum() const { return sum_; }

 private:
  // A face whose surface is an exact parallelogram (a plane: degree 1 both ways, four
  // poles of one weight, P00 + P11 = P10 + P01): the ray meets it once or not at all.
  static bool flat(const Face& face) {
    const NurbsSurface& s = face.surface;
    if (face.approximated || face.free_edge || face.free_vertex || s.degree_u != 1 || s.degree_v != 1 ||
        s.count_u != 2 || s.count_v != 2 || s.rational)
      return false;
    const Vec3 p00 = s.pole(0, 0).xyz(), p10 = s.pole(1, 0).xyz(), p01 = s.pole(0, 1).xyz(), p11 = s.pole(1, 1).xyz();
    const Vec3 gap = (p00 + p11) - (p10 + p01);
    return norm(gap) <= 1e-14 * (norm(abs(p00)) + norm(abs(p11)) + norm(abs(p10)) + norm(abs(p01)));
  }

  // The flat face's crossing, found exactly instead of patch by patch (a plate's face with
  // holes has rings of boundary cells, each quartered down to where the ray passes): the
  // parameters where the ray meets the plane, and which side of the trims they lie on,
  // decided where they are farther than the trims' deviation (and a hair) from every
  // segment. False where that, or the plane's side of the point, is in doubt.
  bool plane_crossing(int fi) {
    const Face& face = body_.model().faces[fi];
    const NurbsSurface& s = face.surface;
    const compute::Motion& m = body_.placement();
    const Vec4 &q00 = s.pole(0, 0), &q10 = s.pole(1, 0), &q01 = s.pole(0, 1);
    const Vec3 p00 = place(m, (1 / q00.w) * q00.xyz());
    const Vec3 u = rotate(m, (1 / q10.w) * q10.xyz() - (1 / q00.w) * q00.xyz());
    const Vec3 v = rotate(m, (1 / q01.w) * q01.xyz() - (1 / q00.w) * q00.xyz());
    // q + l d = p00 + a u + b v: Cramer's rule on [u v -d] (a, b, l) = q - p00.
    const Vec3 r = ray_.q - p00, nd = -1.0 * ray_.d;
    const double det = dot(u, cross(v, nd));
    const double scale = norm(u) * norm(v);
    if (!(std::fabs(det) > 1e-9 * scale)) return false;  // along the plane: grazing
    const double a = dot(r, cross(v, nd)) / det, b = dot(u, cross(r, nd)) / det, l = dot(u, cross(v, r)) / det;
    const double reach = 1e-12 * (ray_.scale + norm(abs(p00)) + norm(u) + norm(v));
    // The point on the plane: the ray leaves it there (it does not run along it), so the
    // face holds a crossing only if it holds the point, which is then on the boundary.
    const bool on_plane = std::fabs(l) <= reach;
    if (!on_plane && l < 0) return true;  // behind the point
    const double s0 = s.u_min(), s1 = s.u_max(), t0 = s.v_min(), t1 = s.v_max();
    const Vec2 st{s0 + a * (s1 - s0), t0 + b * (t1 - t0)};
    const double hair = 1e-9 * (std::fabs(s1 - s0) + std::fabs(t1 - t0)) + 1e-12 * (std::fabs(st.x) + std::fabs(st.y));
    const bool in_rect = st.x > s0 + hair && st.x < s1 - hair && st.y > t0 + hair && st.y < t1 - hair;
    const bool out_rect = st.x < s0 - hair || st.x > s1 + hair || st.y < t0 - hair || st.y > t1 + hair;
    if (!in_rect && !out_rect) return false;  // on the parameter box's edge
    bool inside = in_rect;
    const TrimIndex& trims = body_.trims().index[fi];
    if (inside && !trims.segments().empty()) {
      double band = hair;
      for (const TrimSegment& g : trims.segments()) band = std::max(band, g.deviation + hair);
      bool near = false;
      trims.each_near(st.x - band, st.x + band, st.y - band, st.y + band,
                      [&](const TrimSegment& g) { near = near || distance(st, g) <= g.deviation + hair; });
      if (near) return false;  // by an edge: which face holds the crossing is in doubt
      inside = trims.inside(st);
    }
    if (on_plane) return !inside;  // off the face: no crossing; on it: in doubt
    if (inside) {
      const int w = dot(ray_.d, cross(u, v)) > 0 ? 1 : -1;  // S_s x S_t is along u x v
      sum_ += face.reversed ? -w : w;
    }
    return true;
  }

  double hair(const compute::Box& b) const {
    return 1e-12 * (ray_.scale + std::fabs(b.lo[0]) + std::fabs(b.lo[1]) + std::fabs(b.lo[2]) + std::fabs(b.hi[0]) +
                    std::fabs(b.hi[1]) + std::fabs(b.hi[2]));
  }

  bool patch(const Patch& p, double grow, int depth, int& w) {
    Vec3 lo = p.corner[0], hi = p.corner[0];
    for (const Vec3& c : p.corner) {
      lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
      hi = max(hi, c);
    }
    const double reach = p.k + grow + 1e-12 * (ray_.scale + norm(abs(lo)) + norm(abs(hi)));
    if (!ray_meets(ray_, lo, hi, reach)) return true;
    if (p.clip && !p.clip->empty()) {  // the surface inside the trims: near its clipped pieces
      Vec3 clo = p.clip->points[0], chi = clo;
      for (const Vec3& c : p.clip->points) {
        clo = {std::min(clo.x, c.x), std::min(clo.y, c.y), std::min(clo.z, c.z)};
        chi = max(chi, c);
      }
      if (!ray_meets(ray_, clo, chi, reach + p.clip->radius)) return true;
    }
    // The box's extent along d, from q: behind q, nothing of the ray; in front, all of it.
    double near = INFINITY, far = -INFINITY;
    for (int c = 0; c < 8; ++c) {
      const Vec3 v{c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z};
      const double t = dot(ray_.d, v - ray_.q);
      near = std::min(near, t);
      far = std::max(far, t);
    }
    if (far + 1.8 * reach < 0) return true;
    if (p.inside && near - 1.8 * reach > 0) {
      Vec2 a[4];
      const int order[4] = {0, 1, 3, 2};  // (s0,t0) (s1,t0) (s1,t1) (s0,t1): counter-clockwise in (s, t)
      for (int i = 0; i < 4; ++i) {
        const Vec3 v = p.corner[order[i]] - ray_.q;
        a[i] = {dot(ray_.e1, v), dot(ray_.e2, v)};
      }
      int here = 0;
      if (winding(a, reach, here)) {
        w += here;
        return true;
      }
    }
    if (depth >= kMaxDepth || ++patches_ > kMaxPatches) return false;
    // The point lies in a patch's box grown by its reach, and the box spans less than
    // the floor: the point may lie that near the surface, where no answer is wanted.
    const Vec3 e = hi - lo;
    if (floor_ > 0 && norm(e) + 2 * reach <= floor_ && ray_.q.x >= lo.x - reach && ray_.q.x <= hi.x + reach &&
        ray_.q.y >= lo.y - reach && ray_.q.y <= hi.y + reach && ray_.q.z >= lo.z - reach && ray_.q.z <= hi.z + reach)
      return false;
    Patch quarter[4];
    const int n = split_patch(body_, p, quarter);
    for (int i = 0; i < n; ++i)
      if (!patch(quarter[i], grow, depth + 1, w)) return false;
    return true;
  }

  const Body& body_;
  BodySide side_;
  Ray ray_;
  double floor_;
  int sum_ = 0;
  long patches_ = 0;
};

// The ray's signed crossing count with the body's faces, or false.
bool count_crossings(const Body& b, const Ray& r, double floor, int& sum) {
  // A left-out element's crossings are unknown: a ray that may meet it is dropped.
  BodySide side(b);
  for (const compute::Box& box : side.left_out_boxes())
    if (ray_meets(r, box, 0)) return false;
  Counter counter(b, r, floor);
  for (int root : side.roots())
    if (!counter.node(root)) return false;
  sum = counter.sum();
  return true;
}

}  // namespace

Membership MembershipVote::run(int max_rays, int agreeing) {
  if (!(std::isfinite(point_.x) && std::isfinite(point_.y) && std::isfinite(point_.z))) return Membership::undetermined;
  for (; !split_ && votes_ < agreeing && cast_ < max_rays; ++cast_) {
    int sum = 0;
    if (!count_crossings(body_, make_ray(point_, ray_direction(cast_)), floor_, sum) || (sum != 0 && sum != 1)) continue;
    if (agreed_ >= 0 && agreed_ != sum) split_ = true;
    agreed_ = sum;
    ++votes_;
  }
  if (split_ || votes_ < agreeing) return Membership::undetermined;
  return agreed_ ? Membership::inside : Membership::outside;
}

Membership membership(const Body& body, const Vec3& point, int max_rays, int agreeing) {
  return MembershipVote(body, point).run(max_rays, agreeing);
}

}  // namespace clearance
