#!/usr/bin/env bash
# Outputs only where they belong (issue #38 item 9): the lock file is never followed
# through a symbolic link, a checkpoint never replaces a device or one of the run's own
# inputs, and no run writes into /, /dev, /proc or /sys. Each refusal exits 2 before the
# run, naming the value and the fix, and leaves what was there untouched.
set -uo pipefail
bin=$(realpath "$1")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
fails=0
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
expect() {  # NAME FRAGMENT ARGS...: exit 2 with FRAGMENT
  local name=$1 fragment=$2
  shift 2
  local msg rc
  msg=$("$bin" "$@" 2>&1); rc=$?
  if [[ $rc -ne 2 ]] || ! grep -qF -- "$fragment" <<<"$msg"; then fail "$name: rc $rc: $msg"; fi
}
small=(ucs --width 3 --height 6 --threads 1 --quiet --no-pictures)
echo "precious" > victim.txt
mkdir o
ln -s "$PWD/victim.txt" o/.bpm2d.lock
expect "lock through a symlink" "its lock file .bpm2d.lock is a symbolic link" "${small[@]}" --out o
[[ $(cat victim.txt) == precious ]] || fail "the symlink's target was written: $(cat victim.txt)"
expect "checkpoint on a device" "--checkpoint = /dev/null: is not a regular file" "${small[@]}" --out c1 --checkpoint /dev/null
[[ -c /dev/null ]] || fail "/dev/null is no longer a character device"
printf '[specimen]\nshape = "rectangle"\nwidth = "3 mm"\nheight = "6 mm"\n[test]\nkind = "ucs"\n' > scene.toml
cp scene.toml scene.orig
expect "checkpoint over the scene" "--checkpoint = scene.toml: is scene.toml, an input of this run" \
  run scene.toml --out c2 --quiet --no-pictures --checkpoint scene.toml
cmp -s scene.toml scene.orig || fail "the scene file was changed"
expect "--out /" "--out = /: is a system folder" "${small[@]}" --out /
expect "--out /dev" "--out = /dev: is a system folder" "${small[@]}" --out /dev
expect "--out /proc/x" "--out = /proc/x: is a system folder" "${small[@]}" --out /proc/x
expect "--out /sys/.." "is a system folder" "${small[@]}" --out /sys/..
expect "checkpoint in /proc" "--checkpoint = /proc/ck.h5: " "${small[@]}" --out c3 --checkpoint /proc/ck.h5
# A folder merely named like one is fine.
"$bin" "${small[@]}" --out devices/proc >/dev/null 2>&1 || fail "a folder named devices/proc was refused"
[[ $fails -eq 0 ]] && echo "paths: lock, checkpoints and system folders refused as documented" || exit 1
