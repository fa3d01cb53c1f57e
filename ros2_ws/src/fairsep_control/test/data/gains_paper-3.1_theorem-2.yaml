# fairsep gain set 623291a762aefb94: theorem 2, plant paper-3.1.
# ROS 2 parameter file of the controller node; u = K_j x, matrices row-major.
controller:
  ros__parameters:
    gain_set:
      id: 623291a762aefb94
      status: certified
      theorem: '2'
      formulation: 'Theorem 2 (eq. 17 as printed, disk C(d, r)): common W, free Z_j; objective feasibility;
        margin eps=0.001*W; normalisation W >= I'
      plant: paper-3.1
      state_order: [omega_z, alpha]
      mode_names: [with_fairing, without_fairing]
      n_states: 2
      n_inputs: 1
      K:
        with_fairing: [0.11182624166173036, 1.0373195659522367]
        without_fairing: [0.03870039524025295, 0.1600657850881213]
      P: [0.183444019031203, 0.21576033076081647, 0.21576033076081647, 0.36535210308086946]
      W: [17.848924868367707, -10.540763008750364, -10.540763008750364, 8.961980745775554]
      region: {has_region: true, d: 1.0, r: 2.0}
      decay_rate: 2.0
      u_max: 0.0
      solver: {name: CLARABEL, status: optimal, solve_time_s: 0.001499131}
      checks:
        names: [P_positive_definite, P_inverse_of_W, 'poles_in_region:with_fairing', 'lyapunov_decrease:with_fairing',
          'poles_in_region:without_fairing', 'lyapunov_decrease:without_fairing']
        passed: [true, true, true, true, true, true]
        margins: [0.07914790551609026, 9.999999994311625e-07, 0.5702315343433817, 0.47776165578571556,
          0.6042605360283722, 0.7279605251960167]
