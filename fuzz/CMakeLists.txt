# Fuzz targets. With CLEARANCE_FUZZ=ON (clang; tools/fuzz.sh) they link
# libFuzzer; always, they build as replay programs that CTest runs over the
# regression corpus in fuzz/regressions/ (inputs that once failed) and the seeds.
foreach(target query brep shapes)
  add_executable(fuzz_${target}_replay fuzz_${target}.cpp replay_main.cpp)
  target_link_libraries(fuzz_${target}_replay PRIVATE clearance_internal TKPrim)
  add_test(NAME fuzz_regressions_${target}
           COMMAND fuzz_${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${target})
  # Some findings were hangs: a regression must fail, not wait for CTest's default.
  set_tests_properties(fuzz_regressions_${target} PROPERTIES TIMEOUT 300)
  if(CLEARANCE_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE clearance_internal TKPrim -fsanitize=fuzzer)
  endif()
endforeach()
