#!/usr/bin/env bash
# Runs the parse fuzzer: scripts/fuzz.sh BUILD_DIR SECONDS [CORPUS_DIR]
# The seed corpus is the bundled example, the regression inputs and every V3C stream of the
# external set; new inputs found go to CORPUS_DIR (default: a temporary folder). A crash leaves
# its input as crash-* in the current folder: add it to tests/fuzz/regressions/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$1
seconds=$2
streams=${V3C_STREAMS_DIR:-$root/../shared/streams}
corpus=${3:-$(mktemp -d)}
mkdir -p "$corpus"
seeds=$(mktemp -d)
trap 'rm -rf "$seeds"' EXIT
cp "$root"/streams/example/*.v3c "$root"/tests/fuzz/regressions/* "$seeds"/
if [ -d "$streams" ]; then
  find "$streams" \( -name '*.vpcc' -o -name '*.vdmc' \) -size -100k -exec cp {} "$seeds"/ \;
fi
"$build/tests/fuzz/parse_fuzzer" -max_total_time="$seconds" -max_len=8192 -timeout=10 \
  -rss_limit_mb=2048 -print_final_stats=1 "$corpus" "$seeds"
