// Both sides' boxes and children tables for the levels of one traversal, held on each
// backend a level runs on (Query::level_backend: the host for small levels, the bodies'
// device for large ones), each at the first level that runs there: a device takes the
// hierarchies once per traversal, not once per level.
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
    compute::Backend& be = q_.level_backend(pairs.size() / 2);
    be.box_pairs_minmax(on(be), pairs, out);
  }
  void expand_pairs(const std::vector<int>& pairs, std::vector<int>& out) {
    compute::Backend& be = q_.level_backend(pairs.size() / 2);
    be.expand_pairs(on(be), pairs, out);
  }

 private:
  const compute::PairTables& on(compute::Backend& be) {
    std::unique_ptr<compute::PairTables>& held = &be == q_.host.get() ? host_ : device_;
    if (!held) held = be.hold_pair_tables(a_, b_, ca_, cb_);
    return *held;
  }

  const Query& q_;
  const std::vector<compute::Box>&a_, &b_;
  const std::vector<int>&ca_, &cb_;
  std::unique_ptr<compute::PairTables> host_, device_;
};

}  // namespace clearance
