# The shipped example campaign (README "Monte Carlo", docs/montecarlo.md): 1,000 dispersed
# nonlinear separations of the default scenario under the default certified design.
# Values in SI units and radians; every key is checked (montecarlo exits 2 naming a bad key).
name: example
description: >-
  1,000 nonlinear separations at Mach 5.6 / 21 km (separation-nonlinear, default design):
  separation time, disturbance size and timing, aerodynamics, mass, inertia and CG of both
  configurations, flight condition, actuator lag and rate limit dispersed.
runs: 1000
master_seed: 20221116
batch_size: 25
case:
  scenario: separation-nonlinear
  design: default
  duration_s: 30.0          # t0 = 20 s nominal: 10 s after the separation to settle
dispersions:
  separation_time_s: {distribution: uniform, low: 19.5, high: 20.5}
  disturbance.scale: {distribution: truncated_normal, mean: 1.0, std: 0.15, low: 0.5, high: 1.5}
  disturbance.phase_delay_s.clear_of_body:
    {distribution: truncated_normal, mean: 0.0, std: 0.01, low: -0.03, high: 0.03}
  aero.with_fairing.cm_alpha_factor:
    {distribution: truncated_normal, mean: 1.0, std: 0.05, low: 0.85, high: 1.15}
  aero.without_fairing.cm_alpha_factor:
    {distribution: truncated_normal, mean: 1.0, std: 0.05, low: 0.85, high: 1.15}
  aero.without_fairing.cm_delta_factor:
    {distribution: truncated_normal, mean: 1.0, std: 0.05, low: 0.85, high: 1.15}
  mass.without_fairing.mass_factor: {distribution: uniform, low: 0.97, high: 1.03}
  inertia.without_fairing.inertia_zz_factor: {distribution: uniform, low: 0.95, high: 1.05}
  cg.without_fairing.shift_m: {distribution: truncated_normal, mean: 0.0, std: 0.01, low: -0.03, high: 0.03}
  flight.mach: {distribution: uniform, low: 5.4, high: 5.8}
  flight.altitude_m: {distribution: truncated_normal, mean: 21000.0, std: 300.0, low: 20000.0, high: 22000.0}
  actuator.time_constant_s: {distribution: uniform, low: 0.015, high: 0.025}
  actuator.rate_limit_rad_s: {distribution: uniform, low: 4.5, high: 6.0}
requirements:                         # each run passes or fails each (a NaN metric fails)
  peak_omega_z_rad_s: {max: 0.3491}     # 20 deg/s after t0 (nominal: ~14 deg/s)
  peak_alpha_dev_rad: {max: 0.0873}     # 5 deg from the airframe's configuration's alpha0 (own M, q)
  time_saturated_s: {max: 0.5}          # clipped commands and watchdog holds
  settling_time_s: {max: 5.0}           # into |omega_z| <= 0.5 deg/s and |alpha - alpha0| <= 0.5 deg after t0
