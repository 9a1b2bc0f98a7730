# Issue 7's example: the crab vessel at 1.5 m/s hauling a string of six pots (60 kg each, 42 m
# apart) from the seabed at 100 m with its winch at 1.5 m/s, in Hs 2 m JONSWAP waves from 28 deg
# on the starboard bow, no ice. The line is the main scenario's gear (crab_pot_retrieval.yaml)
# with six pots instead of sixteen; it starts straight from the crane tip towards the bed ahead
# and settles in the first minute. Run:
#   icesim run scenarios/examples/pot_hauling.yaml --out DIR
#   icesim water-entry DIR/results.h5 --after 60
# Recorded: gear/top_tension, gear/unstretched_length, gear/node_count, gear/hauled_mass,
# gear/water_entry, the ship's motions. Docs: docs/gear.md.
description: crab vessel hauling six crab pots at 1.5 m/s in waves
simulation:
  duration: 300         # s: the winch has the 372 m string in after about 236 s and the run stops
  output_interval: 0.1
  seed: 1
  integrator:
    method: heun
    step: 0.01          # s: below the cable's axial limit (icesim check prints it)
environment:
  water: {depth: 100}   # m
  waves:
    spectrum: jonswap
    hs: 2.0             # m
    t1: 11.0            # s, mean period
    direction: 152      # deg, towards: from 28 deg on the starboard bow
    components: 40
    omega_max: 1.2      # rad/s
    seed: 7
  current:
    velocity: [-0.221, 0.117, 0.0]  # m/s, 0.25 m/s towards 152 deg
blocks:
  - type: vessel
    name: ship
    database: ../vessels/crab_vessel/database_1p5.h5
    mass: 1.70e6                          # kg (condition.yaml)
    inertia: [3.41e7, 3.825e8, 3.825e8]   # kg m2: radii of gyration 4.48, 15, 15 m
    cog: [0.0, 0.0, 0.57]                 # m: KG 4.37 m, waterline 3.8 m above the keel
    linear_damping: [0, 0, 0, 2.0e6, 0, 0]  # roll: viscous roll damping the strip theory lacks
    resistance: {model: ittc57, wetted_surface: 850, length: 60, form_factor: 0.25}
    speed_control: {speed: 1.5, kp: 2.0e5, ki: 2.0e4, max_thrust: 3.0e5, min_thrust: -1.5e5}
    heading_control: {heading: 0, kp: 4.0e7, ki: 1.0e5, kd: 3.0e8, max_moment: 8.0e6}
    velocity: [1.5, 0, 0, 0, 0, 0]        # m/s, deg/s
    crane_tip: [10.0, -8.0, 7.2]          # m: winch point 8 m to starboard, 7.2 m above the water
  - type: cable
    name: gear
    sections:
      - {segments: 12, segment_length: 10.0, mass_per_length: 0.5, diameter: 0.02, ea: 2.5e5, internal_damping: 300, cd_normal: 1.2, cd_tangential: 0.01, ca_normal: 1.0}  # the riser from the crane tip to the first pot
      - {segments: 1, segment_length: 2.0, mass_per_length: 30.0, diameter: 0.08, ea: 2.5e5, internal_damping: 300, cd_normal: 7.5, cd_tangential: 0.5, ca_normal: 1.0}  # pot 1
      - {segments: 4, segment_length: 10.0, mass_per_length: 0.5, diameter: 0.02, ea: 2.5e5, internal_damping: 300, cd_normal: 1.2, cd_tangential: 0.01, ca_normal: 1.0}
      - {segments: 1, segment_length: 2.0, mass_per_length: 30.0, diameter: 0.08, ea: 2.5e5, internal_damping: 300, cd_normal: 7.5, cd_tangential: 0.5, ca_normal: 1.0}  # pot 2
      - {segments: 4, segment_length: 10.0, mass_per_length: 0.5, diameter: 0.02, ea: 2.5e5, internal_damping: 300, cd_normal: 1.2, cd_tangential: 0.01, ca_normal: 1.0}
      - {segments: 1, segment_length: 2.0, mass_per_length: 30.0, diameter: 0.08, ea: 2.5e5, internal_damping: 300, cd_normal: 7.5, cd_tangential: 0.5, ca_normal: 1.0}  # pot 3
      - {segments: 4, segment_length: 10.0, mass_per_length: 0.5, diameter: 0.02, ea: 2.5e5, internal_damping: 300, cd_normal: 1.2, cd_tangential: 0.01, ca_normal: 1.0}
      - {segments: 1, segment_length: 2.0, mass_per_length: 30.0, diameter: 0.08, ea: 2.5e5, internal_damping: 300, cd_normal: 7.5, cd_tangential: 0.5, ca_normal: 1.0}  # pot 4
      - {segments: 4, segment_length: 10.0, mass_per_length: 0.5, diameter: 0.02, ea: 2.5e5, internal_damping: 300, cd_normal: 1.2, cd_tangential: 0.01, ca_normal: 1.0}
      - {segments: 1, segment_length: 2.0, mass_per_length: 30.0, diameter: 0.08, ea: 2.5e5, internal_damping: 300, cd_normal: 7.5, cd_tangential: 0.5, ca_normal: 1.0}  # pot 5
      - {segments: 4, segment_length: 10.0, mass_per_length: 0.5, diameter: 0.02, ea: 2.5e5, internal_damping: 300, cd_normal: 1.2, cd_tangential: 0.01, ca_normal: 1.0}
      - {segments: 1, segment_length: 2.0, mass_per_length: 30.0, diameter: 0.08, ea: 2.5e5, internal_damping: 300, cd_normal: 7.5, cd_tangential: 0.5, ca_normal: 1.0}  # pot 6
      - {segments: 4, segment_length: 10.0, mass_per_length: 0.5, diameter: 0.02, ea: 2.5e5, internal_damping: 300, cd_normal: 1.2, cd_tangential: 0.01, ca_normal: 1.0}
    top: {end: attached, attachment_point: [10.0, -8.0, 7.2], position: [10.0, -8.0, 7.2]}
    bottom: {end: free, position: [366.5, -8.0, -99.0]}
    seabed: {enabled: true, stiffness: 1.0e5, damping: 2.0e3, friction: 0.5, friction_velocity: 0.05}
    winch: {speed: 1.5, start_time: 0.0, remove_fraction: 0.8, insert_fraction: 1.9, minimum_segments: 2}
connections:
  - {from: ship.pose, to: gear.top_pose}
  - {from: ship.twist, to: gear.top_twist}
  - {from: gear.top_wrench, to: ship.external_wrench}
