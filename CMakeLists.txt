cmake_minimum_required(VERSION 3.25)
project(bpm2d VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()
# The libraries end up in the C API's and the Python module's shared objects too:
# position-independent, and only the declared API visible from them.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
include(GNUInstallDirs)

# What to build. An embedding project (add_subdirectory, or find_package on an install)
# needs only the engine; the command, tests, bench and Python module are for this tree.
# Native by default in this tree: every user builds from source (tools/setup.sh), and it
# is worth 1.6x on the contact pass (bench/README.md). OFF gives portable libraries.
option(BPM_NATIVE "Optimise for this machine's CPU (-march=native)" ${PROJECT_IS_TOP_LEVEL})
option(BPM_REAL_FLOAT "Use float instead of double for Real" OFF)
option(BPM_REFERENCE_PRECISION "Every force slot, net force and strength stored in Real (the reference build)" OFF)
# A portable build carries the step loop for x86-64-v3 and -v4 too and runs the highest
# level the CPU has (engine/isa_dispatch.cpp); the same bits at every level.
set(_dispatch_default OFF)
if(NOT BPM_NATIVE AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(_dispatch_default ON)
endif()
option(BPM_ISA_DISPATCH "Portable build: run-time dispatch of the step loop to x86-64-v3 / v4" ${_dispatch_default})
if(BPM_ISA_DISPATCH AND (BPM_NATIVE OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU"))
  message(WARNING "BPM_ISA_DISPATCH needs a portable GCC build (BPM_NATIVE=OFF, g++): turned off")
  set(BPM_ISA_DISPATCH OFF)
endif()
option(BPM_WITH_IO "HDF5 run files and checkpoints (bpm2d::io)" ${PROJECT_IS_TOP_LEVEL})
option(BPM_WITH_VDB "OpenVDB export in bpm2d::io (when OpenVDB is found)" ON)
option(BPM_BUILD_TOOLS "The bpm2d command (needs toml++ and CLI11)" ${PROJECT_IS_TOP_LEVEL})
option(BPM_BUILD_CAPI "The C API, libbpm2d_c (needs BPM_WITH_IO)" ON)
option(BPM_BUILD_PYTHON "The Python module (needs pybind11)" ${PROJECT_IS_TOP_LEVEL})
option(BPM_BUILD_BENCH "The benchmark harness bpm2d-bench" ${PROJECT_IS_TOP_LEVEL})
option(BPM_BUILD_TESTS "The Catch2 tests" ${PROJECT_IS_TOP_LEVEL})
option(BPM_CUDA_CHECK "Compile every kernel as CUDA device code when nvcc is found" ${PROJECT_IS_TOP_LEVEL})
option(BPM_LAYER_CHECK "Compile each layer's headers against only what it may see" ${PROJECT_IS_TOP_LEVEL})
option(BPM_INSTALL "Install rules and the package config" ${PROJECT_IS_TOP_LEVEL})
# Issue #16: a sanitizer build of the whole tree (tools/sanitize.sh: address,undefined)
# and the libFuzzer harness over the input readers (tools/fuzz.sh; needs clang).
set(BPM_SANITIZE "" CACHE STRING "Sanitizers for every object, e.g. address,undefined (empty: none)")
option(BPM_FUZZ "The libFuzzer harness bpm2d-fuzz-inputs (clang; instruments every object)" OFF)
if(BPM_SANITIZE)
  add_compile_options(-fsanitize=${BPM_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${BPM_SANITIZE})
endif()
if(BPM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Tools that plot or read HDF5 need Debian's python (matplotlib, h5py), not a bare one.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python with matplotlib and h5py")
endif()
find_package(Python3 COMPONENTS Interpreter)
if(BPM_WITH_IO)
  find_package(HDF5 REQUIRED COMPONENTS C CXX)
  find_package(nlohmann_json 3 REQUIRED)  # summary.json (header-only)
  if(BPM_WITH_VDB)
    # Debian's OpenVDB 10 ships only FindOpenVDB.cmake, in the multiarch library folder.
    file(GLOB _openvdb_modules /usr/lib/*/cmake/OpenVDB /usr/local/lib/cmake/OpenVDB /usr/lib/cmake/OpenVDB)
    list(APPEND CMAKE_MODULE_PATH ${_openvdb_modules})
    find_package(OpenVDB QUIET)
    if(NOT OpenVDB_FOUND)
      message(STATUS "bpm2d: OpenVDB not found: the .vdb export is left out")
      set(BPM_WITH_VDB OFF)
    endif()
  endif()
else()
  set(BPM_WITH_VDB OFF)
  set(BPM_BUILD_CAPI OFF)
  set(BPM_BUILD_TOOLS OFF)
  set(BPM_BUILD_PYTHON OFF)
  set(BPM_BUILD_BENCH OFF)
  set(BPM_BUILD_TESTS OFF)
endif()
if(BPM_BUILD_TOOLS OR BPM_BUILD_PYTHON)
  find_package(tomlplusplus REQUIRED)
endif()
if(BPM_BUILD_TOOLS OR BPM_BUILD_BENCH)
  find_package(CLI11 REQUIRED)
endif()
if(BPM_BUILD_PYTHON)
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(NOT pybind11_FOUND OR NOT Python3_Development.Module_FOUND)
    message(STATUS "bpm2d: pybind11 or the Python headers not found: the Python module is left out")
    set(BPM_BUILD_PYTHON OFF)
  endif()
endif()
if(BPM_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
endif()

# Warnings and -march=native for this tree's own objects (never passed to a consumer).
add_library(bpm_options INTERFACE)
# The kernels' loops vectorise only if the compiler may evaluate both sides of a select:
# no errno from sqrt (bpm2d never reads it) and no trapping floating point (IEEE
# non-stop arithmetic; no reassociation, so results are unchanged).
target_compile_options(bpm_options INTERFACE -Wall -Wextra -fno-math-errno -fno-trapping-math)
if(BPM_NATIVE)
  target_compile_options(bpm_options INTERFACE -march=native)
  # GCC tunes recent Intel cores against gathers and for 256-bit vectors; the contact
  # pass gathers its discs and is fastest in 512-bit vectors (bench/README.md).
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag("-march=native -mprefer-vector-width=512 -mtune-ctrl=use_gather" BPM_HAS_WIDE_GATHER)
  if(BPM_HAS_WIDE_GATHER AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(bpm_options INTERFACE -mprefer-vector-width=512 -mtune-ctrl=use_gather)
  endif()
endif()

# Code that runs once per run or per sample (the command line, the scene reader, the
# OpenVDB export) builds at -O1 in a Release build: it is template-heavy (CLI11, toml++,
# nlohmann::json, OpenVDB) and a third of its compile time goes to -O3's optimisation of
# code no run spends time in; the set-up then fits in 4 minutes on 2 cores (issue #39).
set(BPM_COLD_CODE_OPTIONS $<$<CONFIG:Release>:-O1>)

# Header-only kernels: no dependencies, so they compile for host and device alike. The
# Real type is part of the interface: a consumer compiles with the library's.
add_library(bpm_kernels INTERFACE)
add_library(bpm::kernels ALIAS bpm_kernels)
target_include_directories(bpm_kernels INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bpm2d>)
target_compile_features(bpm_kernels INTERFACE cxx_std_20)
# BPM_SIMD loops (kernels/config.hpp): OpenMP's simd construct without its runtime.
target_compile_options(bpm_kernels INTERFACE $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-fopenmp-simd>)
# The same bits on every CPU (docs/physics-notes.md "Reproducibility"): GCC fuses a * b + c
# into one FMA wherever the target has FMA (its default for C++ is -ffp-contract=fast),
# so a -march=native build and a portable one rounded differently and parted after a
# few thousand steps. Off for every object that compiles the kernels, consumers too.
target_compile_options(bpm_kernels INTERFACE $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-ffp-contract=off>)
if(BPM_REAL_FLOAT)
  target_compile_definitions(bpm_kernels INTERFACE BPM_REAL_FLOAT)
endif()
if(BPM_REFERENCE_PRECISION)
  target_compile_definitions(bpm_kernels INTERFACE BPM_REFERENCE_PRECISION)
endif()

set(BPM_PUBLIC_ENGINE_HEADERS
  engine/column_types.hpp engine/error.hpp engine/fields.hpp engine/isa.hpp engine/material.hpp
  engine/simulation.hpp engine/stop_request.hpp engine/types.hpp engine/version.hpp)
set(BPM_PUBLIC_IO_HEADERS
  engine/io/checkpoint.hpp engine/io/packing_file.hpp engine/io/run_file.hpp
  engine/io/summary_json.hpp engine/io/vdb_export.hpp engine/io/vtp_writer.hpp)
if(BPM_LAYER_CHECK)
  include(cmake/LayerCheck.cmake)
endif()
add_subdirectory(engine)
add_subdirectory(specimens)
if(BPM_WITH_IO)
  add_subdirectory(engine/io)
endif()
if(BPM_BUILD_CAPI)
  add_subdirectory(tools/capi capi)
endif()
if(BPM_BUILD_TOOLS OR BPM_BUILD_PYTHON)
  add_subdirectory(tools)
endif()
if(BPM_BUILD_PYTHON)
  add_subdirectory(tools/python python)
endif()
if(BPM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(BPM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BPM_BUILD_TOOLS AND (BPM_FUZZ OR BPM_BUILD_TESTS))
  add_subdirectory(tests/fuzz)
endif()
if(BPM_CUDA_CHECK)
  include(cmake/CudaKernelCheck.cmake)
endif()
# What `bpm2d info` reports of this build (issue #39 item 4).
if(TARGET bpm2d)
  set(_cuda_check OFF)
  if(BPM_CUDA_CHECK AND BPM_NVCC)
    set(_cuda_check "ON (${BPM_NVCC})")
  endif()
  target_compile_definitions(bpm2d PRIVATE
    BPM_BUILD_OPTIONS="build type ${CMAKE_BUILD_TYPE}, BPM_NATIVE ${BPM_NATIVE}, BPM_ISA_DISPATCH ${BPM_ISA_DISPATCH}, OpenVDB export ${BPM_WITH_VDB}, CUDA device check ${_cuda_check}")
endif()
if(BPM_INSTALL)
  include(cmake/Install.cmake)
endif()
