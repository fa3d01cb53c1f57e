# The default scenario: nonlinear longitudinal model trimmed at Mach 5.6, 21 km; the fairing
# separates at t0 = 20 s with its disturbance; the configuration (mass, inertia, CG, aero set)
# changes when the fairing is mostly pulled out (CLEAR_OF_BODY, t0 + 0.12 s).
name: separation-nonlinear
description: "nonlinear model from trim at Mach 5.6, 21 km; separation at 20 s with disturbance"
model: nonlinear
vehicle: default
flight_condition:
  mach: 5.6
  altitude_m: 21000.0
initial_perturbation:
  omega_z_deg_s: 0.0
  alpha_deg: 0.0
timing:
  separation_time_s: 20.0
  duration_s: 40.0
separation:
  sequence: paper-2.1
  disturbance: true
  switch_phase: clear_of_body
uncertainty:
  profile: none
actuator: default
# The controller flies its gains about the trim schedule in Mach and q (fairsep_common
# data/trim_schedules/default.yaml, docs/trim-schedule.md), not the fixed trim above.
trim_schedule: default
