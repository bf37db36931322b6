# Layers, bottom up: nurbs + model (plain math, no OCCT), brep (the only OCCT user),
# compute (device discovery; kernels arrive with the compute layer).
configure_file(include/clearance/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/clearance/version.h)

add_library(clearance_core STATIC
  src/nurbs/basis.cpp
  src/nurbs/surface_eval.cpp
  src/nurbs/derivative_bounds.cpp
  src/model/param_map.cpp
  src/model/trim_loops.cpp
  src/compute/devices.cpp)
target_include_directories(clearance_core PUBLIC include ${CMAKE_CURRENT_BINARY_DIR}/include
                           PRIVATE src)
find_package(OpenCL)
if(OpenCL_FOUND)
  target_link_libraries(clearance_core PRIVATE OpenCL::OpenCL)
  target_compile_definitions(clearance_core PRIVATE CLEARANCE_HAVE_OPENCL=1 CL_TARGET_OPENCL_VERSION=120)
endif()
find_package(Threads REQUIRED)
target_link_libraries(clearance_core PUBLIC Threads::Threads)

find_package(OpenCASCADE CONFIG REQUIRED)
add_library(clearance_brep STATIC
  src/brep/read_shape.cpp
  src/brep/surface_to_nurbs.cpp
  src/brep/trim_polylines.cpp
  src/brep/model_from_shape.cpp)
target_include_directories(clearance_brep PUBLIC include src ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(clearance_brep PUBLIC clearance_core
  TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKShHealing
  TKXSBase TKSTEP TKIGES)
