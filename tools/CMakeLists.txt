add_executable(bpm2d
  bpm2d/main.cpp
  bpm2d/demo_command.cpp
  bpm2d/lab_commands.cpp)
target_link_libraries(bpm2d PRIVATE bpm::specimens CLI11::CLI11 bpm_options)
