#!/usr/bin/env bash
# Throughput and memory benchmark of the v3c CLI on large V3C sample streams.
#
#   bash scripts/bench.sh [BUILD_DIR]
#
# Builds a Release tree in BUILD_DIR (default: build-bench at the project root) if needed, takes
# the largest V3C sample stream (*.vdmc, *.vpcc) under ${V3C_STREAMS_DIR:-../shared/streams},
# repeats its units into a stream of at least 1 GiB (v3c_make_big_stream, in a temporary
# directory removed on exit) and measures:
#   a) v3c parse BIG --depth units --format json -o /dev/null   (framing: MB/s, peak RSS)
#   b) the same on a 4x smaller stream                          (peak RSS must not grow)
#   c) v3c parse MID --format json|ndjson -o OUT, MID ~100 MB    (MB/s of JSON output)
#   d) v3c rewrite BIG -o OUT                                    (MB/s)
#   e) atlas data of >= 1M patches, made with our Writer from the V-PCC and a V-DMC stream's
#      atlas (v3c_atlas_bench make): patch data units per second through the Reader with no
#      sink (v3c_atlas_bench read), and v3c parse --format json on it (MB/s of JSON)
# Each figure is the best of $V3C_BENCH_RUNS runs (default 3). Wall time is taken with a
# nanosecond clock around the command; peak RSS is "Maximum resident set size" from
# /usr/bin/time -v. Writes the results to docs/benchmarks.md.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${1:-$ROOT/build-bench}"
STREAMS_DIR="${V3C_STREAMS_DIR:-$ROOT/../shared/streams}"
RUNS="${V3C_BENCH_RUNS:-3}"
BIG_BYTES=$((1 << 30))       # >= 1 GiB
SMALL_BYTES=$((BIG_BYTES / 4))
MID_BYTES=100000000          # ~100 MB for the JSON writer
OUT_MD="$ROOT/docs/benchmarks.md"

# Targets.
FRAMING_TARGET_MBS=1000      # >= 1 GB/s at --depth units
ATLAS_PATCHES=1000000        # patches in each atlas benchmark stream
PDU_TARGET=5000000           # >= 5M patch data units per second, Reader with no sink
JSON_TARGET_MBS=50           # >= 50 MB/s of JSON on the atlas stream
JSON_RATIO_TARGET=2          # indented JSON at most 2x the time of NDJSON on the same stream
ATLAS_SOURCES=(vpcc/bunny_vox9_RA_4f.vpcc vdmc/s6_ai_3submesh_2tiles/s6_ai_3submesh_2tiles.vdmc)
RSS_GROWTH_SLACK_KB=4096     # big-file peak RSS may exceed the 4x smaller file's by 25% + 4 MiB

die() { echo "bench.sh: $*" >&2; exit 1; }

# --- tools --------------------------------------------------------------------------------------
if [[ ! -x /usr/bin/time ]]; then
  echo "bench.sh: /usr/bin/time missing; installing the apt package 'time'" >&2
  SUDO=""
  [[ $(id -u) -eq 0 ]] || SUDO="sudo"
  $SUDO apt-get update -qq && $SUDO apt-get install -y -qq time >/dev/null
  [[ -x /usr/bin/time ]] || die "could not install /usr/bin/time"
fi

# --- build --------------------------------------------------------------------------------------
if [[ ! -f "$BUILD_DIR/CMakeCache.txt" ]]; then
  cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DV3C_BUILD_TESTS=OFF >/dev/null
fi
BUILD_TYPE="$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$BUILD_DIR/CMakeCache.txt")"
[[ "$BUILD_TYPE" == "Release" ]] ||
  die "$BUILD_DIR is a '$BUILD_TYPE' build; give a Release build directory (or a new one)"
cmake --build "$BUILD_DIR" -j"$(nproc)" --target v3c_cli v3c_make_big_stream v3c_atlas_bench >/dev/null
V3C="$BUILD_DIR/cli/v3c"
MAKE_BIG="$BUILD_DIR/bench/v3c_make_big_stream"
ATLAS_BENCH="$BUILD_DIR/bench/v3c_atlas_bench"
[[ -x "$V3C" && -x "$MAKE_BIG" ]] || die "build did not produce $V3C and $MAKE_BIG"
COMPILER="$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$BUILD_DIR/CMakeCache.txt")"
COMPILER_VERSION="$("$COMPILER" --version | head -n1)"

# --- input --------------------------------------------------------------------------------------
[[ -d "$STREAMS_DIR" ]] || die "no streams directory $STREAMS_DIR (set V3C_STREAMS_DIR)"
SOURCE="$(find "$STREAMS_DIR" -type f \( -name '*.vdmc' -o -name '*.vpcc' \) -printf '%s %p\n' |
  sort -n | tail -n1 | cut -d' ' -f2-)"
[[ -n "$SOURCE" ]] || die "no *.vdmc or *.vpcc stream under $STREAMS_DIR"
SOURCE_BYTES="$(stat -c %s "$SOURCE")"
SOURCE_REL="${SOURCE#"$STREAMS_DIR"/}"

WORK="$(mktemp -d "${TMPDIR:-/tmp}/v3c-bench.XXXXXX")"
trap 'rm -rf "$WORK"' EXIT
NEED_KB=$(((BIG_BYTES * 2 + SMALL_BYTES + MID_BYTES) / 1024 + 65536))
AVAIL_KB="$(df -Pk "$WORK" | awk 'NR==2 {print $4}')"
((AVAIL_KB > NEED_KB)) || die "$WORK needs ~$((NEED_KB / 1024)) MiB free, has $((AVAIL_KB / 1024)) MiB"

echo "source: $SOURCE ($SOURCE_BYTES bytes)"
"$MAKE_BIG" "$SOURCE" "$WORK/big.v3c" "$BIG_BYTES"
"$MAKE_BIG" "$SOURCE" "$WORK/small.v3c" "$SMALL_BYTES"
"$MAKE_BIG" "$SOURCE" "$WORK/mid.v3c" "$MID_BYTES"
sync  # let writeback of the new files finish before timing anything
BIG_SIZE="$(stat -c %s "$WORK/big.v3c")"
SMALL_SIZE="$(stat -c %s "$WORK/small.v3c")"
MID_SIZE="$(stat -c %s "$WORK/mid.v3c")"

# --- measuring ----------------------------------------------------------------------------------
# measure OUTPUT_FILE CMD...: runs CMD $RUNS times; sets BEST_S (fastest wall seconds) and
# BEST_RSS_KB (peak RSS of the run with the largest peak, so memory is not understated).
measure() {
  local out="$1"
  shift
  BEST_S=""
  BEST_RSS_KB=0
  local i t0 t1 s rss
  for ((i = 0; i < RUNS; i++)); do
    [[ "$out" == /dev/null ]] || rm -f "$out"
    t0="$(date +%s%N)"
    /usr/bin/time -v -o "$WORK/time.txt" "$@" >/dev/null ||
      die "failed: $* (see $(cat "$WORK/time.txt"))"
    t1="$(date +%s%N)"
    s="$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.6f", (b - a) / 1e9}')"
    rss="$(sed -n 's/^[[:space:]]*Maximum resident set size (kbytes): //p' "$WORK/time.txt")"
    if [[ -z "$BEST_S" ]] || awk -v a="$s" -v b="$BEST_S" 'BEGIN {exit !(a < b)}'; then
      BEST_S="$s"
    fi
    if ((rss > BEST_RSS_KB)); then BEST_RSS_KB="$rss"; fi
  done
  return 0
}
mbs() { awk -v b="$1" -v s="$2" 'BEGIN {printf "%.0f", b / s / 1e6}'; }
mib() { awk -v k="$1" 'BEGIN {printf "%.1f", k / 1024}'; }
mb() { awk -v b="$1" 'BEGIN {printf "%.1f", b / 1e6}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", a / b}'; }
# note_ratio R: JSON took R times NDJSON's time; keeps RATIO_OK and the worst ratio, RATIO_WORST.
note_ratio() {
  awk -v r="$1" -v t="$JSON_RATIO_TARGET" 'BEGIN {exit !(r <= t)}' || RATIO_OK=0
  if [[ -z "$RATIO_WORST" ]] || awk -v r="$1" -v w="$RATIO_WORST" 'BEGIN {exit !(r > w)}'; then
    RATIO_WORST="$1"
  fi
}

echo "a) framing, big stream"
measure /dev/null "$V3C" parse "$WORK/big.v3c" --depth units --format json -o /dev/null
FRAME_BIG_S="$BEST_S" FRAME_BIG_RSS="$BEST_RSS_KB" FRAME_BIG_MBS="$(mbs "$BIG_SIZE" "$BEST_S")"

echo "b) framing, 4x smaller stream"
measure /dev/null "$V3C" parse "$WORK/small.v3c" --depth units --format json -o /dev/null
FRAME_SMALL_S="$BEST_S" FRAME_SMALL_RSS="$BEST_RSS_KB"
FRAME_SMALL_MBS="$(mbs "$SMALL_SIZE" "$BEST_S")"

echo "c) JSON and NDJSON writers"
measure "$WORK/mid.json" "$V3C" parse "$WORK/mid.v3c" --format json -o "$WORK/mid.json"
JSON_S="$BEST_S" JSON_RSS="$BEST_RSS_KB" JSON_BYTES="$(stat -c %s "$WORK/mid.json")"
JSON_MBS="$(mbs "$JSON_BYTES" "$BEST_S")" JSON_IN_MBS="$(mbs "$MID_SIZE" "$BEST_S")"
rm -f "$WORK/mid.json"
measure "$WORK/mid.ndjson" "$V3C" parse "$WORK/mid.v3c" --format ndjson -o "$WORK/mid.ndjson"
NDJSON_S="$BEST_S" NDJSON_RSS="$BEST_RSS_KB" NDJSON_BYTES="$(stat -c %s "$WORK/mid.ndjson")"
NDJSON_MBS="$(mbs "$NDJSON_BYTES" "$BEST_S")" NDJSON_IN_MBS="$(mbs "$MID_SIZE" "$BEST_S")"
rm -f "$WORK/mid.ndjson" "$WORK/small.v3c" "$WORK/mid.v3c"

echo "d) rewrite, big stream"
measure "$WORK/rewritten.v3c" "$V3C" rewrite "$WORK/big.v3c" -o "$WORK/rewritten.v3c"
REWRITE_S="$BEST_S" REWRITE_RSS="$BEST_RSS_KB" REWRITE_MBS="$(mbs "$BIG_SIZE" "$BEST_S")"
if cmp -s "$WORK/big.v3c" "$WORK/rewritten.v3c"; then
  REWRITE_IDENTICAL="byte-identical to the input"
else
  REWRITE_IDENTICAL="**differs from the input**"
fi
rm -f "$WORK/rewritten.v3c" "$WORK/big.v3c"

echo "e) atlas data: patch data units per second, JSON"
ATLAS_ROWS=""
PDU_OK=1
JSON_OK=1
RATIO_OK=1
PDU_WORST=""
JSON_WORST=""
RATIO_WORST=""
for rel in "${ATLAS_SOURCES[@]}"; do
  src="$STREAMS_DIR/$rel"
  [[ -f "$src" ]] || die "missing $src"
  "$ATLAS_BENCH" make "$src" "$WORK/atlas.v3c" "$ATLAS_PATCHES" >"$WORK/make.txt"
  patches="$(sed -n 's/^patches=//p' "$WORK/make.txt")"
  bytes="$(sed -n 's/^bytes=//p' "$WORK/make.txt")"
  "$ATLAS_BENCH" read "$WORK/atlas.v3c" "$RUNS" >"$WORK/read.txt"
  read_s="$(sed -n 's/^seconds=//p' "$WORK/read.txt")"
  pdus="$(sed -n 's/^pdus_per_second=//p' "$WORK/read.txt")"
  measure "$WORK/atlas.json" "$V3C" parse "$WORK/atlas.v3c" --format json -o "$WORK/atlas.json"
  json_bytes="$(stat -c %s "$WORK/atlas.json")"
  json_mbs="$(mbs "$json_bytes" "$BEST_S")"
  json_s="$BEST_S" json_rss="$BEST_RSS_KB"
  rm -f "$WORK/atlas.json"
  measure "$WORK/atlas.ndjson" "$V3C" parse "$WORK/atlas.v3c" --format ndjson -o "$WORK/atlas.ndjson"
  ndjson_bytes="$(stat -c %s "$WORK/atlas.ndjson")"
  ratio="$(ratio "$json_s" "$BEST_S")"
  rm -f "$WORK/atlas.ndjson" "$WORK/atlas.v3c"
  note_ratio "$ratio"
  ((pdus >= PDU_TARGET)) || PDU_OK=0
  ((json_mbs >= JSON_TARGET_MBS)) || JSON_OK=0
  if [[ -z "$PDU_WORST" ]] || ((pdus < PDU_WORST)); then PDU_WORST="$pdus"; fi
  if [[ -z "$JSON_WORST" ]] || ((json_mbs < JSON_WORST)); then JSON_WORST="$json_mbs"; fi
  ATLAS_ROWS+="| e) atlas of \`$rel\`, Reader, no sink | $patches patches, $(mb "$bytes") MB | $read_s | **$(awk -v p="$pdus" 'BEGIN {printf "%.2f", p / 1e6}')M patch data units/s** | |
| e) the same, \`parse --format json -o OUT\` | $(mb "$bytes") MB -> $(mb "$json_bytes") MB JSON | $json_s | **$json_mbs MB/s** of output | $(mib "$json_rss") MiB |
| e) the same, \`parse --format ndjson -o OUT\` | $(mb "$bytes") MB -> $(mb "$ndjson_bytes") MB NDJSON | $BEST_S | $(mbs "$ndjson_bytes" "$BEST_S") MB/s of output; JSON takes **${ratio}x** its time | $(mib "$BEST_RSS_KB") MiB |
"
done

# --- verdicts -----------------------------------------------------------------------------------
if ((FRAME_BIG_MBS >= FRAMING_TARGET_MBS)); then
  SPEED_VERDICT="**met**: $FRAME_BIG_MBS MB/s at --depth units (target >= $FRAMING_TARGET_MBS MB/s)."
else
  SPEED_VERDICT="**MISSED**: $FRAME_BIG_MBS MB/s at --depth units, below the target of $FRAMING_TARGET_MBS MB/s."
fi
RSS_LIMIT=$((FRAME_SMALL_RSS + FRAME_SMALL_RSS / 4 + RSS_GROWTH_SLACK_KB))
if ((FRAME_BIG_RSS <= RSS_LIMIT)); then
  MEM_OK=1
  MEM_VERDICT="**met**: peak RSS $(mib "$FRAME_BIG_RSS") MiB for $(mb "$BIG_SIZE") MB against $(mib "$FRAME_SMALL_RSS") MiB for $(mb "$SMALL_SIZE") MB."
else
  MEM_OK=0
  MEM_VERDICT="**MISSED**: peak RSS grows with the file: $(mib "$FRAME_SMALL_RSS") MiB for $(mb "$SMALL_SIZE") MB, $(mib "$FRAME_BIG_RSS") MiB for $(mb "$BIG_SIZE") MB (about $(awk -v r="$FRAME_BIG_RSS" -v b="$BIG_SIZE" 'BEGIN {printf "%.0f", r * 1024 * 100 / b}')% of the file size stays resident)."
fi

if ((PDU_OK)); then
  PDU_VERDICT="**met**: at least $(awk -v p="$PDU_WORST" 'BEGIN {printf "%.2f", p / 1e6}')M patch data units/s (target >= $((PDU_TARGET / 1000000))M)."
else
  PDU_VERDICT="**MISSED**: $(awk -v p="$PDU_WORST" 'BEGIN {printf "%.2f", p / 1e6}')M patch data units/s on one stream, below the target of $((PDU_TARGET / 1000000))M."
fi
if ((JSON_OK)); then
  JSON_VERDICT="**met**: at least $JSON_WORST MB/s of JSON on the atlas streams (target >= $JSON_TARGET_MBS MB/s)."
else
  JSON_VERDICT="**MISSED**: $JSON_WORST MB/s of JSON on one atlas stream, below the target of $JSON_TARGET_MBS MB/s."
fi

note_ratio "$(ratio "$JSON_S" "$NDJSON_S")"
if ((RATIO_OK)); then
  RATIO_VERDICT="**met**: indented JSON takes at most ${RATIO_WORST}x the time of NDJSON (c and e; target <= ${JSON_RATIO_TARGET}x)."
else
  RATIO_VERDICT="**MISSED**: indented JSON takes ${RATIO_WORST}x the time of NDJSON on one stream (c and e; target <= ${JSON_RATIO_TARGET}x)."
fi

# --- report -------------------------------------------------------------------------------------
CPU_MODEL="$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n1)"
[[ -n "$CPU_MODEL" ]] || CPU_MODEL="unknown"
NPROC="$(nproc)"
DATE="$(date -u '+%Y-%m-%d %H:%M UTC')"
KERNEL="$(uname -sr)"
FS="$(df -PT "$WORK" | awk 'NR==2 {print $2}')"
MEM_TOTAL="$(awk '/^MemTotal/ {printf "%.1f GiB", $2 / 1048576}' /proc/meminfo)"
REV="$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)"
if [[ -n "$(git -C "$ROOT" status --porcelain 2>/dev/null || true)" ]]; then REV="$REV (with uncommitted changes)"; fi

TABLE="| measurement | input | seconds (best of $RUNS) | throughput | peak RSS |
|---|---|---:|---:|---:|
| a) \`parse --depth units --format json -o /dev/null\` | $(mb "$BIG_SIZE") MB | $FRAME_BIG_S | **$FRAME_BIG_MBS MB/s** of input | **$(mib "$FRAME_BIG_RSS") MiB** |
| b) the same, 4x smaller file | $(mb "$SMALL_SIZE") MB | $FRAME_SMALL_S | $FRAME_SMALL_MBS MB/s of input | **$(mib "$FRAME_SMALL_RSS") MiB** |
| c) \`parse --format json -o OUT\` (depth full) | $(mb "$MID_SIZE") MB -> $(mb "$JSON_BYTES") MB JSON | $JSON_S | **$JSON_MBS MB/s** of output ($JSON_IN_MBS MB/s of input) | $(mib "$JSON_RSS") MiB |
| c) \`parse --format ndjson -o OUT\` (depth full) | $(mb "$MID_SIZE") MB -> $(mb "$NDJSON_BYTES") MB NDJSON | $NDJSON_S | **$NDJSON_MBS MB/s** of output ($NDJSON_IN_MBS MB/s of input) | $(mib "$NDJSON_RSS") MiB |
| d) \`rewrite -o OUT\` | $(mb "$BIG_SIZE") MB | $REWRITE_S | **$REWRITE_MBS MB/s** of input | $(mib "$REWRITE_RSS") MiB |
${ATLAS_ROWS%$'\n'}"

echo
echo "$TABLE"
echo
echo "framing speed target: $SPEED_VERDICT"
echo "flat memory target:   $MEM_VERDICT"
echo "patch data units:     $PDU_VERDICT"
echo "atlas JSON:           $JSON_VERDICT"

mkdir -p "$(dirname "$OUT_MD")"
{
  cat <<EOF
# Benchmarks

Generated by \`bash scripts/bench.sh [BUILD_DIR]\` (default BUILD_DIR: \`build-bench\`); rerun it
to refresh this file. Do not edit the numbers by hand.

## What is measured

The input is the largest V3C sample stream in the streams directory,
\`$SOURCE_REL\` ($SOURCE_BYTES bytes). \`v3c_make_big_stream\` (bench/make_big_stream.cpp) writes
its sample-stream header and then its units, VPS included, over and over until the file reaches
a size, so every file below is a valid stream of real units:

- **a) framing**: \`v3c parse BIG --depth units --format json -o /dev/null\` on a $(mb "$BIG_SIZE") MB
  stream. Throughput is file bytes / wall seconds.
- **b) memory against file size**: the same command on a 4x smaller stream; the peak RSS of a)
  and b) should be the same.
- **c) JSON writers**: \`v3c parse MID --format json -o OUT\` and \`--format ndjson\` (default
  depth, full) on a $(mb "$MID_SIZE") MB stream. Throughput is **output** bytes / wall seconds;
  it includes the parsing. The source stream is mostly video payload, which is one bytes
  element per NAL unit, so the output is small next to the input.
- **d) rewrite**: \`v3c rewrite BIG -o OUT\` (parse at full depth and write back) on the
  $(mb "$BIG_SIZE") MB stream, file bytes / wall seconds. The output was $REWRITE_IDENTICAL.
- **e) atlas data**: \`v3c_atlas_bench make\` (bench/atlas_bench.cpp) parses the atlas of a real
  stream at full depth and writes, through our Writer, a stream of its VPS and atlas units
  whose tile layers repeat the source's until there are at least $ATLAS_PATCHES patches (no
  video). \`v3c_atlas_bench read\` then parses it at full depth with no sink, in process, and
  counts patch data units of every mode per second (best of $RUNS); \`v3c parse --format json\`
  on the same file gives JSON MB/s (output bytes / wall seconds, parsing included), and
  \`--format ndjson\` the time the indented JSON is compared with. The V-PCC
  source has ~250 patches a tile; the V-DMC one has a few mesh patches a tile, so its figure
  includes more tile-layer and NAL-unit overhead per patch.

Each figure is the best (shortest) of $RUNS runs; peak RSS is the largest "Maximum resident set
size" that \`/usr/bin/time -v\` reported over the runs. Wall time comes from a nanosecond clock
around the command. The input files are in the page cache (just written, then \`sync\`), so
these are warm-cache numbers: the parser's speed, not the disk's. MB = 10^6 bytes,
MiB = 2^20 bytes.

## Machine

| | |
|---|---|
| date | $DATE |
| CPU | $CPU_MODEL |
| nproc | $NPROC |
| memory | $MEM_TOTAL |
| kernel | $KERNEL |
| file system of the temporary files | $FS |
| compiler | $COMPILER_VERSION, CMAKE_BUILD_TYPE=Release |
| source revision | $REV |

## Results

$TABLE

## Targets

- Framing at \`--depth units\` >= 1 GB/s: $SPEED_VERDICT
- Memory independent of file size at \`--depth units\`: $MEM_VERDICT
- Patch data units through the Reader with no sink >= 5M/s on one core: $PDU_VERDICT
- JSON of the atlas streams >= 50 MB/s: $JSON_VERDICT
- Indented JSON within ${JSON_RATIO_TARGET}x the time of NDJSON: $RATIO_VERDICT
EOF
  if ((MEM_OK == 0)); then
    cat <<'EOF'

### Why the memory grows (diagnosis when this benchmark was written)

The heap stays flat (valgrind massif: under 100 KB). What grows is the file mapping: the
resident pages are pages of the input file, in runs that start at 1 MiB boundaries
(seen in /proc/PID/pagemap). `InputFile::release_before` (parser/src/input_file.cpp) drops
`[released_, end)` with `madvise(MADV_DONTNEED)` once and then only ever moves `released_`
forward. When the parser then touches the next unit header inside the same large page-cache
folio, the kernel's fault-around maps the whole folio again, including the pages before
`released_` that were already dropped; nothing drops them a second time, so they stay mapped
until the end. They are clean file pages, not heap (the kernel can reclaim them under memory
pressure), but they count in RSS and against a cgroup memory limit. `v3c rewrite` stays flat
because it reads every byte: the page holding the next unit header is already mapped, so no
fault maps a folio back. A stand-alone reproduction of the same access pattern (map, read each
unit header, release as `release_before` does) peaked at 380 MB RSS on 1 GiB; dropping from
`released_` rounded down to a 2 MiB boundary (or from the start of the file) on every call
brought the peak to about 2 MiB for 1 GiB and for 100 MB alike.
EOF
  fi
} >"$OUT_MD"
echo
echo "wrote $OUT_MD"
