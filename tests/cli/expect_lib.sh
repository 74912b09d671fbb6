# The pass/fail bookkeeping of the CLI regression scripts (hardening.sh, hardening2.sh),
# sourced: ok NAME, bad NAME, and expect NAME RC "message fragment" command... (the exit
# code and the fragment in stderr+stdout, under a 120 s timeout). The caller prints
# $pass and $fails at the end.
pass=0 fails=0
ok() { echo "ok   $1"; pass=$((pass + 1)); }
bad() { echo "FAIL $1"; fails=$((fails + 1)); }
expect() {
  local name=$1 want=$2 pattern=$3 msg rc
  shift 3
  msg=$(timeout 120 "$@" 2>&1); rc=$?
  if [[ $rc -eq $want ]] && grep -qF -- "$pattern" <<<"$msg"; then ok "$name (exit $rc): ${msg:0:200}"
  else bad "$name: exit $rc (wanted $want), message: ${msg:0:600} (wanted: $pattern)"; fi
}
