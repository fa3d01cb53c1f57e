# fairsep gain set 8683c4a24c39154d: theorem envelope-robust, plant envelope:example.
# ROS 2 parameter file of the controller node; u = K_j x, matrices row-major.
/**:
  ros__parameters:
    gain_set:
      id: 8683c4a24c39154d
      status: certified
      theorem: envelope-robust
      formulation: 'envelope-robust (docs/synthesis.md): common W over 8 vertices of with_fairing, 128
        vertices of without_fairing (envelope example); LMI region Re < -1 and damping sector 45 deg (Chilali-Gahinet
        1996); integral action on alpha (state alpha_integral); mismatched pairs beta <= 1/tau = 6.66667
        1/s (tau = 0.15 s); margin eps=0.001*W; objective min-gain; |u| <= u_max on the invariant ellipsoid
        containing 3 x0'
      plant: envelope:example
      state_order: [omega_z, alpha, alpha_integral]
      mode_names: [with_fairing, without_fairing]
      n_states: 3
      n_inputs: 1
      K:
        with_fairing: [0.4318483279956662, 0.6192321804686042, 1.39512441105633]
        without_fairing: [0.23660270553317972, 0.7537900209015269, 0.9368509779320751]
      P: [6.3651583876242634, 23.229040670944606, 28.088943388973433, 23.229040670944606, 182.78155446348387,
        243.68185469073416, 28.088943388973433, 243.68185469073416, 536.1714515109486]
      W: [0.29640008122908845, -0.04305382741342146, 0.004039512748026448, -0.04305382741342146, 0.02013657127023698,
        -0.006896265183327778, 0.004039512748026448, -0.006896265183327778, 0.004787701840857296]
      region: {has_region: false, d: 0.0, r: 0.0}
      decay_rate: 2.0
      u_max: 0.3
      solver: {name: CLARABEL, status: optimal_inaccurate, solve_time_s: 1.157599089}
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
        margins: [0.0049816805218309, 9.999999992027565e-07, 0.0010000029738423074, 0.001000001864150415,
          0.06421045497254929, 0.010277215483279178, 0.10692936581845956, 0.06721083721886467, 0.0010000030784742524,
          0.0010000045275858783, 0.11172665447203767, 0.12903541723180909, 0.3385291571898118, 0.15124303744928524,
          2.912766398801008, 0.0010000738003261844, 0.0010000012978357287, 0.09447113150240108, 0.20550178109136719,
          37.07574638383564, 20.43802886793908, 0.001085434269865737, 17.379170365172854, 6.746421707343444,
          0.0011206749501863067]
      mismatch:
        plant_modes: [1, 2]
        gain_modes: [2, 1]
        growth_rates: [3.753900267865659, 6.665666592866341]
        window_factor: 2.718281828459045
        required_window_s: 0.15
      integrator: {state: alpha_integral, period_s: 0.001, rule: conditional-integration/bumpless-reset-v-clamped}
      lmi_region: {decay: 1.0, sector_half_angle_deg: 45.0}
      envelope: {name: example, sha256: b29c479f4f618a1eaa45c34876cbd83f92e29365b6cb860c7997cff8d2affbdd}
