#!/bin/bash
# Instructions per pose (callgrind) for the rest pose, the full analysis and a map point on each terrain of
# analysis_bench: (count with 4 passes over 257 q − count with none) / 1028, and a CSV row of every
# column (the full analysis written as one, less the full analysis); then the full analysis
# along a fine sweep on the analytic terrains (one pass over 25 601 q a period). Unlike times, the
# counts do not drift with the machine's speed; they compare two builds exactly.
#
#   bench/instructions.sh [BUILD_DIR]     (default build/bench; needs valgrind)
set -euo pipefail
if [ "${1:-}" = --help ]; then sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0; fi
bin=${1:-build/bench}/bench/count_poses
[ -x "$bin" ] || { echo "instructions: no $bin (build it with: cmake --build --preset bench)" >&2; exit 2; }
command -v valgrind >/dev/null || { echo "instructions: valgrind is not installed (apt install valgrind)" >&2; exit 2; }
count() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" "$@" 2>&1 >/dev/null | awk '/refs:/ { gsub(",", "", $NF); print $NF }'; }
printf '%-16s %12s %12s %12s %12s\n' terrain 'rest pose' 'full' 'map point' 'CSV row'
while read -r name example from to; do
  base=$(count "$example" "$from" "$to" 0 full)
  rest=$(count "$example" "$from" "$to" 4 rest)
  full=$(count "$example" "$from" "$to" 4 full)
  map=$(count "$example" "$from" "$to" 4 map)
  csv=$(count "$example" "$from" "$to" 4 csv)
  printf '%-16s %12d %12d %12d %12d\n' "$name" $(( (rest - base) / 1028 )) $(( (full - base) / 1028 )) \
    $(( (map - base) / 1028 )) $(( (csv - full) / 1028 ))
done <<'LIST'
slope slope_unequal_legs.yaml -0.2 0.2
zigzag zigzag_ridge.yaml 0.0 0.25
cylinders cylinders_case1.yaml 0.0 0.15
step step.yaml -0.2 0.3
sinusoid sinusoid.yaml 0.0 0.4
zigzag_fourier zigzag_fourier.yaml 0.0 0.25
LIST
printf '\n%-16s %12s\n' 'fine sweep' 'full'
while read -r name example from to; do
  base=$(count "$example" "$from" "$to" 0 full 25601)
  full=$(count "$example" "$from" "$to" 1 full 25601)
  printf '%-16s %12d\n' "$name" $(( (full - base) / 25601 ))
done <<'LIST'
sinusoid sinusoid.yaml 0.0 0.4
zigzag_fourier zigzag_fourier.yaml 0.0 0.25
LIST
