#!/usr/bin/env bash
# A 6 x 12 mm UCS with --vtp, opened by ParaView's readers (open_outputs.py, issue #17).
# Usage: run.sh BPM2D PYTHON WORKDIR
set -euo pipefail
bpm2d=$1 python=$2 dir=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$dir"
"$bpm2d" ucs --width 6 --height 12 --frames 5 --vtp --no-pictures --quiet --out "$dir"
"$python" "$here/open_outputs.py" "$dir"
