# fairsep gain set bf206b440fb85e6c: theorem envelope-robust, plant envelope:envelope-3000.
# ROS 2 parameter file of the controller node; u = K_j x, matrices row-major.
/**:
  ros__parameters:
    gain_set:
      id: bf206b440fb85e6c
      status: certified
      theorem: envelope-robust
      formulation: 'envelope-robust (docs/synthesis.md): common W over 128 vertices of with_fairing, 256
        vertices of without_fairing (envelope envelope-3000); LMI region Re < -1 and damping sector 45
        deg (Chilali-Gahinet 1996); integral action on alpha (state alpha_integral); mismatched pairs
        beta <= 1/tau = 6.66667 1/s (tau = 0.15 s); margin eps=0.001*W; objective min-gain; |u| <= u_max
        on the invariant ellipsoid containing 3 x0'
      plant: envelope:envelope-3000
      state_order: [omega_z, alpha, alpha_integral]
      mode_names: [with_fairing, without_fairing]
      n_states: 3
      n_inputs: 1
      K:
        with_fairing: [0.49811455772280977, 0.8911398394356961, 1.7511133155709904]
        without_fairing: [0.22206324879168388, 0.6959694093915447, 0.8636855285455627]
      P: [6.220026897669222, 23.719128708412555, 28.059185453382067, 23.719128708412555, 183.03176769617698,
        247.38618828571273, 28.059185453382067, 247.38618828571273, 547.8365964830488]
      W: [0.3255928634253533, -0.05043904212677314, 0.006100453779156422, -0.05043904212677314, 0.021835096502137788,
        -0.0072766640326333825, 0.006100453779156422, -0.0072766640326333825, 0.004798825838593144]
      region: {has_region: false, d: 0.0, r: 0.0}
      decay_rate: 2.0
      u_max: 0.3
      solver: {name: CLARABEL, status: optimal_inaccurate, solve_time_s: 2.079494496}
      checks:
        names: [P_positive_definite, P_inverse_of_W, 'decay_vertices:with_fairing', 'sector_vertices:with_fairing',
          'poles_in_region_vertices:with_fairing', 'decay_interior:with_fairing', 'sector_interior:with_fairing',
          'poles_in_region_interior:with_fairing', 'decay_vertices:without_fairing', 'sector_vertices:without_fairing',
          'poles_in_region_vertices:without_fairing', 'decay_interior:without_fairing', 'sector_interior:without_fairing',
          'poles_in_region_interior:without_fairing', 'mismatch_window:1|2', 'mismatch_window:2|1', x0_in_ellipsoid,
          'u_max_on_ellipsoid:with_fairing', 'u_max_on_ellipsoid:without_fairing', 'gain_margin:with_fairing',
          'phase_margin:with_fairing', 'sampled_loop_stable:with_fairing', 'gain_margin:without_fairing',
          'phase_margin:without_fairing', 'sampled_loop_stable:without_fairing']
        passed: [true, true, true, true, true, true, true, true, true, true, true, true, true, true, true,
          true, true, true, true, true, true, true, true, true, true]
        margins: [0.004438754089474555, 9.999999977222053e-07, 0.0009999986000369385, 0.0010000250909526574,
          0.06297497171660593, 0.08895892637180944, 0.2677962904648581, 0.08208564361404269, 0.0010000203984277618,
          0.001000026202845598, 0.06973198084600551, 0.13592007479684942, 0.2608557636272071, 0.11015848877712164,
          0.35529066623734096, 0.001001904934998521, 0.0009999979477173238, 0.06336993710804045, 0.20937367662390532,
          35.2814974994201, 16.194259039914513, 0.0010810139914770867, 15.743841891006674, 7.4264176042161125,
          0.0010781779198714148]
      mismatch:
        plant_modes: [1, 2]
        gain_modes: [2, 1]
        growth_rates: [6.311376000429326, 6.665664761731668]
        window_factor: 2.718281828459045
        required_window_s: 0.15
      integrator: {state: alpha_integral, period_s: 0.001, rule: conditional-integration/bumpless-reset-v-clamped}
      lmi_region: {decay: 1.0, sector_half_angle_deg: 45.0}
      envelope: {name: envelope-3000, sha256: b8570a59d79c3ddbebd0817cef5de745679a39cd10075d89741a622fee4557dd}
