#!/usr/bin/env bash
# Regenerates the bundled example stream, streams/example/example.v3c, with the project's own
# Writer (streams/make_example.cpp) around the HEVC texture streams/example/texture.h265.
#   scripts/make-example.sh [--texture] [BUILD_DIR]
# --texture first re-encodes the texture: a 64x64, 3-frame test pattern from ffmpeg's libx265
# (Debian package ffmpeg); another x265 version may give other bytes.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
texture=0
if [ "${1:-}" = "--texture" ]; then texture=1; shift; fi
build=${1:-$root/build}
cmake --build "$build" --target v3c_make_example -j2 >/dev/null
if [ $texture = 1 ]; then
  ffmpeg -hide_banner -loglevel error -y -f lavfi -i testsrc=size=64x64:rate=25 -frames:v 3 \
    -pix_fmt yuv420p -c:v libx265 -x265-params log-level=none:keyint=3 \
    "$root/streams/example/texture.h265"
fi
"$build/streams/v3c_make_example" "$root/streams/example/texture.h265" "$root/streams/example/example.v3c"
echo "wrote streams/example/example.v3c ($(stat -c %s "$root/streams/example/example.v3c") bytes)"
