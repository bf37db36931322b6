// The first stage of a query (paper sec. 3.1, 5.4): voxel pairing for bodies of many
// faces, then the breadth-first traversal of both sides' hierarchies (query/traversal/traversal.h)
// from the candidate face pairs down to the leaf pairs the refinement bounds. Each
// level's real points offer upper bounds, and the nearest pair is polished (Newton)
// so that the deeper levels prune against a pair at the minimum.
#pragma once

#include <vector>

#include "query/query.h"

namespace clearance {

struct TraversalOutcome {
  std::vector<int> leaf_pairs;         // node pairs, flat: a0, b0, a1, b1, ...
  double floor = INFINITY;             // lower bound of the pairs the traversal stopped on or gave up
  double settled = INFINITY;           // least bound of the node pairs their continuum settled
  StopReason stop = StopReason::none;  // why it stopped before the leaves, if it did
};

// Fills q.stats' traversal counters and times.
TraversalOutcome traverse_hierarchies(Query& q);

}  // namespace clearance
