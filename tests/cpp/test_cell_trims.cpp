// Trims, zero violations: no point of a face's domain lies in a cell marked
// outside. The domain is decided by OCCT (BRepClass_FaceClassifier and
// BRepTopAdaptor_FClass2d agreeing) and by our trim polygons.
#include <BRepClass_FaceClassifier.hxx>
#include <BRepTools.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>

#include <algorithm>
#include <memory>

#include "clearance/trims.h"
#include "trims/trim_clip.h"
#include "query/bounds/triangle_distance.h"
#include "compute_util.h"

namespace clearance::test {

namespace {

constexpr int kSamples = 400;

// The cell holding (s, t), or -1 outside the face's grid.
int cell_at(const Body& b, int fi, double s, double t) {
  const auto& f = b.tables().faces[fi];
  const double* us = b.tables().lines.data() + f.lines_u;
  const double* vs = b.tables().lines.data() + f.lines_v;
  if (s < us[0] || s > us[f.nu] || t < vs[0] || t > vs[f.nv]) return -1;
  const int i = std::min(int(std::upper_bound(us, us + f.nu + 1, s) - us) - 1, f.nu - 1);
  const int j = std::min(int(std::upper_bound(vs, vs + f.nv + 1, t) - vs) - 1, f.nv - 1);
  return f.cell + i * f.nv + j;
}

struct Counts {
  int inside_points = 0, violations = 0, off_grid = 0;  // cell classes against OCCT
  int clip_points = 0, clip_misses = 0;                 // clipped boundary cells against the surface
};

// A shape prepared once for both checks, with OCCT's faces and their second classifier.
struct Checked {
  std::string name;
  TopoDS_Shape shape;
  std::shared_ptr<Body> body;
  TopTools_IndexedMapOfShape faces;
  std::vector<std::unique_ptr<BRepTopAdaptor_FClass2d>> second;  // per model face

  Checked(std::string n, const TopoDS_Shape& s) : name(std::move(n)), shape(s) {
    body = prepare_on(brep::model_from_shape(shape), "cpu");
    TopExp::MapShapes(shape, TopAbs_FACE, faces);
    for (const Face& f : body->model().faces) second.push_back(std::make_unique<BRepTopAdaptor_FClass2d>(occ(f), 1e-9));
  }
  TopoDS_Face occ(const Face& f) const { return TopoDS::Face(faces(f.id)); }
  // Inside face fi by OCCT: both classifiers agree (one alone is wrong on wing_fuselage Face2).
  bool occt_inside(size_t fi, const gp_Pnt2d& uv) const {
    return BRepClass_FaceClassifier(occ(body->model().faces[fi]), uv, 1e-9).State() == TopAbs_IN &&
           second[fi]->Perform(uv) == TopAbs_IN;
  }
};

// No point inside a face (ours or OCCT's) lies in a cell marked outside.
void check_classes(const Checked& m, Counts& n) {
  std::mt19937 rng(77);
  for (size_t fi = 0; fi < m.body->model().faces.size(); ++fi) {
    const Face& face = m.body->model().faces[fi];
    double u0, u1, v0, v1;
    BRepTools::UVBounds(m.occ(face), u0, u1, v0, v1);
    std::uniform_real_distribution<double> ru(u0, u1), rv(v0, v1);
    for (int k = 0; k < kSamples; ++k) {
      const gp_Pnt2d uv(ru(rng), rv(rng));
      const Vec2 st = face.param_map.from_original({uv.X(), uv.Y()});
      if (!inside_trims(face, st) && !m.occt_inside(fi, uv)) continue;
      ++n.inside_points;
      const int c = cell_at(*m.body, int(fi), st.x, st.y);
      if (c < 0) {
        if (++n.off_grid <= 3) ADD_FAILURE() << m.name << " Face" << face.id << ": inside point off the grid";
      } else if (m.body->grid().classes[c] == CELL_OUTSIDE) {
        if (++n.violations <= 3) ADD_FAILURE() << m.name << " Face" << face.id << ": inside point in an outside cell";
      }
    }
  }
}

// Boundary cells: every surface point inside the face (by OCCT) lies within
// K + radius of the cell's triangles clipped to the trims.
void check_clips(const Checked& m, Counts& n) {
  const Body& body = *m.body;
  std::mt19937 rng(5);
  for (size_t fi = 0; fi < body.model().faces.size(); ++fi) {
    const Face& face = body.model().faces[fi];
    const auto& f = body.tables().faces[fi];
    const double* us = body.tables().lines.data() + f.lines_u;
    const double* vs = body.tables().lines.data() + f.lines_v;
    int tried = 0;
    for (int c = 0; c < f.nu * f.nv && tried < 24; ++c) {
      if (body.grid().classes[f.cell + c] != CELL_BOUNDARY) continue;
      ++tried;
      const int i = c / f.nv, j = c % f.nv;
      auto grid = [&](int a, int b) {
        const double* q = body.grid().points.data() + 3 * (f.grid + (i + a) * (f.nv + 1) + j + b);
        return Vec3{q[0], q[1], q[2]};
      };
      const TrimClip clip = clip_to_trims(body.trims().index[fi], {us[i], us[i + 1], vs[j], vs[j + 1]},
                                          {grid(0, 0), grid(1, 0), grid(0, 1), grid(1, 1)});
      const double k = body.grid().k[4 * (f.cell + c) + 3];
      std::uniform_real_distribution<double> rs(us[i], us[i + 1]), rt(vs[j], vs[j + 1]);
      for (int s = 0; s < 40; ++s) {
        const Vec2 st{rs(rng), rt(rng)};
        const Vec2 uv = face.param_map.to_original(st);
        if (!m.occt_inside(fi, gp_Pnt2d(uv.x, uv.y))) continue;
        ++n.clip_points;
        const Vec3 x = evaluate(face.surface, st.x, st.y);
        double d = INFINITY;
        clip.each_triangle([&](const Vec3* t) { d = std::min(d, point_triangle_distance(x, t[0], t[1], t[2])); });
        if (d > k + clip.radius + 1e-9 * body.model().size && ++n.clip_misses <= 3)
          ADD_FAILURE() << m.name << " Face" << face.id << ": inside point " << d << " from the clipped cell (K " << k
                        << ", radius " << clip.radius << ") at (" << st.x << ", " << st.y << ") in cell [" << us[i] << ", "
                        << us[i + 1] << "] x [" << vs[j] << ", " << vs[j + 1] << "]";
      }
    }
  }
}

// The generated shapes and the bundled models, each prepared once.
std::vector<std::unique_ptr<Checked>> generated_and_bundled() {
  std::vector<std::unique_ptr<Checked>> out;
  for (const NamedShape& s : generated_shapes()) out.push_back(std::make_unique<Checked>(s.name, s.shape));
  for (const std::string& p : bundled_model_files()) out.push_back(std::make_unique<Checked>(p, brep::read_shape_file(p)));
  return out;
}

}  // namespace

TEST(CellTrims, ClippedCellsHoldTheTrimmedSurface) {
  Counts n;
  for (const auto& m : generated_and_bundled()) check_clips(*m, n);
  EXPECT_GT(n.clip_points, 2000);
  EXPECT_EQ(n.clip_misses, 0);
}

TEST(CellTrims, GeneratedAndBundledModels) {
  Counts n;
  for (const auto& m : generated_and_bundled()) check_classes(*m, n);
  EXPECT_GT(n.inside_points, 10000);
  EXPECT_EQ(n.violations, 0);
  EXPECT_EQ(n.off_grid, 0);
}

TEST(CellTrims, CulledCellsExistWhereTrimsCutAway) {
  // A plate with a large hole: the cells inside the hole are culled, some cells are boundary.
  const Model m = brep::model_from_shape(generated_shapes()[6].shape);  // block_with_hole
  const auto body = prepare_on(m, "cpu");
  EXPECT_GT(body->summary().outside_cells, 0);
  EXPECT_GT(body->summary().boundary_cells, 0);
  EXPECT_GT(body->summary().inside_cells, 0);
}

// Needs ../shared/models beside the checkout; skipped without it.
TEST(CellTrims, SharedModels) {
  const auto files = shared_model_files();
  if (files.empty()) GTEST_SKIP() << "../shared/models not present";
  Counts n;
  for (const std::string& p : files) {
    const Checked m(p, brep::read_shape_file(p));
    check_classes(m, n);
    check_clips(m, n);
  }
  std::printf("  %d inside points checked, %d against clipped cells\n", n.inside_points, n.clip_points);
  EXPECT_EQ(n.violations, 0);
  EXPECT_EQ(n.off_grid, 0);
  EXPECT_EQ(n.clip_misses, 0);
}

}  // namespace clearance::test
