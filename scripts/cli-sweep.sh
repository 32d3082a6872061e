#!/usr/bin/env bash
# The commands no fuzz target runs, over a corpus, with the ASan and UBSan build of the CLI: for
# every file, `v3c diff FILE FILE` (must exit 0, or 3 when the stream cannot be parsed: a stream
# never differs from itself), `v3c diff FILE EXAMPLE --format json` (0, 3 or 4), `v3c parse FILE
# --select PATH`, without and with --where (0 or 3), and `v3c stats FILE --format html` (0 or 3).
# Any sanitizer report, other exit code or timeout (60 s) is a finding: the script lists each
# with the command that gives it, keeps the stderr in OUT_DIR, and exits 1 when there was one
# (docs/fuzzing.md).
#
#   scripts/cli-sweep.sh ASAN_CLI OUT_DIR FILE_OR_DIR...
#
# ASAN_CLI is the `v3c` of `cmake -DV3C_SANITIZE=ON` (scripts/test.sh builds it in
# build-asan/cli/v3c); the inputs are typically a fuzz corpus (fuzz-long-work/corpus/v3c_stream).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
if [ $# -lt 3 ]; then
  echo "usage: scripts/cli-sweep.sh ASAN_CLI OUT_DIR FILE_OR_DIR..." >&2
  exit 2
fi
cli=$1
out=$2
shift 2
mkdir -p "$out"
example=$root/streams/example/example.v3c
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}

findings=0
files=0
# run NAME ALLOWED_EXIT_CODES COMMAND...: one command on one input.
run() {
  local name=$1 allowed=$2
  shift 2
  local err=$out/stderr
  timeout 60 "$@" > /dev/null 2> "$err"
  local rc=$?
  local why=
  if grep -q -E 'ERROR: (AddressSanitizer|LeakSanitizer)|runtime error' "$err"; then
    why="sanitizer report"
  elif [ "$rc" -eq 124 ]; then
    why="timeout"
  elif [[ " $allowed " != *" $rc "* ]]; then
    why="exit $rc (expected one of: $allowed)"
  fi
  if [ -n "$why" ]; then
    findings=$((findings + 1))
    local kept=$out/finding-$findings.$name.stderr
    mv "$err" "$kept"
    echo "finding $findings: $why: $* (stderr: $kept)"
  fi
}

while IFS= read -r f; do
  files=$((files + 1))
  run self_diff "0 3" "$cli" diff "$f" "$f" -o /dev/null
  run diff_example "0 3 4" "$cli" diff "$f" "$example" --format json -o /dev/null
  run select "0 3" "$cli" parse "$f" --select 'units[*].nal_units[*].atlas_tile_header.ath_type' \
    -o /dev/null
  run select_where "0 3" "$cli" parse "$f" --select '**' --where atlas_frame_index=1 \
    --where size=4 --max-memory 1M -o /dev/null
  run stats_html "0 3" "$cli" stats "$f" --format html -o /dev/null
done < <(find "$@" -type f | sort)
rm -f "$out/stderr"
echo "$files inputs, 5 commands each: $findings findings"
[ "$findings" -eq 0 ]
