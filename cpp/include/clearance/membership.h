// Point membership and the pair's class decided from the certified model, without
// OCCT (docs/ARCHITECTURE.md, "Classification in the core"): is a point inside the
// solid a body bounds, and do two bodies touch, interfere or contain one another.
#pragma once

#include "clearance/body.h"
#include "clearance/distance.h"
#include "clearance/verdict.h"

namespace clearance {

enum class Membership { outside, inside, undetermined };

// Where `point` (global coordinates) lies against the closed surface the body's faces
// make at its placement. Ray parity with certified crossings: along a ray the signed
// count of each trimmed patch's crossings is its projected boundary's winding number
// about the ray, which holds for the exact surface whenever the ray stays farther
// than K from that boundary (a degree argument; patches are quartered until it
// does). Exits count +1 and entries -1, so the sum is 1 inside and 0 outside. Two
// rays in different directions must agree; a ray that runs within reach of an edge,
// a left-out element or the point's own surface, or whose sum is neither 0 nor 1,
// is dropped for the next. `undetermined` after `max_rays` without two agreeing.
// Meaningful only for a body whose every face bounds a solid (the caller knows).
// `agreeing`: how many rays must agree (1: a screening answer, not a proof).
Membership membership(const Body& body, const Vec3& point, int max_rays = 6, int agreeing = 2);

// The same vote, taken further in steps: a screening answer first (run(3, 1)), then
// the proof (run(6, 2)) from the rays already cast, not from the first ray again.
class MembershipVote {
 public:
  // `floor` > 0: no answer is wanted for a point that near the surface (the caller
  // needs it farther): a ray may be dropped as soon as the point lies within the floor
  // of a patch, instead of quartering it down to where it can tell.
  MembershipVote(const Body& body, const Vec3& point, double floor = 0) : body_(body), point_(point), floor_(floor) {}
  // Casts rays until `agreeing` of all cast so far agree, `max_rays` have been cast in
  // all, or two disagree; the answer then (undetermined unless they agree).
  Membership run(int max_rays, int agreeing);

 private:
  const Body& body_;
  Vec3 point_;
  double floor_;
  int cast_ = 0, votes_ = 0, agreed_ = -1;
  bool split_ = false;  // certified counts that differ: not a closed surface
};

// What the core decided of a pair, from its certified distance `r` (lower <= r.tolerance:
// touching; otherwise apart). `status` is undetermined where the core has no proof.
struct ContactProof {
  ContactStatus status = ContactStatus::undetermined;
  // interference: a point inside both, farther than `depth` from both boundaries
  // (certified: `depth` is the smaller of its two distances' lower bounds).
  Vec3 point;
  double depth = 0;
  int membership_tests = 0;  // the work it took
};

// `solid_a`, `solid_b`: every face of that body bounds a solid (membership means
// something). Touching solids: contact where a plane separates them to the tolerance
// (the witnesses' tangent planes are tried: a part resting on another's face);
// interference where a point lies inside both (membership) and farther than the
// tolerance from both boundaries (certified point distances), searched for along the
// inward normals at the witnesses. Containment, apart: a point of a face of one
// inside the other (no boundary crosses, so one point per face decides). Apart with
// no face inside: clear. Touching without either proof (a pin in its hole) comes
// back undetermined: no contact proof for that yet.
ContactProof decide_contact(const Body& a, bool solid_a, const Body& b, bool solid_b, const DistanceResult& r);

// How deep two interfering solids go into each other, as a designer reads it: the
// translation depth along a direction u, the least s >= 0 such that a moved by s u
// (and by any more) no longer interferes with b. Certified: [lower, upper] holds it.
// `lower` is a distance s at which the core proved interference (decide_contact), so
// the least s lies beyond it; `upper` is one from which a moved by every further
// distance stays apart from b: the certified distance d at s keeps them apart over
// [s, s + d), stepped until their boxes part, and no surface crossing means no part
// inside the other either. Bisection between the two, to the request's tolerance.
struct Depth {
  double lower = 0, upper = 0;
  Vec3 direction;                 // unit
  bool interferes = false;        // false: not proven to interfere where it stands (lower = upper = 0)
  bool tolerance_reached = false;  // upper - lower <= tolerance
  double tolerance = 0;
  int queries = 0;                 // distance queries it took
};

// A zero `direction`: the axis direction (+-x, +-y, +-z) along which the two bodies'
// boxes part soonest. Moves a private copy of a's model (prepared once), never `a`:
// bodies shared by other queries stay where they are.
Depth translation_depth(const Body& a, bool solid_a, const Body& b, bool solid_b, const DistanceRequest& request,
                        Vec3 direction = {0, 0, 0});

}  // namespace clearance
