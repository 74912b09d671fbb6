# The commit recorded in outputs and bench results, refreshed at every build.
add_custom_target(bpm_git_sha
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/GitVersion.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp
  COMMENT "git sha")
# bpm2d::engine: the stores, the stepper and the facade (specimens/ is its own library
# above it). Needs only the C++ standard library (threads) and Eigen. The source list
# is kept for a test build of the engine with test-only laws (tests/CMakeLists.txt).
set(BPM_ENGINE_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/backend.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/column_table.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/contact_laws.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/contact_store.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/diagnostics.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fast_clock.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/instability.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/isa_dispatch.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/material.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/neighbor_search.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/particle_store.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/simulation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stop_request.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/simulation_columns.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/simulation_walls.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bond_install.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/clump_build.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stepper.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stepper_periodic.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/periodic_cell.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/thread_pool.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/wall_motion.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/wall_store.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/clump_store.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp)
set(BPM_ENGINE_SOURCES ${BPM_ENGINE_SOURCES} PARENT_SCOPE)
add_library(bpm_engine STATIC ${BPM_ENGINE_SOURCES})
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
