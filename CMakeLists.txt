# Clearance: certified minimum distance and clearance between trimmed NURBS faces and solids.
cmake_minimum_required(VERSION 3.22)
project(Clearance VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# OCCT 7.6 headers use std::iterator, deprecated in C++17.
add_compile_options(-Wall -Wno-deprecated-declarations)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(CLEARANCE_BUILD_TESTS "Build the C++ test suite" ON)
option(CLEARANCE_BUILD_PYTHON "Build the Python module" ON)
option(CLEARANCE_BUILD_BENCH "Build the benchmark program" ON)
option(CLEARANCE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (tools/test.sh's second C++ run)" OFF)
option(CLEARANCE_SANITIZE_THREAD "Build with ThreadSanitizer (tools/test.sh's concurrency run)" OFF)
if(CLEARANCE_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(CLEARANCE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The interpreter the module is built for (FreeCAD's: 3.11 on Debian 12, 3.13 on Debian 13);
# found here because the package's Depends name it too.
if(CLEARANCE_BUILD_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
endif()

# Two ways to install the same files (cmake/Install.cmake):
#   component addon: `cmake --install build --component addon --prefix ~/.local/share/FreeCAD/Mod/Clearance`
#   component deb:   `cpack --config build/CPackConfig.cmake`, the freecad-clearance .deb
include(cmake/Install.cmake)

add_subdirectory(cpp)
if(CLEARANCE_BUILD_PYTHON)
  add_subdirectory(bindings/python)
endif()
if(CLEARANCE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
option(CLEARANCE_FUZZ "Also build the libFuzzer targets (clang; tools/fuzz.sh)" OFF)
if(CLEARANCE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
  add_subdirectory(fuzz)
endif()

