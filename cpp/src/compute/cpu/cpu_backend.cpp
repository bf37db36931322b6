// The CPU backend: each primitive is a parallel loop over the element function
// its OpenCL kernel calls (cpp/kernels/shared/), so both compute the same thing.
#include <cmath>

#include "compute/backend.h"
#include "compute/cpu/parallel.h"

namespace clearance::compute {

namespace {

struct CpuResident : Resident {
  const std::vector<double>* points;
  const std::vector<uint8_t>* classes;
  const std::vector<float>* k;
  const CellPieces* pieces;
};

class CpuBackend : public Backend {
 public:
  std::string name() const override { return "CPU backend"; }
  BackendKind kind() const override { return BackendKind::cpu; }

  void grid_points(const BodyTables& t, std::vector<double>& points, std::vector<float>& normals) override {
    points.assign(3 * size_t(t.npoints), 0.0);
    normals.assign(3 * size_t(t.npoints), 0.0f);
    parallel_for(t.npoints, [&](int g) {
      grid_point_at(t.faces.data(), int(t.faces.size()), t.grid_first.data(), t.knots.data(), t.poles.data(),
                    t.lines.data(), points.data(), normals.data(), g);
    });
  }

  void classify_cells(const BodyTables& t, std::vector<uint8_t>& classes) override {
    classes.assign(t.ncells, 0);
    parallel_for(t.ncells, [&](int c) {
      classes[c] = uint8_t(classify_cell_at(t.faces.data(), int(t.faces.size()), t.cell_first.data(), t.lines.data(),
                                            t.segs.data(), c));
    });
  }

  void leaf_cells(const BodyTables& t, const std::vector<double>& points, const std::vector<uint8_t>& classes,
                  std::vector<float>& k, std::vector<Box>& nodes) override {
    k.assign(4 * size_t(t.ncells), 0.0f);
    nodes.assign(t.nnodes, empty_box());
    parallel_for(t.ncells, [&](int c) {
      leaf_cell_at(t.faces.data(), int(t.faces.size()), t.cell_first.data(), t.lines.data(), t.span_bounds.data(),
                   points.data(), classes.data(), k.data(), nodes.data(), c);
    });
  }

  void build_parents(const BodyTables& t, std::vector<Box>& nodes) override {
    for (size_t L = 0; L < t.links.size(); ++L) {
      const auto& first = t.parent_first[L];
      parallel_for(first.back(), [&](int g) {
        build_parent_at(t.links[L].data(), int(t.links[L].size()), first.data(), nodes.data(), g);
      });
    }
  }

  void voxel_ranges(const std::vector<Box>& boxes, const std::vector<int>& index, const VoxelGrid& grid,
                    std::vector<int>& ranges) override {
    ranges.assign(6 * index.size(), 0);
    parallel_for(int(index.size()), [&](int i) { voxel_range_of(boxes[index[i]], grid, ranges.data() + 6 * i); });
  }

  std::unique_ptr<Resident> make_resident(const BodyTables&, const std::vector<double>& points,
                                          const std::vector<uint8_t>& classes, const std::vector<float>& k,
                                          const CellPieces& pieces) override {
    auto r = std::make_unique<CpuResident>();
    r->points = &points;
    r->classes = &classes;
    r->k = &k;
    r->pieces = &pieces;
    return r;
  }

  void refit(const BodyTables& t, Resident& res, const Motion& m, std::vector<Box>& nodes) override {
    auto& r = static_cast<CpuResident&>(res);
    nodes.resize(t.nnodes);
    const CellPieces& p = *r.pieces;
    const int has_pieces = !p.first.empty();
    parallel_for(t.ncells, [&](int c) {
      refit_cell_at(t.faces.data(), int(t.faces.size()), t.cell_first.data(), r.points->data(), r.classes->data(),
                    r.k->data(), p.first.data(), p.points.data(), p.grow.data(), has_pieces, m.data(), nodes.data(), c);
    });
    build_parents(t, nodes);
  }

  // The host's tables are the caller's vectors themselves.
  struct HostPairTables : PairTables {
    const std::vector<Box> *a, *b;
    const std::vector<int> *ca, *cb;
  };

  std::unique_ptr<PairTables> hold_pair_tables(const std::vector<Box>& a, const std::vector<Box>& b,
                                               const std::vector<int>& ca, const std::vector<int>& cb) override {
    auto t = std::make_unique<HostPairTables>();
    t->a = &a; t->b = &b; t->ca = &ca; t->cb = &cb;
    return t;
  }

  void box_pairs_minmax(const PairTables& held, const std::vector<int>& pairs, std::vector<MinMax>& out) override {
    const auto& t = static_cast<const HostPairTables&>(held);
    const Box *a = t.a->data(), *b = t.b->data();
    const int n = int(pairs.size() / 2);
    out.resize(n);
    parallel_for(n, [&](int i) { out[i] = box_box_minmax(a[pairs[2 * i]], b[pairs[2 * i + 1]]); });
  }

  void expand_pairs(const PairTables& held, const std::vector<int>& pairs, std::vector<int>& out) override {
    const auto& t = static_cast<const HostPairTables&>(held);
    const int n = int(pairs.size() / 2);
    out.resize(32 * size_t(n));
    parallel_for(n, [&](int i) { expand_pair_at(t.ca->data(), t.cb->data(), pairs.data(), out.data(), i); });
  }

  void point_boxes_minmax(const Box& point, const std::vector<Box>& boxes, const std::vector<int>& index,
                          std::vector<MinMax>& out) override {
    out.resize(index.size());
    parallel_for(int(index.size()), [&](int i) { out[i] = point_box_minmax(point, boxes[index[i]]); });
  }


  struct HostPatches : HeldPatches {
    const PatchSet *a, *b;
  };

  std::unique_ptr<HeldPatches> hold_patches(const PatchSet& a, const PatchSet& b) override {
    auto t = std::make_unique<HostPatches>();
    t->a = &a; t->b = &b;
    return t;
  }

  // A pair's bound takes 0.3-10 us: small chunks keep both threads busy on a round of a
  // few hundred pairs.
  void patch_pair_bounds(HeldPatches& held, const std::vector<int>& pairs, const std::vector<double>& floors,
                         const PatchPairArgs& args, std::vector<double>& out) override {
    const auto& t = static_cast<const HostPatches&>(held);
    const PatchSet &a = *t.a, &b = *t.b;
    const int n = int(pairs.size() / 2);
    out.resize(n);
    parallel_for(
        n,
        [&](int i) {
          patch_pair_bound_at(a.records.data(), a.ends.data(), a.points.data(), a.surfaces.data(), b.records.data(),
                              b.ends.data(), b.points.data(), b.surfaces.data(), pairs.data(), floors.data(), &args,
                              out.data(), i);
        },
        8);
  }

  MinMax min_reduce(const std::vector<MinMax>& in) override { return fold_min(in); }

  void compact_below(const std::vector<MinMax>& mm, const std::vector<int>& pairs, float cutoff,
                     std::vector<int>& out) override {
    out.clear();
    for (size_t i = 0; i < mm.size(); ++i)
      if (mm[i].min <= cutoff) {
        out.push_back(pairs[2 * i]);
        out.push_back(pairs[2 * i + 1]);
      }
  }
};

}  // namespace

std::shared_ptr<Backend> make_cpu_backend() { return std::make_shared<CpuBackend>(); }

}  // namespace clearance::compute
