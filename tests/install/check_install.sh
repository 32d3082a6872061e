#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, builds tests/install/consumer against it with
# find_package(v3c), and runs it on the bundled example (4 units).
#   check_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
test -x "$work/prefix/bin/v3c"
cmake -S "$src/tests/install/consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" -j2 >/dev/null
out=$("$work/build/count_units" "$src/streams/example/example.v3c")
echo "consumer: $out"
[ "$out" = "4 units" ]
"$work/prefix/bin/v3c" parse --strict "$src/streams/example/example.v3c" -o /dev/null
echo "install check passed"
