// Certified minimum distance between prepared bodies, or from a point to one
// (paper sec. 3.1, 5.1-5.4; docs/ARCHITECTURE.md, "A query"): lower <= true minimum <= upper,
// where upper is the distance between the two returned witness points,
// evaluated on the exact surfaces and inside their trims.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "clearance/body.h"
#include "clearance/devices.h"

namespace clearance {

struct DistanceRequest {
  double tolerance = -1;              // absolute; < 0: relative_tolerance times the size of both bodies' box
  double relative_tolerance = 1e-6;
  int max_refinements = 40;           // rounds of the certified refinement (each quarters every open pair)
  long max_pairs = 1'000'000;         // candidate pairs kept at once (memory cap)
  double memory_budget = 0;           // bytes the candidate pairs may take; > 0 lowers the pair caps to fit
  double time_limit = 0;              // seconds; > 0: stop refining after this long (the interval stays certified)
  // >= 0: a decision is wanted, not the distance: stop as soon as lower >= X - tolerance
  // (passes: at least X, or at X within the tolerance) or upper < X - tolerance (fails),
  // and drop every pair that cannot take the minimum below X - tolerance. (Near X = 0:
  // lower >= 2 tolerance passes, clear of touching; touching is the classification's.)
  double minimum_clearance = -1;
  std::function<bool()> cancelled;    // polled between levels and rounds: true stops with the interval so far
  // Above this many face pairs, the face-level broadphase (the faces' trees of boxes)
  // picks the root pairs of the hierarchy traversal; up to it, every face pair is one,
  // which costs less (two boxes of 6 faces: 36 root pairs against 49 tree pairs and 23
  // roots). 917_fusee's 62001 face pairs become about 2000 tree pairs and 73 roots.
  long broadphase_face_pairs = 1024;
  // Above this many face pairs, voxel pairing (paper sec. 5.4) picks the candidate face
  // pairs instead (1 << 20: bodies of a thousand faces each); the broadphase up to it
  // is cheaper: NIST_MBE_PMI_5's 163 x 163 faces take 8-12 ms of voxel pairing.
  long voxel_face_pairs = 1 << 20;
  // Traversal levels of fewer node pairs run on the CPU backend whatever the bodies'
  // device: a device launch costs more than they do (PoCL: 0.2-1 ms a launch; the CPU
  // backend bounds about 1e8 box pairs a second). The answers are the same (the same
  // element functions). 0: every level on the bodies' device.
  long device_min_pairs = 1 << 16;
  // Where to start looking: a face of each body (model face indices) and our parameters
  // on it, such as the last answer's witnesses for a part that moved a little (a drag,
  // clearance.sweep's neighbouring parameter). Newton runs from there before the
  // traversal, so that a near upper bound prunes from the first level. Only a start:
  // the answer is certified whatever it is. A face < 0: none.
  int seed_face_a = -1, seed_face_b = -1;
  Vec2 seed_st_a, seed_st_b;
};

struct Witness {
  int face = -1;                      // index into the body's model.faces; -1 for a query point
  int face_id = 0;                    // FaceN of the input shape; 0 for a query point
  Vec3 point;                         // global coordinates (after the placement)
  Vec2 st;                            // our NURBS parameters
  Vec2 uv;                            // the original face's parameters, as Face.valueAt(u, v) takes them
  int edge_id = 0;                    // EdgeN when the witness is a point of that edge of the face, else 0
  double t = 0;                       // its edge parameter, as Edge.valueAt(t) takes it
  int vertex_id = 0;                  // VertexN when the witness is that vertex (an end of edge_id), else 0
};

struct DistanceStats {
  std::vector<long> pairs_per_level;  // hierarchy traversal, root pairs first (paper Fig. 12)
  long leaf_pairs = 0;                // leaf pairs entering the refinement
  long candidate_face_pairs = 0;      // face pairs after the broadphase or the voxel stage
  long broadphase_pairs = 0;          // node pairs of the faces' trees bounded (prepare/face_tree.h)
  int refinements = 0;                // rounds of the refinement
  long pairs_bounded = 0;             // patch pairs whose lower bound was computed (leaf pairs and their splits)
  long polishes = 0;                  // witness searches (Newton on both faces)
  long polish_gains = 0;              // of them, those that lowered the upper bound
  double t_voxels = 0, t_traverse = 0, t_refine = 0, t_polish = 0, t_total = 0;  // seconds
  std::string device;                 // the bodies' backend, by name
  BackendKind backend = BackendKind::cpu;
};

// Why a query stopped where it did (DistanceResult::stop); describe() words it.
enum class StopReason {
  none,                     // not stopped yet (never in a returned result)
  tolerance_met,            // upper - lower <= tolerance
  decided,                  // minimum_clearance: passes or fails; the interval as it stood then
  refinement_cap,           // max_refinements rounds
  traversal_pair_cap,       // max_pairs (or the memory budget) reached in the traversal
  refinement_pair_cap,      // the same in the refinement
  time_limit,               // time_limit passed
  cancelled,                // cancelled() said so
  faces_left_out,           // faces the model could not convert bound the interval (Model::failed)
  approximation_allowance,  // the model met the tolerance, its approximated faces' allowance did not
  witness_moved,            // a witness moved onto its shape's face widened the interval (brep)
};

// "tolerance met", "decided", "refinement cap", "pair cap in the traversal", ...
const char* describe(StopReason reason);

// The answer to a minimum_clearance (DistanceRequest): passes, fails, or neither
// (no decision asked for, or the query stopped before it was made).
enum class Decision { none, passes, fails };
// "", "pass", "fail"
const char* describe(Decision decision);

struct DistanceResult {
  double lower = 0, upper = 0;        // certified: lower <= minimum distance <= upper
  Witness w1, w2;                     // |w1.point - w2.point| == upper
  double tolerance = 0;               // the absolute tolerance asked for
  bool tolerance_reached = false;     // upper - lower <= tolerance
  StopReason stop = StopReason::none;  // why it stopped; stop_reason() in words
  Decision decision = Decision::none;  // with minimum_clearance (as above)
  double theorem1_bound = 0;          // the paper's |d - d*| < K at the leaf resolution (Theorem 1)
  double theorem2_bound = 0;          // closest-point radius sqrt(4 K d + K^2) (Theorem 2)
  DistanceStats stats;

  std::string stop_reason() const { return describe(stop); }
};

// Both bodies at their current placements (set_placement). Throws InputError
// when a body has no face that survives its trims.
DistanceResult distance(const Body& a, const Body& b, const DistanceRequest& request = {});
DistanceResult distance(const Vec3& point, const Body& b, const DistanceRequest& request = {});

}  // namespace clearance
