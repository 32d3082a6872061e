#!/usr/bin/env bash
# The long fuzz run: each target to RUNS executions (default 1,000,000), each bounded by
# MAX_SECONDS (default 7200, 0: none), then the summary table of scripts/fuzz.sh (target,
# execs, seconds, exec/s, peak RSS, result) to paste into docs/fuzzing.md. A target stopped by
# the time bound shows fewer executions than RUNS: report it as such.
#
#   scripts/fuzz-long.sh BUILD_DIR [RUNS [MAX_SECONDS [TARGET...]]]
#
# The corpora, logs and findings are kept in V3C_FUZZ_WORK (default ./fuzz-long-work).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
if [ $# -lt 1 ]; then
  echo "usage: scripts/fuzz-long.sh BUILD_DIR [RUNS [MAX_SECONDS [TARGET...]]]" >&2
  exit 2
fi
build=$1
runs=${2:-1000000}
max_seconds=${3:-7200}
shift $(($# < 3 ? $# : 3))
export V3C_FUZZ_WORK=${V3C_FUZZ_WORK:-$PWD/fuzz-long-work}
V3C_FUZZ_RUNS=$runs exec bash "$root/scripts/fuzz.sh" "$build" "$max_seconds" "$@"
