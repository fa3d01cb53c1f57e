# The envelope campaign (docs/montecarlo.md): 3,000 dispersed nonlinear separations of the
# default scenario under the default design. The example campaign's dispersions, master seed
# and requirements, plus the with-fairing CG, mass and inertia, the pitch damping of both
# configurations and sensor noise. The same master seed as the example: run i (i < 1000) draws
# the example's run i values for every parameter the two share (each parameter has its own
# stream, docs/montecarlo.md "Seeds and reruns"). Its airframe box is the envelope the robust
# designs are certified over (fairsep_control data/envelopes/envelope-3000.yaml); it contains
# the example campaign's box. SI units and radians; every key is checked.
name: envelope-3000
description: >-
  3,000 nonlinear separations at Mach 5.6 / 21 km (separation-nonlinear, default design): the
  example campaign's dispersions (separation time, disturbance size and timing, fairing-less
  CG, mass, inertia, cm_alpha and cm_delta, with-fairing cm_alpha, Mach, altitude, actuator lag
  and rate limit) plus the with-fairing CG, mass and inertia, the pitch damping of both
  configurations and white noise on both sensed states.
runs: 3000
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
  aero.with_fairing.cm_damping_factor:
    {distribution: truncated_normal, mean: 1.0, std: 0.1, low: 0.7, high: 1.3}
  aero.without_fairing.cm_alpha_factor:
    {distribution: truncated_normal, mean: 1.0, std: 0.05, low: 0.85, high: 1.15}
  aero.without_fairing.cm_delta_factor:
    {distribution: truncated_normal, mean: 1.0, std: 0.05, low: 0.85, high: 1.15}
  aero.without_fairing.cm_damping_factor:
    {distribution: truncated_normal, mean: 1.0, std: 0.1, low: 0.7, high: 1.3}
  mass.with_fairing.mass_factor: {distribution: uniform, low: 0.97, high: 1.03}
  mass.without_fairing.mass_factor: {distribution: uniform, low: 0.97, high: 1.03}
  inertia.with_fairing.inertia_zz_factor: {distribution: uniform, low: 0.95, high: 1.05}
  inertia.without_fairing.inertia_zz_factor: {distribution: uniform, low: 0.95, high: 1.05}
  cg.with_fairing.shift_m: {distribution: truncated_normal, mean: 0.0, std: 0.01, low: -0.03, high: 0.03}
  cg.without_fairing.shift_m: {distribution: truncated_normal, mean: 0.0, std: 0.01, low: -0.03, high: 0.03}
  flight.mach: {distribution: uniform, low: 5.4, high: 5.8}
  flight.altitude_m: {distribution: truncated_normal, mean: 21000.0, std: 300.0, low: 20000.0, high: 22000.0}
  actuator.time_constant_s: {distribution: uniform, low: 0.015, high: 0.025}
  actuator.rate_limit_rad_s: {distribution: uniform, low: 4.5, high: 6.0}
  sensor.omega_z.noise_rad_s: {distribution: uniform, low: 0.0, high: 0.002}   # 0-0.11 deg/s rms
  sensor.alpha.noise_rad: {distribution: uniform, low: 0.0, high: 0.001}       # 0-0.057 deg rms
requirements:                         # each run passes or fails each (a NaN metric fails)
  peak_omega_z_rad_s: {max: 0.3491}     # 20 deg/s after t0 (nominal: ~14 deg/s)
  peak_alpha_dev_rad: {max: 0.0873}     # 5 deg from the airframe's configuration's alpha0 (own M, q)
  time_saturated_s: {max: 0.5}          # clipped commands and watchdog holds
  settling_time_s: {max: 5.0}           # into |omega_z| <= 0.5 deg/s and |alpha - alpha0| <= 0.5 deg after t0
