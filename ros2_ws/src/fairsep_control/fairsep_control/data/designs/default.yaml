# Placeholder default design (replaced once measured; see docs/synthesis.md).
name: default
plant: paper-3.2
theorem: 4-corrected
disk: {d: 0.5, r: 2.0}
objective: min-gain
u_max_rad: 0.349
x0_set:
  - [0.017453292519943295, 0.0]
