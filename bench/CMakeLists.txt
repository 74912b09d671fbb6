add_executable(bpm2d-bench bench_main.cpp bench_cases.cpp)
target_link_libraries(bpm2d-bench PRIVATE bpm::specimens CLI11::CLI11 bpm_options)
target_compile_definitions(bpm2d-bench PRIVATE BPM_GIT_SHA="${BPM_GIT_SHA}")
