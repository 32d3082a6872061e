#!/usr/bin/env bash
# Benchmark of `v3c stats` (issue: no slower than parsing with a null sink by more than 20%,
# memory independent of the stream's length).
#
#   bash scripts/bench-stats.sh [BUILD_DIR]
#
# Builds a Release tree in BUILD_DIR (default: build-bench at the project root) if needed. Inputs
# (in a temporary directory removed on exit): the largest V3C sample stream under
# ${V3C_STREAMS_DIR:-../shared/streams}; a synthetic stream of >= 1 GiB made of its units
# repeated (v3c_make_big_stream) and one of 1/4 of that size; the same two from the stream with
# the most syntax per byte (vdmc s3, atlas + base mesh + video); and an atlas sub-bitstream of
# 1M V-DMC mesh patches made by our Writer (v3c_atlas_bench make). For each: the best of
# $V3C_BENCH_RUNS (default 3) in-process runs of the parser with no sink and of the bit
# allocation (bench/stats_bench.cpp), their ratio, and the peak RSS of `v3c stats --format json`
# (/usr/bin/time -v). The parser alone is timed twice: with no sink (it then makes no events at
# all) and with a sink that ignores every event ("parse with a null sink", the issue's baseline).
# The null-sink parse and the stats are timed in $V3C_BENCH_PAIRS (default 9) pairs, one run of
# each after the other; the ratio is the median of the pairs' ratios, so that a load on the
# machine that comes and goes meets both runs of a pair alike.
# Writes docs/benchmarks-stats.md; V3C_BENCH_NOTE (optional) is added to its line on the machine
# (say, what else ran).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${1:-$ROOT/build-bench}"
STREAMS_DIR="${V3C_STREAMS_DIR:-$ROOT/../shared/streams}"
RUNS="${V3C_BENCH_RUNS:-3}"
PAIRS="${V3C_BENCH_PAIRS:-9}"
BIG_BYTES=$((1 << 30))
SMALL_BYTES=$((BIG_BYTES / 4))
SLOWDOWN_TARGET=1.20  # stats time / null-sink parse time
OUT_MD="$ROOT/docs/benchmarks-stats.md"

die() { echo "bench-stats.sh: $*" >&2; exit 1; }
[[ -x /usr/bin/time ]] || die "/usr/bin/time missing (apt-get install time)"

if [[ ! -f "$BUILD_DIR/CMakeCache.txt" ]]; then
  cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DV3C_BUILD_TESTS=OFF >/dev/null
fi
BUILD_TYPE="$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$BUILD_DIR/CMakeCache.txt")"
[[ "$BUILD_TYPE" == "Release" ]] || die "$BUILD_DIR is a '$BUILD_TYPE' build; give a Release one"
cmake --build "$BUILD_DIR" -j"$(nproc)" \
  --target v3c_cli v3c_make_big_stream v3c_atlas_bench v3c_stats_bench >/dev/null
V3C="$BUILD_DIR/cli/v3c"
MAKE_BIG="$BUILD_DIR/bench/v3c_make_big_stream"
ATLAS_BENCH="$BUILD_DIR/bench/v3c_atlas_bench"
STATS_BENCH="$BUILD_DIR/bench/v3c_stats_bench"

[[ -d "$STREAMS_DIR" ]] || die "no streams directory $STREAMS_DIR (set V3C_STREAMS_DIR)"
LARGEST="$(find "$STREAMS_DIR" -type f \( -name '*.vdmc' -o -name '*.vpcc' \) -printf '%s %p\n' |
  sort -n | tail -n1 | cut -d' ' -f2-)"
SYNTAX="$STREAMS_DIR/vdmc/s3_ld_inter_gvd/s3_ld_inter_gvd.vdmc"
ATLAS_SOURCE="$STREAMS_DIR/vdmc/s6_ai_3submesh_2tiles/s6_ai_3submesh_2tiles.vdmc"
[[ -f "$LARGEST" && -f "$SYNTAX" && -f "$ATLAS_SOURCE" ]] || die "streams missing under $STREAMS_DIR"

WORK="$(mktemp -d "${TMPDIR:-/tmp}/v3c-bench-stats.XXXXXX")"
trap 'rm -rf "$WORK"' EXIT

ROWS=""
WORST=""
WORST_STRESS=""
MEM_ROWS=""
MEM_OK=1

# worse RATIO WORST: the larger of the two (WORST may be empty).
worse() {
  if [[ -z "$2" ]] || awk -v a="$1" -v b="$2" 'BEGIN {exit !(a > b)}'; then echo "$1"; else echo "$2"; fi
}

# run_case LABEL FILE [stress]: null-sink parse and stats times, their ratio, and v3c stats' peak
# RSS. The verdict of the issue's target is over the largest stream; a third argument marks one
# of the stress inputs (most syntax per byte, most patches), which get a verdict of their own.
run_case() {
  local label="$1" file="$2" stress="${3:-}" bytes parse_s null_s stats_s ratio rss frames_s
  bytes="$(stat -c %s "$file")"
  parse_s="$("$STATS_BENCH" "$file" parse "$RUNS" | sed -n 's/^seconds=//p')"
  frames_s="$("$STATS_BENCH" "$file" frames "$RUNS" | sed -n 's/^seconds=//p')"
  "$STATS_BENCH" "$file" pair "$PAIRS" >"$WORK/pair.txt" || die "v3c_stats_bench failed on $file"
  null_s="$(sed -n 's/^null_seconds=//p' "$WORK/pair.txt")"
  stats_s="$(sed -n 's/^stats_seconds=//p' "$WORK/pair.txt")"
  ratio="$(awk -v r="$(sed -n 's/^median_ratio=//p' "$WORK/pair.txt")" 'BEGIN {printf "%.2f", r}')"
  /usr/bin/time -v -o "$WORK/time.txt" "$V3C" stats "$file" --format json -o /dev/null ||
    die "v3c stats failed on $file"
  rss="$(sed -n 's/^[[:space:]]*Maximum resident set size (kbytes): //p' "$WORK/time.txt")"
  LAST_RSS="$rss"
  # The verdict is over inputs of 10 MB and more: on a file of a few hundred kB the fixed cost
  # of setting up (a millisecond or so) is most of the time.
  if ((bytes >= 10000000)); then
    if [[ -z "$stress" ]]; then
      WORST="$(worse "$ratio" "$WORST")"
    else
      WORST_STRESS="$(worse "$ratio" "$WORST_STRESS")"
    fi
  fi
  ROWS+="| $label | $(awk -v b="$bytes" 'BEGIN {printf "%.1f", b / 1e6}') | $(awk -v b="$bytes" -v s="$parse_s" 'BEGIN {printf "%.0f", b / s / 1e6}') | $(awk -v b="$bytes" -v s="$null_s" 'BEGIN {printf "%.0f", b / s / 1e6}') | $(awk -v b="$bytes" -v s="$stats_s" 'BEGIN {printf "%.0f", b / s / 1e6}') | **$ratio** | $(awk -v b="$bytes" -v s="$frames_s" 'BEGIN {printf "%.0f", b / s / 1e6}') | $(awk -v f="$frames_s" -v n="$null_s" 'BEGIN {printf "%.2f", f / n}') | $(awk -v k="$rss" 'BEGIN {printf "%.1f", k / 1024}') |
"
}

for source in "$LARGEST" "$SYNTAX"; do
  rel="${source#"$STREAMS_DIR"/}"
  stress=""
  [[ "$source" == "$LARGEST" ]] || stress=stress
  echo "source: $rel"
  run_case "\`$rel\`" "$source" $stress
  "$MAKE_BIG" "$source" "$WORK/small.v3c" "$SMALL_BYTES" >/dev/null
  run_case "\`$rel\` repeated to 1/4 GiB" "$WORK/small.v3c" $stress
  small_rss="$LAST_RSS"
  rm -f "$WORK/small.v3c"
  "$MAKE_BIG" "$source" "$WORK/big.v3c" "$BIG_BYTES" >/dev/null
  run_case "\`$rel\` repeated to 1 GiB" "$WORK/big.v3c" $stress
  big_rss="$LAST_RSS"
  rm -f "$WORK/big.v3c"
  growth="$(awk -v a="$big_rss" -v b="$small_rss" 'BEGIN {printf "%.1f", (a - b) / 1024}')"
  # Flat: the 4x longer stream may use at most 25% + 4 MiB more.
  if ((big_rss > small_rss + small_rss / 4 + 4096)); then MEM_OK=0; fi
  MEM_ROWS+="| \`$rel\` | $(awk -v k="$small_rss" 'BEGIN {printf "%.1f", k / 1024}') | $(awk -v k="$big_rss" 'BEGIN {printf "%.1f", k / 1024}') | $growth |
"
done

echo "atlas of 1M patches"
"$ATLAS_BENCH" make "$ATLAS_SOURCE" "$WORK/atlas.v3c" 1000000 >/dev/null
run_case "atlas of 1M mesh patches (\`${ATLAS_SOURCE#"$STREAMS_DIR"/}\`, our Writer)" "$WORK/atlas.v3c" stress
rm -f "$WORK/atlas.v3c"

# Instructions (callgrind), which a busy machine does not disturb: of the null-sink parse and of
# stats over the source repeated to 8 MiB and to 16 MiB. The difference is what each further
# 8 MiB costs, without the fixed costs of starting up; its ratio is the per-byte slowdown.
INSN_ROWS=""
instructions() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$STATS_BENCH" "$1" "$2" 1 2>&1 |
    sed -n 's/^==[0-9]*== Collected : //p'
}
if command -v valgrind >/dev/null; then
  for source in "$LARGEST" "$SYNTAX"; do
    rel="${source#"$STREAMS_DIR"/}"
    echo "instructions: $rel"
    "$MAKE_BIG" "$source" "$WORK/a.v3c" $((8 << 20)) >/dev/null
    "$MAKE_BIG" "$source" "$WORK/b.v3c" $((16 << 20)) >/dev/null
    na="$(instructions "$WORK/a.v3c" null)" nb="$(instructions "$WORK/b.v3c" null)"
    sa="$(instructions "$WORK/a.v3c" stats)" sb="$(instructions "$WORK/b.v3c" stats)"
    mb="$(awk -v a="$(stat -c %s "$WORK/a.v3c")" -v b="$(stat -c %s "$WORK/b.v3c")" \
      'BEGIN {printf "%.1f", (b - a) / 1e6}')"
    rm -f "$WORK/a.v3c" "$WORK/b.v3c"
    INSN_ROWS+="| \`$rel\` | $mb | $(awk -v a="$na" -v b="$nb" 'BEGIN {printf "%.2f", (b - a) / 1e6}') | $(awk -v a="$sa" -v b="$sb" 'BEGIN {printf "%.2f", (b - a) / 1e6}') | **$(awk -v na="$na" -v nb="$nb" -v sa="$sa" -v sb="$sb" 'BEGIN {printf "%.2f", (sb - sa) / (nb - na)}')** |
"
  done
  INSN_TABLE="| source | further MB | null-sink parse (M instructions) | stats (M instructions) | ratio |
|---|---:|---:|---:|---:|
$INSN_ROWS"
else
  INSN_TABLE="(not measured: valgrind is not installed; \`apt-get install valgrind\`)"
fi

if awk -v a="$WORST" -v t="$SLOWDOWN_TARGET" 'BEGIN {exit !(a <= t)}'; then
  SPEED_VERDICT="**met**: on the largest stream repeated to 1/4 and 1 GiB, stats takes at most $WORST times the null-sink parse (target <= $SLOWDOWN_TARGET)."
else
  SPEED_VERDICT="**MISSED**: on the largest stream repeated to 1/4 and 1 GiB, stats takes up to $WORST times the null-sink parse (target <= $SLOWDOWN_TARGET)."
fi
if awk -v a="$WORST_STRESS" -v t="$SLOWDOWN_TARGET" 'BEGIN {exit !(a <= t)}'; then
  SPEED_VERDICT+=" The stress inputs (s3 repeated, the atlas of 1M patches) are within it too: at most $WORST_STRESS."
else
  SPEED_VERDICT+=" The stress inputs (s3 repeated, the atlas of 1M patches) are not: up to $WORST_STRESS."
fi
if ((MEM_OK)); then
  MEM_VERDICT="**met**: the peak RSS of a 4x longer stream stays within 25% + 4 MiB."
else
  MEM_VERDICT="**MISSED**: the peak RSS grows with the stream's length (see the table)."
fi

CPU_MODEL="$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n1)"
cat >"$OUT_MD" <<MD
# \`v3c stats\` benchmark

Generated by \`bash scripts/bench-stats.sh [BUILD_DIR]\`; rerun it to refresh this file.

Each input is read at full depth by the parser with no sink (it then makes no events), by the
parser with a sink that ignores every event (the null sink), and by the bit allocation of
\`v3c stats\` (bench/stats_bench.cpp, in one process; MB/s of input, the best of $RUNS runs
without a sink and of $PAIRS pairs of a null-sink run and a stats run, one after the other);
\`v3c stats FILE --format json -o /dev/null\` gives the peak RSS (\`/usr/bin/time -v\`).
Ratio = stats time / null-sink parse time, the median over the pairs (1.00: no cost over
parsing). Frame assembly: the null-sink parse into \`decoder::FrameAssembler\` (patches placed,
every frame taken; the best of $RUNS runs); frames ratio = its time / the best null-sink time
(target: at most 1.05).

Machine: $CPU_MODEL, $(nproc) cores; $(date -u +%Y-%m-%d).${V3C_BENCH_NOTE:+ $V3C_BENCH_NOTE}

| input | MB | parse, no sink (MB/s) | parse, null sink (MB/s) | stats (MB/s) | ratio | frame assembly (MB/s) | frames ratio | v3c stats peak RSS (MiB) |
|---|---:|---:|---:|---:|---:|---:|---:|---:|
$ROWS
Target, at most 20% slower than the null-sink parse: $SPEED_VERDICT

The same by instructions (callgrind, which other work on the machine does not disturb): each
source repeated to 8 MiB and to 16 MiB, and what the further 8 MiB cost, without the fixed costs
of starting up (loading, the caches of the bit allocation).

$INSN_TABLE

| source | peak RSS, 1/4 GiB (MiB) | peak RSS, 1 GiB (MiB) | growth (MiB) |
|---|---:|---:|---:|
$MEM_ROWS
Target, memory independent of length: $MEM_VERDICT
The rows (one per V3C unit, coded frame, video picture, frame and patch lineage) are kept in
pages, 16 of 64 KiB a table in memory and the rest in a temporary file; the roll-up tree, NAL
unit types, patch modes, tiles and submeshes are bounded by the syntax, not the length
(docs/stats.md, "Memory").
MD
echo "wrote $OUT_MD"
