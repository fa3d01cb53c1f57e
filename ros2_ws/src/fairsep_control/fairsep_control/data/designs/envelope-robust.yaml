# Envelope-robust switched design with integral action (docs/synthesis.md, "Envelope-robust
# design"): certified over every vertex (and the seeded interior points) of the example
# campaign's airframe envelope. Not the default design (default.yaml); flown by name.
# SI units and radians. Checked certified by test/test_envelope_design.py.
name: envelope-robust
formulation: envelope-robust
description: >-
  Common W over all 136 vertex linearisations of both configurations (example campaign box:
  fairing-less CG +-3 cm, mass, inertia, cm_alpha, cm_delta; with-fairing cm_alpha; Mach
  5.4-5.8, 20-22 km), state [omega_z, alpha, alpha_integral], LMI region Re < -1 1/s and a 45 deg
  damping sector, both mismatched directions certified for 0.15 s, elevator kept below
  0.30 rad from the separation envelope, smallest gains.
envelope: example
integral_action: true
region: {decay: 1.0, sector_half_angle_deg: 45.0}
mismatch_window_s: 0.15
objective: min-gain
u_max_rad: 0.30
x0_set:
  - [0.017453292519943295, 0.0]                    # omega_z = 1 deg/s, alpha = 0 (section 3)
  - [0.24434609527920614, 0.03490658503988659]      # 14 deg/s, +2 deg (box vertex)
  - [0.24434609527920614, -0.03490658503988659]     # 14 deg/s, -2 deg
