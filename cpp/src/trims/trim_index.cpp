#include "trims/trim_index.h"

#include "clearance/trims.h"
#include "model/even_odd.h"

namespace clearance {

std::vector<TrimSegment> trim_segments(const Face& face) {
  std::vector<TrimSegment> segs;
  for (const TrimLoop& l : face.loops)
    for (size_t i = 0; i < l.points.size(); ++i) {
      const bool exact = i < l.exact.size() && l.exact[i];
      const double deviation = i < l.deviations.size() ? std::min(l.deviations[i], l.deviation) : l.deviation;
      segs.push_back({l.points[i], l.points[(i + 1) % l.points.size()], exact ? 0.0 : deviation, exact});
    }
  return segs;
}

double distance(Vec2 p, const TrimSegment& g) {
  const double lx = g.b.x - g.a.x, ly = g.b.y - g.a.y, len2 = lx * lx + ly * ly;
  const double f = len2 > 0 ? std::clamp(((p.x - g.a.x) * lx + (p.y - g.a.y) * ly) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - g.a.x - f * lx, p.y - g.a.y - f * ly);
}

TrimIndex::TrimIndex(std::vector<TrimSegment> segments) : segs_(std::move(segments)) {
  if (segs_.empty()) return;
  double lo_s = INFINITY, hi_s = -INFINITY, lo_t = INFINITY, hi_t = -INFINITY;
  for (const TrimSegment& g : segs_) {
    lo_s = std::min({lo_s, g.a.x - g.deviation, g.b.x - g.deviation});
    hi_s = std::max({hi_s, g.a.x + g.deviation, g.b.x + g.deviation});
    lo_t = std::min({lo_t, g.a.y - g.deviation, g.b.y - g.deviation});
    hi_t = std::max({hi_t, g.a.y + g.deviation, g.b.y + g.deviation});
  }
  // About one segment per cell along a loop: n^2 cells for n^2 segments on a curve.
  constexpr int kMaxCells = 256;
  n_ = std::clamp(int(std::ceil(std::sqrt(double(segs_.size())))), 1, kMaxCells);
  s0_ = lo_s;
  t0_ = lo_t;
  scale_s_ = hi_s > lo_s ? n_ / (hi_s - lo_s) : 0.0;
  scale_t_ = hi_t > lo_t ? n_ / (hi_t - lo_t) : 0.0;
  std::vector<int> count(size_t(n_) * n_ + 1, 0);
  cell_.resize(segs_.size());
  auto range = [&](const TrimSegment& g, int& i0, int& i1, int& j0, int& j1) {
    i0 = col(std::min(g.a.x, g.b.x) - g.deviation);
    i1 = col(std::max(g.a.x, g.b.x) + g.deviation);
    j0 = row(std::min(g.a.y, g.b.y) - g.deviation);
    j1 = row(std::max(g.a.y, g.b.y) + g.deviation);
  };
  for (size_t k = 0; k < segs_.size(); ++k) {
    int i0, i1, j0, j1;
    range(segs_[k], i0, i1, j0, j1);
    cell_[k] = {short(i0), short(j0)};
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) ++count[j * n_ + i + 1];
  }
  for (size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
  first_ = count;
  items_.resize(size_t(first_.back()));
  for (size_t k = 0; k < segs_.size(); ++k) {
    int i0, i1, j0, j1;
    range(segs_[k], i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) items_[size_t(count[j * n_ + i]++)] = int(k);
  }
}

bool TrimIndex::inside(Vec2 p) const {
  if (segs_.empty()) return false;
  // A segment the ray crosses spans p.y, so it is filed in p's row, at a column at or
  // right of p's (it reaches beyond p.x).
  const int j = row(p.y), c0 = col(p.x);
  bool in = false;
  for (int i = c0; i < n_; ++i)
    for (int c = first_[j * n_ + i], e = first_[j * n_ + i + 1]; c < e; ++c) {
      const int k = items_[c];
      if (std::max(int(cell_[k].i0), c0) != i) continue;  // met already, further left
      const TrimSegment& g = segs_[k];
      if (crosses_ray(g.a, g.b, p)) in = !in;
    }
  return in;
}

const TrimSegment* TrimIndex::exact_at(Vec2 p, double eps) const {
  const TrimSegment* on = nullptr;
  each_near(p.x - eps, p.x + eps, p.y - eps, p.y + eps, [&](const TrimSegment& g) {
    if (!on && g.exact && distance(p, g) <= eps) on = &g;
  });
  return on;
}

int TrimIndex::nearest(Vec2 p) const {
  if (segs_.empty()) return -1;
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return 0;  // no nearest: any segment will do
  // Boxes about p, doubling: a segment within r of p meets the box of half-width r, so
  // once the nearest found is within r, no segment outside the box is nearer.
  const double cell = std::max(scale_s_ > 0 ? 1 / scale_s_ : 0.0, scale_t_ > 0 ? 1 / scale_t_ : 0.0);
  double r = cell > 0 ? cell : 1.0;
  for (;;) {
    int best = -1;
    double best_d = INFINITY;
    each_near(p.x - r, p.x + r, p.y - r, p.y + r, [&](const TrimSegment& g) {
      const int k = int(&g - segs_.data());
      const double d = distance(p, g);
      if (d < best_d || (d == best_d && k < best)) { best_d = d; best = k; }
    });
    const bool everything = p.x - r <= s0_ && p.y - r <= t0_ && (scale_s_ == 0 || p.x + r >= s0_ + n_ / scale_s_) &&
                            (scale_t_ == 0 || p.y + r >= t0_ + n_ / scale_t_);
    if (best >= 0 && (best_d <= r || everything)) return best;
    r *= 2;
  }
}

bool on_face(const Face& face, const TrimIndex& trims, Vec2 st) {
  if (face.loops.empty()) return true;
  return trims.inside(st) || trims.exact_at(st, on_trim_eps(face));
}

}  // namespace clearance
