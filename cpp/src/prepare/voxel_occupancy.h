// Voxel occupancy of a body (paper sec. 5.4, Fig. 14-15): which faces each
// voxel of a grid over the body's box holds. Filled from the leaf boxes, which
// enclose the surface, so every surface point lies in a voxel listing its face.
#pragma once

#include "prepare/body.h"

namespace clearance {

VoxelIndex fill_voxels(const Body& body);

}  // namespace clearance
