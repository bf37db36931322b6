#include "query/bounds/face_pair_floors.h"

#include <algorithm>

#include "query/bounds/continuum.h"

namespace clearance {

FacePairFloors::FacePairFloors(const Side& a, const Side& b, double size, double magnitude, double margin)
    : A(a),
      B(b),
      size_(size),
      magnitude_(magnitude),
      margin_(margin),
      surfaces_(a.has_analytic() && b.has_analytic()),
      any_(surfaces_ || (a.body() && b.body())) {}

bool FacePairFloors::elementary(int fa, int fb) const {
  if (fa < 0 || fb < 0) return true;  // a point's floor: its distance to the face's surface
  if (!surfaces_) return false;
  if (fa == last_a_ && fb == last_b_) return last_.elementary;
  const auto it = cache_.find(face_pair_key(B, fa, fb));
  return it != cache_.end() && it->second.elementary;
}

const NetBox& FacePairFloors::net(const Side& s, std::vector<std::optional<NetBox>>& placed, int f) {
  if (placed.empty()) placed.resize(s.body()->nets().size());
  if (!placed[f]) placed[f] = placed_net(s.body()->nets()[f], s.body()->placement());
  return *placed[f];
}

double FacePairFloors::operator()(int fa, int fb, double needed) {
  if (fa < 0 && fb < 0) return 0.0;
  if (fa < 0 || fb < 0) {  // the query point against a face: its distance to the face's surface
    const Side &s = fa < 0 ? B : A, &point = fa < 0 ? A : B;
    Vec3 p;
    int face;
    Vec2 st;
    point.rep(0, p, face, st);  // the point's one node holds the point
    return point_floor(s.body()->model().faces[fa < 0 ? fb : fa].analytic, s.body()->placement(), p) - margin_;
  }
  if (fa == last_a_ && fb == last_b_ && needed >= last_.skipped_at) return last_.value;
  const long key = face_pair_key(B, fa, fb);
  auto it = cache_.find(key);
  if (it != cache_.end() && needed >= it->second.skipped_at) {
    last_a_ = fa, last_b_ = fb, last_ = it->second;
    return it->second.value;
  }
  const Face &x = A.body()->model().faces[fa], &y = B.body()->model().faces[fb];
  const auto &ma = A.body()->placement(), &mb = B.body()->placement();
  bool skipped = false;
  const double elementary = surfaces_ ? std::max({continuum_floor(x.analytic, ma, y.analytic, mb, size_, magnitude_),
                                                   axial_floor(x, ma, y, mb, size_, magnitude_),
                                                   sphere_floor(x.analytic, ma, y.analytic, mb),
                                                   sphere_floor(y.analytic, mb, x.analytic, ma),
                                                   region_floor(x, ma, y.analytic, mb, size_, magnitude_, needed, &skipped),
                                                   region_floor(y, mb, x.analytic, ma, size_, magnitude_, needed, &skipped)})
                                       : 0.0;
  const double nets = net_floor(x, net(A, nets_a_, fa), y, net(B, nets_b_, fb));
  const double f = std::max(elementary, nets) - margin_;
  last_a_ = fa, last_b_ = fb, last_ = cache_[key] = {f, skipped ? needed : -INFINITY, elementary > nets};
  top_ = std::max(top_, f);
  return f;
}

}  // namespace clearance
