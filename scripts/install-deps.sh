#!/usr/bin/env bash
# Installs what footing needs from Debian's packages, and the browser test's pinned node packages.
# Idempotent: does nothing when all is there.
# Works as root, or as a user with sudo.
set -euo pipefail
packages=(
  build-essential cmake ninja-build ccache
  libeigen3-dev libboost-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev libglpk-dev
  libcairo2-dev pkg-config poppler-utils
  clang-format
  clang libclang-rt-dev
  chromium fonts-dejavu-core
  python3-numpy python3-scipy python3-yaml
  python3-dev pybind11-dev python3-pybind11 python3-pytest python3-hypothesis python3-matplotlib
  python3-nbconvert python3-ipykernel jupyter-nbconvert
)
# Node runs the browser test (tests/server/browser/). A node that brings its own npm is kept: Debian's
# npm would conflict with it.
if ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi
  echo "footing: installing ${missing[*]}" >&2
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The browser test's node packages, exactly as package-lock.json pins them (playwright-core; it
# drives Debian's chromium and downloads no browser). Skipped when node_modules already holds them.
browser="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/server/browser"
stamp="$browser/node_modules/.footing-package-lock.sha256"
lock_sum="$(sha256sum < "$browser/package-lock.json")"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$lock_sum" ]; then
  echo "footing: installing the browser test's node packages (npm ci in tests/server/browser)" >&2
  npm ci --prefix "$browser" --no-audit --no-fund --loglevel=error
  echo "$lock_sum" > "$stamp"
fi
