#!/usr/bin/env bash
# cmake --install of the build tree into PREFIX (emptied first), and what must be there: the
# command line, every public header, the four libraries and the CMake package.
# Usage: install.sh BUILD_DIR SOURCE_DIR PREFIX LIBDIR
set -euo pipefail
build=$1 source=$2 prefix=$3 libdir=$4
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" > /dev/null
missing=0
expect() {
  if [ ! -e "$prefix/$1" ]; then
    echo "missing from the install: $1"
    missing=1
  fi
}
expect bin/footing
for header in "$source"/include/footing/*.hpp; do expect "include/footing/$(basename "$header")"; done
for part in core io report viewer; do
  expect "$libdir/libfooting_$part.a"
  expect "$libdir/cmake/footing/footing-$part-targets.cmake"
done
expect "$libdir/cmake/footing/footing-config.cmake"
expect "$libdir/cmake/footing/footing-config-version.cmake"
[ "$missing" = 0 ] || exit 1
version=$("$prefix/bin/footing" --version)
grep -q 'VERSION 0\.2\.0 ' "$source/CMakeLists.txt"
[ "$version" = 0.2.0 ] || { echo "footing --version: '$version', not 0.2.0"; exit 1; }
echo "installed into $prefix"
