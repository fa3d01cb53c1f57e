# Paper section 3.1: linear switched plant (3.1 sign variant, statically unstable), no
# uncertainty, no separation loads. x0 = [1 deg/s, 0]; the plant switches 1 -> 2 at t0 = 20 s.
name: paper-3.1-linear
description: "paper 3.1: linear switched plant, x0 = [1 deg/s, 0], switch at 20 s, no disturbance"
model: linear
vehicle: default                   # reference geometry, mass, inertia, atmosphere (loads, q)
plant: paper-3.1                   # fairsep_common/data/plants/paper-3.1.yaml
flight_condition:                  # fills speed, Mach, q in the state output (trim condition)
  mach: 5.6
  altitude_m: 21000.0
initial_perturbation:
  omega_z_deg_s: 1.0
  alpha_deg: 0.0
timing:
  separation_time_s: 20.0          # t0; the paper switches at 20 s
  duration_s: 40.0
separation:
  sequence: paper-2.1              # data/separation/paper-2.1.yaml (phases only here)
  disturbance: false
  switch_phase: bolt_fired         # the paper's plant switches at t0
uncertainty:
  profile: none
design: paper-3.1                  # flown when scenario --design is not given (made for this plant)
actuator: default                  # data/actuators/default.yaml
