#!/usr/bin/env bash
# The sources keep the reproducibility rules (docs/physics-notes.md "Reproducibility"):
# no OpenMP simd sum reductions (their rounding follows the vector width; use
# kernels/lane_sum.hpp) and no libm transcendental called as std::f or ::f (glibc's
# bodies differ by CPU; use kernels/det_math.hpp's det::f) in the engine, kernels,
# specimens, the command and the Python module. Comments are not read.
# Usage: no_isa_dependent_math.sh SOURCE_DIR
set -euo pipefail
cd "$1"
names='exp|exp2|expm1|log|log2|log10|log1p|pow|sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|hypot|cbrt|erf|erfc|tgamma|lgamma'
pattern="reduction\\(\\s*\\+|(^|[^A-Za-z0-9_])(std)?::($names)f?\\s*\\("
found=$(grep -rnE --include='*.hpp' --include='*.cpp' --include='*.h' --include='*.cu' "$pattern" \
          engine kernels specimens tools python |
        grep -v '^kernels/det_math.hpp:' |
        awk -v re="$pattern" '{ code = $0; sub(/^[^:]*:[^:]*:/, "", code); sub(/\/\/.*/, "", code);
                                if (code ~ re) print $0 }' || true)
if [[ -n $found ]]; then
  echo "ISA-dependent arithmetic (use kernels/lane_sum.hpp / kernels/det_math.hpp):"
  echo "$found"
  exit 1
fi
echo "no_isa_dependent_math: no simd sum reductions, no libm transcendentals"
