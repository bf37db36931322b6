// A compute device: every parallel primitive of the pipeline (docs/ARCHITECTURE.md, "Backends"),
// with the same inputs and outputs on the OpenCL and the CPU backend.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "clearance/devices.h"
#include "compute/body_tables.h"

namespace clearance::compute {

// A body's static arrays held where the backend computes (device memory for
// OpenCL), so that a placement change uploads 12 numbers, not the grid.
struct Resident {
  virtual ~Resident() = default;
};

// Two node sets' boxes and children tables, held where the backend computes for the
// levels of one traversal: each level then sends its pairs and reads back its answers,
// where a device would otherwise take both hierarchies anew at every level. The host
// vectors must outlive the holder and stay as they are while it lives.
struct PairTables {
  virtual ~PairTables() = default;
};

// The patches of one side of a refinement, flattened (kernels/shared/patch_bound.h):
// records, their pieces' ends and points, and the side's faces' elementary surfaces,
// placed. Patches grow round by round; a record, once appended, stays as it is.
struct PatchSet {
  std::vector<PatchRecord> records;
  std::vector<int> ends;       // absolute indices into points / 3
  std::vector<double> points;  // 3 per point
  std::vector<SurfaceRecord> surfaces;  // per face of the side's body (none for a point)
};

// Two patch sets held where the backend computes, for the rounds of one refinement: a
// call sends only what the sets gained since the last one. The sets must outlive the
// holder.
struct HeldPatches {
  virtual ~HeldPatches() = default;
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string name() const = 0;
  virtual BackendKind kind() const = 0;

  // Preparation (once per body).
  virtual void grid_points(const BodyTables& t, std::vector<double>& points, std::vector<float>& normals) = 0;
  virtual void classify_cells(const BodyTables& t, std::vector<uint8_t>& classes) = 0;
  virtual void leaf_cells(const BodyTables& t, const std::vector<double>& points, const std::vector<uint8_t>& classes,
                          std::vector<float>& k, std::vector<Box>& nodes) = 0;
  virtual void build_parents(const BodyTables& t, std::vector<Box>& nodes) = 0;
  virtual void voxel_ranges(const std::vector<Box>& boxes, const std::vector<int>& index, const VoxelGrid& grid,
                            std::vector<int>& ranges) = 0;

  // Motion: leaf boxes from the moved grid points, then the parents.
  virtual std::unique_ptr<Resident> make_resident(const BodyTables& t, const std::vector<double>& points,
                                                  const std::vector<uint8_t>& classes, const std::vector<float>& k,
                                                  const CellPieces& pieces) = 0;
  virtual void refit(const BodyTables& t, Resident& r, const Motion& m, std::vector<Box>& nodes) = 0;

  // Queries over candidate lists: pairs (a0, b0, a1, b1, ...) of nodes of held tables.
  virtual std::unique_ptr<PairTables> hold_pair_tables(const std::vector<Box>& a, const std::vector<Box>& b,
                                                       const std::vector<int>& children_a,
                                                       const std::vector<int>& children_b) = 0;
  virtual void box_pairs_minmax(const PairTables& t, const std::vector<int>& pairs, std::vector<MinMax>& out) = 0;
  virtual void expand_pairs(const PairTables& t, const std::vector<int>& pairs, std::vector<int>& out) = 0;
  virtual void point_boxes_minmax(const Box& point, const std::vector<Box>& boxes, const std::vector<int>& index,
                                  std::vector<MinMax>& out) = 0;
  // The refinement's bound (patch_pair_bound) of patch pairs (a0, b0, a1, b1, ...) of the
  // held sets, as they are now, with their face pairs' floors (one per pair).
  virtual std::unique_ptr<HeldPatches> hold_patches(const PatchSet& a, const PatchSet& b) = 0;
  virtual void patch_pair_bounds(HeldPatches& held, const std::vector<int>& pairs, const std::vector<double>& floors,
                                 const PatchPairArgs& args, std::vector<double>& out) = 0;
  virtual MinMax min_reduce(const std::vector<MinMax>& in) = 0;  // min of the mins, min of the maxes
  // Pairs whose min <= cutoff, in input order.
  virtual void compact_below(const std::vector<MinMax>& mm, const std::vector<int>& pairs, float cutoff,
                             std::vector<int>& out) = 0;
};

// The minimum of the mins and the minimum of the maxes (the host's share of min_reduce).
inline MinMax fold_min(const std::vector<MinMax>& in) {
  MinMax m{INFINITY, INFINITY};
  for (const MinMax& x : in) {
    m.min = std::fmin(m.min, x.min);
    m.max = std::fmin(m.max, x.max);
  }
  return m;
}

// The CPU backend: C++ threads over the kernels' element functions.
std::shared_ptr<Backend> make_cpu_backend();

}  // namespace clearance::compute
