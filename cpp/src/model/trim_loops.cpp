#include <cmath>
#include <limits>

#include "clearance/trims.h"
#include "model/even_odd.h"
#include "model/plane_geometry.h"

namespace clearance {

bool inside_trims(const Face& face, Vec2 p) {
  if (face.loops.empty()) return true;
  bool inside = false;
  for (const TrimLoop& loop : face.loops) {
    const auto& q = loop.points;
    for (size_t i = 0, j = q.size() - 1; i < q.size(); j = i++) {
      if (crosses_ray(q[j], q[i], p)) inside = !inside;
    }
  }
  return inside;
}


bool on_exact_trim(const Face& face, Vec2 p, double eps) {
  for (const TrimLoop& loop : face.loops) {
    const auto& q = loop.points;
    for (size_t i = 0; i < q.size(); ++i)
      if (i < loop.exact.size() && loop.exact[i] && segment_distance(p, q[i], q[(i + 1) % q.size()]) <= eps) return true;
  }
  return false;
}

double distance_to_trims(const Face& face, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (const TrimLoop& loop : face.loops) {
    const auto& q = loop.points;
    for (size_t i = 0, j = q.size() - 1; i < q.size(); j = i++) {
      const double dx = q[i].x - q[j].x, dy = q[i].y - q[j].y;
      const double len2 = dx * dx + dy * dy;
      double f = len2 > 0 ? ((p.x - q[j].x) * dx + (p.y - q[j].y) * dy) / len2 : 0.0;
      f = std::fmin(1.0, std::fmax(0.0, f));
      best = std::fmin(best, std::hypot(p.x - q[j].x - f * dx, p.y - q[j].y - f * dy));
    }
  }
  return best;
}

}  // namespace clearance
