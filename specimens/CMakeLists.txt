# bpm2d::specimens: specimen genesis, shapes and the lab tests, on the engine's public
# face (engine/simulation.hpp). The source list is kept for the test build with
# test-only laws (tests/CMakeLists.txt).
set(BPM_SPECIMENS_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/biaxial_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/periodic_biaxial.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/curve_analysis.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gauge_report.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/genesis.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/lab_result.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/lab_test_parts.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/lab_tests.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/history_columns.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_state.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/loading_control.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/measure.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/shape.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/strain_gauge.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/vessel_packing.cpp
)
set(BPM_SPECIMENS_SOURCES ${BPM_SPECIMENS_SOURCES} PARENT_SCOPE)
add_library(bpm_specimens STATIC ${BPM_SPECIMENS_SOURCES})
add_library(bpm::specimens ALIAS bpm_specimens)
set_target_properties(bpm_specimens PROPERTIES OUTPUT_NAME bpm2d_specimens EXPORT_NAME specimens)
target_link_libraries(bpm_specimens PUBLIC bpm_engine PRIVATE $<BUILD_INTERFACE:bpm_options>)
