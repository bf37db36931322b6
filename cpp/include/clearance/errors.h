// Errors raised inside the library. Bad input (an unreadable file, an empty
// shape, a degenerate surface) is an InputError with a message a user can act
// on; the Python module turns it into clearance.InputError (a ValueError).
#pragma once

#include <stdexcept>

namespace clearance {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A compute device failed or cannot be used; the message names the OpenCL
// call that failed, or the device and what it lacks.
struct DeviceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace clearance
