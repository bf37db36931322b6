// Without any OpenCL platform the library still works on the CPU backend and
// says why once. CTest runs this (and the compute suites, which then compare
// against the CPU backend only) with OCL_ICD_VENDORS at an empty folder.
#include <gtest/gtest.h>

#include <cstdlib>

#include "clearance/devices.h"
#include "clearance/errors.h"
#include "compute_util.h"

namespace clearance::test {

TEST(NoOpenCL, CpuBackendWithANotice) {
  if (!std::getenv("CLEARANCE_EXPECT_NO_OPENCL")) GTEST_SKIP() << "run by CTest's no_opencl entry";
  testing::internal::CaptureStderr();
  const auto backend = compute::select_backend("");
  const std::string notice = testing::internal::GetCapturedStderr();
  EXPECT_EQ(backend->name(), "CPU backend");
  EXPECT_NE(notice.find("no OpenCL platform"), std::string::npos) << notice;
  EXPECT_NE(notice.find("using the CPU backend"), std::string::npos) << notice;
  EXPECT_EQ(std::count(notice.begin(), notice.end(), '\n'), 1) << "one line: " << notice;
  try {
    compute::select_backend("opencl");
    ADD_FAILURE() << "an explicit OpenCL request must fail without a platform";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("no OpenCL device matches 'opencl'"), std::string::npos) << e.what();
  }
  const DeviceReport r = list_devices();
  EXPECT_EQ(r.devices.size(), 1u);
  EXPECT_FALSE(r.notice.empty());
  EXPECT_EQ(available_devices(), std::vector<std::string>{"cpu"});
  // The default preparation runs and agrees with the explicit CPU backend.
  const Model m = brep::model_from_shape(generated_shapes()[7].shape);
  const auto a = prepare_on(m, ""), b = prepare_on(m, "cpu");
  EXPECT_EQ(a->summary().device, "CPU backend");
  EXPECT_EQ(a->grid().classes, b->grid().classes);
  EXPECT_EQ(a->grid().points, b->grid().points);
}

}  // namespace clearance::test
