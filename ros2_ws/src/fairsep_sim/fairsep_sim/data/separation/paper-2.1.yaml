# Fairing-separation sequence and disturbance (Zhong, Fan, Wu 2022, section 2.1).
# Offsets are from t0, the bolt time. The phase times follow the paper's CFD narrative (about
# 0.12 s mostly pulled out, about 0.22 s axial gap = body length); t1, t4 and the accelerations
# are OUR ASSUMPTIONS. The disturbance SHAPES are our reading of the paper's Figure 5 (C_L, C_D,
# C_Y spike between 40 and 70 ms; C_mz starts positive, then drops sharply negative until the
# fairing is clear). The paper gives no numbers for them.
description: "paper section 2.1 timeline, CFD-shaped increments over twelve 20 ms stages"
timeline:
  forward_push_s: 0.002            # t1: forward-push motor ignites (assumption)
  clear_of_body_s: 0.12            # t2: fairing mostly pulled out (paper)
  safe_distance_s: 0.22            # t3: axial gap = body length (paper)
  lateral_push_done_s: 0.30        # t4: lateral push complete (assumption)
  # 10 kN push on a 50 kg fairing minus its drag: ~165 m/s^2 puts the gap at ~3.8 m (about the
  # 4 m body length) at t3 (assumption).
  forward_acceleration_m_s2: 165.0
  lateral_acceleration_m_s2: 100.0  # assumption
disturbance:
  # Knots at the CFD's stage boundaries: twelve 20 ms stages, 0 to 0.24 s after t0.
  knot_offsets_s: [0.0, 0.02, 0.04, 0.06, 0.08, 0.10, 0.12, 0.14, 0.16, 0.18, 0.20, 0.22, 0.24]
  # Each increment = peak * shape(t), linear between knots, zero outside; shape max |.| = 1.
  # Peaks: calibrated by tools/calibrate_disturbance.py: one common scale
  # (1.93079 on the values before) so that separation-nonlinear, flown by the
  # anchor design 'paper-3.2-disk' (theorem 4-corrected, C(d=0.5, r=2.0), plant paper-3.2, id 683f14038d71, certified)
  # about the fixed operating point per configuration under the controller node's law (gains
  # switched at t0, the operating point of the airframe's configuration), peaks at
  # -14.00 deg/s pitch rate (target 14 deg/s, paper section 4).
  delta_c_l:
    shape: [0.0, 0.10, 0.85, 1.0, 0.35, 0.15, 0.08, 0.05, 0.03, 0.02, 0.01, 0.0, 0.0]
    peak: 0.303883
  delta_c_d:
    shape: [0.0, 0.15, 0.80, 1.0, 0.40, 0.20, 0.10, 0.06, 0.04, 0.02, 0.01, 0.0, 0.0]
    peak: 0.182331
  delta_c_y:
    shape: [0.0, 0.05, 0.70, 1.0, 0.30, 0.10, 0.05, 0.03, 0.02, 0.01, 0.0, 0.0, 0.0]
    peak: 0.121553
  delta_c_mz:
    shape: [0.0, 0.45, 0.30, -0.40, -1.0, -0.95, -0.80, -0.60, -0.40, -0.25, -0.12, -0.04, 0.0]
    peak: 0.121553
  bolt_torque:                     # explosive-bolt pitching torque, half-sine pulse from t0
    peak_nm: 30388.3
    pulse_duration_s: 0.005
