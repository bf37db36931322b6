#include "query/bounds/face_pair_floors.h"

#include <algorithm>

#include "query/bounds/continuum.h"

namespace clearance {

FacePairFloors::FacePairFloors(const Side& a, const Side& b, double size, double magnitude, double margin)
    : A(a), B(b), size_(size), magnitude_(magnitude), margin_(margin), any_(a.has_analytic() && b.has_analytic()) {}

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
  const long key = face_pair_key(B, fa, fb);
  auto it = cache_.find(key);
  if (it != cache_.end() && needed >= it->second.skipped_at) return it->second.value;
  const Face &x = A.body()->model().faces[fa], &y = B.body()->model().faces[fb];
  const auto &ma = A.body()->placement(), &mb = B.body()->placement();
  bool skipped = false;
  const double f = std::max({continuum_floor(x.analytic, ma, y.analytic, mb, size_, magnitude_),
                             axial_floor(x, ma, y, mb, size_, magnitude_),
                             region_floor(x, ma, y.analytic, mb, size_, magnitude_, needed, &skipped),
                             region_floor(y, mb, x.analytic, ma, size_, magnitude_, needed, &skipped)}) - margin_;
  cache_[key] = {f, skipped ? needed : -INFINITY};
  return f;
}

}  // namespace clearance
