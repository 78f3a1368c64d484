#!/usr/bin/env bash
# Builds the fuzz preset and runs each libFuzzer harness for a bounded time (docs/testing.md).
# Each starts from its committed seeds (fuzz/corpus/HARNESS) and keeps what it finds in
# build/fuzz/corpus/HARNESS; a crash, a leak, a sanitizer report or a timeout stops the script
# with the harness's exit code, the input written to build/fuzz/crash/.
#
#   bash fuzz/run.sh [SECONDS_EACH (default 60)] [HARNESS ...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(scenario polyline_csv values server_request)
# Only the harnesses: the fuzz preset need not build the command line.
cmake --preset fuzz && cmake --build --preset fuzz --target "${harnesses[@]/%/_fuzz}" || exit
mkdir -p build/fuzz/crash
for h in "${harnesses[@]}"; do
  echo "== fuzz $h for ${seconds}s"
  mkdir -p "build/fuzz/corpus/$h"
  # -rss_limit_mb and -timeout: unbounded memory or a hang is a failure too. The found corpus
  # comes first: it is where libFuzzer writes new inputs; the committed seeds are only read.
  "build/fuzz/fuzz/${h}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2560 -max_len=4096 \
    -print_final_stats=1 -artifact_prefix="build/fuzz/crash/$h-" \
    "build/fuzz/corpus/$h" "fuzz/corpus/$h" || exit
done
