#!/usr/bin/env bash
# A new user's first hour (issue #39): messages that say what is wrong and the nearest
# valid name, --version after any command, `info` naming the build, help with defaults
# grouped specimen first, exactly --frames frames, and plain progress lines in a pipe.
set -uo pipefail
bin=$(realpath "$1") py=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
fails=0
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
# expect NAME RC FRAGMENT ARGS...: exit code RC and FRAGMENT in the output.
expect() {
  local name=$1 want=$2 fragment=$3
  shift 3
  local msg rc
  msg=$("$bin" "$@" 2>&1); rc=$?
  if [[ $rc -ne $want ]] || ! grep -qF -- "$fragment" <<<"$msg"; then fail "$name: rc $rc (want $want): $msg"; fi
}
expect "negative width" 2 "--width = -6: must be > 0 mm; give a value in (0, 100000] mm" ucs --width -6 --out o
expect "zero width" 2 "--width = 0: must be > 0 mm" ucs --width 0 --out o
expect "width with a unit" 2 "--width = 12mm: is not a number; give a number in mm" ucs --width 12mm --out o
expect "huge height" 2 "--height = 200000: must be at most 100000 mm" ucs --height 200000 --out o
expect "nan stop fraction" 2 "--stop-fraction = nan: is not a number" ucs --stop-fraction nan --out o
expect "too many threads" 2 "--threads = 2000: must be at most 1024" ucs --threads 2000 --out o
expect "flag typo" 2 "--widht: is not a flag of 'bpm2d ucs'; did you mean --width?" ucs --widht 5
expect "flag typo with =" 2 "did you mean --diameter?" brazilian --diamter=20
expect "far from any flag" 2 "--zzzzzzzz: is not a flag of 'bpm2d ucs' (bpm2d ucs --help lists its flags)" ucs --zzzzzzzz
expect "command typo" 2 "'usc' is not a bpm2d command; did you mean 'ucs'?" usc
expect "command typo 2" 2 "did you mean 'brazilian'?" brazillian
expect "version after a command" 0 "bpm2d 0." ucs --version
expect "version first" 0 "bpm2d 0." --version
for line in "git sha:" "compiler:" "real type:" "build: build type" "MPI executor:" "HDF5: 1." "step loop isa:" "bonded laws:"; do
  expect "info: $line" 0 "$line" info
done
# Help: defaults shown, the specimen group first, each test's own defaults.
help=$("$bin" ucs --help)
grep -qE -- "--width FLOAT.*=25$" <<<"$help" || fail "ucs --help shows no default width: $help"
grep -qE -- "--velocity FLOAT.*=0.016$" <<<"$help" || fail "ucs --help shows no default velocity"
[[ $(grep -n "^Specimen:" <<<"$help" | cut -d: -f1) -lt $(grep -n "^Loading and stop:" <<<"$help" | cut -d: -f1) ]] ||
  fail "ucs --help: the specimen group is not first"
[[ $(grep -n "^Outputs:" <<<"$help" | cut -d: -f1) -lt $(grep -n "^Run:" <<<"$help" | cut -d: -f1) ]] ||
  fail "ucs --help: outputs after run"
"$bin" shear --help | grep -qE -- "--width FLOAT.*=75$" || fail "shear --help: its own default width (75)"
"$bin" brazilian --help | grep -qE -- "--diameter FLOAT.*=54$" || fail "brazilian --help: the default diameter"

# Frames: exactly --frames, the first state and the last among them, named in order.
"$bin" ucs --width 6 --height 12 --frames 7 --threads 1 --out f7 --no-pictures --quiet || fail "6x12 UCS"
"$bin" ucs --width 6 --height 12 --frames 40 --threads 1 --out f40 --no-pictures --quiet --vtp || fail "6x12 UCS --vtp"
"$py" - <<'PY' || fail "frames"
import glob, json, h5py
for out, n in (("f7", 7), ("f40", 40)):
    s = json.load(open(out + "/summary.json"))
    with h5py.File(out + "/run.h5", "r") as f:
        names = list(f["frames"])
        assert names == ["%06d" % k for k in range(n)], (out, names)
        steps = [int(f["frames"][k].attrs["step"]) for k in names]
        cracks = [int(f["frames"][k].attrs["n_cracks"]) for k in names]
    assert steps == sorted(set(steps)), (out, steps)
    assert steps[-1] - steps[0] == s["steps"], (out, steps[0], steps[-1], s["steps"])
    assert cracks[-1] == s["cracks_tensile"] + s["cracks_shear"], (out, cracks[-1])
    assert open(out + "/run.xmf").read().count('CollectionType="Spatial"') == n
    # Spaced by cracks as well as by strain: no two frames in a row hold more than half
    # of the test's cracks between them.
    jumps = [b - a for a, b in zip(cracks, cracks[1:])]
    assert max(jumps) <= cracks[-1] / 2, (out, cracks)
    print("%s: %d frames, steps %d..%d, cracks %s" % (out, n, steps[0], steps[-1], cracks if n < 10 else cracks[::5]))
# The VTP series keeps the same frames, and no dropped file is left beside it.
assert len(glob.glob("f40/discs_*.vtp")) == 40 and len(glob.glob("f40/cracks_*.vtp")) == 40
assert open("f40/series.pvd").read().count("<DataSet") == 80
assert not glob.glob("f40/*.frames") and not glob.glob("f40/*.tmp*")
PY

# Progress in a pipe: plain lines (no carriage returns) from genesis on, the first within
# 15 s of the start of a 25 x 50 mm UCS; none with --progress none or --quiet.
start=$(date +%s.%N)
"$bin" ucs --out p --no-pictures 2> p.err &
pid=$!
first=""
while :; do  # until the first plain line, or the run's end
  if grep -q "^bpm2d: genesis: " p.err 2>/dev/null; then first=$(date +%s.%N); break; fi
  kill -0 $pid 2>/dev/null || break
  sleep 0.2
done
wait $pid || fail "25x50 UCS with progress in a pipe"
[[ -n $first ]] && awk -v a="$start" -v b="$first" 'BEGIN { exit !(b - a < 15) }' ||
  fail "no plain progress line within 15 s: $(head -3 p.err)"
grep -q $'\r' p.err && fail "carriage returns in a pipe's progress"
grep -qF "bpm2d: genesis: bonds and release" p.err || fail "no genesis stage line: $(cat p.err)"
"$bin" ucs --width 6 --height 12 --out q --no-pictures --progress none 2> q.err || fail "--progress none"
grep -q "genesis:" q.err && fail "--progress none printed progress: $(cat q.err)"
expect "bad progress mode" 2 "--progress: " ucs --progress loud --out o

[[ $fails -eq 0 ]] && echo "new user: messages, help, info, frames and progress as documented" || exit 1
