#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, builds tests/install/consumer against it with
# find_package(v3c), runs it on the bundled example (4 units, a 3-picture texture), decodes the
# example's texture to PNG with the installed v3c and reads a PNG back (which loads the installed
# image module).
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
out=$("$work/build/count_pictures" "$src/streams/example/texture.h265")
echo "consumer: $out"
[ "$out" = "3 pictures" ]
"$work/prefix/bin/v3c" parse --strict "$src/streams/example/example.v3c" -o /dev/null
test -f "$work/prefix/lib/v3c/v3c_image.so"
# Decoding to PNG needs no image module (libavcodec writes PNG); reading a PNG back loads the
# installed module, not the build tree's (the dynamic loader says).
LD_DEBUG=files "$work/prefix/bin/v3c" decode --video "$src/streams/example/example.v3c" \
  -o "$work/decoded" 2>"$work/loader.txt"
test -f "$work/decoded/unit003_avd_atlas0_attr0_map0_0002.png"
if grep -q "v3c_image.so" "$work/loader.txt"; then
  echo "decode --video loaded the image module" >&2
  exit 1
fi
LD_DEBUG=files "$work/prefix/bin/v3c" hash "$work/decoded/unit003_avd_atlas0_attr0_map0_0002.png" \
  >/dev/null 2>"$work/loader.txt"
grep -q "file=$work/prefix/lib/v3c/v3c_image.so" "$work/loader.txt"
echo "install check passed"
