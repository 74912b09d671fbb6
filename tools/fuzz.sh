#!/usr/bin/env bash
# The libFuzzer job of issues #16 and #38: builds the fuzz targets with clang, ASan and
# UBSan into build-fuzz/ and fuzzes each for SECONDS (default 60): bpm2d-fuzz-inputs (the
# scene parser and the CSV packing / bond readers, from the example scenes and
# tests/fuzz/corpus), bpm2d-fuzz-packing (the HDF5 packing reader) and
# bpm2d-fuzz-checkpoint (the checkpoint loader and resume state, then 20 steps), each
# from its tests/fuzz/corpus_<target> with a structure-aware mutator; then replays the
# regressions. Exits non-zero on any finding (its reproducer is kept in
# build-fuzz/findings/). Usage: bash tools/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
for p in clang libclang-rt-14-dev; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends clang libclang-rt-14-dev
    break
  fi
done
mkdir -p build-fuzz
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_COMPILER=clang -DBPM_FUZZ=ON -DBPM_SANITIZE=address,undefined -DBPM_WITH_VDB=OFF \
  -DBPM_BUILD_PYTHON=OFF -DBPM_BUILD_BENCH=OFF -DBPM_BUILD_TESTS=OFF -DBPM_BUILD_CAPI=OFF \
  -DBPM_CUDA_CHECK=OFF -DBPM_LAYER_CHECK=OFF -DBPM_INSTALL=OFF -DBPM_NATIVE=OFF > build-fuzz/build.log
cmake --build build-fuzz --target bpm2d-fuzz-inputs bpm2d-fuzz-packing bpm2d-fuzz-checkpoint -j "$(nproc)" >> build-fuzz/build.log
rm -rf build-fuzz/corpus* build-fuzz/findings && mkdir -p build-fuzz/corpus build-fuzz/findings
cp specimens/scenes/*.toml tests/fuzz/corpus/* build-fuzz/corpus/
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp
status=0
# HDF5 itself allocates what a damaged file's headers claim (a local heap of 2.7 GB in a
# 4 KB file) and fails on the short read that follows, touching little of it: such an
# allocation is what glibc's malloc would grant or refuse (allocator_may_return_null),
# not a finding; what bpm2d's own reads may allocate is bounded (engine/io/h5_limits.hpp),
# and the memory actually used stays under -rss_limit_mb.
fuzz() {  # fuzz TARGET CORPUS MAX_LEN
  local rc=0
  mkdir -p "build-fuzz/findings/$1"
  ASAN_OPTIONS=$ASAN_OPTIONS:allocator_may_return_null=1 \
  build-fuzz/bin/bpm2d-fuzz-$1 "$2" -max_total_time="$seconds" -max_len="$3" -rss_limit_mb=2048 \
    -malloc_limit_mb=1048576 -timeout=20 \
    -print_final_stats=1 -artifact_prefix="build-fuzz/findings/$1/" > "build-fuzz/fuzz-$1.log" 2>&1 || rc=$?
  grep -E "^#[0-9]+ +(INITED|DONE)" "build-fuzz/fuzz-$1.log" | sed "s/^/$1: /" || true
  if [[ $rc -ne 0 ]]; then
    echo "fuzz $1: a finding (exit $rc); reproducer in build-fuzz/findings/$1/"
    tail -60 "build-fuzz/fuzz-$1.log"
    status=1
  fi
  grep -E "stat::number_of_executed_units|stat::average_exec_per_sec" "build-fuzz/fuzz-$1.log" | sed "s/^/$1: /"
}
fuzz inputs build-fuzz/corpus 8192
for t in packing checkpoint; do
  mkdir -p "build-fuzz/corpus_$t" && cp "tests/fuzz/corpus_$t"/* "build-fuzz/corpus_$t/"
  fuzz "$t" "build-fuzz/corpus_$t" 1048576
done
[[ $status -eq 0 ]] || exit 1
build-fuzz/bin/bpm2d-fuzz-inputs tests/fuzz/regressions/*
for t in packing checkpoint; do build-fuzz/bin/bpm2d-fuzz-$t "tests/fuzz/regressions_$t"/* "tests/fuzz/corpus_$t"/*; done
