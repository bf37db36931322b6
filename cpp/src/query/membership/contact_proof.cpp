// The pair's class from the certified model (clearance/membership.h): interference
// by a certified common inner point, contact by a separating plane, containment by a
// face's point inside the other.
#include <algorithm>
#include <cmath>
#include <vector>

#include "clearance/membership.h"
#include "compute/motion.h"
#include "prepare/body.h"
#include "query/membership/outward_normal.h"
#include "query/membership/shell_separator.h"
#include "query/refinement/patch.h"
#include "query/side.h"
#include "query/witness/newton.h"

namespace clearance {

namespace {

// Depths tried along each inward direction: halving from a quarter of the smaller
// body's size, down to a few tolerances (below that no point can be proven deeper).
constexpr int kDepths = 24;
// Membership tests one search may spend: a pair that only touches (a pin in its hole)
// pays this before OCCT decides it.
constexpr int kMaxTests = 480;

// A certified lower bound of the distance from p to the body's surface above `floor`,
// or a value <= floor when none is (a decision query: it stops once it knows).
double distance_above(const Body& b, const Vec3& p, double floor) {
  DistanceRequest q;
  q.tolerance = 0.25 * floor;
  q.minimum_clearance = 2 * floor;
  const DistanceResult r = distance(p, b, q);
  return r.decision == Decision::passes ? r.lower : 0.0;
}

class Search {
 public:
  Search(const Body& a, const Body& b, double tol, ContactProof& out)
      : a_(a), b_(b), box_a_(BodySide(a).world_box()), box_b_(BodySide(b).world_box()), tol_(tol), out_(out) {}

  // Is p inside both and farther than the tolerance from both surfaces? Then it is the
  // proof. One ray screens each side first (most candidates of a pair that only touches
  // lie outside one of them); the proof itself takes two agreeing rays a side.
  bool try_point(const Vec3& p) {
    if (!box_contains(box_a_, p) || !box_contains(box_b_, p) || out_.membership_tests >= kMaxTests) return false;
    out_.membership_tests += 2;
    MembershipVote va(a_, p, tol_), vb(b_, p, tol_);
    if (va.run(3, 1) == Membership::outside || vb.run(3, 1) == Membership::outside) return false;
    out_.membership_tests += 2;
    if (va.run(6, 2) != Membership::inside || vb.run(6, 2) != Membership::inside) return false;
    const double da = distance_above(a_, p, tol_);
    if (!(da > tol_)) return false;
    const double db = distance_above(b_, p, tol_);
    if (!(db > tol_)) return false;
    out_.status = ContactStatus::interference;
    out_.point = p;
    out_.depth = std::min(da, db);
    return true;
  }

  // Steps from `from` along the unit direction v, at depths halving from `reach`.
  bool along(const Vec3& from, const Vec3& v, double reach) {
    if (!(norm(v) > 0.5)) return false;
    double h = reach;
    for (int k = 0; k < kDepths && h > 3 * tol_; ++k, h *= 0.5)
      if (try_point(from + h * v)) return true;
    return false;
  }

 private:
  const Body& a_;
  const Body& b_;
  compute::Box box_a_, box_b_;
  double tol_;
  ContactProof& out_;
};

// The real point under a leaf of x (node_rep) farthest beyond the plane through `at`
// with normal n, against n.
Vec3 deepest(const Body& x, const Vec3& n, const Vec3& at) {
  BodySide side(x);
  Vec3 best = at, p;
  double depth = 0;
  for (size_t k = 0; k < x.hierarchy().node_rep.size(); ++k)
    if (x.tables().children[4 * k] < 0 && side.rep_point(int(k), p) && dot(n, at - p) > depth) {
      depth = dot(n, at - p);
      best = p;
    }
  return best;
}

// Leaves of a face looked at for the point deepest behind the other body: the cheap
// look first takes every stride-th of them, then every one near the best; faces of
// each body near the witness looked at.
constexpr int kBehindLooks = 32;
constexpr int kBehindFaces = 4;
// The overlaps looked for so are thin: feet farther than this part of the search's
// radius are another face's (or the face's own far side), whose side says nothing.
constexpr double kThin = 0.1;

// The faces' roots of x whose boxes come within `radius` of p, nearest first, at most `most`.
std::vector<int> roots_near(const BodySide& x, const Vec3& p, double radius, int most) {
  std::vector<std::pair<double, int>> near;
  for (int root : x.roots())
    if (const double g = box_gap(x.boxes()[root], point_box(p)); g <= radius) near.push_back({g, root});
  std::sort(near.begin(), near.end());
  std::vector<int> out;
  for (size_t i = 0; i < near.size() && int(i) < most; ++i) out.push_back(near[i].second);
  return out;
}

// Where Newton starts on one of y's faces: its real point nearest the witness, then the
// last foot found on it (the candidates come in the order of their leaves: the next
// foot lies near). With the face's box: a point farther from it than a foot may lie
// needs no Newton.
struct FootStart {
  int face;
  Vec2 st;
  Vec3 point;
  compute::Box box;
};

std::vector<FootStart> foot_starts(const BodySide& y, const std::vector<int>& roots, const Vec3& at) {
  std::vector<FootStart> out;
  for (int root : roots) {
    const int fi = y.face_of_node(root);
    const compute::FaceTable& f = y.body()->tables().faces[fi];
    FootStart s{fi, {}, {}, y.boxes()[root]};
    double nearest = INFINITY;
    for (int n = 0; n < f.nu * f.nv; ++n) {
      Vec3 p;
      int face;
      Vec2 st;
      if (y.rep(f.node + n, p, face, st) && norm(p - at) < nearest) nearest = norm(p - at), s.st = st, s.point = p;
    }
    if (nearest < INFINITY) out.push_back(s);
  }
  return out;
}

// How far p lies behind y's surface near the witness: against y's outward normal at p's
// foot point (Newton's) on the nearest of y's faces where the foot lies beneath p and
// inside the face's trims (not at the end of its domain, nor on the surface beyond the
// face), within `within` of p; <= 0 in front of it, or where no foot is.
double behind(const Body& y, std::vector<FootStart>& starts, const Vec3& p, double within) {
  double nearest = within, out = 0;
  for (FootStart& s : starts) {
    if (!(box_gap(s.box, point_box(p)) <= nearest)) continue;
    PolishPoint at{nullptr, -1, {}, p}, foot{&y, s.face, s.st, s.point};
    polish_pair(at, foot);
    Witness w;
    w.face = s.face;
    w.st = foot.st;
    const Vec3 off = p - foot.point;
    const double d = norm(off), along = dot(off, outward_normal(y, w));
    const bool on_face = !y.tables().faces[s.face].has_trims || y.trims().index[s.face].inside(foot.st);
    if (on_face && d <= 1.001 * std::fabs(along)) {
      s.st = foot.st, s.point = foot.point;
      if (d < nearest) nearest = d, out = -along;
    }
  }
  return out;
}

// A thin overlap of curved faces (a pin pressed a few hundredths into its bore: a
// crescent a hundredth deep and millimetres wide) lies off every straight line from the
// witnesses, where the faces cross: the line's chord leaves the crescent. Its inside is
// found on the faces themselves: the real point of x's faces near the witness that lies
// deepest behind y's (behind()); from there, part of that depth into x lies inside
// both. Only a candidate: Search::try_point proves it or not.
bool behind_the_other_body(Search& search, const Body& x, const Witness& wx, const Body& y, const Witness& wy,
                           double radius) {
  if (wx.face < 0 || wy.face < 0) return false;
  const BodySide side(x), other_side(y);
  std::vector<FootStart> theirs = foot_starts(other_side, roots_near(other_side, wy.point, radius, kBehindFaces), wy.point);
  Vec3 best_p;
  Witness best_w;
  double best = 0;
  for (int root : roots_near(side, wx.point, radius, kBehindFaces)) {
    const int fi = side.face_of_node(root);
    const compute::FaceTable& f = x.tables().faces[fi];
    const int leaves = f.nu * f.nv, stride = std::max(1, leaves / kBehindLooks);
    int best_n = -1;
    auto look = [&](int n) {
      Vec3 p;
      int face;
      Vec2 st;
      if (!side.rep(f.node + n, p, face, st) || !(norm(p - wx.point) <= radius)) return;
      const double d = behind(y, theirs, p, kThin * radius);
      if (d > best) best = d, best_p = p, best_w.face = fi, best_w.st = st, best_n = n;
    };
    for (int n = 0; n < leaves; n += stride) look(n);
    Vec3 centre, next;  // every leaf within twice the cheap look's spacing of the best
    const int other = best_n + stride < leaves ? best_n + stride : best_n - stride;
    if (best_n < 0 || stride == 1 || other < 0 || !side.rep_point(f.node + best_n, centre) ||
        !side.rep_point(f.node + other, next))
      continue;
    const double near = 2 * norm(next - centre);
    for (int n = 0; n < leaves; ++n)
      if (Vec3 p; n % stride && side.rep_point(f.node + n, p) && norm(p - centre) <= near) look(n);
  }
  if (!(best > 0)) return false;
  const Vec3 inward = -1.0 * outward_normal(x, best_w);
  if (!(norm(inward) > 0.5)) return false;
  for (double part : {0.5, 0.75, 0.25})
    if (search.try_point(best_p + (part * best) * inward)) return true;
  return false;
}

// Touching solids: a common inner point, searched for from the witnesses along the
// bisector of the faces' inward normals there (the way into both where the surfaces
// cross); then on the faces themselves (a thin overlap of curved faces, which straight
// lines miss: behind_the_other_body, tried this early because the lines below then cost
// a hundred and more membership tests before it; CrankArm's turned copies halved their
// tests); then along the bisector tilted either way off the line where they cross (a
// witness on an edge of the overlap would otherwise step along a face), the inward
// normals, and towards the centre of the two bodies' common box (a copy on itself,
// where every normal runs along a face).
void find_interference(const Body& a, const Body& b, const DistanceResult& r, double tol, ContactProof& out) {
  Search search(a, b, tol, out);
  const Vec3 na = outward_normal(a, r.w1), nb = outward_normal(b, r.w2);
  const Vec3 from = 0.5 * (r.w1.point + r.w2.point);
  const double reach = 0.25 * std::min(a.model().size, b.model().size);
  const Vec3 bisector = unit(-1.0 * (na + nb)), across = unit(cross(na, nb));
  const compute::Box ba = BodySide(a).world_box(), bb = BodySide(b).world_box();
  const auto centre_of = [](const compute::Box& x) {
    return Vec3{0.5 * (x.lo[0] + x.hi[0]), 0.5 * (x.lo[1] + x.hi[1]), 0.5 * (x.lo[2] + x.hi[2])};
  };
  compute::Box common = ba;
  for (int k = 0; k < 3; ++k) common.lo[k] = std::max(ba.lo[k], bb.lo[k]), common.hi[k] = std::min(ba.hi[k], bb.hi[k]);
  const Vec3 centre = centre_of(common);
  if (search.along(from, bisector, reach)) return;
  if (behind_the_other_body(search, a, r.w1, b, r.w2, reach)) return;
  if (behind_the_other_body(search, b, r.w2, a, r.w1, reach)) return;
  const Vec3 ways[] = {unit(bisector + 0.5 * across), unit(bisector - 0.5 * across), -1.0 * na, -1.0 * nb};
  for (const Vec3& v : ways)
    if (search.along(from, v, reach)) return;
  if (search.along(from, unit(centre - from), norm(centre - from))) return;
  // The witnesses on an edge of the overlap (a corner sunk into a face): from the real
  // point of each body deepest beyond the other's tangent plane, towards its own centre.
  const Vec3 pa = deepest(a, nb, r.w2.point), pb = deepest(b, na, r.w1.point);
  if (search.along(pa, unit(centre_of(ba) - pa), reach)) return;
  search.along(pb, unit(centre_of(bb) - pb), reach);
}

// An upper bound of n . x over the body's faces, and so over the solid they bound (it
// lies in its surface's convex hull): per patch the corners' largest n . x plus K, or
// for a boundary patch its clipped pieces' plus K and the trims' radius. Patches are
// quartered while their bound lies more than `slack` above `level` and quartering
// can still lower it (K and the corners' spread shrink, the trims' radius does not).
// Infinite as soon as a real point (a corner of a patch inside the trims) lies beyond
// `give_up`: no plane near `level` holds then.
class Extent {
 public:
  Extent(const Body& b, const Vec3& n, double level, double slack, double give_up)
      : body_(b), side_(b), n_(n), level_(level), slack_(slack), give_up_(give_up) {}

  double upper() {
    double u = -INFINITY;
    for (const compute::Box& box : side_.left_out_boxes()) u = std::max(u, box_upper(box, 0));
    for (int root : side_.roots()) {
      const double net = net_upper(side_.face_of_node(root));
      u = std::max(u, net <= level_ + slack_ ? net : std::min(net, node(root)));
      if (!(u <= give_up_)) return INFINITY;
    }
    return u;
  }

 private:
  // The face's whole surface lies in the convex hull of its control points (positive
  // weights: prepare() checks them), trims or none: their largest n . x, placed, plus
  // the evaluation's rounding and an approximation's allowance.
  double net_upper(int fi) const {
    const Face& f = body_.model().faces[fi];
    double u = -INFINITY, scale = 0;
    for (const Vec4& q : f.surface.poles) {
      const Vec3 p = place(body_.placement(), {q.x / q.w, q.y / q.w, q.z / q.w});
      u = std::max(u, dot(n_, p));
      scale = std::max(scale, std::fabs(p.x) + std::fabs(p.y) + std::fabs(p.z));
    }
    return u + double(body_.tables().faces[fi].eval_margin) + f.allowance + 1e-12 * scale;
  }

  double box_upper(const compute::Box& b, double grow) const {
    const double* n = &n_.x;
    double u = 0;
    for (int k = 0; k < 3; ++k) u += std::max(n[k] * b.lo[k], n[k] * b.hi[k]);
    return u + grow * (std::fabs(n_.x) + std::fabs(n_.y) + std::fabs(n_.z));
  }

  double node(int n) {
    const double here = box_upper(side_.boxes()[n], body_.allowance());
    if (here <= level_ + slack_) return here;
    const int fi = side_.face_of_node(n);
    if (const int cell = side_.leaf_cell(n, fi); cell >= 0) {
      if (body_.grid().classes[cell] == CELL_OUTSIDE) return -INFINITY;
      const double grow = double(body_.tables().faces[fi].eval_margin) + body_.model().faces[fi].allowance;
      return std::min(here, patch(side_.leaf_patch(n), grow, 0));
    }
    double u = -INFINITY;
    const auto& kids = body_.tables().children;
    for (int k = 0; k < 4 && u <= give_up_; ++k)
      if (kids[4 * n + k] >= 0) u = std::max(u, node(kids[4 * n + k]));
    return std::min(here, u);
  }

  double patch(const Patch& p, double grow, int depth) {
    double top = -INFINITY, scale = 0;
    for (const Vec3& c : p.corner) {
      top = std::max(top, dot(n_, c));
      scale = std::max(scale, std::fabs(c.x) + std::fabs(c.y) + std::fabs(c.z));
    }
    if (p.inside && top > give_up_) return INFINITY;
    double reach = top, radius = 0;
    if (p.clip) {
      reach = -INFINITY;
      for (const Vec3& c : p.clip->points) reach = std::max(reach, dot(n_, c));
      radius = p.clip->radius;
    }
    const double fixed = grow + radius + 1e-12 * scale, bound = reach + p.k + fixed;
    if (bound <= level_ + slack_ || bound - level_ <= 2 * fixed || depth >= 12 || ++patches_ > 20000) return bound;
    Patch quarter[4];
    const int m = split_patch(body_, p, quarter);
    double u = -INFINITY;
    for (int i = 0; i < m && u <= give_up_; ++i) u = std::max(u, patch(quarter[i], grow, depth + 1));
    return std::min(bound, u);
  }

  const Body& body_;
  BodySide side_;
  Vec3 n_;
  double level_, slack_, give_up_;
  long patches_ = 0;
};

// Touching solids on either side of a plane n . x = c: a lies within n . x <= c + ea,
// b within n . x >= c - eb. A ball of radius r inside both spans 2 r across the
// plane, within the slab of width ea + eb they both leave it: where ea + eb <= 2 tol,
// no point lies deeper than tol in both, so they are in contact.
bool separated_by_plane(const Body& a, const Body& b, const Vec3& n, double c, double tol) {
  if (!(norm(n) > 0.5)) return false;
  const double ea = Extent(a, n, c, 0.1 * tol, c + 2 * tol).upper() - c;
  if (!(ea <= 2 * tol)) return false;
  const double eb = Extent(b, -1.0 * n, -c, 0.1 * tol, -c + 2 * tol - ea).upper() + c;
  return ea + eb <= 2 * tol;
}

// Could the plane hold? Each face's real point (one per face root) within the limit:
// a cheap look before the whole proof.
bool reps_within(const Body& b, const Vec3& n, double limit) {
  BodySide side(b);
  Vec3 p;
  for (int root : side.roots())
    if (side.rep_point(root, p) && dot(n, p) > limit) return false;
  return true;
}

// The planes of body x's planar faces whose boxes come within `tol` of `other`'s box,
// with x's outward normal: where a part rests on another, one of these is the face it
// rests on (or rests on it).
void face_planes(const Body& x, const compute::Box& other, double tol, double sign, std::vector<std::pair<Vec3, double>>& out) {
  BodySide side(x);
  for (int root : side.roots()) {
    const int fi = side.face_of_node(root);
    const Face& f = x.model().faces[fi];
    const compute::Box& box = side.boxes()[root];
    bool near = f.analytic.kind == Analytic::Kind::plane;
    for (int k = 0; near && k < 3; ++k) near = box.lo[k] <= other.hi[k] + tol && box.hi[k] >= other.lo[k] - tol;
    Vec3 p;
    Witness w;
    if (!near || !side.rep(root, p, w.face, w.st)) continue;
    const Vec3 n = sign * outward_normal(x, w);
    out.push_back({n, dot(n, p)});
  }
}

void find_separating_plane(const Body& a, const Body& b, const DistanceResult& r, double tol, ContactProof& out) {
  const Vec3 na = outward_normal(a, r.w1), nb = outward_normal(b, r.w2);
  const Vec3 at = 0.5 * (r.w1.point + r.w2.point);
  // Planes with n pointing from a to b: a within n . x <= c, b within n . x >= c.
  std::vector<std::pair<Vec3, double>> planes{{na, dot(na, at)}, {-1.0 * nb, dot(-1.0 * nb, at)}};
  face_planes(a, BodySide(b).world_box(), tol, 1, planes);
  face_planes(b, BodySide(a).world_box(), tol, -1, planes);
  std::vector<std::pair<Vec3, double>> tried;
  for (const auto& [n, c] : planes) {
    if (!(norm(n) > 0.5)) continue;
    const bool seen = std::any_of(tried.begin(), tried.end(), [&](const auto& t) {
      return norm(t.first - n) < 1e-9 && std::fabs(t.second - c) < 0.5 * tol; });
    if (seen) continue;
    tried.push_back({n, c});
    if (!reps_within(a, n, c + 2 * tol) || !reps_within(b, -1.0 * n, -c + 2 * tol)) continue;
    if (separated_by_plane(a, b, n, c, tol)) {
      out.status = ContactStatus::contact;
      return;
    }
  }
}

// Apart: is a face of `inner` inside the solid `outer`? No surface crosses the other,
// so each face lies wholly inside or wholly outside: its real point decides. Sets
// `undetermined` (and stops) where a face's point cannot be placed.
bool contains_a_face(const Body& outer, const Body& inner, ContactProof& out, bool& undetermined) {
  const compute::Box box = BodySide(outer).world_box();
  BodySide side(inner);
  for (int root : side.roots()) {
    Vec3 p;
    if (!side.rep_point(root, p)) {
      if (compute::box_is_empty(side.boxes()[root])) continue;
      undetermined = true;  // a face with no point of its own to test
      return false;
    }
    if (!box_contains(box, p)) continue;
    ++out.membership_tests;
    const Membership m = membership(outer, p);
    if (m == Membership::inside) return true;
    if (m == Membership::undetermined) {
      undetermined = true;
      return false;
    }
  }
  return false;
}

}  // namespace

ContactProof decide_contact(const Body& a, bool solid_a, const Body& b, bool solid_b, const DistanceResult& r) {
  ContactProof out;
  const double tol = r.tolerance;
  if (r.lower <= tol) {
    if (!(solid_a && solid_b && tol > 0)) return out;
    find_separating_plane(a, b, r, tol, out);  // cheap, and where it holds nothing interferes
    if (out.status == ContactStatus::undetermined && separated_by_shell(a, b, tol, out.membership_tests))
      out.status = ContactStatus::contact;  // a pin in its hole
    if (out.status == ContactStatus::undetermined) find_interference(a, b, r, tol, out);
    return out;
  }
  bool undetermined = false;
  if ((solid_b && contains_a_face(b, a, out, undetermined)) || (!undetermined && solid_a && contains_a_face(a, b, out, undetermined)))
    out.status = ContactStatus::containment;
  else if (!undetermined)
    out.status = ContactStatus::clear;
  return out;
}

}  // namespace clearance
