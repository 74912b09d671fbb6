add_library(bpm_specimens STATIC
  vessel_packing.cpp)
add_library(bpm::specimens ALIAS bpm_specimens)
target_link_libraries(bpm_specimens PUBLIC bpm::engine Eigen3::Eigen PRIVATE bpm_options)
