#include "query/voxel_pairing.h"

#include <algorithm>
#include <cmath>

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
};

Box placed_cube(const Body& b, const double lo[3], const double hi[3]) {
  const auto& m = b.placement;
  Box out = compute::empty_box();
  for (int c = 0; c < 8; ++c) {
    const double p[3] = {c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1], c & 4 ? hi[2] : lo[2]};
    for (int k = 0; k < 3; ++k) {
      const double x = m[3 * k] * p[0] + m[3 * k + 1] * p[1] + m[3 * k + 2] * p[2] + m[9 + k];
      const double e = 1e-12 * (std::fabs(x) + 1);  // the motion's rounding
      out.lo[k] = std::min(out.lo[k], compute::round_down(x - e));
      out.hi[k] = std::max(out.hi[k], compute::round_up(x + e));
    }
  }
  return out;
}

Pyramid build(const Body& b) {
  Pyramid p;
  const auto& g = b.voxel_grid;
  std::array<int, 3> d{g.dims[0], g.dims[1], g.dims[2]};
  std::vector<std::vector<char>> occupied;
  occupied.emplace_back(size_t(d[0]) * d[1] * d[2]);
  for (size_t v = 0; v + 1 < b.voxel_first.size(); ++v) occupied[0][v] = b.voxel_first[v + 1] > b.voxel_first[v];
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

// The occupied children of node (level, x, y, z), or the node itself at the finest level.
void children(const Pyramid& p, int level, const std::array<int, 3>& at, std::vector<std::array<int, 4>>& out) {
  out.clear();
  if (level == 0) {
    out.push_back({0, at[0], at[1], at[2]});
    return;
  }
  const auto& d = p.dims[level - 1];
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) {
        const int x = 2 * at[0] + a, y = 2 * at[1] + b, z = 2 * at[2] + c;
        if (x < d[0] && y < d[1] && z < d[2] && !compute::box_is_empty(p.boxes[p.node(level - 1, x, y, z)]))
          out.push_back({level - 1, x, y, z});
      }
}

}  // namespace

std::vector<std::pair<int, int>> candidate_face_pairs(const Body& a, const Body& b, double upper, long max_pairs) {
  std::vector<std::pair<int, int>> all;
  for (int i = 0; i < int(a.model.faces.size()); ++i)
    for (int j = 0; j < int(b.model.faces.size()); ++j) all.push_back({i, j});
  const Pyramid pa = build(a), pb = build(b);
  struct Node {
    int level;
    std::array<int, 3> at;
  };
  std::vector<std::pair<Node, Node>> frontier{{{int(pa.dims.size()) - 1, {0, 0, 0}}, {int(pb.dims.size()) - 1, {0, 0, 0}}}};
  std::vector<std::pair<int, int>> finest;  // (voxel of a, voxel of b), level-0 linear indices
  const float cutoff = compute::round_up(upper);
  std::vector<std::array<int, 4>> ca, cb;
  while (!frontier.empty()) {
    std::vector<std::pair<Node, Node>> next;
    for (const auto& [x, y] : frontier) {
      const Box& bx = pa.boxes[pa.node(x.level, x.at[0], x.at[1], x.at[2])];
      const Box& by = pb.boxes[pb.node(y.level, y.at[0], y.at[1], y.at[2])];
      if (compute::box_is_empty(bx) || compute::box_is_empty(by)) continue;
      if (!(compute::box_box_minmax(bx, by).min <= cutoff)) continue;  // eq. 13-20
      if (x.level == 0 && y.level == 0) {
        finest.push_back({pa.node(0, x.at[0], x.at[1], x.at[2]), pb.node(0, y.at[0], y.at[1], y.at[2])});
        continue;
      }
      children(pa, x.level, x.at, ca);
      children(pb, y.level, y.at, cb);
      for (const auto& u : ca)
        for (const auto& v : cb) next.push_back({{u[0], {u[1], u[2], u[3]}}, {v[0], {v[1], v[2], v[3]}}});
    }
    if (long(next.size() + finest.size()) > max_pairs) return all;  // too many to be worth it: no pruning
    frontier.swap(next);
  }
  std::vector<std::pair<int, int>> out;
  for (const auto& [va, vb] : finest)
    for (int p = a.voxel_first[va]; p < a.voxel_first[va + 1]; ++p)
      for (int q = b.voxel_first[vb]; q < b.voxel_first[vb + 1]; ++q) out.push_back({a.voxel_faces[p], b.voxel_faces[q]});
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace clearance
