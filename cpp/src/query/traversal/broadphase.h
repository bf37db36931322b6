// The face-level broadphase: both sides' face trees (prepare/face_tree.h) traversed
// breadth-first (query/traversal/traversal.h) down to the pairs of faces whose boxes can hold
// the minimum, the upper bound lowered on the way by the faces' real points. Its
// face pairs are the hierarchy traversal's root pairs (query/traversal/hierarchy_traversal.h).
#pragma once

#include <vector>

#include "query/query.h"

namespace clearance {

// The face root pairs, flat: a0, b0, a1, b1, ... Counts q.stats.broadphase_pairs.
std::vector<int> broadphase_face_pairs(Query& q);

}  // namespace clearance
