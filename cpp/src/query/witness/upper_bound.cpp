#include "query/witness/upper_bound.h"

#include <chrono>

#include "clearance/trims.h"
#include "query/bounds/continuum.h"

namespace clearance {

template <class Asked>
long UpperBound::nearest_reps(const std::vector<int>& pairs, Asked asked, double& dist) const {
  long at = -1;
  Vec3 qa, qb;
  for (size_t i = 0; i < pairs.size() / 2; ++i)
    if (asked(i, dist) && A.rep_point(pairs[2 * i], qa) && B.rep_point(pairs[2 * i + 1], qb) && norm(qa - qb) < dist) {
      dist = norm(qa - qb);
      at = long(i);
    }
  return at;
}

void UpperBound::offer_reps(const std::vector<int>& pairs, const std::vector<compute::MinMax>* mm) {
  double d_best = d_;
  // Pairs whose boxes are as far as the best already cannot beat it.
  const long at = nearest_reps(pairs, [&](size_t i, double best) { return !mm || (*mm)[i].min < best; }, d_best);
  if (at < 0) return;
  Vec3 qa, qb;
  int fa, fb;
  Vec2 sa, sb;
  A.rep(pairs[2 * at], qa, fa, sa);
  B.rep(pairs[2 * at + 1], qb, fb, sb);
  offer(d_best, A.witness(fa, sa, qa), B.witness(fb, sb, qb));
}

void UpperBound::polish_from(PolishPoint qa, PolishPoint qb) {
  // From where one started or ended, Newton would end where that one did.
  auto same = [](const PolishPoint& x, const PolishPoint& y) { return x.face == y.face && x.st.x == y.st.x && x.st.y == y.st.y; };
  for (const auto* seen : {&starts_, &ends_})
    for (const auto& [ea, eb] : *seen)
      if (same(qa, ea) && same(qb, eb)) return;
  const auto t1 = std::chrono::steady_clock::now();
  double dist;
  ++stats_.polishes;
  starts_.push_back({qa, qb});
  const bool on_faces = polish_on_faces(qa, qb, dist);
  ends_.push_back({qa, qb});
  if (on_faces && dist < d_) {
    ++stats_.polish_gains;
    offer(dist, A.witness(qa.face, qa.st, qa.point), B.witness(qb.face, qb.st, qb.point));
  }
  stats_.t_polish += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
}

void UpperBound::polish_nodes(int na, int nb) {
  Vec3 qa, qb;
  int fa, fb;
  Vec2 sa, sb;
  if (A.rep(na, qa, fa, sa) && B.rep(nb, qb, fb, sb)) polish_from({A.body(), fa, sa, qa}, {B.body(), fb, sb, qb});
}

void UpperBound::polish_touching(const std::vector<int>& pairs, const std::vector<compute::MinMax>& mm, double within) {
  double dist = INFINITY;
  const long at = nearest_reps(pairs, [&](size_t i, double) { return mm[i].min <= within; }, dist);
  if (at >= 0) polish_nodes(pairs[2 * at], pairs[2 * at + 1]);
}

void UpperBound::polish_best() { polish_from({A.body(), a_.face, a_.st, a_.point}, {B.body(), b_.face, b_.st, b_.point}); }

bool UpperBound::explored(const PolishPoint& qa, const PolishPoint& qb) const {
  auto inside = [](const PolishPoint& region, const PolishPoint& q) {
    return q.face == region.face && region.region.contains(q.st);
  };
  for (const auto* seen : {&starts_, &ends_})
    for (const auto& [ea, eb] : *seen)
      if (inside(qa, ea) && inside(qb, eb)) return true;
  return false;
}

void UpperBound::continuum_witness(int na, int nb) {
  Vec3 qa, qb;
  int fa, fb;
  Vec2 sa, sb;
  if (!A.rep(na, qa, fa, sa) || !B.rep(nb, qb, fb, sb) || fa < 0 || fb < 0) return;
  // The point of `to`'s surface straight across from `from`, polished onto its face.
  auto across = [](const Side& to, int face, Vec2 st, Vec3 q, const Vec3& from, PolishPoint& out) {
    const Body& body = *to.body();
    const Face& f = body.model().faces[face];
    PolishPoint foot{nullptr, -1, {}, {}};
    if (!nearest_on_surface(f.analytic, body.placement(), from, foot.point)) return false;
    out = {&body, face, st, q};
    polish_pair(foot, out);
    return on_face(f, body.trims().index[face], out.st);
  };
  // A's point first, then B's: the foot of a point of the wider face may lie beyond
  // the narrower one (a cone in a longer cone).
  PolishPoint p;
  if (across(B, fb, sb, qb, qa, p))
    offer(norm(qa - p.point), A.witness(fa, sa, qa), B.witness(fb, p.st, p.point));
  else if (across(A, fa, sa, qa, qb, p))
    offer(norm(qb - p.point), A.witness(fa, p.st, p.point), B.witness(fb, sb, qb));
}

}  // namespace clearance
