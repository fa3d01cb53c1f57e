# Paper section 3.2: linear switched plant (3.2 sign variant) with Delta A = D F E, F = I as
# printed, plus the separation disturbance of data/separation/paper-2.1.yaml as an additive input
# (the paper's Delta A alone produces no pitch rate from alpha = 0; see docs/physics.md).
name: paper-3.2-linear-uncertain
description: "paper 3.2: linear plant with F = I and the separation disturbance, switch at 20 s"
model: linear
vehicle: default                   # reference geometry, mass, inertia, atmosphere (loads, q)
plant: paper-3.2
flight_condition:
  mach: 5.6
  altitude_m: 21000.0
initial_perturbation:
  omega_z_deg_s: 1.0
  alpha_deg: 0.0
timing:
  separation_time_s: 20.0
  duration_s: 40.0
separation:
  sequence: paper-2.1
  disturbance: true
  switch_phase: bolt_fired
uncertainty:
  profile: constant                # the paper's F_1 = F_2 = I
  value: [[1.0]]
design: paper-3.2-disk                  # flown when scenario --design is not given (made for this plant)
actuator: default
