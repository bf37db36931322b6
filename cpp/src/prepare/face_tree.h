// The face-level broadphase's hierarchy: a 4-ary tree of boxes over one side's faces,
// whose leaves are the faces' hierarchy roots. The traversal's first level would pair
// every face with every face (62001 box pairs for two 249-face solids, bounded before
// any upper bound can prune them); pairing these trees first hands it only the face
// pairs that can hold the minimum. Built once from the body-frame boxes at preparation;
// its boxes are the unions of the placed roots', refit at every placement.
#pragma once

#include <vector>

#include "compute/kernel_types.h"

namespace clearance {

struct FaceTree {
  // Nodes [0, leaves) are the leaves, one per face root; parents follow their children.
  int leaves = 0;
  std::vector<int> children;        // 4 per node: -1 padded, all -1 for a leaf
  std::vector<int> root;            // per node: a hierarchy node under it (a leaf's face root), for its real point
  std::vector<compute::Box> boxes;  // placed
  int top() const { return int(root.size()) - 1; }
};

// The tree over these hierarchy roots (non-empty boxes), split at the median of the
// boxes' centres along the longest axis, twice per level. Empty for no roots.
FaceTree build_face_tree(const std::vector<int>& roots, const std::vector<compute::Box>& boxes);

// Its boxes from the hierarchy's placed boxes: leaves copied, parents the unions.
void refit_face_tree(FaceTree& tree, const std::vector<compute::Box>& placed);

}  // namespace clearance
