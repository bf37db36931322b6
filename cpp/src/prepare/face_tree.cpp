#include "prepare/face_tree.h"

#include <algorithm>

namespace clearance {

namespace {

using compute::Box;

// The leaves in [first, last) of `order`, split in halves along their centres' longest
// axis.
void halve(std::vector<int>& order, int first, int last, const std::vector<Box>& leaf_boxes, int out[3]) {
  float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  auto centre = [&](int leaf, int k) { return 0.5f * (leaf_boxes[leaf].lo[k] + leaf_boxes[leaf].hi[k]); };
  for (int i = first; i < last; ++i)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], centre(order[i], k));
      hi[k] = std::max(hi[k], centre(order[i], k));
    }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
  const int mid = first + (last - first) / 2;
  std::nth_element(order.begin() + first, order.begin() + mid, order.begin() + last,
                   [&](int x, int y) { return centre(x, axis) < centre(y, axis); });
  out[0] = first; out[1] = mid; out[2] = last;
}

// The subtree over leaves order[first, last): its node index. Children are added first.
int build(FaceTree& t, std::vector<int>& order, int first, int last, const std::vector<Box>& leaf_boxes) {
  if (last - first == 1) return order[first];
  int kids[4], n = 0;
  if (last - first <= 4) {
    for (int i = first; i < last; ++i) kids[n++] = order[i];
  } else {
    int h[3], q0[3], q1[3];
    halve(order, first, last, leaf_boxes, h);
    halve(order, h[0], h[1], leaf_boxes, q0);
    halve(order, h[1], h[2], leaf_boxes, q1);
    for (const int* q : {q0, q1})
      for (int k = 0; k < 2; ++k)
        if (q[k + 1] > q[k]) kids[n++] = build(t, order, q[k], q[k + 1], leaf_boxes);
  }
  const int node = int(t.root.size());
  t.root.push_back(t.root[kids[0]]);
  t.children.insert(t.children.end(), {-1, -1, -1, -1});
  for (int k = 0; k < n; ++k) t.children[4 * node + k] = kids[k];
  return node;
}

}  // namespace

FaceTree build_face_tree(const std::vector<int>& roots, const std::vector<Box>& boxes) {
  FaceTree t;
  t.leaves = int(roots.size());
  t.root = roots;
  t.children.assign(4 * roots.size(), -1);
  std::vector<Box> leaf_boxes;
  for (int r : roots) leaf_boxes.push_back(boxes[r]);
  std::vector<int> order(roots.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  if (!order.empty()) build(t, order, 0, int(order.size()), leaf_boxes);
  refit_face_tree(t, boxes);
  return t;
}

void refit_face_tree(FaceTree& t, const std::vector<Box>& placed) {
  t.boxes.resize(t.root.size());
  for (int i = 0; i < t.leaves; ++i) t.boxes[i] = placed[t.root[i]];
  for (size_t n = t.leaves; n < t.root.size(); ++n) {
    Box b = compute::empty_box();
    for (int k = 0; k < 4 && t.children[4 * n + k] >= 0; ++k) b = compute::box_union(b, t.boxes[t.children[4 * n + k]]);
    t.boxes[n] = b;
  }
}

}  // namespace clearance
