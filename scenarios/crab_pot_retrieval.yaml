# The product's main job (REFERENCES.md section 5; issue 8): the crab vessel retrieves a string of
# pots on its starboard side while a broken ice field drifts over the string in JONSWAP waves.
#
# Frames: global x east, y north, z up; the vessel starts at the origin heading along +x (east)
# at the set speed; the body frame is x forward, y to port, z up, origin on the waterline at the
# LCG (scenarios/vessels/crab_vessel/README.md). The waves and the ice come from 28 deg on the
# starboard bow: they travel towards 152 deg (docs/waves.md: direction = where they go).
#
# Blocks: `ship` (Cummins vessel from its strip-theory database, speed and heading control),
# `ice` (the floe field with floe-floe and floe-hull contact, and the detection regions that
# travel with the ship), `gear` (the pot string hauled by the winch at the crane tip).
# The ice load on the hull and the gear's top tension act on the ship through its wrench input.
#
# Detection regions (ship frame, m): `starboard` covers the ship's length and 20 m to starboard
# of the centreline; `critical` is where the gear enters the water: the 95 % rectangle of the
# water-entry distribution of a run without ice, 20 m x 8 m as in the study (docs/crab_pot.md).
#
# The sweep (scenarios/crab_pot_sweep.yaml) varies ice.field.generate.{concentration, floe_size,
# thickness, width, length}, environment.waves.hs, and the speed (ship and winch together).
description: crab vessel retrieving a pot string in drifting broken ice and JONSWAP waves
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
  - type: ice_field
    name: ice
    field:
      generate:
        width: 300            # m, along x
        length: 300           # m, along y
        concentration: 0.5
        floe_size: 10         # m, equivalent diameter
        size_spread: 0.2
        thickness: 0.5        # m
        thickness_spread: 0.2
        offset: [40, -170]    # m: starts just ahead of the bow, mostly to starboard
    density: 900
    drag_coefficient: 1.0
    vertical_drag_coefficient: 1.0
    skin_friction_coefficient: 0.0055
    hydro_model: local_plane  # small floes in long waves: one kinematics point per floe (docs/floes.md)
    panel_size: 0
    hydro_interval: 0.1       # s: floe wave loads updated at 10 Hz, hydrostatics corrected
    drift_velocity: [-0.221, 0.117]
    start_with_the_water: true  # floes start riding the waves, as those entering the region below
    record_states: false      # 13 values per floe at 50 Hz would be ~0.7 GB; the loads are kept
    contact:
      safety_factor: 0.35  # of 2/omega: heun with contact damping is stable there (docs/contact.md)
      ice_ice: {law: viscoelastic_plastic, normal_stiffness: 1.0e7, restitution: 0.4,
                compressive_strength: 2.0e6, tangential_stiffness: 5.0e6, friction: 0.3}
      ice_hull: {law: viscoelastic_plastic, normal_stiffness: 1.0e7, restitution: 0.4,
                 compressive_strength: 2.0e6, tangential_stiffness: 5.0e6, friction: 0.1}
    hull: {mesh: vessels/crab_vessel/hull.stl}
    regions:
      - {name: starboard, x: [-31.5, 31.5], y: [-20.0, 0.0]}
      # The study's 20 m x 8 m, centred on this ship's 95 % water-entry rectangle, which
      # `icesim water-entry` gives from crab_pot_water_entry.yaml as x [3.04, 14.77],
      # y [-8.38, -7.33] m (vessel frame, t >= 60 s): centre (8.9, -7.85).
      - {name: critical, x: [-1.1, 18.9], y: [-11.85, -3.85]}
      # Ahead of the starboard region, wide enough to hold every floe that will still drift into it:
      # relative to the ship the ice moves aft at (U + 0.22) m/s and to port at 0.12 m/s, so a
      # floe 600 m ahead enters the band 58 m further to port at U = 1 m/s.
      - {name: approach, x: [31.5, 1000.0], y: [-80.0, 0.0]}
    # Stop once no ice is left to come: 45 s after the approach region empties the last floes have
    # passed the 63 m starboard band (about 37 s at U + 0.22 m/s). The starboard band itself is
    # not waited for: a floe caught on the bow or pinned to the side can ride with the ship.
    stop_when_empty: {regions: [approach], after: 45}
    # Only the ice near the ship is simulated (docs/floes.md, "Active region"): from 40 m behind
    # the stern to 100 m ahead of the bow (a floe entering there has 37 s or more, three wave
    # periods, before the bow reaches it), 70 m to starboard, where the ice comes from, and 40 m
    # to port. The rest of the field drifts with the current until the region reaches it. The
    # sweep widens it for 20 m floes. docs/crab_pot.md compares ensembles with and without it.
    active_region: {x: [-72, 132], y: [-70, 40], update_interval: 1.0}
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
  - {from: ship.pose, to: ice.hull_pose}
  - {from: ship.twist, to: ice.hull_twist}
  - {from: ice.hull_wrench, to: ship.external_wrench}
  - {from: ship.pose, to: gear.top_pose}
  - {from: ship.twist, to: gear.top_twist}
  - {from: gear.top_wrench, to: ship.external_wrench}
