#!/usr/bin/env bash
# Every installed header compiled on its own, against the installed package, with the target of
# its part only (tests/install/headers/).
# Usage: headers.sh SOURCE_DIR PREFIX WORK_DIR GENERATOR CXX
set -euo pipefail
source=$1 prefix=$2 work=$3 generator=$4 cxx=$5
rm -rf "$work"
cmake -S "$source/tests/install/headers" -B "$work" -G "$generator" -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_PREFIX_PATH="$prefix" > "$work.configure.log" || { cat "$work.configure.log"; exit 1; }
cmake --build "$work"
