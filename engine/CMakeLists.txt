# The commit recorded in outputs and bench results, refreshed at every build.
add_custom_target(bpm_git_sha
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/GitVersion.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp
  COMMENT "git sha")
# bpm2d::engine: the engine and the specimen builders and lab tests (specimens/ adds
# its sources). Needs only the C++ standard library (threads) and Eigen.
add_library(bpm_engine STATIC
  backend.cpp
  bond_breaks.cpp
  column_table.cpp
  contact_laws.cpp
  contact_store.cpp
  diagnostics.cpp
  fast_clock.cpp
  instability.cpp
  isa_dispatch.cpp
  material.cpp
  neighbor_search.cpp
  particle_store.cpp
  simulation.cpp
  stepper.cpp
  stepper_periodic.cpp
  periodic_cell.cpp
  thread_pool.cpp
  wall_motion.cpp
  wall_store.cpp
  clump_store.cpp
  world.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp)
add_library(bpm::engine ALIAS bpm_engine)
set_target_properties(bpm_engine PROPERTIES OUTPUT_NAME bpm2d_engine EXPORT_NAME engine)
add_dependencies(bpm_engine bpm_git_sha)
target_link_libraries(bpm_engine PUBLIC bpm_kernels Threads::Threads Eigen3::Eigen
                                 PRIVATE $<BUILD_INTERFACE:bpm_options>)
# The level the step loop runs in (engine/isa.hpp): -march=native, or the base level of
# a portable build (the -march in CMAKE_CXX_FLAGS, else x86-64) plus, with
# BPM_ISA_DISPATCH, copies for x86-64-v3 and x86-64-v4 chosen at run time.
if(BPM_NATIVE)
  set(_base_isa native)
elseif(CMAKE_CXX_FLAGS MATCHES "-march=([^ ]+)")
  set(_base_isa ${CMAKE_MATCH_1})
else()
  set(_base_isa x86-64)
endif()
set_source_files_properties(isa_dispatch.cpp PROPERTIES COMPILE_DEFINITIONS "BPM_BASE_ISA=\"${_base_isa}\"")
if(BPM_ISA_DISPATCH)
  include(${PROJECT_SOURCE_DIR}/cmake/IsaVariants.cmake)
  bpm_isa_variant(v3 -march=x86-64-v3)
  # 512-bit vectors and gathers: what -march=native picks on the AVX-512 machines measured
  # (bench/README.md); GCC's generic tuning prefers 256 bits.
  bpm_isa_variant(v4 -march=x86-64-v4 -mprefer-vector-width=512 -mtune-ctrl=use_gather)
  target_compile_definitions(bpm_engine PRIVATE BPM_ISA_DISPATCH)
endif()
# One version: the project's must be the one the engine reports.
file(STRINGS version.hpp _version_line REGEX "kVersion = ")
if(NOT _version_line MATCHES "\"${PROJECT_VERSION}\"")
  message(FATAL_ERROR "engine/version.hpp (${_version_line}) differs from project(VERSION ${PROJECT_VERSION})")
endif()
