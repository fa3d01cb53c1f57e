# Switching stress: random switching between the two linear configurations of
# paper-3.2, dwell times uniform in [0.05, 1] s, no separation physics; the flight design (one
# common Lyapunov function) against per-configuration pole placement whose every configuration
# alone is stable (lightly damped poles: -0.2 +- 2.0j with the fairing, -1.0 +- 9.95j without).
name: switching-stress
description: >-
  Random switching sequences between with_fairing and without_fairing on the paper-3.2 linear
  plant: does the design stay bounded? Flight design vs per-mode pole placement.
mode: switching_stress
runs: 1000
master_seed: 20221117
batch_size: 50
case:
  scenario: paper-3.2-linear-uncertain
  design: default
switching_stress:
  dwell_s: [0.05, 1.0]
  duration_s: 20.0
  step_s: 0.001
  initial_state: [0.017453292519943295, 0.0]   # omega_z = 1 deg/s (the paper's x0)
  uncertainty: true
  bounded_growth: 100.0
  comparator_poles:
    with_fairing: [[-0.2, 1.99]]
    without_fairing: [[-1.0, 9.95]]
