#include "query/traversal/hierarchy_traversal.h"

#include <algorithm>
#include <unordered_map>

#include "clearance/errors.h"
#include "query/bounds/face_pair_floors.h"
#include "query/traversal/broadphase.h"
#include "query/traversal/level_tables.h"
#include "query/traversal/traversal.h"
#include "query/traversal/voxel_pairing.h"

namespace clearance {

namespace {

using compute::MinMax;

// Beyond this many voxel pairs the voxel stage stops pruning (all face pairs go on):
// the hierarchy prunes those faster than more voxel levels would.
constexpr long kVoxelPairCap = 1 << 18;
// Continuum witnesses tried per face pair: the first few settle the pair's upper bound.
constexpr int kContinuumWitnessTries = 4;

class HierarchyTraversal final : public PairTraversal {
 public:
  HierarchyTraversal(Query& q, TraversalOutcome& out)
      : q_(q),
        out_(out),
        children_a_(q.ctx.A.children()),
        children_b_(q.ctx.B.children()),
        tables_(q, q.ctx.A.boxes(), q.ctx.B.boxes(), children_a_, children_b_) {}

  void lower_bounds(const std::vector<int>& pairs, std::vector<MinMax>& mm) override {
    q_.stats.pairs_per_level.push_back(long(pairs.size() / 2));
    tables_.box_pairs_minmax(pairs, mm);
  }

  bool can_stop(const std::vector<int>& pairs, const std::vector<MinMax>& mm) override {
    UpperBound& best = q_.best;
    best.offer_reps(pairs, &mm);
    // Boxes that touch within the target: Newton finds where the faces meet, and the
    // query stops at once (below) instead of refining down to the leaves.
    if (best.d() > q_.ctx.target) best.polish_touching(pairs, mm, q_.ctx.target);
    // The upper bound first: Newton from the best pair of real points so far, once per
    // level where that pair improved. Grid points stand a cell's size off the minimum;
    // the polished pair is at it, and the deeper levels prune against that.
    if (best.d() < polished_best_ && best.d() > q_.ctx.target) {
      best.polish_best();
      polished_best_ = best.d();
    }
    // Touching within the target: nothing below 0 to find. The level's box distances
    // bound the rest from below.
    if (best.d() <= q_.ctx.target) {
      for (const MinMax& x : mm) out_.floor = std::min(out_.floor, double(x.min));
      out_.floor = std::min(out_.floor, best.d());
      out_.leaf_pairs.clear();
      out_.stop = StopReason::tolerance_met;
      return true;
    }
    return false;
  }

  void prune(const std::vector<int>& pairs, const std::vector<MinMax>& mm, std::vector<int>& kept) override {
    tables_.below_cutoff(pairs, mm, kept);
    if (!q_.floors.any()) return;
    // Without elementary faces a face pair's floor is its nets' gap, which settles a pair
    // once `upper` comes within the target of it. A level's face pairs are among the
    // first level's, whose floors the first pass made: none settles while the largest
    // lies below that, and a level whose `upper` is the last one's settles none the last
    // one kept.
    const double target = q_.ctx.target;
    if (!q_.floors.surfaces() && !std::isnan(nets_checked_at_) &&
        (q_.best.d() == nets_checked_at_ || !(q_.floors.top() > q_.best.d() - target)))
      return;
    nets_checked_at_ = q_.best.d();
    // Pairs whose faces' continuum settles them (within the target of `upper`) leave.
    size_t n = 0;
    for (size_t i = 0; i < kept.size(); i += 2) {
      const int fa = q_.ctx.A.face_of_node(kept[i]), fb = q_.ctx.B.face_of_node(kept[i + 1]);
      const double f = q_.floors(fa, fb, q_.floor_needed());
      if (f > 0 && !(f > q_.best.d() - target) && fa >= 0 && fb >= 0 && q_.floors.elementary(fa, fb) &&
          witness_tries_[pair_key(fa, fb)]++ < kContinuumWitnessTries)
        q_.best.continuum_witness(kept[i], kept[i + 1]);
      if (f > q_.best.d() - target) {
        out_.settled = std::min(out_.settled, f);
      } else {
        kept[n++] = kept[i];
        kept[n++] = kept[i + 1];
      }
    }
    kept.resize(n);
  }

  bool is_leaf_pair(int a, int b) const override { return children_a_[4 * a] < 0 && children_b_[4 * b] < 0; }
  void on_leaf(int a, int b) override { out_.leaf_pairs.insert(out_.leaf_pairs.end(), {a, b}); }

  void children(const std::vector<int>& inner, std::vector<int>& out) override { tables_.children(inner, out); }

  bool give_up(const std::vector<int>& next, const std::vector<MinMax>& mm) override {
    const StopReason why = long(next.size() / 2) > q_.ctx.traversal_cap ? StopReason::traversal_pair_cap : q_.ctx.interrupted();
    if (why == StopReason::none) return false;
    // Dropping the frontier would drop candidates: their parents' box distances bound the
    // result from below (boxing a capped frontier of millions of pairs again cost as much
    // as the level itself: the uneven-weights face against a ball).
    out_.stop = why;
    for (const MinMax& x : mm) out_.floor = std::min(out_.floor, double(x.min));
    return true;
  }

 private:
  long pair_key(int fa, int fb) const { return face_pair_key(q_.ctx.B, fa, fb); }

  Query& q_;
  TraversalOutcome& out_;
  const std::vector<int>& children_a_;  // four per node, -1 a leaf: asked of the sides once, not per pair
  const std::vector<int>& children_b_;
  LevelTables tables_;
  double polished_best_ = INFINITY;  // best.d() after the last witness search
  std::unordered_map<long, int> witness_tries_;
  double nets_checked_at_ = NAN;  // `upper` when the floors last looked at every pair kept
};

// The root pairs (DistanceRequest::broadphase_face_pairs, voxel_face_pairs): every face
// pair for bodies of few faces, the face pairs the broadphase keeps (query/traversal/broadphase.h),
// or, for two bodies of many faces, the voxel pairing's candidates (sec. 5.4), pruned
// against the best distance of the faces' real points.
std::vector<int> root_pairs(Query& q) {
  const auto ra = q.ctx.A.roots(), rb = q.ctx.B.roots();
  if (ra.empty() || rb.empty()) throw InputError("a body has no face left inside its trims");
  const Body *a = q.ctx.A.body(), *b = q.ctx.B.body();
  const long face_pairs = long(ra.size()) * long(rb.size());
  const bool voxels = a && b && face_pairs > q.ctx.req.voxel_face_pairs;
  if (!voxels && face_pairs > q.ctx.req.broadphase_face_pairs) return broadphase_face_pairs(q);
  std::vector<int> pairs;
  for (int x : ra)
    for (int y : rb) pairs.insert(pairs.end(), {x, y});
  if (!voxels) return pairs;
  const auto tv = QueryContext::Clock::now();
  q.best.offer_reps(pairs, nullptr);
  pairs.clear();
  for (const auto& [fa, fb] : candidate_face_pairs(*a, *b, q.cutoff(), kVoxelPairCap)) {
    const int x = a->hierarchy().faces[fa].level_offset.back(), y = b->hierarchy().faces[fb].level_offset.back();
    if (!compute::box_is_empty(a->hierarchy().placed[x]) && !compute::box_is_empty(b->hierarchy().placed[y])) pairs.insert(pairs.end(), {x, y});
  }
  q.stats.t_voxels = std::chrono::duration<double>(QueryContext::Clock::now() - tv).count();
  return pairs;
}

}  // namespace

TraversalOutcome traverse_hierarchies(Query& q) {
  const StageTimer timer(q.stats);
  TraversalOutcome out;
  std::vector<int> roots = root_pairs(q);
  q.stats.candidate_face_pairs = long(roots.size() / 2);
  HierarchyTraversal t(q, out);
  traverse(t, std::move(roots));
  q.stats.t_traverse = timer.seconds() - q.stats.t_voxels;
  q.stats.leaf_pairs = long(out.leaf_pairs.size() / 2);
  return out;
}

}  // namespace clearance
