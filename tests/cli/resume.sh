#!/usr/bin/env bash
# bpm2d resume (issue #17 item 4): a 6 x 12 mm UCS checkpointed mid-test by
# --checkpoint-every, resumed from a checkpoint before its peak (on 1 thread, and in two
# legs through resume --steps), ends with the straight run's summary.json in every field
# but the timings (and the thread count asked for), and run.h5 holds the straight run's
# whole history; checkpoints that cannot be resumed are refused with exit 2.
set -euo pipefail
bin=$1 py=$2
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
ucs=(ucs --width 6 --height 12 --no-pictures --quiet)
"$bin" "${ucs[@]}" --out "$d/straight" --checkpoint "$d/final.h5" --checkpoint-every 20000
mapfile -t mid < <(ls "$d"/final_step*.h5)
((${#mid[@]} >= 3)) || { echo "expected 3 or more mid-test checkpoints, got ${#mid[@]}"; exit 1; }
"$bin" resume "${mid[1]}" --out "$d/resumed" --threads 1 --no-pictures --quiet
"$bin" resume "${mid[0]}" --steps 25000 --checkpoint "$d/paused.h5" --out "$d/leg1" --no-pictures --quiet
grep -q '"status": "paused"' "$d/leg1/summary.json"
"$bin" resume "$d/paused.h5" --until-stop --out "$d/leg2" --no-pictures --quiet
# Quasi-static loading carries its controller's state (speed, fast phase) across too.
# (the first checkpoint, 6000 steps in, is taken while the platens still move fast)
"$bin" "${ucs[@]}" --loading quasi_static --out "$d/qs" --checkpoint "$d/qs.h5" --checkpoint-every 6000
mapfile -t qs_mid < <(ls "$d"/qs_step*.h5)
"$bin" resume "${qs_mid[0]}" --out "$d/qs_resumed" --no-pictures --quiet

"$py" - "$d" <<'PY'
import json, os, sys
import h5py, numpy as np
d = sys.argv[1]
timing = {"wall_time_s", "particle_steps_per_s"}
for base, run, threads in (("straight", "resumed", 1), ("straight", "leg2", None), ("qs", "qs_resumed", None)):
    straight = json.load(open(os.path.join(d, base, "summary.json")))
    assert straight["status"] == "completed" and straight["peak_stress_pa"] > 0
    threads = threads or straight["threads"]
    if base == "qs":  # the controller's state is in play: it ran fast, then came back
        assert straight["loading_quasi_static"] is True and "fast_phase_end_strain" in straight, straight
    s = json.load(open(os.path.join(d, run, "summary.json")))
    assert set(s) == set(straight), (run, set(s) ^ set(straight))
    for k, v in straight.items():
        if k in timing:
            continue
        expect = threads if k == "threads" else v
        assert s[k] == expect, (run, k, s[k], expect)
    with h5py.File(os.path.join(d, base, "run.h5"), "r") as a, h5py.File(os.path.join(d, run, "run.h5"), "r") as b:
        assert sorted(a["history"].keys()) == sorted(b["history"].keys())
        for k in a["history"].keys():
            assert np.array_equal(a["history"][k][:], b["history"][k][:]), (run, k)
    print(run, "equals the straight run: peak", s["peak_stress_pa"], "E", s["youngs_modulus_pa"], "steps", s["steps"])
PY

# Refused, exit 2, naming the problem: a final checkpoint, a missing file, --steps with
# nowhere to save, a test that cannot be checkpointed mid-test.
expect_refusal() {
  local what=$1; shift
  set +e
  out=$("$bin" "$@" 2>&1)
  rc=$?
  set -e
  [[ $rc -eq 2 ]] || { echo "$*: exit $rc, expected 2"; exit 1; }
  grep -q -- "$what" <<<"$out" || { echo "$*: message lacks '$what': $out"; exit 1; }
}
expect_refusal "holds no test state" resume "$d/final.h5" --out "$d/x1"
expect_refusal "no such file" resume "$d/missing.h5" --out "$d/x2"
expect_refusal "give --checkpoint FILE" resume "${mid[0]}" --steps 100 --out "$d/x3"
expect_refusal "cannot be checkpointed mid-test" biaxial --width 6 --height 12 --confining-stress 1 \
  --checkpoint "$d/b.h5" --checkpoint-every 1000 --out "$d/x4"
expect_refusal "needs --checkpoint FILE" "${ucs[@]}" --checkpoint-every 1000 --out "$d/x5"
for x in x1 x2 x3 x4 x5; do [[ ! -e $d/$x ]] || { echo "refused run left $x"; exit 1; }; done
echo "resume ok"
