# A few floes drifting in long-crested JONSWAP waves with a current: pressure-integrated
# hydrostatics and Froude-Krylov forces, the diffraction approximation, added mass and Morison
# drag (docs/floes.md). No contact yet: the floes are generated apart and drift together.
description: a small broken-ice field floating in JONSWAP waves and a 0.3 m/s current
simulation:
  duration: 60          # s
  output_interval: 0.5  # s
  seed: 3
  integrator:
    method: rk4
    step: 0.02          # s; heave natural periods of these floes are about 3-4 s
environment:
  waves:
    spectrum: jonswap
    hs: 1.5             # m
    tp: 8.0             # s: peak wavelength about 100 m, > 5 floe sizes
    direction: 20.0     # deg, direction the waves travel towards
    components: 100
    seed: 5
  current:
    velocity: [0.3, 0.1, 0.0]  # m/s
blocks:
  - type: ice_field
    name: ice
    field:
      generate:
        width: 60           # m
        length: 60          # m
        concentration: 0.3
        floe_size: 12       # m, equivalent diameter
        size_spread: 0.2
        thickness: 0.8      # m
        thickness_spread: 0.2
        offset: [-30, -30]  # m: the field is centred on the origin
    density: 900            # kg/m3
    drag_coefficient: 1.0
    vertical_drag_coefficient: 1.0
    skin_friction_coefficient: 0.0055
    panel_size: 0           # m: 0 = the prism's own triangles (fast); 2 m panels resolve short waves
    added_mass: {enabled: true, free_surface_factor: 0.5}
    diffraction: true
    hydro_interval: 0       # s, 0 = every evaluation
    hydro_hold_correction: true
    drift_velocity: [0.0, 0.0]  # m/s
