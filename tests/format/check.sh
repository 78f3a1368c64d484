#!/usr/bin/env bash
# Every C++ file of the tree as .clang-format lays it out (100 columns): a ctest test.
#   bash tests/format/check.sh [ROOT]          check; exits 1 naming the files that differ
#   clang-format -i FILE...                    lays a file out
set -euo pipefail
root="$(cd "${1:-$(dirname "${BASH_SOURCE[0]}")/../..}" && pwd)"
cd "$root"
mapfile -t files < <(find include src apps tests bench examples fuzz -type f \( -name '*.cpp' -o -name '*.hpp' \) \
  -not -path '*/node_modules/*' 2>/dev/null | sort)
bad=()
for f in "${files[@]}"; do
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then bad+=("$f"); fi
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "format: ${#bad[@]} of ${#files[@]} files differ from .clang-format's layout (clang-format -i them):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "format: ${#files[@]} C++ files laid out as .clang-format says"
