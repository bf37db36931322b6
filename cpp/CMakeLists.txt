# Layers, bottom up: nurbs + model (plain math, no OCCT), brep (the only OCCT user),
# compute (device discovery; kernels arrive with the compute layer).
configure_file(include/clearance/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/clearance/version.h)

add_library(clearance_core STATIC
  # nurbs/, model/: the surfaces and the faces' model, plain math
  src/nurbs/basis.cpp
  src/nurbs/surface_eval.cpp
  src/nurbs/derivative_bounds.cpp
  src/nurbs/knot_insertion.cpp
  src/nurbs/radial_deviation.cpp
  src/model/param_map.cpp
  src/model/trim_loops.cpp
  src/model/elementary_bounds.cpp
  src/model/surface_fit.cpp
  # compute/: the backends that run the element functions in bulk
  src/compute/devices.cpp
  src/compute/select.cpp
  src/compute/cpu/thread_pool.cpp
  src/compute/cpu/cpu_backend.cpp
  # trims/: a face's trims, for the preparation and the queries alike
  src/trims/trim_index.cpp
  src/trims/trim_clip.cpp
  # prepare/: what builds a body, once per shape (and its placement)
  src/prepare/grid_plan.cpp
  src/prepare/body_layout.cpp
  src/prepare/leaf_disc.cpp
  src/prepare/face_tree.cpp
  src/prepare/voxel_occupancy.cpp
  src/prepare/moved_boxes.cpp
  src/prepare/prepare.cpp
  # query/: what answers a query, stage by stage (docs/ARCHITECTURE.md)
  src/query/bounds/continuum.cpp
  src/query/bounds/face_pair_floors.cpp
  src/query/witness/newton.cpp
  src/query/witness/upper_bound.cpp
  src/query/traversal/traversal.cpp
  src/query/traversal/broadphase.cpp
  src/query/traversal/voxel_pairing.cpp
  src/query/traversal/hierarchy_traversal.cpp
  src/query/refinement/patch.cpp
  src/query/refinement/refinement.cpp
  src/query/side.cpp
  src/query/query.cpp
  src/query/distance.cpp
  src/query/membership/ray_parity.cpp
  src/query/membership/shell_separator.cpp
  src/query/membership/contact_proof.cpp
  src/query/membership/depth.cpp)
# The public API is include/clearance/ only; src/ and kernels/ are the layers' own
# (what reaches past them is the internal target below, for tests and benchmarks).
target_include_directories(clearance_core PUBLIC include ${CMAKE_CURRENT_BINARY_DIR}/include PRIVATE src kernels)

# Kernels: the shared element headers in dependency order, then the .cl files,
# embedded as one string (cmake/EmbedKernels.cmake).
set(KERNEL_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/shared/prelude.h
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/shared/nurbs_eval.h
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/shared/box_distance.h
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/shared/cell_bounds.h
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/shared/even_odd.h
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/shared/trim_classify.h
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/shared/hierarchy.h
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/shared/voxels.h
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/shared/patch_bound.h
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/grid.cl
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/cells.cl
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/hierarchy.cl
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/distances.cl
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/voxels.cl)
set(KERNEL_CPP ${CMAKE_CURRENT_BINARY_DIR}/kernel_source.cpp)
string(REPLACE ";" "," KERNEL_SOURCE_LIST "${KERNEL_SOURCES}")  # a ';' would split the shell command
add_custom_command(OUTPUT ${KERNEL_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${KERNEL_CPP} "-DSOURCES=${KERNEL_SOURCE_LIST}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedKernels.cmake
  DEPENDS ${KERNEL_SOURCES} ${PROJECT_SOURCE_DIR}/cmake/EmbedKernels.cmake
  COMMENT "Embedding OpenCL kernels" VERBATIM)

find_package(OpenCL)
if(OpenCL_FOUND)
  target_sources(clearance_core PRIVATE src/compute/opencl/opencl_backend.cpp src/compute/opencl/cl_errors.cpp src/compute/opencl/cl_devices.cpp ${KERNEL_CPP})
  target_link_libraries(clearance_core PUBLIC OpenCL::OpenCL)
  target_compile_definitions(clearance_core PUBLIC CLEARANCE_HAVE_OPENCL=1 CL_TARGET_OPENCL_VERSION=120)
endif()
find_package(Threads REQUIRED)
target_link_libraries(clearance_core PUBLIC Threads::Threads)

find_package(OpenCASCADE CONFIG REQUIRED)
add_library(clearance_brep STATIC
  src/brep/read_shape.cpp
  src/brep/named_solids.cpp
  src/brep/surface_to_nurbs.cpp
  src/brep/chord_bound.cpp
  src/brep/holding_box.cpp
  src/brep/trim_polylines.cpp
  src/brep/free_elements.cpp
  src/brep/model_from_shape.cpp
  src/brep/classify.cpp
  src/brep/overlap.cpp
  src/brep/verdict.cpp
  src/brep/prepared_shape.cpp
  src/brep/witness_check.cpp
  src/brep/measure.cpp
  src/brep/tessellate.cpp)
target_include_directories(clearance_brep PUBLIC include ${OpenCASCADE_INCLUDE_DIR} PRIVATE src kernels)
# OCCT 7.8 gathered each data exchange format into one toolkit (TKDESTEP holds what
# TKSTEP and TKXDESTEP held, TKDEIGES what TKIGES held); 7.6 has the older names.
if(OpenCASCADE_VERSION VERSION_GREATER_EQUAL 7.8)
  set(CLEARANCE_OCCT_EXCHANGE TKDESTEP TKDEIGES)
else()
  set(CLEARANCE_OCCT_EXCHANGE TKSTEP TKIGES TKXDESTEP)
endif()
target_link_libraries(clearance_brep PUBLIC clearance_core
  TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKShHealing
  TKXSBase TKBO TKBool TKMesh
  TKLCAF TKCAF TKXCAF ${CLEARANCE_OCCT_EXCHANGE})  # XCAF: the product names of a STEP assembly (brep/named_solids.h)

# The layers' own headers, for the C++ tests, the benchmarks and the fuzzers, which
# look inside them; the bindings link clearance_brep alone and see the public API.
add_library(clearance_internal INTERFACE)
target_include_directories(clearance_internal INTERFACE src kernels)
target_link_libraries(clearance_internal INTERFACE clearance_brep)
