# A 1000 t ship steaming at 4 m/s through an irregular beam-to-head sea, steered along three
# waypoints by LOS guidance with a PID autopilot and a PI speed controller. The hydrodynamic
# database (data/synthetic_ship.1/.3/.hst, WAMIT format) is the synthetic ship of the vessel tests
# (tests/vessel/synthetic_ship.hpp): heave damping with a closed-form retardation function, heave
# excitation of Froude-Krylov form; the radiation models are fitted when the block is built.
# Keys: docs/vessel.md.
description: synthetic 1000 t ship on a waypoint course in a JONSWAP sea
simulation:
  duration: 200       # s
  output_interval: 0.5
  seed: 1
  integrator:
    method: rk4
    step: 0.05        # s
environment:
  waves:
    spectrum: jonswap
    hs: 2.0
    tp: 8.0
    direction: 150.0
    components: 100
    seed: 4
blocks:
  - type: vessel
    name: ship
    database: data/synthetic_ship    # WAMIT root (ROOT.1, ROOT.3, ROOT.hst)
    mass: 1.0e6                      # kg
    inertia: [1.2e7, 2.0e8, 2.0e8]   # kg m2 about the CoG
    cog: [0.0, 0.0, 0.0]             # m, body frame
    linear_damping: [2.0e4, 2.0e5, 1.0e5, 2.0e6, 5.0e7, 5.0e7]
    resistance: {model: table, speed: [0, 2, 4, 6], resistance: [0, 2.0e4, 8.0e4, 1.8e5]}
    speed_control: {speed: 4.0, kp: 1.0e5, ki: 1.0e4, max_thrust: 3.0e5, min_thrust: -1.0e5}
    heading_control: {kp: 1.0e8, ki: 1.0e5, kd: 6.0e8, max_moment: 3.0e7}
    waypoints: {points: [0, 0, 400, 0, 400, 400], lookahead: 80, acceptance_radius: 60}
    velocity: [4.0, 0, 0, 0, 0, 0]   # m/s and deg/s, seakeeping frame
    crane_tip: [-20.0, 4.0, 6.0]     # m, body frame
