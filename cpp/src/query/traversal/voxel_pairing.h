// Voxel pairing, the first stage of a body-body query (paper sec. 5.4, Fig.
// 14-15): the occupied voxels of both bodies, on a pyramid over their voxel
// grids, are paired level by level; pairs whose box distance exceeds `upper`
// drop out; the finest surviving pairs name the candidate face pairs.
#pragma once

#include <utility>
#include <vector>

#include "prepare/body.h"

namespace clearance {

// Face index pairs (into each body's model.faces), sorted and de-duplicated.
// Every face pair holding points closer than `upper` is among them. Returns
// all pairs when the voxel pairs exceed `max_pairs` (the stage then gives up, safely).
std::vector<std::pair<int, int>> candidate_face_pairs(const Body& a, const Body& b, double upper, long max_pairs);

}  // namespace clearance
