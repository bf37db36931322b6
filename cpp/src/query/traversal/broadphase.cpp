#include "query/traversal/broadphase.h"

#include "query/traversal/level_tables.h"
#include "query/traversal/traversal.h"

namespace clearance {

namespace {

using compute::MinMax;

class FaceBroadphase final : public PairTraversal {
 public:
  FaceBroadphase(Query& q, std::vector<int>& out)
      : q_(q), a_(q.ctx.A.face_tree()), b_(q.ctx.B.face_tree()), out_(out), tables_(q, a_.boxes, b_.boxes, a_.children, b_.children) {}

  void lower_bounds(const std::vector<int>& pairs, std::vector<MinMax>& mm) override {
    q_.stats.broadphase_pairs += long(pairs.size() / 2);
    tables_.box_pairs_minmax(pairs, mm);
  }

  // The real points of a face under each pair: the upper bound that prunes the next level.
  bool can_stop(const std::vector<int>& pairs, const std::vector<MinMax>& mm) override {
    reps_.resize(pairs.size());
    for (size_t i = 0; i < pairs.size(); i += 2) {
      reps_[i] = a_.root[pairs[i]];
      reps_[i + 1] = b_.root[pairs[i + 1]];
    }
    q_.best.offer_reps(reps_, &mm);
    return false;
  }

  void prune(const std::vector<int>& pairs, const std::vector<MinMax>& mm, std::vector<int>& kept) override {
    tables_.below_cutoff(pairs, mm, kept);
  }

  bool is_leaf_pair(int a, int b) const override { return a < a_.leaves && b < b_.leaves; }
  void on_leaf(int a, int b) override { out_.insert(out_.end(), {a_.root[a], b_.root[b]}); }

  void children(const std::vector<int>& inner, std::vector<int>& out) override { tables_.children(inner, out); }

  // Never more pairs than every face with every face, the hierarchy's roots without it.
  bool give_up(const std::vector<int>&, const std::vector<compute::MinMax>&) override { return false; }

 private:
  Query& q_;
  const FaceTree &a_, &b_;
  std::vector<int>& out_;
  LevelTables tables_;
  std::vector<int> reps_;
};

}  // namespace

std::vector<int> broadphase_face_pairs(Query& q) {
  std::vector<int> out;
  if (q.ctx.A.face_tree().root.empty() || q.ctx.B.face_tree().root.empty()) return out;
  FaceBroadphase t(q, out);
  traverse(t, {q.ctx.A.face_tree().top(), q.ctx.B.face_tree().top()});
  return out;
}

}  // namespace clearance
