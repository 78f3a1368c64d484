#!/bin/bash
# Runs each analysis_bench benchmark ROUNDS times, alternating between two builds, and prints per
# build the least and the median of the per-run medians (ns). The machine's speed drifts over
# minutes, so two builds compare only when run in turn like this.
#
#   bench/side_by_side.sh OLD_BUILD_DIR NEW_BUILD_DIR [FILTER] [ROUNDS]
#   bench/side_by_side.sh /tmp/old/build/bench build/bench 'full_analysis|rest_pose' 4
set -euo pipefail
if [ $# -lt 2 ] || [ "$1" = --help ]; then
  sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'
  [ "${1:-}" = --help ] && exit 0 || exit 2
fi
old=$1/bench/analysis_bench new=$2/bench/analysis_bench filter=${3:-'full_analysis|rest_pose'} rounds=${4:-4}
for b in "$old" "$new"; do
  [ -x "$b" ] || { echo "side_by_side: no benchmark at $b (build it with: cmake --build --preset bench)" >&2; exit 2; }
done
names=$("$new" --benchmark_list_tests --benchmark_filter="$filter")
[ -n "$names" ] || { echo "side_by_side: no benchmark matches '$filter'" >&2; exit 2; }
for name in $names; do
  for ((i = 0; i < rounds; ++i)); do
    for who in old new; do
      bin=$([ $who = old ] && echo "$old" || echo "$new")
      "$bin" --benchmark_filter="^$name\$" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
        2>/dev/null | awk -v w=$who -v n="$name" '$1 == n "_median" { print n, w, $2 }'
    done
  done
done | awk '
  { v[$1 " " $2] = v[$1 " " $2] " " $3; if (!($1 in seen)) { seen[$1] = 1; order[++k] = $1 } }
  function stats(list,   a, n, i, j, t) {
    n = split(list, a, " ")
    for (i = 1; i <= n; ++i) for (j = i + 1; j <= n; ++j) if (a[j] + 0 < a[i] + 0) { t = a[i]; a[i] = a[j]; a[j] = t }
    return sprintf("%8.0f %8.0f", a[1], n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2)
  }
  END {
    printf "%-34s %17s %17s\n", "benchmark (ns)", "old: least median", "new: least median"
    for (i = 1; i <= k; ++i) printf "%-34s %17s %17s\n", order[i], stats(v[order[i] " old"]), stats(v[order[i] " new"])
  }'
