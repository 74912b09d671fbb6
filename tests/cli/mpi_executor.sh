#!/usr/bin/env bash
# The MPI executor (issue #15 item 2): `mpirun -n 3 bpm2d study paper --quick --executor mpi`
# gives every case's summary.json as the local executor does (timings apart), and a
# worker rank killed mid-study is reported by mpirun, which ends the job instead of
# hanging, and leaves no run of that rank behind.
set -uo pipefail
bin=$(realpath "$1") py=$2 mpirun=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader
# Under the sanitizers (tools/sanitize.sh): OpenMPI's own allocations, left at MPI_Finalize
# in its libraries and plugins, are reported as leaks; leak checking is off for this test
# (the others check the engine's), address and undefined-behaviour checks stay on.
if [[ -n ${ASAN_OPTIONS:-} ]]; then export ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0"; fi
fails=0
study="study paper --quick --seeds 1 --no-report"
"$mpirun" --allow-run-as-root --oversubscribe -n 3 "$bin" $study --executor mpi --out mpi > mpi.log 2>&1 \
  || { echo "FAIL mpi study"; cat mpi.log; fails=$((fails + 1)); }
"$bin" $study --jobs 2 --out local > local.log 2>&1 || { echo "FAIL local study"; cat local.log; fails=$((fails + 1)); }
"$py" - <<'PY' || fails=$((fails + 1))
import glob, json
timing = {"wall_time_s", "particle_steps_per_s", "genesis_seconds"}
local = sorted(glob.glob("local/cases/*/summary.json"))
assert len(local) >= 8, local
for f in local:
    a = json.load(open(f))
    b = json.load(open(f.replace("local/", "mpi/", 1)))
    diff = [k for k in set(a) | set(b) if k not in timing and a.get(k) != b.get(k)]
    assert not diff, (f, diff)
s = json.load(open("mpi/study.json"))
assert all(c["exit_code"] == 0 for c in s["cases"]), s
print("mpi executor: %d cases, summaries identical to the local executor's" % len(local))
PY
# A worker rank killed while it runs a case: mpirun names it and ends the job.
"$mpirun" --allow-run-as-root --oversubscribe -n 3 "$bin" $study --executor mpi --out killed > killed.log 2>&1 &
job=$!
victim=""
for _ in $(seq 100); do
  sleep 0.2
  for p in $(pgrep -f "$bin study paper"); do
    r=$(tr '\0' '\n' < /proc/$p/environ 2>/dev/null | sed -n 's/^OMPI_COMM_WORLD_RANK=//p')
    [[ $r == 2 ]] && victim=$p
  done
  # rank 2 has started its first case once a child of it runs
  [[ -n $victim ]] && pgrep -P "$victim" > /dev/null && break
done
[[ -n $victim ]] && kill -9 "$victim"
ended=0
for _ in $(seq 60); do
  kill -0 $job 2>/dev/null || { ended=1; break; }
  sleep 1
done
wait $job; rc=$?
if [[ $ended -ne 1 || $rc -eq 0 ]] || ! grep -q "rank 2.*signal 9" killed.log; then
  echo "FAIL killed rank: ended $ended rc $rc"; cat killed.log; fails=$((fails + 1)); kill -9 $job 2>/dev/null
fi
sleep 1
if pgrep -f -- "--out killed/cases" > /dev/null; then echo "FAIL a killed rank's run goes on"; fails=$((fails + 1)); fi
echo "$fails failed"
[[ $fails -eq 0 ]]
