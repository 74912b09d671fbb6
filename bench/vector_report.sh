#!/bin/bash
# How GCC vectorises the step's kernels on this machine, in seconds: compiles one small
# file that instantiates the bonded contact pass and the update (the lab tests' features)
# with the build's own flags, and prints each kernel loop's chosen vector mode, the
# register widths of its square roots and its stack traffic. GCC sizes a loop's vectors
# by its narrowest type: a loop of 8 iterations over 32-bit indices ran in 256-bit
# halves, and a byte column made the update take 64 discs a vector and spill
# (bench/results/machine_2026-12-21_zen5/README.md). Usage: bash bench/vector_report.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/kernels.cpp" << 'EOF'
#include "kernels/contact_pass.hpp"
#include "kernels/features.hpp"
#include "kernels/leapfrog.hpp"
#include "kernels/linear_contact.hpp"
namespace bpm {
using LabTest = Features<true, true, true, true>;
ContactPassResult contact_pass(const ContactView& c, const ParticleView& p, const PairTableView<LinearContact::Pair>& law,
                               const PairTableView<ParallelBond::Pair>& bonds, Real dt, Index b, Index e) {
  return disc_contact_block<LinearContact, LabTest>(c, p, law, bonds, dt, b, e);
}
// As a large model runs it (its slots streamed, its rows prefetched).
ContactPassResult contact_pass_large(const ContactView& c, const ParticleView& p,
                                     const PairTableView<LinearContact::Pair>& law,
                                     const PairTableView<ParallelBond::Pair>& bonds, Real dt, Index b, Index e) {
  return disc_contact_block<LinearContact, LabTest>(c, p, law, bonds, dt, b, e, true);
}
IntegrateResult update(const ParticleView& p, const ContactView& c, const WallContactView& wc, const GatherView& g,
                       const StepConstants& k, Index b, Index e) {
  return integrate_block<LabTest>(p, c, wc, g, k, b, e);
}
}  // namespace bpm
EOF
flags="-O3 -DNDEBUG -fopenmp-simd -fno-math-errno -fno-trapping-math -march=native -std=c++20"
if g++ -march=native -mprefer-vector-width=512 -mtune-ctrl=use_gather -E -x c++ /dev/null > /dev/null 2>&1; then
  flags="$flags -mprefer-vector-width=512 -mtune-ctrl=use_gather"  # as CMakeLists.txt adds them
fi
g++ -I"$root" $flags -S "$work/kernels.cpp" -o "$work/kernels.s" -fdump-tree-vect-details="$work/vect.txt" 2> /dev/null
echo "loops (file:line) and the vector mode GCC chose:"
grep -o "[a-z_]*\.hpp:[0-9]*:[0-9]*: note:  \*\*\*\*\* Choosing vector mode [A-Z0-9]*" "$work/vect.txt" |
  sed 's/: note:  \*\*\*\*\* Choosing vector mode / /' | sort | uniq -c
echo "square roots: $(grep -c 'vsqrtpd.*zmm' "$work/kernels.s") in zmm, $(grep -c 'vsqrtpd.*ymm' "$work/kernels.s") in ymm"
echo "stack references (spills): $(grep -c '(%rsp)' "$work/kernels.s")"
echo "streaming stores (large models): $(grep -c 'vmovntps' "$work/kernels.s")"
