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

add_subdirectory(cpp)
if(CLEARANCE_BUILD_PYTHON)
  add_subdirectory(bindings/python)
endif()
if(CLEARANCE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(CLEARANCE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()

# The FreeCAD addon: `cmake --install build --prefix ~/.local/share/FreeCAD/Mod/Clearance`
install(FILES Init.py InitGui.py TestClearance.py package.xml LICENSE DESTINATION .)
install(FILES tests/python/test_api.py DESTINATION clearance_tests)
install(FILES tests/python/__init__.py DESTINATION clearance_tests)
install(DIRECTORY tests/data DESTINATION clearance_tests)
install(DIRECTORY Resources DESTINATION .)
install(DIRECTORY workbench/ DESTINATION clearance
        PATTERN "__pycache__" EXCLUDE)
