#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine for bpm2d: installs exactly the Debian packages
# the build needs (idempotent), configures and builds into build/.
# Usage: bash tools/setup.sh [--tests] [extra cmake -D options]
#   Without --tests it builds what the main job needs and nothing more: the bpm2d
#   command and its picture scripts (issue #39 item 1).
#   --tests builds everything (tests, bench, C API, Python module, layer and CUDA
#   checks) and also installs what only the tests use (python3-paraview: ParaView's own
#   readers open the outputs; it replaces python3-vtk9, which bpm2d does not use).
set -euo pipefail
cd "$(dirname "$0")/.."
with_tests=0
if [[ ${1:-} == --tests ]]; then
  with_tests=1
  shift
fi

packages=(
  g++ cmake ninja-build                    # toolchain
  libeigen3-dev                            # host-side geometry
  libhdf5-dev                              # run.h5 output (C and C++ API)
  nlohmann-json3-dev                       # summary.json
  libopenvdb-dev libboost-iostreams-dev    # .vdb export (OpenVDB 10 needs boost-iostreams)
  catch2                                   # tests (v2)
  libtomlplusplus-dev libcli11-dev         # scene files, command line
  python3-matplotlib python3-h5py python3-numpy  # pictures and HDF5 checks
  pybind11-dev python3-dev python3-pytest  # the Python module and its tests
  libopenmpi-dev openmpi-bin               # bpm2d study / biaxial --executor mpi (mpirun)
)
((with_tests)) && packages+=(python3-paraview ffmpeg)  # ffmpeg: bpm2d movie's MP4 (a GIF without it)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

start=$SECONDS
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 "$@"
if ((with_tests)); then
  cmake --build build -j "$(nproc)"
else
  cmake --build build -j "$(nproc)" --target bpm2d bpm2d_scripts
fi
echo "setup: built in $((SECONDS - start)) s ($( ((with_tests)) && echo everything || echo "the bpm2d command; --tests builds the rest"))"
