#include "brep/read_shape.h"

#include <BRepTools.hxx>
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
      TopoDS_Shape shape;
      BRep_Builder builder;
      if (!BRepTools::Read(shape, path.c_str(), builder) || shape.IsNull())
        throw InputError("cannot read " + path + ": not a valid BREP file");
      return shape;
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
}  // namespace

TopoDS_Shape read_brep_string(const std::string& brep) {
  check_table_counts(brep);
  TopoDS_Shape shape;
  BRep_Builder builder;
  std::istringstream in(brep);
  try {
    BRepTools::Read(shape, in, builder);
  } catch (const Standard_Failure& e) {
    throw InputError(std::string("not a valid BREP string: ") + e.GetMessageString());
  }
  if (shape.IsNull()) throw InputError("not a valid BREP string: no shape in it");
  return shape;
}

}  // namespace clearance::brep
