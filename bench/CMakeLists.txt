# The benchmark programs (not tests): build/bench/clearance_bench (compute
# layer) and build/bench/clearance_query_bench (queries against BRepExtrema
# and FCL; tools/benchmark.sh runs it and writes the report).
add_executable(clearance_bench bench_compute.cpp peak_flops.cpp)
target_link_libraries(clearance_bench PRIVATE clearance_internal)
# The peak loop is built for this machine's widest FMA units; nothing else is.
set_source_files_properties(peak_flops.cpp PROPERTIES COMPILE_OPTIONS "-march=native;-O3")

find_package(PkgConfig REQUIRED)
pkg_check_modules(FCL REQUIRED IMPORTED_TARGET fcl)
# Debian 13's fcl.pc asks for -std=c++11, which would override our C++17: its headers
# and library only.
set_target_properties(PkgConfig::FCL PROPERTIES INTERFACE_COMPILE_OPTIONS "")
# The continuum tests' fits are measured too (tests/cpp/fits.h).
add_executable(clearance_query_bench bench_queries.cpp paper_surfaces.cpp peak_flops.cpp
  ${PROJECT_SOURCE_DIR}/tests/cpp/fits.cpp)
target_include_directories(clearance_query_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/cpp)
target_link_libraries(clearance_query_bench PRIVATE clearance_internal TKMesh TKPrim TKBO PkgConfig::FCL)

foreach(t clearance_bench clearance_query_bench)
  target_compile_definitions(${t} PRIVATE
    CLEARANCE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    CLEARANCE_SHARED_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")
endforeach()
