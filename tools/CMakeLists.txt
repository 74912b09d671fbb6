# The scene library: scene files, the runner that turns a scene into an output folder,
# the lab-test shortcuts, the helper scripts. The bpm2d command and the Python module
# are both faces of it.
add_library(bpm_scene STATIC
  scene/finite_outputs.cpp
  scene/frame_schedule.cpp
  scene/output_folder.cpp
  scene/progress.cpp
  scene/run_quality.cpp
  scene/run_scene.cpp
  scene/run_checkpoint.cpp
  scene/scene.cpp
  scene/scripts.cpp
  scene/shortcuts.cpp
  scene/table_reader.cpp
  scene/units.cpp
  scene/keys_table.cpp)
target_link_libraries(bpm_scene PUBLIC bpm_specimens bpm_io tomlplusplus::tomlplusplus PRIVATE bpm_options)
target_compile_options(bpm_scene PRIVATE ${BPM_COLD_CODE_OPTIONS})  # CMakeLists.txt: cold code
target_compile_definitions(bpm_scene PRIVATE BPM_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/bpm2d")
target_link_libraries(bpm_scene PRIVATE ${CMAKE_DL_LIBS})
# The build tree's own share/bpm2d (found relative to bin/bpm2d and python/, as installed).
set(_scripts plot_run.py study_report.py study_stats.py plot_calibration.py make_movie.py)
set(_copied)
foreach(s ${_scripts})
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/share/bpm2d/${s}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${s} ${CMAKE_BINARY_DIR}/share/bpm2d/${s}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${s})
  list(APPEND _copied ${CMAKE_BINARY_DIR}/share/bpm2d/${s})
endforeach()
add_custom_target(bpm2d_scripts ALL DEPENDS ${_copied})
if(Python3_EXECUTABLE)
  target_compile_definitions(bpm_scene PRIVATE BPM_PYTHON="${Python3_EXECUTABLE}")
endif()

if(BPM_BUILD_TOOLS)
  add_executable(bpm2d
    bpm2d/main.cpp
    bpm2d/biaxial_set.cpp
    bpm2d/calibrate_command.cpp
    bpm2d/calibrate_search.cpp
    bpm2d/executor.cpp
    bpm2d/demo_command.cpp
    bpm2d/lab_commands.cpp
    bpm2d/study_command.cpp
    bpm2d/suggest.cpp)
  target_link_libraries(bpm2d PRIVATE bpm_scene bpm_io CLI11::CLI11 nlohmann_json::nlohmann_json bpm_options
                                      hdf5::hdf5_cpp hdf5::hdf5)
  target_compile_options(bpm2d PRIVATE ${BPM_COLD_CODE_OPTIONS})
  # The MPI executor (`--executor mpi`, tools/bpm2d/executor_mpi.cpp) where OpenMPI's
  # development files are installed (tools/setup.sh installs them).
  find_package(MPI COMPONENTS C QUIET)
  if(MPI_C_FOUND)
    target_sources(bpm2d PRIVATE bpm2d/executor_mpi.cpp)
    target_link_libraries(bpm2d PRIVATE MPI::MPI_C)
    target_compile_definitions(bpm2d PRIVATE BPM_HAS_MPI=1)
    message(STATUS "bpm2d: MPI found: bpm2d --executor mpi is built")
  else()
    message(STATUS "bpm2d: MPI not found: bpm2d --executor mpi is unavailable (install libopenmpi-dev)")
  endif()
  set_target_properties(bpm2d PROPERTIES EXPORT_NAME bpm2d)
endif()
