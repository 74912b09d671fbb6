#!/usr/bin/env bash
# SIGINT during a run stops it cleanly: exit 1, status "interrupted", run.h5 readable.
set -uo pipefail
bin=$1 py=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$bin" ucs --width 12 --height 24 --out "$out" --quiet --no-pictures &
pid=$!
for _ in $(seq 600); do [[ -e $out/run.h5.tmp ]] && break; sleep 0.1; done
sleep 1
kill -INT $pid
wait $pid; rc=$?
[[ $rc -eq 1 ]] || { echo "exit code $rc, wanted 1"; exit 1; }
"$py" - "$out" <<'PY'
import json, os, sys
import h5py
out = sys.argv[1]
assert json.load(open(os.path.join(out, "summary.json")))["status"] == "interrupted"
with h5py.File(os.path.join(out, "run.h5"), "r") as f:
    n = len(f["history/step"])
    frames = list(f["frames"].keys())
    assert n > 0 and len(frames) >= 2, (n, frames)
print("interrupted run readable:", n, "history rows,", len(frames), "frames")
PY
