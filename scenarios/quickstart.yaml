# The default scenario: points at the product's main job, the crab-pot retrieval in broken ice
# (docs/crab_pot.md). `icesim run scenarios/quickstart.yaml` runs the scenario named here
# (relative to this file): about a minute of CPU for 240 s simulated.
use: crab_pot_retrieval.yaml
