# Specimen genesis, shapes and the lab tests: part of bpm2d::engine.
target_sources(bpm_engine PRIVATE
  biaxial_test.cpp
  periodic_biaxial.cpp
  genesis.cpp
  lab_result.cpp
  lab_test_parts.cpp
  lab_tests.cpp
  history_columns.cpp
  test_state.cpp
  loading_control.cpp
  measure.cpp
  shape.cpp
  vessel_packing.cpp)
add_library(bpm::specimens ALIAS bpm_engine)
