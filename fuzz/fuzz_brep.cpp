// Fuzz target: the BRep-string reader path. Any bytes go to read_brep_string,
// then model_from_shape, prepare and a point query; anything but a result or
// an InputError (a crash, another exception) is a finding.
#include <Standard_Failure.hxx>

#include <cstdint>
#include <string>

#include "brep/model_from_shape.h"
#include "brep/read_shape.h"
#include "clearance/distance.h"
#include "clearance/errors.h"
#include "query/body.h"

using namespace clearance;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Model model = brep::model_from_shape(brep::read_brep_string(text));
    PrepareOptions o;
    o.device = "cpu";
    auto body = prepare(model, o);
    DistanceRequest req;
    req.max_pairs = 20000;
    distance(Vec3{1, 2, 3}, *body, req);
  } catch (const InputError&) {
  }
  return 0;
}
