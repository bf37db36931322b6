// Fuzz target: the BRep-string reader path. Any bytes go to read_brep_string,
// then model_from_shape, prepare and a point query; anything but a result or
// an InputError (a crash, another exception) is a finding, and so is a query
// that overruns its time limit (a damaged face can make one slow: the limit must
// still stop it promptly).
#include <Standard_Failure.hxx>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "brep/model_from_shape.h"
#include "clearance/shape_io.h"
#include "clearance/distance.h"
#include "clearance/errors.h"
#include "prepare/body.h"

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
    req.time_limit = 2;
    const auto t0 = std::chrono::steady_clock::now();
    distance(Vec3{1, 2, 3}, *body, req);
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > 30) std::abort();
  } catch (const InputError&) {
  }
  return 0;
}
