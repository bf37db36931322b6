#include "prepare/body_layout.h"

#include <algorithm>
#include <cmath>

#include "clearance/trims.h"

namespace clearance {

using compute::FaceTable;
using compute::LevelLink;

void lay_out_body(const Model& model, const std::vector<GridPlan>& plans, compute::BodyTables& t,
                  std::vector<FaceGrid>& grids) {
  t = {};
  grids.clear();
  for (size_t fi = 0; fi < model.faces.size(); ++fi) {
    const Face& face = model.faces[fi];
    const NurbsSurface& s = face.surface;
    const GridPlan& plan = plans[fi];
    FaceTable f{};
    f.degree_u = s.degree_u; f.degree_v = s.degree_v; f.count_u = s.count_u; f.count_v = s.count_v;
    f.knots_u = int(t.knots.size());
    t.knots.insert(t.knots.end(), s.knots_u.begin(), s.knots_u.end());
    f.knots_v = int(t.knots.size());
    t.knots.insert(t.knots.end(), s.knots_v.begin(), s.knots_v.end());
    f.poles = int(t.poles.size() / 4);
    double reach = 0;  // largest control point coordinate: the scale of the evaluation's rounding
    for (const Vec4& P : s.poles) {
      t.poles.insert(t.poles.end(), {P.x, P.y, P.z, P.w});
      reach = std::max({reach, std::fabs(P.x / P.w), std::fabs(P.y / P.w), std::fabs(P.z / P.w)});
    }
    f.eval_margin = compute::round_up(64 * (s.degree_u + s.degree_v + 2) * 1.2e-16 * reach);
    f.nu = int(plan.us.size()) - 1;
    f.nv = int(plan.vs.size()) - 1;
    f.lines_u = int(t.lines.size());
    t.lines.insert(t.lines.end(), plan.us.begin(), plan.us.end());
    f.lines_v = int(t.lines.size());
    t.lines.insert(t.lines.end(), plan.vs.begin(), plan.vs.end());
    f.span_lines_u = int(t.lines.size());
    t.lines.insert(t.lines.end(), plan.span_us.begin(), plan.span_us.end());
    f.span_lines_v = int(t.lines.size());
    t.lines.insert(t.lines.end(), plan.span_vs.begin(), plan.span_vs.end());
    f.span_nu = int(plan.span_us.size()) - 1;
    f.span_nv = int(plan.span_vs.size()) - 1;
    f.spans = int(t.span_bounds.size() / SPAN_STRIDE);
    for (const SpanBounds& b : plan.spans) {
      const double v[SPAN_STRIDE] = {b.axis_uu.x, b.axis_uu.y, b.axis_uu.z, b.axis_uv.x, b.axis_uv.y, b.axis_uv.z,
                                     b.axis_vv.x, b.axis_vv.y, b.axis_vv.z, b.norm_uu, b.norm_uv, b.norm_vv};
      for (double x : v) t.span_bounds.push_back(std::isfinite(x) ? compute::round_up(x) : INFINITY);
    }
    // Trim loops as segments, each loop closed.
    f.segs = int(t.segs.size() / 4);
    double band = 0;
    for (const TrimLoop& l : face.loops) {
      band = std::max(band, l.deviation);
      for (size_t i = 0, j = l.points.size() - 1; i < l.points.size(); j = i++)
        t.segs.insert(t.segs.end(), {l.points[j].x, l.points[j].y, l.points[i].x, l.points[i].y});
    }
    f.nsegs = int(t.segs.size() / 4) - f.segs;
    f.has_trims = face.loops.empty() ? 0 : 1;
    // Round the band up, plus a hair for the segment test's own rounding.
    const double scale = std::max(std::fabs(s.u_max()) + std::fabs(s.u_min()), std::fabs(s.v_max()) + std::fabs(s.v_min()));
    f.trim_band = compute::round_up(band + 1e-12 * scale);

    f.grid = t.npoints;
    t.npoints += (f.nu + 1) * (f.nv + 1);
    f.cell = t.ncells;
    t.ncells += f.nu * f.nv;
    f.node = t.nnodes;
    FaceGrid g;
    g.face = int(fi);
    int nu = f.nu, nv = f.nv;
    for (;;) {
      g.levels.push_back({nu, nv});
      g.level_offset.push_back(t.nnodes);
      t.nnodes += nu * nv;
      if (nu == 1 && nv == 1) break;
      nu = (nu + 1) / 2;
      nv = (nv + 1) / 2;
    }
    for (size_t L = 0; L + 1 < g.levels.size(); ++L) {
      if (t.links.size() <= L) { t.links.emplace_back(); t.parent_first.push_back({0}); }
      t.links[L].push_back({g.level_offset[L], g.levels[L].first, g.levels[L].second, g.level_offset[L + 1],
                            g.levels[L + 1].first, g.levels[L + 1].second});
      t.parent_first[L].push_back(t.parent_first[L].back() + g.levels[L + 1].first * g.levels[L + 1].second);
    }
    t.faces.push_back(f);
    t.grid_first.push_back(f.grid);
    t.cell_first.push_back(f.cell);
    grids.push_back(std::move(g));
  }
}

std::vector<int> node_children(const compute::BodyTables& t, const std::vector<FaceGrid>& grids,
                               const std::vector<uint8_t>& classes) {
  std::vector<int> children(4 * size_t(t.nnodes), -1);
  std::vector<char> full(t.nnodes, 0);  // node holds at least one kept leaf
  for (size_t fi = 0; fi < grids.size(); ++fi) {
    const FaceGrid& g = grids[fi];
    const FaceTable& f = t.faces[fi];
    for (int c = 0; c < f.nu * f.nv; ++c) full[f.node + c] = classes[f.cell + c] != CELL_OUTSIDE;
    for (size_t L = 1; L < g.levels.size(); ++L) {
      const auto [cnu, cnv] = g.levels[L - 1];
      const auto [pnu, pnv] = g.levels[L];
      for (int i = 0; i < pnu; ++i)
        for (int j = 0; j < pnv; ++j) {
          const int parent = g.level_offset[L] + i * pnv + j;
          int n = 0;
          for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b) {
              const int ci = 2 * i + a, cj = 2 * j + b;
              if (ci >= cnu || cj >= cnv) continue;
              const int child = g.level_offset[L - 1] + ci * cnv + cj;
              if (full[child]) children[4 * size_t(parent) + n++] = child;
            }
          full[parent] = n > 0;
        }
    }
  }
  return children;
}

std::vector<int> node_representatives(const Model& model, const compute::BodyTables& t,
                                      const std::vector<FaceGrid>& grids, const std::vector<uint8_t>& classes) {
  std::vector<int> rep(t.nnodes, -1);
  for (size_t fi = 0; fi < grids.size(); ++fi) {
    const FaceTable& f = t.faces[fi];
    const FaceGrid& g = grids[fi];
    for (int i = 0; i < f.nu; ++i)
      for (int j = 0; j < f.nv; ++j) {
        const int c = f.cell + i * f.nv + j;
        if (classes[c] == CELL_OUTSIDE) continue;
        for (int k = 0; k < 4 && rep[f.node + i * f.nv + j] < 0; ++k) {
          const int ci = i + k / 2, cj = j + k % 2;
          const Vec2 st{t.lines[f.lines_u + ci], t.lines[f.lines_v + cj]};
          if (classes[c] == CELL_INSIDE || inside_trims(model.faces[fi], st))
            rep[f.node + i * f.nv + j] = f.grid + ci * (f.nv + 1) + cj;
        }
      }
    for (size_t L = 1; L < g.levels.size(); ++L)
      for (int n = g.level_offset[L]; n < g.level_offset[L] + g.levels[L].first * g.levels[L].second; ++n)
        for (int k = 0; k < 4 && rep[n] < 0; ++k)
          if (t.children[4 * size_t(n) + k] >= 0) rep[n] = rep[t.children[4 * size_t(n) + k]];
  }
  return rep;
}

}  // namespace clearance
