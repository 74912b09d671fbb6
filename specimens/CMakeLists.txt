add_library(bpm_specimens STATIC
  genesis.cpp
  lab_result.cpp
  lab_tests.cpp
  measure.cpp
  shape.cpp
  vessel_packing.cpp)
add_library(bpm::specimens ALIAS bpm_specimens)
target_link_libraries(bpm_specimens PUBLIC bpm::engine Eigen3::Eigen PRIVATE bpm_options)
