# Step-halving check of the crab-pot reference case (issue: halving the contact step must change
# the significant force by less than 5 %). One realisation is chaotic: a different step gives a
# different floe trajectory after a few impacts, so the check compares ensembles of realisations
# (ice field and wave seeds together) at 10 ms and at 5 ms. Run and evaluate with
#   tools/bench_step_halving.sh [JOBS]
# which prints the ensemble means, their standard errors and the relative change. Docs:
# docs/crab_pot.md.
description: crab-pot reference case, heun at 10 ms and 5 ms over six realisations
scenario: crab_pot_retrieval.yaml
stats:
  top_fraction: 0.3
  cut_region: starboard
axes:
  - {name: step, key: simulation.integrator.step, id: dt, labels: ["10ms", "5ms"], values: [0.01, 0.005]}
  - name: realisation
    id: r
    keys:
      realisation: [simulation.seed, environment.waves.seed]
    values:
      - {realisation: 1}
      - {realisation: 2}
      - {realisation: 3}
      - {realisation: 4}
      - {realisation: 5}
      - {realisation: 6}
