// A face's trim polygon as segments, filed in a uniform grid over their box: what
// lies near a patch, and on which side of the trims a point is, read from the few
// cells there instead of from every segment (a face carries hundreds to thousands
// of them, and the refinement asks for each patch it splits and each corner).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "clearance/model.h"
#include "clearance/vec.h"

namespace clearance {

// One segment of a face's trim polygon, with the polyline's deviation from the
// exact pcurve (0 on an exact one: a straight pcurve, every point of it the edge's).
struct TrimSegment {
  Vec2 a, b;
  double deviation;
  bool exact;
};

// The face's trim polygon as segments, loop after loop.
std::vector<TrimSegment> trim_segments(const Face& face);

// Distance from p to segment g in (s, t).
double distance(Vec2 p, const TrimSegment& g);

class TrimIndex {
 public:
  TrimIndex() = default;
  explicit TrimIndex(std::vector<TrimSegment> segments);

  const std::vector<TrimSegment>& segments() const { return segs_; }

  // Even-odd rule along the ray from p towards +s, with inside_trims' crossings and
  // half-open rule, so both answer alike. False without segments.
  bool inside(Vec2 p) const;

  // A segment on its exact pcurve within eps of p (see on_exact_trim), or null.
  const TrimSegment* exact_at(Vec2 p, double eps) const;

  // The index of the segment nearest to p in (s, t) (the lowest index among equals);
  // -1 without segments.
  int nearest(Vec2 p) const;

  // f(const TrimSegment&) once for each segment whose box, grown by its deviation,
  // meets [lo_s, hi_s] x [lo_t, hi_t].
  template <class F>
  void each_near(double lo_s, double hi_s, double lo_t, double hi_t, F&& f) const {
    if (segs_.empty()) return;
    const int i0 = col(lo_s), i1 = col(hi_s), j0 = row(lo_t), j1 = row(hi_t);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        for (int c = first_[j * n_ + i], e = first_[j * n_ + i + 1]; c < e; ++c) {
          const int k = items_[c];
          // A segment in several cells: met at the first of them inside the query's range.
          if (std::max(int(cell_[k].i0), i0) != i || std::max(int(cell_[k].j0), j0) != j) continue;
          const TrimSegment& g = segs_[k];
          if (std::max(g.a.x, g.b.x) >= lo_s - g.deviation && std::min(g.a.x, g.b.x) <= hi_s + g.deviation &&
              std::max(g.a.y, g.b.y) >= lo_t - g.deviation && std::min(g.a.y, g.b.y) <= hi_t + g.deviation)
            f(g);
        }
  }

 private:
  // Cells: floor of the scaled coordinate, clamped; monotone in the coordinate, so a
  // segment spanning a coordinate has a cell range that holds that coordinate's cell.
  int col(double s) const { return std::clamp(int(std::floor(std::clamp((s - s0_) * scale_s_, -1.0, double(n_)))), 0, n_ - 1); }
  int row(double t) const { return std::clamp(int(std::floor(std::clamp((t - t0_) * scale_t_, -1.0, double(n_)))), 0, n_ - 1); }

  struct Cells {
    short i0, j0;  // a segment's first cell column and row
  };
  std::vector<TrimSegment> segs_;
  std::vector<Cells> cell_;
  int n_ = 1;                 // n_ x n_ cells
  double s0_ = 0, t0_ = 0, scale_s_ = 0, scale_t_ = 0;
  std::vector<int> first_;    // CSR: cell (i, j) holds items_[first_[j n + i] .. first_[j n + i + 1])
  std::vector<int> items_;    // segment indices
};

// On the face: inside its trims, or on an exact part of their boundary (on_face in
// clearance/trims.h, read from the index).
bool on_face(const Face& face, const TrimIndex& trims, Vec2 st);

}  // namespace clearance
