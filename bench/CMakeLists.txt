add_executable(bpm2d-bench bench_main.cpp bench_cases.cpp accuracy.cpp spinner.cpp machine.cpp)
target_link_libraries(bpm2d-bench PRIVATE bpm::specimens bpm::io CLI11::CLI11 bpm_options)
target_include_directories(bpm2d-bench PRIVATE ${PROJECT_SOURCE_DIR})
