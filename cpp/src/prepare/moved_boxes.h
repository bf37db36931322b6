// A placement near the last refit's moves that refit's boxes instead of refitting every
// cell: a part dragged along (a translation, a small turn) pays a few flops per node,
// not a cell's corners placed and grown.
#pragma once

#include <vector>

#include "compute/body_tables.h"
#include "compute/kernel_types.h"

namespace clearance {

// Whether the turn from `from` to `to` is small enough that moved boxes stay tight:
// every entry of R_to R_from^T within kNearTurn of the identity's (a pure translation
// moves them exactly, to rounding).
bool near_placement(const compute::Motion& from, const compute::Motion& to);

// The boxes that hold, at placement `to`, what `boxes` hold at `from`: the relative
// motion x -> D x + e (D = R_to R_from^T) takes a box of centre c and half-extents h
// into the box of centre D c + e and half-extents |D| h, grown by the computation's
// rounding and rounded outward to floats. Empty boxes stay empty, an infinite
// coordinate spans its axis. Each node moves on its own (no parents rebuilt: a moved
// parent still holds its moved children's surface).
void move_boxes(const std::vector<compute::Box>& boxes, const compute::Motion& from, const compute::Motion& to,
                std::vector<compute::Box>& out);

}  // namespace clearance
