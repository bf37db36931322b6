// Device faults: a kernel build failure, a device out of memory and a device
// that fails mid-query, injected with CLEARANCE_FAULT (CTest's device_fault_*
// entries run this); the default device falls back to the CPU backend with a
// one-line notice, and the answers are those of the CPU backend.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "clearance/devices.h"
#include "clearance/distance.h"
#include "clearance/errors.h"
#include "compute_util.h"

namespace clearance::test {

TEST(DeviceFaults, DefaultDeviceFallsBackWithTheSameAnswers) {
  const char* fault = std::getenv("CLEARANCE_FAULT");
  if (!fault || std::string(fault) == "query") GTEST_SKIP() << "run by CTest's device_fault_build / _alloc entries";
  const bool opencl = list_devices().devices.size() >= 2;  // enumeration only: no backend is made
  if (!opencl) GTEST_SKIP() << "no OpenCL device here";
  const auto shapes = generated_shapes();
  const Model a = brep::model_from_shape(shapes[0].shape), b = brep::model_from_shape(shapes[7].shape);
  testing::internal::CaptureStderr();
  const auto da = prepare_on(a, ""), db = prepare_on(b, "");
  const std::string notice = testing::internal::GetCapturedStderr();
  EXPECT_EQ(da->summary().device, "CPU backend");
  EXPECT_NE(notice.find("using the CPU backend"), std::string::npos) << notice;
  EXPECT_NE(notice.find(std::string(fault) == "build" ? "clBuildProgram" : "clCreateBuffer"), std::string::npos) << notice;
  const auto ca = prepare_on(a, "cpu"), cb = prepare_on(b, "cpu");
  compute::Motion m{1, 0, 0, 0, 1, 0, 0, 0, 1, 3, 1, 2};
  set_placement(*db, m);
  set_placement(*cb, m);
  const DistanceResult x = distance(*da, *db), y = distance(*ca, *cb);
  EXPECT_EQ(x.lower, y.lower);
  EXPECT_EQ(x.upper, y.upper);
  // An explicit OpenCL request is not silently replaced: it fails with the device's error.
  if (opencl) {
    try {
      prepare_on(a, "opencl");
      ADD_FAILURE() << "an explicit OpenCL request must report the fault";
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("OpenCL"), std::string::npos) << e.what();
    }
  }
}

// The device fails in the first query, after a preparation that went well: the
// query runs again on the CPU backend, and both bodies stay there.
TEST(DeviceFaults, MidQueryFaultFallsBack) {
  const char* fault = std::getenv("CLEARANCE_FAULT");
  if (!fault || std::string(fault) != "query") GTEST_SKIP() << "run by CTest's device_fault_query entry";
  if (list_devices().devices.size() < 2) GTEST_SKIP() << "no OpenCL device here";
  const auto shapes = generated_shapes();
  const Model a = brep::model_from_shape(shapes[0].shape), b = brep::model_from_shape(shapes[7].shape);
  const auto da = prepare_on(a, ""), db = prepare_on(b, "");
  ASSERT_NE(da->summary().device, "CPU backend");  // the fault is in queries only
  const auto ca = prepare_on(a, "cpu"), cb = prepare_on(b, "cpu");
  compute::Motion m{1, 0, 0, 0, 1, 0, 0, 0, 1, 3, 1, 2};
  set_placement(*db, m);
  set_placement(*cb, m);
  testing::internal::CaptureStderr();
  DistanceRequest on_device;
  on_device.device_min_pairs = 0;  // every level on the device, so that the fault is met
  const DistanceResult x = distance(*da, *db, on_device);
  const std::string notice = testing::internal::GetCapturedStderr();
  EXPECT_NE(notice.find("CL_OUT_OF_RESOURCES"), std::string::npos) << notice;
  EXPECT_NE(notice.find("using the CPU backend"), std::string::npos) << notice;
  EXPECT_EQ(da->summary().device, "CPU backend");
  EXPECT_EQ(db->summary().device, "CPU backend");
  const DistanceResult y = distance(*ca, *cb);
  EXPECT_EQ(x.lower, y.lower);
  EXPECT_EQ(x.upper, y.upper);
  // Moved again, on the CPU backend now: still the CPU answers.
  m[9] = 5;
  set_placement(*db, m);
  set_placement(*cb, m);
  EXPECT_EQ(distance(*da, *db).upper, distance(*ca, *cb).upper);
  // A body whose OpenCL device was asked for by name reports the fault.
  const auto oa = prepare_on(a, "opencl");
  EXPECT_THROW(distance(*oa, *cb, on_device), DeviceError);
}

}  // namespace clearance::test
