# Compiles tests/cuda/kernels_device_check.cu with nvcc: every kernel header is
# instantiated inside __global__ functions, so the build fails the day a kernel
# stops being device-clean. No GPU is needed; nothing is run.
find_program(BPM_NVCC nvcc HINTS /usr/local/cuda/bin ENV CUDA_PATH PATH_SUFFIXES bin)
if(BPM_NVCC)
  message(STATUS "bpm2d: nvcc found at ${BPM_NVCC}: kernels are checked as CUDA device code")
  set(_src ${PROJECT_SOURCE_DIR}/tests/cuda/kernels_device_check.cu)
  set(_obj ${CMAKE_BINARY_DIR}/kernels_device_check.o)
  set(_flags -std=c++20 -I${PROJECT_SOURCE_DIR} --expt-relaxed-constexpr -arch=sm_80 --fmad=false)
  if(BPM_REAL_FLOAT)
    list(APPEND _flags -DBPM_REAL_FLOAT)
  endif()
  file(GLOB _kernel_headers ${PROJECT_SOURCE_DIR}/kernels/*.hpp)
  add_custom_command(OUTPUT ${_obj}
    COMMAND ${BPM_NVCC} ${_flags} -c ${_src} -o ${_obj}
    DEPENDS ${_src} ${_kernel_headers}
    COMMENT "Compiling kernels as CUDA device code (nvcc)"
    VERBATIM)
  add_custom_target(bpm_cuda_kernel_check ALL DEPENDS ${_obj})
else()
  message(STATUS "bpm2d: nvcc not found: CUDA device check of the kernels skipped")
endif()
