// Flattens a model and its grid plans into the body's arrays (BodyTables):
// one FaceTable per face, offsets into shared buffers, and the hierarchy's
// mip-map layout (levels per face, links between levels).
#pragma once

#include <vector>

#include "prepare/body.h"
#include "prepare/grid_plan.h"

namespace clearance {

void lay_out_body(const Model& model, const std::vector<GridPlan>& plans, compute::BodyTables& t,
                  std::vector<FaceGrid>& grids);

// children[4n..4n+3] of every node: its non-empty children (empty: all leaves culled).
std::vector<int> node_children(const compute::BodyTables& t, const std::vector<FaceGrid>& grids,
                               const std::vector<uint8_t>& classes);

// node_rep of every node: for a leaf, a corner of its cell inside the face's trims
// (any corner of an inside cell, a tested corner of a boundary cell); for a parent,
// its first child's. -1 where the subtree has none.
std::vector<int> node_representatives(const Model& model, const compute::BodyTables& t,
                                      const std::vector<FaceGrid>& grids, const std::vector<uint8_t>& classes);

}  // namespace clearance
