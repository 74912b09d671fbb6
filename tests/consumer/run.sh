#!/usr/bin/env bash
# ctest: installs this build into a prefix, configures tests/consumer against that
# prefix alone, builds it and runs it. Leaves the install tree listing beside it.
set -euo pipefail
build=$1
here=$(cd "$(dirname "$0")" && pwd)
work=$build/consumer
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
(cd "$work/prefix" && find . -type f | sort) > "$work/install_tree.txt"
cmake -S "$here" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
grep "bpm2d 0" "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"
"$work/build/collision"
# The C API from a plain C program built with pkg-config alone, run with no
# LD_LIBRARY_PATH: the installed pkg-config file's rpath finds the library.
pc=$(find "$work/prefix" -name bpm2d.pc)
mkdir -p "$work/c"
cc "$here/../capi/capi_test.c" -o "$work/c/capi_test" $(PKG_CONFIG_PATH=$(dirname "$pc") pkg-config --cflags --libs bpm2d)
(cd "$work/c" && env -u LD_LIBRARY_PATH ./capi_test)
