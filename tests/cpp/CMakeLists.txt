find_package(GTest REQUIRED)
find_package(OpenCASCADE CONFIG REQUIRED)

add_executable(clearance_tests
  models.cpp
  test_nurbs_eval.cpp
  test_derivative_bounds.cpp
  test_param_map.cpp
  test_brep_conversion.cpp
  test_input_errors.cpp
  test_devices.cpp)
target_link_libraries(clearance_tests PRIVATE clearance_brep GTest::gtest_main
  TKPrim TKBO TKFillet TKOffset)
# Bundled models always; ../shared/models only when it sits beside the checkout.
target_compile_definitions(clearance_tests PRIVATE
  CLEARANCE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  CLEARANCE_SHARED_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")

include(GoogleTest)
gtest_discover_tests(clearance_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
