// A prepared body (paper sec. 2.2, 5.1-5.4): a Model evaluated once on a grid
// per face, with its per-cell deviation bounds K, trim classes, the 4-ary AABB
// hierarchy per face and the voxel occupancy, held by a compute backend and
// reused across queries. A placement change costs a refit only.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "clearance/model.h"

namespace clearance {

struct PrepareOptions {
  // Target of the surface deviation K per cell, relative to the model size:
  // each face's grid is refined until its bound K_dist meets it.
  double deviation_target = 1e-3;
  // Memory the prepared arrays may take; the target is relaxed (4x per step)
  // until the body fits. CLEARANCE_MEMORY_BUDGET_MB overrides the default.
  std::size_t memory_budget = std::size_t(256) << 20;
  // Largest cell across, relative to the model size: flat faces (K = 0) still
  // get leaves fine enough to prune and to cull their trims.
  double max_cell_extent = 1.0 / 16;
  int min_cells = 4;             // per direction and face, so that every face has a hierarchy to prune
  int max_cells_per_face = 1 << 18;
  int voxels = 40;               // per axis (paper sec. 5.4)
  std::string device;            // see compute/select.h; empty: CLEARANCE_DEVICE or the default
};

struct PrepareTimes {            // seconds per stage
  double plan = 0, grid = 0, classify = 0, leaves = 0, hierarchy = 0, voxels = 0, resident = 0, total = 0;
};

struct BodySummary {
  int faces = 0, cells = 0, inside_cells = 0, boundary_cells = 0, outside_cells = 0, nodes = 0;
  int grid_points = 0, occupied_voxels = 0;
  std::size_t memory_bytes = 0;
  double deviation_target = 0;   // absolute, after any relaxation for the memory budget
  double max_k_dist = 0;         // largest K_dist of a kept cell
  std::string device;
  PrepareTimes times;
};

class Body;  // defined in cpp/src/prepare/body.h

// Throws InputError for a model without convertible faces, DeviceError when the
// requested device cannot be used.
std::shared_ptr<Body> prepare(Model model, const PrepareOptions& options = {});
BodySummary summarize(const Body& body);

// What the OCCT side (cpp/src/brep/) reads of a prepared body, and all it may: its
// model, its placement, and a box that holds its faces as placed (the union of the
// placed hierarchy roots, outward-rounded and grown by K; false when it is empty).
const Model& model_of(const Body& body);
const std::array<double, 12>& placement_of(const Body& body);
bool placed_faces_box(const Body& body, Vec3& lo, Vec3& hi);
// Places the body: x' = R x + t (R row-major in m[0..8], t in m[9..11]); refits its boxes.
// The placement it already has changes nothing, so queries on one body may run
// concurrently as long as nobody moves it meanwhile.
void set_placement(Body& body, const std::array<double, 12>& motion);

}  // namespace clearance
