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
# One version: the project's must be the one the engine reports.
file(STRINGS version.hpp _version_line REGEX "kVersion = ")
if(NOT _version_line MATCHES "\"${PROJECT_VERSION}\"")
  message(FATAL_ERROR "engine/version.hpp (${_version_line}) differs from project(VERSION ${PROJECT_VERSION})")
endif()
