#!/usr/bin/env bash
# Installs what is needed, builds, and runs every test: the warnings-as-errors build (GCC), then
# one clang build for the same tests under AddressSanitizer and UndefinedBehaviorSanitizer and a
# short fuzz run.
# This is what CI runs (.ci/run). External streams: V3C_STREAMS_DIR (default ../shared/streams).
#   scripts/test.sh            everything
#   V3C_FUZZ_SECONDS=0 scripts/test.sh   skip the fuzz run
#   V3C_FUZZ_TARGETS="v3c_stream atlas_data" scripts/test.sh   fuzz only those targets
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/install-deps.sh
jobs=$(nproc)
streams=${V3C_STREAMS_DIR:-$root/../shared/streams}
if [ -f "$streams/MANIFEST.md" ]; then
  echo "== external streams: $streams"
else
  echo "== external streams NOT FOUND at $streams: the stream tests will be skipped"
fi

# -O1 without debug information and a unity build (source files compiled in groups of 8, each
# header parsed once per group) keep the CI build short on 2 cores (docs/benchmarks-build.md);
# the flow-based warnings still run at -O1. The sanitizer build below compiles one file at a
# time, as a developer's build does, so that a file that misses an include still fails here.
echo "== build (-O1, unity, warnings as errors) at ${SECONDS}s"
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -DNDEBUG" \
  -DCMAKE_UNITY_BUILD=ON -DV3C_WERROR=ON -DV3C_BUILD_TESTS=ON -DV3C_STREAMS_DIR="$streams" \
  >/dev/null
cmake --build build -j"$jobs"
echo "== tests at ${SECONDS}s"
(cd build && ctest -j"$jobs" --output-on-failure)

# One clang build serves the sanitizer tests and the fuzz run: the code under test instrumented
# for ASan, UBSan and libFuzzer, the tests' own code plain (V3C_SANITIZE_TEST_CODE,
# cmake/Options.cmake).
# The fuzz targets (V3C_FUZZ_TARGETS, default all) run for V3C_FUZZ_SECONDS each (default 5);
# docs/fuzzing.md has what the stage costs. The seeds come from the extractor of the first build.
seconds=${V3C_FUZZ_SECONDS:-5}
fuzz=ON
[ "$seconds" != 0 ] || fuzz=OFF
echo "== build with AddressSanitizer and UndefinedBehaviorSanitizer (clang; libFuzzer: $fuzz)" \
  "at ${SECONDS}s"
cmake -S . -B build-san -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DV3C_SANITIZE=ON -DV3C_FUZZ=$fuzz \
  -DV3C_WERROR=ON -DV3C_BUILD_TESTS=ON -DV3C_FUZZ_REPLAY=OFF -DV3C_BUILD_BENCH=OFF \
  -DV3C_STREAMS_DIR="$streams" >/dev/null
cmake --build build-san -j"$jobs"
echo "== sanitizer tests at ${SECONDS}s"
# Checked once, in the first pass: the stream-wide checks of every frame's files and messages
# (the same decoding runs here on every stream: Conform.ShippedVdmcSuitePassesWithS4NotSupported),
# the HTML reports' layout in Chromium (a browser's work, the same pages the other HTML tests
# make here), every command under every name of its input, the comparisons with FFmpeg's tools
# (their work, one run per video unit; the same picture grouping and HEVC headers run here on
# every stream: VideoPicturesStreams.CountsAndBitsMatchTheManifestAndPictureLogs,
# diff_cli.EveryStreamWithItselfIsOneLine) and the unit facts selected on every stream by four
# commands each (ElementSelectCli.UnitTypesAreTheManifestsInOrder selects here).
once='Reconstruction.MeshFramesHashAsTheModelLogsThem'
once+='|Cli.DecodeWritesTheReferenceDecodersMeshesAndTextures'
once+='|Verdicts.ADiagnosticRepeatedIsListedAHundredTimesAndCounted'
once+='|html_report_browser\.|Conform.HtmlReportGridInChromium'
once+='|DataSafety.AnOutputThatIsAnInputIsRefusedByEveryName'
once+='|VideoPicturesStreams.OutputOrderAndTypesMatchFfprobe'
once+='|VideoPicturesStreams.NonVclUnitsBetweenPicturesAndTwoSequencesMatchFfprobe'
once+='|HevcHeaders.AreWhatFfmpegsTraceHeadersPrints'
once+='|ElementSelectCli.UnitSizesAreTheManifestsPayloadBytes'
(cd build-san && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest -j"$jobs" --output-on-failure -E "install_consumer|$once")

if [ "$fuzz" = ON ]; then
  read -r -a fuzz_targets <<<"${V3C_FUZZ_TARGETS:-}"
  echo "== fuzz: ${V3C_FUZZ_TARGETS:-every target} for ${seconds}s each" \
    "(clang, libFuzzer, ASan, UBSan) at ${SECONDS}s"
  V3C_STREAMS_DIR="$streams" V3C_FUZZ_SEED_EXTRACT=build/tests/fuzz/v3c_fuzz_seed_extract \
    bash scripts/fuzz.sh build-san "$seconds" "${fuzz_targets[@]}"
fi
echo "== all tests passed in ${SECONDS}s"
