# The paper-theorem design the flight stack flew before the envelope-robust default
# (docs/synthesis.md): certified for the paper-3.2 plant only, not for the dispersed vehicle.
# SI units and radians. Checked certified by tests/control/test_synthesis.py.
name: paper-3.2-disk
description: >-
  Robust pole placement through the separation: the paper-3.2 plant with its uncertainty
  D_j F E_j, corrected Theorem 4, disk C(d=0.5, r=2) (the C(2, 0.5) reading that is feasible),
  smallest gains, elevator kept below 0.30 rad (sim saturation 0.349 rad = 20 deg) from the
  paper's initial state and from the separation envelope |omega_z| <= 14 deg/s, |alpha| <= 2 deg.
plant: paper-3.2
theorem: 4-corrected
disk: {d: 0.5, r: 2.0}
objective: min-gain
u_max_rad: 0.30
x0_set:
  - [0.017453292519943295, 0.0]                    # omega_z = 1 deg/s, alpha = 0 (section 3)
  - [0.24434609527920614, 0.03490658503988659]      # 14 deg/s, +2 deg (box vertex)
  - [0.24434609527920614, -0.03490658503988659]     # 14 deg/s, -2 deg (box vertex; the
                                                    # ellipsoid is symmetric, so +-x0 are covered)
