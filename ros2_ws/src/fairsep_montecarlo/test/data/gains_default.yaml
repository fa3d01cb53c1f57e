# fairsep gain set 683f14038d7161bf: theorem 4-corrected, plant paper-3.2.
# ROS 2 parameter file of the controller node; u = K_j x, matrices row-major.
/**:
  ros__parameters:
    gain_set:
      id: 683f14038d7161bf
      status: certified
      theorem: 4-corrected
      formulation: 'corrected Theorem 4 (docs/theorem4.md): dilated robust disk LMI with per-mode X_j
        and Petersen multipliers a_j, robust decay LMI with common W and multipliers b_j; objective min-gain;
        margin eps=0.001*W; |u| <= u_max on the invariant ellipsoid containing 3 x0 (W >= 0.01*max|x0|^2
        I)'
      plant: paper-3.2
      state_order: [omega_z, alpha]
      mode_names: [with_fairing, without_fairing]
      n_states: 2
      n_inputs: 1
      K:
        with_fairing: [0.1759351775186957, -0.7136750779821173]
        without_fairing: [0.05305446597093424, -0.06023075756178712]
      P: [10.30445520806726, 15.151914278267547, 15.151914278267547, 102.83577906005787]
      W: [0.12388566684746403, -0.018253423288430822, -0.018253423288430822, 0.012413717449504562]
      region: {has_region: true, d: 0.5, r: 2.0}
      decay_rate: 1.0
      u_max: 0.3
      solver: {name: CLARABEL, status: optimal, solve_time_s: 0.010942291}
      checks:
        names: [P_positive_definite, P_inverse_of_W, 'poles_in_region:with_fairing', 'lyapunov_decrease:with_fairing',
          'poles_in_region:without_fairing', 'lyapunov_decrease:without_fairing', 'robust_poles_in_region:with_fairing',
          'robust_lyapunov_vertices:with_fairing', 'robust_lyapunov_all_F:with_fairing', 'robust_poles_in_region:without_fairing',
          'robust_lyapunov_vertices:without_fairing', 'robust_lyapunov_all_F:without_fairing', x0_in_ellipsoid,
          'u_max_on_ellipsoid:with_fairing', 'u_max_on_ellipsoid:without_fairing']
        passed: [true, true, true, true, true, true, true, true, true, true, true, true, true, true, true]
        margins: [0.07492873037905824, 9.999999998011522e-07, 1.926552960938288, 0.8421662810452755, 1.1815934919888647,
          0.7830921768127962, 0.36923542427847433, 0.060314622270670776, 0.06031462227067083, 0.36226728631496696,
          0.10574003543867627, 0.10574003543867644, 0.001000002149787238, 0.17858673485761256, 0.2774079160922962]
      mismatch:
        plant_modes: [1, 2]
        gain_modes: [2, 1]
        growth_rates: [4.315961049352068, 13.732622811617464]
        window_factor: 2.718281828459045
        required_window_s: 0.0
