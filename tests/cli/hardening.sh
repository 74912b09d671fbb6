#!/usr/bin/env bash
# Issue #16: each numbered finding as a regression, with its exit code and a fragment
# of its message. Counted at the end; any miss fails the test.
set -uo pipefail
bin=$(realpath "$1") py=$2
dir=$(mktemp -d)
cleanup() { mountpoint -q "$dir/tmpfs" 2>/dev/null && umount "$dir/tmpfs"; rm -rf "$dir"; }
trap cleanup EXIT
source "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/expect_lib.sh"
cd "$dir"
packing_scene() {  # packing_scene NAME CSV [test kind] [extra [bonds] lines]
  cat > "$1.toml" <<T
[specimen]
shape = "file"
packing_file = "$2"
${4:-}
[test]
kind = "${3:-none}"
[run]
steps = 10
T
}
small="--width 3 --height 6 --quiet --no-pictures"

# 1. Far collinear disc: length_error in the cell grid; now a bounded coordinate.
printf '0,0,0.001\n0.002,0,0.001\n1e30,0,1e-3\n' > far.csv; packing_scene far far.csv
expect "1 far disc" 2 "far.csv:3: x = 1e+30: is out of range" "$bin" run far.toml --out o_far
# 1. Engine side: a far disc on the line of the others bins in a thin grid (no abort).
printf '0,0,0.001\n0.002,0,0.001\n9000,0,1e-3\n' > far2.csv; packing_scene far2 far2.csv
expect "1 far disc in range" 0 "completed" "$bin" run far2.toml --out o_far2 --no-pictures

# 2. An HDF5 packing of 2-D datasets overflowed the heap (two dims into one hsize_t).
"$py" -c "
import h5py, numpy as np
with h5py.File('p2d.h5', 'w') as f:
    f['x'] = np.zeros((3, 2)); f['y'] = np.zeros((3, 2)); f['radius'] = np.full((3, 2), 1e-3)
"
packing_scene p2d p2d.h5
expect "2 2-D HDF5 packing" 2 "dataset /x: is not one-dimensional" "$bin" run p2d.toml --out o_p2d

# 3. Shell injection through --out: the pictures run by argument vector, not a shell.
packing_scene inj far2.csv
"$bin" run inj.toml --out "$dir/x\$(touch $dir/pwned)" >/dev/null 2>&1
[[ ! -e $dir/pwned ]] && ok "3 no shell injection through --out" || bad "3 --out ran a command"

# 4. Disk full: a 200 KiB tmpfs where the machine allows mounting one ...
mkdir -p tmpfs
if mount -t tmpfs -o size=200k tmpfs tmpfs 2>/dev/null; then
  expect "4 disk full (tmpfs)" 1 "disk full / write failed: tmpfs/o/run.h5.tmp" "$bin" ucs $small --out tmpfs/o
  # No final name on a broken file: whatever carries a final name is whole.
  if "$py" - tmpfs/o <<'PY'
import json, os, sys, h5py
d = sys.argv[1]
for name in os.listdir(d):
    p = os.path.join(d, name)
    if name.endswith(".tmp"): continue
    if name == "summary.json": json.load(open(p))
    if name == "run.h5": h5py.File(p, "r").close()
    if name == "run.xmf": assert open(p).read().rstrip().endswith("</Xdmf>")
assert "run.h5" not in os.listdir(d) and "summary.json" not in os.listdir(d), os.listdir(d)
PY
  then ok "4 disk full leaves only temporary names"; else bad "4 disk full left a broken final file"; fi
  umount tmpfs
else
  echo "skip 4 tmpfs (cannot mount here; the injected failures below cover it)"
fi
# ... and a write failure injected at each output's commit.
for f in run.h5 run.xmf summary.json series.pvd; do
  BPM2D_INJECT_WRITE_FAILURE=$f expect "4 write failure $f" 1 "disk full / write failed: o_w_$f/$f.tmp" \
    "$bin" ucs $small --vtp --out o_w_$f
  [[ ! -e o_w_$f/$f ]] && ok "4 no final $f" || bad "4 a final $f after its write failed"
done

BPM2D_INJECT_WRITE_FAILURE=failure_pattern.png expect "4 write failure failure_pattern.png" 1 \
  "disk full / write failed" "$bin" ucs --width 3 --height 6 --quiet --out o_w_png
[[ ! -e o_w_png/failure_pattern.png ]] && ok "4 no final failure_pattern.png" || bad "4 a final picture after its write failed"

# 5. A reused --out is refused; --overwrite removes the previous run's files first.
"$bin" ucs $small --vtp --out o_reuse >/dev/null 2>&1
expect "5 reused --out" 2 "holds a previous run" "$bin" ucs $small --out o_reuse
expect "5 --overwrite" 0 "" "$bin" ucs $small --out o_reuse --overwrite
ls o_reuse | grep -q "\.vtp$" && bad "5 stale VTP files kept" || ok "5 stale VTP files removed"
# 5/9. Two runs on one folder: the second names the first.
(flock o_reuse/.bpm2d.lock sleep 5) & sleep 0.5
expect "9 two runs, one --out" 2 "another bpm2d run" "$bin" ucs $small --out o_reuse --overwrite
wait
# 5. A run stopped during genesis still writes summary.json saying so.
"$bin" ucs --width 25 --height 50 --quiet --no-pictures --out o_gen & pid=$!
sleep 1; kill -TERM $pid; wait $pid; rc=$?
if [[ $rc -eq 143 ]] && grep -q '"status": "interrupted"' o_gen/summary.json; then ok "5 SIGTERM in genesis: exit 143, summary"
else bad "5 SIGTERM in genesis: exit $rc, $(cat o_gen/summary.json 2>&1 | head -3)"; fi

# 6. Non-finite values: a one-disc UCS ends failed, and no file holds NaN.
printf '0,0,0.001\n' > one.csv; packing_scene one one.csv ucs
expect "6 one-disc UCS" 1 "non-finite value" "$bin" run one.toml --out o_one --no-pictures
"$py" - o_one <<'PY' && ok "6 no NaN in the failed run's files" || bad "6 NaN written"
import json, sys, h5py, numpy as np
d = sys.argv[1]
assert json.load(open(d + "/summary.json"))["status"] == "failed"
bad = []
def visit(name, o):
    if isinstance(o, h5py.Dataset) and o.dtype.kind == "f" and not np.isfinite(o[()]).all(): bad.append(name)
with h5py.File(d + "/run.h5", "r") as f: f.visititems(visit)
assert not bad, bad
PY
printf '[material]\npb_radius_multiplier = 1e-308\n[specimen]\nshape = "rectangle"\nwidth = "3 mm"\nheight = "6 mm"\n' > lam.toml
expect "6 lambda 1e-308" 2 "[material] pb_radius_multiplier = 1e-308: must be >= 0.001; give a value in [0.001, 100]" "$bin" check lam.toml
printf '[material]\ncontact_modulus = "1e-300 Pa"\n[specimen]\nshape = "rectangle"\nwidth = "3 mm"\nheight = "6 mm"\n' > mod.toml
expect "6 extreme modulus" 2 "contact_modulus" "$bin" check mod.toml

# 7. Silent acceptance: a first line that is not names, trailing fields, bad bond ids,
# a missing packing in `check`.
printf '0,0,0.001 junk\n0.002,0,0.001\n' > head.csv; packing_scene head head.csv
expect "7 first line not a header" 2 "head.csv:1: radius = 0.001 junk: is not a number" "$bin" run head.toml --out o_head
printf '0,0,abc\n0.002,0,0.001\n' > head2.csv; packing_scene head2 head2.csv
expect "7 first line that does not parse" 2 "head2.csv:1: radius = abc: is not a number" "$bin" check head2.toml
printf 'x,y,radius\n0,0,0.001\n0.002,0,0.001,1,zz\n' > tail.csv; packing_scene tail tail.csv
expect "7 trailing garbage" 2 "tail.csv:3: has 5 fields; expected 3, as the header names" "$bin" check tail.toml
printf 'a,b\n' > nobonds.csv; packing_scene nob tail.csv none "[bonds]
mode = \"file\"
file = \"nobonds.csv\""
printf 'x,y,radius\n0,0,0.001\n0.002,0,0.001\n' > two.csv; sed -i 's/tail.csv/two.csv/' nob.toml
expect "7 bonds file without pairs" 2 "nobonds.csv: holds no pair" "$bin" run nob.toml --out o_nob
printf 'a,b\nq,r\n' > badids.csv; sed 's/nobonds.csv/badids.csv/' nob.toml > badids.toml
expect "7 bonds file of bad ids" 2 "badids.csv:2: a = q: is not a number" "$bin" run badids.toml --out o_badids
packing_scene missing nothere.csv
expect "7 check a missing packing" 2 "nothere.csv: does not exist" "$bin" check missing.toml

# 8. Hangs and overflows.
expect "8 check /dev/zero" 2 "is not a regular file" "$bin" check /dev/zero
expect "8 tiny time-step factor (flag)" 2 "--timestep-factor" "$bin" ucs $small --timestep-factor 1e-5 --out o_tf
printf '[specimen]\nshape = "rectangle"\nwidth = "3 mm"\nheight = "6 mm"\n[run]\ntimestep_factor = 1e-5\n' > tf.toml
expect "8 tiny time-step factor (scene)" 2 "[run] timestep_factor = 1e-05: must be >= 0.001" "$bin" check tf.toml
expect "8 tiny velocity" 2 "the test needs about" "$bin" ucs $small --velocity 1e-9 --out o_v
packing_scene frames two.csv none "[output]
frames_every = 9223372036854775807"
sed -i 's/^\[output\]/[bonds]\nmode = "none"\n[output]/' frames.toml
expect "8 frames_every = 2^63 - 1" 0 "completed" "$bin" run frames.toml --out o_frames --no-pictures
expect "8 seed above 2^64 - 1" 2 "is above 18446744073709551615" "$bin" ucs $small --seed 18446744073709551616 --out o_s
expect "8 negative seed" 2 "is not an unsigned integer" "$bin" ucs $small --seed -1 --out o_s
expect "8 seed 2^64 - 1" 0 "" "$bin" ucs $small --seed 18446744073709551615 --out o_smax
grep -q '"seed": 18446744073709551615,' o_smax/summary.json && ok "8 seed stored as an integer" || bad "8 seed: $(grep seed o_smax/summary.json)"

# 9. Codes and diagnoses.
printf '0,0,0.001\n0.0005,0,0.001\n' > ov.csv; packing_scene ov ov.csv
expect "9 overlapping packing" 2 "overlap by 1.5 of the smaller radius" "$bin" run ov.toml --out o_ov
printf '[material]\ndensity = "1e-20 kg/m3"\n[specimen]\nshape = "rectangle"\nwidth = "3 mm"\nheight = "6 mm"\n' > dens.toml
expect "9 tiny density" 2 "[material] density = \"1e-20 kg/m3\": must be >= 1" "$bin" run dens.toml --out o_dens --no-pictures
# A fixed step far below the stable one: refused by the step count it implies, naming the step.
printf '[specimen]\nshape = "rectangle"\nwidth = "3 mm"\nheight = "6 mm"\n[run]\nfixed_timestep = 1e-300\n' > dt.toml
expect "9 tiny fixed time step" 2 "the test needs about" "$bin" run dt.toml --out o_dt --no-pictures
expect "9 --checkpoint into no folder" 2 "--checkpoint = /nonexistent/x.h5: folder /nonexistent does not exist" \
  "$bin" ucs $small --checkpoint /nonexistent/x.h5 --out o_ck
[[ ! -e o_ck/run.h5 && ! -e o_ck/run.h5.tmp ]] && ok "9 refused before the run" || bad "9 the run started"

echo "$pass passed, $fails failed"
[[ $fails -eq 0 ]]
