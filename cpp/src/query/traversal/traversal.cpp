#include "query/traversal/traversal.h"

namespace clearance {

void traverse(PairTraversal& t, std::vector<int> frontier) {
  std::vector<compute::MinMax> mm;
  std::vector<int> kept, inner, next;
  while (!frontier.empty()) {
    t.lower_bounds(frontier, mm);
    if (t.can_stop(frontier, mm)) return;
    t.prune(frontier, mm, kept);
    inner.clear();
    for (size_t i = 0; i < kept.size(); i += 2) {
      if (t.is_leaf_pair(kept[i], kept[i + 1])) {
        t.on_leaf(kept[i], kept[i + 1]);
      } else {
        inner.push_back(kept[i]);
        inner.push_back(kept[i + 1]);
      }
    }
    if (inner.empty()) return;
    t.children(inner, next);
    if (t.give_up(next, mm)) return;
    frontier.swap(next);
  }
}

}  // namespace clearance
