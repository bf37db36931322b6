// The breadth-first traversal of two trees at once (paper sec. 3.1 and 5.4, Fig. 12),
// written once for every pair of node types (the faces' hierarchies, a query point,
// the voxel pyramids): each level's node pairs are bounded in one batch, those that
// cannot hold the minimum are dropped (stream compaction), leaf pairs are handed on,
// and the rest expand to their children pairs. A node type says how; the driver,
// traverse(), knows nothing else. Pairs are stored flat: a0, b0, a1, b1, ...
#pragma once

#include <vector>

#include "compute/backend.h"

namespace clearance {

class PairTraversal {
 public:
  virtual ~PairTraversal() = default;
  // The box distances (min, max) of one level's pairs.
  virtual void lower_bounds(const std::vector<int>& pairs, std::vector<compute::MinMax>& mm) = 0;
  // What the level's bounds give (upper bounds, a decision): true stops the traversal here.
  virtual bool can_stop(const std::vector<int>& pairs, const std::vector<compute::MinMax>& mm) = 0;
  // The pairs that can still hold the minimum, in order, into `kept`.
  virtual void prune(const std::vector<int>& pairs, const std::vector<compute::MinMax>& mm, std::vector<int>& kept) = 0;
  virtual bool is_leaf_pair(int a, int b) const = 0;
  virtual void on_leaf(int a, int b) = 0;
  // The children pairs of inner pairs (a leaf is paired with the other's children), into `out`.
  virtual void children(const std::vector<int>& inner, std::vector<int>& out) = 0;
  // Before the next level: true gives up (a pair cap, the time limit), `next` unexplored.
  // `mm`: this level's box distances, whose least bounds every pair of `next` from below
  // (a node's box holds its children's).
  virtual bool give_up(const std::vector<int>& next, const std::vector<compute::MinMax>& mm) = 0;
};

// Runs t from the root pairs until no pair is left, or t stops or gives up.
void traverse(PairTraversal& t, std::vector<int> frontier);

}  // namespace clearance
