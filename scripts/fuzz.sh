#!/usr/bin/env bash
# Runs the libFuzzer targets (ASan, UBSan) of a build configured with -DV3C_FUZZ=ON (clang):
#
#   scripts/fuzz.sh BUILD_DIR SECONDS [TARGET...]     each target for SECONDS (default: all)
#
# Seeds are made first, by v3c_fuzz_seed_extract, from streams/example and every stream of
# V3C_STREAMS_DIR (default ../shared/streams); the committed regressions/<target>/ inputs are
# seeds too. Environment:
#   V3C_FUZZ_RUNS=N       stop each target after N executions (-runs=N; SECONDS still bounds it,
#                         0 for no time bound): the long run, see scripts/fuzz-long.sh
#   V3C_FUZZ_WORK=DIR     keep seeds, corpora, logs and crash inputs there (default: a temporary
#                         folder, removed at the end unless something was found), and add a line
#                         per target run to DIR/ledger.tsv (date, commit, target, executions,
#                         seconds, result), which scripts/fuzz-long.sh sums
#   V3C_FUZZ_TIMEOUT=S    seconds an input may take (default 10); V3C_FUZZ_RSS_MB (default 2048)
#   V3C_FUZZ_FLAGS="..."  more libFuzzer flags, as words (scripts/fuzz-long.sh: -entropic=0)
#   V3C_FUZZ_SEED_EXTRACT=PATH  the seed extractor to use (default: BUILD_DIR's; any build's
#                         v3c_fuzz_seed_extract does, CI takes the one of its test build)
#   V3C_FUZZ_JOBS=N       targets run at once (default: one a core)
# Prints, per target, the executions and a summary table (markdown). A target stopped by SIGINT
# (pkill -INT -f '_fuzzer -') ends with its executions so far and the result "stopped". A crash,
# leak, timeout or out-of-memory input stays in WORK/artifacts/<target>/; the script says where
# to add it as a regression (tests/fuzz/regressions/<target>/). Exits 1 when any target found
# something.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
if [ $# -lt 2 ]; then
  echo "usage: scripts/fuzz.sh BUILD_DIR SECONDS [TARGET...]" >&2
  exit 2
fi
build=$(cd "$1" && pwd)
seconds=$2
shift 2
all_targets=(v3c_stream atlas_data common_atlas_data base_mesh_data displacement_data
  edgebreaker draco motion ac_displacement video_unit decoder stats frames)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")
streams=${V3C_STREAMS_DIR:-$root/../shared/streams}
runs=${V3C_FUZZ_RUNS:-}
timeout=${V3C_FUZZ_TIMEOUT:-10}
rss=${V3C_FUZZ_RSS_MB:-2048}
fuzz=$build/tests/fuzz
if [ -n "${V3C_FUZZ_WORK:-}" ]; then
  work=$V3C_FUZZ_WORK
  keep=1
else
  work=$(mktemp -d)
  keep=0
fi
mkdir -p "$work"

# Longest input libFuzzer makes (and seeds are cut to): whole streams and video units need more.
max_len() {
  case $1 in
    v3c_stream | decoder | video_unit | stats | frames) echo 65536 ;;
    *) echo 16384 ;;
  esac
}

inputs=("$root"/streams/example/*)
if [ -d "$streams" ]; then
  while IFS= read -r f; do inputs+=("$f"); done < <(find "$streams" -type f \
    \( -name '*.vpcc' -o -name '*.vdmc' -o -name '*.v3c' -o -name '*.drc' -o -name '*.h265' \) | sort)
else
  echo "== fuzz: no external streams at $streams: seeds from streams/example only"
fi
rm -rf "$work/seeds"
"${V3C_FUZZ_SEED_EXTRACT:-$fuzz/v3c_fuzz_seed_extract}" "$work/seeds" "${inputs[@]}"
# The Edgebreaker test vectors code what no stream does (normals, signalled duplicates).
mkdir -p "$work/seeds/edgebreaker"
cp "$root"/tests/data/edgebreaker/*.eb "$work/seeds/edgebreaker/"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
[ -z "$(git -C "$root" status --porcelain --untracked-files=no 2>/dev/null)" ] || commit+="+changes"
found=0
table="| target | execs | seconds | exec/s | peak RSS (MB) | result |
|---|---|---|---|---|---|"
# One target: its libFuzzer run, then its report in $work/results/<target> (lines printed, then
# the table row), so that targets can run side by side and still report in order.
run_target() {
  local t=$1 bin=$fuzz/${1}_fuzzer out=$work/results/$1
  local corpus=$work/corpus/$t artifacts=$work/artifacts/$t log=$work/logs/$t.log
  mkdir -p "$corpus" "$artifacts" "$work/logs" "$work/seeds/$t"
  local seeds=("$work/seeds/$t")
  [ -d "$root/tests/fuzz/regressions/$t" ] && seeds+=("$root/tests/fuzz/regressions/$t")
  local args=(-timeout="$timeout" -rss_limit_mb="$rss" -max_len="$(max_len "$t")"
    -print_final_stats=1 -artifact_prefix="$artifacts/")
  [ "$seconds" != 0 ] && args+=(-max_total_time="$seconds")
  [ -n "$runs" ] && args+=(-runs="$runs")
  # shellcheck disable=SC2206 # flags are words
  [ -n "${V3C_FUZZ_FLAGS:-}" ] && args+=(${V3C_FUZZ_FLAGS})
  local start end rc=0
  start=$(date +%s.%N)
  "$bin" "${args[@]}" "$corpus" "${seeds[@]}" >"$log" 2>&1 || rc=$?
  end=$(date +%s.%N)
  local execs peak took rate result=ok finding
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  peak=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -1)
  took=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.0f", b - a }')
  rate=$(awk -v n="${execs:-0}" -v s="$took" 'BEGIN { printf "%.0f", (s > 0 ? n / s : 0) }')
  finding=$(grep -o -m1 -E 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer): [a-zA-Z-]+|runtime error|rewrite differs|out-of-memory|timeout' "$log" || true)
  {
    echo "== fuzz: $t (${seconds}s${runs:+, at most $runs runs})"
    if [ "$rc" != 0 ] && [ -z "$finding" ] && grep -q 'libFuzzer: run interrupted' "$log"; then
      # Stopped by SIGINT (pkill -INT -f '_fuzzer -'): libFuzzer printed its final stats, and
      # what ran until then found nothing.
      result=stopped
    elif [ "$rc" != 0 ]; then
      result=${finding:-exit $rc}
      echo "   FOUND ($result); the log: $log"
      for a in "$artifacts"/*; do
        [ -f "$a" ] || continue
        echo "   input: $a"
        echo "   add it as a regression: cp '$a' $root/tests/fuzz/regressions/$t/<what-it-is>"
      done
      if [ -z "$execs" ]; then
        execs=$(grep -o -E '^#[0-9]+' "$log" | tail -1 | tr -d '#' || true)
      fi
    fi
    echo "   ${execs:-?} executions in ${took}s (${rate}/s), peak RSS ${peak:-?} MB: $result"
    echo "| $t | ${execs:-?} | $took | $rate | ${peak:-?} | $result |"
  } >"$out"
  if [ "$keep" = 1 ]; then
    printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$(date -u +%FT%TZ)" "$commit" "$t" "${execs:-0}" \
      "$took" "$result" >>"$work/ledger.tsv"
  fi
  [ "$result" = ok ] || [ "$result" = stopped ]
}

for t in "${targets[@]}"; do
  if [ ! -x "$fuzz/${t}_fuzzer" ]; then
    echo "== fuzz: $fuzz/${t}_fuzzer is not built" >&2
    exit 2
  fi
done
jobs=${V3C_FUZZ_JOBS:-$(nproc)}
rm -rf "$work/results"
mkdir -p "$work/results"
running=0
for t in "${targets[@]}"; do
  if [ "$running" -ge "$jobs" ]; then
    wait -n || true
    running=$((running - 1))
  fi
  run_target "$t" &
  running=$((running + 1))
done
wait || true
for t in "${targets[@]}"; do
  head -n -1 "$work/results/$t"
  table+=$'\n'"$(tail -n 1 "$work/results/$t")"
  grep -q '^   FOUND' "$work/results/$t" && found=1
done
echo
echo "$table"
if [ "$found" = 1 ]; then
  echo "== fuzz: findings kept in $work"
  exit 1
fi
[ "$keep" = 1 ] || rm -rf "$work"
