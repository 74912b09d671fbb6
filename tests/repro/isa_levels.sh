#!/usr/bin/env bash
# Same scene, same bits at every ISA level (docs/physics-notes.md "Reproducibility"):
# a 6x12 mm UCS from this build (-march=native by default) against a portable build of
# the command whose base level is x86-64-v2 (configured and built once under
# BUILD/repro-portable, then only rebuilt when sources change), run at its base level,
# at x86-64-v3 and at the CPU's best level, and once more at the base level with glibc's
# CPU dispatch masked (libm then takes its SSE2 bodies). summary.json and run.h5 are
# compared bit for bit (tools/repro/compare_runs.py). Also checks that each dispatched
# level's object exports nothing but its entry (cmake/IsaVariants.cmake).
# Usage: isa_levels.sh BPM2D PYTHON SOURCE_DIR BUILD_DIR
set -euo pipefail
bpm2d=$1 py=$2 src=$3 build=$4
port=$build/repro-portable
out=$build/repro-isa
rm -rf "$out"
mkdir -p "$out"

if [[ ! -f $port/build.ninja ]]; then
  cmake -S "$src" -B "$port" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE="$py" \
    -DBPM_NATIVE=OFF -DCMAKE_CXX_FLAGS=-march=x86-64-v2 -DBPM_BUILD_TESTS=OFF -DBPM_BUILD_PYTHON=OFF \
    -DBPM_BUILD_BENCH=OFF -DBPM_BUILD_CAPI=OFF -DBPM_CUDA_CHECK=OFF -DBPM_LAYER_CHECK=OFF -DBPM_INSTALL=OFF >/dev/null
fi
cmake --build "$port" --target bpm2d -j 2 >"$out/build.log" 2>&1 || { tail -30 "$out/build.log"; exit 1; }
portable=$port/bin/bpm2d

# Each level's object: one global symbol (its entry), no static constructors.
for level in v3 v4; do
  obj=$port/engine/isa_$level.o
  globals=$(nm --defined-only "$obj" | awk '$2 ~ /^[A-Zu]$/ {print $3}')  # global, weak or unique
  if [[ $globals != "bpm_step_isa_$level" ]]; then
    echo "FAIL: $obj exports more than its entry: $(echo "$globals" | head -5 | tr '\n' ' ')"
    exit 1
  fi
  if readelf -S "$obj" | grep -q init_array; then
    echo "FAIL: $obj has static constructors (they would run on every CPU)"
    exit 1
  fi
done

case_flags=(ucs --width 6 --height 12 --threads 2 --no-pictures --quiet)
run() {  # NAME ENV... -- BINARY
  local name=$1
  shift
  env "$@" "${case_flags[@]}" --out "$out/$name" >"$out/$name.log" 2>&1 || { cat "$out/$name.log"; exit 1; }
}
run native "$bpm2d"
run base BPM2D_ISA=base "$portable"
runs=(base)
best=$("$portable" info | sed -n 's/^step loop isa: \([^ ]*\).*/\1/p')
if [[ $best == x86-64-v3 || $best == x86-64-v4 ]]; then  # a CPU without AVX2 has only the base level
  run v3 BPM2D_ISA=x86-64-v3 "$portable"
  runs+=(v3)
fi
run best "$portable"
run base_libm_sse2 BPM2D_ISA=base GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX512F,-AVX2,-FMA,-AVX "$portable"
runs+=(best base_libm_sse2)

echo "portable build: $("$portable" info | grep -i 'isa')"
status=0
for name in "${runs[@]}"; do
  "$py" "$src/tools/repro/compare_runs.py" "$out/native" "$out/$name" || status=1
done
((status == 0)) && echo "isa_levels: native and the portable build at ${runs[*]} (best: $best) give the same bits"
exit $status
