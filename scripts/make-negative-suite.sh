#!/usr/bin/env bash
# Makes the negative conformance suite: corrupted copies of the streams of STREAMS_DIR, one case
# of the malformed corpus (tests/malformed/cases.json) each, and OUT_DIR/negative.json naming them,
# each a stream a decoder must refuse. Needs a build configured with -DV3C_BUILD_TESTS=ON.
#   scripts/make-negative-suite.sh STREAMS_DIR OUT_DIR [BUILD_DIR]
#   v3c conform OUT_DIR/negative.json [--decoder 'CMD']
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
if [ $# -lt 2 ]; then
  echo "usage: $0 STREAMS_DIR OUT_DIR [BUILD_DIR]" >&2
  exit 1
fi
build=${3:-$root/build}
cmake --build "$build" --target v3c_make_negative_suite -j2 >/dev/null
"$build/tests/integration/v3c_make_negative_suite" "$root/tests/malformed/cases.json" "$1" "$2"
