// Certified distance (paper sec. 3.1 and 5.1-5.4, DESIGN.md 3.4-3.5):
//  1. traversal: breadth-first over both hierarchies at once, one frontier for
//     all face pairs, one box-pair launch per level; pairs whose box distance
//     exceeds the best upper bound are dropped (stream compaction), the rest
//     expand to their 4x4 children pairs;
//  2. refinement: surviving leaf pairs become patch pairs with certified lower
//     bounds (triangle distance minus both K); patches are quartered (K / 4)
//     and pruned until upper - lower <= tolerance;
//  3. upper bounds come only from real surface points inside the trims (grid
//     points, patch corners, Newton-polished pairs), so `upper` is the distance
//     of the two witnesses.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <unordered_map>

#include "clearance/distance.h"
#include "clearance/errors.h"
#include "clearance/trims.h"
#include "compute/cpu/thread_pool.h"
#include "compute/select.h"
#include "query/body.h"
#include "query/continuum.h"
#include "query/motion.h"
#include "query/newton.h"
#include "query/patch.h"
#include "query/voxel_pairing.h"

namespace clearance {

namespace {

using compute::Box;
using compute::MinMax;
using Clock = std::chrono::steady_clock;

// Traversal pairs are 16 bytes with their min/max: the traversal may hold more of them than the refinement.
constexpr long kTraversalPairFactor = 8;
// Peak bytes per candidate pair, measured (a pin in its hole: 1M refined pairs
// took 113 MB, 240k traversal pairs 15 MB): a refined pair with its share of
// patches and clipped triangles; a traversal pair with its box distances and children.
constexpr double kBytesPerRefinedPair = 128, kBytesPerTraversalPair = 64;
// Beyond this many voxel pairs the voxel stage stops pruning (all face pairs go on):
// the hierarchy prunes those faster than more voxel levels would.
constexpr long kVoxelPairCap = 1 << 18;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// One side of a query: a prepared body, or a query point standing in as a
// one-node body whose only leaf is the point.
struct Side {
  const Body* body = nullptr;
  Vec3 point;
  std::vector<Box> point_box;       // the point's outward-rounded box
  std::vector<int> point_children{-1, -1, -1, -1};

  const std::vector<Box>& boxes() const { return body ? body->placed : point_box; }
  const std::vector<int>& children() const { return body ? body->tables.children : point_children; }
  std::vector<int> roots() const {
    if (!body) return {0};
    std::vector<int> r;
    for (const FaceGrid& g : body->grids)
      if (!compute::box_is_empty(body->placed[g.level_offset.back()])) r.push_back(g.level_offset.back());
    return r;
  }
  // A real point under node n inside the trims, or false.
  bool rep(int n, Vec3& out, int& face, Vec2& st) const {
    if (!body) { out = point; face = -1; return true; }
    const int g = body->node_rep[n];
    if (g < 0) return false;
    out = place(body->placement, {body->points[3 * g], body->points[3 * g + 1], body->points[3 * g + 2]});
    face = face_of_grid_point(g);
    const auto& f = body->tables.faces[face];
    const int li = g - f.grid;
    st = {body->tables.lines[f.lines_u + li / (f.nv + 1)], body->tables.lines[f.lines_v + li % (f.nv + 1)]};
    return true;
  }
  int face_of_grid_point(int g) const {
    const auto& gf = body->tables.grid_first;
    return int(std::upper_bound(gf.begin(), gf.end(), g) - gf.begin()) - 1;
  }
  int face_of_node(int n) const {
    int lo = 0, hi = int(body->grids.size()) - 1;
    while (lo < hi) {
      const int mid = (lo + hi + 1) / 2;
      if (body->tables.faces[mid].node <= n) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  // The patch of a leaf node.
  Patch leaf_patch(int n) const {
    Patch p;
    if (!body) {
      p.corner = {point, point, point, point};
      p.inside = true;
      return p;
    }
    p.face = face_of_node(n);
    const auto& f = body->tables.faces[p.face];
    const int li = n - f.node, i = li / f.nv, j = li % f.nv, c = f.cell + li;
    const auto& L = body->tables.lines;
    p.s0 = L[f.lines_u + i]; p.s1 = L[f.lines_u + i + 1]; p.t0 = L[f.lines_v + j]; p.t1 = L[f.lines_v + j + 1];
    auto grid = [&](int a, int b) {
      const double* q = body->points.data() + 3 * (f.grid + (i + a) * (f.nv + 1) + j + b);
      return place(body->placement, {q[0], q[1], q[2]});
    };
    p.corner = {grid(0, 0), grid(1, 0), grid(0, 1), grid(1, 1)};
    p.k = body->k[4 * c + 3] * (1 + 1e-7);  // float K, and the motion's rounding on top
    p.k_axis = (1 + 1e-7) * Vec3{body->k[4 * c], body->k[4 * c + 1], body->k[4 * c + 2]};
    p.frame = &body->placement;
    p.inside = body->classes[c] == CELL_INSIDE;
    clip_patch(*body, p);  // an empty clip makes every bound of the patch infinite
    return p;
  }
  // The shape lies within this of the model (approximated faces, Face::allowance).
  double allowance() const { return body ? body->allowance : 0.0; }
  // The world box of everything on this side (the union of its faces' root boxes).
  Box world_box() const {
    Box all = compute::empty_box();
    for (int r : roots()) all = compute::box_union(all, boxes()[r]);
    return all;
  }
  // World boxes of the elements the model left out (Model::failed), rounded outward.
  std::vector<Box> left_out_boxes() const {
    std::vector<Box> out;
    if (!body) return out;
    for (const ElementIssue& e : body->model.failed) {
      Box b = compute::empty_box();
      for (int c = 0; c < 8; ++c) {
        const Vec3 p{c & 1 ? e.hi.x : e.lo.x, c & 2 ? e.hi.y : e.lo.y, c & 4 ? e.hi.z : e.lo.z};
        const Vec3 placed = place(body->placement, p);
        const double q[3] = {placed.x, placed.y, placed.z};
        for (int k = 0; k < 3; ++k) {
          // An unknown (infinite) box, or one the motion rounds: grown by a relative hair.
          const float lo = std::isfinite(q[k]) ? compute::round_down(q[k] - 1e-12 * std::fabs(q[k])) : -INFINITY;
          const float hi = std::isfinite(q[k]) ? compute::round_up(q[k] + 1e-12 * std::fabs(q[k])) : INFINITY;
          b.lo[k] = std::min(b.lo[k], lo);
          b.hi[k] = std::max(b.hi[k], hi);
        }
      }
      out.push_back(b);
    }
    return out;
  }
  // Bit k set: corner k of the patch is on the face. Computed once per patch.
  int corners_on_face(Patch& p) const {
    if (p.corners_on_face >= 0) return p.corners_on_face;
    int bits = 0;
    for (int k = 0; k < 4; ++k) {
      const Vec2 st{k % 2 ? p.s1 : p.s0, k / 2 ? p.t1 : p.t0};
      if (!body || p.inside || on_face(body->model.faces[p.face], body->trims[p.face], st)) bits |= 1 << k;
    }
    return p.corners_on_face = bits;
  }
};

struct Best {
  double d = INFINITY;
  Witness a, b;
};

Witness make_witness(const Side& s, int face, Vec2 st, Vec3 point) {
  Witness w;
  w.face = face;
  w.point = point;
  w.st = st;
  if (s.body && face >= 0) {
    w.face_id = s.body->model.faces[face].id;
    w.uv = s.body->model.faces[face].param_map.to_original(st);
  }
  return w;
}

// The final witnesses: one that sits on an end sample of one of its face's edges
// (a trim vertex: a grid corner, a snapped point) is that vertex, and one on any
// edge sample is a point of that edge, with its parameter t. On a free edge,
// every point is the edge's, at t = the map of s; on a free vertex, the vertex.
void name_element(const Side& s, Witness& w) {
  if (!s.body || w.face < 0) return;
  const Face& f = s.body->model.faces[w.face];
  // Per direction: the two parameters' ranges may differ by orders of magnitude.
  const NurbsSurface& ns = f.surface;
  const double eps_s = 1e-12 * (std::fabs(w.st.x) + ns.u_max() - ns.u_min());
  const double eps_t = 1e-12 * (std::fabs(w.st.y) + ns.v_max() - ns.v_min());
  if (f.free_vertex) { w.vertex_id = f.free_vertex; return; }
  if (f.free_edge) {
    w.edge_id = f.free_edge;
    w.t = f.param_map.u.to_original(w.st.x);
    w.uv = {};
    for (const EdgeUse& e : f.edges)  // the edge itself: its ends are its vertices
      for (size_t k : {size_t(0), e.st.size() - 1})
        if (k < e.st.size() && k < e.t.size() && std::fabs(w.st.x - e.st[k].x) <= eps_s) {
          w.vertex_id = k ? e.vertex_last : e.vertex_first;
          w.t = e.t[k];
        }
    return;
  }
  for (const EdgeUse& e : f.edges)
    for (size_t k = 0; k < e.st.size(); ++k)
      if (std::fabs(e.st[k].x - w.st.x) <= eps_s && std::fabs(e.st[k].y - w.st.y) <= eps_t) {
        const int v = k == 0 ? e.vertex_first : k + 1 == e.st.size() ? e.vertex_last : 0;
        if (v) { w.vertex_id = v; w.edge_id = e.edge_id; w.t = e.t[k]; return; }
        if (!w.edge_id) { w.edge_id = e.edge_id; w.t = e.t[k]; }
      }
}

void offer(Best& best, double d, const Witness& a, const Witness& b) {
  if (d < best.d) { best.d = d; best.a = a; best.b = b; }
}

double scene_size(const Side& a, const Side& b) {
  const Box all = compute::box_union(a.world_box(), b.world_box());
  if (compute::box_is_empty(all)) return 1.0;
  const double dx = all.hi[0] - all.lo[0], dy = all.hi[1] - all.lo[1], dz = all.hi[2] - all.lo[2];
  return std::max(std::sqrt(dx * dx + dy * dy + dz * dz), 1e-300);
}

// The largest coordinate magnitude of the scene: double rounding of points grows with
// it, whatever the shapes' size (two small parts 1e6 from the origin).
double scene_magnitude(const Side& a, const Side& b) {
  const Box all = compute::box_union(a.world_box(), b.world_box());
  double m = 0;
  for (int k = 0; k < 3 && !compute::box_is_empty(all); ++k)
    m = std::max({m, std::fabs(double(all.lo[k])), std::fabs(double(all.hi[k]))});
  return std::isfinite(m) ? m : 0.0;
}

double box_gap(const Box& a, const Box& b) {
  double g2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double g = std::max({0.0, double(a.lo[k]) - double(b.hi[k]), double(b.lo[k]) - double(a.hi[k])});
    g2 += g * g;
  }
  return std::isfinite(g2) ? std::sqrt(g2) : 0.0;
}

// A lower bound of the distance between what one side's model left out (faces that
// could not be converted) and anything of the other side: their boxes' gap.
// Infinite when nothing was left out.
double left_out_floor(const Side& A, const Side& B) {
  double floor = INFINITY;
  const std::vector<Box> la = A.left_out_boxes(), lb = B.left_out_boxes();
  const Box wa = A.world_box(), wb = B.world_box();
  for (const Box& x : la) {
    floor = std::min(floor, box_gap(x, wb));
    for (const Box& y : lb) floor = std::min(floor, box_gap(x, y));
  }
  for (const Box& y : lb) floor = std::min(floor, box_gap(y, wa));
  return floor;
}

DistanceResult run(const Side& A, const Side& B, const DistanceRequest& req) {
  const auto t_start = Clock::now();
  const Body* any = A.body ? A.body : B.body;
  const std::shared_ptr<compute::Backend> held = any->backend;  // kept alive if a fallback swaps it
  compute::Backend& backend = *held;
  const std::shared_ptr<compute::Backend> host = compute::host_backend();  // small levels (device_min_pairs)
  auto level_backend = [&](size_t pairs) -> compute::Backend& {
    return long(pairs) < req.device_min_pairs ? *host : backend;
  };
  DistanceResult res;
  res.stats.device = backend.name();
  const double size = scene_size(A, B);
  res.tolerance = req.tolerance >= 0 ? req.tolerance : req.relative_tolerance * size;
  // Rounding of the double geometry behind each lower bound: relative to the scene's
  // size and to its coordinates' magnitude.
  const double margin = 1e-13 * (size + scene_magnitude(A, B));
  // Approximated faces: the model's lower bound drops by both sides' allowances, and
  // the witnesses, moved onto the shapes (brep/witness_check.h), may add as much to
  // `upper`: the refinement aims that much tighter (down to a tenth of the tolerance;
  // beyond that the tolerance cannot be met, and the result says so).
  const double allowance = A.allowance() + B.allowance();
  const double target = std::max(res.tolerance - 2 * allowance, 0.1 * res.tolerance);
  // A decision at X (minimum_clearance), made to within the tolerance: the pair passes
  // once its lower bound reaches X - tolerance (a fit at its specification is not failed
  // on the tolerance's last micrometre) and fails once its upper bound falls below
  // that. Pairs whose lower bound reaches it, allowance added, cannot change the
  // answer and are dropped like those above `upper`.
  // (At a minimum of 0, or near it: a positive distance passes once the lower bound is
  // twice the tolerance, clear of what the classification calls touching; touching is
  // the classification's to judge.)
  const double X = req.minimum_clearance >= 0 ? std::max(req.minimum_clearance - res.tolerance, 2 * res.tolerance) : -1;
  const bool deciding = X >= 0;
  const double decide_at = deciding ? X + allowance : INFINITY;
  long refinement_cap = req.max_pairs, traversal_cap = kTraversalPairFactor * req.max_pairs;
  if (req.memory_budget > 0) {  // a smaller budget stops sooner, with a wider certified interval
    auto fit = [&](long& cap, double bytes_per_pair) {
      const double n = req.memory_budget / bytes_per_pair;  // compared as a double: the budget may be huge
      if (n < double(cap)) cap = std::max(1L, long(n));
    };
    fit(refinement_cap, kBytesPerRefinedPair);
    fit(traversal_cap, kBytesPerTraversalPair);
  }
  Best best;
  auto cutoff = [&] { return std::min(best.d, decide_at); };  // pairs above it cannot matter
  auto decided = [&](double low) {
    if (!deciding) return 0;
    if (low - allowance >= X) return 1;
    return best.d + 2 * allowance < X ? -1 : 0;
  };
  // Why the caller wants us to stop now (time limit, cancellation), or null.
  auto out_of_time = [&] { return req.time_limit > 0 && since(t_start) > req.time_limit; };
  auto interrupted = [&]() -> const char* {
    if (out_of_time()) return "time limit";
    if (req.cancelled && req.cancelled()) return "cancelled";
    return nullptr;
  };

  // Upper bounds from the real points under node pairs (pairs[2i], pairs[2i+1]):
  // a few flops each, and a good upper bound early is what lets the boxes prune.
  // With box distances `mm`, pairs that cannot beat the best are skipped.
  auto offer_reps = [&](const std::vector<int>& pairs, const std::vector<MinMax>* mm) {
    double d_best = best.d;
    long at = -1;
    Vec3 qa, qb;
    int fa, fb;
    Vec2 sa, sb;
    for (size_t i = 0; i < pairs.size() / 2; ++i) {
      if (mm && !((*mm)[i].min < d_best)) continue;
      if (A.rep(pairs[2 * i], qa, fa, sa) && B.rep(pairs[2 * i + 1], qb, fb, sb) && norm(qa - qb) < d_best) {
        d_best = norm(qa - qb);
        at = long(i);
      }
    }
    if (at < 0) return;
    A.rep(pairs[2 * at], qa, fa, sa);
    B.rep(pairs[2 * at + 1], qb, fb, sb);
    offer(best, d_best, make_witness(A, fa, sa, qa), make_witness(B, fb, sb, qb));
  };

  // Continua (query/continuum.h): a bound that holds for a whole face pair (face -1: the
  // query point), cached per face pair. Node pairs whose faces' bound already settles
  // them (within the target of `upper`) leave the traversal: a continuum is not subdivided.
  // A floor is only worth its scan over the trims where it could settle or prune a pair:
  // above `cutoff() - target`. One skipped below that is made again once the cutoff drops
  // beneath the level it was skipped at.
  struct FacePairFloor {
    double value, skipped_at;  // skipped_at: -infinity once the floor is the whole one
  };
  std::unordered_map<long, FacePairFloor> floors;
  const double magnitude = scene_magnitude(A, B);
  auto continuum = [&](int fa, int fb) {
    if (fa < 0 || fb < 0) {
      if (fa < 0 && fb < 0) return 0.0;
      const Side& s = fa < 0 ? B : A;
      return point_floor(s.body->model.faces[fa < 0 ? fb : fa].analytic, s.body->placement, fa < 0 ? A.point : B.point) -
             margin;
    }
    const long key = long(fa) * long(B.body->model.faces.size()) + fb;
    const double needed = cutoff() - target + margin;
    auto it = floors.find(key);
    if (it != floors.end() && needed >= it->second.skipped_at) return it->second.value;
    const Face &x = A.body->model.faces[fa], &y = B.body->model.faces[fb];
    const auto &ma = A.body->placement, &mb = B.body->placement;
    bool skipped = false;
    const double f = std::max({continuum_floor(x.analytic, ma, y.analytic, mb, size, magnitude),
                               region_floor(x, ma, y.analytic, mb, size, magnitude, needed, &skipped),
                               region_floor(y, mb, x.analytic, ma, size, magnitude, needed, &skipped)}) - margin;
    floors[key] = {f, skipped ? needed : -INFINITY};
    return f;
  };
  auto has_analytic = [](const Side& s) {
    if (!s.body) return true;
    for (const Face& f : s.body->model.faces)
      if (f.analytic.kind != Analytic::Kind::none) return true;
    return false;
  };
  const bool continua = has_analytic(A) && has_analytic(B);
  // A continuum's own witnesses: the point of B's surface straight across from A's
  // representative is a closest point of the continuum; polished onto B's face and
  // inside its trims, the pair is at the floor's distance, so the upper bound meets
  // the floor at once (grid points of two coaxial faces seldom face each other).
  const long nb_faces = B.body ? long(B.body->model.faces.size()) : 1;
  std::unordered_map<long, int> witness_tries;
  auto continuum_witness = [&](int na, int nb) {
    Vec3 qa, qb;
    int fa, fb;
    Vec2 sa, sb;
    if (!A.rep(na, qa, fa, sa) || !B.rep(nb, qb, fb, sb) || fa < 0 || fb < 0) return;
    // The point of `to`'s surface straight across from `from`, polished onto its face.
    auto across = [](const Side& to, int face, Vec2 st, Vec3 q, const Vec3& from, PolishPoint& out) {
      const Face& f = to.body->model.faces[face];
      PolishPoint foot{nullptr, -1, {}, {}};
      if (!nearest_on_surface(f.analytic, to.body->placement, from, foot.point)) return false;
      out = {to.body, face, st, q};
      polish_pair(foot, out);
      return on_face(f, to.body->trims[face], out.st);
    };
    // A's point first, then B's: the foot of a point of the wider face may lie beyond
    // the narrower one (a cone in a longer cone).
    PolishPoint p;
    if (across(B, fb, sb, qb, qa, p))
      offer(best, norm(qa - p.point), make_witness(A, fa, sa, qa), make_witness(B, fb, p.st, p.point));
    else if (across(A, fa, sa, qa, qb, p))
      offer(best, norm(qb - p.point), make_witness(A, fa, p.st, p.point), make_witness(B, fb, sb, qb));
  };
  double settled_floor = INFINITY;  // the least bound of the node pairs their continuum settled

  // Where the polishes ended, both points: a local minimum of the pair's distance, or
  // the boundary point where the walk stopped.
  std::vector<std::pair<PolishPoint, PolishPoint>> explored;
  // Newton from (qa, qb), both kept on their faces (query/newton.h), offered as witnesses.
  auto polish_from = [&](PolishPoint qa, PolishPoint qb) {
    const auto t1 = Clock::now();
    double d;
    ++res.stats.polishes;
    const bool on_faces = polish_on_faces(qa, qb, d);
    explored.push_back({qa, qb});
    if (on_faces && d < best.d) {
      ++res.stats.polish_gains;
      offer(best, d, make_witness(A, qa.face, qa.st, qa.point), make_witness(B, qb.face, qb.st, qb.point));
    }
    res.stats.t_polish += since(t1);
  };

  // 1. Traversal.
  auto t0 = Clock::now();
  std::vector<int> frontier, leaf_pairs;
  const auto ra = A.roots(), rb = B.roots();
  if (ra.empty() || rb.empty()) throw InputError("a body has no face left inside its trims");
  if (A.body && B.body && long(ra.size()) * long(rb.size()) > req.voxel_face_pairs) {
    // Voxel pairing first (sec. 5.4), pruned against the best distance of the faces' real points.
    const auto tv = Clock::now();
    std::vector<int> roots;
    for (int x : ra)
      for (int y : rb) roots.insert(roots.end(), {x, y});
    offer_reps(roots, nullptr);
    for (const auto& [fa, fb] : candidate_face_pairs(*A.body, *B.body, cutoff(), kVoxelPairCap)) {
      const int x = A.body->grids[fa].level_offset.back(), y = B.body->grids[fb].level_offset.back();
      if (!compute::box_is_empty(A.boxes()[x]) && !compute::box_is_empty(B.boxes()[y])) frontier.insert(frontier.end(), {x, y});
    }
    res.stats.t_voxels = since(tv);
  } else {
    for (int x : ra)
      for (int y : rb) frontier.insert(frontier.end(), {x, y});
  }
  res.stats.candidate_face_pairs = long(frontier.size() / 2);
  double polished_best = INFINITY;  // best.d after the traversal's last witness search
  std::vector<MinMax> mm;
  std::vector<int> kept, expanded;
  double traversal_floor = INFINITY;  // lower bound of pairs the traversal had to give up
  std::string traversal_reason;       // and why it gave them up
  while (!frontier.empty()) {
    res.stats.pairs_per_level.push_back(long(frontier.size() / 2));
    compute::Backend& here = level_backend(frontier.size() / 2);
    here.box_pairs_minmax(A.boxes(), B.boxes(), frontier, mm);
    offer_reps(frontier, &mm);
    // Boxes that touch within the target: likely contact or interference. Newton from the
    // real points under the nearest pair finds where the faces meet, and the query stops
    // at once (below) instead of refining down to the leaves.
    if (!mm.empty() && best.d > target) {
      const size_t at = size_t(std::min_element(mm.begin(), mm.end(), [](const MinMax& x, const MinMax& y) { return x.min < y.min; }) - mm.begin());
      Vec3 qa, qb;
      int fa, fb;
      Vec2 sa, sb;
      if (mm[at].min <= target && A.rep(frontier[2 * at], qa, fa, sa) && B.rep(frontier[2 * at + 1], qb, fb, sb))
        polish_from({A.body, fa, sa, qa}, {B.body, fb, sb, qb});
    }
    // The upper bound first: Newton from the best pair of real points so far, once per
    // level where that pair improved. Grid points stand a cell's size off the minimum;
    // the polished pair is at it, and the deeper levels prune against that.
    if (best.d < polished_best && best.d > target) {
      polish_from({A.body, best.a.face, best.a.st, best.a.point}, {B.body, best.b.face, best.b.st, best.b.point});
      polished_best = best.d;
    }
    // Touching within the target, or a decision already failed: nothing below 0 to find,
    // or nothing more to know. The frontier's box distances bound the rest from below.
    if (best.d <= target || decided(INFINITY) < 0) {
      for (const MinMax& x : mm) traversal_floor = std::min(traversal_floor, double(x.min));
      traversal_floor = std::min(traversal_floor, best.d);
      frontier.clear();
      leaf_pairs.clear();
      res.stop_reason = traversal_reason = best.d <= target ? "tolerance met" : "decided";
      break;
    }
    here.compact_below(mm, frontier, compute::round_up(cutoff()), kept);
    frontier.clear();
    if (continua) {
      size_t n = 0;
      for (size_t i = 0; i < kept.size(); i += 2) {
        const int fa = A.body ? A.face_of_node(kept[i]) : -1, fb = B.body ? B.face_of_node(kept[i + 1]) : -1;
        const double f = continuum(fa, fb);
        if (f > 0 && !(f > best.d - target) && fa >= 0 && fb >= 0 && witness_tries[long(fa) * nb_faces + fb]++ < 4)
          continuum_witness(kept[i], kept[i + 1]);
        if (f > best.d - target) {
          settled_floor = std::min(settled_floor, f);
        } else {
          kept[n++] = kept[i];
          kept[n++] = kept[i + 1];
        }
      }
      kept.resize(n);
    }
    std::vector<int> inner;
    for (size_t i = 0; i < kept.size(); i += 2) {
      const bool la = A.children()[4 * kept[i]] < 0, lb = B.children()[4 * kept[i + 1]] < 0;
      if (la && lb) leaf_pairs.insert(leaf_pairs.end(), {kept[i], kept[i + 1]});
      else inner.insert(inner.end(), {kept[i], kept[i + 1]});
    }
    if (inner.empty()) break;
    level_backend(inner.size() / 2).expand_pairs(A.children(), B.children(), inner, expanded);
    for (size_t i = 0; i < expanded.size(); i += 2)
      if (expanded[i] >= 0) frontier.insert(frontier.end(), {expanded[i], expanded[i + 1]});
    const char* why = long(frontier.size() / 2) > traversal_cap ? "pair cap in the traversal"
                                                                                        : interrupted();
    if (why) {
      // Dropping the frontier would drop candidates: its box distances bound the result from below.
      res.stop_reason = traversal_reason = why;
      level_backend(frontier.size() / 2).box_pairs_minmax(A.boxes(), B.boxes(), frontier, mm);
      for (const MinMax& x : mm) traversal_floor = std::min(traversal_floor, double(x.min));
      break;
    }
  }
  res.stats.t_traverse = since(t0) - res.stats.t_voxels - res.stats.t_polish;  // its contact polishes are the polish stage's
  res.stats.leaf_pairs = long(leaf_pairs.size() / 2);

  // 2. Refinement of patch pairs.
  t0 = Clock::now();
  const double polish_in_traversal = res.stats.t_polish;  // contact polishes (above): not the refinement's
  std::vector<Patch> pa, pb;  // patches of each side
  struct Pair {
    int a, b;
    double lower;
  };
  std::vector<Pair> pairs;
  // The leaf patches of each side, made on the thread pool (a boundary leaf is clipped
  // to its trims: the costly part); index[i]: the patch of leaf pair i's node.
  auto patches_of = [](const Side& s, const std::vector<int>& leaf_pairs, int side, std::vector<Patch>& store) {
    std::unordered_map<int, int> seen;
    std::vector<int> nodes, index(leaf_pairs.size() / 2);
    for (size_t i = 0; i < index.size(); ++i) {
      const auto [it, fresh] = seen.emplace(leaf_pairs[2 * i + side], int(nodes.size()));
      if (fresh) nodes.push_back(leaf_pairs[2 * i + side]);
      index[i] = it->second;
    }
    store.resize(nodes.size());
    compute::run_chunks(int(nodes.size()), 16, [&](int begin, int end) {
      for (int k = begin; k < end; ++k) store[k] = s.leaf_patch(nodes[k]);
    });
    return index;
  };
  auto offer_corners = [&](const Pair& p) {
    if (p.lower > best.d) return;  // no corner pair can beat the best
    Patch &x = pa[p.a], &y = pb[p.b];
    const int ca = A.corners_on_face(x), cb = B.corners_on_face(y);
    for (int i = 0; i < 4; ++i) {
      if (!(ca >> i & 1)) continue;
      for (int j = 0; j < 4; ++j) {
        if (!(cb >> j & 1)) continue;
        const double d = norm(x.corner[i] - y.corner[j]);
        if (d < best.d)
          offer(best, d, make_witness(A, x.face, {i % 2 ? x.s1 : x.s0, i / 2 ? x.t1 : x.t0}, x.corner[i]),
                make_witness(B, y.face, {j % 2 ? y.s1 : y.s0, j / 2 ? y.t1 : y.t0}, y.corner[j]));
      }
    }
  };
  // Each patch against the other face's whole elementary surface, if it has one.
  auto surface_floor = [&](const Patch& x, const Patch& y) {
    double f = 0;
    if (y.face >= 0) f = patch_surface_floor(x, B.body->model.faces[y.face].analytic, B.body->placement);
    if (x.face >= 0) f = std::max(f, patch_surface_floor(y, A.body->model.faces[x.face].analytic, A.body->placement));
    return f - margin;
  };
  // A pair's bound: its continuum's (`floor`) when that settles it, else the best of all.
  // Pure: pairs are bounded on the thread pool, with `best` as it was before the batch.
  auto bound = [&](const Patch& x, const Patch& y, double floor) {
    if (floor > cutoff() - target) return floor;
    const double patches = std::max(patch_lower_bound(x, y, margin, cutoff(), cutoff() - target), floor);
    if (!continua || patches > cutoff() - target) return patches;  // settled or pruned: nothing more to learn
    return std::max(patches, surface_floor(x, y));
  };
  // Lower bounds of the pairs list[from..] on the thread pool, then their corners' upper
  // bounds where a pair can still beat the best. Each pair keeps at least its parent's
  // bound, and all of them keep that once the time limit has passed.
  auto bound_pairs = [&](std::vector<Pair>& list, size_t from) {
    const int n = int(list.size() - from);
    std::vector<double> floors_of(n);  // the continua's, cached per face pair: taken here, not in the pool
    for (int i = 0; i < n; ++i) floors_of[i] = continuum(pa[list[from + i].a].face, pb[list[from + i].b].face);
    std::atomic<long> bounded{0};
    std::atomic<bool> late{false};
    compute::run_chunks(n, 8, [&](int begin, int end) {
      if (late || out_of_time()) { late = true; return; }
      for (int i = begin; i < end; ++i) {
        Pair& p = list[from + i];
        p.lower = std::max(p.lower, bound(pa[p.a], pb[p.b], floors_of[i]));
      }
      bounded += end - begin;
    });
    res.stats.pairs_bounded += bounded;
    for (int i = 0; i < n; ++i) offer_corners(list[from + i]);
  };
  {
    const std::vector<int> ia = patches_of(A, leaf_pairs, 0, pa), ib = patches_of(B, leaf_pairs, 1, pb);
    for (size_t i = 0; i < ia.size(); ++i) pairs.push_back({ia[i], ib[i], 0});
    bound_pairs(pairs, 0);
  }
  double theorem_k = 0;  // K of the best leaf pair at the prepared resolution
  {
    double low = INFINITY;
    for (const Pair& p : pairs)
      if (p.lower < low) { low = p.lower; theorem_k = pa[p.a].k + pb[p.b].k; }
  }



  // From the centres of a patch pair, within the patches grown by half their size each way.
  auto near_patch = [](const Side& s, const Patch& x) {
    PolishPoint q{s.body, x.face, {0.5 * (x.s0 + x.s1), 0.5 * (x.t0 + x.t1)}, s.point};
    const double hs = 0.5 * (x.s1 - x.s0), ht = 0.5 * (x.t1 - x.t0);
    q.s0 = x.s0 - hs; q.s1 = x.s1 + hs; q.t0 = x.t0 - ht; q.t1 = x.t1 + ht;
    return q;
  };
  // A polish whose region already holds where an earlier polish ended would, as a rule,
  // end there again: Newton goes down to that region's local minimum. The polishes are
  // the upper bound's search only, so skipping one costs no certificate.
  auto inside = [](const PolishPoint& region, const PolishPoint& q) {
    return q.face == region.face && q.st.x >= region.s0 && q.st.x <= region.s1 && q.st.y >= region.t0 && q.st.y <= region.t1;
  };
  auto polish = [&](const Pair& p) {
    const PolishPoint qa = near_patch(A, pa[p.a]), qb = near_patch(B, pb[p.b]);
    for (const auto& [ea, eb] : explored)
      if ((!A.body || inside(qa, ea)) && (!B.body || inside(qb, eb))) return;
    polish_from(qa, qb);
  };

  double lower = 0;
  for (int round = 0;; ++round) {
    // Prune, and the certified lower bound: pruned pairs lie above `upper` already.
    std::vector<Pair> live;
    lower = std::min({cutoff(), traversal_floor, settled_floor});  // what the traversal gave up or settled bounds too
    for (const Pair& p : pairs)
      if (p.lower <= cutoff()) { live.push_back(p); lower = std::min(lower, p.lower); }
    pairs.swap(live);
    if (best.d - lower <= target) { res.stop_reason = "tolerance met"; break; }
    if (decided(lower)) { res.stop_reason = "decided"; break; }
    if (!res.stop_reason.empty()) break;
    if (round >= req.max_refinements) { res.stop_reason = "refinement cap"; break; }
    if (const char* why = interrupted()) { res.stop_reason = why; break; }
    // Only pairs whose lower bound is more than the tolerance below `upper` need
    // refining; the others already bound the minimum well enough and stay as they are.
    const double settle = best.d - target;
    std::vector<int> open;
    for (size_t i = 0; i < pairs.size(); ++i)
      if (pairs[i].lower < settle) open.push_back(int(i));
    // Polish the most promising pairs from their centres.
    const size_t np = std::min<size_t>(open.size(), 8);
    std::partial_sort(open.begin(), open.begin() + np, open.end(),
                      [&](int x, int y) { return pairs[x].lower < pairs[y].lower; });
    for (size_t q = 0; q < np; ++q) polish(pairs[open[q]]);
    // Quarter the larger patch of every open pair (each patch at most once per round).
    auto extent = [](const Patch& p) {
      double e = 0;
      for (const Vec3& c : p.corner) e = std::max(e, norm(c - p.corner[0]));
      return e + p.k;
    };
    // Where a surface deviation K makes most of the pair's gap to `upper`, quartering its
    // patch is what tightens the bound (K / 4); splitting the other side would only
    // multiply the pairs. Otherwise the larger patch goes.
    struct Split {
      bool side_a;
      int patch, first = 0, n = -1;  // n < 0: not split (the time limit came first)
      Patch q[4];
    };
    std::vector<Split> splits;
    std::vector<int> split_of_a(pa.size(), -1), split_of_b(pb.size(), -1), split_of(open.size());
    for (size_t n = 0; n < open.size(); ++n) {
      const Pair& p = pairs[open[n]];
      const double ka = pa[p.a].k, kb = pb[p.b].k;
      const bool side_a = A.body && (!B.body || (std::max(ka, kb) >= 0.5 * (best.d - p.lower)
                                                     ? ka >= kb
                                                     : extent(pa[p.a]) >= extent(pb[p.b])));
      int& at = side_a ? split_of_a[p.a] : split_of_b[p.b];
      if (at < 0) {
        at = int(splits.size());
        splits.push_back({side_a, side_a ? p.a : p.b});
      }
      split_of[n] = at;
    }
    std::atomic<bool> late{false};
    compute::run_chunks(int(splits.size()), 4, [&](int begin, int end) {
      if (late || out_of_time()) { late = true; return; }  // the rest stay as they are: their bounds hold
      for (int k = begin; k < end; ++k) {
        Split& x = splits[k];
        x.n = x.side_a ? split_patch(*A.body, pa[x.patch], x.q) : split_patch(*B.body, pb[x.patch], x.q);
      }
    });
    for (Split& x : splits) {
      std::vector<Patch>& store = x.side_a ? pa : pb;
      x.first = int(store.size());
      for (int k = 0; k < x.n; ++k) store.push_back(x.q[k]);
    }
    std::vector<Pair> next;
    std::vector<char> is_open(pairs.size(), 0);
    for (int i : open) is_open[i] = 1;
    for (size_t i = 0; i < pairs.size(); ++i)
      if (!is_open[i]) next.push_back(pairs[i]);
    const size_t settled = next.size();
    std::vector<Pair> unsplit;  // not split when time ran out mid-round: their bounds stay valid
    for (size_t n = 0; n < open.size(); ++n) {
      const Pair& p = pairs[open[n]];
      const Split& x = splits[split_of[n]];
      if (x.n < 0) { unsplit.push_back(p); continue; }
      // A child starts with its parent's bound, which holds for any part of the parent.
      for (int k = 0; k < x.n; ++k) next.push_back(x.side_a ? Pair{x.first + k, p.b, p.lower} : Pair{p.a, x.first + k, p.lower});
    }
    bound_pairs(next, settled);
    next.insert(next.end(), unsplit.begin(), unsplit.end());
    pairs.swap(next);
    ++res.stats.refinements;
    if (long(pairs.size()) > refinement_cap) res.stop_reason = "pair cap in the refinement";
  }
  if (!pairs.empty() && res.stop_reason != "decided") {  // a last polish of the best pair
    auto it = std::min_element(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.lower < y.lower; });
    polish(*it);
    if (best.d - lower <= target) res.stop_reason = "tolerance met";
  }
  res.stats.t_refine = since(t0) - (res.stats.t_polish - polish_in_traversal);

  // The model's interval, widened by the approximations' allowances, and never above
  // what the left-out faces' boxes allow.
  const double left_out = left_out_floor(A, B);
  res.lower = std::min(std::max(0.0, std::min({lower, best.d, traversal_floor, settled_floor}) - allowance), left_out);
  res.upper = best.d;
  res.w1 = best.a;
  res.w2 = best.b;
  name_element(A, res.w1);
  name_element(B, res.w2);
  res.tolerance_reached = res.upper - res.lower <= res.tolerance;
  if (deciding) res.decision = res.lower >= X ? 1 : res.upper < X ? -1 : 0;
  if (traversal_floor < INFINITY && !res.tolerance_reached && traversal_reason != "decided") res.stop_reason = traversal_reason;
  if (res.tolerance_reached && res.stop_reason == "decided") res.stop_reason = "tolerance met";
  if (!res.tolerance_reached && left_out < res.upper) res.stop_reason = "faces left out";
  else if (!res.tolerance_reached && allowance > 0 && res.stop_reason == "tolerance met")
    res.stop_reason = "approximation allowance";
  res.theorem1_bound = theorem_k;
  res.theorem2_bound = std::sqrt(4 * theorem_k * res.upper + theorem_k * theorem_k);
  res.stats.t_total = since(t_start);
  return res;
}

}  // namespace

namespace {
// A query whose device fails mid-way runs again on the CPU backend, when every
// body in it was prepared for the default device (fall_back_to_cpu). The bodies
// are caches of their models: moving them to another backend changes no answer,
// hence the const_cast.
DistanceResult run_with_fallback(const Side& A, const Side& B, const DistanceRequest& request) {
  try {
    return run(A, B, request);
  } catch (const DeviceError& e) {
    for (const Side* s : {&A, &B})
      if (s->body && !fall_back_to_cpu(const_cast<Body&>(*s->body), e.what())) throw;
    return run(A, B, request);
  }
}
}  // namespace

DistanceResult distance(const Body& a, const Body& b, const DistanceRequest& request) {
  Side A, B;
  A.body = &a;
  B.body = &b;
  return run_with_fallback(A, B, request);
}

DistanceResult distance(const Vec3& point, const Body& b, const DistanceRequest& request) {
  if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z))
    throw InputError("the query point has a NaN or infinite coordinate");
  Side A, B;
  A.point = point;
  Box p;
  const double x[3] = {point.x, point.y, point.z};
  for (int k = 0; k < 3; ++k) { p.lo[k] = compute::round_down(x[k]); p.hi[k] = compute::round_up(x[k]); }
  A.point_box = {p};
  B.body = &b;
  return run_with_fallback(A, B, request);
}

}  // namespace clearance
