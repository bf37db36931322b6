find_package(GTest REQUIRED)
find_package(OpenCASCADE CONFIG REQUIRED)

add_executable(clearance_tests
  models.cpp
  fits.cpp
  test_nurbs_eval.cpp
  test_derivative_bounds.cpp
  test_param_map.cpp
  test_chord_bounds.cpp
  test_brep_conversion.cpp
  test_input_errors.cpp
  test_devices.cpp
  test_compute_primitives.cpp
  test_convex_distance.cpp
  test_enclosure.cpp
  test_cell_trims.cpp
  test_trim_index.cpp
  test_device_faults.cpp
  test_no_opencl.cpp
  test_distance.cpp
  test_continuum.cpp
  test_concurrency.cpp
  test_voxel_pairing.cpp
  test_traversal.cpp
  test_broadphase.cpp
  test_membership.cpp
  test_surface_fit.cpp
  test_grid_plan.cpp
  test_patch_split.cpp)
target_link_libraries(clearance_tests PRIVATE clearance_internal GTest::gtest_main
  TKPrim TKBO TKFillet TKOffset TKBool)
# Bundled models always; ../shared/models only when it sits beside the checkout.
target_compile_definitions(clearance_tests PRIVATE
  CLEARANCE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  CLEARANCE_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/fuzz/regressions"
  CLEARANCE_SHARED_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")

include(GoogleTest)
gtest_discover_tests(clearance_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)

# The same library with no OpenCL platform at all: the ICD loader looks in an empty folder.
set(NO_ICD_DIR ${CMAKE_CURRENT_BINARY_DIR}/no-opencl-vendors)
file(MAKE_DIRECTORY ${NO_ICD_DIR})
add_test(NAME no_opencl
  COMMAND clearance_tests --gtest_filter=NoOpenCL.*:ComputePrimitives.*:Enclosure.GeneratedAndBundledModels:Enclosure.ThousandRandomFaces:CellTrims.GeneratedAndBundledModels)
set_tests_properties(no_opencl PROPERTIES TIMEOUT 1200
  ENVIRONMENT "OCL_ICD_VENDORS=${NO_ICD_DIR};CLEARANCE_EXPECT_NO_OPENCL=1;CLEARANCE_DEVICE=")

# Device faults injected: a kernel build failure, a device out of memory, a
# device that fails in the middle of a query.
foreach(fault build alloc query)
  add_test(NAME device_fault_${fault} COMMAND clearance_tests --gtest_filter=DeviceFaults.*)
  set_tests_properties(device_fault_${fault} PROPERTIES TIMEOUT 600 ENVIRONMENT "CLEARANCE_FAULT=${fault};CLEARANCE_DEVICE=")
endforeach()
