#!/usr/bin/env bash
# The movie of a run (issue #39 item 7): `--movie` makes movie.mp4 with one movie frame
# per run.h5 frame (counted by ffprobe); `bpm2d movie DIR --out F.gif` the same as a GIF.
set -uo pipefail
bin=$(realpath "$1") py=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
fails=0
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
"$bin" ucs --width 6 --height 12 --threads 1 --frames 12 --out m --quiet --movie || fail "6x12 UCS --movie"
frames=$("$py" -c "import h5py; print(len(h5py.File('m/run.h5')['frames']))")
if command -v ffprobe >/dev/null; then
  [[ -f m/movie.mp4 ]] || fail "no m/movie.mp4: $(ls m)"
  got=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 m/movie.mp4)
  [[ $got == "$frames" ]] || fail "movie.mp4 has $got frames, run.h5 $frames"
else
  echo "ffprobe missing (install ffmpeg): the MP4 is not counted"
fi
"$bin" movie m --out m/again.gif --color force --fps 4 > movie.log 2>&1 || fail "bpm2d movie: $(cat movie.log)"
"$py" - "$frames" <<'PY' || fail "the GIF"
import sys
from PIL import Image
im = Image.open("m/again.gif")
assert im.n_frames == int(sys.argv[1]), (im.n_frames, sys.argv[1])
print("movie.gif: %d frames of %d x %d" % (im.n_frames, im.size[0], im.size[1]))
PY
msg=$("$bin" movie no_such_dir 2>&1); [[ $? -eq 2 ]] && grep -q "no_such_dir" <<<"$msg" || fail "a missing folder: $msg"
ls m | grep -q "tmp" && fail "a temporary file left: $(ls m)"
[[ $fails -eq 0 ]] && echo "movie: $frames frames in movie.mp4 and movie.gif" || exit 1
