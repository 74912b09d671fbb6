#!/usr/bin/env bash
# The docs that run: tests/docs/doc_commands.py runs every command of README.md and
# docs/tutorial.md and checks the tutorial's figures against the runs (issue #39 item 2).
set -uo pipefail
bin=$(realpath "$1") py=$2 src=$(realpath "$3/..")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$py" "$src/tests/docs/doc_commands.py" "$bin" "$src" "$dir"
