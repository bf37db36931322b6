#include "query/voxel_occupancy.h"

#include <algorithm>

namespace clearance {

void fill_voxels(Body& body) {
  using compute::Box;
  const auto& t = body.tables;
  // Kept leaves and the face of each.
  std::vector<int> leaves, face_of_leaf;
  Box all = compute::empty_box();
  for (size_t fi = 0; fi < t.faces.size(); ++fi) {
    const auto& f = t.faces[fi];
    for (int c = 0; c < f.nu * f.nv; ++c)
      if (body.classes[f.cell + c] != CELL_OUTSIDE) {
        leaves.push_back(f.node + c);
        face_of_leaf.push_back(int(fi));
        all = compute::box_union(all, body.nodes[f.node + c]);
      }
  }
  compute::VoxelGrid& g = body.voxel_grid;
  g = {};
  const int n = std::max(1, body.options.voxels);
  for (int k = 0; k < 3; ++k) {
    g.dims[k] = n;
    const float lo = compute::box_is_empty(all) ? 0.0f : all.lo[k];
    const float hi = compute::box_is_empty(all) ? 1.0f : all.hi[k];
    g.origin[k] = lo;
    g.size[k] = std::max((hi - lo) / n, std::max(1e-30f, std::fabs(lo) * 1e-6f));  // flat bodies keep a positive size
  }
  std::vector<int> ranges;
  body.backend->voxel_ranges(body.nodes, leaves, g, ranges);

  std::vector<std::pair<int, int>> hits;  // (voxel, face)
  for (size_t i = 0; i < leaves.size(); ++i) {
    const int* r = ranges.data() + 6 * i;
    for (int x = r[0]; x <= r[3]; ++x)
      for (int y = r[1]; y <= r[4]; ++y)
        for (int z = r[2]; z <= r[5]; ++z) hits.push_back({(x * n + y) * n + z, face_of_leaf[i]});
  }
  std::sort(hits.begin(), hits.end());
  hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
  body.voxel_first.assign(size_t(n) * n * n + 1, 0);
  body.voxel_faces.clear();
  for (const auto& [v, f] : hits) {
    ++body.voxel_first[v + 1];
    body.voxel_faces.push_back(f);
  }
  for (size_t v = 1; v < body.voxel_first.size(); ++v) body.voxel_first[v] += body.voxel_first[v - 1];
}

}  // namespace clearance
