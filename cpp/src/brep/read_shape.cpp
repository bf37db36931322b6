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

TopoDS_Shape read_brep_string(const std::string& brep) {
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
