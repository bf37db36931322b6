#include "prepare/voxel_occupancy.h"

#include <algorithm>

namespace clearance {

VoxelIndex fill_voxels(const Body& body) {
  using compute::Box;
  VoxelIndex out;
  const auto& t = body.tables();
  // Kept leaves and the face of each.
  std::vector<int> leaves, face_of_leaf;
  Box all = compute::empty_box();
  for (size_t fi = 0; fi < t.faces.size(); ++fi) {
    const auto& f = t.faces[fi];
    for (int c = 0; c < f.nu * f.nv; ++c)
      if (body.grid().classes[f.cell + c] != CELL_OUTSIDE) {
        leaves.push_back(f.node + c);
        face_of_leaf.push_back(int(fi));
        all = compute::box_union(all, body.hierarchy().nodes[f.node + c]);
      }
  }
  compute::VoxelGrid& g = out.grid;
  const int n = std::max(1, body.options().voxels);
  for (int k = 0; k < 3; ++k) {
    g.dims[k] = n;
    const float lo = compute::box_is_empty(all) ? 0.0f : all.lo[k];
    const float hi = compute::box_is_empty(all) ? 1.0f : all.hi[k];
    g.origin[k] = lo;
    g.size[k] = std::max((hi - lo) / n, std::max(1e-30f, std::fabs(lo) * 1e-6f));  // flat bodies keep a positive size
  }
  std::vector<int> ranges;
  body.backend()->voxel_ranges(body.hierarchy().nodes, leaves, g, ranges);

  // Each face's voxels as the union of its leaves' ranges: a 3D difference array
  // over the face's own box of voxels (8 corner updates per leaf, then prefix
  // sums), so a leaf covering much of the grid costs no more than a small one.
  std::vector<std::vector<int>> face_voxels(t.faces.size());
  std::vector<int> diff;
  for (size_t i = 0; i < leaves.size();) {
    const int face = face_of_leaf[i];
    size_t end = i;
    int lo[3] = {n, n, n}, hi[3] = {-1, -1, -1};
    for (; end < leaves.size() && face_of_leaf[end] == face; ++end)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], ranges[6 * end + k]);
        hi[k] = std::max(hi[k], ranges[6 * end + 3 + k]);
      }
    const int mx = hi[0] - lo[0] + 2, my = hi[1] - lo[1] + 2, mz = hi[2] - lo[2] + 2;
    diff.assign(size_t(mx) * my * mz, 0);
    auto at = [&](int x, int y, int z) -> int& { return diff[(size_t(x) * my + y) * mz + z]; };
    for (; i < end; ++i) {
      const int* r = ranges.data() + 6 * i;
      for (int c = 0; c < 8; ++c) {
        const int x = (c & 1 ? r[3] + 1 : r[0]) - lo[0], y = (c & 2 ? r[4] + 1 : r[1]) - lo[1],
                  z = (c & 4 ? r[5] + 1 : r[2]) - lo[2];
        at(x, y, z) += (__builtin_popcount(c) % 2) ? -1 : 1;
      }
    }
    for (int x = 0; x < mx - 1; ++x)
      for (int y = 0; y < my - 1; ++y)
        for (int z = 0; z < mz - 1; ++z) {
          int v = at(x, y, z);
          if (x) v += at(x - 1, y, z);
          if (y) v += at(x, y - 1, z);
          if (z) v += at(x, y, z - 1);
          if (x && y) v -= at(x - 1, y - 1, z);
          if (x && z) v -= at(x - 1, y, z - 1);
          if (y && z) v -= at(x, y - 1, z - 1);
          if (x && y && z) v += at(x - 1, y - 1, z - 1);
          at(x, y, z) = v;
          if (v > 0) face_voxels[face].push_back(((x + lo[0]) * n + y + lo[1]) * n + z + lo[2]);
        }
  }
  out.first.assign(size_t(n) * n * n + 1, 0);
  for (const auto& fv : face_voxels)
    for (int v : fv) ++out.first[v + 1];
  for (size_t v = 1; v < out.first.size(); ++v) out.first[v] += out.first[v - 1];
  out.faces.assign(out.first.back(), 0);
  std::vector<int> fill(out.first.begin(), out.first.end() - 1);
  for (size_t f = 0; f < face_voxels.size(); ++f)  // faces in order: each voxel's list comes sorted
    for (int v : face_voxels[f]) out.faces[fill[v]++] = int(f);
  return out;
}

}  // namespace clearance
