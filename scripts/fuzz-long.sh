#!/usr/bin/env bash
# The long fuzz run: each target to RUNS executions (default 1,000,000), each bounded by
# MAX_SECONDS (default 7200, 0: none), then the summary table of scripts/fuzz.sh (target,
# execs, seconds, exec/s, peak RSS, result) to paste into docs/fuzzing.md. A target stopped by
# the time bound shows fewer executions than RUNS: report it as such.
#
#   scripts/fuzz-long.sh BUILD_DIR [RUNS [MAX_SECONDS [TARGET...]]]
#
# The corpora, logs and findings are kept in V3C_FUZZ_WORK (default ./fuzz-long-work), so that
# a later run resumes from the corpus the earlier ones grew. Every run adds its lines to
# WORK/ledger.tsv; at the end the script prints, per target, the runs of the ledger summed: the
# executions, the seconds, the commits they ran on and whether every one ended ok. A run
# stopped by SIGINT (pkill -INT -f '_fuzzer -') is kept with the executions it made, as
# "stopped": it found nothing, and counts as ok.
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
rc=0
V3C_FUZZ_RUNS=$runs bash "$root/scripts/fuzz.sh" "$build" "$max_seconds" "$@" || rc=$?
ledger=$V3C_FUZZ_WORK/ledger.tsv
if [ -f "$ledger" ]; then
  echo
  echo "All the runs of $ledger, summed per target:"
  echo
  awk -F'\t' '
    { t = $3; if (!(t in runs)) order[++n] = t
      runs[t]++; execs[t] += $4; secs[t] += $5
      if ($6 != "ok" && $6 != "stopped") bad[t] = bad[t] (bad[t] ? ", " : "") $6
      if (index(" " commits[t] " ", " " $2 " ") == 0) commits[t] = commits[t] (commits[t] ? " " : "") $2 }
    END {
      print "| target | runs | execs | seconds | commits | result |"
      print "|---|---|---|---|---|---|"
      for (i = 1; i <= n; i++) { t = order[i]
        printf "| %s | %d | %d | %d | %s | %s |\n", t, runs[t], execs[t], secs[t], commits[t],
          (t in bad ? bad[t] : "ok") }
    }' "$ledger"
fi
exit "$rc"
