# The crab-pot retrieval without ice: the same ship, gear, sea and settings as
# crab_pot_retrieval.yaml (a test keeps them identical), for the gear's water-entry distribution
# that defines the `critical` detection region (REFERENCES.md sec. 5; docs/crab_pot.md):
#   icesim run scenarios/crab_pot_water_entry.yaml --out DIR
#   icesim water-entry DIR/results.h5 --after 60     # skips the line settling onto the seabed
description: crab vessel retrieving a pot string in JONSWAP waves, no ice (water-entry distribution)
simulation:
  duration: 240         # s: the 300 m field passes the ship in about 220 s at 1.5 m/s
  output_interval: 0.02 # s: resolves each floe impact (contact half-period ~0.2 s) for the peaks
  seed: 1
  integrator:
    method: heun
    step: 0.01          # s: below the contact limit of the lightest floes and the cable's axial limit
environment:
  water: {depth: 100}   # m
  waves:
    spectrum: jonswap
    hs: 3.0             # m
    t1: 11.0            # s, mean period
    direction: 152      # deg, towards: from 28 deg on the starboard bow
    components: 40
    omega_max: 1.2      # rad/s, 2.5 x the peak: shorter waves than the floes resolve (docs/floes.md)
    seed: 7
  current:
    velocity: [-0.221, 0.117, 0.0]  # m/s, 0.25 m/s towards 152 deg: carries the ice over the string
blocks:
  - type: vessel
    name: ship
    database: vessels/crab_vessel/database_1p5.h5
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
    # The pot string (REFERENCES.md sec. 5): 10 m rope segments with a heavier, shorter 2 m section
    # for each of 16 pots (60 kg each, 40 m apart), 792 m in all: enough for the slowest case
    # A pot section's diameter (0.08 m) gives the pot's steel volume (0.01 m3, so it sinks); its
    # cd_normal of 7.5 on the 0.16 m2 projected area gives the pot frame's drag area of 1.2 m2.
    # (1.0 m/s for about 560 s). It starts as a straight line from the crane tip towards the seabed
    # ahead and settles onto the bed in the first minute. Rope stiffness and segment length keep
    # the explicit axial limit (icesim check prints it) above the contact step.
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
      - {segments: 1, segment_length: 2.0, mass_per_length: 30.0, diameter: 0.08, ea: 2.5e5, internal_damping: 300, cd_normal: 7.5, cd_tangential: 0.5, ca_normal: 1.0}  # pot 7
      - {segments: 4, segment_length: 10.0, mass_per_length: 0.5, diameter: 0.02, ea: 2.5e5, internal_damping: 300, cd_normal: 1.2, cd_tangential: 0.01, ca_normal: 1.0}
      - {segments: 1, segment_length: 2.0, mass_per_length: 30.0, diameter: 0.08, ea: 2.5e5, internal_damping: 300, cd_normal: 7.5, cd_tangential: 0.5, ca_normal: 1.0}  # pot 8
      - {segments: 4, segment_length: 10.0, mass_per_length: 0.5, diameter: 0.02, ea: 2.5e5, internal_damping: 300, cd_normal: 1.2, cd_tangential: 0.01, ca_normal: 1.0}
      - {segments: 1, segment_length: 2.0, mass_per_length: 30.0, diameter: 0.08, ea: 2.5e5, internal_damping: 300, cd_normal: 7.5, cd_tangential: 0.5, ca_normal: 1.0}  # pot 9
      - {segments: 4, segment_length: 10.0, mass_per_length: 0.5, diameter: 0.02, ea: 2.5e5, internal_damping: 300, cd_normal: 1.2, cd_tangential: 0.01, ca_normal: 1.0}
      - {segments: 1, segment_length: 2.0, mass_per_length: 30.0, diameter: 0.08, ea: 2.5e5, internal_damping: 300, cd_normal: 7.5, cd_tangential: 0.5, ca_normal: 1.0}  # pot 10
      - {segments: 4, segment_length: 10.0, mass_per_length: 0.5, diameter: 0.02, ea: 2.5e5, internal_damping: 300, cd_normal: 1.2, cd_tangential: 0.01, ca_normal: 1.0}
      - {segments: 1, segment_length: 2.0, mass_per_length: 30.0, diameter: 0.08, ea: 2.5e5, internal_damping: 300, cd_normal: 7.5, cd_tangential: 0.5, ca_normal: 1.0}  # pot 11
      - {segments: 4, segment_length: 10.0, mass_per_length: 0.5, diameter: 0.02, ea: 2.5e5, internal_damping: 300, cd_normal: 1.2, cd_tangential: 0.01, ca_normal: 1.0}
      - {segments: 1, segment_length: 2.0, mass_per_length: 30.0, diameter: 0.08, ea: 2.5e5, internal_damping: 300, cd_normal: 7.5, cd_tangential: 0.5, ca_normal: 1.0}  # pot 12
      - {segments: 4, segment_length: 10.0, mass_per_length: 0.5, diameter: 0.02, ea: 2.5e5, internal_damping: 300, cd_normal: 1.2, cd_tangential: 0.01, ca_normal: 1.0}
      - {segments: 1, segment_length: 2.0, mass_per_length: 30.0, diameter: 0.08, ea: 2.5e5, internal_damping: 300, cd_normal: 7.5, cd_tangential: 0.5, ca_normal: 1.0}  # pot 13
      - {segments: 4, segment_length: 10.0, mass_per_length: 0.5, diameter: 0.02, ea: 2.5e5, internal_damping: 300, cd_normal: 1.2, cd_tangential: 0.01, ca_normal: 1.0}
      - {segments: 1, segment_length: 2.0, mass_per_length: 30.0, diameter: 0.08, ea: 2.5e5, internal_damping: 300, cd_normal: 7.5, cd_tangential: 0.5, ca_normal: 1.0}  # pot 14
      - {segments: 4, segment_length: 10.0, mass_per_length: 0.5, diameter: 0.02, ea: 2.5e5, internal_damping: 300, cd_normal: 1.2, cd_tangential: 0.01, ca_normal: 1.0}
      - {segments: 1, segment_length: 2.0, mass_per_length: 30.0, diameter: 0.08, ea: 2.5e5, internal_damping: 300, cd_normal: 7.5, cd_tangential: 0.5, ca_normal: 1.0}  # pot 15
      - {segments: 4, segment_length: 10.0, mass_per_length: 0.5, diameter: 0.02, ea: 2.5e5, internal_damping: 300, cd_normal: 1.2, cd_tangential: 0.01, ca_normal: 1.0}
      - {segments: 1, segment_length: 2.0, mass_per_length: 30.0, diameter: 0.08, ea: 2.5e5, internal_damping: 300, cd_normal: 7.5, cd_tangential: 0.5, ca_normal: 1.0}  # pot 16
      - {segments: 4, segment_length: 10.0, mass_per_length: 0.5, diameter: 0.02, ea: 2.5e5, internal_damping: 300, cd_normal: 1.2, cd_tangential: 0.01, ca_normal: 1.0}
    top: {end: attached, attachment_point: [10.0, -8.0, 7.2], position: [10.0, -8.0, 7.2]}
    bottom: {end: free, position: [778.9, -8.0, -99.0]}
    seabed: {enabled: true, stiffness: 1.0e5, damping: 2.0e3, friction: 0.5, friction_velocity: 0.05}
    winch: {speed: 1.5, start_time: 0.0, remove_fraction: 0.8, insert_fraction: 1.9, minimum_segments: 2}
connections:
  - {from: ship.pose, to: gear.top_pose}
  - {from: ship.twist, to: gear.top_twist}
  - {from: gear.top_wrench, to: ship.external_wrench}
