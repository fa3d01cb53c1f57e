# The envelope-robust design without integral action (state [omega_z, alpha]): the same
# envelope, region, mismatch window and elevator limit as envelope-robust (docs/synthesis.md).
# A 2-state gain set the controller's gains reader takes as it is. SI units and radians.
name: envelope-robust-proportional
formulation: envelope-robust
description: >-
  envelope-robust without the integrator, certified over envelope envelope-3000: common W over
  the envelope-3000 campaign's 384 vertex linearisations (its box contains the example's),
  Re < -0.8 1/s and a 60 deg damping sector (zeta >= 0.5), both mismatched directions certified
  for 0.15 s, |u| <= 0.30 rad from the separation envelope, smallest gains.
envelope: envelope-3000
integral_action: false
region: {decay: 0.8, sector_half_angle_deg: 60.0}
mismatch_window_s: 0.15
objective: min-gain
u_max_rad: 0.30
x0_set:
  - [0.017453292519943295, 0.0]
  - [0.24434609527920614, 0.03490658503988659]
  - [0.24434609527920614, -0.03490658503988659]
