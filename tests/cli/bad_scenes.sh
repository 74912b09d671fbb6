#!/usr/bin/env bash
# Each bad scene exits with code 2 and a message naming the key and the line.
set -uo pipefail
bin=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fails=0
expect() {  # expect NAME "grep pattern" -- scene text on stdin
  local name=$1 pattern=$2
  cat > "$dir/$name.toml"
  local msg rc
  msg=$("$bin" check "$dir/$name.toml" 2>&1); rc=$?
  if [[ $rc -ne 2 ]] || ! grep -qF -- "$pattern" <<<"$msg"; then
    echo "FAIL $name: rc=$rc, message: $msg (wanted: $pattern)"; fails=$((fails + 1))
  else
    echo "ok   $name: $msg"
  fi
}
expect unknown_key "$dir/unknown_key.toml:5: [specimen] widht: unknown key" <<'T'
[specimen]
shape = "rectangle"
width = "3 mm"
height = "6 mm"
widht = 3
T
expect wrong_type "$dir/wrong_type.toml:3: [specimen] width = true: has the wrong type" <<'T'
[specimen]
shape = "rectangle"
width = true
height = "6 mm"
T
expect negative_radius "$dir/negative_radius.toml:5: [specimen] particle_size = \"-0.27 mm\": must be > 0; give a value in (0, 1]" <<'T'
[specimen]
shape = "rectangle"
width = "3 mm"
height = "6 mm"
particle_size = "-0.27 mm"
T
expect wrong_unit "$dir/wrong_unit.toml:3: [specimen] width = \"3 MPa\": has unit 'MPa', which is not a length unit" <<'T'
[specimen]
shape = "rectangle"
width = "3 MPa"
height = "6 mm"
T
expect missing_specimen "[specimen] is missing" <<'T'
[test]
kind = "ucs"
T
expect missing_field "$dir/missing_field.toml:1: [specimen] height is missing" <<'T'
[specimen]
shape = "rectangle"
width = "3 mm"
T
expect bad_choice "$dir/bad_choice.toml:6: [test] kind = \"triaxial\": is not a known choice" <<'T'
[specimen]
shape = "rectangle"
width = "3 mm"
height = "6 mm"
[test]
kind = "triaxial"
T
# Issue #16 item 1: an integer beyond 2^53 for a float key aborted (bad_optional_access).
expect huge_integer "$dir/huge_integer.toml:5: [specimen] porosity = 10000000000000000: must be at most 1" <<'T'
[specimen]
shape = "rectangle"
width = "3 mm"
height = "6 mm"
porosity = 10000000000000000
T
expect huge_outline "[specimen] outline = [90000000000000000.000000, 0.000000]: is out of range" <<'T'
[specimen]
shape = "polygon"
outline = [[0, 0], [90000000000000001, 0], [0, 1]]
T
expect tiny_particles "gives about" <<'T'
[specimen]
shape = "rectangle"
width = "25 mm"
height = "50 mm"
particle_size = "0.01 um"
T
expect syntax "$dir/syntax.toml:2:" <<'T'
[specimen]
shape = = "rectangle"
T
expect unknown_law "$dir/unknown_law.toml:2: [material] contact_model = \"hertzian\": is not a known choice" <<'T'
[material]
contact_model = "hertzian"
[specimen]
shape = "rectangle"
width = "3 mm"
height = "6 mm"
T
expect other_law_key "$dir/other_law_key.toml:2: [material] hertz_shear_modulus = ...: is a parameter of contact_model \"hertz\", and this material uses \"linear\"" <<'T'
[material]
hertz_shear_modulus = "10 GPa"
[specimen]
shape = "rectangle"
width = "3 mm"
height = "6 mm"
T
msg=$("$bin" check "$dir/does_not_exist.toml" 2>&1); rc=$?
if [[ $rc -ne 2 ]] || ! grep -qF "cannot be opened" <<<"$msg"; then echo "FAIL not_found: rc=$rc $msg"; fails=$((fails + 1)); else echo "ok   not_found: $msg"; fi
printf 'x,y,radius\n0,0,0.001\n0.002,0,-0.001\n' > "$dir/pack.csv"
cat > "$dir/packing.toml" <<T
[specimen]
shape = "file"
packing_file = "$dir/pack.csv"
[test]
kind = "none"
[run]
steps = 10
T
msg=$("$bin" run "$dir/packing.toml" --out "$dir/o" --quiet 2>&1); rc=$?
if [[ $rc -ne 2 ]] || ! grep -qF "pack.csv:3: radius" <<<"$msg"; then echo "FAIL packing radius: rc=$rc $msg"; fails=$((fails + 1)); else echo "ok   packing radius: $msg"; fi
msg=$("$bin" ucs --width -3 2>&1); rc=$?
if [[ $rc -ne 2 ]]; then echo "FAIL bad flag: rc=$rc $msg"; fails=$((fails + 1)); else echo "ok   bad flag: $msg"; fi
echo "$((18 - fails)) passed, $fails failed"
[[ $fails -eq 0 ]]
