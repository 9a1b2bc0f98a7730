# The default vessel (scenarios/vessels/crab_vessel): a 63 m snow-crab fishing vessel whose
# hydrodynamics come from its sections alone (`icesim hydro strip`, STF strip theory with Frank
# close-fit sections, at 1.5 m/s: database_1p5.h5 holds the speed-dependent A(w_e), B(w_e) and the
# excitation at 1.5 m/s). It steams at 1.5 m/s, heading 0 deg, with the waves 28 deg off the bow
# from starboard (REFERENCES.md section 5: travelling towards 152 deg, i.e. the STF heading 152
# deg), in a JONSWAP sea of Hs 3 m and mean period T1 11 s. PI speed control, PID autopilot; the
# radiation models are fitted when the block is built. Keys: docs/vessel.md.
description: crab vessel at 1.5 m/s, 28 deg off head seas, JONSWAP Hs 3 m, T1 11 s
simulation:
  duration: 300       # s
  output_interval: 0.5
  seed: 1
  integrator:
    method: rk4
    step: 0.05        # s; heave and pitch natural periods about 4.9 s
environment:
  water:
    gravity: 9.81     # as the database (condition.yaml)
  waves:
    spectrum: jonswap
    hs: 3.0           # m
    t1: 11.0          # s, mean period
    direction: 152.0  # deg, travelling towards: from 28 deg off the starboard bow
    components: 100
    seed: 6
blocks:
  - type: vessel
    name: crab
    database: ../vessels/crab_vessel/database_1p5.h5
    hull_mesh: ../vessels/crab_vessel/hull.stl        # origin at the database reference point
    mass: 1.7e6                                       # kg, condition.yaml
    inertia: [3.412e7, 3.825e8, 3.825e8]              # kg m2 about G: radii 4.48, 15, 15 m
    cog: [0.0, 0.0, 0.57]                             # m: KG 4.37 m, waterline 3.8 m above keel
    # Viscous roll damping (about 10 % of critical: strip theory has almost none), small sway and
    # yaw damping; surge resistance from ITTC 1957 on a wetted surface of 804 m2 (Denny-Mumford
    # 1.7 L T + V/T).
    linear_damping: [0, 5.0e4, 0, 5.0e6, 0, 1.0e7]
    resistance: {model: ittc57, wetted_surface: 804, length: 57, form_factor: 0.15,
                 kinematic_viscosity: 1.19e-6}
    speed_control: {speed: 1.5, kp: 2.0e5, ki: 2.0e4, max_thrust: 2.0e5, min_thrust: -1.0e5}
    heading_control: {heading: 0.0, kp: 5.0e8, ki: 1.0e7, kd: 1.0e9, max_moment: 1.0e8}
    velocity: [1.5, 0, 0, 0, 0, 0]                    # m/s and deg/s, seakeeping frame
