# The intermediate-axis (Dzhanibekov) flip: a torque-free body spun about its intermediate
# principal axis with a small perturbation flips over periodically. Principal moments 1, 2, 3 kg m2.
description: torque-free tumbling of an asymmetric rigid body (intermediate-axis flip)
simulation:
  duration: 60        # s
  output_interval: 0.01
  seed: 1
  integrator:
    method: dopri5
    relative_tolerance: 1.0e-10
    absolute_tolerance: 1.0e-12
blocks:
  - type: rigid_body
    name: body
    mass: 1.0                       # kg
    inertia: [1.0, 2.0, 3.0]        # kg m2, principal axes
    angular_velocity: [0.5, 180.0, 0.5]   # deg/s, body frame: spun about the intermediate axis
