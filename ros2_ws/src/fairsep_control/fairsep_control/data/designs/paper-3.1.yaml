# Design for the paper's section-3.1 plant (statically unstable airframe, A(1,2) > 0), flown by
# the `paper-3.1-linear` scenario: Theorem 2 with the disk C(d = 0.5, r = 2), minimum gain, and
# the elevator limit guaranteed from the paper's initial state x0 = [1 deg/s, 0].
# (The default design is for paper-3.2; its gains do not stabilise the 3.1 airframe.)
name: paper-3.1
description: "paper-3.1, Theorem 2, C(0.5, 2), min gain, |u| <= 0.30 rad from x0 = [1 deg/s, 0]"
plant: paper-3.1
theorem: "2"
disk: {d: 0.5, r: 2.0}
objective: min-gain
u_max_rad: 0.30
x0_set:
  - [0.017453292519943295, 0.0]
