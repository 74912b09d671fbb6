
add_library(bpm_scene STATIC
  scene/scene.cpp
  scene/table_reader.cpp
  scene/units.cpp)
target_link_libraries(bpm_scene PUBLIC bpm::specimens tomlplusplus::tomlplusplus PRIVATE bpm_options)

add_executable(bpm2d
  bpm2d/main.cpp
  bpm2d/demo_command.cpp
  bpm2d/lab_commands.cpp
  bpm2d/progress.cpp
  bpm2d/run_scene.cpp
  bpm2d/study_command.cpp)
target_link_libraries(bpm2d PRIVATE bpm_scene bpm::io CLI11::CLI11 bpm_options)
target_compile_definitions(bpm2d PRIVATE
  BPM_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_run.py"
  BPM_STUDY_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/study_report.py")
if(Python3_EXECUTABLE)
  target_compile_definitions(bpm2d PRIVATE BPM_PYTHON="${Python3_EXECUTABLE}")
endif()
