#!/bin/sh
# The step-halving check of the crab-pot reference case (docs/crab_pot.md):
#   tools/bench_step_halving.sh [JOBS] [DIR] [ICESIM]
# Runs scenarios/crab_pot_step_halving.yaml (the reference case at 10 ms and 5 ms over six
# realisations of ice field and waves) into DIR (default: a fresh temporary directory, removed
# afterwards unless KEEP=1; an existing DIR is resumed), then prints per step the ensemble mean
# and standard error of the significant force and of the mean force, and the relative change
# from 10 ms to 5 ms with its standard error (independent ensembles: one realisation is chaotic,
# so single pairs of runs do not converge with the step, their ensembles do).
set -eu
here=$(dirname "$0")
jobs=${1:-$(nproc)}
icesim=${3:-$here/../build/release/bin/icesim}
if [ -n "${2:-}" ]; then
  out=$2
  resume=--resume
  [ -f "$out/summary.csv" ] || resume=
else
  out=$(mktemp -d "${TMPDIR:-/tmp}/icesim-step-halving-XXXXXX")/sweep
  resume=
  trap '[ "${KEEP:-0}" = 1 ] || rm -rf "$(dirname "$out")"' EXIT
fi
"$icesim" sweep "$here/../scenarios/crab_pot_step_halving.yaml" --out "$out" --jobs "$jobs" $resume
awk -F, '
  NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  $col["status"] != "ok" { bad++; next }
  {
    s = $col["step"]; steps[s] = 1
    n[s]++
    f = $col["significant_force"]; sf[s] += f; sf2[s] += f * f
    m = $col["mean_force"]; mf[s] += m; mf2[s] += m * m
  }
  function mean(a, s) { return a[s] / n[s] }
  function se(a, a2, s,   v) {
    if (n[s] < 2) return 0
    v = (a2[s] - a[s] * a[s] / n[s]) / (n[s] - 1)
    return sqrt(v > 0 ? v : 0) / sqrt(n[s])
  }
  function report(name, a, a2, coarse, fine,   mc, mfn, sc, sfn, r, sr) {
    mc = mean(a, coarse); mfn = mean(a, fine); sc = se(a, a2, coarse); sfn = se(a, a2, fine)
    r = mfn / mc - 1
    sr = (mfn / mc) * sqrt((sc / mc) ^ 2 + (sfn / mfn) ^ 2)
    printf "step_halving: %s %.4g s: %.4g N +- %.2g (n = %d); %.4g s: %.4g N +- %.2g (n = %d); change %+.1f %% +- %.1f %%\n",
      name, coarse, mc, sc, n[coarse], fine, mfn, sfn, n[fine], 100 * r, 100 * sr
  }
  END {
    if (bad) printf "step_halving: %d case(s) not ok (see the summary)\n", bad
    coarse = ""; fine = ""
    for (s in steps) {
      if (coarse == "" || s + 0 > coarse + 0) coarse = s
      if (fine == "" || s + 0 < fine + 0) fine = s
    }
    if (coarse == fine) { print "step_halving: need two steps"; exit 1 }
    report("significant force", sf, sf2, coarse, fine)
    report("mean force", mf, mf2, coarse, fine)
  }' "$out/summary.csv"
