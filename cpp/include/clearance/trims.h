// Point classification against a face's trim loops, in our (s, t) space.
#pragma once

#include "clearance/model.h"

namespace clearance {

// Even-odd rule over all loops of the face: outer loop and holes alike, so the
// loops' orientation does not matter. A face without loops is its whole domain.
bool inside_trims(const Face& face, Vec2 st);

// Distance from st to the nearest trim polyline segment (infinity without loops).
double distance_to_trims(const Face& face, Vec2 st);

}  // namespace clearance
