#!/usr/bin/env bash
# Every output of two builds of v3c, compared byte for byte with their exit codes: for a refactor
# that must change nothing a user sees. For every input file: parse (JSON, NDJSON, text, one
# --select), stats (JSON, CSV, text, HTML), diff against itself and against the next input,
# rewrite, decode --video with its hashes, and decode -o with the conformance logs. Lists each difference and exits 1 if there is one.
#
#   scripts/compare-outputs.sh OLD_V3C NEW_V3C OUT_DIR [FILE_OR_DIR...]
#
# Without inputs: the V-PCC and V-DMC streams of ../shared/streams (V3C_STREAMS_DIR). A fuzz
# corpus (scripts/fuzz-long.sh keeps one) is a good second input.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
if [ $# -lt 3 ]; then
  echo "usage: scripts/compare-outputs.sh OLD_V3C NEW_V3C OUT_DIR [FILE_OR_DIR...]" >&2
  exit 2
fi
old=$(realpath "$1")
new=$(realpath "$2")
out=$(realpath -m "$3")
shift 3
streams=${V3C_STREAMS_DIR:-$root/../shared/streams}
if [ $# -eq 0 ]; then
  set -- "$streams/vpcc" "$streams/vdmc"
fi
inputs=()
for a in "$@"; do inputs+=("$(realpath "$a")"); done
mapfile -t files < <(find "${inputs[@]}" -type f \( -name '*.vpcc' -o -name '*.vdmc' -o -name '*.v3c' \
  -o -path '*corpus*' \) | sort)
rm -rf "$out"
mkdir -p "$out/old" "$out/new"

differences=0
# run TAG COMMAND_ARGS...: the command with each build; OUT is its output file.
run() {
  local tag=$1
  shift
  local side cli rc
  for side in old new; do
    cli=$old
    [ "$side" = new ] && cli=$new
    local dir=$out/$side/$tag
    mkdir -p "$dir"
    (cd "$dir" && timeout 120 "$cli" "$@" > stdout 2> stderr; echo $? > rc)
    # What changes from run to run: decode's time taken, FFmpeg's log context addresses.
    sed -E -i -e 's/ in [0-9.]+ s(,|$)/\1/' -e 's/@ 0x[0-9a-f]+/@ 0x/' "$dir/stderr"
  done
  if ! diff -r -q "$out/old/$tag" "$out/new/$tag" > /dev/null; then
    differences=$((differences + 1))
    echo "differs: $tag: v3c $*"
    diff -r -q "$out/old/$tag" "$out/new/$tag" | sed 's/^/  /'
  fi
}

n=${#files[@]}
for ((i = 0; i < n; i++)); do
  f=${files[$i]}
  next=${files[$(((i + 1) % n))]}
  t=$(printf '%04d' "$i")
  run "$t.parse.json" parse "$f" -o out
  run "$t.parse.ndjson" parse "$f" --format ndjson -o out
  run "$t.parse.text" parse "$f" --format text -o out
  run "$t.parse.select" parse "$f" --select 'units[*].nal_units[*].atlas_tile_header.ath_type' -o out
  run "$t.stats.json" stats "$f" -o out
  run "$t.stats.csv" stats "$f" --format csv -o out
  run "$t.stats.text" stats "$f" --format text -o out
  run "$t.stats.html" stats "$f" --format html -o out
  run "$t.diff.self" diff "$f" "$f" -o out
  run "$t.diff.next" diff "$f" "$next" --format json -o out
  run "$t.rewrite" rewrite "$f" -o out
  run "$t.decode" decode "$f" --video -o dec --hashes hashes.json
  run "$t.decode.meshes" decode "$f" -o meshes --conformance-log logs
done
echo "$n files, $differences differences"
[ "$differences" -eq 0 ]
