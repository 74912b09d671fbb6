include(Catch)
add_executable(bpm_tests
  main.cpp
  analytic_validation_test.cpp
  binning_test.cpp
  column_registry_test.cpp
  clump_test.cpp
  contact_law_test.cpp
  contact_pass_test.cpp
  det_math_test.cpp
  determinism_test.cpp
  thread_pool_test.cpp
  energy_test.cpp
  errors_test.cpp
  flat_joint_test.cpp
  flat_joint_run_test.cpp
  frame_schedule_test.cpp
  ${PROJECT_SOURCE_DIR}/tools/scene/frame_schedule.cpp
  genesis_test.cpp
  hertz_contact_test.cpp
  io_test.cpp
  law_table_test.cpp
  biaxial_test.cpp
  calibrate_search_test.cpp
  ${PROJECT_SOURCE_DIR}/tools/bpm2d/calibrate_search.cpp
  lab_tests_test.cpp
  loading_control_test.cpp
  parallel_bond_test.cpp
  periodic_test.cpp
  strain_gauge_test.cpp
  strength_draw_test.cpp
  timestep_test.cpp)
target_link_libraries(bpm_tests PRIVATE bpm::specimens bpm::io hdf5::hdf5_cpp hdf5::hdf5 Catch2::Catch2 bpm_options
                      nlohmann_json::nlohmann_json)
target_include_directories(bpm_tests PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
catch_discover_tests(bpm_tests)

# The engine built once more with two test-only laws (tests/laws/extra_laws.hpp: a fourth
# contact law and a second bonded law, each one header and one list entry): they pass the
# law table and run a small UCS. One ISA level and no OpenVDB: only the laws differ.
set_source_files_properties(${CMAKE_BINARY_DIR}/engine/generated/version.cpp PROPERTIES GENERATED TRUE)
add_library(bpm_extra_laws_engine STATIC ${BPM_ENGINE_SOURCES} ${BPM_SPECIMENS_SOURCES} ${BPM_IO_SOURCES_NO_VDB})
add_dependencies(bpm_extra_laws_engine bpm_git_sha)
target_compile_definitions(bpm_extra_laws_engine PUBLIC BPM_EXTRA_LAWS="tests/laws/extra_laws.hpp")
target_link_libraries(bpm_extra_laws_engine PUBLIC bpm_kernels Threads::Threads Eigen3::Eigen hdf5::hdf5_cpp hdf5::hdf5
                      PRIVATE bpm_options nlohmann_json::nlohmann_json)
target_include_directories(bpm_extra_laws_engine PRIVATE ${HDF5_INCLUDE_DIRS})
add_executable(bpm_extra_laws_test main.cpp laws/extra_laws_test.cpp)
target_link_libraries(bpm_extra_laws_test PRIVATE bpm_extra_laws_engine Catch2::Catch2 bpm_options)
target_include_directories(bpm_extra_laws_test PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
catch_discover_tests(bpm_extra_laws_test TEST_PREFIX "extra_laws: ")

# No include runs from a lower floor to a higher one (docs/engine-design.md "Floors"),
# in headers and sources alike.
add_test(NAME layer_floors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers/include_floors.sh ${PROJECT_SOURCE_DIR})

# Long validations, run on demand: ctest -L validation (about two minutes on 2 cores).
add_executable(bpm_validation main.cpp validation/validation_test.cpp)
target_link_libraries(bpm_validation PRIVATE bpm::specimens Catch2::Catch2 bpm_options)
target_include_directories(bpm_validation PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
catch_discover_tests(bpm_validation PROPERTIES LABELS validation)

# The command line end to end: outputs readable by h5py, bad scenes exit 2 naming
# key and line, Ctrl-C leaves a readable run.h5, the hardening regressions of issue #16.
foreach(script calibrate check_outputs bad_scenes doc_commands docs_keys facade_only hardening hardening2 interrupt flag_rules lab_flags movie new_user packing_files paths resume scene_keys study_quick)
  add_test(NAME cli_${script}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${script}.sh $<TARGET_FILE:bpm2d>
                   ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

# The MPI executor against the local one, and a killed rank (where bpm2d has it).
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME cli_mpi_executor
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi_executor.sh $<TARGET_FILE:bpm2d> ${Python3_EXECUTABLE}
                   ${MPIEXEC_EXECUTABLE})
endif()

# The stability stress test, short form: a step twice the estimate is stopped with a
# diagnosis and a NaN-free file; deep overlaps and a 10 m/s platen run clean.
add_test(NAME stability_quick
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/stability.py $<TARGET_FILE:bpm2d>
                 --quick --out ${CMAKE_BINARY_DIR}/stability-quick)

# Every example scene validates.
file(GLOB example_scenes ${PROJECT_SOURCE_DIR}/specimens/scenes/*.toml)
foreach(scene ${example_scenes})
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME scene_check_${name} COMMAND bpm2d check ${scene})
endforeach()

# The benchmark harness in its smoke mode (a few seconds; the full bench is run by hand).
add_test(NAME bench_smoke COMMAND bpm2d-bench --smoke --results ${CMAKE_BINARY_DIR}/bench-smoke)
set_tests_properties(bench_smoke PROPERTIES LABELS smoke)

# The C API from a C program (cc, not c++): a small bonded specimen and every error path.
add_executable(bpm_capi_test capi/capi_test.c)
target_link_libraries(bpm_capi_test PRIVATE bpm2d_c)
set_target_properties(bpm_capi_test PROPERTIES LINKER_LANGUAGE C C_STANDARD 11)
add_test(NAME capi_c_program COMMAND bpm_capi_test WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The Python module (pytest from Debian, run with /usr/bin/python3): the README's
# examples, numpy views, a UCS equal to the command's, external forces.
if(BPM_BUILD_PYTHON AND Python3_EXECUTABLE)
  add_test(NAME python_module COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                      ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES ENVIRONMENT
                       "PYTHONPATH=${CMAKE_BINARY_DIR}/python;BPM2D_CLI=$<TARGET_FILE:bpm2d>")
endif()

# The study's verdict rule (tools/study_stats.py) on synthetic studies of known truth:
# every false-decision rate below 5% (issue #37). Math only: any python3.
if(Python3_EXECUTABLE)
  add_test(NAME study_verdict_rule COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study/verdict_rule_test.py 2000)
endif()

# ParaView's own readers open run.xmf (Xdmf3 and legacy) and the binary VTP series
# (python3-paraview, installed by `tools/setup.sh --tests`); without it the test is not
# registered, and configuring says so.
if(Python3_EXECUTABLE)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import paraview.simple" RESULT_VARIABLE paraview_missing
                  OUTPUT_QUIET ERROR_QUIET)
  if(paraview_missing)
    message(STATUS "ParaView's Python (python3-paraview) not found: the paraview_readers test is not registered; run tools/setup.sh --tests")
  else()
    add_test(NAME paraview_readers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview/run.sh $<TARGET_FILE:bpm2d>
                                           ${Python3_EXECUTABLE} ${CMAKE_BINARY_DIR}/paraview-readers)
  endif()
endif()

# Same bits at every ISA level (a portable build at x86-64-v2 / v3 / best against this
# one, libm's dispatch masked) and beside busy cores (docs/physics-notes.md
# "Reproducibility"); the portable build is kept in repro-portable between runs.
add_test(NAME repro_isa_levels COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repro/isa_levels.sh $<TARGET_FILE:bpm2d>
                                       ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(repro_isa_levels PROPERTIES LABELS repro TIMEOUT 1800 RUN_SERIAL ON)
add_test(NAME repro_no_isa_dependent_math COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repro/no_isa_dependent_math.sh
                                                  ${PROJECT_SOURCE_DIR})
set_tests_properties(repro_no_isa_dependent_math PROPERTIES LABELS repro)
add_test(NAME repro_busy_cores COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repro/busy_cores.sh $<TARGET_FILE:bpm2d>
                                       ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/repro-busy 1)
set_tests_properties(repro_busy_cores PROPERTIES LABELS repro RUN_SERIAL ON)
add_test(NAME repro_busy_cores_5x COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repro/busy_cores.sh $<TARGET_FILE:bpm2d>
                                          ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/repro-busy-5x 5)
set_tests_properties(repro_busy_cores_5x PROPERTIES LABELS validation RUN_SERIAL ON)

# An outside project embeds the installed engine (find_package(bpm2d COMPONENTS engine)).
add_test(NAME consumer_project COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${CMAKE_BINARY_DIR})

# The default run again, built with ASan and UBSan (tools/sanitize.sh; ~15 min on 2
# cores, so behind its own label: ctest -L sanitize).
add_test(NAME sanitized_default_tests COMMAND bash ${PROJECT_SOURCE_DIR}/tools/sanitize.sh)
set_tests_properties(sanitized_default_tests PROPERTIES LABELS sanitize TIMEOUT 3600)
