#!/usr/bin/env bash
# SIGINT, SIGTERM and SIGHUP stop a run cleanly (issue #16 item 5): exit 128 + signal
# (130, 143, 129), summary.json "interrupted" without a strength or a modulus, run.h5
# readable, and no lock or temporary file left behind.
set -uo pipefail
bin=$1 py=$2
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
fails=0
for pair in INT:130 TERM:143 HUP:129; do
  sig=${pair%%:*} want=${pair##*:}
  out=$root/$sig
  "$bin" ucs --width 12 --height 24 --out "$out" --quiet --no-pictures &
  pid=$!
  for _ in $(seq 600); do [[ -e $out/run.h5.tmp ]] && break; sleep 0.1; done
  sleep 1
  kill -$sig $pid
  wait $pid; rc=$?
  if [[ $rc -ne $want ]]; then echo "FAIL SIG$sig: exit code $rc, wanted $want"; fails=$((fails + 1)); continue; fi
  if ! "$py" - "$out" <<'PY'
import json, os, sys
import h5py
out = sys.argv[1]
s = json.load(open(os.path.join(out, "summary.json")))
assert s["status"] == "interrupted", s["status"]
for key in ("peak_stress_pa", "ucs_pa", "youngs_modulus_pa", "poisson_ratio", "strain_at_peak"):
    assert key not in s, key
assert isinstance(s["seed"], int) and isinstance(s["steps"], int), (s["seed"], s["steps"])
left = [f for f in os.listdir(out) if f.endswith(".tmp") or f == ".bpm2d.lock"]
assert not left, left
with h5py.File(os.path.join(out, "run.h5"), "r") as f:
    n = len(f["history/step"])
    frames = list(f["frames"].keys())
    assert n > 0 and len(frames) >= 2, (n, frames)
print("interrupted run readable:", n, "history rows,", len(frames), "frames")
PY
  then echo "FAIL SIG$sig: outputs"; fails=$((fails + 1)); else echo "ok   SIG$sig: exit $rc"; fi
done
exit $fails
