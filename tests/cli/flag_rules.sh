#!/usr/bin/env bash
# Every value a flag and a scene key both set is checked by one rule
# (tools/scene/value_rules.hpp, issue #33 item 4): for each pair, a value just outside
# the rule is refused by the flag and by `bpm2d check` on the same value in a scene,
# both with exit 2 and the rule's range; a value at the rule's closed bound passes the
# scene, and the open bound's neighbour is refused by both.
set -uo pipefail
bin=$(realpath "$1")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
fails=0
base_specimen='shape = "rectangle"
width = "6 mm"
height = "12 mm"'
# scene TEXT: a UCS scene, the [specimen] and [test] bodies replaceable.
scene() {  # $1 specimen body, $2 test body, $3 run body, $4 output body
  printf '[specimen]\n%s\n[test]\nkind = "%s"\n%s\n[run]\n%s\n[output]\n%s\n' "$1" "${5:-ucs}" "$2" "$3" "$4"
}
# re TEXT: TEXT as an extended regular expression matching itself.
re() { sed 's/[][\.*^$()+?{}|]/\\&/g' <<<"$1"; }
# row FLAG_TEST FLAG VALUE RANGE_SHOWN  TABLE KEY SCENE_VALUE SCENE_RANGE
row() {
  local test=$1 flag=$2 value=$3 shown=$4 table=$5 key=$6 svalue=$7 srange=$8
  local msg rc
  msg=$("$bin" "$test" "$flag" "$value" --out o 2>&1); rc=$?
  if [[ $rc -ne 2 ]] || ! grep -qE -- "$(re "$flag = $value"): must be [^;]*; $(re "give a value in $shown")" <<<"$msg" &&
     ! grep -qE -- "$(re "$flag = $value"): must be [^;]*; $(re "give an integer in $shown")" <<<"$msg"; then
    echo "FAIL flag $test $flag $value: rc $rc: $msg"; fails=$((fails + 1))
  fi
  local spec="$base_specimen" tst="" run="" out="" kind=ucs
  [[ $test == shear ]] && { spec='shape = "notched_shear_box"'; kind=direct_shear; }
  [[ $test == biaxial ]] && kind=biaxial
  [[ $test == brazilian ]] && { spec='shape = "disc"
diameter = "10 mm"'; kind=brazilian; }
  case $table in
    specimen) spec=$(grep -v "^$key " <<<"$spec"; echo "$key = $svalue") ;;
    test) tst="$key = $svalue" ;;
    run) run="$key = $svalue" ;;
    output) out="$key = $svalue" ;;
  esac
  scene "$spec" "$tst" "$run" "$out" "$kind" > s.toml
  msg=$("$bin" check s.toml 2>&1); rc=$?
  if [[ $rc -ne 2 ]] || ! grep -qE -- "$(re "[$table] $key = $svalue"): must be [^;]*; give " <<<"$msg" ||
     ! grep -qF -- "$srange" <<<"$msg"; then
    echo "FAIL scene [$table] $key = $svalue: rc $rc: $msg"; fails=$((fails + 1))
  fi
}
row ucs --width 0 "(0, 100000] mm" specimen width 0 "(0, 100]"
row ucs --height 100001 "(0, 100000] mm" specimen height 100.001 "(0, 100]"
row brazilian --diameter 0 "(0, 100000] mm" specimen diameter 0 "(0, 100]"
row ucs --particle-size 1001 "(0, 1000] mm" specimen particle_size 1.001 "(0, 1]"
row ucs --clump-fraction 1.5 "[0, 1]" specimen clump_fraction 1.5 "[0, 1]"
row ucs --velocity 0 "(0, 100] m/s" test platen_velocity 0 "(0, 100]"
row ucs --stop-fraction 0 "(0, 1]" test stop_fraction 0 "(0, 1]"
row ucs --strain-limit 0 "(0, 1]" test strain_limit 0 "(0, 1]"
row ucs --history-every 0 "[1, 1000000000]" test history_every 0 "[1, 1000000000]"
row shear --normal-stress 0 "(0, 1e+06] MPa" test normal_stress 0 "(0, 1e+12]"
row shear --displacement-limit 0 "(0, 100000] mm" test displacement_limit 0 "(0, 100]"
row biaxial --confining-stress -1 "[0, 10000] MPa" test confining_stress -1000000 "[0, 1e+10]"
row ucs --timestep-factor 1.5 "[0.001, 1]" run timestep_factor 1.5 "[0.001, 1]"
row ucs --threads 1025 "[0, 1024]" run threads 1025 "[0, 1024]"
row ucs --frames 100001 "[0, 100000]" output frames 100001 "[0, 100000]"
# The closed bounds pass the scene reader (the flags share the rule object).
scene "$base_specimen" 'strain_limit = 1
stop_fraction = 1' 'threads = 1024
timestep_factor = 1' 'frames = 100000' > ok.toml
"$bin" check ok.toml >/dev/null 2>&1 || { echo "FAIL the closed bounds are refused by the scene"; fails=$((fails + 1)); }
# Text that is no number is the flag's own error, named.
msg=$("$bin" ucs --width 6mm --out o 2>&1)
grep -qF -- "--width = 6mm: is not a number; give a number in mm" <<<"$msg" || { echo "FAIL --width 6mm: $msg"; fails=$((fails + 1)); }
[[ $fails -eq 0 ]] && echo "flag rules: 15 flags and their scene keys refuse the same values" || exit 1
