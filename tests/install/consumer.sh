#!/usr/bin/env bash
# examples/cpp built against the installed package (a separate CMake project, without LTO or
# footing's compile options) and run on a 15° slope: μ* must be tan θ at every q, and the pitch
# θ + atan((L2 − L1)/Ls), both computed here.
# Usage: consumer.sh SOURCE_DIR PREFIX WORK_DIR GENERATOR CXX
set -euo pipefail
source=$1 prefix=$2 work=$3 generator=$4 cxx=$5
rm -rf "$work"
cmake -S "$source/examples/cpp" -B "$work" -G "$generator" -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_PREFIX_PATH="$prefix" > "$work.configure.log" ||
  { cat "$work.configure.log"; exit 1; }
cmake --build "$work"
out=$("$work/slope_mu_star" 15)
echo "$out"
# The example's robot: Ls = 0.30, L1 = 0.10, L2 = 0.12.
echo "$out" | awk '
  BEGIN { pi = atan2(0, -1); theta = 15 * pi / 180
          mu = sin(theta) / cos(theta); pitch = theta + atan2(0.12 - 0.10, 0.30) }
  function near(a, b) { return (a - b < 1e-9 && b - a < 1e-9) }
  /mu\* = / { n++
    if (!near($NF, mu)) { printf "mu* %s, expected tan(15 deg) = %.12g\n", $NF, mu; bad = 1 }
    if (!near($6, pitch)) { printf "pitch %s, expected %.12g\n", $6, pitch; bad = 1 } }
  END { if (n != 4) { print n + 0 " poses, expected 4"; bad = 1 }
        exit bad }'
