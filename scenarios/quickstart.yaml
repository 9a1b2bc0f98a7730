# The default scenario: points at the most representative complete scenario icesim ships.
# `icesim run scenarios/quickstart.yaml` runs the scenario named here (relative to this file).
use: examples/floating_floes.yaml
