# A crab-pot line hanging from a fixed point (in calm water once the scenario has an
# `environment`; without one the line hangs in air under gravity): 40 m of rope with two
# heavier, shorter pot sections and a pot at the bottom; the winch hauls it in at 0.5 m/s
# after 10 s. Uses the cable block (docs/gear.md).
description: pot line hanging from a fixed top, hauled in by the winch
simulation:
  duration: 30        # s
  output_interval: 0.1
  seed: 1
  integrator:
    method: rk4
    step: 0.0004      # s; the axial limit with the winch is about 0.5 ms (icesim check prints it)
blocks:
  - type: cable
    name: pot_line
    sections:
      - {segments: 20, segment_length: 1.0, mass_per_length: 0.2, diameter: 0.014, ea: 2.0e5, internal_damping: 20}
      - {segments: 2, segment_length: 0.5, mass_per_length: 30.0, diameter: 0.4, ea: 2.0e6, cd_normal: 1.5}
      - {segments: 20, segment_length: 1.0, mass_per_length: 0.2, diameter: 0.014, ea: 2.0e5, internal_damping: 20}
    point_masses:
      - {node: 42, mass: 30.0, volume: 0.01, drag_area: 0.4, cd: 1.2, ca: 0.5}
    top: {end: fixed, position: [0, 0, 2.0]}
    bottom: {end: free, position: [0, 0, -39.0]}
    settling_damping: 0.2
    winch: {speed: 0.5, start_time: 10.0, minimum_segments: 5}
