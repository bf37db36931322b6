#include "query/traversal/voxel_pairing.h"

#include <algorithm>
#include <cmath>

#include "compute/motion.h"
#include "query/traversal/traversal.h"

namespace clearance {

namespace {

using compute::Box;

// A body's voxel pyramid: level 0 is its voxel grid, each level above halves
// every axis (rounding up), up to one voxel. Boxes are placed (world frame).
struct Pyramid {
  std::vector<std::array<int, 3>> dims;
  std::vector<int> offset;   // first node of each level
  std::vector<Box> boxes;    // empty where the voxel holds no face
  int finest_span = 1;

  int node(int level, int x, int y, int z) const {
    const auto& d = dims[level];
    return offset[level] + (x * d[1] + y) * d[2] + z;
  }
  int top() const { return offset.back(); }  // the one voxel of the coarsest level
  int level_of(int n) const { return int(std::upper_bound(offset.begin(), offset.end(), n) - offset.begin()) - 1; }
  // The occupied children of node n, or n itself at the finest level.
  void children(int n, std::vector<int>& out) const {
    out.clear();
    const int level = level_of(n);
    if (level == 0) {
      out.push_back(n);
      return;
    }
    const auto& d = dims[level], &dc = dims[level - 1];
    const int i = n - offset[level], at[3] = {i / (d[1] * d[2]), i / d[2] % d[1], i % d[2]};
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        for (int c = 0; c < 2; ++c) {
          const int x = 2 * at[0] + a, y = 2 * at[1] + b, z = 2 * at[2] + c;
          if (x < dc[0] && y < dc[1] && z < dc[2] && !compute::box_is_empty(boxes[node(level - 1, x, y, z)]))
            out.push_back(node(level - 1, x, y, z));
        }
  }
};

Box placed_cube(const Body& b, const double lo[3], const double hi[3]) {
  return placed_box(b.placement(), {lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]},
                    [](double x) { return 1e-12 * (std::fabs(x) + 1); });  // the motion's rounding
}

Pyramid build(const Body& b) {
  Pyramid p;
  const auto& g = b.voxels().grid;
  std::array<int, 3> d{g.dims[0], g.dims[1], g.dims[2]};
  std::vector<std::vector<char>> occupied;
  occupied.emplace_back(size_t(d[0]) * d[1] * d[2]);
  for (size_t v = 0; v + 1 < b.voxels().first.size(); ++v) occupied[0][v] = b.voxels().first[v + 1] > b.voxels().first[v];
  int span = 1, total = 0;
  for (;;) {
    p.dims.push_back(d);
    p.offset.push_back(total);
    total += d[0] * d[1] * d[2];
    if (d[0] == 1 && d[1] == 1 && d[2] == 1) break;
    const std::array<int, 3> up{(d[0] + 1) / 2, (d[1] + 1) / 2, (d[2] + 1) / 2};
    std::vector<char> occ(size_t(up[0]) * up[1] * up[2], 0);
    for (int x = 0; x < d[0]; ++x)
      for (int y = 0; y < d[1]; ++y)
        for (int z = 0; z < d[2]; ++z)
          if (occupied.back()[(size_t(x) * d[1] + y) * d[2] + z]) occ[(size_t(x / 2) * up[1] + y / 2) * up[2] + z / 2] = 1;
    occupied.push_back(std::move(occ));
    d = up;
  }
  p.boxes.assign(total, compute::empty_box());
  for (size_t L = 0; L < p.dims.size(); ++L, span *= 2) {
    const auto& dl = p.dims[L];
    for (int x = 0; x < dl[0]; ++x)
      for (int y = 0; y < dl[1]; ++y)
        for (int z = 0; z < dl[2]; ++z) {
          if (!occupied[L][(size_t(x) * dl[1] + y) * dl[2] + z]) continue;
          double lo[3], hi[3];
          const int idx[3] = {x, y, z};
          for (int k = 0; k < 3; ++k) {
            lo[k] = g.origin[k] + double(g.size[k]) * idx[k] * span;
            hi[k] = g.origin[k] + double(g.size[k]) * std::min((idx[k] + 1) * span, g.dims[k]);
            // The occupancy rounds in float with a slack of VOXEL_SLACK voxel: grow by more.
            const double grow = 1e-3 * g.size[k] + 1e-6 * (std::fabs(lo[k]) + std::fabs(hi[k]));
            lo[k] -= grow;
            hi[k] += grow;
          }
          p.boxes[p.node(int(L), x, y, z)] = placed_cube(b, lo, hi);
        }
  }
  return p;
}

// The voxel pyramids as a node type of the traversal: a node is its index in the
// pyramid's boxes; a finest voxel is a leaf, paired as itself with the other's children.
class VoxelTraversal final : public PairTraversal {
 public:
  VoxelTraversal(const Pyramid& a, const Pyramid& b, double upper, long max_pairs)
      : pa_(a), pb_(b), cutoff_(compute::round_up(upper)), max_pairs_(max_pairs) {}

  std::vector<std::pair<int, int>> finest;  // (voxel of a, voxel of b), level-0 linear indices
  bool gave_up = false;

  void lower_bounds(const std::vector<int>& pairs, std::vector<compute::MinMax>& mm) override {
    mm.resize(pairs.size() / 2);
    for (size_t i = 0; i < mm.size(); ++i) {
      const Box &x = pa_.boxes[pairs[2 * i]], &y = pb_.boxes[pairs[2 * i + 1]];
      mm[i] = compute::box_is_empty(x) || compute::box_is_empty(y) ? compute::MinMax{INFINITY, INFINITY}
                                                                   : compute::box_box_minmax(x, y);  // eq. 13-20
    }
  }
  bool can_stop(const std::vector<int>&, const std::vector<compute::MinMax>&) override { return false; }
  void prune(const std::vector<int>& pairs, const std::vector<compute::MinMax>& mm, std::vector<int>& kept) override {
    kept.clear();
    for (size_t i = 0; i < mm.size(); ++i)  // an empty voxel holds no face, whatever the cutoff
      if (mm[i].min <= cutoff_ && !compute::box_is_empty(pa_.boxes[pairs[2 * i]]) &&
          !compute::box_is_empty(pb_.boxes[pairs[2 * i + 1]]))
        kept.insert(kept.end(), {pairs[2 * i], pairs[2 * i + 1]});
  }
  bool is_leaf_pair(int a, int b) const override { return pa_.level_of(a) == 0 && pb_.level_of(b) == 0; }
  void on_leaf(int a, int b) override { finest.push_back({a, b}); }
  void children(const std::vector<int>& inner, std::vector<int>& out) override {
    out.clear();
    std::vector<int> ca, cb;
    for (size_t i = 0; i < inner.size(); i += 2) {
      pa_.children(inner[i], ca);
      pb_.children(inner[i + 1], cb);
      for (int u : ca)
        for (int v : cb) out.insert(out.end(), {u, v});
    }
  }
  bool give_up(const std::vector<int>& next, const std::vector<compute::MinMax>&) override {  // too many to be worth it: no pruning
    return gave_up = long(next.size() / 2 + finest.size()) > max_pairs_;
  }

 private:
  const Pyramid &pa_, &pb_;
  float cutoff_;
  long max_pairs_;
};

}  // namespace

std::vector<std::pair<int, int>> candidate_face_pairs(const Body& a, const Body& b, double upper, long max_pairs) {
  std::vector<std::pair<int, int>> all;
  for (int i = 0; i < int(a.model().faces.size()); ++i)
    for (int j = 0; j < int(b.model().faces.size()); ++j) all.push_back({i, j});
  const Pyramid pa = build(a), pb = build(b);
  VoxelTraversal t(pa, pb, upper, max_pairs);
  traverse(t, {pa.top(), pb.top()});
  if (t.gave_up || long(t.finest.size()) > max_pairs) return all;
  std::vector<std::pair<int, int>> out;
  for (const auto& [va, vb] : t.finest)
    for (int p = a.voxels().first[va]; p < a.voxels().first[va + 1]; ++p)
      for (int q = b.voxels().first[vb]; q < b.voxels().first[vb + 1]; ++q) out.push_back({a.voxels().faces[p], b.voxels().faces[q]});
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace clearance
