# The crab vessel's hull (scenarios/vessels/crab_vessel/hull.stl, 60 m, bow at x = 31.1 m in its
# frame) pushed kinematically at 1.5 m/s through a 70 % field of 10 m, 0.5 m thick floes in calm
# water: the hull moves by prescribed_motion (it is infinitely heavy for the ice), the ice field
# resolves floe-floe and floe-hull contact with the viscoelastic-plastic law and reports the ice
# wrench on the hull (ice.hull_wrench), the contact count and, at the end, the per-panel impulses
# and shear work (docs/contact.md). The bow starts 2 m behind the field: the ice force is zero
# until it reaches the first floe.
description: crab vessel hull pushed at 1.5 m/s through a 70 % field of 10 m floes
simulation:
  duration: 20          # s
  output_interval: 0.1  # s
  seed: 1
  integrator:
    method: rk4
    step: 0.01          # s; icesim check prints the stable contact step (about 0.024 s here)
blocks:
  - type: prescribed_motion
    name: hull
    position: [-33.0, 0.0, 0.0]  # m: the bow (x = 31.1 m in the hull frame) at x = -1.9 m
    velocity: [1.5, 0.0, 0.0]    # m/s
  - type: ice_field
    name: ice
    field:
      generate:
        width: 80            # m, along the track
        length: 40           # m, across
        concentration: 0.7
        floe_size: 10        # m, equivalent diameter
        size_spread: 0.2
        thickness: 0.5       # m
        thickness_spread: 0.2
        offset: [0, -20]     # m: the field spans y = -20 .. 20 ahead of the bow
    density: 900             # kg/m3
    panel_size: 0            # hydrostatics on the floe meshes as they are (cheap)
    contact:
      ice_ice: {law: viscoelastic_plastic, normal_stiffness: 1.0e7, normal_damping: 1.0e5,
                compressive_strength: 2.0e6, tangential_stiffness: 5.0e6, friction: 0.3}
      ice_hull: {law: viscoelastic_plastic, normal_stiffness: 1.0e7, normal_damping: 1.0e5,
                 compressive_strength: 2.0e6, tangential_stiffness: 5.0e6, friction: 0.1}
    hull:
      mesh: ../vessels/crab_vessel/hull.stl
connections:
  - {from: hull.pose, to: ice.hull_pose}
  - {from: hull.twist, to: ice.hull_twist}
