// The OpenCL backend: one context, queue and program per device; the program
// holds every kernel of cpp/kernels and is built once, at construction.
#pragma once

#include <CL/cl.h>

#include <memory>

#include "compute/backend.h"

namespace clearance::compute {

// Throws DeviceError (naming the failed call) when the device cannot be used,
// e.g. it lacks double precision (cl_khr_fp64) or the program does not build.
std::shared_ptr<Backend> make_opencl_backend(cl_platform_id platform, cl_device_id device);

}  // namespace clearance::compute
