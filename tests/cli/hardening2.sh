#!/usr/bin/env bash
# Issue #38 (hardening II): each numbered finding as a regression with its exit code and
# a fragment of its message; hangs are caught by a timeout, crashes by their exit code.
# Counted at the end; any miss fails the test. Usage: hardening2.sh BPM2D PYTHON
set -uo pipefail
bin=$(realpath "$1") py=$2
dir=$(mktemp -d)
cleanup() {
  for m in "$dir"/tmpfs*; do mountpoint -q "$m" 2>/dev/null && umount "$m"; done
  rm -rf "$dir"
}
trap cleanup EXIT
source "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/expect_lib.sh"
cd "$dir"
packing_scene() {  # packing_scene NAME FILE [group]
  cat > "$1.toml" <<T
[specimen]
shape = "file"
packing_file = "$2"
packing_group = "${3:-/}"
[bonds]
mode = "none"
[test]
kind = "none"
[run]
steps = 10
T
}
small="--width 3 --height 6 --quiet --no-pictures"

# 1. An HDF5 packing declaring 2^40 (and 2^27) rows in 2 KB: refused before allocating.
"$py" - <<'PY'
import h5py, numpy as np
for name, n in (("huge", 2**40), ("big", 2**27)):
    with h5py.File(name + ".h5", "w") as f:
        for c in ("x", "y", "radius"):
            f.create_dataset(c, shape=(n,), dtype="f8", chunks=(1024,), fillvalue=1e-3)
PY
packing_scene huge huge.h5; packing_scene big big.h5
expect "1 packing of 2^40 rows" 2 "declares 1099511627776 rows" "$bin" check huge.toml
expect "1 packing of 2^27 rows" 2 "bytes of them; the file is damaged" "$bin" check big.toml

# 12. HDF5 integer columns must hold integers in range; CSV headers matched by name.
"$py" - <<'PY'
import h5py, numpy as np
for name, col, v in (("fixed_half", "fixed", 0.5), ("fixed_two", "fixed", 2), ("clump_half", "clump", 1.5)):
    with h5py.File(name + ".h5", "w") as f:
        f["x"] = np.array([0.0, 3e-3]); f["y"] = np.zeros(2); f["radius"] = np.full(2, 1e-3)
        f[col] = np.array([v, v])
PY
for c in fixed_half fixed_two clump_half; do packing_scene $c $c.h5; done
expect "12 HDF5 fixed = 0.5" 2 "fixed = 0.5: must be 0 or 1" "$bin" check fixed_half.toml
expect "12 HDF5 fixed = 2" 2 "fixed = 2: must be 0 or 1" "$bin" check fixed_two.toml
expect "12 HDF5 clump = 1.5" 2 "clump = 1.5: must be a whole number" "$bin" check clump_half.toml
printf 'x,y,r\n0,0,0.001\n' > r.csv; packing_scene r r.csv
expect "12 CSV header x,y,r" 2 "header column \"r\" is not one of x, y, radius, fixed" "$bin" check r.toml
printf 'x,y,radius,\n0,0,0.001\n' > comma.csv; packing_scene comma comma.csv
expect "12 CSV trailing comma" 2 "field 4 is empty" "$bin" check comma.toml
printf '0,,0.001\n' > empty.csv; packing_scene empty empty.csv
expect "12 CSV empty item" 2 "field 2 is empty" "$bin" check empty.toml
# radius,x,y: the columns by name (x = 5 mm, y = 7 mm, radius = 1 mm).
printf 'radius,x,y\n0.001,0.005,0.007\n0.001,0.008,0.007\n' > named.csv; packing_scene named named.csv
timeout 60 "$bin" run named.toml --out o_named --quiet --no-pictures >/dev/null 2>&1
if "$py" -c "
import h5py, sys
with h5py.File('o_named/run.h5') as f:
    g = f['frames'][sorted(f['frames'])[0]]
    x, y, r = g['x'][:], g['y'][:], g['radius'][:]
    assert abs(r[0] - 1e-3) < 1e-12 and abs(sorted(x)[0] - 5e-3) < 1e-6 and abs(y[0] - 7e-3) < 1e-6, (x, y, r)
"; then ok "12 CSV radius,x,y read by name"; else bad "12 CSV radius,x,y misread"; fi

# 2, 6, 8. Damaged checkpoints: each refused with exit 2, naming the file and the field.
timeout 300 "$bin" ucs --width 6 --height 12 --threads 1 --quiet --no-pictures --frames 2 --out o_ck \
  --checkpoint ck.h5 --checkpoint-every 3000 >/dev/null 2>&1
ck=$(ls ck_step*.h5 2>/dev/null | head -1)
if [[ -z $ck ]]; then bad "2 no checkpoint to damage"; else
  "$py" - "$ck" <<'PY'
import sys, shutil, h5py, numpy as np
src = sys.argv[1]
def make(name, edit):
    shutil.copy(src, name + ".h5")
    with h5py.File(name + ".h5", "r+") as f:
        edit(f)
def set_ds(path, k, v):
    def edit(f):
        d = f[path][:]; d[k] = v; f[path][...] = d
    return edit
def set_attr(group, key, v, dtype=None):
    def edit(f):
        a = f[group].attrs
        a[key] = np.array(v, dtype=dtype or a[key].dtype)
    return edit
def dup_id(f):
    d = f["particles/id"][:]; d[1] = d[0]; f["particles/id"][...] = d
def neg_radius(f):
    d = f["particles/radius"][:]; d[0] = -d[0]; f["particles/radius"][...] = d
def swap_scene(f):
    t = f["extras"].attrs["scene_text"]
    t = t.decode() if isinstance(t, bytes) else t
    f["extras"].attrs["scene_text"] = t.replace('kind = "ucs"', 'kind = "none"')
make("next_id0", set_attr("particles", "next_id", 0))
make("contact_i", set_ds("contacts/i", 0, 100000))
make("wall_p", set_ds("wall_contacts/p", 0, 2**30))
make("dt0", set_attr("state", "dt", 0.0))
make("neg_radius", neg_radius)
make("dup_id", dup_id)
make("bond_state9", set_ds("contacts/bond_state", 0, 9))
make("step0_nan", set_attr("extras", "run.step0", np.nan, "f8"))
make("timestep_nan", set_attr("extras", "run.timestep", np.nan, "f8"))
make("loading77", set_attr("extras", "test.loading_mode", 77.0, "f8"))
make("loading0", set_attr("extras", "test.loading_mode", 0.0, "f8"))
make("dt_huge", set_attr("state", "dt", 1e300))
make("threads_neg", set_attr("settings", "threads", -5))
make("index_1e9", set_ds("contacts/j", 0, 10**9))
make("scene_kind", swap_scene)
make("series_nan", set_ds("extras/series/stress", 1, np.nan))
make("wall_nan", set_ds("walls/x0", 0, np.nan))
PY
  while read -r name pattern; do
    expect "2/6/8 checkpoint $name" 2 "$pattern" "$bin" resume "$name.h5" --out "o_r_$name" --quiet --no-pictures
  done <<'LIST'
next_id0 particles next_id = 0: must be at least
contact_i contacts/i[0] = 100000: names no disc
wall_p wall_contacts/p[0] = 1073741824: names no disc
dt0 state dt = 0: must be a positive finite step
neg_radius particles/radius[0] = -
dup_id is the id of another disc too
bond_state9 contacts/bond_state[0] = 9
step0_nan run state run.step0 = nan: is not finite
timestep_nan run state run.timestep = nan: is not finite
loading77 checkpoint test state loading_mode = 77
loading0 checkpoint file = loading0.h5: checkpoint test state loading_mode = 0
dt_huge must be a positive finite step below 1 s
threads_neg settings threads = -5: must be in [0, 1024]
index_1e9 contacts/j[0] = 1000000000: names no disc
scene_kind checkpoint file = scene_kind.h5: its scene text does not read
series_nan run state series stress = nan: is not finite
wall_nan walls/x0[0] = nan: is not finite
LIST
  # Every message names the checkpoint file.
  msg=$(timeout 60 "$bin" resume dup_id.h5 --out o_r_name --quiet 2>&1)
  grep -qF "checkpoint file = dup_id.h5" <<<"$msg" && ok "14 resume errors name the file" || bad "14 resume error: $msg"
  # Single bit flips: never a crash or a hang (exit 0, 1 or 2).
  "$py" - "$ck" <<'PY'
import sys, random, shutil
src = sys.argv[1]
data = open(src, "rb").read()
rng = random.Random(38)
for k in range(24):
    b = bytearray(data)
    at = rng.randrange(len(b))
    b[at] ^= 1 << rng.randrange(8)
    open("flip%02d.h5" % k, "wb").write(b)
PY
  crashes=0
  for f in flip*.h5; do
    timeout 120 "$bin" resume "$f" --out "o_$f" --quiet --no-pictures >/dev/null 2>&1; rc=$?
    if [[ $rc -ne 0 && $rc -ne 1 && $rc -ne 2 ]]; then crashes=$((crashes + 1)); echo "  $f: exit $rc"; fi
  done
  [[ $crashes -eq 0 ]] && ok "2 24 single bit flips: no crash, no hang" || bad "2 bit flips: $crashes crashed or hung"
fi

# 3, 7. Disk full, where a tmpfs can be mounted (root): exit 1 "write failed", no stale
# lock, no file under a final name that does not open.
mkdir -p tmpfs tmpfs_ck
if mount -t tmpfs -o size=3400k tmpfs tmpfs 2>/dev/null; then
  expect "3 disk full near the end of run.h5" 1 "write failed" "$bin" ucs --width 6 --height 12 --threads 1 --quiet --out tmpfs/o
  [[ ! -e tmpfs/o/.bpm2d.lock ]] && ok "3 no stale lock" || bad "3 stale lock left"
  umount tmpfs
  mount -t tmpfs -o size=100k tmpfs tmpfs_ck
  expect "7 checkpoint on a full disk" 1 "write failed" "$bin" ucs --width 6 --height 12 --threads 1 --quiet --no-pictures \
    --out o_ck7 --checkpoint tmpfs_ck/ck.h5 --checkpoint-every 3000
  broken=0
  for f in tmpfs_ck/*.h5; do
    [[ -e $f ]] || continue
    "$py" -c "import h5py, sys; h5py.File(sys.argv[1], 'r').close()" "$f" 2>/dev/null || broken=$((broken + 1))
  done
  [[ $broken -eq 0 ]] && ok "7 no broken checkpoint under a final name" || bad "7 $broken broken checkpoint files"
  umount tmpfs_ck
else
  echo "skip 3, 7: tmpfs cannot be mounted here"
fi

# 4. Resource limits: a file-size limit is a failed write, not SIGXFSZ.
expect "4 ulimit -f" 1 "write failed" bash -c "ulimit -f 100; exec '$bin' ucs $small --out o_fsize"
# A memory limit (ulimit -v, KiB): exit 0 or a diagnosed exit 1 at every size, never an
# abort (OpenVDB's log4cplus started a thread before main) or a crash inside HDF5.
crashes=""
# AddressSanitizer reserves terabytes of address space for its shadow memory at start, so a
# sanitized build cannot run under any of these limits: the case is for real builds.
if ldd "$bin" 2>/dev/null | grep -q libasan; then
  echo "skip 4 ulimit -v: $bin is built with AddressSanitizer (its shadow memory needs the address space)"
else
for v in 60000 80000 100000 120000 140000 160000 200000; do
  bash -c "ulimit -v $v; exec '$bin' ucs $small --out o_vmem_$v" > vmem.log 2>&1; rc=$?
  if [[ $rc -ne 0 && $rc -ne 1 ]] || grep -q "terminate called" vmem.log; then crashes+=" $v:$rc"; fi
done
bash -c "ulimit -v 60000; exec '$bin' check named.toml" > vmem.log 2>&1; rc=$?
[[ $rc -eq 0 ]] || crashes+=" check:$rc"
[[ -z $crashes ]] && ok "4 ulimit -v 60000-200000: no abort, no crash" || bad "4 ulimit -v:$crashes"
fi

# 5. Signals in long phases: a hold of 5e7 steps stops on SIGTERM within seconds.
cat > hold.toml <<'T'
[specimen]
shape = "rectangle"
width = "3 mm"
height = "6 mm"
[test]
kind = "ucs"
hold_steps = 50000000
T
timeout 120 "$bin" run hold.toml --out o_hold --quiet --no-pictures >/dev/null 2>&1 &
pid=$!
for _ in $(seq 600); do [[ -e o_hold/run.h5.tmp ]] && break; sleep 0.1; done
sleep 2
start=$SECONDS
kill -TERM $pid; wait $pid; rc=$?
if [[ $rc -eq 143 && $((SECONDS - start)) -le 10 ]] && grep -q '"interrupted"' o_hold/summary.json; then
  ok "5 SIGTERM during a hold: exit 143 in $((SECONDS - start)) s, summary interrupted"
else bad "5 SIGTERM during a hold: exit $rc after $((SECONDS - start)) s"; fi
# A bare width of 25 reads as 25 m: check says so.
sed 's/width = "3 mm"/width = 25/; s/height = "6 mm"/height = 0.05/' hold.toml > metres.toml
expect "5 bare number read as metres" 0 "width = 25 is read as 25 m" "$bin" check metres.toml

# 10. /bonds holds every bond installed: as many rows as n_bonds_initial, and as many
# broken in tension as tensile cracks (parallel bonds: one crack per broken bond).
timeout 300 "$bin" ucs --width 6 --height 12 --quiet --no-pictures --frames 2 --out o_bonds >/dev/null 2>&1
if "$py" - <<'PY'
import h5py, json
s = json.load(open("o_bonds/summary.json"))
with h5py.File("o_bonds/run.h5") as f:
    st = f["bonds/bond_state"][:]
    a, b = f["bonds/id_a"][:], f["bonds/id_b"][:]
pairs = set(zip(map(int, a), map(int, b)))
assert len(pairs) == len(st), "pairs repeat"
assert len(st) == s["n_bonds_initial"], (len(st), s["n_bonds_initial"])
assert (st == 2).sum() == s["cracks_tensile"] and (st == 3).sum() == s["cracks_shear"], \
    ((st == 2).sum(), s["cracks_tensile"], (st == 3).sum(), s["cracks_shear"])
print("  /bonds:", len(st), "rows;", (st == 2).sum(), "tensile,", (st == 3).sum(), "shear")
PY
then ok "10 /bonds complete"; else bad "10 /bonds incomplete"; fi

# 11. Bad numbers refused everywhere with one rule.
expect "11 --stop-fraction nan" 2 "--stop-fraction" "$bin" ucs $small --stop-fraction nan --out o11a
expect "11 --strain-limit nan" 2 "--strain-limit" "$bin" ucs $small --strain-limit nan --out o11b
expect "11 --clump-fraction nan" 2 "--clump-fraction" "$bin" ucs $small --clump-fraction nan --out o11c
expect "11 --displacement-limit nan" 2 "--displacement-limit" "$bin" shear --displacement-limit nan --quiet --out o11d
expect "11 run --threads 2000" 2 "threads" "$bin" run hold.toml --threads 2000 --out o11e
expect "11 --confining-stress 1,,2" 2 "--confining-stress" "$bin" biaxial $small --confining-stress 1,,2 --out o11f
expect "11 --checkpoint-every past int64" 2 "--checkpoint-every" "$bin" ucs $small --checkpoint ck11.h5 \
  --checkpoint-every 99999999999999999999 --out o11g

# 13. A --material file name holding a newline injects nothing into the scene.
nl=$'m\n[bonds]\nmode = "none"\n.toml'
printf '[material]\nname = "m"\n' > "$nl"
timeout 120 "$bin" ucs $small --material "$nl" --out o13 >/dev/null 2>&1; rc=$?
# The run must complete with its bonds: an injected `mode = "none"` would leave none.
if [[ $rc -eq 0 ]] && "$py" -c "import json; s = json.load(open('o13/summary.json')); assert s['n_bonds_initial'] > 0, s"; then
  ok "13 no TOML injection through --material"; else bad "13 --material: exit $rc or no bonds (injected TOML)"; fi

# 14. Wrong diagnoses: a wall name with a slash, a zero-length wall, a long checkpoint name.
cat > wall.toml <<'T'
[specimen]
shape = "rectangle"
width = "3 mm"
height = "6 mm"
[test]
kind = "none"
[run]
steps = 10
[[walls]]
name = "a/b"
x0 = 0
y0 = -0.001
x1 = 0.003
y1 = -0.001
T
expect "14 wall named a/b" 2 "a/b" "$bin" check wall.toml
sed 's|name = "a/b"|name = "floor"|; s|x1 = 0.003|x1 = 0|; s|y1 = -0.001|y1 = -0.001|' wall.toml > wall0.toml
expect "14 zero-length wall" 2 "zero length" "$bin" check wall0.toml
long=$(printf 'c%.0s' $(seq 300)).h5
expect "14 300-character checkpoint name" 2 "--checkpoint" "$bin" ucs $small --checkpoint "$long" --out o14

# 9/14. Two runs on one --checkpoint path: the second is refused up front.
timeout 120 "$bin" run hold.toml --out o_hold2 --quiet --no-pictures --checkpoint shared_ck.h5 >/dev/null 2>&1 &
pid=$!
for _ in $(seq 600); do [[ -e o_hold2/run.h5.tmp ]] && break; sleep 0.1; done
expect "14 two runs on one --checkpoint" 2 "another bpm2d run (pid" \
  "$bin" ucs $small --checkpoint shared_ck.h5 --out o14b
kill -TERM $pid; wait $pid
[[ ! -e .shared_ck.h5.lock ]] && ok "14 the checkpoint's lock is gone after the run" || bad "14 stale checkpoint lock"

echo "hardening II: $pass passed, $fails failed"
exit $((fails > 0))
