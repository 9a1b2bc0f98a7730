# The crab-vessel study's 72 cases (REFERENCES.md section 5): ice concentration x significant
# wave height x speed x floe size, on scenarios/crab_pot_retrieval.yaml. Each case stops once
# its ice field has drifted past the ship (`stop_when_empty` in the scenario), at most after
# simulation.duration. Run: icesim sweep scenarios/crab_pot_sweep.yaml --out DIR [--jobs N];
# plots: /usr/bin/python3 tools/plot_sweep.py DIR. Docs: docs/sweep.md, docs/crab_pot.md.
description: crab-pot retrieval in broken ice, the study's 72 cases
scenario: crab_pot_retrieval.yaml
set:
  simulation.duration: 700       # s: the 600 m field passes in about 560 s at 1.0 m/s
stats:
  top_fraction: 0.3
  cut_region: starboard
axes:
  - name: concentration
    key: blocks.ice.field.generate.concentration
    id: c
    labels: ["30", "50", "70"]
    values: [0.3, 0.5, 0.7]
  - {name: hs, key: environment.waves.hs, values: [2, 3, 4]}
  - name: speed                  # the ship's set and initial speed and the winch, together
    id: u
    keys:
      speed: [blocks.ship.speed_control.speed, "blocks.ship.velocity[0]", blocks.gear.winch.speed]
    values:
      - {speed: 1.0}
      - {speed: 1.5}
      - {speed: 2.0}
      - {speed: 2.5}
  - name: floe                   # floe size moves with thickness and field size (the study's pairs)
    id: f
    keys:
      floe_size: blocks.ice.field.generate.floe_size
      floe_thickness: blocks.ice.field.generate.thickness
      field_size: [blocks.ice.field.generate.width, blocks.ice.field.generate.length]
      field_offset: blocks.ice.field.generate.offset
      active_x: blocks.ice.active_region.x   # the simulated ice around the ship, scaled with
      active_y: blocks.ice.active_region.y   # the floes: 20 m floes disturb ice further out
    values:
      - {floe_size: 10, floe_thickness: 0.5, field_size: 300, field_offset: [40, -170],
         active_x: [-72, 132], active_y: [-70, 40]}
      - {floe_size: 20, floe_thickness: 1.0, field_size: 600, field_offset: [40, -320],
         active_x: [-112, 172], active_y: [-110, 70]}
