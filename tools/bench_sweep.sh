#!/bin/sh
# Times a whole sweep on this machine and prints the figure the issue asks for (docs/sweep.md):
#   tools/bench_sweep.sh SWEEP.yaml [JOBS] [ICESIM]
# Runs into a fresh temporary directory (removed afterwards unless KEEP=1) and prints the wall
# time, the cases per hour and the per-case wall times from summary.csv.
set -eu
sweep=${1:?usage: tools/bench_sweep.sh SWEEP.yaml [JOBS] [ICESIM]}
jobs=${2:-$(nproc)}
icesim=${3:-$(dirname "$0")/../build/release/bin/icesim}
out=$(mktemp -d "${TMPDIR:-/tmp}/icesim-bench-sweep-XXXXXX")
trap '[ "${KEEP:-0}" = 1 ] || rm -rf "$out"' EXIT
start=$(date +%s.%N)
status=0
"$icesim" sweep "$sweep" --out "$out/sweep" --jobs "$jobs" || status=$?
end=$(date +%s.%N)
cases=$(($(wc -l <"$out/sweep/summary.csv") - 1))
awk -v s="$start" -v e="$end" -v n="$cases" -v j="$jobs" 'BEGIN {
  t = e - s
  printf "bench_sweep: %d cases with %d jobs in %.1f s wall (%.1f min), %.1f cases/hour\n", n, j, t, t / 60, n / t * 3600
}'
# The summary is CSV with quoted fields (a coupled axis's list value such as "[40, -170]" holds a
# comma), so it is read with Python's csv module, not split on commas.
/usr/bin/env python3 - "$out/sweep/summary.csv" <<'PY'
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r.get("wall_time_s")]
w = [float(r["wall_time_s"]) for r in rows]
if w:
    print("bench_sweep: per-case wall time mean %.1f s, max %.1f s, sum %.0f s"
          % (sum(w) / len(w), max(w), sum(w)))
PY
[ "${KEEP:-0}" = 1 ] && echo "bench_sweep: kept $out/sweep"
exit "$status"
