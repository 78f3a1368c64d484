#!/usr/bin/env bash
# .ci/run with its steps stubbed (scripts/install-deps.sh and fuzz/run.sh in a copy of the tree;
# cmake and ctest first on PATH): it runs all eight when all pass, and stops at the first failing
# step of any list with that step's exit code. (Under set -e a failure inside an && list does not
# end a script by itself: the run once went on to the sanitizer build, and passed, after a failed
# build.)
#
#   bash tests/ci/run_test.sh SOURCE_DIR
set -u
src=${1:?usage: run_test.sh SOURCE_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/tree/.ci" "$work/tree/scripts" "$work/tree/fuzz" "$work/bin"
cp "$src/.ci/run" "$work/tree/.ci/run"
log=$work/steps
# Each stub logs its step and fails, with a code of its own, where FAIL names it.
cat > "$work/tree/scripts/install-deps.sh" <<EOF
echo install-deps >> "$log"
[ "\${FAIL:-}" != install-deps ] || exit 9
EOF
cat > "$work/tree/fuzz/run.sh" <<EOF
echo "fuzz \$*" >> "$log"
[ "\${FAIL:-}" != "fuzz \$*" ] || exit 8
EOF
for tool in cmake ctest; do
  cat > "$work/bin/$tool" <<EOF
#!/usr/bin/env bash
step="$tool \$*"
echo "\$step" >> "$log"
[ "\$step" != "\${FAIL:-}" ] || exit 7
EOF
  chmod +x "$work/bin/$tool"
done
run() {
  : > "$log"
  FAIL=$1 PATH="$work/bin:$PATH" bash "$work/tree/.ci/run" > /dev/null 2>&1
  echo $?
}
failed=0
rc=$(run none)
n=$(wc -l < "$log")
if [ "$rc" != 0 ] || [ "$n" != 8 ]; then
  echo "every step passing: exit $rc after $n steps (want 0 after 8)"
  failed=1
fi
steps=("install-deps" "cmake --preset release" "cmake --build --preset release" "ctest --preset release"
       "cmake --preset sanitize" "cmake --build --preset sanitize" "ctest --preset sanitize" "fuzz 30")
for i in "${!steps[@]}"; do
  step=${steps[$i]}
  want=7
  [ "$step" = install-deps ] && want=9
  [ "$step" = "fuzz 30" ] && want=8
  rc=$(run "$step")
  n=$(wc -l < "$log")
  if [ "$rc" != "$want" ] || [ "$n" != $((i + 1)) ]; then
    echo "'$step' failing: exit $rc after $n steps (want $want after $((i + 1)))"
    failed=1
  fi
done
[ "$failed" = 0 ] && echo "ci: .ci/run stops at each failing step with its code"
exit "$failed"
