# The benchmark program (not a test): build/bench/clearance_bench.
add_executable(clearance_bench bench_compute.cpp peak_flops.cpp)
target_link_libraries(clearance_bench PRIVATE clearance_brep)
target_compile_definitions(clearance_bench PRIVATE
  CLEARANCE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  CLEARANCE_SHARED_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")
# The peak loop is built for this machine's widest FMA units; nothing else is.
set_source_files_properties(peak_flops.cpp PROPERTIES COMPILE_OPTIONS "-march=native;-O3")
