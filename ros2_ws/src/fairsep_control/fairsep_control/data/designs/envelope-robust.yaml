# Envelope-robust switched design with integral action (docs/synthesis.md, "Envelope-robust
# design"): certified over every vertex (and the seeded interior points) of the envelope
# envelope-3000, the airframe box of the envelope-3000 campaign, which contains the example
# campaign's box (so the design covers both campaigns).
# SI units and radians. Checked certified by test/test_envelope_design.py.
name: envelope-robust
formulation: envelope-robust
description: >-
  Certified over envelope envelope-3000: common W over all 384 vertex linearisations of both
  configurations (the envelope-3000 campaign's box, containing the example campaign's: CG +-3 cm,
  mass x0.97-1.03, inertia x0.95-1.05, cm_alpha x0.85-1.15 and pitch damping x0.7-1.3 of each
  configuration, fairing-less cm_delta x0.85-1.15; Mach 5.4-5.8, 20-22 km), state [omega_z,
  alpha, alpha_integral], LMI region Re < -1 1/s and a 45 deg damping sector, both mismatched
  directions certified for 0.15 s, elevator kept below 0.30 rad from the separation envelope,
  smallest gains.
envelope: envelope-3000
integral_action: true
region: {decay: 1.0, sector_half_angle_deg: 45.0}
mismatch_window_s: 0.15
objective: min-gain
u_max_rad: 0.30
x0_set:
  - [0.017453292519943295, 0.0]                    # omega_z = 1 deg/s, alpha = 0 (section 3)
  - [0.24434609527920614, 0.03490658503988659]      # 14 deg/s, +2 deg (box vertex)
  - [0.24434609527920614, -0.03490658503988659]     # 14 deg/s, -2 deg
