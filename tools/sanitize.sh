#!/usr/bin/env bash
# The default test run under AddressSanitizer and UndefinedBehaviorSanitizer (issue #16):
# builds the tree into build-asan/ with -fsanitize=address,undefined (every object;
# any report is fatal) and runs the same ctest selection as README.md there. The
# Python module is left out (a sanitized extension needs libasan preloaded into the
# interpreter), and so is the consumer-project packaging test (below). Run as `ctest --test-dir build -L sanitize` or directly.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p build-asan
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBPM_SANITIZE=address,undefined \
  -DBPM_BUILD_PYTHON=OFF -DBPM_CUDA_CHECK=OFF -DBPM_LAYER_CHECK=OFF -DPython3_EXECUTABLE=/usr/bin/python3 > build-asan/build.log
cmake --build build-asan -j "$(nproc)" >> build-asan/build.log
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_container_overflow=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# consumer_project builds an outside project against the installed libraries without the
# sanitizer runtime (a packaging test, run in the plain build).
ctest --test-dir build-asan --output-on-failure -j 2 -LE "validation|bench|sanitize" -E consumer_project
