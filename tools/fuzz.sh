#!/usr/bin/env bash
# The libFuzzer job of issue #16: builds bpm2d-fuzz-inputs with clang, ASan and UBSan
# into build-fuzz/, fuzzes the scene parser and the packing / bond readers for SECONDS
# (default 60) from a corpus of the example scenes and tests/fuzz/corpus, then replays
# tests/fuzz/regressions. Exits non-zero on any finding (its reproducer is kept in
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
cmake --build build-fuzz --target bpm2d-fuzz-inputs -j "$(nproc)" >> build-fuzz/build.log
rm -rf build-fuzz/corpus build-fuzz/findings && mkdir -p build-fuzz/corpus build-fuzz/findings
cp specimens/scenes/*.toml tests/fuzz/corpus/* build-fuzz/corpus/
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
rc=0
build-fuzz/bin/bpm2d-fuzz-inputs build-fuzz/corpus -max_total_time="$seconds" -max_len=8192 \
  -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 -artifact_prefix=build-fuzz/findings/ \
  > build-fuzz/fuzz.log 2>&1 || rc=$?
grep -E "^#[0-9]+ +(INITED|DONE)" build-fuzz/fuzz.log || true
[[ $rc -eq 0 ]] || { echo "fuzz: a finding (exit $rc); reproducer in build-fuzz/findings/"; tail -60 build-fuzz/fuzz.log; exit 1; }
build-fuzz/bin/bpm2d-fuzz-inputs tests/fuzz/regressions/*
grep -E "stat::number_of_executed_units|stat::average_exec_per_sec" build-fuzz/fuzz.log
