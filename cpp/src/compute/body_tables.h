// The plain arrays a body's primitives read: faces flattened into one set of
// buffers with per-face offsets (FaceTable), so that one launch covers the body.
#pragma once

#include <array>
#include <vector>

#include "compute/kernel_types.h"

namespace clearance::compute {

using Motion = std::array<double, 12>;  // x' = R x + t: R row-major, then t

// The pieces of the boundary cells inside their faces' trims (trims/trim_clip.h), in the
// body frame: a refit boxes them, grown by K and their radius, instead of the whole
// cell, so that the traversal drops what only the cell's part outside the trims
// brought near. Cell c's points are points[3 first[c] .. 3 first[c + 1]); none: the
// cell's corners stand (an inside cell, or pieces not known).
struct CellPieces {
  std::vector<int> first;      // ncells + 1 (empty: no cell has pieces)
  std::vector<double> points;  // 3 per point
  std::vector<float> grow;     // per cell: the pieces' radius, rounded up
};

struct BodyTables {
  std::vector<FaceTable> faces;
  std::vector<int> grid_first, cell_first;  // per face: FaceTable::grid and ::cell, for the binary search
  std::vector<double> knots, poles, lines, segs;
  std::vector<float> span_bounds;           // SPAN_STRIDE floats per span
  int npoints = 0, ncells = 0, nnodes = 0;
  // links[L]: every face's step from hierarchy level L to L + 1; parent_first the prefix of parents.
  std::vector<std::vector<LevelLink>> links;
  std::vector<std::vector<int>> parent_first;
  std::vector<int> children;                // 4 per node: non-empty children, -1 padded
};

}  // namespace clearance::compute
