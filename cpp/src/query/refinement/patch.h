// A patch: a piece of one face between four evaluated corner points, with its
// surface deviation bound K (Filip, Euclidean), in world coordinates; or a
// query point (face -1, K = 0). The certified refinement works on patch pairs.
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "clearance/vec.h"
#include "compute/backend.h"
#include "prepare/body.h"
#include "trims/trim_clip.h"

namespace clearance {

struct Patch {
  int face = -1;                 // index into the body's model.faces, -1 for a query point
  ParamRect rect;                // its piece of the face's (s, t)
  std::array<Vec3, 4> corner;    // at rect's corners, in their order, placed
  double k = 0;                  // |S - L| <= k on the patch (L: its two triangles)
  Vec3 k_axis;                   // the same per axis of the body's frame (eq. 1-3): 0 across a flat face
  const compute::Motion* frame = nullptr;  // the body's placement: its rotation gives those axes in the world
  bool inside = false;           // the whole patch lies inside the face's trims
  int corners_on_face = -1;      // bit k: corner k is on the face (inside or on an exact trim); -1 not yet known
  std::shared_ptr<const TrimClip> clip;  // a boundary patch's triangles clipped to the trims

  // Corner k's (s, t), in the corners' order.
  Vec2 corner_st(int k) const { return rect.corner(k); }
};

// Clips a boundary patch to its face's trims (sets p.clip); false when no point of
// the face lies in the patch.
bool clip_patch(const Body& body, Patch& p);

// The placed point of body b's face fi at (s, t), in body then world frame.
Vec3 placed_point(const Body& b, int fi, double s, double t);

// The patch flattened onto the end of `set` (with its corners' box grown by K), for the
// backends' certified lower bound of a patch pair (kernels/shared/patch_bound.h
// patch_pair_lower): boxes, separating axes,
// the hulls and triangles of the corners or, for a boundary patch, of its pieces inside
// the trims, less K and the trims' allowance.
void append_record(const Patch& p, compute::PatchSet& set);

// The faces' elementary surfaces of body b (none: a query point), placed, for the same.
std::vector<compute::SurfaceRecord> surface_records(const Body* b);

// A lower bound of the distance from the patch's surface to the whole elementary
// surface `s` placed by `m` (query/bounds/continuum.h triangle_floor over its pieces, less
// K and the trims' allowance); 0 when s is not a plane, cylinder or sphere. A caller
// with no use for a floor at or below `needed` saves the scan over the pieces where
// one of the patch's points already lies that near the surface (0 comes back). The
// refinement's pairs take it in their bound on the backends; this is the host's.
double patch_surface_floor(const Patch& p, const Analytic& s, const compute::Motion& m, double needed = -INFINITY);

// The four quarters of a face patch, each with K / 4 (eq. 4: K scales with the
// cell size squared); quarters culled by the trims are left out. A free edge's
// patch is halved along s only, a free vertex's is returned as it is.
// follow_deviation: a patch whose K comes mostly from one direction (an extrusion's
// profile) is halved across it only, each half with its own K (the refinement's
// split; the membership proofs, which need patches small every way, quarter).
int split_patch(const Body& body, const Patch& p, Patch out[4], bool follow_deviation = false);

}  // namespace clearance
