# The input fuzzer (issue #16). With BPM_FUZZ (clang, tools/fuzz.sh) the libFuzzer
# binary; with the tests, a replay of the checked-in regressions through the same
# function, in the default ctest run.
if(BPM_FUZZ)
  add_executable(bpm2d-fuzz-inputs fuzz_inputs.cpp)
  target_link_libraries(bpm2d-fuzz-inputs PRIVATE bpm_scene bpm_io)
  target_include_directories(bpm2d-fuzz-inputs PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(bpm2d-fuzz-inputs PRIVATE -fsanitize=fuzzer)
endif()
if(BPM_BUILD_TESTS)
  add_executable(bpm2d-fuzz-replay fuzz_inputs.cpp replay_main.cpp)
  target_link_libraries(bpm2d-fuzz-replay PRIVATE bpm_scene bpm_io bpm_options)
  target_include_directories(bpm2d-fuzz-replay PRIVATE ${PROJECT_SOURCE_DIR})
  file(GLOB _regressions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*)
  add_test(NAME fuzz_regressions COMMAND bpm2d-fuzz-replay ${_regressions})
endif()
