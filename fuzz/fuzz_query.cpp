// Fuzz target: model -> prepare -> query on random NURBS data and random
// placements. Two small NURBS faces (degrees 1-3, 2-6 poles each way, any
// coordinates, weights and trim polygon the bytes say; or a free edge or vertex,
// a surface collapsed along t or to a point) are prepared on the CPU
// backend and measured at a random rigid placement. Bytes past those make them
// adversarial (adversarial()): knot ranges scaled by up to 1e5, a trim spike
// narrower than any cell, the pair 1e6 from the origin; inputs that end before
// them, as the older corpus does, stay what they were. Bad data must end in an
// InputError; a result must be certified: 0 <= lower <= upper, the witnesses
// |w1 - w2| = upper, and no pair of surface samples closer than lower.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "clearance/distance.h"
#include "clearance/errors.h"
#include "clearance/trims.h"
#include "prepare/body.h"

#include "bytes.h"

using namespace clearance;

namespace {


Face random_face(Bytes& in, int id) {
  Face f;
  f.id = id;
  NurbsSurface& s = f.surface;
  s.degree_u = 1 + in.byte() % 3;
  s.degree_v = 1 + in.byte() % 3;
  s.count_u = s.degree_u + 1 + in.byte() % 3;
  s.count_v = s.degree_v + 1 + in.byte() % 3;
  for (auto [deg, cnt, knots] : {std::tuple{s.degree_u, s.count_u, &s.knots_u}, std::tuple{s.degree_v, s.count_v, &s.knots_v}}) {
    for (int i = 0; i <= deg; ++i) knots->push_back(0);
    double k = 0;
    for (int i = 0; i < cnt - deg - 1; ++i) knots->push_back(k = std::min(1.0, k + 0.05 + in.unit()));
    for (int i = 0; i <= deg; ++i) knots->push_back(std::max(1.0, k + 0.05));
    std::sort(knots->begin(), knots->end());
  }
  for (int i = 0; i < s.count_u * s.count_v; ++i) {
    const double w = in.byte() % 4 ? 1.0 : in.weight();
    s.rational = s.rational || w != 1.0;
    s.poles.push_back({in.coord() * w, in.coord() * w, in.coord() * w, w});
  }
  f.surface_type = "BSpline";
  const uint8_t kind = in.byte() % 8;
  if (kind < 2) {  // a free edge (S(s, t) = C(s)) or a free vertex (S = P): brep/free_elements.h
    for (int i = 0; i < s.count_u; ++i)
      for (int j = 0; j < s.count_v; ++j) s.poles[size_t(i) * s.count_v + j] = kind ? s.pole(i, 0) : s.pole(0, 0);
    (kind ? f.free_edge : f.free_vertex) = id;
    f.id = 0;
    return f;
  }
  if (in.byte() % 2) {  // a trim polygon inside the parameter domain
    TrimLoop l;
    l.outer = true;
    const int n = 3 + in.byte() % 6;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n, r = 0.1 + 0.4 * in.unit();
      l.points.push_back({s.u_min() + (s.u_max() - s.u_min()) * (0.5 + r * std::cos(a)),
                          s.v_min() + (s.v_max() - s.v_min()) * (0.5 + r * std::sin(a))});
    }
    l.exact.assign(l.points.size(), 1);
    f.loops.push_back(l);
  }
  return f;
}

// Scales the face's knots along one direction (with its trims), and pulls one trim
// vertex out into a spike of any narrowness. A missing byte (0) changes nothing.
void adversarial(Bytes& in, Face& f) {
  NurbsSurface& s = f.surface;
  const double su = std::pow(10.0, in.byte() % 6), sv = std::pow(10.0, in.byte() % 6);
  for (double& x : s.knots_u) x *= su;
  for (double& x : s.knots_v) x *= sv;
  for (TrimLoop& l : f.loops)
    for (Vec2& p : l.points) p = {p.x * su, p.y * sv};
  if (in.byte() % 2 == 1 && !f.loops.empty()) {
    TrimLoop& l = f.loops[0];
    const size_t i = in.byte() % l.points.size();
    const Vec2 a = l.points[i], b = l.points[(i + 1) % l.points.size()];
    const double w = std::pow(10.0, -2 - in.byte() % 8);  // the spike's base, a fraction of the side
    const Vec2 tip{s.u_min() + (s.u_max() - s.u_min()) * in.unit(), s.v_min() + (s.v_max() - s.v_min()) * in.unit()};
    const Vec2 m{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)}, d{b.x - a.x, b.y - a.y};
    const std::vector<Vec2> spike{{m.x - w * d.x, m.y - w * d.y}, tip, {m.x + w * d.x, m.y + w * d.y}};
    l.points.insert(l.points.begin() + long(i) + 1, spike.begin(), spike.end());
    l.exact.assign(l.points.size(), 1);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes in{data, size};
  Model a, b;
  a.faces.push_back(random_face(in, 1));
  b.faces.push_back(random_face(in, 1));
  a.face_count = b.face_count = 1;
  a.size = b.size = 40;
  const double ax = in.unit() * 2 * M_PI, az = in.unit() * 2 * M_PI;
  const double ca = std::cos(ax), sa = std::sin(ax), cz = std::cos(az), sz = std::sin(az);
  // R = Rz * Rx, then a translation.
  const double tx = in.coord(), ty = in.coord(), tz = in.coord();
  adversarial(in, a.faces[0]);
  adversarial(in, b.faces[0]);
  const double far = in.byte() % 4 == 3 ? 1e6 : 0;  // both moved far from the origin
  const std::array<double, 12> m{cz, -sz * ca, sz * sa, sz, cz * ca, -cz * sa, 0, sa, ca, far + tx, far + ty, far + tz};
  const std::array<double, 12> ma{1, 0, 0, 0, 1, 0, 0, 0, 1, far, far, far};
  PrepareOptions o;
  o.device = "cpu";
  try {
    auto A = prepare(a, o);
    auto B = prepare(b, o);
    set_placement(*A, ma);
    set_placement(*B, m);
    DistanceRequest req;
    req.max_pairs = 4000;  // the cap path is fuzzed too, and inputs stay cheap
    req.relative_tolerance = 1e-4;
    const DistanceResult r = distance(*A, *B, req);
    const double slack = 1e-9 * (1 + r.upper) + 1e-12 * far;
    if (!(r.lower >= 0 && r.lower <= r.upper + slack)) std::abort();
    if (std::fabs(norm(r.w1.point - r.w2.point) - r.upper) > slack) std::abort();
    // Samples inside the trims: none closer than the certified lower bound.
    auto sample = [](const Face& f, const std::array<double, 12>* mm, int i, int j, Vec3& out) {
      const NurbsSurface& s = f.surface;
      const Vec2 st{s.u_min() + (s.u_max() - s.u_min()) * i / 8.0, s.v_min() + (s.v_max() - s.v_min()) * j / 8.0};
      if (!on_face(f, st)) return false;
      const Vec3 p = evaluate(s, st.x, st.y);
      out = mm ? Vec3{(*mm)[0] * p.x + (*mm)[1] * p.y + (*mm)[2] * p.z + (*mm)[9],
                      (*mm)[3] * p.x + (*mm)[4] * p.y + (*mm)[5] * p.z + (*mm)[10],
                      (*mm)[6] * p.x + (*mm)[7] * p.y + (*mm)[8] * p.z + (*mm)[11]}
               : p;
      return std::isfinite(out.x) && std::isfinite(out.y) && std::isfinite(out.z);
    };
    for (int i = 0; i <= 8; ++i)
      for (int j = 0; j <= 8; ++j) {
        Vec3 p;
        if (!sample(A->model().faces[0], &ma, i, j, p)) continue;
        for (int k = 0; k <= 8; ++k)
          for (int l = 0; l <= 8; ++l) {
            Vec3 q;
            if (sample(B->model().faces[0], &m, k, l, q) && norm(p - q) < r.lower - slack) std::abort();
          }
      }
  } catch (const InputError&) {
    // bad data, said so
  }
  return 0;
}
