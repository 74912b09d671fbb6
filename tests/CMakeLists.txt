include(Catch)
add_executable(bpm_tests
  main.cpp
  binning_test.cpp
  contact_law_test.cpp
  determinism_test.cpp
  energy_test.cpp
  errors_test.cpp
  genesis_test.cpp
  lab_tests_test.cpp
  parallel_bond_test.cpp
  strength_draw_test.cpp
  timestep_test.cpp)
target_link_libraries(bpm_tests PRIVATE bpm::specimens Catch2::Catch2 bpm_options)
target_include_directories(bpm_tests PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
catch_discover_tests(bpm_tests)
