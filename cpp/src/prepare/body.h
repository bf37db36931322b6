// The prepared body (see clearance/body.h): its parts grouped as the preparation
// makes them and the queries read them.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "clearance/body.h"
#include "compute/backend.h"
#include "model/param_rect.h"
#include "prepare/face_tree.h"
#include "prepare/leaf_disc.h"
#include "trims/trim_clip.h"

namespace clearance {

// K is kept in float, rounded to nearest: read back it is grown by this factor, past
// float's rounding and a placement's, so that it still bounds the surface.
constexpr double kFloatK = 1 + 1e-7;

// A face's hierarchy: its levels' dims, leaves first, and where each level starts.
struct FaceGrid {
  int face = 0;                             // index into model.faces
  std::vector<std::pair<int, int>> levels;  // hierarchy level dims, leaves first
  std::vector<int> level_offset;            // first node of each level
};

// The grid: each face's points evaluated once, and per cell its trim class and K.
struct BodyGrid {
  std::vector<double> points;    // grid points, body frame, 3 per point
  std::vector<float> normals;    // unit normals, 3 per point (display)
  std::vector<uint8_t> classes;  // CELL_INSIDE / OUTSIDE / BOUNDARY per cell
  std::vector<float> k;          // per cell: K_axis x, y, z, K_dist (times kFloatK when read)
  // The boundary cells' pieces inside the trims, body frame: their points, which the refit
  // boxes instead of the cells', and (CSR over cells) where each piece of a cell ends,
  // counted from the cell's first point (TrimClip::ends). Both empty without boundary cells.
  compute::CellPieces pieces;
  std::vector<int> piece_ends_first, piece_ends;
};

// The hierarchy (paper sec. 3.1): per face a 4-ary tree of boxes over its cells, in the
// body frame and as placed, with a real surface point under each node, the leaves'
// discs, and the faces' roots in a tree of their own.
struct BodyHierarchy {
  std::vector<FaceGrid> faces;      // one per face of the model, same order
  std::vector<compute::Box> nodes;  // body frame (leaves expanded by K_axis)
  std::vector<compute::Box> placed;  // after the placement (expanded by K_dist)
  // The boxes of the last refit, and its placement: a placement near it moves these
  // (prepare/moved_boxes.h) instead of refitting the cells. Empty while `placed` holds
  // them (no move since the refit): a refit copies nothing.
  std::vector<compute::Box> refit;
  compute::Motion refit_placement{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  // A grid point inside the trims under each node (index into points), or -1:
  // real surface points that give the traversal upper bounds from its first level.
  std::vector<int> node_rep;
  std::vector<CellDisc> discs;  // per cell: the cylinder that holds it (prepare/leaf_disc.h)
  FaceTree face_tree;           // the broadphase's tree over the faces' roots (prepare/face_tree.h)
};

// Voxel occupancy (paper sec. 5.4): which faces each voxel of a grid over the body holds.
struct VoxelIndex {
  compute::VoxelGrid grid{};
  std::vector<int> first;  // CSR: faces of voxel v are faces[first[v] .. first[v+1])
  std::vector<int> faces;  // indices into model.faces
};

// Per face: its trim polygon, for clipping boundary patches and on_face, and its
// trims' parameter box (s0, s1, t0, t1; face_domain).
struct BodyTrims {
  std::vector<TrimIndex> index;
  std::vector<std::array<double, 4>> domains;
};

// A face's control points' box in the body frame, in double: its surface lies in
// their hull (positive weights: prepare() checks them), trims or none. Empty for a
// face with a coordinate that is not finite (query/bounds/continuum.h, net_floor).
struct NetBox {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  bool empty() const { return !(lo[0] <= hi[0]); }
};
NetBox net_box(const Face& f);

// A prepared body: its model, the backend holding it, the layout tables, and the parts
// above, at a placement. The queries and the OCCT side read it (const Body&); the
// preparation in prepare/ alone writes it, through parts().
class Body {
 public:
  struct Parts {
    Model model;
    PrepareOptions options;
    std::shared_ptr<compute::Backend> backend;
    compute::BodyTables tables;
    BodyGrid grid;
    BodyHierarchy hierarchy;
    VoxelIndex voxels;
    BodyTrims trims;
    std::vector<NetBox> nets;  // per face
    compute::Motion placement{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    // The largest Face::allowance (approximated surfaces): a query's bounds are those of
    // the model, and the shape lies within this of it.
    double allowance = 0;
    std::unique_ptr<compute::Resident> resident;
    BodySummary summary;
  };

  const Model& model() const { return p_.model; }
  const PrepareOptions& options() const { return p_.options; }
  const std::shared_ptr<compute::Backend>& backend() const { return p_.backend; }
  const compute::BodyTables& tables() const { return p_.tables; }
  const BodyGrid& grid() const { return p_.grid; }
  const BodyHierarchy& hierarchy() const { return p_.hierarchy; }
  const VoxelIndex& voxels() const { return p_.voxels; }
  const BodyTrims& trims() const { return p_.trims; }
  const std::vector<NetBox>& nets() const { return p_.nets; }
  const compute::Motion& placement() const { return p_.placement; }
  double allowance() const { return p_.allowance; }
  const compute::Resident& resident() const { return *p_.resident; }
  const BodySummary& summary() const { return p_.summary; }

  // The preparation's door (prepare/: prepare(), set_placement, fall_back_to_cpu).
  Parts& parts() { return p_; }

 private:
  Parts p_;
};

// A cell of a face (li: its index within the face, u-major): its rectangle in our (s, t)
// and its four grid points in the body frame, in the patches' order (s0,t0), (s1,t0),
// (s0,t1), (s1,t1).
struct CellGeometry {
  ParamRect rect;
  std::array<Vec3, 4> corner;
};
inline CellGeometry cell_geometry(const Body& b, int face, int li) {
  const auto& f = b.tables().faces[face];
  const auto& L = b.tables().lines;
  const int i = li / f.nv, j = li % f.nv;
  auto grid = [&](int a, int d) {
    const double* q = b.grid().points.data() + 3 * (f.grid + (i + a) * (f.nv + 1) + j + d);
    return Vec3{q[0], q[1], q[2]};
  };
  return {{L[f.lines_u + i], L[f.lines_u + i + 1], L[f.lines_v + j], L[f.lines_v + j + 1]},
          {grid(0, 0), grid(1, 0), grid(0, 1), grid(1, 1)}};
}

// After a device fault in a query or a refit: a body prepared for the default
// device moves to the CPU backend, with a one-line notice. Its host arrays are
// complete, so only the backend's resident copy is made again; the answers stay
// those of the same element functions. False for a body whose device was asked
// for by name: that fault is the caller's to see.
bool fall_back_to_cpu(Body& body, const std::string& why);

}  // namespace clearance
