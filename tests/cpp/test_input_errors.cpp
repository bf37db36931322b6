// Bad input gets a clear InputError, never a crash.
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRep_Builder.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <random>

#include "brep/model_from_shape.h"
#include "clearance/shape_io.h"
#include "clearance/errors.h"
#include "clearance/measure.h"
#include "models.h"
#include "prepare/body.h"

namespace clearance::test {

namespace {
std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}
}  // namespace

TEST(InputErrors, MissingFile) {
  EXPECT_NE(message_of([] { brep::read_shape_file("/no/such/file.step"); }).find("cannot open /no/such/file.step"),
            std::string::npos);
}

TEST(InputErrors, GarbageFiles) {
  const std::string dir = ::testing::TempDir();
  for (const char* ext : {"step", "iges", "brep"}) {
    const std::string path = dir + "/garbage." + ext;
    std::ofstream(path) << "this is not a CAD file\n";
    const std::string msg = message_of([&] { brep::read_shape_file(path); });
    EXPECT_NE(msg.find("cannot read"), std::string::npos) << ext << ": " << msg;
  }
  const std::string path = dir + "/model.xyz";
  std::ofstream(path) << "1 2 3\n";
  EXPECT_NE(message_of([&] { brep::read_shape_file(path); }).find("unknown extension"), std::string::npos);
}

// Damaged BREP files that made OCCT's reader hang or crash (found by fuzzing):
// each now ends in a clear error that names the file.
TEST(InputErrors, DamagedBrepFiles) {
  const std::string dir = std::string(CLEARANCE_FUZZ_REGRESSIONS) + "/brep/";
  const std::pair<const char*, const char*> cases[] = {
      {"stream-fails-inside-an-edge-1.brep", "damaged or breaks off"},
      {"unknown-curve-in-an-extrusion-1.brep", "unknown surface type"},
      {"null-curve-in-a-revolution.brep", "not a valid BREP file"},
      {"null-curve-in-an-extrusion.brep", "not a valid BREP file"},
      {"huge-table-count.brep", "table claims"},
      {"construction-error-in-the-bounding-box.brep", "a face has no surface"}};
  for (const auto& [file, says] : cases) {
    const std::string msg = message_of([&] { brep::read_shape_file(dir + file); });
    EXPECT_NE(msg.find("cannot read " + dir + file + ": not a valid BREP file"), std::string::npos) << file << ": " << msg;
    EXPECT_NE(msg.find(says), std::string::npos) << file << ": " << msg;
  }
}

TEST(InputErrors, BadBrepString) {
  EXPECT_NE(message_of([] { brep::read_brep_string("garbage"); }).find("not a valid BREP string"), std::string::npos);
  // A damaged table count (found by fuzzing) is refused before OCCT loops over it.
  const std::string damaged = "CASCADE Topology V1, (c) Matra-Datavision\nLocations 0\nCurve2ds 999999999\n1 0 0 1 0\n";
  EXPECT_NE(message_of([&] { brep::read_brep_string(damaged); }).find("Curve2ds table claims 999999999"), std::string::npos);
}

TEST(InputErrors, EmptyShapes) {
  EXPECT_NE(message_of([] { brep::model_from_shape(TopoDS_Shape()); }).find("empty"), std::string::npos);
  TopoDS_Compound c;
  BRep_Builder().MakeCompound(c);
  EXPECT_NE(message_of([&] { brep::model_from_shape(c); }).find("no faces"), std::string::npos);
}

// The refinement trusts the free-edge and free-vertex marks (it halves such a
// surface along s only, or not at all): a Model that marks a surface moving
// along t is refused, since its bounds would not hold.
TEST(InputErrors, FreeElementMarksOnSurfacesThatMove) {
  std::mt19937 rng(3);
  Model m;
  m.faces.push_back(Face{});
  m.faces[0].surface = random_surface(rng, 3, false);
  m.face_count = 1;
  m.size = 10;
  m.faces[0].free_edge = 4;
  EXPECT_NE(message_of([&] { prepare(m); }).find("Edge4: a free edge's surface varies along t"), std::string::npos);
  m.faces[0].free_edge = 0;
  m.faces[0].free_vertex = 2;
  EXPECT_NE(message_of([&] { prepare(m); }).find("Vertex2: a free vertex's surface is not a point"), std::string::npos);
}

}  // namespace clearance::test

namespace clearance::test {

// A solid whose shell is one face of a box, open all round, fails OCCT's validity
// check, which runs beside the conversion: the prepared shape says so; the box does not.
TEST(InputErrors, InvalidShapeIsMeasuredWithAWarning) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(1, 2, 3).Shape();
  BRep_Builder b;
  TopoDS_Shell shell;
  b.MakeShell(shell);
  b.Add(shell, TopExp_Explorer(box, TopAbs_FACE).Current());
  TopoDS_Solid open;
  b.MakeSolid(open);
  b.Add(open, shell);
  auto says_invalid = [](const brep::PreparedShape& p) {
    return std::any_of(p.warnings.begin(), p.warnings.end(),
                       [](const std::string& w) { return w.find("validity check") != std::string::npos; });
  };
  EXPECT_TRUE(says_invalid(*brep::prepare_shape(open, {})));
  EXPECT_FALSE(says_invalid(*brep::prepare_shape(box, {})));
}

}  // namespace clearance::test
