// Both sides' boxes and children tables for the levels of one traversal, held on each
// backend a level runs on (Query::backend_for: the host for small levels, the bodies'
// device for large ones), each at the first level that runs there: a device takes the
// hierarchies once per traversal, not once per level. A level's three steps, on the
// backend its size picks: box distances, the pairs below the cutoff, their children.
#pragma once

#include <memory>
#include <vector>

#include "query/query.h"

namespace clearance {

class LevelTables {
 public:
  // The vectors must outlive the tables and stay as they are while they live.
  LevelTables(const Query& q, const std::vector<compute::Box>& a, const std::vector<compute::Box>& b,
              const std::vector<int>& children_a, const std::vector<int>& children_b)
      : q_(q), a_(a), b_(b), ca_(children_a), cb_(children_b) {}

  void box_pairs_minmax(const std::vector<int>& pairs, std::vector<compute::MinMax>& out) {
    compute::Backend& be = q_.ctx.backend_for(pairs.size() / 2);
    be.box_pairs_minmax(on(be), pairs, out);
  }
  // Pairs whose box distance is at most the query's cutoff, in order.
  void below_cutoff(const std::vector<int>& pairs, const std::vector<compute::MinMax>& mm, std::vector<int>& kept) {
    q_.ctx.backend_for(pairs.size() / 2).compact_below(mm, pairs, compute::round_up(q_.cutoff()), kept);
  }
  // The children pairs of inner pairs (PairTraversal::children).
  void children(const std::vector<int>& inner, std::vector<int>& out) {
    compute::Backend& be = q_.ctx.backend_for(inner.size() / 2);
    be.expand_pairs(on(be), inner, expanded_);
    out.clear();
    for (size_t i = 0; i < expanded_.size(); i += 2)
      if (expanded_[i] >= 0) out.insert(out.end(), {expanded_[i], expanded_[i + 1]});
  }

 private:
  const compute::PairTables& on(compute::Backend& be) {
    std::unique_ptr<compute::PairTables>& held = &be == q_.ctx.host.get() ? host_ : device_;
    if (!held) held = be.hold_pair_tables(a_, b_, ca_, cb_);
    return *held;
  }

  const Query& q_;
  const std::vector<compute::Box>&a_, &b_;
  const std::vector<int>&ca_, &cb_;
  std::unique_ptr<compute::PairTables> host_, device_;
  std::vector<int> expanded_;  // 16 slots per inner pair, -1 where unused
};

}  // namespace clearance
