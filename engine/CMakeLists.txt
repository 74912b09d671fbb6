add_library(bpm_engine STATIC
  contact_store.cpp
  diagnostics.cpp
  neighbor_search.cpp
  particle_store.cpp
  simulation.cpp
  stepper.cpp
  wall_store.cpp
  ${CMAKE_BINARY_DIR}/generated/version.cpp)
configure_file(version.cpp.in ${CMAKE_BINARY_DIR}/generated/version.cpp @ONLY)
add_library(bpm::engine ALIAS bpm_engine)
target_link_libraries(bpm_engine PUBLIC bpm::kernels OpenMP::OpenMP_CXX PRIVATE bpm_options)
target_include_directories(bpm_engine PUBLIC ${PROJECT_SOURCE_DIR})
