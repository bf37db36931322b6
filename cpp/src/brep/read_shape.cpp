#include "clearance/shape_io.h"

#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <GeomTools.hxx>
#include <OSD.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <cfenv>
#include <csignal>
#include <GeomTools_UndefinedTypeHandler.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom_Curve.hxx>
#include <Geom_Surface.hxx>
#include <BRep_Builder.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_Printer.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "clearance/errors.h"

namespace clearance::brep {

namespace {

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return {};
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// Quiets OCCT's readers ("Total number of loaded entities ...") while alive:
// a library should not write to the host application's stdout.
class QuietMessenger {
 public:
  QuietMessenger() {
    for (Message_SequenceOfPrinters::Iterator it(Message::DefaultMessenger()->Printers()); it.More(); it.Next()) {
      saved_.push_back(it.Value()->GetTraceLevel());
      it.Value()->SetTraceLevel(Message_Fail);
    }
  }
  ~QuietMessenger() {
    size_t i = 0;
    for (Message_SequenceOfPrinters::Iterator it(Message::DefaultMessenger()->Printers()); it.More() && i < saved_.size(); it.Next())
      it.Value()->SetTraceLevel(saved_[i++]);
  }

 private:
  std::vector<Message_Gravity> saved_;
};

template <class Reader>
TopoDS_Shape read_with(const std::string& path, const char* format) {
  const QuietMessenger quiet;
  Reader reader;
  if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
    throw InputError("cannot read " + path + ": not a valid " + format + " file");
  reader.TransferRoots();
  TopoDS_Shape shape = reader.OneShape();
  if (shape.IsNull()) throw InputError("cannot read " + path + ": the " + format + " file holds no shape");
  return shape;
}

}  // namespace

TopoDS_Shape read_shape_file(const std::string& path) {
  if (!std::ifstream(path).good()) throw InputError("cannot open " + path + ": no such readable file");
  const std::string ext = lower_extension(path);
  try {
    if (ext == "step" || ext == "stp") return read_with<STEPControl_Reader>(path, "STEP");
    if (ext == "iges" || ext == "igs") return read_with<IGESControl_Reader>(path, "IGES");
    if (ext == "brep" || ext == "brp") {
      std::ifstream file(path, std::ios::binary);
      const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
      try {
        return read_brep_string(text);  // the same guards as for strings
      } catch (const InputError& e) {
        std::string why = e.what();
        const std::string said = "not a valid BREP string: ";
        if (why.compare(0, said.size(), said) == 0) why = "not a valid BREP file: " + why.substr(said.size());
        throw InputError("cannot read " + path + ": " + why);
      }
    }
  } catch (const Standard_Failure& e) {
    throw InputError("cannot read " + path + ": " + e.GetMessageString());
  }
  throw InputError("cannot read " + path + ": unknown extension '." + ext +
                   "' (expected .step, .stp, .iges, .igs, .brep or .brp)");
}

namespace {
// A BREP text announces each table's length ("Curve2ds 12", "TShapes 40"); OCCT's
// reader trusts those counts and, on a damaged text, loops over millions of
// missing entries. Every entry takes at least two characters of the text: a count
// above that is a damaged file, refused before OCCT reads it (found by fuzzing).
void check_table_counts(const std::string& brep) {
  static const char* tables[] = {"Locations", "Curve2ds", "Curves", "Polygon3D", "PolygonOnTriangulations",
                                 "Surfaces", "Triangulations", "TShapes"};
  std::istringstream lines(brep);
  std::string line;
  while (std::getline(lines, line)) {
    for (const char* t : tables) {
      const size_t n = std::strlen(t);
      if (line.compare(0, n, t) != 0 || line.size() <= n || line[n] != ' ') continue;
      const double count = std::strtod(line.c_str() + n, nullptr);
      if (!(count >= 0) || count > double(brep.size()) / 2)
        throw InputError(std::string("not a valid BREP string: its ") + t + " table claims " + line.substr(n + 1) +
                         " entries in " + std::to_string(brep.size()) + " bytes");
    }
  }
}
// OCCT's reader hands a curve or surface type it does not know to a handler,
// whose default leaves the handle null; a surface of extrusion or revolution, or
// an offset, built on that null curve then crashes in its constructor (found by
// fuzzing). While we read, unknown types are an error instead. The handler is
// OCCT-global: it is put back when the read ends, so FreeCAD's reads are as they were.
class RefuseUnknownTypes : public GeomTools_UndefinedTypeHandler {
 public:
  Standard_IStream& ReadCurve(const Standard_Integer type, Standard_IStream& in, Handle(Geom_Curve)&) const override {
    throw InputError("not a valid BREP string: unknown curve type " + std::to_string(type));
    return in;
  }
  Standard_IStream& ReadCurve2d(const Standard_Integer type, Standard_IStream& in, Handle(Geom2d_Curve)&) const override {
    throw InputError("not a valid BREP string: unknown 2D curve type " + std::to_string(type));
    return in;
  }
  Standard_IStream& ReadSurface(const Standard_Integer type, Standard_IStream& in, Handle(Geom_Surface)&) const override {
    throw InputError("not a valid BREP string: unknown surface type " + std::to_string(type));
    return in;
  }
};

// OCCT's reader guards each curve and surface record (OCC_CATCH_SIGNALS) but
// swallows what it catches and returns a null handle, which a surface of
// revolution or extrusion built on it then dereferences: a segfault (found by
// fuzzing). With OCCT's signal handlers installed, that fault becomes a caught
// exception inside the reader, and the damaged record ends up null, which we
// refuse below. The process's own handlers (FreeCAD's, the sanitizers') are put
// back when the read ends.
class ScopedOcctSignals {
 public:
  ScopedOcctSignals() {
    for (int s = 1; s < kSignals; ++s) saved_ok_[s] = sigaction(s, nullptr, &saved_[s]) == 0;
    OSD::SetSignal(OSD_SignalMode_Set, false);  // false: floating-point traps off while we read
  }
  ~ScopedOcctSignals() {
    for (int s = 1; s < kSignals; ++s)
      if (saved_ok_[s]) sigaction(s, &saved_[s], nullptr);
    fesetexceptflag(&flags_, FE_ALL_EXCEPT);  // the caller's sticky flags
    if (traps_) feenableexcept(traps_);        // and traps, as the process had them
  }

 private:
  const int traps_ = fegetexcept();
  fexcept_t flags_ = saved_flags();
  static fexcept_t saved_flags() {
    fexcept_t f;
    fegetexceptflag(&f, FE_ALL_EXCEPT);
    return f;
  }
  static constexpr int kSignals = 32;
  struct sigaction saved_[kSignals] {};
  bool saved_ok_[kSignals] = {};
};

// A face without a surface is what the reader leaves of a damaged record.
void check_geometry(const TopoDS_Shape& shape) {
  for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next())
    if (BRep_Tool::Surface(TopoDS::Face(e.Current())).IsNull())
      throw InputError("not a valid BREP string: a face has no surface (a damaged surface record)");
}

class ScopedTypeHandler {
 public:
  ScopedTypeHandler() : saved_(GeomTools::GetUndefinedTypeHandler()) { GeomTools::SetUndefinedTypeHandler(new RefuseUnknownTypes); }
  ~ScopedTypeHandler() { GeomTools::SetUndefinedTypeHandler(saved_); }

 private:
  Handle(GeomTools_UndefinedTypeHandler) saved_;
};
}  // namespace

TopoDS_Shape read_brep_string(const std::string& brep) {
  check_table_counts(brep);
  const ScopedTypeHandler refuse_unknown_types;
  const ScopedOcctSignals faults_become_exceptions;
  TopoDS_Shape shape;
  BRep_Builder builder;
  std::istringstream in(brep);
  // OCCT's reader goes on after its stream fails: a read on a failed stream leaves
  // the last number in place, and the loops over an edge's representations spin
  // on it for ever (found by fuzzing). The first failed read ends it here instead.
  in.exceptions(std::ios::failbit | std::ios::badbit);
  try {
    BRepTools::Read(shape, in, builder);
  } catch (const Standard_Failure& e) {
    throw InputError(std::string("not a valid BREP string: ") + e.GetMessageString());
  } catch (const std::ios_base::failure&) {
    throw InputError("not a valid BREP string: it is damaged or breaks off (a number or keyword missing)");
  }
  if (shape.IsNull()) throw InputError("not a valid BREP string: no shape in it");
  check_geometry(shape);
  return shape;
}

std::vector<TopoDS_Shape> solids_of(const TopoDS_Shape& shape) {
  std::vector<TopoDS_Shape> out;
  for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) out.push_back(e.Current());
  return out;
}

}  // namespace clearance::brep
