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

#include "clearance/trims.h"
#include "compute_util.h"

namespace clearance::test {

namespace {

constexpr int kSamples = 400;

// The cell holding (s, t), or -1 outside the face's grid.
int cell_at(const Body& b, int fi, double s, double t) {
  const auto& f = b.tables.faces[fi];
  const double* us = b.tables.lines.data() + f.lines_u;
  const double* vs = b.tables.lines.data() + f.lines_v;
  if (s < us[0] || s > us[f.nu] || t < vs[0] || t > vs[f.nv]) return -1;
  const int i = std::min(int(std::upper_bound(us, us + f.nu + 1, s) - us) - 1, f.nu - 1);
  const int j = std::min(int(std::upper_bound(vs, vs + f.nv + 1, t) - vs) - 1, f.nv - 1);
  return f.cell + i * f.nv + j;
}

struct Counts {
  int inside_points = 0, violations = 0, off_grid = 0;
};

void check_shape(const std::string& name, const TopoDS_Shape& shape, Counts& n) {
  const Model model = brep::model_from_shape(shape);
  const auto body = prepare_on(model, "cpu");
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  std::mt19937 rng(77);
  for (size_t fi = 0; fi < body->model.faces.size(); ++fi) {
    const Face& face = body->model.faces[fi];
    const TopoDS_Face occ = TopoDS::Face(faces(face.id));
    double u0, u1, v0, v1;
    BRepTools::UVBounds(occ, u0, u1, v0, v1);
    std::uniform_real_distribution<double> ru(u0, u1), rv(v0, v1);
    BRepTopAdaptor_FClass2d second(occ, 1e-9);
    for (int k = 0; k < kSamples; ++k) {
      const gp_Pnt2d uv(ru(rng), rv(rng));
      const Vec2 st = face.param_map.from_original({uv.X(), uv.Y()});
      const bool ours = inside_trims(face, st);
      const bool occt = BRepClass_FaceClassifier(occ, uv, 1e-9).State() == TopAbs_IN && second.Perform(uv) == TopAbs_IN;
      if (!ours && !occt) continue;
      ++n.inside_points;
      const int c = cell_at(*body, int(fi), st.x, st.y);
      if (c < 0) {
        if (++n.off_grid <= 3) ADD_FAILURE() << name << " Face" << face.id << ": inside point off the grid";
      } else if (body->classes[c] == CELL_OUTSIDE) {
        if (++n.violations <= 3) ADD_FAILURE() << name << " Face" << face.id << ": inside point in an outside cell";
      }
    }
  }
}

}  // namespace

TEST(CellTrims, GeneratedAndBundledModels) {
  Counts n;
  for (const NamedShape& s : generated_shapes()) check_shape(s.name, s.shape, n);
  for (const std::string& p : bundled_model_files()) check_shape(p, brep::read_shape_file(p), n);
  EXPECT_GT(n.inside_points, 10000);
  EXPECT_EQ(n.violations, 0);
  EXPECT_EQ(n.off_grid, 0);
}

TEST(CellTrims, CulledCellsExistWhereTrimsCutAway) {
  // A plate with a large hole: the cells inside the hole are culled, some cells are boundary.
  const Model m = brep::model_from_shape(generated_shapes()[6].shape);  // block_with_hole
  const auto body = prepare_on(m, "cpu");
  EXPECT_GT(body->summary.outside_cells, 0);
  EXPECT_GT(body->summary.boundary_cells, 0);
  EXPECT_GT(body->summary.inside_cells, 0);
}

// Needs ../shared/models beside the checkout; skipped without it.
TEST(CellTrims, SharedModels) {
  const auto files = shared_model_files();
  if (files.empty()) GTEST_SKIP() << "../shared/models not present";
  Counts n;
  for (const std::string& p : files) check_shape(p, brep::read_shape_file(p), n);
  std::printf("  %d inside points checked\n", n.inside_points);
  EXPECT_EQ(n.violations, 0);
  EXPECT_EQ(n.off_grid, 0);
}

}  // namespace clearance::test
