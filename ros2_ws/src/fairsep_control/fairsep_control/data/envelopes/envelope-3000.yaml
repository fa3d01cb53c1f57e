# Airframe envelope (docs/synthesis.md, 'Envelope-robust design'), written by
# python -m fairsep_montecarlo.envelope --campaign envelope-3000 --out ros2_ws/src/fairsep_control/fairsep_control/data/envelopes/envelope-3000.yaml
# State [omega_z, alpha] (rad/s, rad), input delta_e (rad); interior A, B row-major.
format: fairsep-envelope/1
name: envelope-3000
description: short-period linearisations of separation-nonlinear (vehicle default) at the corners of the
  airframe dispersion box of campaign envelope-3000, each at its own trim, and 1000 seeded interior points
  per configuration
source: campaign envelope-3000
scenario: separation-nonlinear
vehicle: default
state_order: [omega_z, alpha]
input_order: [delta_e]
mode_names: [with_fairing, without_fairing]
box:
  aero.with_fairing.cm_alpha_factor: [0.85, 1.15]
  aero.with_fairing.cm_damping_factor: [0.7, 1.3]
  aero.without_fairing.cm_alpha_factor: [0.85, 1.15]
  aero.without_fairing.cm_damping_factor: [0.7, 1.3]
  aero.without_fairing.cm_delta_factor: [0.85, 1.15]
  cg.with_fairing.shift_m: [-0.03, 0.03]
  cg.without_fairing.shift_m: [-0.03, 0.03]
  flight.altitude_m: [20000.0, 22000.0]
  flight.mach: [5.4, 5.8]
  inertia.with_fairing.inertia_zz_factor: [0.95, 1.05]
  inertia.without_fairing.inertia_zz_factor: [0.95, 1.05]
  mass.with_fairing.mass_factor: [0.97, 1.03]
  mass.without_fairing.mass_factor: [0.97, 1.03]
normal_range_sigmas: 3.0
actuator_time_constant_s: [0.015, 0.025]
control_period_s: 0.001
configurations:
  with_fairing:
    parameters: [aero.with_fairing.cm_alpha_factor, aero.with_fairing.cm_damping_factor, cg.with_fairing.shift_m,
      inertia.with_fairing.inertia_zz_factor, mass.with_fairing.mass_factor, flight.mach, flight.altitude_m]
    nominal:
      trim: {alpha_rad: 0.0618141568534, delta_e_rad: -0.0577811020477, mach: 5.6, altitude_m: 21000.0,
        dynamic_pressure_pa: 103809.741211}
      A:
      - [-0.3563, -23.7567]
      - [1.0, -0.0955]
      B:
      - [-25.4341]
      - [0.0]
    vertices:
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0551467309869, delta_e_rad: -0.0500910409217, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.295701801873, -26.4739270713]
      - [1.0, -0.111004582492]
      B:
      - [-29.1626837509]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0751079519017, delta_e_rad: -0.0682080491671, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.216739470908, -19.3287299364]
      - [1.0, -0.0815410696562]
      B:
      - [-21.3007931746]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0479907468178, delta_e_rad: -0.0436595520203, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.317605639049, -30.5233054676]
      - [1.0, -0.118714202957]
      B:
      - [-33.5676745124]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0653707889448, delta_e_rad: -0.059460518339, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.232794246531, -22.296564958]
      - [1.0, -0.08718039624]
      B:
      - [-24.5291711123]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0585468994976, delta_e_rad: -0.0531776084398, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.295701801873, -26.4563216579]
      - [1.0, -0.10457735055]
      B:
      - [-29.145376558]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0797335039896, delta_e_rad: -0.0724051532814, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.216739470908, -19.3111684146]
      - [1.0, -0.0768300463508]
      B:
      - [-21.2835358365]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0509509029965, delta_e_rad: -0.0463511597686, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.317605639049, -30.5056498167]
      - [1.0, -0.111835331468]
      B:
      - [-33.5502921306]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0693988930559, delta_e_rad: -0.0631218383404, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.232794246531, -22.2789493701]
      - [1.0, -0.0821383506431]
      B:
      - [-24.5118338953]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0551467309869, delta_e_rad: -0.0500910409217, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.267539725504, -23.9526006835]
      - [1.0, -0.111004582492]
      B:
      - [-26.3852852985]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0751079519017, delta_e_rad: -0.0682080491671, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.196097616536, -17.4878985139]
      - [1.0, -0.0815410696562]
      B:
      - [-19.2721462055]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0479907468178, delta_e_rad: -0.0436595520203, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.287357482949, -27.6163239945]
      - [1.0, -0.118714202957]
      B:
      - [-30.3707531303]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0653707889448, delta_e_rad: -0.059460518339, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.210623365909, -20.173082581]
      - [1.0, -0.08718039624]
      B:
      - [-22.1930595778]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0585468994976, delta_e_rad: -0.0531776084398, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.267539725504, -23.9366719762]
      - [1.0, -0.10457735055]
      B:
      - [-26.3696264097]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0797335039896, delta_e_rad: -0.0724051532814, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.196097616536, -17.472009518]
      - [1.0, -0.0768300463508]
      B:
      - [-19.2565324235]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0509509029965, delta_e_rad: -0.0463511597686, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.287357482949, -27.6003498342]
      - [1.0, -0.111835331468]
      B:
      - [-30.3550262134]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0693988930559, delta_e_rad: -0.0631218383404, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.210623365909, -20.1571446682]
      - [1.0, -0.0821383506431]
      B:
      - [-22.1773735243]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0551467309869, delta_e_rad: -0.0369902442292, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.295701801873, -19.4582292468]
      - [1.0, -0.111004582492]
      B:
      - [-29.1626837509]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0751079519017, delta_e_rad: -0.0502831368699, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.216739470908, -14.1572904335]
      - [1.0, -0.0815410696562]
      B:
      - [-21.3007931746]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0479907468178, delta_e_rad: -0.0322779357369, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.317605639049, -22.4743345924]
      - [1.0, -0.118714202957]
      B:
      - [-33.5676745124]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0653707889448, delta_e_rad: -0.0438947722415, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.232794246531, -16.3677106576]
      - [1.0, -0.08718039624]
      B:
      - [-24.5291711123]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0585468994976, delta_e_rad: -0.039258192426, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.295701801873, -19.4338609015]
      - [1.0, -0.10457735055]
      B:
      - [-29.145376558]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0797335039896, delta_e_rad: -0.0533560504442, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.216739470908, -14.1329461011]
      - [1.0, -0.0768300463508]
      B:
      - [-21.2835358365]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0509509029965, delta_e_rad: -0.034259264425, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.317605639049, -22.4499007429]
      - [1.0, -0.111835331468]
      B:
      - [-33.5502921306]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0693988930559, delta_e_rad: -0.0465815719278, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.232794246531, -16.3433000895]
      - [1.0, -0.0821383506431]
      B:
      - [-24.5118338953]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0551467309869, delta_e_rad: -0.0369902442292, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.267539725504, -17.6050645567]
      - [1.0, -0.111004582492]
      B:
      - [-26.3852852985]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0751079519017, delta_e_rad: -0.0502831368699, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.196097616536, -12.8089770589]
      - [1.0, -0.0815410696562]
      B:
      - [-19.2721462056]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0479907468178, delta_e_rad: -0.0322779357369, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.287357482949, -20.333921774]
      - [1.0, -0.118714202957]
      B:
      - [-30.3707531303]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0653707889448, delta_e_rad: -0.0438947722415, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.210623365909, -14.8088810712]
      - [1.0, -0.08718039624]
      B:
      - [-22.1930595778]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0585468994976, delta_e_rad: -0.039258192426, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.267539725504, -17.5830170061]
      - [1.0, -0.10457735055]
      B:
      - [-26.3696264097]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0797335039896, delta_e_rad: -0.0533560504442, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.196097616536, -12.7869512343]
      - [1.0, -0.0768300463508]
      B:
      - [-19.2565324235]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0509509029965, delta_e_rad: -0.034259264425, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.287357482949, -20.3118149578]
      - [1.0, -0.111835331468]
      B:
      - [-30.3550262134]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0693988930559, delta_e_rad: -0.0465815719278, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.210623365909, -14.7867953191]
      - [1.0, -0.0821383506431]
      B:
      - [-22.1773735243]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0551467309869, delta_e_rad: -0.0500910409217, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.549160489193, -26.4739270713]
      - [1.0, -0.111004582492]
      B:
      - [-29.1626837509]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0751079519017, delta_e_rad: -0.0682080491671, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.402516160258, -19.3287299364]
      - [1.0, -0.0815410696562]
      B:
      - [-21.3007931746]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0479907468178, delta_e_rad: -0.0436595520203, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.589839043948, -30.5233054676]
      - [1.0, -0.118714202957]
      B:
      - [-33.5676745124]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0653707889448, delta_e_rad: -0.059460518339, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.432332172129, -22.296564958]
      - [1.0, -0.08718039624]
      B:
      - [-24.5291711123]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0585468994976, delta_e_rad: -0.0531776084398, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.549160489193, -26.4563216579]
      - [1.0, -0.10457735055]
      B:
      - [-29.145376558]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0797335039896, delta_e_rad: -0.0724051532814, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.402516160258, -19.3111684146]
      - [1.0, -0.0768300463508]
      B:
      - [-21.2835358365]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0509509029965, delta_e_rad: -0.0463511597686, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.589839043948, -30.5056498167]
      - [1.0, -0.111835331468]
      B:
      - [-33.5502921306]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0693988930559, delta_e_rad: -0.0631218383404, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.432332172129, -22.2789493701]
      - [1.0, -0.0821383506431]
      B:
      - [-24.5118338953]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0551467309869, delta_e_rad: -0.0500910409217, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.496859490222, -23.9526006835]
      - [1.0, -0.111004582492]
      B:
      - [-26.3852852985]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0751079519017, delta_e_rad: -0.0682080491671, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.364181287852, -17.4878985139]
      - [1.0, -0.0815410696562]
      B:
      - [-19.2721462055]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0479907468178, delta_e_rad: -0.0436595520203, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.533663896905, -27.6163239945]
      - [1.0, -0.118714202957]
      B:
      - [-30.3707531303]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0653707889448, delta_e_rad: -0.059460518339, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.391157679545, -20.173082581]
      - [1.0, -0.08718039624]
      B:
      - [-22.1930595778]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0585468994976, delta_e_rad: -0.0531776084398, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.496859490222, -23.9366719762]
      - [1.0, -0.10457735055]
      B:
      - [-26.3696264097]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0797335039896, delta_e_rad: -0.0724051532814, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.364181287852, -17.472009518]
      - [1.0, -0.0768300463508]
      B:
      - [-19.2565324235]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0509509029965, delta_e_rad: -0.0463511597686, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.533663896905, -27.6003498342]
      - [1.0, -0.111835331468]
      B:
      - [-30.3550262134]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0693988930559, delta_e_rad: -0.0631218383404, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.391157679545, -20.1571446682]
      - [1.0, -0.0821383506431]
      B:
      - [-22.1773735243]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0551467309869, delta_e_rad: -0.0369902442292, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.549160489193, -19.4582292468]
      - [1.0, -0.111004582492]
      B:
      - [-29.1626837509]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0751079519017, delta_e_rad: -0.0502831368699, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.402516160258, -14.1572904335]
      - [1.0, -0.0815410696562]
      B:
      - [-21.3007931746]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0479907468178, delta_e_rad: -0.0322779357369, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.589839043948, -22.4743345924]
      - [1.0, -0.118714202957]
      B:
      - [-33.5676745124]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0653707889448, delta_e_rad: -0.0438947722415, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.432332172129, -16.3677106576]
      - [1.0, -0.08718039624]
      B:
      - [-24.5291711123]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0585468994976, delta_e_rad: -0.039258192426, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.549160489193, -19.4338609015]
      - [1.0, -0.10457735055]
      B:
      - [-29.145376558]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0797335039896, delta_e_rad: -0.0533560504442, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.402516160258, -14.1329461011]
      - [1.0, -0.0768300463508]
      B:
      - [-21.2835358365]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0509509029965, delta_e_rad: -0.034259264425, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.589839043948, -22.4499007429]
      - [1.0, -0.111835331468]
      B:
      - [-33.5502921306]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0693988930559, delta_e_rad: -0.0465815719278, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.432332172129, -16.3433000895]
      - [1.0, -0.0821383506431]
      B:
      - [-24.5118338953]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0551467309869, delta_e_rad: -0.0369902442292, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.496859490222, -17.6050645567]
      - [1.0, -0.111004582492]
      B:
      - [-26.3852852985]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0751079519017, delta_e_rad: -0.0502831368699, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.364181287852, -12.8089770589]
      - [1.0, -0.0815410696562]
      B:
      - [-19.2721462056]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0479907468178, delta_e_rad: -0.0322779357369, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.533663896905, -20.333921774]
      - [1.0, -0.118714202957]
      B:
      - [-30.3707531303]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0653707889448, delta_e_rad: -0.0438947722415, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.391157679545, -14.8088810712]
      - [1.0, -0.08718039624]
      B:
      - [-22.1930595778]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0585468994976, delta_e_rad: -0.039258192426, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.496859490222, -17.5830170061]
      - [1.0, -0.10457735055]
      B:
      - [-26.3696264097]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0797335039896, delta_e_rad: -0.0533560504442, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.364181287852, -12.7869512343]
      - [1.0, -0.0768300463508]
      B:
      - [-19.2565324235]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0509509029965, delta_e_rad: -0.034259264425, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.533663896905, -20.3118149578]
      - [1.0, -0.111835331468]
      B:
      - [-30.3550262134]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 0.85, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0693988930559, delta_e_rad: -0.0465815719278, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.391157679545, -14.7867953191]
      - [1.0, -0.0821383506431]
      B:
      - [-22.1773735243]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0551467309869, delta_e_rad: -0.066012568218, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.295701801873, -34.9745882396]
      - [1.0, -0.111004582492]
      B:
      - [-29.1626837509]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0751079519017, delta_e_rad: -0.0899684365594, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.216739470908, -25.5812125737]
      - [1.0, -0.0815410696562]
      B:
      - [-21.3007931746]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0479907468178, delta_e_rad: -0.0575461915173, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.317605639049, -40.3180176075]
      - [1.0, -0.118714202957]
      B:
      - [-33.5676745124]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0653707889448, delta_e_rad: -0.0784339461722, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.232794246531, -29.4976532425]
      - [1.0, -0.08718039624]
      B:
      - [-24.5291711123]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0585468994976, delta_e_rad: -0.0700908429582, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.295701801873, -34.9620307137]
      - [1.0, -0.10457735055]
      B:
      - [-29.145376558]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0797335039896, delta_e_rad: -0.0955243930907, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.216739470908, -25.5687207549]
      - [1.0, -0.0768300463508]
      B:
      - [-21.2835358365]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0509509029965, delta_e_rad: -0.0611019907768, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.317605639049, -40.3054365898]
      - [1.0, -0.111835331468]
      B:
      - [-33.5502921306]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0693988930559, delta_e_rad: -0.0832786428824, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.232794246531, -29.4851309834]
      - [1.0, -0.0821383506431]
      B:
      - [-24.5118338953]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0551467309869, delta_e_rad: -0.066012568218, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.267539725504, -31.6436750739]
      - [1.0, -0.111004582492]
      B:
      - [-26.3852852985]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0751079519017, delta_e_rad: -0.0899684365594, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.196097616536, -23.1449066143]
      - [1.0, -0.0815410696562]
      B:
      - [-19.2721462055]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0479907468178, delta_e_rad: -0.0575461915173, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.287357482949, -36.4782064068]
      - [1.0, -0.118714202957]
      B:
      - [-30.3707531303]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0653707889448, delta_e_rad: -0.0784339461722, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.210623365909, -26.6883529337]
      - [1.0, -0.08718039624]
      B:
      - [-22.1930595778]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0585468994976, delta_e_rad: -0.0700908429582, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.267539725504, -31.6323135029]
      - [1.0, -0.10457735055]
      B:
      - [-26.3696264096]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0797335039896, delta_e_rad: -0.0955243930907, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.196097616536, -23.1336044925]
      - [1.0, -0.0768300463508]
      B:
      - [-19.2565324235]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0509509029965, delta_e_rad: -0.0611019907768, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.287357482949, -36.4668235813]
      - [1.0, -0.111835331468]
      B:
      - [-30.3550262134]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0693988930559, delta_e_rad: -0.0832786428824, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.210623365909, -26.6770232707]
      - [1.0, -0.0821383506431]
      B:
      - [-22.1773735243]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0551467309869, delta_e_rad: -0.0529117715255, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.295701801873, -27.9588904152]
      - [1.0, -0.111004582492]
      B:
      - [-29.1626837509]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0751079519017, delta_e_rad: -0.0720435242621, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.216739470908, -20.4097730708]
      - [1.0, -0.0815410696562]
      B:
      - [-21.3007931745]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0479907468178, delta_e_rad: -0.0461645752338, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.317605639049, -32.2690467323]
      - [1.0, -0.118714202957]
      B:
      - [-33.5676745124]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0653707889448, delta_e_rad: -0.0628682000747, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.232794246531, -23.5687989422]
      - [1.0, -0.08718039624]
      B:
      - [-24.5291711123]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0585468994976, delta_e_rad: -0.0561714269444, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.295701801873, -27.9395699573]
      - [1.0, -0.10457735055]
      B:
      - [-29.145376558]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0797335039896, delta_e_rad: -0.0764752902535, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.216739470908, -20.3904984414]
      - [1.0, -0.0768300463508]
      B:
      - [-21.2835358365]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0509509029965, delta_e_rad: -0.0490100954332, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.317605639049, -32.249687516]
      - [1.0, -0.111835331468]
      B:
      - [-33.5502921306]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0693988930559, delta_e_rad: -0.0667383764699, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.232794246531, -23.5494817029]
      - [1.0, -0.0821383506431]
      B:
      - [-24.5118338953]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0551467309869, delta_e_rad: -0.0529117715255, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.267539725504, -25.2961389471]
      - [1.0, -0.111004582492]
      B:
      - [-26.3852852985]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0751079519017, delta_e_rad: -0.0720435242621, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.196097616536, -18.4659851593]
      - [1.0, -0.0815410696562]
      B:
      - [-19.2721462055]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0479907468178, delta_e_rad: -0.0461645752338, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.287357482949, -29.1958041863]
      - [1.0, -0.118714202957]
      B:
      - [-30.3707531303]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0653707889448, delta_e_rad: -0.0628682000747, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.210623365909, -21.3241514239]
      - [1.0, -0.08718039624]
      B:
      - [-22.1930595778]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0585468994976, delta_e_rad: -0.0561714269444, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.267539725504, -25.2786585328]
      - [1.0, -0.10457735055]
      B:
      - [-26.3696264097]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0797335039896, delta_e_rad: -0.0764752902535, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.196097616536, -18.4485462089]
      - [1.0, -0.0768300463508]
      B:
      - [-19.2565324235]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0509509029965, delta_e_rad: -0.0490100954332, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.287357482949, -29.1782887049]
      - [1.0, -0.111835331468]
      B:
      - [-30.3550262134]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 0.7, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0693988930559, delta_e_rad: -0.0667383764699, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.210623365909, -21.3066739217]
      - [1.0, -0.0821383506431]
      B:
      - [-22.1773735243]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0551467309869, delta_e_rad: -0.066012568218, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.549160489193, -34.9745882396]
      - [1.0, -0.111004582492]
      B:
      - [-29.1626837509]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0751079519017, delta_e_rad: -0.0899684365594, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.402516160258, -25.5812125737]
      - [1.0, -0.0815410696562]
      B:
      - [-21.3007931746]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0479907468178, delta_e_rad: -0.0575461915173, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.589839043948, -40.3180176075]
      - [1.0, -0.118714202957]
      B:
      - [-33.5676745124]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0653707889448, delta_e_rad: -0.0784339461722, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.432332172129, -29.4976532425]
      - [1.0, -0.08718039624]
      B:
      - [-24.5291711123]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0585468994976, delta_e_rad: -0.0700908429582, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.549160489193, -34.9620307137]
      - [1.0, -0.10457735055]
      B:
      - [-29.145376558]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0797335039896, delta_e_rad: -0.0955243930907, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.402516160258, -25.5687207549]
      - [1.0, -0.0768300463508]
      B:
      - [-21.2835358365]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0509509029965, delta_e_rad: -0.0611019907768, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.589839043948, -40.3054365898]
      - [1.0, -0.111835331468]
      B:
      - [-33.5502921306]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0693988930559, delta_e_rad: -0.0832786428824, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.432332172129, -29.4851309834]
      - [1.0, -0.0821383506431]
      B:
      - [-24.5118338953]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0551467309869, delta_e_rad: -0.066012568218, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.496859490222, -31.6436750739]
      - [1.0, -0.111004582492]
      B:
      - [-26.3852852985]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0751079519017, delta_e_rad: -0.0899684365594, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.364181287852, -23.1449066143]
      - [1.0, -0.0815410696562]
      B:
      - [-19.2721462055]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0479907468178, delta_e_rad: -0.0575461915173, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.533663896905, -36.4782064068]
      - [1.0, -0.118714202957]
      B:
      - [-30.3707531303]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0653707889448, delta_e_rad: -0.0784339461722, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.391157679545, -26.6883529337]
      - [1.0, -0.08718039624]
      B:
      - [-22.1930595778]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0585468994976, delta_e_rad: -0.0700908429582, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.496859490222, -31.6323135029]
      - [1.0, -0.10457735055]
      B:
      - [-26.3696264096]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0797335039896, delta_e_rad: -0.0955243930907, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.364181287852, -23.1336044925]
      - [1.0, -0.0768300463508]
      B:
      - [-19.2565324235]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0509509029965, delta_e_rad: -0.0611019907768, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.533663896905, -36.4668235813]
      - [1.0, -0.111835331468]
      B:
      - [-30.3550262134]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: -0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0693988930559, delta_e_rad: -0.0832786428824, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.391157679545, -26.6770232707]
      - [1.0, -0.0821383506431]
      B:
      - [-22.1773735243]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0551467309869, delta_e_rad: -0.0529117715255, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.549160489193, -27.9588904152]
      - [1.0, -0.111004582492]
      B:
      - [-29.1626837509]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0751079519017, delta_e_rad: -0.0720435242621, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.402516160258, -20.4097730708]
      - [1.0, -0.0815410696562]
      B:
      - [-21.3007931745]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0479907468178, delta_e_rad: -0.0461645752338, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.589839043948, -32.2690467323]
      - [1.0, -0.118714202957]
      B:
      - [-33.5676745124]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0653707889448, delta_e_rad: -0.0628682000747, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.432332172129, -23.5687989422]
      - [1.0, -0.08718039624]
      B:
      - [-24.5291711123]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0585468994976, delta_e_rad: -0.0561714269444, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.549160489193, -27.9395699573]
      - [1.0, -0.10457735055]
      B:
      - [-29.145376558]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0797335039896, delta_e_rad: -0.0764752902535, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.402516160258, -20.3904984414]
      - [1.0, -0.0768300463508]
      B:
      - [-21.2835358365]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0509509029965, delta_e_rad: -0.0490100954332, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.589839043948, -32.249687516]
      - [1.0, -0.111835331468]
      B:
      - [-33.5502921306]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 0.95, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0693988930559, delta_e_rad: -0.0667383764699, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.432332172129, -23.5494817029]
      - [1.0, -0.0821383506431]
      B:
      - [-24.5118338953]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0551467309869, delta_e_rad: -0.0529117715255, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.496859490222, -25.2961389471]
      - [1.0, -0.111004582492]
      B:
      - [-26.3852852985]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0751079519017, delta_e_rad: -0.0720435242621, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.364181287852, -18.4659851593]
      - [1.0, -0.0815410696562]
      B:
      - [-19.2721462055]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0479907468178, delta_e_rad: -0.0461645752338, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.533663896905, -29.1958041863]
      - [1.0, -0.118714202957]
      B:
      - [-30.3707531303]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 0.97, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0653707889448, delta_e_rad: -0.0628682000747, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.391157679545, -21.3241514239]
      - [1.0, -0.08718039624]
      B:
      - [-22.1930595778]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0585468994976, delta_e_rad: -0.0561714269444, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.496859490222, -25.2786585328]
      - [1.0, -0.10457735055]
      B:
      - [-26.3696264097]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.4,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0797335039896, delta_e_rad: -0.0764752902535, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.364181287852, -18.4485462089]
      - [1.0, -0.0768300463508]
      B:
      - [-19.2565324235]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0509509029965, delta_e_rad: -0.0490100954332, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.533663896905, -29.1782887049]
      - [1.0, -0.111835331468]
      B:
      - [-30.3550262134]
      - [0.0]
    - values: {aero.with_fairing.cm_alpha_factor: 1.15, aero.with_fairing.cm_damping_factor: 1.3, cg.with_fairing.shift_m: 0.03,
        inertia.with_fairing.inertia_zz_factor: 1.05, mass.with_fairing.mass_factor: 1.03, flight.mach: 5.8,
        flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0693988930559, delta_e_rad: -0.0667383764699, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.391157679545, -21.3066739217]
      - [1.0, -0.0821383506431]
      B:
      - [-22.1773735243]
      - [0.0]
    interior:
      seed: 20261223
      values:
      - [1.01208967616, 1.198213928, 0.0282577570515, 1.01434117306, 1.01906887095, 5.70545637152, 20149.3811386]
      - [1.00091384575, 1.13475217347, -0.0263303737188, 1.04069472879, 0.980581547619, 5.40631182348,
        21438.8284209]
      - [0.88389080792, 1.15705993291, -0.00839661805044, 1.01303772208, 1.00715989169, 5.42271921873,
        21147.5692348]
      - [0.865569611728, 1.17887642351, -0.00401663004106, 1.01219362129, 1.00142961657, 5.43665273736,
        20276.9776954]
      - [0.984483114764, 1.24912745744, -0.024931585203, 0.970609790599, 1.02205914676, 5.65174738699,
        20562.0289227]
      - [0.874904385558, 0.726357991214, -0.00762227845915, 0.986467931673, 0.998787679886, 5.54569708254,
        20698.7272622]
      - [1.04707372408, 0.773078529094, 0.0252424312279, 0.954140777998, 0.983101433578, 5.48207900882,
        21875.6440428]
      - [0.872022749429, 1.26685920341, -0.0257645693468, 0.961399059285, 0.988371273515, 5.53154215996,
        21647.3406372]
      - [1.00945713501, 1.03433631078, 0.00493757555399, 1.01989734208, 0.982916844077, 5.75047596712,
        21570.9658841]
      - [0.982284553151, 0.914430905288, 0.0206018335121, 1.01900435592, 1.02890343227, 5.4601335423,
        21500.1888798]
      - [1.10975493331, 1.13834073179, 0.00247030144523, 0.971326002928, 0.976289349104, 5.41397412471,
        21416.411203]
      - [0.87845787512, 0.708409711483, 0.0184593888139, 1.03177045724, 0.995754295932, 5.53159704107,
        21119.2181189]
      - [0.94680408449, 1.12939806625, -0.0177953946907, 1.03834177933, 1.01821844942, 5.42192290495,
        20407.3812335]
      - [0.860342942996, 1.05323770775, 0.000735461050058, 0.982996524064, 0.99138232011, 5.62972718692,
        20683.175898]
      - [1.11306950511, 0.976751338476, 0.0120963391926, 0.989163797349, 1.00161778628, 5.72545933193,
        20778.1056765]
      - [1.09389143315, 1.11908892894, 0.00737554156273, 0.950530772902, 0.996083429419, 5.70722034998,
        20649.0644007]
      - [1.03224179608, 1.18137493006, -0.011576289016, 1.03031767347, 1.01316326611, 5.77671122023, 21413.3702629]
      - [1.1380361095, 1.25778553063, 0.0266258566791, 1.02786563495, 1.02851916667, 5.57090054494, 21255.8617199]
      - [1.04467562275, 0.803036637734, -0.00656697453434, 0.99473648345, 1.02119162626, 5.47793008064,
        21329.8445439]
      - [0.958119957637, 1.191039583, 0.0105824952401, 1.04660733275, 0.974701631484, 5.68187880075, 20817.0315596]
      - [1.13836113463, 0.834625027635, 0.0164619148119, 0.964478388667, 1.01218843706, 5.79466273945,
        21651.2004896]
      - [0.958955033555, 1.06278164911, 0.00288020053459, 1.04352476833, 1.01720680115, 5.47825241693,
        20480.598867]
      - [1.08453543632, 0.793030397397, 0.00753158681065, 1.04368766667, 0.989838055311, 5.72537740833,
        20213.6656192]
      - [1.08407436765, 1.05725237563, 0.00240206504949, 0.983435279551, 0.992519962801, 5.77076619136,
        20772.9254009]
      - [1.08944107977, 0.993082812814, -0.00798568669724, 1.01839909741, 0.990986901134, 5.79757135981,
        21628.8582489]
      - [1.08125230405, 0.938252604249, 0.0183271985844, 0.967977539882, 1.0255302353, 5.75458465437,
        21920.266276]
      - [1.00604447246, 0.721551941957, 0.0122821122439, 1.03465695064, 0.976605922901, 5.69174518511,
        21484.9348275]
      - [0.991330854048, 0.707822931682, 0.0165332407343, 0.951718754877, 0.997303345553, 5.76656291857,
        20241.3391307]
      - [1.13283597713, 1.16930195422, -0.0166602876575, 0.965395788582, 1.01649691665, 5.612195278, 21589.557078]
      - [0.960849138771, 0.814377711684, -0.00525706309685, 0.976961135471, 1.00007919135, 5.75465890697,
        21261.6824672]
      - [1.11896234015, 0.780018971025, 0.0147052368995, 0.988840722934, 1.01422576961, 5.70713240677,
        21245.9333801]
      - [1.08780926033, 1.07473329728, 0.0210349715904, 0.969020025482, 1.02349810504, 5.51054912296,
        21054.3002511]
      - [1.08596638221, 1.14186416676, 0.0145233560397, 0.967106992132, 0.976516418695, 5.52794597899,
        20906.8512759]
      - [0.90871700485, 1.21011242782, -0.0227066081133, 1.03455606217, 0.972887172331, 5.58896990629,
        20764.8612146]
      - [0.926322032806, 1.10604199125, 0.0218373923455, 1.01251349647, 1.00480452592, 5.61282706447,
        20722.917037]
      - [0.945461188201, 0.762022315036, 0.0253357774541, 1.02034561084, 1.00565173649, 5.72946597415,
        20185.4596762]
      - [0.971705259305, 0.856873639246, 0.00963770131817, 0.979116278177, 1.02369674599, 5.71034395114,
        21310.1993606]
      - [1.06839372007, 1.04058468864, -0.0201814790276, 0.999492882419, 0.976079344239, 5.51817591275,
        20981.4687694]
      - [1.13348677823, 1.07176110049, -0.023371321498, 0.97977924213, 1.00164997917, 5.57923442371, 20628.7546469]
      - [1.01789868377, 0.918370286544, -0.0221344071369, 0.9941243807, 1.00170576747, 5.64021398138,
        20008.9320687]
      - [1.09986290304, 1.27889064308, 0.0287026929944, 0.971008998304, 1.01189675215, 5.6706186847, 21531.7054936]
      - [0.948302738303, 1.17999662336, -0.0111369663615, 1.04704538853, 1.00846356773, 5.588117281, 21123.0158457]
      - [1.11246544253, 0.91835355207, 0.00185194951701, 1.02237016652, 0.993788938855, 5.57677459529,
        21781.7055131]
      - [0.868398177275, 1.25876918452, 0.0083380806337, 0.962635648586, 0.974882487897, 5.72900501892,
        21532.3374975]
      - [0.974863242416, 1.05580311972, -0.00923665664466, 0.965426757056, 0.986683091492, 5.52653845145,
        21634.0477643]
      - [0.928164749371, 1.14376380172, -0.0260646648886, 0.955883962745, 0.973108190519, 5.42490782003,
        20835.0109549]
      - [1.05296853267, 1.12144985622, -0.0119325861262, 0.9741688049, 1.01903778653, 5.56355505213, 21279.1136297]
      - [1.07697932116, 1.01913666022, 0.0295748007856, 0.966551869118, 1.00075147095, 5.41450677417,
        20287.6622424]
      - [1.05942858976, 1.26910673012, -0.0160429052862, 0.991370474988, 0.989088235896, 5.76993799008,
        21002.39248]
      - [0.934444961161, 1.24024432077, 0.0253923211575, 1.03106414656, 1.0297966118, 5.62802086948, 21234.6388683]
      - [0.874162737851, 0.900193003729, -0.0200306899417, 0.975623550756, 0.973444900828, 5.72152370991,
        20405.2463058]
      - [0.904442614528, 1.02793348246, -0.0028066028771, 1.01403642204, 1.00231843388, 5.52332611544,
        20190.6409052]
      - [0.887521231091, 1.01309570092, -0.0280628220641, 1.03798877437, 0.994594777258, 5.46560553884,
        20976.4235083]
      - [1.09512628022, 0.93253654871, 0.00112161875998, 0.988184853377, 0.982096975956, 5.46162793842,
        21564.2357082]
      - [0.913180922065, 0.955953148969, 0.0244783412677, 0.990109072865, 0.996881494457, 5.66661617568,
        21400.5747237]
      - [1.05927203572, 1.16525718367, 0.00146291013693, 0.998467423531, 1.02570710881, 5.66225423387,
        21468.9981075]
      - [1.05721360835, 0.739369899409, -0.00169666151619, 0.95582413721, 1.02243399509, 5.44631385375,
        20876.4379784]
      - [0.999269570092, 1.20331237722, -0.00175213960108, 1.01891441539, 1.01271631349, 5.70343915371,
        20147.8357688]
      - [1.11881088686, 1.04723910476, 0.0125628932571, 0.956689645615, 1.01441635043, 5.46568743026,
        20496.1409827]
      - [1.00058818007, 1.15226764621, 0.0119156590595, 0.962436566259, 0.970235666517, 5.44504625863,
        21469.3862351]
      - [0.886344289566, 0.929660860164, -0.0113514039729, 1.03540276189, 0.995387197924, 5.74900607051,
        21805.0722044]
      - [0.899037560794, 1.18840314148, 0.0277836177827, 1.02952215114, 0.99790603525, 5.47800684105,
        21720.3408793]
      - [0.906130769484, 0.742335392957, -0.00368567112693, 1.04934512106, 0.988829354186, 5.57750136991,
        21438.8541854]
      - [0.889953534859, 0.843289957897, 0.0131673593662, 1.04939428987, 0.979493715077, 5.57557135216,
        20043.2693871]
      - [1.10731355342, 0.859947551747, 0.0228025038947, 0.98016219163, 1.02714181121, 5.51844831546,
        20534.9320313]
      - [1.10788439222, 0.843089533828, -0.0243125906259, 1.03808259426, 1.01274793383, 5.58973667767,
        20873.4209117]
      - [1.11458230444, 0.878002492856, -0.0284615858663, 1.02447393538, 1.02692519637, 5.46779082195,
        20203.661909]
      - [1.14630444887, 1.10486602665, 0.0255476763368, 0.968034662086, 1.02374848542, 5.79574448735,
        20533.8731792]
      - [0.886796460003, 1.03186586726, -0.0261030652757, 1.00366462025, 0.998344803661, 5.68419472982,
        21247.0878355]
      - [1.06335179985, 0.787470522708, 0.029385436844, 0.998463968403, 1.01389322637, 5.72622519932,
        21919.863068]
      - [1.13776715036, 1.2349916504, 0.00990275193388, 1.01195679751, 0.977761136828, 5.51052912931,
        20832.3266552]
      - [1.04471415119, 0.722217069957, 0.0181363698827, 0.956574507821, 1.02582163316, 5.48389059312,
        21472.7686635]
      - [1.05784353063, 1.00272730756, 0.00722999205985, 0.975798191362, 1.00709991012, 5.47919144671,
        21251.4132078]
      - [1.02329086275, 0.878495726228, -0.0268736365559, 1.02531661411, 0.978475418695, 5.6395685742,
        21952.5486569]
      - [1.06784686204, 1.16016007701, 0.0155474354416, 1.0002145084, 0.970995505756, 5.64325070963, 20617.9477752]
      - [0.946296293015, 0.945587491898, -0.00208760390167, 0.958412424915, 1.01351540687, 5.62272766031,
        20451.3385454]
      - [1.05750333925, 1.28306482064, 0.0122918206873, 1.0250262448, 0.997401391932, 5.65872892265, 20846.7217991]
      - [1.09124313392, 1.04157898199, 0.0194019351184, 0.989399855526, 0.990748769017, 5.78851544062,
        21785.4465936]
      - [0.91697109459, 1.01773842744, 0.022351975452, 1.01773048599, 1.00334060965, 5.64198836816, 20724.134879]
      - [0.900450148425, 0.808912401143, 0.000524958754975, 0.952438230744, 0.982468297136, 5.44527256194,
        21166.8511779]
      - [1.11781431556, 1.14136473683, 0.0137853405779, 0.989289606453, 1.0294540869, 5.47572189398, 20811.0042213]
      - [1.10941923989, 1.20255559353, -0.0164004372269, 0.994982675309, 1.01589744718, 5.77850157813,
        20236.022788]
      - [1.10630804359, 1.28511673096, 0.0264199001867, 1.01471326283, 1.01576280618, 5.69525539597, 21590.3881271]
      - [1.04134196586, 0.752376211303, -0.00541548463879, 0.963571630159, 0.996218379159, 5.51100410627,
        21850.6067569]
      - [1.12139065082, 1.27091562055, -0.0172028931131, 0.969892605545, 0.994948952374, 5.64257894671,
        21756.9523199]
      - [1.05916736278, 1.05841055833, 0.00412017405689, 0.991420343502, 0.985988484207, 5.43323639093,
        20683.6156966]
      - [0.913664158349, 0.828880826965, 0.0133535244048, 0.977439247645, 1.00802404518, 5.59017228056,
        20544.7861259]
      - [0.883190842158, 1.03136483712, 0.0190644287503, 0.959653560899, 1.01780574985, 5.4321374097,
        21716.5460572]
      - [0.867298403759, 1.1217008428, -0.0110834572568, 0.968944659259, 1.0224641797, 5.4874278501, 21317.9097958]
      - [1.03333123785, 1.24311973166, 0.0178826982411, 1.03216444259, 1.00127669753, 5.74667568674, 20442.0836381]
      - [0.992090206341, 1.15701210466, -0.0106286610827, 1.00273319935, 0.995037733334, 5.71261597606,
        20104.363213]
      - [1.08586105963, 0.946906753953, 0.0244136391058, 0.950598439734, 1.02147446156, 5.47485203843,
        20238.562927]
      - [1.06664298671, 1.20882161758, 0.0018408671196, 1.02467196732, 0.996170318557, 5.50819890834,
        20145.732335]
      - [1.04456531641, 0.839393356643, 0.0170601831803, 0.995564711016, 0.975478060736, 5.54105204696,
        20057.2535946]
      - [1.08801063194, 0.823366125802, -0.0171620879632, 1.03405670056, 0.979129166442, 5.58201558235,
        21588.3781269]
      - [0.94855773785, 0.842999901167, 0.0185680723978, 1.0495593375, 1.01916906899, 5.51164754791, 21529.3971296]
      - [1.10927591769, 1.20544486117, 0.0278695002358, 1.0005877935, 1.02181438965, 5.70263947278, 20204.1935115]
      - [1.07490932045, 1.13883463242, -0.0270008325757, 1.00293583935, 0.987507495151, 5.57567438691,
        20033.3956274]
      - [1.04804169504, 0.950843363548, 0.0292716955202, 1.00451520491, 1.02552776263, 5.76924401222,
        21380.4195066]
      - [0.90416561855, 0.788982161995, 0.0166171165235, 1.02944224612, 0.987969123936, 5.42522609323,
        21026.9812336]
      - [0.926572091727, 0.913897111177, -0.00681276969509, 0.972058565279, 1.0021399144, 5.68772275816,
        21470.6480648]
      - [1.05925720889, 0.870390625855, -0.0191898842981, 1.03845445646, 1.01273364363, 5.52323114533,
        21894.0153765]
      - [0.916911793821, 0.833104471426, -0.00102372086547, 1.04366179466, 1.01641055653, 5.47166778263,
        21186.1653238]
      - [0.981673669274, 1.26031135394, -0.00681239153847, 0.983091945229, 0.992101218262, 5.79868154625,
        20647.3573966]
      - [1.0486884258, 0.830202906177, 0.0170068546639, 0.987718924179, 1.00451496443, 5.75042928453,
        21227.7684955]
      - [0.922150033172, 1.19952249483, -0.0122943042412, 0.967997082064, 0.975366005807, 5.65409998665,
        20892.9165291]
      - [0.923953977893, 0.798263659831, 0.00768630473591, 0.970929304835, 1.02439835699, 5.40104605164,
        20436.1212333]
      - [1.05995321242, 0.918804645908, 0.0195319117624, 1.00750246308, 0.98778600018, 5.46740529929,
        20092.8706367]
      - [1.09856743177, 0.865682964182, -0.0069884940395, 0.970253459663, 1.0169758441, 5.69046570823,
        20246.2383301]
      - [1.03692443702, 1.19672163794, -0.022386060914, 0.977465032451, 0.974174294884, 5.66622657561,
        20986.2749755]
      - [1.08583552883, 1.29291232213, -0.00382360327979, 1.04589056556, 0.977394889426, 5.62559834897,
        20072.3589511]
      - [0.960556321139, 0.946257470151, 0.0210269050518, 0.983966778458, 0.98297568816, 5.61623528779,
        21911.6327555]
      - [0.944944266694, 1.18084855321, -0.0268313292566, 1.00375505874, 1.0017335408, 5.59469346529,
        20272.3603531]
      - [1.06656450042, 0.733137771627, 0.0264571430033, 0.950002915402, 1.00076469177, 5.42024067189,
        20709.2202776]
      - [1.0377918619, 0.765146591577, -0.0260159358548, 0.993077866444, 1.02001904456, 5.7982144566,
        21266.2227364]
      - [0.979457762203, 1.25799168855, -0.00627077276163, 0.984114131377, 0.977966007835, 5.73628088791,
        20595.7689738]
      - [0.903727795716, 0.923990468427, 0.0200282934216, 0.961162410286, 1.00457722307, 5.4492603638,
        21582.4234829]
      - [1.01447607518, 1.06536174135, 0.00700829160603, 1.04166383084, 1.02870022232, 5.69685744835,
        20783.0853336]
      - [1.04118473402, 0.849231985839, -0.00881203755954, 1.04217987222, 0.994525458545, 5.61078317003,
        20431.5567765]
      - [0.895819460392, 1.23562830856, -0.028778066072, 1.02143981498, 1.02462968678, 5.69667327767,
        21417.1239552]
      - [0.909650679277, 0.954967607159, 0.00647689574599, 0.997101649485, 1.02062705241, 5.55746543513,
        20764.9294951]
      - [0.874613576878, 0.979641917667, 0.0255410878952, 0.969174705572, 0.996440618427, 5.49397858087,
        21827.1089191]
      - [0.939918613813, 0.93821234747, -0.0283800655264, 1.01531556741, 1.02864954313, 5.68876701258,
        20247.0125856]
      - [0.870966221723, 1.04835821517, -0.00128837742909, 1.04187469119, 0.984635338724, 5.7767630919,
        21727.7576193]
      - [0.890259437212, 0.85347225817, 0.0115176861249, 1.03813459161, 1.02031626777, 5.528345196, 21492.7973016]
      - [0.910815558488, 0.880610750366, -0.0213836271093, 1.03642867047, 1.01728214137, 5.65439830134,
        20863.7505993]
      - [1.07660720489, 0.977695692972, -0.00942569428409, 0.981020221015, 1.00215610444, 5.50013186826,
        21921.2101585]
      - [0.885344295737, 0.986561205399, -0.0271042097608, 0.954147409, 0.982957246585, 5.429227956, 20399.557779]
      - [0.979440040369, 0.939472809787, -0.0255591388678, 1.02642662417, 0.990489728677, 5.46701622146,
        20489.4430244]
      - [0.930038662964, 0.993768574842, -6.57204979186e-05, 0.951288493572, 0.976648864678, 5.71481679495,
        21920.4876449]
      - [1.06579032083, 1.10664905488, -0.0105062762242, 0.954244587848, 0.97856720673, 5.53969139998,
        21647.3342472]
      - [0.968339615313, 1.0864784868, 0.0246150102492, 1.0181960011, 0.987264538087, 5.41832311382, 20648.9643144]
      - [0.991531593659, 0.759622634774, 0.0185862047024, 0.99397411843, 0.97649811897, 5.43889673946,
        20119.0196846]
      - [1.06745649262, 0.712623557248, 0.00644919153301, 1.03559531859, 1.00625162584, 5.46301295048,
        20059.513123]
      - [1.07991402637, 1.03745163794, -0.00759143465558, 0.996812750368, 1.01986738239, 5.49704469405,
        20226.6536575]
      - [1.00686315726, 1.08572092509, 0.0174607550303, 1.01962016585, 1.01064758926, 5.70120603702, 20089.165485]
      - [0.923078227775, 1.11524688076, -0.0221074853917, 0.980539096803, 0.998302473509, 5.79539283306,
        21689.899098]
      - [1.0822022274, 1.07875063614, 0.0220259518174, 0.954194852519, 0.982363640541, 5.47369578061,
        21930.1671636]
      - [0.893378015872, 0.757140292549, 0.0142123836222, 0.976593867022, 0.976456952567, 5.78614355296,
        20735.5686663]
      - [1.05631296587, 0.708432668558, -0.00631255056163, 0.973986671481, 0.991241647635, 5.54542742035,
        21221.902829]
      - [1.11388290207, 1.08596189422, -0.0264136791628, 0.996336850461, 1.01924809703, 5.78194458873,
        20732.030469]
      - [0.851974998799, 0.979585144536, 0.0149831857362, 0.953419302888, 0.990621020641, 5.47739091456,
        21722.403062]
      - [0.921869222673, 1.03984553839, -0.00456578334337, 1.0349356377, 0.985563577151, 5.60138622438,
        21708.0484661]
      - [1.10565761974, 0.767614133351, 0.0142595634688, 1.01497655325, 1.00546199044, 5.48351126879,
        20930.2024341]
      - [1.12860417039, 1.27445772449, -0.00783664736399, 0.958125968394, 1.00261933924, 5.6406430249,
        21509.8176564]
      - [0.854194820501, 1.26160308015, -0.01776454827, 0.997622361176, 0.992235445028, 5.4717120123,
        20091.9396413]
      - [0.954786486017, 1.08657002372, 0.0063014803326, 1.00034613183, 1.00878716496, 5.77749010859,
        21807.0157438]
      - [1.04872258909, 1.25838329977, 0.0163397717978, 0.975453088327, 0.979613550161, 5.55045948723,
        21463.1372464]
      - [0.968397206685, 1.16159186393, 0.0283544447075, 0.986168115898, 0.993877461592, 5.45404855583,
        20706.9570538]
      - [1.02818876054, 1.26187570537, 0.0270867667397, 0.969945652336, 0.986644833241, 5.51912882196,
        21270.0657068]
      - [1.12292371618, 0.831733183046, -0.00442893625086, 1.027643123, 1.00700708959, 5.40669403797,
        20708.3872789]
      - [1.14555888365, 1.04093037108, 0.0259682698985, 1.00710620738, 0.980031138543, 5.52124044095,
        20999.1405386]
      - [1.03017996363, 0.998615366796, 0.0058762643445, 0.992670648852, 0.993311717594, 5.51546231608,
        20514.8148239]
      - [1.09868372201, 0.764502080754, -0.0129048141714, 1.01631121087, 0.970921371511, 5.55000192626,
        20413.7827487]
      - [1.09076988771, 1.198586823, 0.0204176926694, 1.04677771141, 0.97323089528, 5.71171081355, 20645.0835933]
      - [1.06241330079, 0.790415769038, -0.0143831082112, 0.974077351601, 0.985836672921, 5.77732421114,
        20909.4035222]
      - [0.960694336692, 0.860512697496, 0.00194956357708, 0.958206316439, 1.02668344382, 5.52247576294,
        21689.7795662]
      - [1.11485640461, 1.28278061996, -0.00623833042035, 1.01292306992, 0.971473658328, 5.48382900834,
        20686.4746405]
      - [0.99217600207, 1.25865961523, 0.000591680529544, 1.00479265749, 1.02595731436, 5.63918346086,
        21730.0398442]
      - [0.976168237055, 0.964628272998, 0.0132909493979, 0.954992145371, 0.995027980442, 5.72533651531,
        21272.1999658]
      - [0.900491527736, 0.79106531574, -0.0299224132661, 0.995613727612, 1.00097738239, 5.59758376274,
        20405.7982205]
      - [0.977867322828, 1.1923692252, -0.0241796268796, 0.95783168924, 1.00572101734, 5.52360104513,
        21747.6627917]
      - [0.94186727337, 0.90957998807, -0.00668128776996, 0.991734420072, 1.00162310807, 5.49310547104,
        21428.5544191]
      - [1.00460549457, 0.955094115996, 0.0250272741163, 1.02966877452, 1.02254841573, 5.76672945126,
        21309.3850964]
      - [1.05933797811, 1.11691288264, 0.0094174203555, 0.958121539085, 0.973004199936, 5.52495499009,
        20316.8265011]
      - [1.05610432112, 0.968571856781, 0.00124962326103, 1.01043116156, 0.985001802818, 5.58184242402,
        21133.7685862]
      - [1.05706570512, 1.06763759348, -0.0109531285072, 0.995887040746, 1.02965574537, 5.74313599429,
        20432.5928419]
      - [1.00283644548, 0.810684501716, -0.0155213518825, 0.996959962244, 1.00146251385, 5.40233885126,
        20302.0502407]
      - [0.880427523357, 0.773026723079, 0.0111374191856, 1.00390716164, 0.974826937743, 5.73976989977,
        21760.1939868]
      - [1.01322853966, 0.929426355751, 0.00601680558127, 0.973221147558, 0.988708766027, 5.40079613152,
        20832.1899871]
      - [0.856724515835, 0.855660256264, 0.00654639267328, 0.982490095778, 0.9842316879, 5.60888526445,
        20410.5090041]
      - [1.09256353328, 1.25498603059, -0.0143061284848, 1.04163382413, 0.99874925755, 5.76637101765,
        20898.6423897]
      - [0.903765856954, 1.29212852956, -0.0229940173998, 0.974234057451, 1.01652169202, 5.49752202569,
        21857.4287]
      - [1.13963876977, 0.725155431562, -0.0272259876626, 0.983602193943, 0.971894194793, 5.49109144371,
        20938.1105215]
      - [0.922666439731, 1.29389801175, 0.00902299971326, 1.00411429431, 1.02662421193, 5.6081963484,
        21739.5533269]
      - [1.0709731867, 0.983600265999, 0.00961978072747, 0.952350228689, 1.02545646591, 5.51883056593,
        21406.1213491]
      - [1.07122283119, 1.11878055945, -0.00145568013314, 0.954642525809, 1.00406979481, 5.41180698267,
        21773.5182989]
      - [0.902033358457, 1.25294617625, 0.027504495857, 0.960513838294, 1.01802654242, 5.58262527826,
        21269.9771444]
      - [1.10014678227, 1.14043499599, -0.0185819008085, 0.965731199516, 0.990552866789, 5.4267347139,
        21623.0092176]
      - [0.926568402617, 0.868101146257, 0.00197442703138, 1.03717732276, 1.02787489271, 5.40131774102,
        20045.9031796]
      - [1.1008786903, 1.06776687689, 0.0239112604602, 0.997903760851, 1.01250883049, 5.67446181683, 21840.0414315]
      - [0.851416204399, 1.0998155918, -0.0181261467319, 1.00911270924, 0.98346637196, 5.5176210424, 21611.6088224]
      - [1.06600510545, 0.709876993148, 0.0150514373641, 1.04027731736, 1.00093192683, 5.76505701415,
        21970.9929672]
      - [1.03760908803, 0.881335514756, 0.0068454895344, 1.0212689365, 0.976703205047, 5.78977339825,
        20756.5594592]
      - [1.13362894902, 0.728578671638, -0.0111752723071, 0.998011957177, 1.01268194771, 5.66004102443,
        21257.8044745]
      - [0.863471362926, 1.09773349472, -0.0098403808, 0.962863242374, 0.982995127624, 5.63829701251,
        21973.8540237]
      - [0.948272555468, 0.993197637644, -0.0192568218382, 1.04371938644, 0.985972352546, 5.67016231999,
        21185.1620523]
      - [1.00975225229, 0.737405958055, -0.00939555945373, 0.980651918566, 1.00815953527, 5.59612314454,
        21210.3799844]
      - [1.09171965632, 0.875847050502, -0.014076185548, 0.952964421187, 0.99828242695, 5.727937778, 21781.5477659]
      - [0.995571459673, 0.870912867231, 0.00594089655591, 0.950769995863, 1.00308899682, 5.6109126135,
        20662.0668411]
      - [0.877601561435, 1.02640590118, 0.0105442128573, 1.02511055359, 0.999238242613, 5.45152756366,
        20996.5996898]
      - [0.882284171485, 0.716503495572, 0.01354970951, 0.982187782828, 1.00309063324, 5.41174653911,
        20837.7141498]
      - [0.880998071861, 0.858305312201, 0.0246936442692, 1.04671700117, 1.02026418772, 5.70243112473,
        21928.4269128]
      - [1.09648656634, 0.787670764249, -0.0234360048567, 0.960151256297, 0.978034107149, 5.70180483386,
        21060.6227579]
      - [0.882345206678, 0.826333667558, -0.015460021889, 0.952257593708, 0.992379144997, 5.70384683963,
        20838.3740285]
      - [0.98525102512, 0.796796811057, -0.00599145501684, 0.983651933987, 1.00127592451, 5.53797846333,
        21429.5926881]
      - [0.993926902245, 0.820076199425, 0.000136578441725, 0.969498785016, 0.991832300523, 5.54888974473,
        20680.5274456]
      - [1.10910615541, 0.946679549869, 0.0198168332873, 1.0243180487, 0.990800884028, 5.51348218966,
        20875.6875392]
      - [0.90157049442, 0.942774540658, -0.0136653390723, 1.01122828904, 0.97757960737, 5.61734320495,
        20830.0129747]
      - [1.02577230584, 1.25443728657, -0.0277361986891, 1.02836287049, 0.97830041815, 5.59613908551,
        20763.7961597]
      - [0.941440291982, 1.05468030233, 0.010767313007, 1.01961955493, 1.02173553939, 5.54335915699, 21998.5278011]
      - [0.880968638338, 1.11664167312, -0.0102676092586, 0.962226861999, 1.0174810227, 5.76856291417,
        20028.5604975]
      - [1.12139190532, 1.09587230313, -0.00928016469131, 0.9518727113, 0.989819543207, 5.59284592733,
        20884.5623404]
      - [1.08838642629, 0.707352239267, -0.0157981196526, 0.983334286545, 1.02566900102, 5.63264461642,
        20250.7225922]
      - [0.954691414764, 0.987984334216, -0.0179700124672, 0.999465508793, 0.985331781712, 5.44204243393,
        20514.5014829]
      - [0.948602472463, 1.00562555011, -0.00983962984889, 1.03580251118, 0.988566503591, 5.74493602103,
        20219.7942901]
      - [0.946649275385, 0.928567523163, 0.0155596767519, 1.02851223534, 0.978219353765, 5.71825302611,
        21739.4408632]
      - [1.01063117061, 1.0189727829, 0.00550010534255, 0.98849249584, 0.983397893966, 5.7982337446, 21847.4277538]
      - [1.0476078856, 1.08515925357, 0.0232026728995, 1.03477451159, 0.988193941851, 5.69285849505, 20812.5403938]
      - [1.13951027845, 1.16445308468, 0.026483346235, 1.03157420425, 0.977229886695, 5.53469652703, 20250.8908334]
      - [1.13778917592, 0.83515977955, 0.000317923977055, 0.962799333673, 1.0079902621, 5.68583007309,
        20464.6845329]
      - [1.00856873739, 1.02042148373, 0.000209336370472, 1.03706997455, 1.02569188771, 5.59167219643,
        20272.515855]
      - [1.07294061677, 0.869472596866, -0.0170043324951, 1.03313348919, 0.99197135335, 5.55541496902,
        20036.3491406]
      - [1.00285285103, 0.868484232131, -0.0129065003131, 0.997457501601, 0.970123414462, 5.70210025755,
        21446.9609055]
      - [1.1150036526, 0.79484576034, 0.0070754454876, 1.00548207348, 0.974602367512, 5.78773994246, 20067.4448772]
      - [0.900715624983, 1.27175165129, -0.0173980774871, 1.00957743971, 0.977549783568, 5.77442736136,
        20795.6408419]
      - [1.09404293782, 0.978558167599, -0.0154666139529, 0.995491926723, 1.02273138546, 5.61285982148,
        20677.8731006]
      - [0.88984902208, 0.91493905364, -0.0281694048407, 0.979496032913, 0.987724092314, 5.76997539098,
        20208.4295953]
      - [0.994667887692, 1.0344743877, -0.0127328635372, 1.00187677376, 0.999434509819, 5.75217172694,
        21367.5982964]
      - [0.860147476707, 1.05745886525, 0.0114823280935, 0.969050413039, 1.00244773198, 5.56072165472,
        20293.9600454]
      - [0.922701712867, 1.08182289753, 0.00651684572425, 0.966648162114, 1.02801885254, 5.63204125494,
        20394.4506512]
      - [1.11355218934, 1.18282935238, -0.0271816311222, 0.953910869871, 0.992682129322, 5.44580243429,
        21523.8033295]
      - [1.13660302423, 1.2055196682, -0.0124532352485, 0.96096456454, 1.00188343327, 5.53094928769, 21999.7875667]
      - [0.943090619523, 0.929387447761, 0.000285106987391, 1.01048775121, 0.982040916067, 5.46173504344,
        21386.6633188]
      - [1.02272877292, 0.885580207263, -0.0158439271504, 1.0081879046, 1.01654060069, 5.42533648716,
        20579.3119266]
      - [1.00996143872, 0.955446944735, -0.00364049431725, 1.03057735645, 0.994186373536, 5.62701294387,
        20099.0257327]
      - [1.14380321941, 0.71823466708, 0.0209380926591, 1.00346268972, 1.01406826399, 5.61092387961, 20542.5005992]
      - [1.13721945281, 0.783391060101, 0.0296759192478, 0.983811805764, 1.00954684675, 5.65712331177,
        20806.1774289]
      - [1.02964167917, 1.1536460976, 0.0178857045786, 1.04728010968, 1.00802830666, 5.65612438702, 21087.6333177]
      - [1.14811607769, 0.855904743292, 0.012232268103, 0.99231195576, 0.981165409356, 5.55485652843,
        21246.0104085]
      - [1.01361479992, 1.27122530251, -0.0102004518754, 0.968729233905, 0.982140669937, 5.702914236,
        20972.9210293]
      - [0.865194383651, 0.777569350058, -0.014433842177, 0.964225977265, 0.993645426051, 5.45185951795,
        21644.6744664]
      - [0.972627777786, 1.24945410393, -0.0226713694574, 1.00385789491, 0.996032762499, 5.63157098205,
        20430.4707265]
      - [0.997784788309, 1.13257272743, 0.0265989714445, 1.02302453005, 0.985762580368, 5.48930346813,
        20876.3073969]
      - [1.11099302506, 1.15541078649, 0.00763225045894, 1.01672334667, 0.98781502787, 5.52817576305,
        21513.5746078]
      - [1.11929854306, 0.999855033153, -0.00552155016447, 1.02555818365, 1.00988299938, 5.49593668236,
        20911.0241878]
      - [0.886927977821, 1.07326303088, 0.00560818663952, 0.958128886009, 0.972337769193, 5.51802439071,
        20242.1558849]
      - [0.890829228905, 1.12890680271, 0.0173881538337, 1.01075420405, 0.970417700917, 5.78663831781,
        21144.6564038]
      - [0.992999521229, 0.700972515787, 0.00567410708066, 0.973110716275, 0.986465220222, 5.62831211674,
        21558.4992685]
      - [1.03622774121, 0.750426683549, 0.0271244404857, 1.0335362044, 1.00397057136, 5.47842418465, 20267.212164]
      - [1.06932118444, 0.723184590629, 0.0206155700297, 0.979851386579, 1.01619001735, 5.4006342573,
        21538.042145]
      - [1.02296524679, 1.21821223174, 0.0153455060557, 0.974245106906, 1.02103235542, 5.79271540151,
        20050.6091151]
      - [0.932168657093, 0.781239355787, -0.0238379383715, 1.018488878, 0.988657583479, 5.69530167871,
        20821.9058133]
      - [0.982217551312, 0.946979149593, -0.0147895304185, 1.01724002508, 0.986796278291, 5.49726099515,
        20732.2216935]
      - [1.10410782097, 1.25274494558, 0.024612344848, 0.958075371015, 0.996672362167, 5.5328858312, 21586.4982851]
      - [1.13083540307, 0.990640564209, -0.0146761433806, 1.04816849876, 0.984048168754, 5.77715854387,
        21483.2596138]
      - [0.939035990194, 1.24719139089, -0.00478164455861, 0.994090542924, 0.97157891257, 5.57392427609,
        20935.1507741]
      - [1.02655822959, 0.912113282638, -0.0156310955339, 1.02709646012, 0.979756456337, 5.6267280564,
        20317.0390831]
      - [0.884338429488, 0.725933259637, 0.0256728959696, 0.977715148693, 1.01497071083, 5.48153427504,
        20999.2410144]
      - [1.14918011433, 0.865114592344, -0.0175767212909, 0.96996225477, 0.986366491873, 5.79499882714,
        20184.9165847]
      - [1.13139053988, 1.00634198894, -0.016684721872, 0.955424763301, 0.973163482372, 5.45224613858,
        20357.3895473]
      - [1.03032223362, 0.959868108899, -0.0271711276382, 1.04153084227, 0.985819663527, 5.56554424995,
        21560.0550368]
      - [0.991247799558, 0.945858282893, 0.0203166794416, 0.952000698071, 1.02746921644, 5.56996898484,
        21265.7965306]
      - [1.03928732647, 0.99549086942, 0.00910198284873, 1.02162116304, 0.997256274049, 5.77934086654,
        20313.9674387]
      - [0.861778107353, 0.855777509663, -0.0134762229272, 1.03655500202, 0.984270207247, 5.45161059904,
        20867.9434009]
      - [0.955396377908, 1.20184053609, 0.00963285593065, 0.990475485307, 0.996953631549, 5.5343437135,
        20989.1705647]
      - [1.11993343044, 1.26295819145, -0.00827624525575, 0.956285801639, 1.00591982955, 5.58178341122,
        20691.9035754]
      - [1.00748028522, 0.778240806405, 0.012078445039, 1.04349557426, 1.01062743786, 5.63783066659, 21341.2168294]
      - [1.13856256753, 0.806715378564, 0.0239962313925, 0.97230585648, 1.00124974543, 5.77106077597,
        20876.1422087]
      - [0.967067317183, 0.914473884106, 0.00779093993882, 0.967665284001, 1.02267279977, 5.60312179351,
        20557.1549676]
      - [1.12699847326, 1.1783960411, -0.00050063690481, 1.01936547701, 1.02773164331, 5.61708048276,
        21305.424096]
      - [1.08582096673, 1.12112780813, -0.0221749195377, 0.961539792773, 1.02535642312, 5.71134847183,
        21418.8851853]
      - [0.879919786427, 0.907080978333, 0.0235989807522, 1.04747266283, 0.982616730114, 5.54024832392,
        20733.2989481]
      - [0.90823660978, 0.850531630074, -0.0205722709549, 0.993357557822, 0.977304572575, 5.69562739534,
        21933.5872923]
      - [0.987876484827, 1.02389101321, 0.0263619652196, 1.01231981159, 0.984498532969, 5.52621917305,
        21010.4952778]
      - [0.92121652253, 1.20788512769, 0.00523835918453, 1.01899509593, 1.01109540456, 5.46166969283,
        20243.950258]
      - [0.974208703597, 1.24802271251, -0.00126153704346, 0.968230108577, 0.985597406562, 5.67177797403,
        20737.2666509]
      - [0.869578037531, 0.94010601951, -0.000558023085724, 1.02977983631, 0.986778596898, 5.76705907679,
        20747.083211]
      - [1.11058020761, 1.08687133264, -0.0194280547699, 1.03697826574, 0.990717392945, 5.69525674769,
        21863.5633269]
      - [1.00391949576, 0.830579534378, 0.0241010452313, 1.04745306714, 0.979529240945, 5.45642860963,
        20312.163543]
      - [0.871752191004, 0.780495149454, 0.0241957069072, 1.00623521729, 0.981241793885, 5.49264156484,
        21837.8420156]
      - [1.00637816409, 0.778192798035, 0.0294253588138, 0.987094206542, 0.997173940256, 5.45913966735,
        21453.7003954]
      - [1.006725806, 1.26046537011, 0.0141018250997, 1.00749109071, 1.00202299151, 5.72956893869, 21233.430391]
      - [1.10612156122, 1.03220208019, 0.0140375277328, 0.953772699944, 1.0171582021, 5.5316927352, 21294.026465]
      - [0.895224809383, 0.785723463157, -0.025486345545, 1.00583899392, 0.993876063806, 5.43209589867,
        21286.716584]
      - [1.01766138612, 0.875233212096, -0.0219270218643, 1.00881370041, 1.00153224317, 5.79009186063,
        21081.4041248]
      - [1.06138949276, 1.21440530574, -0.0247922699264, 1.0170018722, 0.9772419594, 5.5879068899, 21906.9783459]
      - [1.03232969111, 1.06444959196, -0.0133481756411, 1.01131988925, 1.00196206975, 5.62965064496,
        21052.6864435]
      - [0.931602923175, 0.997796589777, -0.0259595664453, 0.96580300358, 1.00182516083, 5.67513260386,
        20754.088786]
      - [0.969415096333, 1.19306848662, -0.0187430524941, 1.01913446343, 0.977618839612, 5.72495855796,
        21524.7608354]
      - [1.03353244716, 0.896863235397, -0.00773561620169, 0.965615732402, 0.989924239908, 5.51040406079,
        21581.3832658]
      - [1.09756270161, 1.14782361823, 0.0278659677104, 0.998248831309, 0.977182768937, 5.53977255604,
        20445.7797504]
      - [1.01806357349, 1.2930837438, -0.0211335671223, 0.953848076658, 1.02618934892, 5.62970659049,
        21237.3616328]
      - [1.14801010384, 0.860350493455, 0.0147491742673, 0.996645285047, 0.971817935895, 5.43823943095,
        21856.8823938]
      - [0.994581774734, 1.06089249445, 0.0202516520488, 0.983627387641, 1.01695859044, 5.51369109149,
        20324.9862745]
      - [0.915655253183, 0.727465294403, 0.0172585542411, 0.991680674131, 0.989706305878, 5.53498842116,
        20758.8380369]
      - [1.07598166844, 1.21158089362, -0.0103605781411, 1.03181956399, 0.971548830281, 5.47951172058,
        20000.4772721]
      - [0.944442408448, 0.913770726026, -0.0206980173803, 0.999095480707, 0.999721987193, 5.75012147746,
        20609.6761589]
      - [0.953670322693, 1.29688161307, -0.0152562986101, 0.986488102469, 0.989312643625, 5.41581871518,
        20910.8729121]
      - [1.05706171227, 1.12708261947, -0.002985383646, 1.00522619791, 1.01284649131, 5.77957439144, 21748.9703461]
      - [0.868236541116, 1.19964629708, 0.00787006923245, 0.960726752367, 0.972387885631, 5.69930493137,
        21537.1377457]
      - [0.935380007159, 0.890978636296, 0.0208989722001, 1.04104424205, 1.02865606623, 5.6440124728,
        20046.4207596]
      - [0.934830951715, 1.26605406804, 0.00956593333563, 1.00663693066, 0.978820824853, 5.50458008009,
        21620.1104437]
      - [0.981525031098, 1.19100948518, -0.0272908130558, 1.03201038058, 0.972021726209, 5.66146129111,
        21593.5842491]
      - [1.07316669584, 0.802033133886, -0.000733357084378, 0.961875274051, 1.02523285465, 5.63211563376,
        20643.8092307]
      - [1.03561743454, 1.16542784428, 0.00647275106754, 1.0040929933, 0.983222473163, 5.41843256841,
        20026.7780341]
      - [1.08712583746, 1.12958624586, 0.00871786830794, 0.997332364843, 1.00803711433, 5.78283237065,
        20603.8095012]
      - [0.877103701277, 1.03722699281, 0.0251988850688, 1.02305064885, 0.995636958757, 5.48632957501,
        21699.5198964]
      - [1.0142675402, 0.722480971475, 0.00701535673539, 1.00733928587, 1.02698959132, 5.54187495593,
        20806.3274169]
      - [0.973359926723, 0.930106366245, -0.00781508788826, 1.04231306602, 0.978246702367, 5.53034607023,
        21652.9010657]
      - [1.07094590374, 0.776285445435, 0.00462900314409, 1.04887518328, 0.979750930019, 5.5799119436,
        20757.7805803]
      - [1.14397322234, 0.83470432118, -0.0167307928221, 0.976022162239, 0.996539915092, 5.40115058493,
        20370.8695031]
      - [1.07488827059, 0.7228386768, -0.00675776280238, 0.980016469284, 1.02704644795, 5.56509167627,
        20749.5464898]
      - [0.895284915773, 1.09680837659, 0.0299075941942, 1.03628173382, 0.999683899888, 5.60512725235,
        21604.0686693]
      - [0.890694335146, 1.23785194818, -0.0268264454559, 0.982134649022, 1.0194429064, 5.55553731498,
        20626.7184199]
      - [0.876139217884, 1.14756094819, 0.0128296217793, 1.0137474263, 1.00663973915, 5.62996489072, 21556.053066]
      - [0.988892413824, 0.896003297868, -0.0234789967545, 1.03402885062, 0.992838094675, 5.41788016577,
        21782.8133347]
      - [1.10330250525, 0.752321287488, -0.000962171614583, 0.994552583446, 1.00303915242, 5.78177328813,
        20226.7275454]
      - [0.865754399205, 1.10872591138, -0.00650541511771, 1.04581025739, 0.98268959165, 5.78154149024,
        20718.079226]
      - [0.912503530372, 1.03327739237, -0.00623948459581, 1.02025133929, 1.00078785126, 5.50893965019,
        21934.8047722]
      - [0.875154933457, 0.79527854326, 0.0154812060066, 1.00237989939, 1.01369998456, 5.738822108, 21806.534459]
      - [1.0364637978, 0.935248441708, 0.0233128285442, 0.978931439396, 1.00240341555, 5.78206765679,
        20440.9791219]
      - [1.08683085706, 1.24051670945, -0.0270654279774, 0.97807469043, 0.982107304941, 5.6372097149,
        20842.5178265]
      - [1.08307062152, 0.972784949268, -0.0169387670647, 0.959096326761, 1.00887659842, 5.76146773424,
        20166.6692611]
      - [0.874691976575, 1.28913768253, -0.00696557216543, 0.983870825146, 0.982111923723, 5.45559723129,
        21219.0242308]
      - [1.03692730869, 1.13257630789, 0.00260311922387, 1.01640611183, 0.973411540647, 5.48201214529,
        21416.5598182]
      - [0.966253637145, 0.904478517008, 0.0124888279637, 1.01577559755, 0.990765656231, 5.61004877214,
        21806.4126681]
      - [0.877434271595, 1.17881953415, -0.00233903083469, 0.953450329305, 1.00716127451, 5.49088585072,
        21699.3363744]
      - [0.963990644916, 0.952230233464, 0.0287865699156, 1.04334834069, 1.00530447466, 5.44841833391,
        20787.559007]
      - [0.952918141739, 0.780259666831, -0.00328434648632, 1.03602666521, 1.00446511833, 5.6115101063,
        21439.0294558]
      - [0.987991184057, 0.922557355663, 0.0135209044889, 1.03610938225, 1.0071952304, 5.67170417944,
        20431.1554846]
      - [0.946630466806, 1.24968279638, 0.0190561884289, 0.954307151137, 0.997789242609, 5.68439641698,
        20339.210008]
      - [1.01270051467, 1.01997576439, 0.0203360620014, 0.959515076173, 1.0288344996, 5.50583719228, 21549.4346431]
      - [0.934492214605, 1.04855563986, 0.0108981778242, 0.992140570783, 0.997568658094, 5.64810461964,
        21772.8651416]
      - [0.866776629681, 1.12065816771, -0.0283613857524, 1.0050656737, 0.971755888124, 5.42248354758,
        20758.3387777]
      - [0.900386107419, 1.08036701527, 0.027310359268, 1.03107324505, 0.976442071429, 5.60829427267,
        20844.2539825]
      - [1.02610839341, 1.19750384875, 0.0196638981303, 0.972439465669, 1.02707963619, 5.49156832979,
        20566.8548912]
      - [0.933534385668, 1.14470004242, -0.0278234759863, 0.963031944526, 1.01079707153, 5.71234491682,
        21305.2348339]
      - [1.08465078916, 0.823806100225, 0.0125874289556, 0.976071161131, 1.02426825597, 5.61115735876,
        21541.170814]
      - [0.899739750988, 1.01570324409, -0.0103277968093, 0.971746131006, 0.985229553159, 5.75156407295,
        21054.6081697]
      - [0.891714989015, 0.838752427, 0.00144020020316, 1.03077994091, 0.976405032369, 5.56025856936,
        21476.3240099]
      - [1.07556356756, 1.00639856985, -0.0299446129674, 0.954748822437, 1.00134764443, 5.57018994544,
        20314.8173037]
      - [1.03765698746, 1.29013346361, -0.0223177880354, 1.0247491405, 1.00960354347, 5.67771425704, 21662.1843458]
      - [1.02694827397, 0.709890018974, 0.0288774047167, 1.02795732049, 0.975518622286, 5.46326780096,
        21970.9209947]
      - [0.96699364254, 1.2789698731, 0.0264971806443, 0.983708592445, 0.985747322119, 5.63129296139,
        21835.5326951]
      - [0.95369663101, 1.09194329565, 0.01910634749, 1.02233099433, 0.988876859913, 5.69540799293, 21015.8390733]
      - [0.916401247681, 1.10921737213, -0.0179071026009, 1.01466357862, 0.985534532163, 5.7411178879,
        20888.8656626]
      - [1.0828349555, 1.16475518356, -0.012679763593, 1.00901910418, 0.98714220877, 5.63411321277, 21527.4065097]
      - [0.951440306678, 1.13566527216, -0.0286896159725, 0.962707786366, 1.02402780118, 5.74075206784,
        21038.7859403]
      - [0.989533262836, 1.29748521127, -0.00805465948086, 1.03417803136, 1.01932442057, 5.77018717944,
        21845.2194546]
      - [0.854175783763, 0.999448728419, -0.0262348749181, 0.988411589972, 1.0197179595, 5.63846784887,
        20673.4673595]
      - [0.995842584713, 0.835860854659, 0.0234420417791, 1.03223971395, 1.0133533115, 5.6341553206, 21665.9229512]
      - [0.855886259684, 1.18414581926, 0.0203234363167, 0.956859271729, 1.02994934768, 5.7187947833,
        21935.4739849]
      - [1.11018847595, 1.14595784485, 0.0078390531434, 0.968608685717, 0.996754561409, 5.75592477487,
        20629.4539921]
      - [0.930274585941, 1.1547511561, -0.0271618720186, 1.0197221717, 0.989159386929, 5.47604355503,
        20771.3986729]
      - [0.976330924077, 0.890067387863, 0.00324550547067, 0.975274571197, 0.976015545595, 5.54360325527,
        20167.6244953]
      - [0.91057766643, 1.06138721152, -0.0125323548875, 0.952903157893, 0.991649255275, 5.75932943355,
        20322.7049111]
      - [0.903997007512, 1.07064954361, 0.0272587357696, 1.0216805976, 1.02175273463, 5.59211406463, 20946.9419745]
      - [1.06641804039, 0.978411015429, -0.0115541352163, 0.963742557034, 1.02248446973, 5.46057892069,
        20654.9631863]
      - [1.09178137414, 1.07842664831, -0.0266255511037, 1.0491240307, 1.02129427519, 5.5836965238, 20449.8459594]
      - [1.06581295285, 0.859104241199, 0.0224344576391, 0.97668502206, 0.9814035386, 5.40948423671, 20226.0629152]
      - [0.8814722314, 1.22639555435, 0.00946404732366, 0.960496969075, 1.02174466548, 5.43480659752,
        20280.6215144]
      - [0.955421390833, 0.768681298813, -0.0118547217746, 0.965271281473, 1.00625061186, 5.47776872648,
        21170.3721777]
      - [0.984795278728, 0.874264562901, 0.0199235726643, 1.01665047578, 0.988689715257, 5.68480735031,
        20794.4141114]
      - [0.946672850848, 0.762819536311, -0.00805953662383, 1.00324891145, 1.01796627459, 5.51005604482,
        21634.0679494]
      - [0.963984352493, 1.18233795808, 0.0266879892338, 0.961886318964, 0.970991825472, 5.50695636875,
        21349.8905703]
      - [1.11228672995, 1.10491835013, -0.00682306558493, 0.996194925933, 1.00819181607, 5.44217956659,
        20714.5844506]
      - [1.12237571437, 1.19478057295, -0.0114755866462, 1.03513647381, 1.01290057186, 5.63330779978,
        21942.8160215]
      - [1.05208821255, 0.968262316926, 0.020554238244, 0.976296736365, 0.972064966855, 5.62320102589,
        21134.7842915]
      - [1.10400700652, 0.983393398764, 0.0272750677221, 1.04140353679, 1.02820800998, 5.59613474495,
        21041.0918084]
      - [1.04733574321, 0.957800560941, -0.025750522868, 0.998814813852, 1.01499983518, 5.6208955072,
        21015.1688592]
      - [1.00263062668, 1.2046140431, 0.0154051305926, 0.997634732775, 0.994214637764, 5.45515077233,
        20732.6729286]
      - [0.905384705383, 1.23577207989, 0.0110593992815, 0.999816966069, 1.01160489026, 5.51030578899,
        20918.021352]
      - [1.1153024724, 0.928867716646, -0.0289599551261, 1.03044180843, 1.00560248227, 5.40835944045,
        20078.8443364]
      - [0.90230321422, 0.883789276638, -0.0204132698916, 0.979701520164, 1.02149983949, 5.53915028196,
        21864.3503]
      - [0.90838945904, 0.838084438602, 0.02086943409, 1.01510526731, 1.00863604519, 5.55727670294, 20082.9464257]
      - [0.948217024928, 0.937399058118, -0.0101322110994, 1.01207508062, 1.0010235111, 5.41497622917,
        20030.8582124]
      - [0.875850352224, 0.904694884177, -0.0281660105254, 1.0124882555, 1.00195575421, 5.67881276898,
        20808.0529159]
      - [1.0863581554, 1.27160358996, 0.000460816127989, 1.02367629753, 1.01266301974, 5.68178776199,
        21300.540175]
      - [0.90499923268, 1.24223510902, 0.0265355804485, 0.970210453333, 1.00881381861, 5.5398778229, 21443.6943354]
      - [1.07739983157, 1.00010002277, -0.0243431859635, 1.02941552889, 0.976983283662, 5.42639152445,
        21212.7494107]
      - [1.11548323831, 0.738833338057, -0.00663195876332, 1.00763632891, 0.974069748069, 5.68030156358,
        21386.7053178]
      - [1.03688792817, 1.22223946815, -0.0155188683587, 0.961574608827, 1.02650260567, 5.62069074682,
        20505.1763993]
      - [0.904236409917, 1.26525786918, 0.019482792692, 1.04138722789, 0.985376108164, 5.55363376946,
        21701.3893868]
      - [0.972739380598, 0.751896622915, 0.00704523814241, 1.00984472837, 0.998878763795, 5.44463263922,
        20470.8209791]
      - [1.1233876142, 1.07145011417, 0.00560207581181, 0.971222486123, 1.00321945747, 5.59327023385,
        21458.3929813]
      - [0.959000206682, 0.984032906749, -0.00264812666547, 0.98615576087, 1.01578396329, 5.53636708566,
        20677.6187944]
      - [1.13067798922, 1.25132541808, 0.00301902987607, 1.00087857099, 1.02394482772, 5.55814439762,
        21045.6951329]
      - [1.11860799659, 0.921441668989, -0.0297459785531, 1.00671186216, 0.993458831827, 5.79834357301,
        20565.1272265]
      - [1.03344211182, 1.04765055133, 0.0103498542913, 1.02789813808, 1.01255151142, 5.50758520023, 21126.8395044]
      - [0.925381476728, 0.772542634786, 0.01905561391, 0.99532271184, 1.02444479894, 5.4756933945, 20926.084995]
      - [0.997354662816, 1.22071825141, -0.00454846014206, 1.0128935692, 1.01280726955, 5.46215595639,
        20166.6394568]
      - [1.11920444218, 0.977835225387, -0.0247110893271, 0.960786804939, 1.02701689415, 5.78010867644,
        20578.3967683]
      - [1.13391099391, 1.18851534772, -0.0116361542191, 0.957338977124, 1.02796338434, 5.42464036323,
        21395.0948424]
      - [0.972903974628, 1.04887916607, -0.0105328306686, 1.04223167686, 1.00286136346, 5.64668617639,
        21435.7499683]
      - [1.13815884391, 0.798744931388, 0.0181905891447, 0.986598554083, 0.975698412866, 5.49635514877,
        21657.605607]
      - [1.08726023353, 0.906527712343, 0.0110834947686, 0.998348698179, 1.00696323035, 5.46892803964,
        21574.1442647]
      - [0.909562705194, 1.17187313871, -0.00788235272527, 1.00359382213, 1.01071055909, 5.6246195921,
        20726.7299587]
      - [1.01243537481, 0.71217737545, -0.0162868459271, 0.96630682131, 1.0111074925, 5.75023581277, 20726.4617909]
      - [0.985061854045, 0.845467852308, -0.00642562192409, 1.04175674488, 1.01336250763, 5.59308192769,
        20266.3786188]
      - [1.08622828372, 1.13894558881, -0.0192753492014, 1.03971620216, 0.977247749111, 5.76438116516,
        20024.0235893]
      - [0.885102286574, 0.96977234109, 0.0177586091077, 1.02844189215, 0.987063417079, 5.77843788499,
        21612.3435761]
      - [0.859926765994, 1.19867485481, -0.0118947386962, 1.04813575865, 1.01522352575, 5.51438959565,
        21758.044986]
      - [1.08437019366, 1.21427880276, 0.0148525424468, 1.04087583166, 0.983438998482, 5.59171882129,
        21218.7670864]
      - [0.896703809008, 0.71028769643, -0.0208390594889, 1.00019644734, 0.990674469155, 5.79764267293,
        21836.0466426]
      - [0.857182147207, 1.28190210018, -0.0269720649096, 0.979075908648, 0.990643819783, 5.77987824408,
        20500.21483]
      - [0.908762365809, 1.09575600979, 0.0141136297397, 1.0352942734, 0.995567883493, 5.4670694798, 20223.4841406]
      - [1.0834963212, 0.916398684991, -0.00369551648107, 0.955397941174, 1.00265749127, 5.41820683529,
        21440.0075088]
      - [1.09301963318, 0.876793931483, -0.0141080836136, 0.965718049614, 0.977868428655, 5.66641130197,
        21736.4415879]
      - [0.992468337509, 0.767515647739, 0.0238522785031, 0.974073856469, 1.0296850919, 5.49061105174,
        21297.475127]
      - [0.879916452303, 0.817965282104, -0.0114292077577, 0.963938438468, 1.0035063222, 5.69615695554,
        20151.5317208]
      - [0.906597971526, 1.03066607093, 0.00431939183993, 0.968174015429, 1.01283839366, 5.42453547163,
        21194.7513124]
      - [1.04027671301, 0.935841711735, 0.00673892856336, 1.03854838624, 0.982163743502, 5.48123506281,
        21967.0170384]
      - [1.10155827664, 1.1381023397, -0.00288856488711, 0.959007098727, 1.00990613224, 5.52180998087,
        20236.1893987]
      - [0.908747157872, 1.01399842753, -0.0166402721557, 0.989747170173, 1.00114440269, 5.59998361409,
        21358.3324311]
      - [1.0947184721, 1.14037979386, -0.0175368874331, 1.02290528189, 1.01313741198, 5.62331737628, 21945.6213427]
      - [0.877823202956, 1.040062738, 0.0220749324156, 1.01053580089, 0.9867897389, 5.63846810963, 20728.6376293]
      - [0.96996013394, 0.951453471066, -0.0202395189935, 0.984279646472, 1.00126498603, 5.59030313576,
        20537.0940295]
      - [0.901829964223, 1.040267959, -0.0161340257371, 1.03938539105, 0.973018788897, 5.74963727115,
        20749.5328977]
      - [0.972627180477, 1.2882779844, -0.0271627578064, 1.02000322966, 0.972357324128, 5.54989697461,
        21868.8874814]
      - [1.07519087366, 1.00188277761, 0.0031313998158, 1.02309314419, 0.991249541561, 5.59571674246,
        21468.4684387]
      - [0.948464484013, 0.83827352774, 0.0188745007286, 1.04212321569, 1.0047989926, 5.61451637492, 20284.2101914]
      - [1.14324379766, 1.02814491567, -0.0244586406551, 0.968713963699, 0.986837902829, 5.54336660634,
        21950.0491943]
      - [0.97755155498, 1.18682007626, -0.0213221245709, 1.04960881413, 0.977433104703, 5.65998087543,
        20104.2891674]
      - [1.08720990382, 0.931677386152, 0.00541325833896, 1.01254633783, 0.997712410253, 5.43377683761,
        21582.2506819]
      - [0.997484698779, 0.899932649386, 0.0298431124535, 1.00041192458, 1.01901586054, 5.51557716446,
        21698.1197774]
      - [1.05890033567, 0.980615004248, -0.00814323695539, 0.971190093657, 1.02537416636, 5.41678940733,
        21578.7250465]
      - [0.878201004752, 0.836447692789, -0.01906858414, 0.98698073404, 0.982303686646, 5.46853923325,
        21399.4456745]
      - [1.09553087524, 0.85463303115, 0.00629054254784, 0.981866704492, 0.975786566658, 5.49699664244,
        20479.2038669]
      - [0.891160527173, 1.18803379125, 0.0286848338761, 0.98135630272, 0.994472567437, 5.43010393784,
        21901.0554655]
      - [1.03365813121, 1.07877751315, -0.0242398315647, 0.975220186547, 1.00514593664, 5.62437915008,
        20801.505893]
      - [1.13590887103, 1.04932592694, -0.00575827446212, 1.0385732167, 0.994329472619, 5.73883319564,
        20906.0427936]
      - [0.909170751717, 1.0535177746, -0.00939943348388, 1.03910614204, 0.978964848054, 5.62631082325,
        20888.981398]
      - [1.05594024483, 1.16119256495, 0.00365595608962, 1.03925180615, 0.988358862604, 5.55577599737,
        21748.7767089]
      - [1.0062695679, 1.18325531453, 0.00949169330268, 0.992218596381, 1.0268111672, 5.65522613427, 21042.8178843]
      - [1.05731095433, 0.988072295949, 0.00361657829429, 1.0167456654, 1.02304023625, 5.42276487451,
        21787.196275]
      - [0.877585012566, 1.1599037409, -0.0214134569324, 1.02934507653, 1.02409269785, 5.51993511132,
        21915.6835099]
      - [1.00924799278, 1.20819160688, -0.00368733577141, 0.994832843172, 0.988049818187, 5.79332440856,
        20925.9126179]
      - [1.08415895425, 1.10563289082, 0.0213674540298, 0.981157623435, 1.02246407788, 5.69029593856,
        20126.0958514]
      - [1.13825880585, 0.995132115386, -0.00370714346039, 1.01692784617, 0.983601655404, 5.61384610252,
        20866.2919166]
      - [1.04534553609, 1.11796328349, 0.0273290667506, 1.03160181842, 1.0067498227, 5.7902178162, 21162.3203621]
      - [1.12654139455, 0.874791109296, 0.0195341353869, 1.02880006871, 0.97985052815, 5.54974744522,
        21137.5090513]
      - [0.894370452133, 1.13691621591, -0.0212672253152, 1.03848072214, 0.979787520596, 5.76491137901,
        21028.7997605]
      - [0.950911497342, 0.840380022254, 0.00463882835809, 1.01206720009, 0.990724422481, 5.54439968598,
        21234.5643408]
      - [0.865597670058, 1.17757117866, -0.0276536602194, 1.00434321058, 0.971604101071, 5.55146259553,
        20862.0773341]
      - [0.872045666124, 0.712367681082, -0.0121608382569, 0.987409082455, 1.02435678049, 5.48052457466,
        20581.0477066]
      - [1.01546382183, 1.14360739106, 0.0233000465363, 1.0335387145, 1.01153436879, 5.60730662021, 21422.2521793]
      - [0.873433995194, 0.849501488356, 0.0235910469634, 0.970025374772, 0.980395378033, 5.4947318108,
        20101.6457675]
      - [0.890398549092, 0.825831533683, -0.0180560107952, 1.00720578447, 0.987481640303, 5.51222730613,
        21760.6767881]
      - [1.04199013041, 0.706813888786, 0.0255193073098, 1.00938177769, 0.973344597445, 5.7896814941,
        20237.7228081]
      - [1.02765552996, 1.17697576518, 0.0269774884184, 1.0121975029, 1.00067347587, 5.6213422729, 21153.3616991]
      - [1.09376337167, 0.859779344196, 0.0118935478645, 1.04773954157, 1.00314516138, 5.46802426614,
        21249.0321154]
      - [0.864230051336, 0.878590678002, 0.0148579629193, 0.990854180332, 1.00911626897, 5.67894633035,
        20706.7586398]
      - [1.04854325346, 1.07667676325, 0.00303318771736, 0.951416481456, 1.02497986813, 5.49253266512,
        21583.3692765]
      - [0.860159280623, 1.10422015209, -0.00307873544806, 0.99125410008, 1.01936026012, 5.47324699376,
        20209.2286771]
      - [0.96096531937, 1.26191853108, 0.0271575820854, 1.02074358213, 0.991955438749, 5.56059312159,
        20148.7017238]
      - [0.923865193499, 0.839330585501, -0.0214753004411, 0.955804785425, 1.00819200026, 5.76630961666,
        20930.6744195]
      - [0.954197005667, 0.888463905172, 0.017607102436, 0.996968796226, 0.974538882373, 5.52039841634,
        20270.750254]
      - [1.01315341809, 0.735946692131, 0.00250693054698, 1.00883833724, 0.984754014858, 5.78417289726,
        20050.954762]
      - [0.975617909084, 1.27045889502, 0.00439955382077, 0.958426772033, 1.00774492256, 5.59950490211,
        21468.4760907]
      - [0.962556224471, 0.961967230242, -0.0143086157308, 0.97649334668, 0.989350963317, 5.70128614499,
        21748.030277]
      - [0.856870290227, 1.0533993463, 0.00827493903147, 0.957783062487, 1.02910907519, 5.64095818432,
        21410.9550546]
      - [0.949636664786, 1.17030135772, 0.00981482292692, 0.999053319134, 0.973007829612, 5.43510051874,
        20799.3394875]
      - [1.03449052364, 1.16888931376, 0.0262906651716, 0.962290384463, 0.993232276672, 5.43706413019,
        21567.5976908]
      - [0.869465435934, 0.714797774629, 0.0206213778151, 1.03639145685, 0.975620858065, 5.77781885333,
        21168.4016451]
      - [1.02836479427, 1.18068731723, 0.0195167500334, 0.986114750833, 0.980033848925, 5.43158699886,
        21084.37347]
      - [0.872155917607, 1.04770553957, 0.00927333417281, 0.961125688301, 0.974590443326, 5.57081001284,
        20907.7190518]
      - [0.998586234226, 1.20775370802, 0.0297328700914, 1.04599513991, 0.980722057107, 5.73071346185,
        21638.6705895]
      - [0.998400244956, 0.957387689145, -0.0116812802632, 1.03795571569, 1.02743327559, 5.53972969282,
        21057.919845]
      - [0.925804594468, 1.16061323608, -0.0228009924056, 0.959152207468, 0.988005034591, 5.68846145226,
        20454.9988232]
      - [1.13396775267, 1.27564152443, -0.00486469851215, 1.00075880175, 0.983201649586, 5.44326829724,
        21204.9517748]
      - [1.11149532712, 1.25798787722, -0.00531495626485, 0.958653954068, 1.00266011127, 5.74517987959,
        20076.8889191]
      - [0.857141886257, 0.995431317777, 0.0212740837801, 0.983421845331, 0.990845870084, 5.64658985561,
        21570.3959732]
      - [1.14413950248, 1.28938497415, 0.0209824092186, 1.02298677124, 1.00555916545, 5.60943053418, 20783.3992886]
      - [1.08475274762, 1.05892241258, 0.00812658942856, 0.990330771357, 0.994435122022, 5.70912506176,
        21257.4532795]
      - [1.09291542339, 1.25422769576, -0.0281009338955, 0.983117621053, 1.0019165259, 5.54598881864,
        20031.9998133]
      - [0.863396030303, 1.12796163662, 0.00750756262937, 1.0484049844, 0.991834861117, 5.74739271648,
        20361.2970208]
      - [0.914621799757, 0.789753003524, 0.00716194889406, 0.969206667218, 1.01922806405, 5.68399781023,
        20592.0130042]
      - [0.866424233634, 1.22337065536, 0.0235798367591, 0.990688804236, 0.974015774653, 5.62902895875,
        20242.574598]
      - [1.13811831017, 1.02810413846, 0.00201034148402, 1.00050924331, 0.982547347976, 5.52141519599,
        20438.3709149]
      - [1.06452215372, 0.841959354024, 0.00321337522584, 0.985613086116, 1.01597093049, 5.42082506793,
        20005.9225664]
      - [0.945504393542, 0.941363257603, -0.0155998951655, 0.969830019567, 1.00037078023, 5.77813653635,
        21078.6311215]
      - [0.855235668122, 0.863648334874, 0.0225904434493, 1.01245440513, 1.00671261936, 5.52641094966,
        20892.8340168]
      - [0.956447415711, 1.13361436532, 0.00682602282654, 0.998647062565, 0.974988267911, 5.75246380041,
        20344.5530308]
      - [1.11023887455, 1.20004300713, 0.0178830389431, 1.01292805058, 0.973327845006, 5.67708190483,
        21692.3696433]
      - [0.991864860427, 0.837611033403, 0.0286435396557, 1.04172739114, 1.01360374504, 5.57893931658,
        20345.7924968]
      - [1.00776946663, 0.873478255843, 0.0199991666359, 0.988276990119, 1.02296972987, 5.61160076341,
        20078.6366904]
      - [0.853179658649, 1.03867716765, 0.00327580972421, 1.01787069612, 1.01368655045, 5.63783934188,
        21469.2068145]
      - [1.13600892976, 0.871481679707, -0.0183530209424, 1.03284429373, 1.01223337453, 5.59644112855,
        20631.1396517]
      - [1.06238189728, 1.08939098076, 0.0238785175429, 0.975117936842, 1.01994986268, 5.58948477419,
        21137.6786441]
      - [0.965518190404, 1.29415290238, 0.0292666156987, 0.986245936295, 0.978532675813, 5.69869604083,
        21360.60617]
      - [0.929747391174, 1.08846636463, 0.0092567710024, 1.01704995251, 1.00756688284, 5.43818815289,
        20233.1277908]
      - [0.991348175235, 1.14109180618, 0.028449326657, 1.0166261683, 0.973342317791, 5.40753875204, 20265.1931734]
      - [0.85727733405, 1.16718633146, -0.0254317768776, 0.973684878465, 1.01136289483, 5.42765655222,
        20354.8340764]
      - [1.13007285302, 1.23511047298, -0.0210275405526, 1.01276322754, 1.01131785574, 5.45635711322,
        20826.6794643]
      - [0.891864827362, 0.866310674105, 0.0208939287862, 0.966179983271, 0.986912317822, 5.52110636611,
        21255.7503048]
      - [0.955054356272, 0.776535695832, 0.0127998180422, 0.97238289599, 1.02740217203, 5.78507279395,
        21398.4510728]
      - [1.06684291624, 1.07377278178, -0.0134613154845, 1.04505050939, 0.998346755291, 5.55307174264,
        20725.2433602]
      - [1.05247780064, 1.04153828934, 0.0153296173014, 1.04636861243, 0.982129815462, 5.63247442707,
        20119.544754]
      - [0.976074164482, 1.10245142134, -0.0277834469931, 0.958971326347, 0.987130521356, 5.5571375266,
        21460.7074799]
      - [0.87286062006, 1.03667931598, 0.0287496999995, 1.04016293567, 0.973171369672, 5.76745836121,
        21819.4937442]
      - [0.949834963411, 0.726175150043, 0.0272372250552, 1.01254283867, 0.991197723913, 5.46386687569,
        20733.6001293]
      - [0.961843221031, 1.29644508834, 0.0192003092552, 0.957332685789, 0.996377306126, 5.52543076236,
        21161.3145728]
      - [0.938232795647, 1.09500518462, 0.0123150637082, 0.960124825877, 1.02048754847, 5.4024815624,
        20242.0342161]
      - [1.00604636965, 1.18813634821, -0.000639535983659, 1.01071417221, 0.997996737708, 5.43288355083,
        20915.6164131]
      - [0.87477436966, 1.09981404765, 0.0201832221766, 1.01714215184, 0.990229754594, 5.40755486214,
        20432.7317096]
      - [1.01681660456, 0.949312929233, 0.0162680877448, 1.00731256353, 0.974607388411, 5.66206859953,
        20951.9758135]
      - [1.03700525189, 1.1426547106, 0.00681506716149, 1.01504091047, 1.02877924776, 5.6057432506, 21679.219117]
      - [0.970374211943, 0.961491717406, 0.0290112102831, 0.988677524194, 1.02807466095, 5.79693046087,
        20772.6289701]
      - [0.898630426048, 1.21581892928, -0.000705331035543, 0.968734338701, 0.976472574028, 5.66060072958,
        21648.767827]
      - [1.0947331088, 1.18571667731, 0.0245156119692, 0.986814940717, 1.02167155797, 5.49798154976, 20318.2968307]
      - [0.98952781477, 1.15255464189, 0.0276651768589, 0.999502209734, 1.02877264952, 5.64620063602,
        20559.249354]
      - [0.859534792743, 1.07510134243, -0.00570754162247, 1.02999531969, 1.02915634001, 5.64711024352,
        20978.8261334]
      - [1.10082328526, 1.16613850479, -0.0148839785908, 1.03901214229, 1.01743717251, 5.75628971965,
        20776.583828]
      - [0.943900320593, 1.23081479788, 0.0268763703142, 0.994175236264, 1.02074596664, 5.70713335156,
        20998.8027863]
      - [0.986276165671, 0.894887052592, 0.0131123838164, 1.01771189527, 0.978561587867, 5.74604224566,
        21656.2406953]
      - [1.10384212136, 1.19847069999, 0.00576295902046, 1.04892820458, 0.990218723913, 5.53845771777,
        21304.4411636]
      - [1.0051850044, 0.860977654793, 0.0144811886292, 1.02907634996, 0.981184337004, 5.50143519216,
        20456.9394056]
      - [0.938570014419, 0.792724987458, -0.0271992642382, 1.04043561742, 1.00587412742, 5.53542562282,
        21754.4607363]
      - [0.998418718034, 1.16890504472, -0.00839390404766, 1.02759360757, 1.01252878512, 5.52368220721,
        21686.4322317]
      - [0.935956651135, 1.0159952251, -0.0057695113133, 1.03531735729, 1.01297193841, 5.41134453917,
        20554.6138054]
      - [0.90399941412, 1.12550230246, -0.0234131920802, 1.03128190005, 0.989789595488, 5.42434005689,
        20319.6304301]
      - [1.03822740194, 0.92105020568, 0.0153972826483, 1.01325696227, 1.01452205866, 5.52965289508, 21537.5328794]
      - [0.936734311928, 0.999417578323, -0.0143506030706, 1.00447853262, 0.976049874762, 5.72212666851,
        21649.4665242]
      - [1.13391227774, 1.26124069654, -0.00350674367366, 1.01810195794, 1.01761312093, 5.63441467047,
        21395.5631993]
      - [0.867903912296, 1.23316344715, 0.0225383898395, 0.985844726265, 1.02934954065, 5.70892632643,
        20057.3394127]
      - [0.897735173691, 1.18708898086, 0.0100073225149, 1.01770766133, 0.978512264682, 5.42376265731,
        20837.3200054]
      - [1.12682412081, 0.909481431467, -0.0239572662696, 1.04695530897, 0.970500302315, 5.67669955937,
        20267.9511069]
      - [1.09729450462, 1.09324608697, 0.0189394367493, 0.989296733502, 0.987608857218, 5.78322103323,
        20650.0700756]
      - [0.853600914207, 1.2988144021, 0.00741696965011, 0.998112586442, 0.980752820706, 5.74500854242,
        20303.3917957]
      - [0.970736117243, 0.943492858235, -0.0283374062692, 1.01332440937, 1.00129753392, 5.62073989341,
        20298.2566741]
      - [1.10518754626, 1.23778191698, 0.017107556713, 0.958917597464, 1.01047689169, 5.52105430488, 20566.1300146]
      - [0.907435857076, 0.729061960016, -0.0199654102497, 1.03737091546, 1.01545037432, 5.69138672472,
        21140.5089904]
      - [0.960056054272, 1.15575391771, -0.0215400003389, 1.01180813817, 0.977606212736, 5.64241815282,
        21319.2047967]
      - [0.879977086949, 1.20270425027, -0.0117082131896, 0.951960388484, 0.975482514248, 5.74375533689,
        20111.6726251]
      - [1.03906176306, 1.09655416086, 0.0239672286463, 1.03110050884, 0.998655371961, 5.64999000537,
        21389.3753339]
      - [0.917469889171, 0.980310056343, 0.0207486558406, 0.995371288953, 1.02898752421, 5.51052673109,
        20537.6996574]
      - [0.952146063388, 0.834110487497, -0.0212377798709, 1.04272229035, 0.97361484326, 5.51333732503,
        20234.7134291]
      - [0.97745415849, 0.712623272773, 0.0271255680277, 1.02661892635, 0.991985921765, 5.66397484707,
        21736.920497]
      - [1.094328067, 0.877778999764, -0.0120602787831, 0.997915316164, 1.01292284, 5.59847154248, 20486.5779598]
      - [1.11773987311, 0.751887894449, -0.0267591924372, 1.02775410264, 0.996323370071, 5.46082655388,
        21303.0436801]
      - [1.00460866461, 0.754810202679, -0.00777736895988, 1.04575037986, 0.973916424588, 5.43050502682,
        21437.6662884]
      - [0.995877024472, 1.06103667796, -0.0124100552361, 0.981993459279, 0.98071246427, 5.52237756829,
        21375.2829779]
      - [1.03934637166, 1.13742671779, 0.0113439572091, 0.997417602524, 0.970832898588, 5.51329834706,
        20151.0885126]
      - [0.92586183764, 0.80530715107, 0.0266486424644, 1.00956728228, 1.01031804485, 5.54021767928, 21274.5990659]
      - [0.949172885389, 1.09848784673, 0.0119804281098, 0.96617980023, 1.01467584639, 5.72664483714,
        21528.2510781]
      - [1.13408334281, 1.06993725934, 0.00847199760359, 1.01285574526, 0.989146690574, 5.72069420208,
        20438.7282636]
      - [1.0825544387, 0.820927884831, -0.0103991642211, 0.955106873083, 1.02173913379, 5.50711932734,
        21102.3973225]
      - [0.972236203252, 1.16299921362, 0.0102425246762, 1.03637181143, 0.993938675761, 5.4783417313,
        20137.3020446]
      - [0.936911637963, 1.29357673873, 0.0241446310149, 1.04369169689, 0.979086972346, 5.78242392237,
        20520.2521018]
      - [0.908809330346, 0.972123606735, 0.0280446671579, 0.982854066846, 1.01195951383, 5.7733234697,
        21399.3707509]
      - [0.99417440224, 1.01305434961, -0.0134303309341, 0.994315746498, 1.01350635113, 5.58890721111,
        21891.8940454]
      - [0.940649803651, 0.993577325883, -0.014672324323, 1.00931427221, 0.982695821838, 5.61614391988,
        21410.3577566]
      - [0.986090183517, 0.97096834637, -0.028834454781, 1.04497858099, 1.02135102264, 5.7793356826, 20761.4096633]
      - [1.05236631616, 1.27562083427, -0.00404555239541, 0.951960422843, 1.02446161474, 5.6886166853,
        20081.6027783]
      - [0.891659649263, 1.16615869038, 0.0283647389833, 0.97302583014, 0.999379517957, 5.55196482118,
        21627.0373593]
      - [1.07434176646, 0.766154734574, -0.013238889551, 0.977199413509, 0.987174083669, 5.79676883491,
        21525.7744156]
      - [0.909018842003, 1.21077627399, -0.0269596764592, 1.00981639694, 0.981939163992, 5.59090302915,
        20142.0851774]
      - [1.14799388545, 0.815111210396, 0.0124845499173, 1.01764274975, 0.986481722893, 5.40319847502,
        20729.6927187]
      - [0.999300918113, 0.735289996768, 0.0170383797738, 1.03020670976, 1.0229611832, 5.54852860919,
        21226.1550293]
      - [1.09841060154, 1.25629592386, 0.0115613077378, 1.02549995141, 1.02909528235, 5.64918222739, 21755.2264412]
      - [0.94261112794, 0.787603168425, -0.001278043358, 0.978661286045, 0.979245564363, 5.73065081558,
        21131.4813126]
      - [1.02972742925, 1.03078234668, -0.0275763118225, 0.990033049973, 1.00561475449, 5.58613852143,
        20993.9243955]
      - [0.862956077067, 1.00235238629, 0.00173165110201, 1.00319426819, 0.976795151303, 5.43494416022,
        20840.9521832]
      - [1.05559581215, 1.24743808685, 0.00616477032739, 1.02089580492, 1.00779104406, 5.71151655039,
        20372.7094796]
      - [0.87902269122, 0.807098524711, -0.0271236282363, 0.950741792425, 0.986651071269, 5.5002513574,
        21488.8085685]
      - [0.863566749466, 0.859912812507, 0.0238605277092, 0.954684914687, 1.01865307718, 5.58064472782,
        20147.6927645]
      - [0.997377777394, 0.89994430531, -0.0238608291548, 0.982424474049, 0.990358830427, 5.586076029,
        21697.9700454]
      - [1.07059470749, 1.10953937716, -0.0136104630341, 0.993845480897, 1.01107455389, 5.76220694085,
        20038.9924762]
      - [0.932356514855, 1.22909943968, -0.0289298748377, 1.02025594407, 1.02767790437, 5.47201362943,
        20398.9132563]
      - [0.971708802204, 1.13114303048, 0.025869157889, 0.959910341964, 0.998004795539, 5.41717629144,
        20602.9432103]
      - [0.892334100196, 0.952694572104, 0.00921959977531, 1.02540152116, 0.991774059456, 5.43204500627,
        21417.0676091]
      - [1.0711158966, 0.821085971687, 0.0130123218991, 0.964701149467, 0.972586965961, 5.44384151273,
        20278.8353215]
      - [0.909433088957, 1.23901367054, -0.0189133537417, 0.997393910065, 0.986612392395, 5.44838233592,
        20464.7509714]
      - [0.964444146528, 1.17978009749, -0.00592292407148, 0.989713299053, 1.01261135581, 5.56886761614,
        21529.7002255]
      - [1.01428205683, 0.747522512521, -0.0175785947065, 0.988505166013, 0.975611554208, 5.48172831056,
        21750.821973]
      - [1.00605763969, 1.06963163015, 0.00361156123589, 0.964779201417, 0.979196622291, 5.50289443694,
        21520.0003733]
      - [0.886193418562, 0.74289266225, 0.00993197981604, 1.04497453131, 1.01966944835, 5.70287875012,
        20186.3519949]
      - [1.05478763398, 1.0696488838, -0.0208175748161, 0.989405044917, 0.998070997062, 5.53617846154,
        21416.8298471]
      - [0.93236424469, 0.851505379256, -0.010712028708, 1.02588531595, 0.986572224549, 5.50118539078,
        21846.5301757]
      - [1.05491917625, 1.1105119916, 0.00561627749794, 1.0238415403, 0.974425381149, 5.47634512857, 21009.3471594]
      - [1.13728863778, 0.740268121396, -0.028023028257, 0.970765367293, 0.989997189161, 5.66270881228,
        20770.0474607]
      - [0.961144341355, 0.854737570039, 0.00740687417823, 1.01310573741, 1.02035004391, 5.47546548977,
        20130.5507268]
      - [0.870645198049, 0.812464948138, 0.00988460490472, 1.04430908946, 1.02259533461, 5.77827054883,
        21240.5737564]
      - [0.995056918838, 1.06135630378, 0.009601636282, 1.01925685947, 0.970420291051, 5.46953471237,
        21246.0431604]
      - [1.14493765029, 0.837413715835, -0.0235240420913, 1.02118145918, 0.977129821253, 5.65515623936,
        21826.4061418]
      - [0.944905364049, 1.27575141031, -0.020193121706, 0.953199060258, 1.00849776383, 5.51103632577,
        20937.6511066]
      - [1.09849439034, 0.951681923151, -0.0149960884891, 1.00743414817, 0.987652686884, 5.42255046393,
        20022.150399]
      - [0.993866058871, 0.940213060659, -0.0125481592323, 1.01182106189, 0.983285015123, 5.56965196707,
        20538.6199531]
      - [0.975459920798, 1.24003053678, -0.0058869645092, 0.973935355907, 1.00457507152, 5.69282725755,
        20096.9397362]
      - [0.851890245826, 0.960065345673, -0.00291293220388, 0.983094114062, 1.00339543014, 5.66421431561,
        20287.581876]
      - [0.900971682667, 1.28104364505, 0.0163234311801, 0.954571701374, 0.984643119577, 5.63864549431,
        20361.7866908]
      - [1.1481820183, 0.928989140258, 0.0257241492204, 0.984675127911, 0.994849384088, 5.79935236457,
        21365.9765371]
      - [0.917939397092, 1.12610576551, -0.0196652346365, 1.04435719922, 0.971943137325, 5.59484851076,
        21767.7959685]
      - [1.12872044837, 0.763314798746, -0.0196250013665, 0.979724950784, 1.02930206722, 5.70992414839,
        20794.3265612]
      - [1.04073495273, 0.758212188165, 0.0204342279261, 0.989491601078, 0.999825183729, 5.71161983129,
        21371.285266]
      - [0.909345480375, 0.710806631652, -0.00322790978624, 0.996466377096, 1.02876059003, 5.49527420775,
        21573.0899676]
      - [0.874295569438, 1.03277294916, -0.00382473864311, 0.995363997302, 1.025064711, 5.52163038265,
        20483.2739462]
      - [0.905612381787, 1.0942690187, -0.0114884994716, 1.04364023149, 0.977607616206, 5.49765430001,
        21379.718377]
      - [1.06165387181, 1.06918108496, 0.0217653013627, 1.0139483336, 1.0284485542, 5.64620696275, 20476.9652821]
      - [0.952594331367, 1.28283438646, 0.0287748306809, 0.978233349005, 1.0181810678, 5.77498618616,
        20035.7895323]
      - [1.0589191373, 0.785567029191, -0.00662365992642, 1.00130985365, 0.970717933449, 5.77519723834,
        21728.7360152]
      - [1.07772737293, 0.832566032721, -0.0281680150892, 1.01916900257, 0.993163909718, 5.51803537518,
        20920.8404555]
      - [0.884633392559, 0.896292312115, 0.0232170871107, 1.00851815967, 1.0196797375, 5.54758185337,
        21174.5789082]
      - [0.953059464369, 0.75718710022, -0.0222777086094, 0.991179087299, 1.00938506461, 5.55821722554,
        20843.6407465]
      - [1.01389168167, 1.27782909925, -0.0173600641223, 1.00571504806, 0.990872816833, 5.66375024246,
        20449.5470478]
      - [1.05022477602, 1.07820561413, 0.0170756711873, 1.00041017223, 0.970844073216, 5.78819375384,
        21369.1757494]
      - [1.1207165091, 1.14783753005, 0.00763214788947, 1.0338686507, 0.975480392881, 5.5640615396, 20151.3668172]
      - [0.870291527253, 0.994655645283, -0.00352528596123, 1.03432521966, 1.00704301812, 5.65991693797,
        20744.628495]
      - [0.981184137143, 1.09127618719, -0.00445379672067, 0.992197217458, 0.994131627836, 5.51093189916,
        20863.9289959]
      - [0.898821111703, 1.29841073311, -0.0188732347065, 1.02588828431, 0.995014554498, 5.58881269732,
        20338.1466259]
      - [0.917539566691, 1.05111797488, -0.0061467453465, 0.950336481053, 0.984112153754, 5.54010787563,
        20624.2259841]
      - [0.867998244024, 1.28484793048, 0.0116583866432, 0.99636339481, 0.985579872066, 5.75621373168,
        20688.2307215]
      - [0.939385578323, 0.949441474514, 0.00215472126679, 1.03597432748, 0.97364147207, 5.57512713937,
        20319.0321737]
      - [1.00973446645, 0.964237212402, 0.00330515022215, 1.00645648984, 1.02258229816, 5.72254034388,
        20304.5086224]
      - [1.08791241475, 0.880487134738, -0.00869824813442, 0.955939613281, 0.985632469825, 5.64145767669,
        20529.5607247]
      - [1.14529768535, 1.29478920443, 0.0243118170513, 0.97390667731, 1.0147088258, 5.51917767321, 20660.2549929]
      - [1.12025686791, 0.965394626132, -0.0260836532005, 1.04796055853, 0.98362503575, 5.60322901734,
        20669.2176903]
      - [1.00282192804, 1.25342976688, 0.0178619933762, 0.970975642163, 1.00946379815, 5.58030069187,
        21608.8581242]
      - [1.07985933523, 0.716221388614, -0.0217097648621, 1.00384276654, 1.02202627246, 5.50468234268,
        20854.915969]
      - [1.02803684055, 0.848875206251, 0.0264638745052, 1.01124656701, 1.02165033495, 5.75778203333,
        20142.3183504]
      - [0.910491788644, 1.12836948407, -0.000142831509152, 1.01243100669, 0.973340459183, 5.47891162021,
        20837.5909352]
      - [1.1252608973, 0.977870404533, 0.000103708240811, 0.96992583082, 1.02585030809, 5.58634919057,
        21977.915643]
      - [1.12283964166, 1.15852576205, -0.0262345438733, 0.964542433714, 1.02915604212, 5.42595941404,
        21593.69659]
      - [1.04255117896, 1.12125335626, -0.00661317505605, 1.0306212303, 1.02565569568, 5.54041646801,
        20957.4058824]
      - [1.08960315402, 0.888536929501, -0.00203788554647, 0.978830481034, 0.975684469585, 5.74455923801,
        20129.593831]
      - [1.07871486723, 0.771432593489, -0.0242728839874, 1.00191517549, 1.02280526187, 5.60852377261,
        21503.003013]
      - [1.08236734048, 1.09950678847, 0.023322701199, 1.03344978409, 0.988701366587, 5.62829954266, 20753.0361298]
      - [1.12054941979, 1.13486286867, 0.0015201943138, 0.960460645719, 1.01045436024, 5.58648038513,
        21528.0618692]
      - [0.891107781944, 0.738266009718, -0.0221451014661, 0.96574722489, 1.01404547825, 5.72311721301,
        21567.2507349]
      - [1.04128203102, 1.2479383707, -0.0123526108, 1.00160708834, 0.993586408087, 5.41470277723, 21957.5280421]
      - [0.970823444242, 1.25147888608, -0.000803722562587, 0.961284772165, 0.99832555189, 5.57394211706,
        21496.2216441]
      - [1.07170554668, 0.855447563317, 0.029171395161, 0.981133377656, 1.00339248833, 5.68340193718,
        21218.614488]
      - [1.1131601169, 0.844730473461, 0.00961405267459, 0.960301764274, 0.983100894563, 5.42601876831,
        21351.9119971]
      - [0.898305227657, 1.13883661177, -0.0171078149796, 1.00071011778, 1.01365924297, 5.40860777801,
        20381.9381359]
      - [0.859675670083, 0.920908750231, 0.0183430984523, 1.02469299148, 1.01759940287, 5.69579280048,
        20777.8251402]
      - [1.13851830435, 1.13427672691, 0.0285864265608, 1.00460899892, 1.02563225463, 5.40890942971, 21831.6711518]
      - [0.993280703143, 0.967621241511, 0.0231217854977, 0.983528392787, 1.01493823369, 5.66285180561,
        20420.4366712]
      - [1.08524180661, 1.24354643346, 0.00421524126449, 1.0332822381, 1.00428023664, 5.75688345296, 21784.3800504]
      - [0.991709999419, 1.29286624441, 0.00133453077868, 1.02654409745, 1.00239961883, 5.74800100135,
        21738.3176517]
      - [0.850231679364, 0.870207338587, 0.00432439037646, 1.0091940869, 0.98458194893, 5.79312878503,
        20625.3244684]
      - [1.1064934043, 0.886483280331, -0.0194605001826, 1.00280717955, 0.993550704521, 5.70892377057,
        21857.5229234]
      - [1.01285685934, 0.971431132773, -0.0130431570976, 1.03771795778, 0.97924238953, 5.67514197149,
        20561.3363385]
      - [0.864778454156, 1.27087120446, -0.0159908332491, 0.987975859097, 1.02032949372, 5.60080891971,
        21705.1785383]
      - [1.12917393797, 0.865198092271, 0.000351036320288, 1.02928672893, 0.998136299395, 5.40179350602,
        21040.2853371]
      - [0.984519433437, 1.2114800433, -0.0247200141455, 0.955135746925, 0.979978170304, 5.56450918461,
        20212.8351825]
      - [1.10632181015, 0.95737593066, 0.0130356582597, 0.986955945448, 0.988396186447, 5.53237911143,
        21664.2398694]
      - [0.876640775309, 0.958610988493, 0.00501633027291, 1.00448076517, 1.02958884559, 5.59696701826,
        20729.4970827]
      - [1.0532349981, 1.14352340635, 0.0287236623146, 1.03694195174, 1.02603098415, 5.796293832, 21997.2670216]
      - [0.989509567833, 1.24080076682, 0.00523505990343, 1.02000984662, 0.978948604315, 5.7836992646,
        21664.5589123]
      - [0.947391343084, 1.18949534935, -0.0194138860556, 0.997645254348, 0.994382230971, 5.59305904337,
        21894.9108933]
      - [0.851975536206, 1.25958753555, 0.0180086504189, 1.03743438591, 0.986950246754, 5.54399547649,
        21508.3006856]
      - [0.885665607724, 0.921680842638, -0.0194436259855, 1.00732104843, 0.972688160238, 5.77611707682,
        21041.8903647]
      - [1.0856373291, 1.24174772665, -0.0027318938156, 1.03610823487, 0.996038404549, 5.58671555019,
        20324.1543571]
      - [1.02671191157, 0.810377177333, -8.09913469284e-05, 1.02614353258, 1.01894450121, 5.79830407315,
        20683.4747188]
      - [1.14024904489, 0.71734731804, -0.0137443084942, 0.976107571695, 0.977763807286, 5.7244212062,
        20720.6592801]
      - [1.04016143384, 0.821958317837, 0.0164383259727, 0.991212446615, 0.981705320166, 5.41902871541,
        21348.2219751]
      - [1.13279054714, 0.739957838326, -0.00762638026128, 0.960336394953, 1.00665488264, 5.58868834514,
        21722.7214308]
      - [1.08223462621, 0.875810856777, 0.0278429715088, 0.967954188419, 0.975408290552, 5.58361809766,
        21044.0774093]
      - [0.900915733924, 0.998339732961, -0.0220657432228, 0.970072847659, 1.00294051183, 5.56099687669,
        20427.785024]
      - [0.949484250163, 0.794355229169, -0.00523891442621, 0.95765115267, 0.988871980557, 5.71261644941,
        21299.4446799]
      - [1.14941198313, 0.961353081408, 0.00563802375217, 0.968092721794, 0.996583860048, 5.42201238158,
        20640.8085112]
      - [0.899344114678, 1.12364986524, -0.0221692136631, 0.97473332164, 0.987061122063, 5.5703100819,
        20585.9659629]
      - [0.977915149443, 0.849485558842, -0.0239309746007, 0.968297008338, 0.983236935528, 5.4170938992,
        20086.4497395]
      - [0.909917325987, 0.769188073942, 0.0275474223303, 1.04096245047, 1.01645186244, 5.5386391316,
        20398.3888023]
      - [0.97596770422, 0.949710211572, 0.0171099055561, 1.0199708554, 0.988408710993, 5.67077609939,
        21408.3148519]
      - [1.07194297613, 0.916427008782, -0.00909752364378, 1.0081036999, 0.970914868587, 5.5513695368,
        21053.212289]
      - [1.09250913354, 0.971746377881, 0.0265919449622, 1.00861636322, 1.01774408024, 5.48443058554,
        21274.6618359]
      - [1.04992907687, 1.2877258795, -0.0246825851442, 1.01129407084, 1.02125662197, 5.60960682778, 21456.4161766]
      - [0.987578429162, 1.07379360479, 0.0268862136072, 1.0190308905, 1.01869706361, 5.66877425495, 20464.4194821]
      - [0.87276349869, 1.24950669619, 0.00944483699921, 0.965954273097, 1.01795751085, 5.53088106401,
        21917.0000516]
      - [1.03661776504, 0.921024231001, 0.00877522331451, 1.04975684929, 0.991285740732, 5.49598079423,
        21654.5946405]
      - [0.937305673927, 0.758867191806, 0.0238676319544, 0.981528813599, 0.97382712231, 5.52662133311,
        21394.6382669]
      - [1.06807292965, 0.715496426147, -0.0224218941032, 0.963926398667, 0.99817724384, 5.54793665805,
        21924.9400485]
      - [0.868759330603, 0.980522885627, 0.0252377008504, 1.00857453463, 0.979612285336, 5.61595731441,
        21355.3547312]
      - [0.921527902785, 0.976457697301, 0.0212341131442, 1.00805180682, 0.994054041705, 5.6541708166,
        20728.2358379]
      - [1.00489770872, 1.04136165637, -0.000947606565935, 0.967006196248, 0.994896215715, 5.70834746722,
        21333.9709785]
      - [0.973620373113, 1.08044012391, 0.0212504729388, 1.00176656487, 1.01727259633, 5.44547786325,
        21841.1094589]
      - [1.09436614114, 0.933319339353, 0.0228888936621, 1.02178127537, 0.98503669835, 5.61162488625,
        21378.0043792]
      - [0.907959158399, 0.820029770931, -0.0156784542067, 0.958383049155, 1.00176066865, 5.47111173877,
        20300.4186222]
      - [1.08097185965, 0.850157693567, -0.0106832482871, 0.989328074599, 0.986914198499, 5.48757147698,
        21383.2358328]
      - [1.012079418, 1.15604511592, 0.0102583554114, 1.03112730633, 1.01996987462, 5.56465507867, 20131.3123336]
      - [1.01498060308, 0.751472279075, -0.00918976943327, 0.977074650441, 0.986279907323, 5.53961474048,
        21132.8649853]
      - [0.996651356351, 1.28037573993, -0.0138519448023, 0.987222142115, 1.02966070327, 5.50315551873,
        21551.7836215]
      - [1.07146800771, 0.700216414871, -0.00986158783185, 0.96022361963, 1.00272666165, 5.70796941681,
        20959.569486]
      - [0.87138944856, 1.11511432734, -0.0135950761086, 1.04579432459, 0.976072835677, 5.55973201073,
        20362.0033566]
      - [0.890109679705, 0.729287243426, 0.000341926818388, 0.967482634477, 0.986375311715, 5.63049044974,
        20965.3653634]
      - [1.01704942663, 1.22876254923, 0.0120232426683, 1.03782901535, 0.985918448918, 5.47849702524,
        20945.8478594]
      - [0.967793644718, 0.984887964063, -0.0110013770842, 0.98419943375, 0.974733910416, 5.66913287318,
        20055.2959446]
      - [0.885288323827, 0.903335274976, -0.00957463654437, 0.968907431462, 1.00685390426, 5.67992493675,
        20809.9984743]
      - [0.870150976339, 0.984063479449, 0.0185961928347, 1.01313547832, 1.02446396876, 5.46736747017,
        21871.7760857]
      - [1.02357374121, 1.12827669824, 0.00742798920345, 1.03786548021, 0.981720732795, 5.50783334023,
        20972.1240303]
      - [1.08505523141, 1.1297656734, -0.00795508557524, 1.01973240575, 1.02361599226, 5.4998924332, 20700.3677306]
      - [1.13772430442, 1.26858889576, -0.0181193211238, 0.99084321453, 0.988688179448, 5.41275444238,
        21673.178813]
      - [1.12408906814, 0.906546080568, 0.0143916809207, 0.969830151203, 0.985964341314, 5.56390693464,
        20807.5179417]
      - [0.975123846892, 1.24702734193, -0.00846545284512, 1.02241987457, 0.97328783703, 5.65817782064,
        21726.5011964]
      - [1.10485474912, 0.736000163559, 0.013202376454, 1.0058885718, 0.995816979701, 5.6385293639, 21982.3751687]
      - [1.13419817614, 0.722753713854, -0.0121393194764, 0.950698321022, 1.00019885887, 5.51164721121,
        21985.3069825]
      - [1.05605859775, 1.09401481669, 4.52868374394e-06, 0.987310366535, 1.00113230652, 5.42411775267,
        21416.5176649]
      - [1.08633376485, 0.757344447748, 0.0294638218032, 0.957145832953, 0.996243086815, 5.50346009343,
        20979.191626]
      - [1.06459883896, 1.1016158489, -0.0108782021921, 0.955694651324, 1.0171821759, 5.62185459122, 21810.7301704]
      - [1.14161418551, 1.08052205617, 0.0228119361253, 0.962703789223, 1.00819415046, 5.43105691221,
        21705.929915]
      - [1.00959744523, 0.836443588403, -0.0273158439075, 0.96099509738, 1.01511579656, 5.79359759502,
        20463.1298715]
      - [1.03441994699, 1.12623758575, -0.0140649364248, 0.988604263507, 0.979883215992, 5.6276235403,
        21333.5082158]
      - [1.08473468652, 1.16954719936, 0.0233684452743, 0.967401196859, 1.02655515619, 5.76170439149,
        20042.1260078]
      - [1.07419514293, 0.874187365252, -0.0251155385409, 0.964785977333, 1.02326742311, 5.75451253, 21028.0687079]
      - [1.04000564705, 0.723591316945, -0.02553078836, 0.962545440572, 0.999873351573, 5.62194516095,
        21118.8552633]
      - [1.11891934028, 1.07597547613, -0.00560333300158, 1.02890880762, 1.0068230406, 5.73131383934,
        20378.7050041]
      - [1.06528615325, 0.760871416907, 0.00655505512143, 0.969475645768, 0.983030309798, 5.4373682774,
        21285.0281366]
      - [0.99785952552, 1.03448713932, 0.0277006738383, 0.971031176512, 0.997587502346, 5.5710057079,
        21833.1752715]
      - [1.03676979809, 0.752586711263, -0.0135844631298, 0.961004419492, 1.02080525827, 5.63958531347,
        21358.7338171]
      - [0.914874970297, 0.831476560879, 0.0166293101046, 1.00710153061, 1.02778926187, 5.73499335693,
        20137.8414026]
      - [1.07264584351, 0.726308183606, -0.00735718325449, 0.950279950461, 0.998607383633, 5.40104175121,
        20301.5418179]
      - [0.873998362462, 0.839193991751, 0.0128336893665, 0.98067275793, 1.02217503411, 5.58951707182,
        20616.7168192]
      - [1.04817584023, 1.28698856716, 0.0108051355364, 1.03169391342, 0.998398927232, 5.50585879589,
        20761.0084131]
      - [1.13337148017, 0.715867146798, 0.0255779643893, 1.04930837963, 0.991385524608, 5.68027592542,
        20884.6981047]
      - [0.864400432619, 0.867357214195, 0.0123752229246, 1.01193791011, 1.01014554927, 5.53455776383,
        21155.1014817]
      - [0.953877150347, 1.24413103035, 0.0280611757917, 1.02343153095, 1.02604583456, 5.65217081049,
        21964.8179655]
      - [0.917410293928, 0.762888964154, 0.0204925560099, 1.00222408621, 1.02804332358, 5.61935288982,
        20727.5789508]
      - [0.966510708373, 0.860290320483, -0.0179113050643, 0.975077701975, 1.01873368235, 5.44588403955,
        20312.8580564]
      - [1.0808152219, 0.715201499353, -0.0243814396501, 1.01073163146, 1.0131626252, 5.79745344166, 21129.6069463]
      - [1.01573554501, 1.02533942535, 0.000978496832224, 1.04253837497, 0.987378858224, 5.67244134045,
        21562.5383436]
      - [0.925953240967, 0.921804455346, 0.0069062522862, 1.04805140785, 1.02008355936, 5.4579621418,
        21848.7432566]
      - [1.07706391573, 1.29670575758, 0.0120977519322, 0.952381328857, 0.985082150135, 5.59109110454,
        21171.4387386]
      - [0.965430735158, 0.96152765885, -0.0156349464242, 1.0078009658, 1.02220086623, 5.73320573328,
        20411.9693311]
      - [1.02099148963, 0.906677714895, -0.0052476196945, 1.03377322574, 1.02852846134, 5.57193518394,
        20798.9451607]
      - [0.909447080672, 0.803133447419, -0.00440270886507, 0.961716330256, 0.974769985202, 5.63837839615,
        21731.7713004]
      - [0.995874639058, 0.859456356401, -0.0213629467731, 1.0043841855, 0.982859070915, 5.71364068881,
        21894.1147977]
      - [0.887748293802, 1.03112337302, 0.0225216584842, 1.01833030868, 1.01247322368, 5.76862124612,
        20447.6688365]
      - [0.910254376369, 0.808487914888, -0.00891414742098, 0.961413164434, 1.02597212815, 5.40945237818,
        20579.3681154]
      - [0.89472724455, 0.856684324168, 0.00731141178485, 0.958213618462, 0.99840346821, 5.42363232834,
        21868.5857139]
      - [0.896161712262, 0.902015663019, 0.0215419978663, 1.02452920249, 0.997298679425, 5.53398993031,
        21548.9986599]
      - [1.13408777885, 1.13876469785, -0.00486347478846, 0.979623595891, 0.980927750563, 5.6486250192,
        20136.9448759]
      - [0.966665537629, 0.715937623667, -0.0291767792282, 1.03562209649, 0.988994756519, 5.46429103428,
        21345.7035004]
      - [0.982740448137, 1.05691398151, -0.0265499584912, 0.988032187616, 0.975651789312, 5.66772681977,
        20159.8721548]
      - [1.02547638462, 0.950133782212, -0.0138142064967, 0.994727234042, 1.02868163323, 5.6313956248,
        20864.5401242]
      - [1.08131584795, 0.720926808616, -0.0224120959461, 1.03403352913, 0.970035694055, 5.41543352651,
        20027.1372127]
      - [0.931481456977, 1.02149514017, -0.0299843799838, 1.03568643433, 1.00512328249, 5.44851918014,
        20048.7036162]
      - [0.944953786409, 0.939402863363, -0.0134650880962, 1.03876187859, 0.977326653407, 5.71921190478,
        20889.0271915]
      - [0.913676514142, 0.8278439207, 0.00805808309315, 0.951473493442, 0.988668948369, 5.4926746274,
        21194.4344077]
      - [1.0893657999, 0.701064811991, 0.013894229164, 0.98536201664, 0.981359661149, 5.48381894388, 21590.2038325]
      - [0.993002947736, 0.975614525754, -0.0199510578823, 1.02396110023, 0.979172245502, 5.61600025937,
        20739.501769]
      - [1.01511423338, 0.853457416454, 0.0289677142329, 1.03801318518, 0.981880686716, 5.47207307986,
        20011.2165615]
      - [1.12194858386, 0.966095835207, 0.0286675254106, 0.954399957645, 0.97863116968, 5.40597308862,
        21161.584024]
      - [1.0285290294, 0.858190470408, -0.0116816948825, 0.983776535644, 0.989200998238, 5.79647689463,
        21661.4578598]
      - [0.922828230292, 1.169574476, -0.0267204472551, 0.95734896112, 0.979335304012, 5.76530989639,
        20874.8209848]
      - [0.980653949269, 1.02907552041, 0.0234233354011, 1.01276212238, 1.0269600791, 5.78569643849, 21228.0111177]
      - [1.0158806073, 0.965743267528, 0.01967086071, 0.961298542532, 1.00052737055, 5.7535077687, 20712.9157497]
      - [1.03323247378, 0.72444791905, 0.0227881231847, 1.04555840278, 0.973658376614, 5.69180510045,
        21221.8022932]
      - [1.07660698373, 0.959392000595, 0.0152364132092, 1.00740759396, 1.00818880964, 5.72074631574,
        21636.184096]
      - [1.11125387933, 1.02185460482, -0.0250456106011, 1.01014656869, 1.02177394777, 5.7505549405, 21802.8354393]
      - [1.0787178351, 1.01060211902, 0.0179421767662, 0.999300734512, 1.00500916779, 5.62460235739, 21958.6099606]
      - [0.995683671874, 0.805589406573, -0.0243937286739, 0.955683726812, 1.00309795152, 5.63125186725,
        20217.4670365]
      - [1.07210477315, 0.998234910514, -0.0250858214741, 0.981719658101, 1.02791101156, 5.6646106784,
        20867.9253984]
      - [1.02562263102, 1.01734679262, 0.0131448539617, 0.96487023906, 1.00713267712, 5.40339959305, 21717.960555]
      - [0.948877298858, 0.905101193228, 0.0252157206453, 1.00481792143, 0.989949507777, 5.40370844111,
        20750.6706617]
      - [1.08167860076, 1.28016868594, 0.0256202261554, 0.978307083925, 1.01304238324, 5.51369090825,
        20911.5002452]
      - [1.12827204692, 1.02293697542, 0.0191463802851, 1.00646635908, 1.00263672856, 5.52494168128, 20126.1876316]
      - [0.880770392992, 0.888720133762, 0.0217498540527, 1.04628192948, 1.00104472217, 5.42841961396,
        20354.0408901]
      - [1.06783913265, 0.724159391388, -0.023936103294, 0.98481447087, 0.981169517084, 5.67259335332,
        21754.0917271]
      - [0.958082540164, 1.29658059837, -0.0044183622938, 1.03505020511, 0.995981609598, 5.62582638075,
        20801.5541158]
      - [0.864089416536, 1.02137991041, -0.0124387951591, 1.01869639817, 1.01776540954, 5.59991487975,
        21950.2711504]
      - [1.06433838239, 0.717307084938, 0.0291722317573, 0.998097743208, 1.0119001775, 5.51770475707,
        20893.9886495]
      - [1.12266280105, 0.831277846342, -0.0221116693109, 1.04904968015, 0.982029303316, 5.57179479034,
        21259.1293038]
      - [0.914421878844, 0.861454542459, -0.00968200530186, 0.993963223641, 0.971171131918, 5.73188206553,
        21962.8138697]
      - [1.06633999977, 1.24333991552, 0.0189633476583, 0.991197827483, 0.983671251374, 5.64240561769,
        21721.1450973]
      - [1.04472425195, 1.04589833547, -0.0258046743215, 1.02576085748, 0.972925015307, 5.6503287743,
        20530.3950422]
      - [0.892724743745, 0.804389018029, -0.0117203518012, 1.04029788092, 1.02772907651, 5.56685117416,
        20522.7179968]
      - [0.923633577785, 0.75833721647, 0.0192687849142, 0.979275432532, 0.974134226446, 5.69026704307,
        21009.0755024]
      - [1.04900317494, 1.14550403633, -0.00319842766026, 0.981631148879, 0.994851187611, 5.6512280029,
        21567.9725907]
      - [0.92438242991, 0.953341836206, -0.0194546557084, 1.00881787328, 0.985074968074, 5.5954740914,
        21021.8924188]
      - [1.01598586812, 0.725586835477, 0.0133374418954, 0.998958038442, 0.972714784638, 5.70312370919,
        20751.4795804]
      - [0.932427108997, 1.00056443175, 0.0106732182401, 1.00853358202, 0.991744699678, 5.77367230455,
        21199.8130784]
      - [1.1186717655, 1.00858670226, 0.014782122346, 1.00728221262, 0.983485158563, 5.67820892821, 21548.2079473]
      - [1.07386367628, 1.18128996588, -0.00241939789355, 0.98235961362, 0.973629846434, 5.50900806583,
        20887.6049713]
      - [0.998332495935, 1.05060753414, 0.00126057958537, 0.973041780316, 1.01694534995, 5.43884971314,
        20005.1550791]
      - [1.02136055125, 0.751511032216, -0.0112544840604, 0.951995164611, 1.00315573745, 5.71146786586,
        20867.7937593]
      - [1.14686039362, 1.01577475073, -0.000978380168626, 1.04203480154, 0.979569252406, 5.47304390845,
        20297.055765]
      - [1.00582482066, 1.04434509874, 0.0187827545054, 1.01923849834, 0.993675070894, 5.67885261984,
        20809.3482614]
      - [1.10106009556, 1.23812091223, -0.0125937895668, 1.03249168521, 0.997394794981, 5.57427162564,
        20572.9937448]
      - [0.902862918529, 1.07159680827, 0.0285210001007, 1.02048292104, 1.02444015627, 5.54004148064,
        20209.0320162]
      - [1.05864896561, 1.16884468084, -0.0086699762728, 1.04040317338, 1.00187619263, 5.46330683286,
        20039.9817224]
      - [0.912718011833, 0.865292573966, 0.0222007175755, 0.994963426509, 0.98935686948, 5.45616008603,
        20794.758963]
      - [0.90578224075, 1.06092981244, 0.00668865893493, 0.956977857502, 0.974407369754, 5.56813480348,
        20465.2528789]
      - [1.06549352202, 1.16567576662, 0.0108271886498, 0.967108560078, 0.982733908797, 5.5392062698,
        21314.4564611]
      - [0.855043821767, 0.718147364937, 0.0246690572603, 0.960708197382, 0.984468235952, 5.65039669953,
        20770.0443095]
      - [0.992318261122, 1.22733896114, -0.00265807402142, 0.957693998299, 1.01277812406, 5.77359123362,
        21144.824881]
      - [0.927541262519, 1.15172402247, 0.0181753392691, 0.999963553694, 0.997035765648, 5.40625829591,
        21359.3810974]
      - [0.963179611214, 0.830191661331, -0.0283106357951, 0.982160395364, 1.01600122254, 5.47581765821,
        20776.6599441]
      - [0.964343179196, 0.903341856755, -0.00282718876464, 0.959220274343, 0.991214771821, 5.67276205484,
        20846.385641]
      - [0.962792515802, 1.20940378952, 0.0198010262663, 1.02871211351, 0.971658364879, 5.60162862992,
        21430.8272242]
      - [1.14100772319, 0.715722515731, 0.0187721059848, 1.03733667669, 1.01400044883, 5.58209325693,
        20330.7011536]
      - [0.937226087951, 0.753836916864, 0.0127622959092, 0.97755875794, 0.992387028963, 5.4381211218,
        21835.2920447]
      - [0.881416685549, 1.09874291449, -0.000769470976796, 1.0011899071, 1.00465330685, 5.55342691769,
        21742.4512698]
      - [1.06855127362, 1.2366746206, -0.00202280016867, 1.04897340004, 0.982921036464, 5.60321898039,
        20987.5239037]
      - [0.903991428422, 0.925856955767, 0.00670415591134, 0.968107692726, 1.02504645248, 5.71777019415,
        20876.3385336]
      - [1.09742285362, 1.0046981849, 0.0239764652689, 0.953275491846, 0.97630226178, 5.7912199859, 21019.4143565]
      - [1.01660994353, 1.01366930658, 0.0298566510827, 0.973497558337, 1.02591515309, 5.41773890379,
        20341.1816884]
      - [0.934860943225, 0.868472880546, -0.00656621888263, 0.963017673716, 0.975118204327, 5.72841109283,
        21418.2710561]
      - [1.07378944333, 1.21458657854, -0.012627690524, 0.979091098907, 1.02756620054, 5.63362008239,
        20370.8328334]
      - [0.987277563663, 0.953433209888, 0.0161082599735, 0.991970482229, 0.979624096588, 5.74469904343,
        20194.866112]
      - [0.937660156807, 0.928880097426, -0.0281966544957, 0.97694803937, 1.02796585192, 5.50134549071,
        20029.5721968]
      - [1.12148500046, 1.03169447302, 0.00525031128549, 0.983988118847, 1.01788362643, 5.56486525253,
        21672.6989277]
      - [1.06061845753, 1.25306343647, -0.00768886306034, 1.00621580193, 0.995487838242, 5.5148647506,
        21042.409912]
      - [0.877537022557, 1.25645417794, 0.0251218562758, 0.991139837732, 0.989104575506, 5.51946427482,
        20950.6725276]
      - [1.0246581806, 0.749565963192, -0.0138326035784, 0.962416430187, 0.990548918956, 5.40259446759,
        20282.4773642]
      - [1.03754967174, 0.954003825806, -0.0169164532598, 1.03943593569, 1.01526348607, 5.52059224058,
        20022.7693264]
      - [1.07898522015, 1.29309565558, 0.0210441623637, 1.00407437126, 1.02324956879, 5.62514618521, 21349.140111]
      - [0.984201098124, 1.06678598623, 0.0217835191699, 0.980438523906, 0.984671290845, 5.55717991347,
        20871.5535454]
      - [1.09267552207, 1.21458824579, 0.0174134181395, 1.04500549579, 0.982414467094, 5.7155070124, 20835.7140414]
      - [1.09165560386, 0.788298852855, 0.0148606365967, 0.99522378327, 1.01539319736, 5.65597605319,
        20846.2135288]
      - [1.02244381676, 1.10148614299, -0.0225104107659, 0.998839483985, 1.00527567465, 5.46411978268,
        21009.1101362]
      - [1.0293752609, 0.759519128685, 0.0237168890399, 1.04751510968, 0.971457899344, 5.6465668902, 21605.9569027]
      - [0.93192688817, 1.16150703018, -0.0264954287519, 1.04297460283, 0.972862773319, 5.70220241571,
        20651.9877329]
      - [1.10471243547, 0.861263863282, -0.0292550612372, 1.03187627968, 1.02248441747, 5.6718420706,
        20728.7225786]
      - [1.00301546036, 0.926415260495, 0.0165869106965, 0.98568047307, 0.977980761242, 5.59153066966,
        20356.2748472]
      - [0.940203615067, 0.95083825935, -0.00876808903859, 0.987395195544, 0.995724931146, 5.6900989918,
        21121.6737205]
      - [0.933037227058, 1.17067602224, 0.027735389866, 0.98442195681, 1.01044625184, 5.79595673279, 21519.3329889]
      - [1.09623613443, 0.805106960493, 0.00177441518415, 1.03127643699, 0.973333514165, 5.7309255646,
        20106.0576994]
      - [0.892206837939, 0.776800222251, -0.0206538338673, 1.03629278188, 0.995450862309, 5.69651142814,
        20083.2464347]
      - [1.12116751817, 0.837531619384, 0.012755408591, 1.02047926446, 1.02122959203, 5.72254329535, 21737.9359055]
      - [1.09215074309, 0.945071227114, 0.0293079383039, 0.951644176585, 1.01441519491, 5.42361109466,
        21160.9677239]
      - [0.979907776648, 0.894845945042, 0.0203631374451, 1.0110024718, 0.986096411555, 5.68382769836,
        21221.8148249]
      - [1.04686531359, 0.871418332146, -0.000152875463449, 0.98270551662, 0.99954318149, 5.45222396021,
        20506.8743241]
      - [0.970308233109, 0.881438726876, -0.0121843178468, 0.969899451743, 0.995664490054, 5.65835618331,
        20135.3788126]
      - [1.00732021107, 0.889486327213, -0.0042501531605, 1.00082849086, 1.01846977298, 5.70835856008,
        21525.1222322]
      - [0.937184067882, 0.922905544311, -0.010702924749, 0.975511290596, 0.975926253853, 5.67004515118,
        20810.3249036]
      - [1.14225843115, 0.978234634474, -0.0207996573357, 0.979247646655, 0.986185202616, 5.68022214745,
        20114.9475954]
      - [0.990922152967, 0.864518536803, -0.0219689944563, 1.04888239162, 0.986939177384, 5.59435755181,
        20106.419505]
      - [0.951513562721, 0.907680732338, 0.00179891875323, 0.951736896223, 1.02673394689, 5.51196763976,
        21132.1576143]
      - [1.14500890848, 1.25339281958, 0.000904577983851, 1.04445511195, 1.01177411158, 5.49106801754,
        21743.8522502]
      - [0.907082932557, 0.965641200737, -0.00647660986737, 1.0445225598, 0.995929784179, 5.45284943343,
        20487.9205421]
      - [0.904908784274, 0.949601376025, -0.0182352199902, 1.01649069009, 1.01827350503, 5.4476613619,
        20496.2056876]
      - [0.987866275908, 0.717603435184, -0.0116589654948, 0.965587053293, 1.02239155915, 5.7625649098,
        21585.8389465]
      - [0.864690001628, 0.993891220017, 0.0258058449566, 0.971573912168, 0.995754558713, 5.45459777213,
        20990.4996114]
      - [1.11436846481, 0.937241105275, 0.0132303643352, 1.01851993117, 1.00916503462, 5.76900988578,
        20944.3361471]
      - [1.06928350553, 1.21874868103, -0.00359132937074, 0.977055808082, 1.02936428711, 5.61204332872,
        20672.2633476]
      - [0.852183896316, 1.01640659081, 0.0181528805802, 1.02271961168, 1.02744053916, 5.7366418564, 21137.0898702]
      - [1.11478953021, 1.03543633972, -0.0274683120852, 1.04531270966, 0.993797266041, 5.50752398326,
        21683.1477182]
      - [1.02299027669, 1.01006372664, 0.0155359341539, 0.957521890271, 0.999000790589, 5.60226701253,
        20240.6439156]
      - [1.08263739509, 1.23167366277, -0.027893759176, 1.02892351749, 1.02888917716, 5.78706484947, 21206.9254418]
      - [1.09637367264, 0.826639754088, -0.0240148875807, 1.04748769809, 1.00053679905, 5.46448377905,
        20290.244532]
      - [1.11071617653, 1.01445335473, -0.0120814454517, 0.980044709089, 0.993754541327, 5.44230271918,
        21252.6332562]
      - [0.962885285374, 0.96931055753, 0.0252860249107, 1.03480455803, 1.02003606956, 5.70464998119,
        20202.631583]
      - [1.082039954, 1.26188555447, -0.0283927239815, 0.994241892733, 0.99981925618, 5.50351000506, 21274.4514627]
      - [0.945076901265, 1.00698476058, 0.00955799495469, 0.974831832115, 0.999506458881, 5.58015629381,
        21199.0284728]
      - [0.851469881447, 1.20216096402, 0.0270353603016, 0.992892502437, 1.00488105285, 5.69510077479,
        21848.1557917]
      - [1.07070825091, 1.14109588579, -0.0155240984001, 1.03944023054, 0.970801530726, 5.5297568356,
        20346.8778744]
      - [0.975110591436, 1.26857267881, -0.015193329815, 1.02953515165, 1.00752776699, 5.58034296637,
        21201.7438271]
      - [0.942866172842, 0.939515087646, -0.0202790338374, 0.98123045261, 0.970936679512, 5.41833930559,
        20812.742572]
      - [1.02920542089, 0.95681620273, -0.00147479951281, 1.02793434428, 0.98404925183, 5.48064896174,
        21476.7958059]
      - [1.04871396328, 0.87743548178, -0.0142580483938, 0.97801220915, 0.970559039295, 5.54988712772,
        21625.9159928]
      - [0.898320454411, 1.02489179287, -0.0127958947808, 1.0082100049, 1.01872199973, 5.79718161585,
        20791.734266]
      - [0.882985503654, 0.796299227825, -0.000608759830194, 1.02655486401, 1.01486436265, 5.62155491376,
        21371.6060043]
      - [1.11745609647, 1.07156046617, 0.0182070425063, 0.987501792934, 0.998690879553, 5.69115860765,
        21117.1798927]
      - [1.09715702792, 0.994432745267, -0.00742247793912, 0.982539572828, 1.01736283661, 5.5441575845,
        21251.2406852]
      - [1.05508661359, 0.83261199687, -0.0199042889114, 1.00671279252, 0.986247802819, 5.67505001714,
        20692.6426187]
      - [0.982801960535, 1.07715366929, 0.0114207539352, 1.00557177211, 1.00679294124, 5.65469037345,
        21506.3308974]
      - [0.890675940723, 1.29765844163, -0.0252251474384, 1.02855172346, 1.01031479098, 5.66197608636,
        21868.0101754]
      - [1.02872642704, 0.827202652767, -0.0057228954355, 1.04910244158, 1.02775107031, 5.6881694392,
        20159.6360542]
      - [1.00532266295, 0.817449805228, 0.0110590598542, 0.966153525098, 0.983268074055, 5.45313537237,
        20578.6571343]
      - [0.865367213997, 0.802829739654, 0.00595351447976, 1.03795681902, 1.02427046434, 5.62762292653,
        20527.7191567]
      - [0.886242293012, 1.02841822336, 0.00923884753963, 1.00516164857, 1.02607658714, 5.74923293981,
        20304.592719]
      - [1.0306682533, 1.15058327235, -0.0290800268552, 1.03897500502, 1.02394274064, 5.61083043505, 21184.4646255]
      - [0.965575710927, 1.22417999305, -0.0156678388915, 1.02777763211, 1.02213041352, 5.63645064464,
        20799.5121529]
      - [0.860400214674, 1.14858405762, -0.02330547443, 1.04096559954, 0.993931065632, 5.76507552841,
        20364.6608292]
      - [1.00251195182, 0.953543188342, 0.00698648918089, 0.972753845079, 1.01118677808, 5.6640658421,
        20698.923137]
      - [1.12802349514, 1.0451937774, 0.0127183081674, 1.02122090569, 1.02663147068, 5.76310742102, 21431.5604452]
      - [0.927072574699, 1.25737027637, 0.00570285282345, 0.96985500368, 0.993477983694, 5.64589226601,
        20334.2859161]
      - [0.859743303389, 1.07931953656, -0.0273782228805, 0.967702740942, 1.02771552227, 5.61374982803,
        20477.3487901]
      - [1.06657159506, 0.703474487903, -0.00597587554594, 0.960852517328, 0.982588930702, 5.61019042706,
        21691.8840142]
      - [1.0795761705, 0.797695310134, -0.0216769895521, 1.01057686815, 1.00239009392, 5.55282152021,
        21522.1137134]
      - [1.03140427153, 0.870174662993, -0.0170908474095, 1.01109861079, 0.980354609054, 5.48643189128,
        20506.6578738]
      - [1.1054570126, 1.19357830459, 0.00981515048754, 1.00945573875, 1.00886955594, 5.77388111441, 21971.4840795]
      - [0.905214930853, 1.22022571143, -0.0290182001242, 0.970664597452, 0.983335246944, 5.78406304528,
        21036.3740448]
      - [0.888679222686, 0.916270431366, 0.00516221079401, 0.970573833408, 1.01830457713, 5.71764726793,
        20254.4938322]
      - [0.943645546407, 1.29575282569, 0.00212108249945, 1.0081086206, 0.9897789724, 5.75269899634, 20107.7565607]
      - [0.976335262306, 0.997068737862, -0.0216559428089, 0.998832167928, 1.00212485875, 5.64324852437,
        21323.892784]
      - [0.970779454136, 0.765358922043, 0.00935028549581, 0.971588764468, 1.00776292055, 5.46853051917,
        20452.9715047]
      - [0.964912463395, 0.80617068986, -0.029818089887, 0.971301104835, 1.02203163426, 5.57005523095,
        20764.3112356]
      - [0.992834150431, 0.763326241537, -0.00436908157402, 1.03725187167, 1.02316693548, 5.73845128059,
        20532.9787674]
      - [1.03349582244, 1.01520118473, 0.00996479100494, 1.00080739731, 0.989382613488, 5.51939219488,
        20428.5340428]
      - [0.952778284814, 1.16679648849, -0.0222226554272, 1.00427547987, 1.01682412973, 5.57584418611,
        20767.6011381]
      - [1.02412089889, 0.933373644068, -0.00190100645058, 0.979978307322, 1.00012011609, 5.48312709827,
        20700.5594157]
      - [1.0090593704, 1.02495649981, -0.0162174914461, 0.95029330316, 0.971741628532, 5.46254014794,
        20717.330181]
      - [0.914521560745, 0.882696021513, 0.0180394004186, 0.955029599601, 1.02611323217, 5.41730420456,
        20693.5890535]
      - [0.866520732522, 1.00658449223, -0.0207949179452, 0.951570287697, 1.02607879866, 5.68923780931,
        21269.336284]
      - [1.08436505051, 0.914187248472, -0.00261555977297, 0.988117346421, 1.02116571391, 5.55500969766,
        21514.0781304]
      - [1.12275786996, 1.29944645949, 0.0253467112614, 1.01355377804, 0.987278093712, 5.574044164, 20609.0027272]
      - [1.11441436153, 0.732267359838, -0.0180950068756, 1.02078708537, 0.999618640209, 5.67039459274,
        21628.1424484]
      - [0.948091564943, 0.732047621335, 0.0137375019479, 1.0406870354, 1.02226380624, 5.48458763101,
        20747.1765892]
      - [1.02486357031, 0.951408454038, -0.00956625713001, 0.982135820271, 1.0186014001, 5.42546011183,
        20967.6191998]
      - [0.993837193455, 1.08569037542, 0.0174448225618, 0.979495989747, 1.00401439821, 5.65614382999,
        20771.7261668]
      - [1.08886307164, 1.20062042066, -0.0107031415601, 1.0446671883, 1.00762818271, 5.65050977681, 21706.3889679]
      - [0.983265183729, 1.18751090861, 0.0204614446865, 0.991160920878, 1.02762053667, 5.73808597848,
        20312.4727875]
      - [0.983079150479, 0.980608439962, -0.0193955901601, 1.00729898967, 0.989723878419, 5.55310673906,
        20574.9790238]
      - [0.900209160046, 1.08870455963, 0.0163811782163, 1.03231992701, 1.02991158496, 5.59042257178,
        20884.8038086]
      - [0.98548063364, 1.08252831851, -0.00744793014204, 0.969452087669, 0.99024786622, 5.78824261035,
        21096.5031578]
      - [1.02891073734, 1.1030602277, -0.0168180177185, 1.0460622729, 0.979739951527, 5.61801259245, 20405.7463868]
      - [1.03920612781, 1.0888603767, 0.0251815427927, 0.977907075627, 1.00838159235, 5.6576178497, 20635.9923482]
      - [0.906744597553, 0.866165522065, 0.00261786327826, 0.95754580762, 0.996747604115, 5.44453020307,
        21210.010851]
      - [0.859673950967, 0.797034281659, 0.00999274887938, 1.01680956035, 0.982995668825, 5.69948419987,
        21625.9998654]
      - [0.948175672452, 0.852110050284, -0.015662915177, 1.02744433531, 1.0273840633, 5.46294312158,
        20207.3338399]
      - [1.0371622419, 1.02383334611, -0.00481948140564, 0.964934812623, 1.02891400648, 5.53796358936,
        21906.6118471]
      - [1.0046517213, 1.15502619111, -0.00378533078114, 0.998321706407, 1.00961884246, 5.44805828668,
        20393.5592714]
      - [1.12357951187, 0.737688152527, -0.00348452085516, 0.954187617282, 1.00545033831, 5.52065242141,
        21778.5986701]
      - [0.873537373422, 0.968191066506, -0.0148384016823, 1.02552155091, 0.985445021694, 5.72343186302,
        21070.8830808]
      - [0.896125237843, 0.840799499842, 0.0192136885999, 1.00437726446, 1.01184008786, 5.78959994155,
        21455.5491318]
      - [0.956680985511, 1.11408427155, 0.00560858682623, 0.959553302323, 0.97237094019, 5.42843798716,
        21979.1044616]
      - [1.11686566634, 1.02220094935, 0.0123908297371, 0.977658069071, 1.02160476626, 5.68669082337,
        20245.6364652]
      - [1.11540871865, 1.05059494617, -0.0279989641601, 0.970920556814, 0.991339559084, 5.76358405359,
        20836.9313403]
      - [0.960301489553, 1.03040803243, -0.0276648900496, 1.04076821071, 0.997398620394, 5.7452593216,
        20636.6584016]
      - [0.894342555872, 0.80268721011, 0.0269431969897, 0.964224284871, 0.987903182668, 5.69083612799,
        21839.4530309]
      - [0.966960649128, 0.934464192996, -0.0206320721672, 1.04579860532, 1.02257562304, 5.78862243019,
        20104.6287362]
      - [0.918964103046, 1.03837932479, -0.0294095753145, 1.04625425147, 1.02928910863, 5.62883179956,
        21540.7116482]
      - [1.02773626424, 1.18368970454, -0.0112799648876, 0.99609637961, 1.01952482878, 5.74296971465,
        20650.9386244]
      - [1.05209518887, 1.11883542404, -0.024702623891, 0.977504842701, 1.00620357456, 5.60810853406,
        21762.0789707]
      - [0.866406059901, 0.719947304571, 0.0250561995919, 1.00046931007, 1.00443597016, 5.57149793307,
        21647.1056262]
      - [0.905794687106, 0.911317061417, 0.0196538901504, 1.02970168195, 0.983162928474, 5.77977067373,
        21917.0832959]
      - [1.02769262387, 0.767018952853, 0.0212285606039, 0.957192886721, 0.974398916333, 5.73481342527,
        20786.9871512]
      - [1.02124873882, 0.965959992228, 0.000414149329537, 0.956052901216, 0.978867942777, 5.78770739264,
        21731.3000282]
      - [0.90075025723, 0.891319782514, -0.0111677450468, 0.979254563532, 1.01226711718, 5.48585771391,
        20669.7342563]
      - [0.880943416795, 0.735004055099, -0.0266140241638, 1.03161642635, 1.02783476888, 5.44238383913,
        20012.3179725]
      - [0.974642524623, 0.792996831417, 0.0291365201494, 0.994154802584, 0.975059106611, 5.6480818825,
        21356.0908487]
      - [1.14146728786, 0.70296491668, -0.017597548524, 0.966277209429, 0.985635443687, 5.78819641246,
        20732.0893799]
      - [0.869000464609, 0.999286692798, 0.022713812778, 0.95493716205, 0.976716729679, 5.78235902606,
        21680.1803899]
      - [0.968664886969, 1.0039622258, 0.0057091666831, 0.994329899721, 0.998884794881, 5.75755928381,
        21813.8122129]
      - [1.08827436881, 0.953793419881, -0.0229085979421, 1.04412209551, 0.986664917716, 5.71162342212,
        20412.5942378]
      - [1.12307818794, 1.02896725548, 0.0145876557272, 0.953478830515, 0.996452340151, 5.55651030209,
        20134.9923514]
      - [0.880798554629, 1.27154607512, -0.0297656854506, 0.983794822541, 1.00676614852, 5.44880717736,
        20895.4319917]
      - [1.06576815799, 0.740582862666, 0.0184119141039, 1.04189411692, 0.991510722882, 5.5589168419,
        20846.4570385]
      - [0.97108939042, 1.20108587081, -0.000401573414111, 0.984681731902, 0.985327347349, 5.69914226724,
        20477.0602429]
      - [1.01906357931, 0.909315705181, -0.00475743771005, 1.04103248429, 0.983415116379, 5.79244364849,
        20659.4082794]
      - [1.12178351306, 0.973825902722, 0.0216579518252, 1.04364526911, 0.972090814891, 5.57462322408,
        21196.3515722]
      - [1.14600181599, 0.751254522012, 0.0109268308851, 1.00428233133, 1.02646619531, 5.70166599169,
        21542.5528801]
      - [1.1180145596, 1.03190809492, -0.0179727858082, 1.0129826918, 0.989812872201, 5.76730342697, 21749.1020704]
      - [0.963491206994, 0.979510990149, 0.0138045215914, 1.02665681484, 1.01538936056, 5.48301166239,
        20509.9179953]
      - [0.859913481254, 1.24011121647, -0.0218082445036, 0.955935643167, 0.97263211393, 5.61791590249,
        21309.0222507]
      - [0.914253299192, 0.962066446974, -0.00225233055322, 1.03944009842, 1.0035008667, 5.47385306988,
        21186.8683982]
      - [1.03644437072, 1.20347702004, 0.00324329530333, 1.04162141587, 1.02592550307, 5.47947971598,
        21355.9398606]
      - [0.952993553864, 1.26250717634, -0.00529289433294, 1.04051841796, 0.997508254936, 5.54090378799,
        20806.9739467]
      - [0.930038735195, 0.892856482408, -0.0141944857346, 0.974674260689, 0.979271749198, 5.47561697728,
        21249.5954489]
      - [1.00964597476, 0.964127033001, 0.026575545664, 1.00918200838, 0.992133055149, 5.66405237447,
        20828.8350109]
      - [0.875359838913, 1.21665560604, -0.0272476175766, 1.03730094775, 1.00945512014, 5.61429332889,
        20556.7455205]
      - [0.922816651409, 1.1517401977, 0.0299052061369, 0.956002224585, 0.989925049146, 5.63979448467,
        20473.2759408]
      - [0.925637140025, 1.22203676305, 0.0179742284261, 0.978951576502, 1.00431891089, 5.73969298504,
        21482.6561106]
      - [0.934760405385, 1.03068083966, 0.0263021867064, 0.985661306835, 0.985065058432, 5.4561983906,
        21952.1829521]
      - [0.947870466664, 1.05678536692, 0.007320891151, 0.979351524867, 1.02509771447, 5.41950926419,
        20928.5110771]
      - [1.0601023661, 0.904317108237, -0.00734468054114, 0.980014963838, 1.00392573509, 5.66047175865,
        20818.5017694]
      - [0.899042347318, 0.808077057131, 0.0242789279756, 1.03373071015, 1.00742240342, 5.67677640394,
        21134.999962]
      - [1.10873931977, 1.1634251632, 0.000604856627728, 1.0485581009, 0.982788971552, 5.7247557967, 20918.7352277]
      - [1.04094557025, 0.739484605414, -0.00481197928284, 0.992335687989, 1.02783705663, 5.5644270572,
        20127.0521351]
      - [1.10719932486, 0.854549721517, -0.00454599459725, 0.99514671613, 0.975758011967, 5.77625956968,
        20818.7329525]
      - [1.13746241301, 1.01782447485, -0.00434695582795, 1.04927689767, 0.978654045134, 5.73228161684,
        20507.8737812]
      - [0.903437094405, 0.906534011897, 0.0267655767421, 0.968739799425, 1.00022984873, 5.66483735896,
        20286.2300381]
      - [1.11321010432, 1.19468018219, -0.0274058215557, 0.990121404494, 0.981396032968, 5.57787938547,
        21691.7788132]
      - [1.09494522525, 0.929391949774, 0.00534142829663, 0.983684744869, 0.980982541627, 5.54688091701,
        20425.6619237]
      - [0.989949019633, 1.28869419541, -0.0108728128192, 1.03881228289, 1.01426893469, 5.61050847042,
        20715.645726]
      - [0.926682242351, 0.821172889641, -0.0234678483823, 1.01432260923, 1.02518605134, 5.40203331156,
        21313.1874665]
      - [0.970566263627, 1.14382055111, 0.0127984674944, 0.957089756883, 0.975103668159, 5.59343122024,
        20998.6330888]
      - [1.1176269371, 1.2003498342, 0.0149447994147, 0.994641494392, 1.00207570681, 5.70118381478, 21949.7626396]
      - [1.08747105711, 0.841066065779, 0.0071925374118, 0.967524623772, 1.02153067536, 5.78473269371,
        21819.5924951]
      - [0.947436849587, 1.17561738686, 0.0114104312741, 1.04446924379, 0.979502722667, 5.60187435767,
        21753.8003349]
      - [0.975074698747, 1.00035082193, 0.01897523687, 0.960850730446, 1.00664597805, 5.55515664564, 21073.9115671]
      - [1.09832331128, 1.16804074972, 0.0298198401366, 1.02357219148, 0.995037923561, 5.74791820283,
        21991.8084111]
      - [0.872531675345, 1.16544975391, -0.0150650507052, 0.981010101267, 0.999154456595, 5.6112607129,
        21510.5466292]
      - [0.892646208545, 1.04420021044, -0.0173752302336, 0.959386508802, 1.01876771778, 5.53162172839,
        21021.7067024]
      - [1.03424473622, 0.752578478306, -0.0182454607027, 1.03546213048, 1.00786260988, 5.66675138164,
        20781.8955309]
      - [1.11741166048, 1.02319248265, -0.0269703196347, 1.02391433107, 1.01013042953, 5.58226904419,
        21471.6218524]
      - [1.05274481519, 1.07215438745, -0.0206252377758, 0.954428756995, 1.01180367272, 5.41252496408,
        21136.5509173]
      - [0.857945650288, 1.07655168698, 0.0226027654434, 1.00554452795, 0.987580601551, 5.71734999945,
        20119.6870254]
      - [1.01607053883, 0.989430713854, -0.0070965560071, 0.982870799856, 1.02672359266, 5.52243157032,
        21018.5283298]
      - [1.04012289323, 1.23320852586, 0.0217287845646, 0.973753010441, 1.02983366989, 5.49882382419,
        21044.2534772]
      - [1.03004096413, 1.29805883258, 0.0145185364308, 1.03021046021, 1.02878646404, 5.69711792535, 21226.5442941]
      - [0.940788563209, 1.2099009128, -0.02348392336, 1.04817110453, 0.994051962848, 5.71317745926, 21060.7647147]
      - [1.10542973596, 0.995966702774, -0.00366250697414, 1.00865589546, 1.02171281396, 5.45863989534,
        20378.1050151]
      - [0.931631227088, 1.08924838914, -0.0265492861294, 1.00544425983, 0.997810132567, 5.46058021665,
        21192.9085205]
      - [1.08350355583, 0.747506057631, -0.00651611862528, 1.04306798145, 1.00133463718, 5.42419561022,
        21167.8007984]
      - [0.950279850703, 0.886318852564, -0.0176619296416, 0.995129419617, 1.01106040226, 5.54998179745,
        21145.5471385]
      - [0.856164718186, 1.22812457947, -0.0201248620984, 1.02856325418, 0.995484279149, 5.569509787,
        21123.1944061]
      - [0.949623568401, 1.25335865029, -0.0183551930965, 0.976661533314, 0.986834103166, 5.75408748374,
        20884.2095419]
      - [0.925472318636, 1.16460209999, -0.0207623043837, 1.0267985518, 0.982719577022, 5.74675090481,
        20533.9017262]
      - [0.993629558803, 0.793188278952, -0.0241619917198, 1.00222126364, 0.99497912161, 5.52154609838,
        20174.4154538]
      - [1.13936203935, 1.26566574738, -0.0262674655972, 1.00960608147, 0.985597240202, 5.68795829186,
        20190.7988851]
      - [0.964936883361, 1.13396017659, -0.00547557213272, 1.02055667115, 1.02777759959, 5.55853934369,
        21882.6533471]
      - [0.947612796948, 1.24749857019, 0.0182618721899, 0.962072778382, 0.99396435616, 5.57445624149,
        21275.4003655]
      - [0.881458295649, 1.14062444878, 0.0111003953158, 0.962709792207, 1.00856416884, 5.40926423097,
        20748.9177789]
      - [1.13993563532, 1.07192009508, 0.0153786534774, 0.969515023587, 1.00479920096, 5.75230487, 21853.2039456]
      - [1.04127710099, 1.08163538638, -0.0270461829396, 0.999854603374, 0.981652241241, 5.43619807286,
        20894.4766398]
      - [0.884336977605, 1.28826709121, -0.0225043268016, 1.00035787391, 1.01247037721, 5.61016098399,
        21818.8057369]
      - [0.987438634423, 0.702836629234, -0.00185489070559, 1.01884582956, 0.990211232612, 5.68769937235,
        21227.8173335]
      - [1.06867358775, 0.962650119902, 0.0186400317067, 0.965244557038, 1.00327720947, 5.51396224634,
        21019.383918]
      - [0.907936067374, 0.943907172013, 0.0160948950089, 1.02912846153, 1.01570708965, 5.44783084429,
        21903.5800647]
      - [0.857778664047, 0.711481089922, -0.0299129328911, 0.993961871534, 0.99106701101, 5.51062971092,
        21245.4070957]
      - [1.1379551248, 1.12462591492, 0.0152724313326, 0.955954473442, 0.990571234345, 5.42063040468,
        21219.6768787]
      - [1.02767623058, 1.26811775608, -0.0230115179977, 1.04047508146, 0.989435078458, 5.56914403557,
        20679.2464285]
      - [0.95703859072, 1.1514208141, 0.0051850376161, 0.960347039592, 1.01157321135, 5.66045080711, 21931.6407953]
      - [0.852754205084, 1.27889782291, -0.00470895314509, 0.993443487452, 1.00088164888, 5.7260032393,
        21135.7820003]
      - [1.12122307012, 0.869254037436, 0.0210237149199, 0.967724216457, 0.992820709954, 5.57359505824,
        20801.9666976]
      - [0.946800316821, 0.899378972719, -0.0280007941124, 0.985261543137, 0.998850301557, 5.49811759272,
        21968.1314366]
      - [0.881363508784, 0.885738107868, -0.0268748471004, 0.961895655469, 0.975586239584, 5.50689379397,
        20624.0815576]
      - [0.994788319615, 0.847319554588, 0.0295246047153, 1.00269334109, 1.02158621676, 5.74067643772,
        20611.6833383]
      - [0.954721237433, 1.04677887088, 0.0217603713238, 0.987720962274, 1.02660855183, 5.73610167713,
        21429.1041032]
      - [1.14704168724, 1.16927306605, -0.0287684553133, 0.953041040491, 0.983717094414, 5.49924662743,
        21742.1113831]
      - [1.14646751879, 1.2287050095, 0.00723666822167, 0.964042722274, 0.973573698703, 5.613999003, 20051.3641905]
      - [1.06856452013, 0.947311233653, -0.0076891463385, 1.0346028343, 1.01743139537, 5.41756438656,
        20564.1026488]
      - [0.894220451729, 0.791273338528, 0.000489127976001, 1.00093036663, 0.973868036513, 5.48335534944,
        21083.9017157]
      - [1.05090874658, 1.15158751785, -0.00759712044372, 1.00519991342, 0.989300398336, 5.76454922532,
        20485.3838872]
      - [1.14008655856, 1.26514643586, -0.016916004212, 1.04832085039, 1.00380333695, 5.60193769878, 20278.1168905]
      - [1.02024438655, 0.786526855231, 0.0119379054588, 1.03081217998, 0.992962427052, 5.46029100406,
        20544.5449396]
      A:
      - [-0.489383727311, -24.7670668543, 1.0, -0.108760466117]
      - [-0.350351576172, -22.1387429221, 1.0, -0.088051024612]
      - [-0.385141598118, -19.6501258558, 1.0, -0.0899376841843]
      - [-0.450752039081, -21.7360410981, 1.0, -0.103698499872]
      - [-0.495355819182, -29.1288490547, 1.0, -0.100852413133]
      - [-0.272254418652, -22.3423504882, 1.0, -0.0992533572981]
      - [-0.246669277111, -19.5442709339, 1.0, -0.0831866639169]
      - [-0.419401894304, -21.2842445525, 1.0, -0.0864340884135]
      - [-0.339563259179, -22.204058041, 1.0, -0.0911945724533]
      - [-0.288445775772, -18.2681948134, 1.0, -0.0839324515244]
      - [-0.378408578125, -23.6440861112, 1.0, -0.0888592862287]
      - [-0.237212480603, -17.4928399861, 1.0, -0.0930780506417]
      - [-0.411400400137, -24.0318655328, 1.0, -0.0997133096211]
      - [-0.403145555629, -21.8537656674, 1.0, -0.101654448058]
      - [-0.37232523691, -27.7131839174, 1.0, -0.100738818934]
      - [-0.451465180492, -29.2509077731, 1.0, -0.103024339168]
      - [-0.395220925189, -24.9107270712, 1.0, -0.091055234275]
      - [-0.416834381618, -22.61008965, 1.0, -0.0888419282799]
      - [-0.267313533316, -23.3187420662, 1.0, -0.0870759939087]
      - [-0.423257696884, -21.9131923189, 1.0, -0.10214862974]
      - [-0.288354140734, -25.5641611375, 1.0, -0.0881148339939]
      - [-0.384812234612, -22.328401535, 1.0, -0.0996531474284]
      - [-0.312748854815, -28.425922995, 1.0, -0.111210635388]
      - [-0.408895333074, -28.6454861288, 1.0, -0.102492123414]
      - [-0.326226960934, -25.5509822615, 1.0, -0.0903396526857]
      - [-0.307621702724, -22.5528567057, 1.0, -0.0829026644232]
      - [-0.234224186929, -20.961640876, 1.0, -0.0921163873498]
      - [-0.307000131611, -27.4404356476, 1.0, -0.110653761968]
      - [-0.394649461694, -27.275104219, 1.0, -0.0859697818062]
      - [-0.293051131935, -24.1945782034, 1.0, -0.0940849216554]
      - [-0.275698495664, -25.4686981222, 1.0, -0.0922877998098]
      - [-0.385591667553, -23.5531667498, 1.0, -0.0911576623925]
      - [-0.421322964906, -24.9568455406, 1.0, -0.0979987774045]
      - [-0.431413017606, -23.7984312905, 1.0, -0.101582080987]
      - [-0.407259954663, -20.4140976739, 1.0, -0.0994111344814]
      - [-0.308965206105, -23.1187220265, 1.0, -0.110023399072]
      - [-0.303003156103, -22.3142237142, 1.0, -0.0905856043782]
      - [-0.366582004326, -26.818590508, 1.0, -0.0967594097791]
      - [-0.411353903752, -31.6301274165, 1.0, -0.100613675707]
      - [-0.386683745683, -31.539350315, 1.0, -0.111846418619]
      - [-0.437522725908, -22.6264381458, 1.0, -0.0879801412796]
      - [-0.393106444173, -22.0239901206, 1.0, -0.0927389581426]
      - [-0.282280158838, -22.6163123226, 1.0, -0.0848487873856]
      - [-0.438814275161, -19.6419654042, 1.0, -0.0921671537739]
      - [-0.348476117122, -21.988046063, 1.0, -0.0866849450019]
      - [-0.423722141603, -24.8359199404, 1.0, -0.0976949208791]
      - [-0.390209092057, -25.492564143, 1.0, -0.0892312142237]
      - [-0.405739063939, -24.4885315935, 1.0, -0.103200738142]
      - [-0.469785616587, -28.7648521172, 1.0, -0.0992530629493]
      - [-0.415314211109, -18.4283040369, 1.0, -0.0898780599864]
      - [-0.368395009856, -26.6543516281, 1.0, -0.109706786521]
      - [-0.403959355052, -23.6153786096, 1.0, -0.106569009715]
      - [-0.340654647519, -21.959299012, 1.0, -0.0941945838704]
      - [-0.300410684077, -22.9096264225, 1.0, -0.0870598329592]
      - [-0.327101998972, -18.5423693724, 1.0, -0.0910597869814]
      - [-0.390901542471, -23.8475498758, 1.0, -0.0875265352068]
      - [-0.273243271919, -25.569446953, 1.0, -0.092763727629]
      - [-0.489204635817, -27.8325831891, 1.0, -0.10942850787]
      - [-0.411658110547, -27.3878546642, 1.0, -0.0994714100928]
      - [-0.385608655869, -20.5777175935, 1.0, -0.0891595052048]
      - [-0.289819261181, -19.8163741067, 1.0, -0.0868456416047]
      - [-0.359737506547, -15.2554458776, 1.0, -0.0838890557614]
      - [-0.234501207494, -19.2376778323, 1.0, -0.0899107910482]
      - [-0.330745939248, -21.6260906927, 1.0, -0.112537910165]
      - [-0.331124518024, -25.6629534184, 1.0, -0.0985456150815]
      - [-0.294577589053, -28.3107037809, 1.0, -0.0960004787905]
      - [-0.337406839823, -31.1047468597, 1.0, -0.102841545204]
      - [-0.452480337691, -29.4943441155, 1.0, -0.10353904362]
      - [-0.357818942587, -23.3202548839, 1.0, -0.0933761848769]
      - [-0.249084109651, -20.2214272147, 1.0, -0.0834658292072]
      - [-0.439171402611, -25.7056769119, 1.0, -0.0987140121865]
      - [-0.24477863215, -21.3992273558, 1.0, -0.0848836149269]
      - [-0.344514318687, -23.0545633828, 1.0, -0.089378485696]
      - [-0.265154087433, -23.0771887227, 1.0, -0.0848110016377]
      - [-0.441930910228, -25.7235939117, 1.0, -0.105061735617]
      - [-0.384357820077, -25.9545373955, 1.0, -0.102951259284]
      - [-0.461530212093, -24.4178290969, 1.0, -0.0990022865733]
      - [-0.343186910531, -22.9487715573, 1.0, -0.088076080322]
      - [-0.374690493712, -20.2228882372, 1.0, -0.10002145613]
      - [-0.286719115862, -20.5319218721, 1.0, -0.092266145071]
      - [-0.413922901728, -25.1466858424, 1.0, -0.0935415096501]
      - [-0.500344391142, -33.939771571, 1.0, -0.108940306094]
      - [-0.418710497572, -22.0055879581, 1.0, -0.087211272567]
      - [-0.239899512905, -22.2794655636, 1.0, -0.0828244399666]
      - [-0.418250080752, -26.5246726231, 1.0, -0.0860138209736]
      - [-0.387637139337, -24.7516086627, 1.0, -0.0988483294546]
      - [-0.32371521862, -22.1777229893, 1.0, -0.101471938782]
      - [-0.332322413862, -16.5322382593, 1.0, -0.0816643867905]
      - [-0.38470615822, -20.3476916091, 1.0, -0.0872701435526]
      - [-0.480224663902, -25.3497965317, 1.0, -0.106507200182]
      - [-0.481984623321, -29.4387085005, 1.0, -0.112280894984]
      - [-0.390548799026, -26.4982672235, 1.0, -0.102956146722]
      - [-0.47210863623, -27.2317081159, 1.0, -0.107690785155]
      - [-0.344121516038, -26.3736108074, 1.0, -0.112098593194]
      - [-0.258093271046, -24.2729605504, 1.0, -0.0887928000945]
      - [-0.259428508518, -17.4603133515, 1.0, -0.08509239549]
      - [-0.4946287543, -27.7368154991, 1.0, -0.107505931245]
      - [-0.468077637572, -32.6328582671, 1.0, -0.111802206179]
      - [-0.327519254115, -21.8468071485, 1.0, -0.0903140396779]
      - [-0.263445470057, -17.8605251858, 1.0, -0.0934329101893]
      - [-0.316243872383, -22.3023987816, 1.0, -0.0899240636416]
      - [-0.25635352423, -22.135978661, 1.0, -0.0811093380198]
      - [-0.269978300567, -19.3567499983, 1.0, -0.0893460798233]
      - [-0.499607929958, -27.6668619717, 1.0, -0.105016170052]
      - [-0.296834334739, -23.9249093863, 1.0, -0.0940988667529]
      - [-0.453261950096, -24.728830163, 1.0, -0.100428214017]
      - [-0.308391605829, -22.0624989664, 1.0, -0.0983203842432]
      - [-0.365240766965, -25.365850766, 1.0, -0.108726908615]
      - [-0.363158754061, -32.2315571178, 1.0, -0.107100464387]
      - [-0.442322985276, -28.3062528748, 1.0, -0.0993112083406]
      - [-0.51104146363, -29.3292022264, 1.0, -0.113218799916]
      - [-0.298266906225, -18.261999166, 1.0, -0.0846308778318]
      - [-0.468873457072, -28.0148786519, 1.0, -0.106571274672]
      - [-0.278434108727, -23.4270432487, 1.0, -0.0967968323138]
      - [-0.272724759174, -28.3135272294, 1.0, -0.0928463054289]
      - [-0.496774296667, -27.1460722055, 1.0, -0.106293165841]
      - [-0.304471716281, -17.3446416483, 1.0, -0.0847080506715]
      - [-0.383411632557, -24.0471353637, 1.0, -0.0975690738453]
      - [-0.317746646056, -27.0439095133, 1.0, -0.105015781241]
      - [-0.410947019252, -22.8735349134, 1.0, -0.0888239675396]
      - [-0.351245810585, -21.3662623276, 1.0, -0.0963477445196]
      - [-0.310731261566, -15.6983025084, 1.0, -0.082866105142]
      - [-0.375959490616, -28.7768869951, 1.0, -0.105849958853]
      - [-0.330303752207, -18.8446429178, 1.0, -0.0892412580005]
      - [-0.267864761239, -17.2325351226, 1.0, -0.0857208186798]
      - [-0.31221219809, -23.8436767818, 1.0, -0.0967558022852]
      - [-0.302262077307, -22.6528097142, 1.0, -0.0812963086266]
      - [-0.392083936988, -25.6473589472, 1.0, -0.103521991258]
      - [-0.34464787679, -26.0197703778, 1.0, -0.101986896522]
      - [-0.329237189103, -20.8678889114, 1.0, -0.0864548853869]
      - [-0.369654262217, -24.5231854157, 1.0, -0.0874140518159]
      - [-0.388474573229, -19.8718551795, 1.0, -0.0989947408697]
      - [-0.303242859479, -23.6015445778, 1.0, -0.108995929054]
      - [-0.276804704831, -26.382542787, 1.0, -0.107213890998]
      - [-0.410468394355, -28.9314118911, 1.0, -0.103700342701]
      - [-0.444956321233, -25.9762444243, 1.0, -0.110608551731]
      - [-0.376771094545, -23.6265063565, 1.0, -0.0888106132826]
      - [-0.340757362611, -20.3592907171, 1.0, -0.0824339383606]
      - [-0.297383842976, -22.4212403999, 1.0, -0.105032006393]
      - [-0.247935817221, -25.0881551869, 1.0, -0.0922453814488]
      - [-0.418010120958, -32.6617273537, 1.0, -0.100635317434]
      - [-0.320057442366, -16.5964979478, 1.0, -0.0844653738707]
      - [-0.32078591054, -19.2733410364, 1.0, -0.0868859596189]
      - [-0.266736157799, -23.796239478, 1.0, -0.0941387395521]
      - [-0.441029829117, -27.126642786, 1.0, -0.0886475756824]
      - [-0.506948113028, -24.2412515418, 1.0, -0.108338031916]
      - [-0.352236839456, -20.6053637657, 1.0, -0.0860715627317]
      - [-0.423956196102, -21.8143340334, 1.0, -0.0900005163472]
      - [-0.427777053959, -20.2148041691, 1.0, -0.098067893405]
      - [-0.438075956031, -20.8104006188, 1.0, -0.0915772611602]
      - [-0.291321745074, -25.8821566104, 1.0, -0.0959875088318]
      - [-0.363135611259, -23.858503484, 1.0, -0.0961595890213]
      - [-0.380655748966, -25.2110603341, 1.0, -0.102144389005]
      - [-0.290949702137, -29.1686698995, 1.0, -0.106751184191]
      - [-0.439694448573, -25.1479196564, 1.0, -0.105571195547]
      - [-0.302501923893, -29.6762469857, 1.0, -0.101139097396]
      - [-0.283484116543, -20.547771146, 1.0, -0.0825636361462]
      - [-0.463913931962, -27.0998024246, 1.0, -0.101147678886]
      - [-0.401262754658, -21.137152896, 1.0, -0.0837332085883]
      - [-0.352717445491, -22.8709546122, 1.0, -0.0939555223222]
      - [-0.310336970362, -26.8225440696, 1.0, -0.104527454329]
      - [-0.389525445728, -23.1955265624, 1.0, -0.0835383857589]
      - [-0.299903702556, -20.8547145421, 1.0, -0.0876506594514]
      - [-0.324366134296, -20.9028078897, 1.0, -0.0915359444853]
      - [-0.455659827427, -27.4523642551, 1.0, -0.107672075674]
      - [-0.333431574536, -24.094787666, 1.0, -0.0946753474127]
      - [-0.427825644797, -30.3413948088, 1.0, -0.103681086751]
      - [-0.311505738063, -26.4718075128, 1.0, -0.102681880043]
      - [-0.24988608981, -18.2483027603, 1.0, -0.0891456289415]
      - [-0.336828747357, -23.0285918655, 1.0, -0.0958042802505]
      - [-0.340599027181, -21.8945369679, 1.0, -0.106418896024]
      - [-0.449046768054, -28.4551744334, 1.0, -0.0998279578046]
      - [-0.406066135485, -20.5000154343, 1.0, -0.080912292011]
      - [-0.260059681449, -29.6271815726, 1.0, -0.0973748009041]
      - [-0.409901141007, -18.5791024707, 1.0, -0.0831270183947]
      - [-0.340487111483, -23.4621392767, 1.0, -0.0863023040234]
      - [-0.357844416975, -22.2373772985, 1.0, -0.0817614451705]
      - [-0.444306788567, -18.3435647491, 1.0, -0.0897323292668]
      - [-0.370129513659, -24.8247762107, 1.0, -0.0850316296861]
      - [-0.333584823185, -22.6408235657, 1.0, -0.104076280974]
      - [-0.339057034748, -21.4665675391, 1.0, -0.083898436574]
      - [-0.347938081595, -19.1578287386, 1.0, -0.0871357700283]
      - [-0.215260402925, -20.8636245695, 1.0, -0.0844062993916]
      - [-0.330150924644, -26.0979084395, 1.0, -0.104727454454]
      - [-0.252578927012, -27.7344795272, 1.0, -0.0915453724602]
      - [-0.351571633663, -19.305902756, 1.0, -0.0841294448772]
      - [-0.333568134681, -23.3243492327, 1.0, -0.0952267144039]
      - [-0.259128397333, -24.5886567176, 1.0, -0.0916479605568]
      - [-0.296657981757, -26.6819753613, 1.0, -0.0866123747637]
      - [-0.34463297415, -25.6541070771, 1.0, -0.100487428228]
      - [-0.347475206216, -18.1609883544, 1.0, -0.0932427407977]
      - [-0.257594451949, -18.9639171917, 1.0, -0.0945394351245]
      - [-0.257555341354, -15.6259155252, 1.0, -0.0825173506808]
      - [-0.294819174625, -30.534494729, 1.0, -0.0983687320738]
      - [-0.322923473618, -25.0548765901, 1.0, -0.100372868375]
      - [-0.266996605256, -22.3049769515, 1.0, -0.0883376429414]
      - [-0.313828082365, -25.1245987609, 1.0, -0.100280047175]
      - [-0.330527660323, -23.581535548, 1.0, -0.0968226084392]
      - [-0.342124654129, -23.2182288747, 1.0, -0.100562753975]
      - [-0.450560065123, -27.4477128774, 1.0, -0.101161793455]
      - [-0.312409924924, -17.3936284012, 1.0, -0.0793859998592]
      - [-0.495294073542, -28.0712321257, 1.0, -0.112132166271]
      - [-0.417089173231, -29.5781135835, 1.0, -0.0980916918133]
      - [-0.289613923962, -31.8845751025, 1.0, -0.105112521402]
      - [-0.36908187303, -24.9590838783, 1.0, -0.101683357725]
      - [-0.400593071154, -26.978671754, 1.0, -0.111604079904]
      - [-0.292828945563, -18.8117760013, 1.0, -0.0888108183779]
      - [-0.33338569143, -22.2738631135, 1.0, -0.0880235814175]
      - [-0.391067375017, -23.2181617839, 1.0, -0.101015207701]
      - [-0.446556610259, -26.1120587521, 1.0, -0.108485632345]
      - [-0.341009723139, -31.6036509017, 1.0, -0.104386223096]
      - [-0.391936439961, -25.8036699759, 1.0, -0.104041837208]
      - [-0.345501311956, -30.251592003, 1.0, -0.110871431429]
      - [-0.294699297914, -24.3755472379, 1.0, -0.0934313807392]
      - [-0.336475633993, -31.8388509722, 1.0, -0.116699768286]
      - [-0.477732785978, -25.0975355273, 1.0, -0.103749431609]
      - [-0.369054857182, -29.3649377392, 1.0, -0.0983617700568]
      - [-0.387783192555, -29.3339762633, 1.0, -0.112352474697]
      - [-0.356917328375, -24.7776922751, 1.0, -0.0925818262895]
      - [-0.430828171231, -21.7394325682, 1.0, -0.105536028289]
      - [-0.440585803228, -24.3635004995, 1.0, -0.102562248505]
      - [-0.396067546021, -26.8168288064, 1.0, -0.0864416748924]
      - [-0.377964271179, -24.6658253844, 1.0, -0.0807608575169]
      - [-0.300982084546, -19.7670462741, 1.0, -0.0894827699985]
      - [-0.323682828858, -25.7957908175, 1.0, -0.0973198683377]
      - [-0.381776853691, -27.5121327563, 1.0, -0.1108861733]
      - [-0.27434009973, -27.0675342462, 1.0, -0.101257976138]
      - [-0.295368992384, -25.8001380164, 1.0, -0.0984066906897]
      - [-0.391061378082, -21.7725142038, 1.0, -0.0943499689423]
      - [-0.293415117144, -24.980706817, 1.0, -0.0929881367847]
      - [-0.47815802729, -27.0309813091, 1.0, -0.0993130808568]
      - [-0.253072129599, -19.4359832303, 1.0, -0.0848529392628]
      - [-0.487219567277, -27.9757249657, 1.0, -0.105240050114]
      - [-0.394156907243, -20.0931779604, 1.0, -0.0969043218401]
      - [-0.369061339065, -22.752468324, 1.0, -0.0882340377285]
      - [-0.345659404397, -25.980222988, 1.0, -0.0942069899153]
      - [-0.442401185, -23.2788241697, 1.0, -0.108866258113]
      - [-0.402076266499, -19.9148351726, 1.0, -0.099221868807]
      - [-0.236520871407, -21.8726091608, 1.0, -0.0892318642708]
      - [-0.283594897698, -22.7346550281, 1.0, -0.104341409805]
      - [-0.233273968478, -20.3640609781, 1.0, -0.0836171746318]
      - [-0.534082935679, -29.0168409517, 1.0, -0.111801762998]
      - [-0.285749991083, -25.5998619884, 1.0, -0.100862851773]
      - [-0.33943366456, -24.5342464684, 1.0, -0.0991142284182]
      - [-0.42022172107, -22.1293374417, 1.0, -0.086547065966]
      - [-0.322275556822, -26.8330816826, 1.0, -0.0927321802203]
      - [-0.449438859363, -22.8963665116, 1.0, -0.098829413855]
      - [-0.353502454482, -28.4651134969, 1.0, -0.108779880816]
      - [-0.258979554514, -17.8835603656, 1.0, -0.0922440374488]
      - [-0.373236263025, -36.6855625627, 1.0, -0.113374941034]
      - [-0.403739790154, -31.5242357351, 1.0, -0.10565911548]
      - [-0.2991539083, -23.708102252, 1.0, -0.0883357366768]
      - [-0.337861946197, -21.3752439925, 1.0, -0.0887820110042]
      - [-0.398595027988, -27.6406054479, 1.0, -0.109652051156]
      - [-0.292300401022, -20.2653553448, 1.0, -0.0965491377506]
      - [-0.427984037895, -21.3982339738, 1.0, -0.094894732897]
      - [-0.492023227098, -30.0684871676, 1.0, -0.0992602770132]
      - [-0.253714572322, -20.8992971463, 1.0, -0.0902247736465]
      - [-0.310567548742, -27.5601622816, 1.0, -0.100002792515]
      - [-0.360892150824, -24.5550447713, 1.0, -0.100053934558]
      - [-0.394000254782, -25.3571667759, 1.0, -0.0889174654647]
      - [-0.397006089525, -28.5137273889, 1.0, -0.0889512692506]
      - [-0.318164340787, -17.9016462737, 1.0, -0.100246738651]
      - [-0.268396173843, -21.2117058863, 1.0, -0.0859521259485]
      - [-0.355045412273, -19.9379250685, 1.0, -0.0956395164035]
      - [-0.463242456771, -22.3558387044, 1.0, -0.103684684214]
      - [-0.484522984704, -25.6719289708, 1.0, -0.102107443808]
      - [-0.348398198932, -22.0620154336, 1.0, -0.103434563012]
      - [-0.332120240709, -24.8200442509, 1.0, -0.0857122587942]
      - [-0.306325382465, -21.6064457153, 1.0, -0.105788353445]
      - [-0.237991046569, -15.1487306156, 1.0, -0.0839812511668]
      - [-0.255196604979, -18.7262471208, 1.0, -0.0871898682874]
      - [-0.439837957541, -22.5189497183, 1.0, -0.0939287777752]
      - [-0.363890950119, -24.3689519555, 1.0, -0.0887109146138]
      - [-0.258223138837, -21.2534455438, 1.0, -0.0893411892318]
      - [-0.315598339124, -27.6558494515, 1.0, -0.0971563242745]
      - [-0.368753313814, -23.6301060233, 1.0, -0.0847825404803]
      - [-0.373931171917, -25.692307128, 1.0, -0.0950118031065]
      - [-0.387566246184, -27.3129806464, 1.0, -0.100258917284]
      - [-0.393038164097, -23.5341063512, 1.0, -0.091957592345]
      - [-0.297518645501, -23.2306417608, 1.0, -0.0868693456155]
      - [-0.441715516406, -24.9564837622, 1.0, -0.105366007593]
      - [-0.468003459366, -26.9083586969, 1.0, -0.0901791621758]
      - [-0.261467286107, -21.4400047246, 1.0, -0.0837562271916]
      - [-0.420190330007, -23.6138735079, 1.0, -0.102719960746]
      - [-0.268196583034, -20.3638529826, 1.0, -0.0990535172763]
      - [-0.478127913206, -28.9871461846, 1.0, -0.112354554252]
      - [-0.355521213408, -27.479601285, 1.0, -0.104005462099]
      - [-0.459317221026, -23.2399766831, 1.0, -0.0948382400912]
      - [-0.367021562834, -23.9990730707, 1.0, -0.0865290534009]
      - [-0.416551588383, -19.5059284307, 1.0, -0.0918853508817]
      - [-0.356402215263, -22.6936759375, 1.0, -0.108372674321]
      - [-0.400036836877, -18.4201708225, 1.0, -0.0872379179806]
      - [-0.379092765981, -23.5468757369, 1.0, -0.0905562262947]
      - [-0.315791777489, -28.5138759419, 1.0, -0.0989577975146]
      - [-0.465440864705, -26.0532972737, 1.0, -0.109419094498]
      - [-0.443173815724, -28.4764594149, 1.0, -0.103796626167]
      - [-0.317466689774, -15.2156431669, 1.0, -0.0844689834126]
      - [-0.260615307452, -23.4372644031, 1.0, -0.0948949623375]
      - [-0.28370771863, -20.181262777, 1.0, -0.0872293914949]
      - [-0.272830178679, -24.6299807805, 1.0, -0.100831696928]
      - [-0.324061126051, -30.5483849451, 1.0, -0.102074658474]
      - [-0.271520868828, -27.5640427804, 1.0, -0.0961006283381]
      - [-0.343650464146, -15.8984199892, 1.0, -0.0871066238482]
      - [-0.472098214233, -25.2730314894, 1.0, -0.098505877443]
      - [-0.371936894619, -17.6856409715, 1.0, -0.0875134690492]
      - [-0.264500888422, -20.7230650194, 1.0, -0.0826473020908]
      - [-0.313781874489, -31.9620066622, 1.0, -0.110545959969]
      - [-0.407437077828, -22.4790452394, 1.0, -0.104574024184]
      - [-0.307005051368, -18.1894215152, 1.0, -0.0813579673484]
      - [-0.255582013872, -17.5912830294, 1.0, -0.0851276795298]
      - [-0.383350559066, -26.4987599932, 1.0, -0.107020686978]
      - [-0.466171817001, -30.4577914079, 1.0, -0.100240485173]
      - [-0.423185085793, -34.6356634157, 1.0, -0.110568719805]
      - [-0.439598684416, -19.9080443998, 1.0, -0.0917226002601]
      - [-0.364307161817, -21.5577903025, 1.0, -0.0901677549851]
      - [-0.280411578695, -18.830703606, 1.0, -0.0852555998467]
      - [-0.387474959553, -18.9151581448, 1.0, -0.0835773035039]
      - [-0.326995456312, -18.6778605571, 1.0, -0.0956698246258]
      - [-0.251165351931, -20.733474054, 1.0, -0.0890243436688]
      - [-0.350996057651, -23.9032175601, 1.0, -0.104765525281]
      - [-0.524806643453, -24.5500767016, 1.0, -0.107484210338]
      - [-0.341920750841, -20.3014173562, 1.0, -0.0839562680807]
      - [-0.336831637884, -19.0756411888, 1.0, -0.0856578407371]
      - [-0.399398782425, -22.6382441142, 1.0, -0.0989524756262]
      - [-0.383042267169, -18.4452522553, 1.0, -0.100306312456]
      - [-0.460211666024, -23.694600743, 1.0, -0.0976189619546]
      - [-0.412005200623, -25.6947531696, 1.0, -0.0918339372629]
      - [-0.277024050637, -23.2037832496, 1.0, -0.0859463439563]
      - [-0.379266094993, -24.032651237, 1.0, -0.0985446613993]
      - [-0.267336808276, -18.5675768372, 1.0, -0.0902597597199]
      - [-0.415527452307, -33.1016130739, 1.0, -0.105479993966]
      - [-0.410344659582, -24.3864025767, 1.0, -0.0865233744919]
      - [-0.206442876226, -17.0527705122, 1.0, -0.0823409348077]
      - [-0.409134797003, -18.225543917, 1.0, -0.0856048241344]
      - [-0.386093706371, -20.8522013977, 1.0, -0.0978688565203]
      - [-0.406270930865, -24.7885114872, 1.0, -0.1008950227]
      - [-0.381250875286, -25.0396522358, 1.0, -0.0896861796729]
      - [-0.428288118279, -27.6418756235, 1.0, -0.0948993713005]
      - [-0.403931765139, -21.8575041236, 1.0, -0.0845879135284]
      - [-0.38162676592, -24.6342344082, 1.0, -0.0991399278361]
      - [-0.261750919269, -18.7607358363, 1.0, -0.0855372622781]
      - [-0.389389501302, -17.0035253078, 1.0, -0.0818776193213]
      - [-0.458943764046, -29.6990922379, 1.0, -0.104093573923]
      - [-0.408810664512, -24.1151857721, 1.0, -0.0979270223894]
      - [-0.366324778279, -26.1633139637, 1.0, -0.110191614559]
      - [-0.453433663824, -28.1761929061, 1.0, -0.109762119641]
      - [-0.37593710631, -18.2853052939, 1.0, -0.0941244519101]
      - [-0.372136498514, -27.6839398901, 1.0, -0.0962184709877]
      - [-0.397764168555, -29.6977936876, 1.0, -0.101529797434]
      - [-0.341415491875, -24.9204223734, 1.0, -0.106134664549]
      - [-0.493712676573, -21.7895384581, 1.0, -0.1015603837]
      - [-0.270293408154, -23.0266344581, 1.0, -0.090556115484]
      - [-0.321131688625, -22.352540472, 1.0, -0.101113489422]
      - [-0.241559419784, -20.3055454758, 1.0, -0.0838061785623]
      - [-0.407900656463, -19.1563223941, 1.0, -0.0917144597264]
      - [-0.401457966417, -27.0057989784, 1.0, -0.0963739614433]
      - [-0.357339768987, -23.5809760297, 1.0, -0.0819881757904]
      - [-0.347480406886, -23.2112587139, 1.0, -0.0965778285373]
      - [-0.334081347187, -22.4259210829, 1.0, -0.0922511391988]
      - [-0.342137091121, -27.7342840771, 1.0, -0.0942065875546]
      - [-0.436861989475, -22.0668021762, 1.0, -0.097665217438]
      - [-0.438885756379, -19.8851744475, 1.0, -0.0941766821035]
      - [-0.357901106971, -30.9311858741, 1.0, -0.105956818617]
      - [-0.277983208429, -20.4086997673, 1.0, -0.0810051375148]
      - [-0.336611612915, -21.6923342866, 1.0, -0.108302735929]
      - [-0.370947526232, -25.2905258316, 1.0, -0.107353094261]
      - [-0.332618077106, -24.6562994528, 1.0, -0.099474930578]
      - [-0.428576216586, -24.7968992169, 1.0, -0.0912727835279]
      - [-0.421245338552, -17.5602018541, 1.0, -0.0875201517341]
      - [-0.32451890146, -24.8589989658, 1.0, -0.0918263127241]
      - [-0.249548805155, -26.2426488272, 1.0, -0.0935881360021]
      - [-0.490874649372, -29.7226835072, 1.0, -0.100781430579]
      - [-0.384997155319, -16.3879633156, 1.0, -0.086297027352]
      - [-0.280025291217, -22.7448212597, 1.0, -0.101036880467]
      - [-0.365615466574, -25.0854679762, 1.0, -0.0885977774776]
      - [-0.369542135637, -23.9867561759, 1.0, -0.0977673880183]
      - [-0.438999468751, -26.0757181626, 1.0, -0.0919777007577]
      - [-0.361268455024, -33.8931195902, 1.0, -0.106207776243]
      - [-0.350186217435, -21.6962040499, 1.0, -0.091065154789]
      - [-0.273534189284, -19.3797843171, 1.0, -0.0923416398225]
      - [-0.47671666607, -25.8582670986, 1.0, -0.104761825018]
      - [-0.399616075409, -34.6207138325, 1.0, -0.102245381805]
      - [-0.402981861997, -26.0402308767, 1.0, -0.0848601896223]
      - [-0.337899714209, -22.0098879826, 1.0, -0.0897343618279]
      - [-0.255628620544, -22.3018120266, 1.0, -0.0868887746907]
      - [-0.289000251254, -21.6304748749, 1.0, -0.0849028785985]
      - [-0.435991293035, -23.4177667019, 1.0, -0.098970478716]
      - [-0.2813448134, -29.301090116, 1.0, -0.101005907823]
      - [-0.323666961908, -25.830623647, 1.0, -0.105424559496]
      - [-0.467526302887, -33.0860087208, 1.0, -0.116725069208]
      - [-0.315225119424, -17.9506269832, 1.0, -0.0906468335446]
      - [-0.356675200735, -17.6410432702, 1.0, -0.0825012940809]
      - [-0.401176073417, -22.5227503664, 1.0, -0.0937447662221]
      - [-0.230054220963, -21.9175084001, 1.0, -0.0875267994863]
      - [-0.520354696246, -27.033961046, 1.0, -0.107259541089]
      - [-0.415350397311, -20.8601176271, 1.0, -0.105722746959]
      - [-0.308817222941, -23.9618664876, 1.0, -0.086289020578]
      - [-0.291947132772, -25.9892226876, 1.0, -0.0881292056523]
      - [-0.262831101344, -19.8800661771, 1.0, -0.086983435454]
      - [-0.350857910037, -26.9177702791, 1.0, -0.110231715476]
      - [-0.356465394731, -19.7232645919, 1.0, -0.0888168678835]
      - [-0.270426264204, -19.0681332704, 1.0, -0.082089473924]
      - [-0.469454890973, -30.3644119454, 1.0, -0.105005096399]
      - [-0.345267088078, -22.1499205939, 1.0, -0.0902619360042]
      - [-0.344385435759, -23.7118370915, 1.0, -0.0817978316546]
      - [-0.385125535013, -19.3464589078, 1.0, -0.10155815819]
      - [-0.369452752109, -27.30693842, 1.0, -0.102276146587]
      - [-0.380656159167, -24.2394822589, 1.0, -0.104551733281]
      - [-0.389679320736, -21.7308308424, 1.0, -0.0851610455938]
      - [-0.324177836243, -22.9435451557, 1.0, -0.0895573095684]
      - [-0.321138640228, -22.1871591706, 1.0, -0.106406650597]
      - [-0.322977127963, -25.9940983163, 1.0, -0.0827865335272]
      - [-0.467975394035, -28.4306076569, 1.0, -0.113304008151]
      - [-0.2906048012, -21.5221178523, 1.0, -0.0850615008825]
      - [-0.283241025417, -17.9121291699, 1.0, -0.0829759684619]
      - [-0.318071248677, -22.9098254722, 1.0, -0.0825871253825]
      - [-0.277129935786, -20.586686243, 1.0, -0.0893871571133]
      - [-0.330074720053, -27.1442227359, 1.0, -0.104211369481]
      - [-0.363625752304, -15.0371265927, 1.0, -0.0811942156589]
      - [-0.408245681519, -28.8840376296, 1.0, -0.0983691530667]
      - [-0.374337077656, -28.4438611225, 1.0, -0.0997062007998]
      - [-0.369251750122, -22.2133732098, 1.0, -0.0996606260172]
      - [-0.351596882709, -20.8570918431, 1.0, -0.0854432075639]
      - [-0.426246145069, -23.4143688602, 1.0, -0.093264552786]
      - [-0.296703241581, -20.2056848346, 1.0, -0.0802405984711]
      - [-0.343283211528, -18.7143511808, 1.0, -0.0799049772762]
      - [-0.452834105734, -26.5206252793, 1.0, -0.100918264706]
      - [-0.4672901489, -28.5598227756, 1.0, -0.108520630868]
      - [-0.356860580865, -27.822790017, 1.0, -0.0993349464681]
      - [-0.389303523361, -22.3177838953, 1.0, -0.095458588728]
      - [-0.29389913528, -23.264989944, 1.0, -0.0946018630506]
      - [-0.39976767937, -23.6847842876, 1.0, -0.099700275283]
      - [-0.282439515821, -20.5960591163, 1.0, -0.0920971428012]
      - [-0.423101161455, -23.2574642758, 1.0, -0.0995695995176]
      - [-0.26848417404, -22.6061240309, 1.0, -0.0974782544604]
      - [-0.369698786588, -19.7425222758, 1.0, -0.0885735228009]
      - [-0.352011220658, -20.8282557532, 1.0, -0.109907120801]
      - [-0.255513848852, -19.5321614596, 1.0, -0.0847351092303]
      - [-0.290371349485, -26.5089156002, 1.0, -0.113851906479]
      - [-0.406092167518, -21.0706787585, 1.0, -0.0935376573017]
      - [-0.274658280981, -21.755211198, 1.0, -0.0895896656654]
      - [-0.335315689654, -20.5126496489, 1.0, -0.100332084153]
      - [-0.3612120251, -22.7306222453, 1.0, -0.0836402638861]
      - [-0.438618910232, -22.4805106397, 1.0, -0.103607904535]
      - [-0.49921823031, -22.1097584783, 1.0, -0.109061763302]
      - [-0.325661309925, -26.9813797754, 1.0, -0.0984101560167]
      - [-0.350550149458, -22.7716210612, 1.0, -0.108187100548]
      - [-0.31111039133, -29.2523180226, 1.0, -0.11573085634]
      - [-0.43911336441, -21.9951899213, 1.0, -0.0881577213015]
      - [-0.318149328561, -22.9269499771, 1.0, -0.0874589671699]
      - [-0.370326140723, -19.2092097342, 1.0, -0.087713679374]
      - [-0.417907890173, -20.9290823582, 1.0, -0.0984174236899]
      - [-0.384742797678, -19.6288565786, 1.0, -0.0856839109262]
      - [-0.246996642288, -18.4282160838, 1.0, -0.0981946302535]
      - [-0.408385500583, -21.1467669848, 1.0, -0.0934567639044]
      - [-0.391949653238, -20.5224055859, 1.0, -0.098892107254]
      - [-0.381242908219, -18.7309338597, 1.0, -0.0901567821518]
      - [-0.322194577936, -23.2673112262, 1.0, -0.091210807722]
      - [-0.476636484085, -28.4167469757, 1.0, -0.106690488141]
      - [-0.427623075755, -25.217569699, 1.0, -0.0916260627561]
      - [-0.553626951388, -34.3375799913, 1.0, -0.112504534962]
      - [-0.332818705483, -17.0394133425, 1.0, -0.0889469777462]
      - [-0.465233097265, -25.5578568679, 1.0, -0.0983583315591]
      - [-0.37317620201, -25.2298271913, 1.0, -0.0939754131499]
      - [-0.523211196965, -33.5902261165, 1.0, -0.109676004214]
      - [-0.43445973608, -21.7870157624, 1.0, -0.10887750409]
      - [-0.313963071805, -23.6939074056, 1.0, -0.10120237474]
      - [-0.497480967857, -20.742911731, 1.0, -0.110725135489]
      - [-0.393895090456, -28.6301175166, 1.0, -0.104587678498]
      - [-0.343824096053, -27.8077559247, 1.0, -0.106299256105]
      - [-0.352511199225, -26.0210481216, 1.0, -0.0971218701033]
      - [-0.304973173027, -17.4609940666, 1.0, -0.0952599623509]
      - [-0.459991843338, -25.7570577603, 1.0, -0.111126528662]
      - [-0.384295509336, -22.4517812447, 1.0, -0.0892982647305]
      - [-0.315936102336, -21.7814212041, 1.0, -0.103868284026]
      - [-0.364117275098, -25.7234272093, 1.0, -0.107846097916]
      - [-0.340311574514, -18.2836135181, 1.0, -0.0881965113997]
      - [-0.318160101591, -29.7150836324, 1.0, -0.0998198070909]
      - [-0.388900659522, -22.8494130802, 1.0, -0.091515700824]
      - [-0.449860527427, -19.7580104094, 1.0, -0.0938237538149]
      - [-0.417144387812, -22.0362046059, 1.0, -0.103798330551]
      - [-0.432867842153, -21.2486939871, 1.0, -0.106327786779]
      - [-0.457597362384, -24.3620753884, 1.0, -0.101302470461]
      - [-0.434930952152, -28.0635646597, 1.0, -0.0946620274136]
      - [-0.302703289098, -18.2946899761, 1.0, -0.0917857853463]
      - [-0.276300729536, -21.9836381809, 1.0, -0.09013075619]
      - [-0.378852988814, -26.3199669933, 1.0, -0.0990148408664]
      - [-0.408988685569, -26.0884291197, 1.0, -0.111986362098]
      - [-0.378402836819, -24.8463550133, 1.0, -0.0894543263154]
      - [-0.322013388357, -15.8330886583, 1.0, -0.088882502243]
      - [-0.259852368052, -19.3384906524, 1.0, -0.0980933650687]
      - [-0.464304850658, -20.6632692131, 1.0, -0.0923216717465]
      - [-0.441001844923, -22.8871510375, 1.0, -0.101720205227]
      - [-0.411707202813, -22.6196999802, 1.0, -0.0942278616821]
      - [-0.406287174774, -18.63068745, 1.0, -0.10185829678]
      - [-0.342048493508, -23.0282394734, 1.0, -0.0997255552392]
      - [-0.361304786923, -21.2636638297, 1.0, -0.0836949730177]
      - [-0.371582081083, -22.5314757885, 1.0, -0.0993941094253]
      - [-0.408686184565, -20.3026155182, 1.0, -0.0893697211196]
      - [-0.467264304041, -25.6496113569, 1.0, -0.102080893607]
      - [-0.443602531883, -22.5265062871, 1.0, -0.100149198734]
      - [-0.376267372469, -20.6503541205, 1.0, -0.0938502656997]
      - [-0.425570147801, -29.249463207, 1.0, -0.0997061267168]
      - [-0.449631102418, -20.4952476795, 1.0, -0.0952660934442]
      - [-0.290316227363, -20.6042588365, 1.0, -0.0903354398769]
      - [-0.384026603551, -22.8874881194, 1.0, -0.0910646033885]
      - [-0.318626468934, -22.8896225488, 1.0, -0.10407733642]
      - [-0.238666659061, -20.865493948, 1.0, -0.0836055129646]
      - [-0.359342832124, -20.8845852675, 1.0, -0.0837690053808]
      - [-0.362072888634, -22.0093470324, 1.0, -0.0977957427197]
      - [-0.41863935553, -24.0695951193, 1.0, -0.103999976874]
      - [-0.294190395907, -20.4437237635, 1.0, -0.0856331981539]
      - [-0.327476308751, -22.207370006, 1.0, -0.0903077732242]
      - [-0.417637425365, -25.6378133151, 1.0, -0.0888115324527]
      - [-0.525998298619, -22.2347451771, 1.0, -0.109284283145]
      - [-0.412821935545, -19.0992264274, 1.0, -0.0971052070922]
      - [-0.351537725591, -32.3085689219, 1.0, -0.111569173674]
      - [-0.429333235403, -27.6109893767, 1.0, -0.105183293061]
      - [-0.530002381074, -22.8050058587, 1.0, -0.111046433351]
      - [-0.371321062476, -28.7742131319, 1.0, -0.106656040434]
      - [-0.48504345925, -26.7077811791, 1.0, -0.0997231732009]
      - [-0.248999118874, -22.8847679849, 1.0, -0.0934465563846]
      - [-0.390236024214, -23.8334771735, 1.0, -0.093639158563]
      - [-0.530015373698, -27.9342498601, 1.0, -0.114974998433]
      - [-0.359863738191, -20.6834301153, 1.0, -0.090806115364]
      - [-0.371009563701, -20.4829844711, 1.0, -0.0981955636954]
      - [-0.316025386691, -25.9423866508, 1.0, -0.108762440396]
      - [-0.223094404313, -18.118491633, 1.0, -0.0868427166703]
      - [-0.339330723232, -29.6627933969, 1.0, -0.102037567387]
      - [-0.24249753974, -25.9603117481, 1.0, -0.0893401157339]
      - [-0.23299878805, -20.7120586645, 1.0, -0.08903695658]
      - [-0.358145799066, -23.2743720352, 1.0, -0.0906944574816]
      - [-0.456406206899, -26.1848563839, 1.0, -0.11048891574]
      - [-0.26943686306, -17.8066105033, 1.0, -0.0897043702426]
      - [-0.381619533499, -21.1804957587, 1.0, -0.0885990594295]
      - [-0.41951694025, -29.5018365535, 1.0, -0.107403958041]
      - [-0.296413379541, -26.7679183893, 1.0, -0.0905858125748]
      - [-0.447235847212, -23.2910421139, 1.0, -0.107521074435]
      - [-0.491270308044, -21.7489868059, 1.0, -0.108227586708]
      - [-0.34146436861, -18.9133018118, 1.0, -0.0913097513207]
      - [-0.315426190953, -21.7527098704, 1.0, -0.0819761242007]
      - [-0.330034526381, -22.2253825341, 1.0, -0.0914560820421]
      - [-0.354566925476, -27.8800978066, 1.0, -0.0999327451521]
      - [-0.5593587023, -31.878713841, 1.0, -0.109026784031]
      - [-0.384068872489, -16.6102840051, 1.0, -0.0860536533111]
      - [-0.266489062295, -27.2191556855, 1.0, -0.0921278762472]
      - [-0.487309009371, -27.3988305189, 1.0, -0.110844823693]
      - [-0.287167060611, -24.9604759422, 1.0, -0.0975899985694]
      - [-0.243267418701, -20.217331436, 1.0, -0.0893935341872]
      - [-0.391582824893, -22.0385221524, 1.0, -0.0832942957783]
      - [-0.287499652255, -23.5528265732, 1.0, -0.0976399197954]
      - [-0.370396286243, -27.4789816727, 1.0, -0.0948388502668]
      - [-0.354150054419, -19.4307752137, 1.0, -0.0974084230962]
      - [-0.489477313316, -27.5536343157, 1.0, -0.106348580087]
      - [-0.275359625059, -22.1128928522, 1.0, -0.0882555068066]
      - [-0.365091276424, -21.3384397327, 1.0, -0.10659672236]
      - [-0.292124140598, -23.724985366, 1.0, -0.0863812177226]
      - [-0.475190912251, -33.3058258351, 1.0, -0.112540537228]
      - [-0.460469586637, -25.744948388, 1.0, -0.0997888421943]
      - [-0.43198858102, -21.1727680565, 1.0, -0.0986147781084]
      - [-0.300965246872, -17.2989029706, 1.0, -0.0877471931848]
      - [-0.329744391732, -26.5446068222, 1.0, -0.106856030419]
      - [-0.467963064579, -24.2072606534, 1.0, -0.102446883889]
      - [-0.389003797455, -21.5810617565, 1.0, -0.0864675244843]
      - [-0.234715462594, -22.3293277082, 1.0, -0.0854432210975]
      - [-0.35805282641, -21.7107345043, 1.0, -0.0885356160832]
      - [-0.292704465534, -22.470732034, 1.0, -0.10803219337]
      - [-0.356932832684, -25.212541604, 1.0, -0.0887667266267]
      - [-0.254722578368, -19.0816858021, 1.0, -0.0835407886383]
      - [-0.377379731795, -22.8974654614, 1.0, -0.0958199619601]
      - [-0.284733739978, -32.7880926652, 1.0, -0.100991777794]
      - [-0.336417169869, -23.8340450126, 1.0, -0.104812540727]
      - [-0.275532367125, -19.1729684316, 1.0, -0.0926818539965]
      - [-0.348785293151, -20.3992555662, 1.0, -0.0926552235826]
      - [-0.259514639749, -26.1170741865, 1.0, -0.0868186318082]
      - [-0.47385934641, -25.090175004, 1.0, -0.0941909295518]
      - [-0.37937639905, -30.0914353723, 1.0, -0.109087035061]
      - [-0.353754672031, -26.1636352513, 1.0, -0.103748889578]
      - [-0.530611516244, -29.0392820544, 1.0, -0.110986481516]
      - [-0.393125720538, -23.7289648995, 1.0, -0.10738370471]
      - [-0.531631295578, -23.0669680444, 1.0, -0.107711648899]
      - [-0.328879590545, -25.512665402, 1.0, -0.0937429004842]
      - [-0.34068442418, -20.1098020417, 1.0, -0.0871912799939]
      - [-0.29223482137, -31.7240080593, 1.0, -0.0975525888164]
      - [-0.262857021755, -22.4910720953, 1.0, -0.0918827190006]
      - [-0.228163669574, -19.2681425346, 1.0, -0.0835064282814]
      - [-0.394980221858, -22.2728174173, 1.0, -0.0995880628993]
      - [-0.345751026902, -19.6557388067, 1.0, -0.0905365814147]
      - [-0.410868546652, -25.0959388532, 1.0, -0.101461041484]
      - [-0.559693888776, -24.8617741442, 1.0, -0.1120473737]
      - [-0.257424758343, -24.5407778667, 1.0, -0.0904751175394]
      - [-0.290351919044, -27.5585123257, 1.0, -0.0959976071297]
      - [-0.305295724436, -17.5185831961, 1.0, -0.0903807443525]
      - [-0.276797438534, -25.3313833201, 1.0, -0.0962499378072]
      - [-0.498726171836, -28.692739225, 1.0, -0.106039110438]
      - [-0.374792157489, -23.4489131353, 1.0, -0.0958249904562]
      - [-0.448416779194, -28.3365934488, 1.0, -0.110912044551]
      - [-0.360313336313, -21.4864945089, 1.0, -0.099637372706]
      - [-0.393884225828, -23.6788698168, 1.0, -0.0966336695233]
      - [-0.498777287828, -24.9694554443, 1.0, -0.106097584814]
      - [-0.413303454173, -24.4126985626, 1.0, -0.101792095802]
      - [-0.49571264601, -21.4981940284, 1.0, -0.104320609658]
      - [-0.361358680475, -23.4712771029, 1.0, -0.108482707245]
      - [-0.38861717108, -27.3779130878, 1.0, -0.10612078484]
      - [-0.355669454858, -30.6641496629, 1.0, -0.104901826518]
      - [-0.492155574898, -26.1627986258, 1.0, -0.0978469159139]
      - [-0.345732347423, -29.5905626413, 1.0, -0.1022185388]
      - [-0.416969919476, -20.4339871033, 1.0, -0.0858478010284]
      - [-0.255581094609, -27.5277344279, 1.0, -0.0940447803709]
      - [-0.351339740924, -26.0202752547, 1.0, -0.109539800885]
      - [-0.398440772066, -20.9088630332, 1.0, -0.0985451366648]
      - [-0.307843817706, -23.6249721027, 1.0, -0.0798968128189]
      - [-0.378128245845, -26.1526257432, 1.0, -0.0822266647339]
      - [-0.386054119923, -24.3638661705, 1.0, -0.0928059593444]
      - [-0.379811708127, -32.2754180331, 1.0, -0.114648604096]
      - [-0.254104187533, -26.0809555082, 1.0, -0.0865382611081]
      - [-0.395888802846, -23.7979401769, 1.0, -0.100811230791]
      - [-0.386908167898, -25.3594858113, 1.0, -0.0869292626685]
      - [-0.254884984442, -23.0630997833, 1.0, -0.0880713538213]
      - [-0.369917824387, -20.9174085447, 1.0, -0.0803481530313]
      - [-0.427452246447, -22.0325289926, 1.0, -0.0882246228781]
      - [-0.304757370309, -22.8769921605, 1.0, -0.0933064631099]
      - [-0.287528069825, -23.664641625, 1.0, -0.089316039119]
      - [-0.431081731911, -23.6070476382, 1.0, -0.100320771793]
      - [-0.337126024204, -19.238012263, 1.0, -0.0986892987422]
      - [-0.341473184872, -19.7540479838, 1.0, -0.0793029002214]
      - [-0.387862377855, -24.1765250343, 1.0, -0.103990842796]
      - [-0.390252397984, -23.0048317742, 1.0, -0.0864679352771]
      - [-0.41069101229, -21.3966396903, 1.0, -0.0871205922257]
      - [-0.336871195447, -22.0588760619, 1.0, -0.10607869428]
      - [-0.28105310564, -25.7235869762, 1.0, -0.0857412870031]
      - [-0.361849999423, -26.9437630821, 1.0, -0.105654004954]
      - [-0.410831597089, -19.9592802233, 1.0, -0.0839765378952]
      - [-0.287096161626, -24.1866077332, 1.0, -0.0919243103463]
      - [-0.507465326208, -30.297968444, 1.0, -0.109371320757]
      - [-0.307975511252, -22.3270705822, 1.0, -0.0862192744429]
      - [-0.354428716354, -20.9363032092, 1.0, -0.0966783342759]
      - [-0.348333450559, -19.545693655, 1.0, -0.0824391743687]
      - [-0.403739633687, -21.6367285224, 1.0, -0.0907370730373]
      - [-0.369228252333, -21.2295086937, 1.0, -0.0835594593056]
      - [-0.395757760957, -15.900240578, 1.0, -0.0886195620056]
      - [-0.334080090919, -24.0422417207, 1.0, -0.100403153772]
      - [-0.473155383379, -27.9405049582, 1.0, -0.106180966926]
      - [-0.306027199306, -26.8175226307, 1.0, -0.101691294716]
      - [-0.279534190804, -32.0346248008, 1.0, -0.104082458404]
      - [-0.270858172643, -20.6312592353, 1.0, -0.0893848329419]
      - [-0.244888248684, -25.7710111447, 1.0, -0.0847067445589]
      - [-0.319246136123, -23.414686306, 1.0, -0.0969611393731]
      - [-0.39797420202, -26.1967193687, 1.0, -0.103332634135]
      - [-0.287786455963, -23.8877759038, 1.0, -0.0939440474667]
      - [-0.362230154061, -27.5441288563, 1.0, -0.0982615272861]
      - [-0.435694681378, -25.49065556, 1.0, -0.102613319112]
      - [-0.348471949831, -28.621887188, 1.0, -0.108388991984]
      - [-0.285898462551, -19.3219025585, 1.0, -0.102044782148]
      - [-0.315304047215, -20.1887306978, 1.0, -0.0917883661188]
      - [-0.31844248999, -25.5987421465, 1.0, -0.0967426648187]
      - [-0.322149993894, -21.2373979921, 1.0, -0.0882131404633]
      - [-0.423367257507, -25.4166805507, 1.0, -0.0873090400331]
      - [-0.413028102611, -22.6461676283, 1.0, -0.103009374848]
      - [-0.394770928065, -17.1385624107, 1.0, -0.0805154059826]
      - [-0.277139039883, -19.6722639985, 1.0, -0.0855670960929]
      - [-0.255698822351, -18.4255977177, 1.0, -0.0911244605849]
      - [-0.226949011589, -24.4342472714, 1.0, -0.0822341983444]
      - [-0.328722791988, -16.8967237227, 1.0, -0.0925206792677]
      - [-0.363496273253, -20.7355508459, 1.0, -0.101090275499]
      - [-0.371348363104, -24.446983867, 1.0, -0.0928179991353]
      - [-0.327912836451, -17.2812613269, 1.0, -0.0803381317081]
      - [-0.307531311859, -22.0036156423, 1.0, -0.0916275747316]
      - [-0.332036802614, -25.6548506185, 1.0, -0.103905093111]
      - [-0.282692851024, -24.5521411763, 1.0, -0.0894862799227]
      - [-0.454285062382, -25.2503732995, 1.0, -0.106442322531]
      - [-0.26553989095, -24.5916192537, 1.0, -0.0938957417483]
      - [-0.416811719595, -22.4979169379, 1.0, -0.0838208189]
      - [-0.266499682933, -28.8949187562, 1.0, -0.0975688658792]
      - [-0.416478641622, -22.8862159591, 1.0, -0.107219728158]
      - [-0.271497504869, -22.0629121598, 1.0, -0.0978257402043]
      - [-0.416183039293, -21.3457835391, 1.0, -0.0956781728982]
      - [-0.417999708596, -29.0931505138, 1.0, -0.11465285306]
      - [-0.347019750883, -23.9456554098, 1.0, -0.0989825611933]
      - [-0.29508925493, -15.2499394177, 1.0, -0.0797015534633]
      - [-0.382616411448, -22.0793893966, 1.0, -0.0961765220408]
      - [-0.406159609823, -26.4462804176, 1.0, -0.0960866803975]
      - [-0.397146557933, -24.6359700691, 1.0, -0.0843305354185]
      - [-0.340946554707, -26.612283268, 1.0, -0.0991666197458]
      - [-0.392231777588, -21.3894851334, 1.0, -0.0885561665079]
      - [-0.225347442274, -21.5995799349, 1.0, -0.0829486749046]
      - [-0.228765217039, -24.7346825675, 1.0, -0.0808116778723]
      - [-0.358450318437, -22.3786472329, 1.0, -0.0868216130999]
      - [-0.277960216228, -23.1643189807, 1.0, -0.0946103288151]
      - [-0.363519910988, -24.5768194924, 1.0, -0.0831663867789]
      - [-0.347562167916, -21.793486269, 1.0, -0.0825561625712]
      - [-0.348744833078, -32.4423314413, 1.0, -0.105524331207]
      - [-0.387313451012, -25.2587973409, 1.0, -0.092988126533]
      - [-0.514287710646, -29.851552093, 1.0, -0.110790219626]
      - [-0.330305967293, -30.6819209654, 1.0, -0.0953401003624]
      - [-0.263978629483, -28.1197374411, 1.0, -0.0941210836885]
      - [-0.41997049482, -30.6078055703, 1.0, -0.106697444493]
      - [-0.259754743883, -22.9737445686, 1.0, -0.0904253013613]
      - [-0.331779080474, -18.6452740536, 1.0, -0.0837790580147]
      - [-0.265770435352, -25.9897863894, 1.0, -0.0891165797961]
      - [-0.344426808841, -23.7914943154, 1.0, -0.10856002615]
      - [-0.292746209035, -28.7388892727, 1.0, -0.102958384807]
      - [-0.322995034954, -20.8415186032, 1.0, -0.0989605365243]
      - [-0.45352222538, -23.1974636102, 1.0, -0.0976790560292]
      - [-0.251017818928, -24.417682738, 1.0, -0.0993705578054]
      - [-0.294640210392, -18.0071307278, 1.0, -0.0913007060929]
      - [-0.376327304954, -16.8614383864, 1.0, -0.0809245531694]
      - [-0.28391449931, -20.5610144552, 1.0, -0.097214536823]
      - [-0.340138039727, -26.7438537234, 1.0, -0.101547201907]
      - [-0.255808281891, -29.3506391875, 1.0, -0.0954499188458]
      - [-0.325256298055, -21.6674321651, 1.0, -0.0897482701102]
      - [-0.26770718349, -16.8034614665, 1.0, -0.0801961324048]
      - [-0.471617617189, -24.8958109097, 1.0, -0.0942653352729]
      - [-0.381311316858, -27.9339667425, 1.0, -0.104595812564]
      - [-0.320792544352, -24.5182375715, 1.0, -0.0953443659801]
      - [-0.267398472235, -20.6353878486, 1.0, -0.0880612133212]
      - [-0.270738179237, -23.2781728389, 1.0, -0.0862460801269]
      - [-0.404930907782, -21.2321248598, 1.0, -0.105622349563]
      - [-0.308972297956, -23.2614786472, 1.0, -0.0961654300359]
      - [-0.26957739898, -17.3970674218, 1.0, -0.0811920168287]
      - [-0.284656795404, -16.5785741175, 1.0, -0.0870108421899]
      - [-0.477711014581, -32.7964448483, 1.0, -0.112122995951]
      - [-0.227779709742, -22.5719549842, 1.0, -0.0894604052647]
      - [-0.439519940222, -30.8041595038, 1.0, -0.112684041775]
      - [-0.34951227712, -26.785848107, 1.0, -0.0953142004635]
      - [-0.279411925724, -29.5717616964, 1.0, -0.110833582518]
      - [-0.396357271255, -26.6615255578, 1.0, -0.107244623627]
      - [-0.334800317752, -24.2910963754, 1.0, -0.101370622255]
      - [-0.295017165374, -20.3855184579, 1.0, -0.0920476951227]
      - [-0.226495353042, -21.7778305852, 1.0, -0.0871070524144]
      - [-0.35450502761, -26.2221229308, 1.0, -0.10178976662]
      - [-0.33377976549, -22.7567031911, 1.0, -0.110853383034]
      - [-0.339540310316, -22.7001805072, 1.0, -0.0920726989972]
      - [-0.290307676905, -25.1911207926, 1.0, -0.0900317682762]
      - [-0.456932855649, -27.7487799479, 1.0, -0.102151825476]
      - [-0.36102898164, -21.2296815156, 1.0, -0.0925808565397]
      - [-0.38452982338, -25.4401830984, 1.0, -0.102335525582]
      - [-0.242423297091, -21.2411884311, 1.0, -0.0962222594788]
      - [-0.314018809618, -22.5883679722, 1.0, -0.0876086726284]
      - [-0.326726686168, -26.7619278917, 1.0, -0.0846696913082]
      - [-0.311844238947, -20.724745997, 1.0, -0.0823068838316]
      - [-0.341051840169, -31.2708571603, 1.0, -0.107991336487]
      - [-0.374069771711, -29.9034546345, 1.0, -0.0958622571206]
      - [-0.324237185413, -19.8501167621, 1.0, -0.0820958950938]
      - [-0.321920566074, -19.1823926339, 1.0, -0.0969448809182]
      - [-0.465406267998, -23.2659481546, 1.0, -0.0941928622386]
      - [-0.40921422814, -27.7104342196, 1.0, -0.107630289347]
      - [-0.324334089638, -18.4663484701, 1.0, -0.102365809538]
      - [-0.236058524092, -25.8222349209, 1.0, -0.0876855613175]
      - [-0.462422526478, -23.3084269273, 1.0, -0.0992915617322]
      - [-0.308211180277, -18.2947061055, 1.0, -0.0810537453408]
      - [-0.256489512587, -22.1162017217, 1.0, -0.0946180648474]
      - [-0.269831544714, -26.339437243, 1.0, -0.0929841080022]
      - [-0.272168344204, -20.5008254628, 1.0, -0.0866146135563]
      - [-0.402600806953, -21.4582977319, 1.0, -0.0874717028918]
      - [-0.394296993552, -29.3870101917, 1.0, -0.106406661415]
      - [-0.2949458606, -22.8206461433, 1.0, -0.0994874026743]
      - [-0.279966288103, -20.9553752505, 1.0, -0.0993599813711]
      - [-0.384153357812, -24.0087350294, 1.0, -0.0886927187032]
      - [-0.335292431284, -23.5464985737, 1.0, -0.0965370340786]
      - [-0.273934935289, -24.6161119525, 1.0, -0.103759499997]
      - [-0.353309761107, -21.4436191139, 1.0, -0.0960766258692]
      - [-0.332215763165, -23.5951538268, 1.0, -0.0903863809076]
      - [-0.428912951723, -25.9129559583, 1.0, -0.0982627176695]
      - [-0.43606788778, -26.7272856774, 1.0, -0.10654257048]
      - [-0.292815806731, -28.3756903212, 1.0, -0.0989753554272]
      - [-0.378609159348, -28.149275969, 1.0, -0.106334431131]
      - [-0.381344588677, -22.8579915895, 1.0, -0.100279180231]
      - [-0.454461815117, -28.2712074405, 1.0, -0.10182836518]
      - [-0.418527101541, -20.0187511339, 1.0, -0.104281817499]
      - [-0.453314299675, -27.7550342386, 1.0, -0.108009844297]
      - [-0.31168500216, -19.0368867413, 1.0, -0.0972228396849]
      - [-0.426771354813, -23.3134403693, 1.0, -0.105853513598]
      - [-0.404543544906, -23.3764687769, 1.0, -0.0916231977236]
      - [-0.278510232862, -19.392867561, 1.0, -0.101348319503]
      - [-0.46030107506, -25.8601490299, 1.0, -0.0948948487979]
      - [-0.374667236834, -17.6894647379, 1.0, -0.0876752490988]
      - [-0.304886919109, -25.9493190695, 1.0, -0.0952762962174]
      - [-0.348111733253, -25.3866731225, 1.0, -0.0998529865313]
      - [-0.391883379783, -18.9170672206, 1.0, -0.0919728020182]
      - [-0.271893846287, -26.9522275561, 1.0, -0.104125275751]
      - [-0.234349530448, -17.6581971324, 1.0, -0.0823056567049]
      - [-0.345528772421, -18.2494997258, 1.0, -0.0841166618722]
      - [-0.421112347724, -24.5470171336, 1.0, -0.0973877949669]
      - [-0.354663640138, -22.7123090905, 1.0, -0.0968475843047]
      - [-0.387173294896, -26.5470498761, 1.0, -0.100627322083]
      - [-0.397603180473, -22.5043835743, 1.0, -0.0999138001506]
      - [-0.308012438727, -23.2167924971, 1.0, -0.0937717741916]
      - [-0.49030133239, -30.6550939118, 1.0, -0.103008972647]
      - [-0.39810653752, -26.2559950937, 1.0, -0.113047152099]
      - [-0.386943902713, -28.8599112271, 1.0, -0.106144435939]
      - [-0.334398858306, -23.6831497647, 1.0, -0.0840910067488]
      - [-0.434093915696, -24.9400938748, 1.0, -0.0939450674658]
      - [-0.448604861864, -17.9259854818, 1.0, -0.0959696199939]
      - [-0.299281327953, -27.910036934, 1.0, -0.104124486534]
      - [-0.375221627887, -28.7868310429, 1.0, -0.107930725984]
      - [-0.43659030986, -22.4072166887, 1.0, -0.0888233925178]
      - [-0.392467704909, -21.6674352721, 1.0, -0.0982081432552]
      - [-0.433586204595, -24.8390734908, 1.0, -0.101620503917]
      - [-0.291930607361, -25.7349042413, 1.0, -0.0972226898821]
      - [-0.382839545128, -25.3346157548, 1.0, -0.0927085192621]
      - [-0.237090451336, -19.4701935933, 1.0, -0.0902128635932]
      - [-0.426476140823, -26.0185047622, 1.0, -0.105333651461]
      - [-0.31416684343, -30.4321858846, 1.0, -0.0985778387979]
      - [-0.369532340971, -24.7838725601, 1.0, -0.10768169453]
      - [-0.342101826104, -23.7692478278, 1.0, -0.0955421799782]
      - [-0.404552795635, -19.3105814595, 1.0, -0.0900981244935]
      - [-0.32706539197, -30.340921275, 1.0, -0.1150856165]
      - [-0.313260748247, -26.7468656965, 1.0, -0.112303219832]
      - [-0.266461362091, -23.1965083006, 1.0, -0.0851766114537]
      - [-0.334231767005, -22.1314416275, 1.0, -0.0891286756538]
      - [-0.309244209418, -20.8427883966, 1.0, -0.0948916594365]
      - [-0.33210089252, -25.9879411606, 1.0, -0.100541488155]
      - [-0.374204573366, -29.257292986, 1.0, -0.110678420265]
      - [-0.297505480929, -23.2955502422, 1.0, -0.0880500963938]
      - [-0.351507314238, -25.2266621456, 1.0, -0.101927442546]
      - [-0.414235640947, -35.4915149957, 1.0, -0.112495874419]
      - [-0.337058020964, -28.2192805978, 1.0, -0.110959984961]
      - [-0.327669168668, -22.290762985, 1.0, -0.089809643508]
      - [-0.373510891469, -22.3281575746, 1.0, -0.0826330560556]
      - [-0.347290665622, -21.7576616331, 1.0, -0.101210314474]
      - [-0.35015535744, -23.4373878653, 1.0, -0.0987892342612]
      - [-0.248780987929, -24.6470076608, 1.0, -0.0876689959954]
      - [-0.355544866275, -17.3598502003, 1.0, -0.093704190071]
      - [-0.340695066823, -26.5324722002, 1.0, -0.0981518304816]
      - [-0.468653701613, -27.9575915325, 1.0, -0.0978034102502]
      - [-0.355098318099, -18.3029471964, 1.0, -0.0931000651836]
      - [-0.312160249081, -24.4615092908, 1.0, -0.0851448635752]
      - [-0.423073956067, -26.7825283333, 1.0, -0.107522060334]
      - [-0.426815254675, -28.7856804192, 1.0, -0.0927300673127]
      - [-0.306353582495, -29.0613506651, 1.0, -0.104076273723]
      - [-0.344631170622, -25.6979218376, 1.0, -0.0899810704077]
      - [-0.384813475245, -23.0274288557, 1.0, -0.10775385185]
      - [-0.425874390021, -26.7074207268, 1.0, -0.0900784967042]
      - [-0.355583250418, -21.1389825653, 1.0, -0.0923501486217]
      - [-0.384569397426, -15.7579657192, 1.0, -0.0847119325206]
      - [-0.427478963026, -28.1684586322, 1.0, -0.107503084967]
      - [-0.423988063223, -23.0719930259, 1.0, -0.09158459115]
      - [-0.339827673178, -23.9970904832, 1.0, -0.0981371522597]
      - [-0.301411101186, -21.2974825441, 1.0, -0.0883550027668]
      - [-0.287448358463, -24.0622893595, 1.0, -0.0885738909691]
      - [-0.387276281915, -24.7529156775, 1.0, -0.100009573916]
      - [-0.261884980345, -19.3581308709, 1.0, -0.0891888949347]
      - [-0.385835830024, -25.4771147462, 1.0, -0.0953430311941]
      - [-0.343352755778, -25.8193702451, 1.0, -0.0894687547897]
      - [-0.313233551187, -29.0745777797, 1.0, -0.102801415741]
      - [-0.35624202985, -20.7475033109, 1.0, -0.0885361505825]
      - [-0.3971694836, -20.4806551278, 1.0, -0.0835452436617]
      - [-0.325149878361, -28.1051118956, 1.0, -0.107370295798]
      - [-0.313409361998, -23.8678817338, 1.0, -0.10108475452]
      - [-0.29802731028, -20.7560574057, 1.0, -0.100765302076]
      - [-0.416948413224, -23.3866042847, 1.0, -0.106222735517]
      - [-0.384170740117, -25.8011840026, 1.0, -0.090829719922]
      - [-0.440660502074, -24.9205421542, 1.0, -0.0969697611675]
      - [-0.446702003846, -25.5100332512, 1.0, -0.108906122517]
      - [-0.370171976469, -25.4744200212, 1.0, -0.100002804796]
      - [-0.35095338238, -24.8373970847, 1.0, -0.0894197020224]
      - [-0.516445489806, -24.8692197104, 1.0, -0.107343096336]
      - [-0.432061841749, -26.0072053208, 1.0, -0.100979390783]
      - [-0.234705852542, -24.3861291783, 1.0, -0.0874930627191]
      - [-0.257151142675, -25.056593462, 1.0, -0.0872088118445]
      - [-0.324347512375, -26.965455243, 1.0, -0.103103798123]
      - [-0.373529505528, -22.9355778711, 1.0, -0.0838605950223]
      - [-0.460021442468, -26.6343065917, 1.0, -0.0995355375641]
      - [-0.38559428541, -24.7205123509, 1.0, -0.107303923216]
      - [-0.540384922458, -26.6750985729, 1.0, -0.11355768118]
      - [-0.340832027261, -24.5281146774, 1.0, -0.0913103819413]
      - [-0.298388814322, -23.6092522411, 1.0, -0.100842181601]
      - [-0.305112153145, -27.4074758693, 1.0, -0.0964298373105]
      - [-0.288903477365, -26.1674232633, 1.0, -0.102651578072]
      - [-0.389287625995, -25.0285785978, 1.0, -0.103991687569]
      - [-0.427324542885, -25.4468163744, 1.0, -0.0969655946152]
      - [-0.34809263669, -25.1721513528, 1.0, -0.0980443205584]
      - [-0.391686440862, -26.846734471, 1.0, -0.100272719378]
      - [-0.334099034046, -20.3352664815, 1.0, -0.0946018841263]
      - [-0.367216649091, -23.458154704, 1.0, -0.0906334777082]
      - [-0.301898239072, -23.986358107, 1.0, -0.0857550812801]
      - [-0.483154112677, -25.1687202854, 1.0, -0.102291106797]
      - [-0.234748250938, -25.8940401466, 1.0, -0.0877351582846]
      - [-0.255297123562, -20.1926544276, 1.0, -0.0952712508325]
      - [-0.336081161112, -24.3474727205, 1.0, -0.091480345927]
      - [-0.413285775021, -23.5582112872, 1.0, -0.0994567292986]
      - [-0.370247064509, -23.6017912266, 1.0, -0.085716828082]
      - [-0.4867068758, -25.0803904816, 1.0, -0.105742507921]
      - [-0.367427875895, -26.426037814, 1.0, -0.102215486241]
      - [-0.381890685442, -19.2633586325, 1.0, -0.0942566208777]
      - [-0.405114258591, -26.2252808698, 1.0, -0.0979982994669]
      - [-0.41337036587, -27.6675158456, 1.0, -0.107145885539]
      - [-0.424122420787, -24.4874197525, 1.0, -0.10114985942]
      - [-0.303293171213, -20.2176762134, 1.0, -0.0903390353287]
      - [-0.25791229315, -17.7733531012, 1.0, -0.0896659362654]
      - [-0.326034470189, -25.2466467028, 1.0, -0.102652106817]
      - [-0.324751362566, -22.1150498304, 1.0, -0.0798881626699]
      - [-0.440656444601, -25.2945564194, 1.0, -0.101227871393]
      - [-0.240621560109, -24.4981780037, 1.0, -0.0831217087264]
      - [-0.340031352224, -22.301759239, 1.0, -0.0978256846643]
      - [-0.287303884085, -19.0309541599, 1.0, -0.0907712680196]
      - [-0.344431770945, -18.5539023029, 1.0, -0.0820085939012]
      - [-0.425328558537, -30.1404721695, 1.0, -0.106561624394]
      - [-0.406979299596, -32.9926449015, 1.0, -0.101486007878]
      - [-0.382915493362, -27.405075827, 1.0, -0.103730615044]
      - [-0.264572283876, -17.2409872923, 1.0, -0.086212084788]
      - [-0.378196549765, -29.4373730338, 1.0, -0.110633076052]
      - [-0.326805643071, -21.9504368258, 1.0, -0.0857884365644]
      - [-0.458403374148, -28.5421375356, 1.0, -0.101231819538]
      - [-0.362813290174, -25.1058207214, 1.0, -0.084505784283]
      - [-0.230698233546, -15.9584132123, 1.0, -0.0856404115248]
      - [-0.282248663282, -17.3805122252, 1.0, -0.0868443823429]
      - [-0.30221995611, -25.2491774663, 1.0, -0.103551652314]
      - [-0.332108165775, -24.1516043837, 1.0, -0.0898733099045]
      - [-0.33441776211, -23.1556279945, 1.0, -0.0973830178158]
      - [-0.287617618227, -25.1481923449, 1.0, -0.105368678464]
      - [-0.271222082976, -19.4983200724, 1.0, -0.0934371871451]
      - [-0.279303050581, -33.5098199291, 1.0, -0.104150300556]
      - [-0.346389375257, -18.2458699429, 1.0, -0.0907044285175]
      - [-0.325952982156, -20.9473823462, 1.0, -0.0865474415989]
      - [-0.363676805524, -30.898570865, 1.0, -0.107947085662]
      - [-0.436387285148, -29.9452659335, 1.0, -0.108727533075]
      - [-0.455418585884, -23.3260632274, 1.0, -0.0939618295284]
      - [-0.257469472451, -22.7750588888, 1.0, -0.0979423218285]
      - [-0.479724535698, -26.3626310168, 1.0, -0.106802703374]
      - [-0.339402981652, -26.8011153758, 1.0, -0.105634632675]
      - [-0.321015681327, -22.6211354069, 1.0, -0.0948872842644]
      - [-0.249437257505, -24.889460849, 1.0, -0.087039017629]
      - [-0.332741275797, -26.5584232129, 1.0, -0.0883504353359]
      - [-0.359162450834, -21.6173230858, 1.0, -0.0994607840105]
      - [-0.441966133992, -22.5832142829, 1.0, -0.0938790634924]
      - [-0.313127181015, -19.5062264815, 1.0, -0.0905110546802]
      - [-0.381139566868, -21.1357536709, 1.0, -0.086352176309]
      - [-0.440771632195, -22.435269304, 1.0, -0.0976544635116]
      - [-0.307005255754, -22.143740514, 1.0, -0.0918691316462]
      - [-0.353562553072, -22.1652819448, 1.0, -0.0998877399468]
      - [-0.448835122143, -24.3591611981, 1.0, -0.10155155541]
      - [-0.469157255742, -21.6654079707, 1.0, -0.105332112323]
      - [-0.422941705609, -19.9635209295, 1.0, -0.090330043213]
      - [-0.31309930482, -16.1029584296, 1.0, -0.0816860488014]
      - [-0.37623435007, -20.9870297098, 1.0, -0.0913605613643]
      - [-0.341831410922, -27.8870161271, 1.0, -0.0988208747841]
      - [-0.276482798759, -18.2641074455, 1.0, -0.0940395239254]
      - [-0.409272600718, -26.6467964521, 1.0, -0.100440699225]
      - [-0.302138505321, -28.8200699398, 1.0, -0.105698013595]
      - [-0.324603073929, -29.57307188, 1.0, -0.103599692464]
      - [-0.381887931316, -29.7865904851, 1.0, -0.107599889622]
      - [-0.376826712716, -22.0266054204, 1.0, -0.107755140189]
      - [-0.384586577272, -26.4131253212, 1.0, -0.0871275481475]
      - [-0.364555197829, -27.9096707426, 1.0, -0.105413737054]
      - [-0.46283349304, -24.8710832925, 1.0, -0.0985619035171]
      - [-0.265043132735, -21.2499968306, 1.0, -0.0858325667531]
      - [-0.42540592416, -22.6506574253, 1.0, -0.0978346885334]
      - [-0.377715696075, -22.5719630266, 1.0, -0.0837106198954]
      - [-0.281702771697, -24.4233028283, 1.0, -0.0849403861109]
      - [-0.356846675547, -18.1113742824, 1.0, -0.0868121850487]
      - [-0.36377645691, -21.4527997119, 1.0, -0.093093913107]
      - [-0.357744114407, -20.3851987805, 1.0, -0.0843952947914]
      - [-0.391803104923, -20.9039476293, 1.0, -0.0885088704531]
      - [-0.381773824243, -23.1747656054, 1.0, -0.0923693182327]
      - [-0.271076841, -27.0865673403, 1.0, -0.0990979839925]
      - [-0.329850859851, -26.5264096163, 1.0, -0.0876549875149]
      - [-0.378730315433, -26.0350012505, 1.0, -0.0895220486203]
      - [-0.446519355712, -21.3639440511, 1.0, -0.112944268269]
      - [-0.352693299968, -24.5392385511, 1.0, -0.0915607417771]
      - [-0.440048004562, -22.138939652, 1.0, -0.0905603527098]
      - [-0.440929550081, -22.3079762267, 1.0, -0.091113218745]
      - [-0.415646440545, -24.2833979643, 1.0, -0.0969726500056]
      - [-0.377716371028, -27.7713125307, 1.0, -0.100459242636]
      - [-0.365276972535, -22.7333974369, 1.0, -0.0907319538151]
      - [-0.240960434329, -23.211511389, 1.0, -0.0901983153753]
      - [-0.307476167602, -23.4682265319, 1.0, -0.0915918057112]
      - [-0.415093315091, -20.9839542295, 1.0, -0.0936438126933]
      - [-0.478350823704, -26.8447241907, 1.0, -0.101048889508]
      - [-0.445845654569, -26.5196600361, 1.0, -0.106980206578]
      - [-0.316077396616, -28.7858647868, 1.0, -0.107586913864]
      - [-0.514444277967, -34.6737459144, 1.0, -0.111393891552]
      - [-0.342615607974, -19.6906890159, 1.0, -0.080550479031]
      - [-0.440640573033, -20.3038166026, 1.0, -0.0916861569361]
      - [-0.423985279441, -19.8336255634, 1.0, -0.0952855761786]
      - [-0.35442320175, -24.4215748718, 1.0, -0.0854477269177]
      - [-0.380351818525, -26.4047321368, 1.0, -0.096153556004]
      - [-0.404779635548, -20.448766771, 1.0, -0.0832841014193]
      - [-0.240958497501, -23.0915549835, 1.0, -0.0944727585406]
      - [-0.348831014876, -23.5816611903, 1.0, -0.0935380839345]
      - [-0.276285071587, -15.7891063814, 1.0, -0.079722585296]
      - [-0.241583903386, -21.8319697181, 1.0, -0.0913867910618]
      - [-0.392129495239, -24.254379648, 1.0, -0.0903890438335]
      - [-0.453922315486, -26.7881928501, 1.0, -0.100885667778]
      - [-0.373626853606, -20.3535411569, 1.0, -0.0826069231992]
      - [-0.459211215107, -21.2063709537, 1.0, -0.0954070148732]
      - [-0.32848628539, -25.9937150596, 1.0, -0.0987316838084]
      - [-0.274741854523, -21.2632986962, 1.0, -0.0809479150788]
      - [-0.342035010274, -25.1373753447, 1.0, -0.102100177489]
      - [-0.32784232513, -22.9627927422, 1.0, -0.101604824581]
      - [-0.361841868075, -20.2543886124, 1.0, -0.0890633263985]
      - [-0.38253748642, -27.3488613529, 1.0, -0.0851124594911]
      - [-0.527526804165, -32.2454612532, 1.0, -0.113808908935]
      - [-0.337719125235, -25.4171009025, 1.0, -0.0973325426882]
      - [-0.272230645995, -19.9336342375, 1.0, -0.0948919841391]
      - [-0.455147978096, -29.4805789847, 1.0, -0.107382869285]
      - [-0.481182051773, -30.9523533688, 1.0, -0.106387556801]
      - [-0.284512713278, -22.8248813464, 1.0, -0.100756651121]
      B:
      - [-29.7212575793, 0.0]
      - [-21.2848833437, 0.0]
      - [-23.0203989292, 0.0]
      - [-26.5506331402, 0.0]
      - [-28.5758743373, 0.0]
      - [-26.5175025183, 0.0]
      - [-22.2784008122, 0.0]
      - [-23.3272051656, 0.0]
      - [-24.0275879005, 0.0]
      - [-21.9418786591, 0.0]
      - [-22.9508344111, 0.0]
      - [-23.6153149975, 0.0]
      - [-25.2179570408, 0.0]
      - [-27.4808821216, 0.0]
      - [-27.8116763379, 0.0]
      - [-29.3504756787, 0.0]
      - [-24.5920484263, 0.0]
      - [-23.5193791683, 0.0]
      - [-23.2384689901, 0.0]
      - [-25.7419829826, 0.0]
      - [-25.4631354504, 0.0]
      - [-25.3172868765, 0.0]
      - [-28.8004497558, 0.0]
      - [-28.4368546394, 0.0]
      - [-24.2293973529, 0.0]
      - [-23.9864085356, 0.0]
      - [-23.5276990194, 0.0]
      - [-31.8913027295, 0.0]
      - [-24.1142004234, 0.0]
      - [-26.3644974028, 0.0]
      - [-25.6850273566, 0.0]
      - [-25.204006671, 0.0]
      - [-26.0202204952, 0.0]
      - [-25.4171485705, 0.0]
      - [-26.3536601834, 0.0]
      - [-29.6271510882, 0.0]
      - [-25.7054982634, 0.0]
      - [-24.7973371879, 0.0]
      - [-27.3153039528, 0.0]
      - [-30.3116242348, 0.0]
      - [-24.6946445326, 0.0]
      - [-23.7247723914, 0.0]
      - [-21.8243362068, 0.0]
      - [-25.4258767288, 0.0]
      - [-23.237384578, 0.0]
      - [-25.6549845156, 0.0]
      - [-24.6636271427, 0.0]
      - [-27.5353959581, 0.0]
      - [-27.2051411981, 0.0]
      - [-24.0027721804, 0.0]
      - [-29.8632471983, 0.0]
      - [-27.7144725176, 0.0]
      - [-23.4445795963, 0.0]
      - [-22.4244942764, 0.0]
      - [-24.6921142315, 0.0]
      - [-24.1789851855, 0.0]
      - [-25.6750137496, 0.0]
      - [-29.5761497559, 0.0]
      - [-27.424239081, 0.0]
      - [-23.2336835755, 0.0]
      - [-22.7985028815, 0.0]
      - [-21.122693091, 0.0]
      - [-22.4475986519, 0.0]
      - [-27.9258525657, 0.0]
      - [-27.1104190023, 0.0]
      - [-24.899158726, 0.0]
      - [-26.8295926857, 0.0]
      - [-30.2398685761, 0.0]
      - [-25.105328471, 0.0]
      - [-23.0330770427, 0.0]
      - [-25.0031642208, 0.0]
      - [-23.6780940698, 0.0]
      - [-23.9982129684, 0.0]
      - [-21.6625916186, 0.0]
      - [-27.420486276, 0.0]
      - [-29.1517890962, 0.0]
      - [-25.946182663, 0.0]
      - [-24.2588841965, 0.0]
      - [-26.4830392683, 0.0]
      - [-24.6190691921, 0.0]
      - [-25.3287027368, 0.0]
      - [-30.6493457837, 0.0]
      - [-23.6142064184, 0.0]
      - [-22.3752136036, 0.0]
      - [-23.6356577182, 0.0]
      - [-25.4035964309, 0.0]
      - [-27.8493467618, 0.0]
      - [-22.2946113834, 0.0]
      - [-23.983421171, 0.0]
      - [-28.3007150467, 0.0]
      - [-30.3596562331, 0.0]
      - [-28.8315861632, 0.0]
      - [-27.4734291275, 0.0]
      - [-29.015376109, 0.0]
      - [-22.2886534299, 0.0]
      - [-21.6052301249, 0.0]
      - [-29.8422066573, 0.0]
      - [-29.2635757167, 0.0]
      - [-25.2866521801, 0.0]
      - [-23.1131167167, 0.0]
      - [-25.0569089986, 0.0]
      - [-20.7066299778, 0.0]
      - [-22.6051110846, 0.0]
      - [-29.289468088, 0.0]
      - [-26.1773601164, 0.0]
      - [-27.2386330771, 0.0]
      - [-26.6420717174, 0.0]
      - [-27.7667220922, 0.0]
      - [-30.4460105158, 0.0]
      - [-26.6953103172, 0.0]
      - [-28.3873591408, 0.0]
      - [-22.5321392595, 0.0]
      - [-28.3501172341, 0.0]
      - [-26.276002897, 0.0]
      - [-26.3005034945, 0.0]
      - [-28.8791839191, 0.0]
      - [-22.879963865, 0.0]
      - [-26.1231756632, 0.0]
      - [-26.7845333348, 0.0]
      - [-24.1154905021, 0.0]
      - [-26.0662666518, 0.0]
      - [-22.1920324624, 0.0]
      - [-29.0709594749, 0.0]
      - [-23.1554338967, 0.0]
      - [-22.1004262751, 0.0]
      - [-25.5484042902, 0.0]
      - [-21.6481849319, 0.0]
      - [-27.5601501036, 0.0]
      - [-25.6065457411, 0.0]
      - [-24.0887302663, 0.0]
      - [-23.5733714926, 0.0]
      - [-24.7355945732, 0.0]
      - [-27.7451611322, 0.0]
      - [-27.1072995744, 0.0]
      - [-27.7673794142, 0.0]
      - [-29.8063257763, 0.0]
      - [-24.9043404312, 0.0]
      - [-22.0203875705, 0.0]
      - [-28.9601238596, 0.0]
      - [-24.7389687833, 0.0]
      - [-28.3496617409, 0.0]
      - [-22.7983542601, 0.0]
      - [-22.0030945422, 0.0]
      - [-24.3042929321, 0.0]
      - [-24.85431198, 0.0]
      - [-28.0881477545, 0.0]
      - [-23.8176147197, 0.0]
      - [-23.8289917208, 0.0]
      - [-25.6359880586, 0.0]
      - [-24.4258477918, 0.0]
      - [-24.1726002527, 0.0]
      - [-24.5675130604, 0.0]
      - [-26.8341609527, 0.0]
      - [-26.9645091924, 0.0]
      - [-26.7157975442, 0.0]
      - [-28.1667661471, 0.0]
      - [-23.1631448158, 0.0]
      - [-25.3157694577, 0.0]
      - [-22.8757501048, 0.0]
      - [-26.6582496493, 0.0]
      - [-28.0186845321, 0.0]
      - [-22.977418348, 0.0]
      - [-23.0810725864, 0.0]
      - [-24.9250237902, 0.0]
      - [-28.7821008329, 0.0]
      - [-24.4950116865, 0.0]
      - [-29.3318779633, 0.0]
      - [-26.5171750546, 0.0]
      - [-23.6107983405, 0.0]
      - [-24.984038289, 0.0]
      - [-28.4896204984, 0.0]
      - [-26.2826782322, 0.0]
      - [-21.994128399, 0.0]
      - [-25.1261470075, 0.0]
      - [-22.6094519639, 0.0]
      - [-24.3372358732, 0.0]
      - [-22.0514072481, 0.0]
      - [-25.2202369368, 0.0]
      - [-22.4462607902, 0.0]
      - [-26.5173652231, 0.0]
      - [-22.922878364, 0.0]
      - [-22.239786076, 0.0]
      - [-22.2281227828, 0.0]
      - [-27.6362926785, 0.0]
      - [-24.9904010461, 0.0]
      - [-22.9790244578, 0.0]
      - [-24.262490673, 0.0]
      - [-25.056566233, 0.0]
      - [-24.6822546871, 0.0]
      - [-28.3158011394, 0.0]
      - [-23.5425751799, 0.0]
      - [-24.8295930761, 0.0]
      - [-21.7604637797, 0.0]
      - [-27.1936903737, 0.0]
      - [-28.4079629361, 0.0]
      - [-23.643883459, 0.0]
      - [-27.0915131559, 0.0]
      - [-24.5563222728, 0.0]
      - [-25.9959069503, 0.0]
      - [-25.6377442534, 0.0]
      - [-20.8924840105, 0.0]
      - [-32.6289994752, 0.0]
      - [-27.1431378183, 0.0]
      - [-29.4197688902, 0.0]
      - [-25.9599813693, 0.0]
      - [-29.1873488635, 0.0]
      - [-22.9497064119, 0.0]
      - [-24.1275730186, 0.0]
      - [-26.1503714261, 0.0]
      - [-27.1033328765, 0.0]
      - [-29.6034932892, 0.0]
      - [-27.4032030521, 0.0]
      - [-28.1910483116, 0.0]
      - [-24.6410265234, 0.0]
      - [-31.2506123301, 0.0]
      - [-27.6405506639, 0.0]
      - [-26.989777607, 0.0]
      - [-31.1860979744, 0.0]
      - [-25.2635272944, 0.0]
      - [-28.9168126988, 0.0]
      - [-29.2536171934, 0.0]
      - [-23.2416355032, 0.0]
      - [-22.0709793273, 0.0]
      - [-22.5511446751, 0.0]
      - [-25.3123854522, 0.0]
      - [-28.6987319737, 0.0]
      - [-27.3340725162, 0.0]
      - [-27.1870760294, 0.0]
      - [-24.4275781709, 0.0]
      - [-24.2743526408, 0.0]
      - [-27.3356773881, 0.0]
      - [-22.6094667723, 0.0]
      - [-28.0146912029, 0.0]
      - [-24.3740591232, 0.0]
      - [-22.499640104, 0.0]
      - [-24.2329183419, 0.0]
      - [-29.0491459629, 0.0]
      - [-26.2484068741, 0.0]
      - [-24.1850131208, 0.0]
      - [-26.4376287064, 0.0]
      - [-22.2005514361, 0.0]
      - [-32.3793243568, 0.0]
      - [-26.5518140087, 0.0]
      - [-25.144922332, 0.0]
      - [-23.6420403905, 0.0]
      - [-23.920651937, 0.0]
      - [-25.6181398092, 0.0]
      - [-27.8294355796, 0.0]
      - [-24.9380068838, 0.0]
      - [-31.8794156974, 0.0]
      - [-27.9409766461, 0.0]
      - [-22.0963715821, 0.0]
      - [-25.3459607209, 0.0]
      - [-29.5011176241, 0.0]
      - [-23.7625902627, 0.0]
      - [-25.1317385603, 0.0]
      - [-27.7341389278, 0.0]
      - [-23.4083215013, 0.0]
      - [-28.3008242124, 0.0]
      - [-28.2002700677, 0.0]
      - [-23.9182840348, 0.0]
      - [-25.7407734816, 0.0]
      - [-24.7941128056, 0.0]
      - [-22.8686875571, 0.0]
      - [-24.4396645625, 0.0]
      - [-26.7489609075, 0.0]
      - [-28.0744511032, 0.0]
      - [-27.2344275579, 0.0]
      - [-22.1427139867, 0.0]
      - [-25.7047364917, 0.0]
      - [-21.3324948541, 0.0]
      - [-22.8180065762, 0.0]
      - [-25.458532377, 0.0]
      - [-24.8492637581, 0.0]
      - [-22.7647598311, 0.0]
      - [-26.5838975097, 0.0]
      - [-21.6009702066, 0.0]
      - [-25.2027903514, 0.0]
      - [-28.0989278629, 0.0]
      - [-24.0107038374, 0.0]
      - [-23.2901589299, 0.0]
      - [-27.2141420866, 0.0]
      - [-25.9511182329, 0.0]
      - [-21.0575379257, 0.0]
      - [-27.8752731822, 0.0]
      - [-26.0335016588, 0.0]
      - [-27.6325149201, 0.0]
      - [-28.5131447166, 0.0]
      - [-24.4790373846, 0.0]
      - [-23.9350509375, 0.0]
      - [-25.1983988151, 0.0]
      - [-28.8069377003, 0.0]
      - [-22.1621506481, 0.0]
      - [-22.9474766129, 0.0]
      - [-28.27227056, 0.0]
      - [-27.6575980502, 0.0]
      - [-28.9085390169, 0.0]
      - [-21.3907175507, 0.0]
      - [-25.4908051514, 0.0]
      - [-21.4910117311, 0.0]
      - [-25.016120495, 0.0]
      - [-26.7848014057, 0.0]
      - [-26.6550232358, 0.0]
      - [-22.362257411, 0.0]
      - [-27.0257607898, 0.0]
      - [-23.2324675656, 0.0]
      - [-20.3768024384, 0.0]
      - [-30.7450763218, 0.0]
      - [-27.0736114913, 0.0]
      - [-20.8374633762, 0.0]
      - [-23.4569800351, 0.0]
      - [-30.2072918889, 0.0]
      - [-27.0104009754, 0.0]
      - [-31.9595515614, 0.0]
      - [-23.726676261, 0.0]
      - [-22.4809927581, 0.0]
      - [-22.1402346069, 0.0]
      - [-22.9872451953, 0.0]
      - [-23.8745822963, 0.0]
      - [-23.0057781257, 0.0]
      - [-27.5190092598, 0.0]
      - [-30.4482518135, 0.0]
      - [-23.5065964558, 0.0]
      - [-23.0917756112, 0.0]
      - [-24.6736713269, 0.0]
      - [-25.3582598679, 0.0]
      - [-26.9285042084, 0.0]
      - [-26.1769613766, 0.0]
      - [-24.0215842982, 0.0]
      - [-27.3568156825, 0.0]
      - [-22.5826440465, 0.0]
      - [-29.3526602991, 0.0]
      - [-22.9819657608, 0.0]
      - [-20.2350444763, 0.0]
      - [-22.9294002379, 0.0]
      - [-25.6601090476, 0.0]
      - [-26.7937317495, 0.0]
      - [-23.4860474982, 0.0]
      - [-27.5688259167, 0.0]
      - [-22.8407120936, 0.0]
      - [-27.4479129885, 0.0]
      - [-22.4568513178, 0.0]
      - [-23.9096960123, 0.0]
      - [-29.3786297691, 0.0]
      - [-24.7398233663, 0.0]
      - [-29.1371788603, 0.0]
      - [-31.3721039993, 0.0]
      - [-25.0271063081, 0.0]
      - [-26.5019051372, 0.0]
      - [-26.2722640294, 0.0]
      - [-27.4694901839, 0.0]
      - [-27.9391475447, 0.0]
      - [-24.5584962105, 0.0]
      - [-26.6179155823, 0.0]
      - [-22.2211978021, 0.0]
      - [-24.2221966915, 0.0]
      - [-25.2349088544, 0.0]
      - [-21.433757753, 0.0]
      - [-25.7227434021, 0.0]
      - [-24.2253969714, 0.0]
      - [-25.5868434135, 0.0]
      - [-25.2492001572, 0.0]
      - [-24.9573239821, 0.0]
      - [-26.6273468972, 0.0]
      - [-22.1744278534, 0.0]
      - [-28.4971721961, 0.0]
      - [-27.3826148363, 0.0]
      - [-26.6112409127, 0.0]
      - [-24.3846084508, 0.0]
      - [-23.9324564124, 0.0]
      - [-22.46129311, 0.0]
      - [-24.437671273, 0.0]
      - [-28.7872803945, 0.0]
      - [-21.5228043012, 0.0]
      - [-25.8905144249, 0.0]
      - [-24.3099208113, 0.0]
      - [-26.5209743789, 0.0]
      - [-24.8529403129, 0.0]
      - [-28.969718572, 0.0]
      - [-23.4690317728, 0.0]
      - [-24.7252755705, 0.0]
      - [-27.2428091453, 0.0]
      - [-30.0946085583, 0.0]
      - [-23.440576589, 0.0]
      - [-23.1648772627, 0.0]
      - [-22.413952419, 0.0]
      - [-22.2133993171, 0.0]
      - [-26.6805114031, 0.0]
      - [-28.9434853732, 0.0]
      - [-27.3230085487, 0.0]
      - [-30.1862327344, 0.0]
      - [-23.8999433086, 0.0]
      - [-20.8919892459, 0.0]
      - [-23.5456593566, 0.0]
      - [-23.8811107344, 0.0]
      - [-29.9046520453, 0.0]
      - [-26.4681494036, 0.0]
      - [-23.2754561324, 0.0]
      - [-24.018233004, 0.0]
      - [-23.9592913593, 0.0]
      - [-31.1690049889, 0.0]
      - [-23.9233926826, 0.0]
      - [-20.1697554103, 0.0]
      - [-29.0782470208, 0.0]
      - [-24.2909227471, 0.0]
      - [-21.604541925, 0.0]
      - [-26.6244874157, 0.0]
      - [-27.6923634519, 0.0]
      - [-26.815851941, 0.0]
      - [-21.377969342, 0.0]
      - [-23.0640070569, 0.0]
      - [-27.4453912234, 0.0]
      - [-22.1686877069, 0.0]
      - [-28.4851676499, 0.0]
      - [-21.5994863972, 0.0]
      - [-22.1042753981, 0.0]
      - [-22.3849168102, 0.0]
      - [-23.098574224, 0.0]
      - [-27.1065329038, 0.0]
      - [-21.168435803, 0.0]
      - [-27.1357122314, 0.0]
      - [-26.083673055, 0.0]
      - [-25.1440194193, 0.0]
      - [-21.422490752, 0.0]
      - [-25.9518709408, 0.0]
      - [-20.7377139432, 0.0]
      - [-20.7912119782, 0.0]
      - [-27.6573474767, 0.0]
      - [-30.6767903102, 0.0]
      - [-25.6703158587, 0.0]
      - [-25.668347551, 0.0]
      - [-23.7729479677, 0.0]
      - [-25.8217228467, 0.0]
      - [-23.7522753802, 0.0]
      - [-25.4456960633, 0.0]
      - [-26.3570886117, 0.0]
      - [-23.0859854073, 0.0]
      - [-29.0863184999, 0.0]
      - [-21.7226813427, 0.0]
      - [-30.3307387052, 0.0]
      - [-24.7142860475, 0.0]
      - [-22.2698968808, 0.0]
      - [-27.6271759689, 0.0]
      - [-23.4691321709, 0.0]
      - [-27.7611611595, 0.0]
      - [-28.0865074544, 0.0]
      - [-28.4959093789, 0.0]
      - [-27.8155072439, 0.0]
      - [-31.1866121098, 0.0]
      - [-24.6483225019, 0.0]
      - [-23.9954838754, 0.0]
      - [-25.2475915074, 0.0]
      - [-24.7759326007, 0.0]
      - [-22.8084823732, 0.0]
      - [-25.4260494015, 0.0]
      - [-23.9696834056, 0.0]
      - [-26.5809525612, 0.0]
      - [-23.0240994471, 0.0]
      - [-23.7621196745, 0.0]
      - [-29.7940855846, 0.0]
      - [-23.273400049, 0.0]
      - [-32.2490715058, 0.0]
      - [-24.0388138878, 0.0]
      - [-25.8064244546, 0.0]
      - [-25.6231401252, 0.0]
      - [-29.5436925668, 0.0]
      - [-28.2268610492, 0.0]
      - [-28.8048233229, 0.0]
      - [-29.2160688101, 0.0]
      - [-27.0054995262, 0.0]
      - [-28.2839838342, 0.0]
      - [-27.5524593657, 0.0]
      - [-24.887718961, 0.0]
      - [-29.7673955464, 0.0]
      - [-23.1448752924, 0.0]
      - [-26.851181673, 0.0]
      - [-29.8532146288, 0.0]
      - [-23.5191532109, 0.0]
      - [-26.057097327, 0.0]
      - [-25.425223389, 0.0]
      - [-25.2292529718, 0.0]
      - [-26.6194548698, 0.0]
      - [-26.2123265921, 0.0]
      - [-27.1738158443, 0.0]
      - [-24.5136754845, 0.0]
      - [-24.5935627462, 0.0]
      - [-26.1888957145, 0.0]
      - [-24.9925724812, 0.0]
      - [-28.2318830754, 0.0]
      - [-24.3032647729, 0.0]
      - [-22.7922071205, 0.0]
      - [-24.9531276389, 0.0]
      - [-25.2280261822, 0.0]
      - [-27.7910773261, 0.0]
      - [-24.0209034913, 0.0]
      - [-25.5149175831, 0.0]
      - [-26.0063366641, 0.0]
      - [-22.5591806945, 0.0]
      - [-28.5304945382, 0.0]
      - [-24.2268480116, 0.0]
      - [-27.6570586067, 0.0]
      - [-27.7064395867, 0.0]
      - [-25.1804749707, 0.0]
      - [-26.7610506044, 0.0]
      - [-26.5560793146, 0.0]
      - [-23.7239399111, 0.0]
      - [-22.6196045389, 0.0]
      - [-25.9933884859, 0.0]
      - [-21.2199900462, 0.0]
      - [-21.623551828, 0.0]
      - [-24.6200071012, 0.0]
      - [-25.7729451183, 0.0]
      - [-22.4964136367, 0.0]
      - [-23.8657172071, 0.0]
      - [-23.7579033749, 0.0]
      - [-31.0590649523, 0.0]
      - [-24.0762715889, 0.0]
      - [-27.9980078288, 0.0]
      - [-28.9421935335, 0.0]
      - [-29.8981196619, 0.0]
      - [-28.2257578767, 0.0]
      - [-27.6061234668, 0.0]
      - [-24.7565664704, 0.0]
      - [-24.2728851306, 0.0]
      - [-32.2913774674, 0.0]
      - [-23.6144975402, 0.0]
      - [-26.6085693711, 0.0]
      - [-26.6785860394, 0.0]
      - [-22.5687965492, 0.0]
      - [-27.6074204293, 0.0]
      - [-22.4543745438, 0.0]
      - [-21.3753549922, 0.0]
      - [-23.7598688005, 0.0]
      - [-28.2588849152, 0.0]
      - [-23.6212879756, 0.0]
      - [-25.3169845298, 0.0]
      - [-28.6024813107, 0.0]
      - [-25.3479777021, 0.0]
      - [-26.9099721686, 0.0]
      - [-27.9925310754, 0.0]
      - [-25.8068570508, 0.0]
      - [-22.1441109372, 0.0]
      - [-23.7658458315, 0.0]
      - [-26.8813038948, 0.0]
      - [-31.8199074129, 0.0]
      - [-23.2879384659, 0.0]
      - [-25.6570589901, 0.0]
      - [-28.7285583787, 0.0]
      - [-24.303078117, 0.0]
      - [-23.3906720935, 0.0]
      - [-22.40263549, 0.0]
      - [-26.6476088487, 0.0]
      - [-25.5877385674, 0.0]
      - [-24.5105630606, 0.0]
      - [-28.576974038, 0.0]
      - [-23.9149225505, 0.0]
      - [-30.2407168946, 0.0]
      - [-23.0894753984, 0.0]
      - [-31.4727790828, 0.0]
      - [-26.1671236649, 0.0]
      - [-26.4136792068, 0.0]
      - [-21.8777249962, 0.0]
      - [-27.9304830437, 0.0]
      - [-26.277731768, 0.0]
      - [-23.3845678376, 0.0]
      - [-21.9295255028, 0.0]
      - [-23.4760876716, 0.0]
      - [-28.6575909743, 0.0]
      - [-23.539369608, 0.0]
      - [-20.9581765331, 0.0]
      - [-23.7431414181, 0.0]
      - [-27.7685794841, 0.0]
      - [-27.5214659966, 0.0]
      - [-24.9406106947, 0.0]
      - [-22.9242629431, 0.0]
      - [-22.3074069414, 0.0]
      - [-26.1050488077, 0.0]
      - [-27.6260289179, 0.0]
      - [-26.7412765807, 0.0]
      - [-31.0780961224, 0.0]
      - [-29.5874035434, 0.0]
      - [-29.8571956038, 0.0]
      - [-26.1298697349, 0.0]
      - [-21.5546177467, 0.0]
      - [-27.8510127089, 0.0]
      - [-25.2108058913, 0.0]
      - [-22.4654643102, 0.0]
      - [-26.9449063855, 0.0]
      - [-22.1445976774, 0.0]
      - [-27.6667306589, 0.0]
      - [-32.128816965, 0.0]
      - [-24.0807460015, 0.0]
      - [-24.5453457879, 0.0]
      - [-24.0808928913, 0.0]
      - [-25.9099777342, 0.0]
      - [-28.1954557136, 0.0]
      - [-25.6152178076, 0.0]
      - [-27.7568038642, 0.0]
      - [-26.1363928144, 0.0]
      - [-25.3740470081, 0.0]
      - [-27.3987244363, 0.0]
      - [-27.79833639, 0.0]
      - [-28.3040850882, 0.0]
      - [-27.0879634974, 0.0]
      - [-29.405956864, 0.0]
      - [-29.0685319776, 0.0]
      - [-26.7634769653, 0.0]
      - [-25.5967952646, 0.0]
      - [-23.6375024132, 0.0]
      - [-25.0514228201, 0.0]
      - [-30.3855399279, 0.0]
      - [-24.6901506053, 0.0]
      - [-22.3721234851, 0.0]
      - [-22.5604416825, 0.0]
      - [-24.3184961372, 0.0]
      - [-31.3254448234, 0.0]
      - [-23.5213626761, 0.0]
      - [-25.8421066405, 0.0]
      - [-24.2543564867, 0.0]
      - [-25.1432245047, 0.0]
      - [-20.442000868, 0.0]
      - [-24.250794347, 0.0]
      - [-25.7884257098, 0.0]
      - [-23.5520927311, 0.0]
      - [-26.1450737583, 0.0]
      - [-26.570944985, 0.0]
      - [-20.7359000718, 0.0]
      - [-28.9476408741, 0.0]
      - [-22.9792937293, 0.0]
      - [-23.2278021466, 0.0]
      - [-28.5787805164, 0.0]
      - [-23.0268482228, 0.0]
      - [-26.9605631075, 0.0]
      - [-23.0449959039, 0.0]
      - [-22.8692760649, 0.0]
      - [-29.7600975781, 0.0]
      - [-22.6696359246, 0.0]
      - [-26.3826153434, 0.0]
      - [-22.4390389538, 0.0]
      - [-23.9458166671, 0.0]
      - [-22.0973748317, 0.0]
      - [-22.1938469917, 0.0]
      - [-26.6695661008, 0.0]
      - [-27.1677000901, 0.0]
      - [-27.8914041352, 0.0]
      - [-28.4353721901, 0.0]
      - [-22.7731746704, 0.0]
      - [-23.5459043191, 0.0]
      - [-25.951550209, 0.0]
      - [-28.2888789447, 0.0]
      - [-26.3567426682, 0.0]
      - [-26.0814867469, 0.0]
      - [-27.5586954908, 0.0]
      - [-28.3990393127, 0.0]
      - [-26.2712355612, 0.0]
      - [-23.9770309785, 0.0]
      - [-24.6008705755, 0.0]
      - [-23.1735076363, 0.0]
      - [-23.4838384503, 0.0]
      - [-27.8032118206, 0.0]
      - [-22.2397121345, 0.0]
      - [-21.0684970107, 0.0]
      - [-23.7368262995, 0.0]
      - [-22.4001747937, 0.0]
      - [-23.9888935563, 0.0]
      - [-26.8364484194, 0.0]
      - [-25.9207215348, 0.0]
      - [-21.0448176832, 0.0]
      - [-23.5574043472, 0.0]
      - [-28.2886539136, 0.0]
      - [-23.2603337542, 0.0]
      - [-27.9122572007, 0.0]
      - [-24.9577699087, 0.0]
      - [-22.8162233841, 0.0]
      - [-27.6780374221, 0.0]
      - [-26.5079597022, 0.0]
      - [-26.7206513354, 0.0]
      - [-23.6731688153, 0.0]
      - [-30.710655314, 0.0]
      - [-27.8090487268, 0.0]
      - [-20.8715122397, 0.0]
      - [-23.8257354079, 0.0]
      - [-25.2231043533, 0.0]
      - [-21.5955348421, 0.0]
      - [-26.6913481891, 0.0]
      - [-22.6578164997, 0.0]
      - [-21.9649787674, 0.0]
      - [-22.2066864047, 0.0]
      - [-22.6556689804, 0.0]
      - [-25.7618222718, 0.0]
      - [-23.6063708975, 0.0]
      - [-22.2550998671, 0.0]
      - [-30.7812051195, 0.0]
      - [-24.6582336138, 0.0]
      - [-32.3072811938, 0.0]
      - [-27.6862604324, 0.0]
      - [-26.136105959, 0.0]
      - [-28.521636875, 0.0]
      - [-23.6732794555, 0.0]
      - [-22.7453843589, 0.0]
      - [-25.3604710176, 0.0]
      - [-30.2930287282, 0.0]
      - [-27.8096258546, 0.0]
      - [-27.4356899843, 0.0]
      - [-24.7539884987, 0.0]
      - [-25.3861254891, 0.0]
      - [-23.9642162656, 0.0]
      - [-21.7435895899, 0.0]
      - [-26.6593905915, 0.0]
      - [-27.4935361097, 0.0]
      - [-26.3963189638, 0.0]
      - [-22.9101344987, 0.0]
      - [-20.1817447981, 0.0]
      - [-25.9192494133, 0.0]
      - [-28.9821585705, 0.0]
      - [-25.1341843844, 0.0]
      - [-23.9017294804, 0.0]
      - [-22.8990554782, 0.0]
      - [-28.8728346577, 0.0]
      - [-26.3877765635, 0.0]
      - [-21.7382838012, 0.0]
      - [-22.2478546514, 0.0]
      - [-30.2436033738, 0.0]
      - [-22.1645610789, 0.0]
      - [-30.0793185891, 0.0]
      - [-26.3999941833, 0.0]
      - [-26.8294533672, 0.0]
      - [-27.0093735322, 0.0]
      - [-25.9773561266, 0.0]
      - [-24.9592187868, 0.0]
      - [-22.5774704541, 0.0]
      - [-26.0271395156, 0.0]
      - [-27.3453948106, 0.0]
      - [-24.2406373865, 0.0]
      - [-24.9452507259, 0.0]
      - [-28.6988433565, 0.0]
      - [-25.8323732489, 0.0]
      - [-29.1918660912, 0.0]
      - [-24.2656469155, 0.0]
      - [-23.8259259354, 0.0]
      - [-23.3819906136, 0.0]
      - [-22.0819247131, 0.0]
      - [-30.4209246487, 0.0]
      - [-27.0475551052, 0.0]
      - [-21.9407693711, 0.0]
      - [-24.5359493845, 0.0]
      - [-25.5627514979, 0.0]
      - [-28.2227934023, 0.0]
      - [-25.3012065583, 0.0]
      - [-23.5369342943, 0.0]
      - [-25.582365364, 0.0]
      - [-21.4988482051, 0.0]
      - [-25.1613046878, 0.0]
      - [-23.0520549661, 0.0]
      - [-23.0382860872, 0.0]
      - [-23.2598546762, 0.0]
      - [-27.1737139887, 0.0]
      - [-26.0366770758, 0.0]
      - [-26.7732099889, 0.0]
      - [-24.1297750574, 0.0]
      - [-25.0893045336, 0.0]
      - [-27.4501474355, 0.0]
      - [-25.9587826246, 0.0]
      - [-23.8141990323, 0.0]
      - [-25.5211944379, 0.0]
      - [-28.8407599724, 0.0]
      - [-28.356315296, 0.0]
      - [-26.0554182938, 0.0]
      - [-26.4322230281, 0.0]
      - [-26.1038533462, 0.0]
      - [-27.6181405111, 0.0]
      - [-27.068841954, 0.0]
      - [-25.0818858827, 0.0]
      - [-28.5882551894, 0.0]
      - [-24.5033607644, 0.0]
      - [-27.9407976487, 0.0]
      - [-27.5669433209, 0.0]
      - [-22.4253132839, 0.0]
      - [-25.6551900163, 0.0]
      - [-27.8650719302, 0.0]
      - [-23.1274289471, 0.0]
      - [-27.0587583087, 0.0]
      - [-21.5350282307, 0.0]
      - [-22.2359852437, 0.0]
      - [-24.3262093094, 0.0]
      - [-27.9013621444, 0.0]
      - [-28.4258388097, 0.0]
      - [-27.1351392057, 0.0]
      - [-25.8697167771, 0.0]
      - [-29.0051871167, 0.0]
      - [-30.5963398512, 0.0]
      - [-29.2643906253, 0.0]
      - [-22.963672281, 0.0]
      - [-24.3629363799, 0.0]
      - [-25.1354908499, 0.0]
      - [-27.5591261634, 0.0]
      - [-27.7280091727, 0.0]
      - [-24.185923756, 0.0]
      - [-26.0765904353, 0.0]
      - [-26.0044585742, 0.0]
      - [-26.6947089335, 0.0]
      - [-24.2227885417, 0.0]
      - [-22.4471316561, 0.0]
      - [-26.6965852073, 0.0]
      - [-26.3689204086, 0.0]
      - [-28.4674046427, 0.0]
      - [-26.0804692121, 0.0]
      - [-25.4810574473, 0.0]
      - [-29.7037072859, 0.0]
      - [-29.3104830998, 0.0]
      - [-23.1585090769, 0.0]
      - [-24.4598296646, 0.0]
      - [-25.0223485861, 0.0]
      - [-26.5280364987, 0.0]
      - [-30.6538394838, 0.0]
      - [-24.2977383793, 0.0]
      - [-27.5335020866, 0.0]
      - [-30.6933636029, 0.0]
      - [-27.8461702124, 0.0]
      - [-25.3616526939, 0.0]
      - [-20.8380822488, 0.0]
      - [-25.0390225057, 0.0]
      - [-25.6418597105, 0.0]
      - [-25.4136311738, 0.0]
      - [-24.8922920403, 0.0]
      - [-26.7083696577, 0.0]
      - [-27.5135162288, 0.0]
      - [-25.5167600045, 0.0]
      - [-21.1501334149, 0.0]
      - [-29.9476421469, 0.0]
      - [-25.5223071346, 0.0]
      - [-25.8620512366, 0.0]
      - [-23.5767084935, 0.0]
      - [-28.8830197101, 0.0]
      - [-23.6760652176, 0.0]
      - [-25.1116251809, 0.0]
      - [-23.1767814519, 0.0]
      - [-26.4514689185, 0.0]
      - [-23.7666385544, 0.0]
      - [-25.0205205112, 0.0]
      - [-22.0058035647, 0.0]
      - [-23.1642378303, 0.0]
      - [-27.8989585229, 0.0]
      - [-23.5454706411, 0.0]
      - [-26.1048096971, 0.0]
      - [-24.3925498084, 0.0]
      - [-27.2216741977, 0.0]
      - [-23.8100145415, 0.0]
      - [-22.0467742914, 0.0]
      - [-28.5171731403, 0.0]
      - [-26.6936098816, 0.0]
      - [-26.6399072237, 0.0]
      - [-29.7134170154, 0.0]
      - [-23.8655807416, 0.0]
      - [-25.8606670313, 0.0]
      - [-28.5853049599, 0.0]
      - [-28.0300086595, 0.0]
      - [-24.6220175551, 0.0]
      - [-29.5859176317, 0.0]
      - [-28.6599310428, 0.0]
      - [-23.8344715869, 0.0]
      - [-22.8016040068, 0.0]
      - [-26.1092514918, 0.0]
      - [-22.9720900025, 0.0]
      - [-27.7727400231, 0.0]
      - [-30.6826873442, 0.0]
      - [-30.6011797816, 0.0]
      - [-24.5705217396, 0.0]
      - [-27.2170768711, 0.0]
      - [-26.8805625606, 0.0]
      - [-27.6794261714, 0.0]
      - [-27.0177489821, 0.0]
      - [-26.0392509554, 0.0]
      - [-26.0944523203, 0.0]
      - [-26.6485355592, 0.0]
      - [-26.1666552654, 0.0]
      - [-26.4255692389, 0.0]
      - [-23.3623138293, 0.0]
      - [-26.4423870417, 0.0]
      - [-23.1386366375, 0.0]
      - [-24.4000386227, 0.0]
      - [-24.4469085941, 0.0]
      - [-27.4470828535, 0.0]
      - [-22.1770246089, 0.0]
      - [-29.9807603888, 0.0]
      - [-26.5506396723, 0.0]
      - [-24.994935975, 0.0]
      - [-27.5836318775, 0.0]
      - [-26.8652970941, 0.0]
      - [-28.0966335387, 0.0]
      - [-24.3116329629, 0.0]
      - [-23.4772018644, 0.0]
      - [-26.6897634488, 0.0]
      - [-22.3530003102, 0.0]
      - [-26.538807753, 0.0]
      - [-22.9290929485, 0.0]
      - [-25.6076128976, 0.0]
      - [-25.1713296704, 0.0]
      - [-21.3784624868, 0.0]
      - [-30.1775168455, 0.0]
      - [-28.4461835664, 0.0]
      - [-27.2111524875, 0.0]
      - [-23.868065958, 0.0]
      - [-29.8676956457, 0.0]
      - [-22.5500792506, 0.0]
      - [-28.3395291974, 0.0]
      - [-23.1478082608, 0.0]
      - [-22.7335488988, 0.0]
      - [-22.766366054, 0.0]
      - [-28.8008177259, 0.0]
      - [-25.3159095485, 0.0]
      - [-26.2627989965, 0.0]
      - [-27.2045816593, 0.0]
      - [-24.6105726125, 0.0]
      - [-29.3031321544, 0.0]
      - [-25.5038890133, 0.0]
      - [-23.7763071462, 0.0]
      - [-27.7736664968, 0.0]
      - [-30.0877576873, 0.0]
      - [-24.8975623962, 0.0]
      - [-24.6487140409, 0.0]
      - [-29.0291572598, 0.0]
      - [-27.550981269, 0.0]
      - [-23.4270537207, 0.0]
      - [-24.0899585001, 0.0]
      - [-23.6581913986, 0.0]
      - [-25.6594973932, 0.0]
      - [-25.5142221589, 0.0]
      - [-22.7157202329, 0.0]
      - [-22.1127267271, 0.0]
      - [-24.6747085962, 0.0]
      - [-24.0096125451, 0.0]
      - [-26.4780578056, 0.0]
      - [-26.4158142315, 0.0]
      - [-29.3060833445, 0.0]
      - [-25.2823857084, 0.0]
      - [-21.1088901042, 0.0]
      - [-24.6122956914, 0.0]
      - [-27.2730276814, 0.0]
      - [-24.7416939937, 0.0]
      - [-25.6624969475, 0.0]
      - [-29.0182476304, 0.0]
      - [-27.9579511193, 0.0]
      - [-27.4237058967, 0.0]
      - [-30.0395826402, 0.0]
      - [-22.8683787257, 0.0]
      - [-27.7733912495, 0.0]
      - [-25.6923785099, 0.0]
      - [-22.2270119742, 0.0]
      - [-26.5258020333, 0.0]
      - [-22.8182229273, 0.0]
      - [-24.6341427522, 0.0]
      - [-21.6513545344, 0.0]
      - [-25.7513932239, 0.0]
      - [-22.3868188054, 0.0]
      - [-24.0238592207, 0.0]
      - [-25.7826300534, 0.0]
      - [-26.0170436969, 0.0]
      - [-22.9199204103, 0.0]
      - [-24.3842122302, 0.0]
      - [-30.2534594946, 0.0]
      - [-25.094444097, 0.0]
      - [-25.0139204616, 0.0]
      - [-24.6394290601, 0.0]
      - [-25.0033305548, 0.0]
      - [-26.4283839978, 0.0]
      - [-23.3508306868, 0.0]
      - [-22.3001757921, 0.0]
      - [-24.5397628761, 0.0]
      - [-23.9954611618, 0.0]
      - [-27.9803004926, 0.0]
      - [-28.047660957, 0.0]
      - [-28.0968054134, 0.0]
      - [-29.4976629832, 0.0]
      - [-21.3709402366, 0.0]
      - [-25.0921740287, 0.0]
      - [-25.6629081382, 0.0]
      - [-24.1891226788, 0.0]
      - [-24.3963882357, 0.0]
      - [-22.4326502524, 0.0]
      - [-24.8385416295, 0.0]
      - [-25.4786230847, 0.0]
      - [-20.3026284311, 0.0]
      - [-23.8542788127, 0.0]
      - [-24.1065058237, 0.0]
      - [-25.431184291, 0.0]
      - [-23.364705983, 0.0]
      - [-26.1855117628, 0.0]
      - [-26.8627957989, 0.0]
      - [-21.3818799899, 0.0]
      - [-27.1436141185, 0.0]
      - [-28.3041354929, 0.0]
      - [-25.2321964616, 0.0]
      - [-22.9184476118, 0.0]
      - [-30.7747688212, 0.0]
      - [-24.6549964762, 0.0]
      - [-24.0647659846, 0.0]
      - [-29.0434758024, 0.0]
      - [-27.1890913365, 0.0]
      - [-25.21610444, 0.0]
  without_fairing:
    parameters: [aero.without_fairing.cm_alpha_factor, aero.without_fairing.cm_damping_factor, aero.without_fairing.cm_delta_factor,
      cg.without_fairing.shift_m, inertia.without_fairing.inertia_zz_factor, mass.without_fairing.mass_factor,
      flight.mach, flight.altitude_m]
    nominal:
      trim: {alpha_rad: 0.0295301452327, delta_e_rad: -0.0037494376742, mach: 5.6, altitude_m: 21000.0,
        dynamic_pressure_pa: 103809.741211}
      A:
      - [-0.3632, -9.2644]
      - [1.0, -0.2039]
      B:
      - [-74.0901]
      - [-0.0355]
    vertices:
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0269071831089, delta_e_rad: -0.00648204940659, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.301428275162, -17.5316474249]
      - [1.0, -0.236935283331]
      B:
      - [-73.2848109181]
      - [-0.0412734424436]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.036672584221, delta_e_rad: -0.0088122238999, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.220936783143, -12.7736653655]
      - [1.0, -0.173759124867]
      B:
      - [-53.6699714004]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0233656338434, delta_e_rad: -0.00562304847569, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.323756295544, -20.1926750064]
      - [1.0, -0.25398719616]
      B:
      - [-84.4193047286]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0318473279189, delta_e_rad: -0.00764732077452, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.237302470783, -14.7239595427]
      - [1.0, -0.186251325351]
      B:
      - [-61.831090753]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0285696377459, delta_e_rad: -0.00687957936134, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.301428275162, -17.5138982252]
      - [1.0, -0.223153686913]
      B:
      - [-73.2742827525]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0389374499192, delta_e_rad: -0.00935094940408, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.220936783143, -12.7559283723]
      - [1.0, -0.163657663677]
      B:
      - [-53.6594583343]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0248094900864, delta_e_rad: -0.00596828114682, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.323756295544, -20.1748911497]
      - [1.0, -0.239210910464]
      B:
      - [-84.4087561164]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.033814590046, delta_e_rad: -0.00811554595119, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.237302470783, -14.7061877792]
      - [1.0, -0.175420793168]
      B:
      - [-61.820556163]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0269071831089, delta_e_rad: -0.00648204940659, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.272720820385, -15.8619667178]
      - [1.0, -0.236935283331]
      B:
      - [-66.3053051164]
      - [-0.0412734424436]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.036672584221, delta_e_rad: -0.0088122238999, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.199895184748, -11.5571258069]
      - [1.0, -0.173759124867]
      B:
      - [-48.5585455528]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0233656338434, delta_e_rad: -0.00562304847569, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.292922362635, -18.269563101]
      - [1.0, -0.25398719616]
      B:
      - [-76.3793709449]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0318473279189, delta_e_rad: -0.00764732077452, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.21470223547, -13.3216776815]
      - [1.0, -0.186251325351]
      B:
      - [-55.9424154432]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0285696377459, delta_e_rad: -0.00687957936134, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.272720820385, -15.8459079181]
      - [1.0, -0.223153686913]
      B:
      - [-66.2957796332]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0389374499192, delta_e_rad: -0.00935094940408, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.199895184748, -11.5410780511]
      - [1.0, -0.163657663677]
      B:
      - [-48.5490337311]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0248094900864, delta_e_rad: -0.00596828114682, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.292922362635, -18.2534729449]
      - [1.0, -0.239210910464]
      B:
      - [-76.3698269625]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.033814590046, delta_e_rad: -0.00811554595119, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.21470223547, -13.3055984669]
      - [1.0, -0.175420793168]
      B:
      - [-55.9328841475]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0258068362549, delta_e_rad: -0.000165564343794, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.301428275162, -0.282444083168]
      - [1.0, -0.236920904352]
      B:
      - [-70.2914672685]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0351722386043, delta_e_rad: -0.000195022484416, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.220936783143, -0.11695356737]
      - [1.0, -0.173744754304]
      B:
      - [-51.4778079427]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0224109883214, delta_e_rad: -0.000139786445249, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.323756295544, -0.33621616606]
      - [1.0, -0.253973797085]
      B:
      - [-80.9737809372]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0305456563063, delta_e_rad: -0.000167388818807, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.237302470783, -0.156194412345]
      - [1.0, -0.186237934193]
      B:
      - [-59.3074960573]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.027401219955, delta_e_rad: -0.000171734142777, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.301428275162, -0.261531717282]
      - [1.0, -0.223139307833]
      B:
      - [-70.2813701896]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0373442838407, delta_e_rad: -0.000199516722364, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.220936783143, -0.0960538397644]
      - [1.0, -0.163643292974]
      B:
      - [-51.4677257311]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0237957881202, delta_e_rad: -0.000145357542719, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.323756295544, -0.315263773131]
      - [1.0, -0.239197511308]
      B:
      - [-80.9636637832]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0324323909621, delta_e_rad: -0.000172025113624, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.237302470783, -0.135254747848]
      - [1.0, -0.175407401896]
      B:
      - [-59.2973926878]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0258068362549, delta_e_rad: -0.000165564343794, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.272720820385, -0.255544646676]
      - [1.0, -0.236920904352]
      B:
      - [-63.5970418143]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0351722386043, delta_e_rad: -0.000195022484416, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.199895184748, -0.105815132383]
      - [1.0, -0.173744754304]
      B:
      - [-46.5751595672]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0224109883214, delta_e_rad: -0.000139786445249, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.292922362635, -0.304195578816]
      - [1.0, -0.253973797085]
      B:
      - [-73.2619922765]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0305456563063, delta_e_rad: -0.000167388818807, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.21470223547, -0.141318754026]
      - [1.0, -0.186237934193]
      B:
      - [-53.6591630995]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.027401219955, delta_e_rad: -0.000171734142777, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.272720820385, -0.236623934683]
      - [1.0, -0.223139307833]
      B:
      - [-63.587906362]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0373442838407, delta_e_rad: -0.000199516722364, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.199895184748, -0.0869058550249]
      - [1.0, -0.163643292974]
      B:
      - [-46.5660375663]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0237957881202, delta_e_rad: -0.000145357542719, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.292922362635, -0.285238651881]
      - [1.0, -0.239197511308]
      B:
      - [-73.252838661]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0324323909621, delta_e_rad: -0.000172025113624, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.21470223547, -0.122373343291]
      - [1.0, -0.175407401896]
      B:
      - [-53.6500219557]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0266021117719, delta_e_rad: -0.00473076453008, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.301428275162, -17.5242757819]
      - [1.0, -0.236931296757]
      B:
      - [-99.2861333439]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0362578887762, delta_e_rad: -0.00643035863771, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.220936783143, -12.7663147112]
      - [1.0, -0.173755152844]
      B:
      - [-72.7285746919]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0231008631805, delta_e_rad: -0.00410223832764, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.323756295544, -20.1852878564]
      - [1.0, -0.25398347993]
      B:
      - [-114.415048926]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0314872738058, delta_e_rad: -0.00557825029636, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.237302470783, -14.7165913121]
      - [1.0, -0.186247621236]
      B:
      - [-83.8174721817]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.028245862815, delta_e_rad: -0.0050207556399, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.301428275162, -17.5060735616]
      - [1.0, -0.223149702392]
      B:
      - [-99.2757236264]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0384974131456, delta_e_rad: -0.0068232186542, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.220936783143, -12.7481270756]
      - [1.0, -0.16365369445]
      B:
      - [-72.7181792553]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0245284679314, delta_e_rad: -0.00435399635718, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.323756295544, -20.1670496445]
      - [1.0, -0.239207195901]
      B:
      - [-114.404619045]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0334324988247, delta_e_rad: -0.00591960077884, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.237302470783, -14.6983673057]
      - [1.0, -0.175417091323]
      B:
      - [-83.8070555993]
      - [-0.0305226372386]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0266021117719, delta_e_rad: -0.00473076453008, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.272720820385, -15.855297136]
      - [1.0, -0.236931296757]
      B:
      - [-89.8303111207]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0362578887762, delta_e_rad: -0.00643035863771, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.199895184748, -11.5504752149]
      - [1.0, -0.173755152844]
      B:
      - [-65.8020437689]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0231008631805, delta_e_rad: -0.00410223832764, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.292922362635, -18.2628794891]
      - [1.0, -0.25398347993]
      B:
      - [-103.5183776]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0314872738058, delta_e_rad: -0.00557825029636, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.21470223547, -13.3150111871]
      - [1.0, -0.186247621236]
      B:
      - [-75.8348557835]
      - [-0.0324106354183]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.028245862815, delta_e_rad: -0.0050207556399, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.272720820385, -15.8388284605]
      - [1.0, -0.223149702392]
      B:
      - [-89.8208928049]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0384974131456, delta_e_rad: -0.0068232186542, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.199895184748, -11.5340197351]
      - [1.0, -0.16365369445]
      B:
      - [-65.7926383739]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0245284679314, delta_e_rad: -0.00435399635718, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.292922362635, -18.2463782498]
      - [1.0, -0.239207195901]
      B:
      - [-103.508941041]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0334324988247, delta_e_rad: -0.00591960077884, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.21470223547, -13.2985228004]
      - [1.0, -0.175417091323]
      B:
      - [-75.8254312565]
      - [-0.0305226372386]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0257990445208, delta_e_rad: -0.000120837657994, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.301428275162, -0.282263222792]
      - [1.0, -0.236920802532]
      B:
      - [-96.2909070511]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0351630616471, delta_e_rad: -0.000142317029381, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.220936783143, -0.116797309023]
      - [1.0, -0.173744666405]
      B:
      - [-70.5345288962]
      - [-0.0302520445297]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0224044065285, delta_e_rad: -0.000101983160152, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.323756295544, -0.336039758282]
      - [1.0, -0.253973704705]
      B:
      - [-110.967638843]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0305377757091, delta_e_rad: -0.000122105355372, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.237302470783, -0.15603948709]
      - [1.0, -0.18623785312]
      B:
      - [-81.2919916145]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.027393138029, delta_e_rad: -0.00012533759652, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.301428275162, -0.261344095187]
      - [1.0, -0.223139208373]
      B:
      - [-96.28081181]
      - [-0.0388691642431]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0373348956696, delta_e_rad: -0.000145591759816, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.220936783143, -0.0958939550593]
      - [1.0, -0.163643208291]
      B:
      - [-70.524447665]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.023788944139, delta_e_rad: -0.000106045341393, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.323756295544, -0.315080316106]
      - [1.0, -0.239197420843]
      B:
      - [-110.957523604]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0324242922906, delta_e_rad: -0.000125483702466, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.237302470783, -0.135095509483]
      - [1.0, -0.175407323434]
      B:
      - [-81.2818894128]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0257990445208, delta_e_rad: -0.000120837657994, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.272720820385, -0.255381011098]
      - [1.0, -0.236920802532]
      B:
      - [-87.1203444748]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0351630616471, delta_e_rad: -0.000142317029381, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.199895184748, -0.105673755783]
      - [1.0, -0.173744666405]
      B:
      - [-63.8169547156]
      - [-0.0302520445297]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0224044065285, delta_e_rad: -0.000101983160152, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.292922362635, -0.304035971779]
      - [1.0, -0.253973704705]
      B:
      - [-100.399292286]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0305377757091, delta_e_rad: -0.000122105355372, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.21470223547, -0.141178583558]
      - [1.0, -0.18623785312]
      B:
      - [-73.549897175]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.027393138029, delta_e_rad: -0.00012533759652, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.272720820385, -0.236454181359]
      - [1.0, -0.223139208373]
      B:
      - [-87.1112106853]
      - [-0.0388691642431]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0373348956696, delta_e_rad: -0.000145591759816, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.199895184748, -0.0867611974346]
      - [1.0, -0.163643208291]
      B:
      - [-63.8078336017]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.023788944139, delta_e_rad: -0.000106045341393, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.292922362635, -0.285072666953]
      - [1.0, -0.239197420843]
      B:
      - [-100.390140404]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0324242922906, delta_e_rad: -0.000125483702466, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.21470223547, -0.122229270485]
      - [1.0, -0.175407323434]
      B:
      - [-73.5407570878]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0269071831089, delta_e_rad: -0.00648204940659, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.559795368158, -17.5316474249]
      - [1.0, -0.236935283331]
      B:
      - [-73.2848109181]
      - [-0.0412734424436]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.036672584221, delta_e_rad: -0.0088122238999, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.410311168694, -12.7736653655]
      - [1.0, -0.173759124867]
      B:
      - [-53.6699714004]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0233656338434, delta_e_rad: -0.00562304847569, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.601261691725, -20.1926750064]
      - [1.0, -0.25398719616]
      B:
      - [-84.4193047286]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0318473279189, delta_e_rad: -0.00764732077452, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.440704588597, -14.7239595427]
      - [1.0, -0.186251325351]
      B:
      - [-61.831090753]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0285696377459, delta_e_rad: -0.00687957936134, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.559795368158, -17.5138982252]
      - [1.0, -0.223153686913]
      B:
      - [-73.2742827525]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0389374499192, delta_e_rad: -0.00935094940408, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.410311168694, -12.7559283723]
      - [1.0, -0.163657663677]
      B:
      - [-53.6594583343]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0248094900864, delta_e_rad: -0.00596828114682, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.601261691725, -20.1748911497]
      - [1.0, -0.239210910464]
      B:
      - [-84.4087561164]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.033814590046, delta_e_rad: -0.00811554595119, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.440704588597, -14.7061877792]
      - [1.0, -0.175420793168]
      B:
      - [-61.820556163]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0269071831089, delta_e_rad: -0.00648204940659, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.506481523572, -15.8619667178]
      - [1.0, -0.236935283331]
      B:
      - [-66.3053051164]
      - [-0.0412734424436]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.036672584221, delta_e_rad: -0.0088122238999, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.371233914533, -11.5571258069]
      - [1.0, -0.173759124867]
      B:
      - [-48.5585455528]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0233656338434, delta_e_rad: -0.00562304847569, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.543998673466, -18.269563101]
      - [1.0, -0.25398719616]
      B:
      - [-76.3793709449]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0318473279189, delta_e_rad: -0.00764732077452, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.398732723016, -13.3216776815]
      - [1.0, -0.186251325351]
      B:
      - [-55.9424154432]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0285696377459, delta_e_rad: -0.00687957936134, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.506481523572, -15.8459079181]
      - [1.0, -0.223153686913]
      B:
      - [-66.2957796332]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0389374499192, delta_e_rad: -0.00935094940408, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.371233914533, -11.5410780511]
      - [1.0, -0.163657663677]
      B:
      - [-48.5490337311]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0248094900864, delta_e_rad: -0.00596828114682, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.543998673466, -18.2534729449]
      - [1.0, -0.239210910464]
      B:
      - [-76.3698269625]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.033814590046, delta_e_rad: -0.00811554595119, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.398732723016, -13.3055984669]
      - [1.0, -0.175420793168]
      B:
      - [-55.9328841475]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0258068362549, delta_e_rad: -0.000165564343794, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.559795368158, -0.282444083168]
      - [1.0, -0.236920904352]
      B:
      - [-70.2914672685]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0351722386043, delta_e_rad: -0.000195022484416, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.410311168694, -0.11695356737]
      - [1.0, -0.173744754304]
      B:
      - [-51.4778079427]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0224109883214, delta_e_rad: -0.000139786445249, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.601261691725, -0.33621616606]
      - [1.0, -0.253973797085]
      B:
      - [-80.9737809372]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0305456563063, delta_e_rad: -0.000167388818807, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.440704588597, -0.156194412345]
      - [1.0, -0.186237934193]
      B:
      - [-59.3074960573]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.027401219955, delta_e_rad: -0.000171734142777, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.559795368158, -0.261531717282]
      - [1.0, -0.223139307833]
      B:
      - [-70.2813701896]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0373442838407, delta_e_rad: -0.000199516722364, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.410311168694, -0.0960538397644]
      - [1.0, -0.163643292974]
      B:
      - [-51.4677257311]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0237957881202, delta_e_rad: -0.000145357542719, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.601261691725, -0.315263773131]
      - [1.0, -0.239197511308]
      B:
      - [-80.9636637832]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0324323909621, delta_e_rad: -0.000172025113624, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.440704588597, -0.135254747848]
      - [1.0, -0.175407401896]
      B:
      - [-59.2973926878]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0258068362549, delta_e_rad: -0.000165564343794, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.506481523572, -0.255544646676]
      - [1.0, -0.236920904352]
      B:
      - [-63.5970418143]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0351722386043, delta_e_rad: -0.000195022484416, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.371233914533, -0.105815132383]
      - [1.0, -0.173744754304]
      B:
      - [-46.5751595672]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0224109883214, delta_e_rad: -0.000139786445249, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.543998673466, -0.304195578816]
      - [1.0, -0.253973797085]
      B:
      - [-73.2619922765]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0305456563063, delta_e_rad: -0.000167388818807, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.398732723016, -0.141318754026]
      - [1.0, -0.186237934193]
      B:
      - [-53.6591630995]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.027401219955, delta_e_rad: -0.000171734142777, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.506481523572, -0.236623934683]
      - [1.0, -0.223139307833]
      B:
      - [-63.587906362]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0373442838407, delta_e_rad: -0.000199516722364, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.371233914533, -0.0869058550249]
      - [1.0, -0.163643292974]
      B:
      - [-46.5660375663]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0237957881202, delta_e_rad: -0.000145357542719, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.543998673466, -0.285238651881]
      - [1.0, -0.239197511308]
      B:
      - [-73.252838661]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0324323909621, delta_e_rad: -0.000172025113624, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.398732723016, -0.122373343291]
      - [1.0, -0.175407401896]
      B:
      - [-53.6500219557]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0266021117719, delta_e_rad: -0.00473076453008, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.559795368158, -17.5242757819]
      - [1.0, -0.236931296757]
      B:
      - [-99.2861333439]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0362578887762, delta_e_rad: -0.00643035863771, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.410311168694, -12.7663147112]
      - [1.0, -0.173755152844]
      B:
      - [-72.7285746919]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0231008631805, delta_e_rad: -0.00410223832764, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.601261691725, -20.1852878564]
      - [1.0, -0.25398347993]
      B:
      - [-114.415048926]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0314872738058, delta_e_rad: -0.00557825029636, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.440704588597, -14.7165913121]
      - [1.0, -0.186247621236]
      B:
      - [-83.8174721817]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.028245862815, delta_e_rad: -0.0050207556399, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.559795368158, -17.5060735616]
      - [1.0, -0.223149702392]
      B:
      - [-99.2757236264]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0384974131456, delta_e_rad: -0.0068232186542, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.410311168694, -12.7481270756]
      - [1.0, -0.16365369445]
      B:
      - [-72.7181792553]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0245284679314, delta_e_rad: -0.00435399635718, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.601261691725, -20.1670496445]
      - [1.0, -0.239207195901]
      B:
      - [-114.404619045]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0334324988247, delta_e_rad: -0.00591960077884, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.440704588597, -14.6983673057]
      - [1.0, -0.175417091323]
      B:
      - [-83.8070555993]
      - [-0.0305226372386]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0266021117719, delta_e_rad: -0.00473076453008, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.506481523572, -15.855297136]
      - [1.0, -0.236931296757]
      B:
      - [-89.8303111207]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0362578887762, delta_e_rad: -0.00643035863771, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.371233914533, -11.5504752149]
      - [1.0, -0.173755152844]
      B:
      - [-65.8020437689]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0231008631805, delta_e_rad: -0.00410223832764, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.543998673466, -18.2628794891]
      - [1.0, -0.25398347993]
      B:
      - [-103.5183776]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0314872738058, delta_e_rad: -0.00557825029636, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.398732723016, -13.3150111871]
      - [1.0, -0.186247621236]
      B:
      - [-75.8348557835]
      - [-0.0324106354183]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.028245862815, delta_e_rad: -0.0050207556399, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.506481523572, -15.8388284605]
      - [1.0, -0.223149702392]
      B:
      - [-89.8208928049]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0384974131456, delta_e_rad: -0.0068232186542, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.371233914533, -11.5340197351]
      - [1.0, -0.16365369445]
      B:
      - [-65.7926383739]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0245284679314, delta_e_rad: -0.00435399635718, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.543998673466, -18.2463782498]
      - [1.0, -0.239207195901]
      B:
      - [-103.508941041]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0334324988247, delta_e_rad: -0.00591960077884, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.398732723016, -13.2985228004]
      - [1.0, -0.175417091323]
      B:
      - [-75.8254312565]
      - [-0.0305226372386]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0257990445208, delta_e_rad: -0.000120837657994, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.559795368158, -0.282263222792]
      - [1.0, -0.236920802532]
      B:
      - [-96.2909070511]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0351630616471, delta_e_rad: -0.000142317029381, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.410311168694, -0.116797309023]
      - [1.0, -0.173744666405]
      B:
      - [-70.5345288962]
      - [-0.0302520445297]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0224044065285, delta_e_rad: -0.000101983160152, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.601261691725, -0.336039758282]
      - [1.0, -0.253973704705]
      B:
      - [-110.967638843]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0305377757091, delta_e_rad: -0.000122105355372, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.440704588597, -0.15603948709]
      - [1.0, -0.18623785312]
      B:
      - [-81.2919916145]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.027393138029, delta_e_rad: -0.00012533759652, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.559795368158, -0.261344095187]
      - [1.0, -0.223139208373]
      B:
      - [-96.28081181]
      - [-0.0388691642431]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0373348956696, delta_e_rad: -0.000145591759816, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.410311168694, -0.0958939550593]
      - [1.0, -0.163643208291]
      B:
      - [-70.524447665]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.023788944139, delta_e_rad: -0.000106045341393, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.601261691725, -0.315080316106]
      - [1.0, -0.239197420843]
      B:
      - [-110.957523604]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0324242922906, delta_e_rad: -0.000125483702466, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.440704588597, -0.135095509483]
      - [1.0, -0.175407323434]
      B:
      - [-81.2818894128]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0257990445208, delta_e_rad: -0.000120837657994, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.506481523572, -0.255381011098]
      - [1.0, -0.236920802532]
      B:
      - [-87.1203444748]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0351630616471, delta_e_rad: -0.000142317029381, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.371233914533, -0.105673755783]
      - [1.0, -0.173744666405]
      B:
      - [-63.8169547156]
      - [-0.0302520445297]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0224044065285, delta_e_rad: -0.000101983160152, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.543998673466, -0.304035971779]
      - [1.0, -0.253973704705]
      B:
      - [-100.399292286]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0305377757091, delta_e_rad: -0.000122105355372, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.398732723016, -0.141178583558]
      - [1.0, -0.18623785312]
      B:
      - [-73.549897175]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.027393138029, delta_e_rad: -0.00012533759652, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.506481523572, -0.236454181359]
      - [1.0, -0.223139208373]
      B:
      - [-87.1112106853]
      - [-0.0388691642431]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0373348956696, delta_e_rad: -0.000145591759816, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.371233914533, -0.0867611974346]
      - [1.0, -0.163643208291]
      B:
      - [-63.8078336017]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.023788944139, delta_e_rad: -0.000106045341393, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.543998673466, -0.285072666953]
      - [1.0, -0.239197420843]
      B:
      - [-100.390140404]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 0.85, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0324242922906, delta_e_rad: -0.000125483702466, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.398732723016, -0.122229270485]
      - [1.0, -0.175407323434]
      B:
      - [-73.5407570878]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0271425035485, delta_e_rad: -0.00783294416019, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.301428275162, -21.0326943015]
      - [1.0, -0.236938358423]
      B:
      - [-73.2833206563]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.036993330123, delta_e_rad: -0.0106545132659, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.220936783143, -15.3413325628]
      - [1.0, -0.173762197025]
      B:
      - [-53.6684825603]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0235701604306, delta_e_rad: -0.00679783928999, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.323756295544, -24.2307521152]
      - [1.0, -0.253990066824]
      B:
      - [-84.4178104859]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0321261130785, delta_e_rad: -0.00924940307165, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.237302470783, -17.6852568354]
      - [1.0, -0.186254193398]
      B:
      - [-61.8295978725]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.028819500156, delta_e_rad: -0.00831408672135, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.301428275162, -21.0152973335]
      - [1.0, -0.223156761833]
      B:
      - [-73.2727003979]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0392780099628, delta_e_rad: -0.0113072918384, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.220936783143, -15.323947933]
      - [1.0, -0.163660735603]
      B:
      - [-53.6578775209]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0250266572638, delta_e_rad: -0.00721577886296, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.323756295544, -24.2133216705]
      - [1.0, -0.239213780989]
      B:
      - [-84.4071695233]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.034110600116, delta_e_rad: -0.00981679952584, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.237302470783, -17.66783857]
      - [1.0, -0.175423661026]
      B:
      - [-61.8189710439]
      - [-0.0305226372386]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0271425035485, delta_e_rad: -0.00783294416019, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.272720820385, -19.0295805585]
      - [1.0, -0.236938358423]
      B:
      - [-66.3039567843]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.036993330123, delta_e_rad: -0.0106545132659, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.199895184748, -13.8802532711]
      - [1.0, -0.173762197025]
      B:
      - [-48.557198507]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0235701604306, delta_e_rad: -0.00679783928999, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.292922362635, -21.9230614376]
      - [1.0, -0.253990066824]
      B:
      - [-76.378019011]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0321261130785, delta_e_rad: -0.00924940307165, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.21470223547, -16.0009466606]
      - [1.0, -0.186254193398]
      B:
      - [-55.9410647417]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.028819500156, delta_e_rad: -0.00831408672135, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.272720820385, -19.0138404446]
      - [1.0, -0.223156761833]
      B:
      - [-66.294347979]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0392780099628, delta_e_rad: -0.0113072918384, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.199895184748, -13.8645243203]
      - [1.0, -0.163660735603]
      B:
      - [-48.5476034713]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0250266572638, delta_e_rad: -0.00721577886296, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.292922362635, -21.9072910352]
      - [1.0, -0.239213780989]
      B:
      - [-76.3683914735]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.034110600116, delta_e_rad: -0.00981679952584, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.21470223547, -15.9851872776]
      - [1.0, -0.175423661026]
      B:
      - [-55.9314499921]
      - [-0.0305226372386]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0260325101762, delta_e_rad: -0.00146100274487, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.301428275162, -3.7830429834]
      - [1.0, -0.236923853386]
      B:
      - [-70.2900380972]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.035479818835, delta_e_rad: -0.00196154456635, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.220936783143, -2.68417255004]
      - [1.0, -0.173747700359]
      B:
      - [-51.4763802151]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0226071410198, delta_e_rad: -0.00126641834869, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.323756295544, -4.3738442415]
      - [1.0, -0.253976550217]
      B:
      - [-80.972347873]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0308130141691, delta_e_rad: -0.00170369142727, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.237302470783, -3.1170425007]
      - [1.0, -0.18624068468]
      B:
      - [-59.3060643694]
      - [-0.0324106354183]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0276408374354, delta_e_rad: -0.00154733439166, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.301428275162, -3.76245504562]
      - [1.0, -0.223142256674]
      B:
      - [-70.2798527151]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0376708606327, delta_e_rad: -0.00207536710893, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.220936783143, -2.6635973331]
      - [1.0, -0.163646238767]
      B:
      - [-51.4662098252]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0240040621386, delta_e_rad: -0.00134170198168, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.323756295544, -4.35321740353]
      - [1.0, -0.239200264283]
      B:
      - [-80.9621421623]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0327162644719, delta_e_rad: -0.00180340135401, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.237302470783, -3.09642843678]
      - [1.0, -0.175410152171]
      B:
      - [-59.2958725594]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0260325101762, delta_e_rad: -0.00146100274487, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.272720820385, -3.42275317546]
      - [1.0, -0.236923853386]
      B:
      - [-63.5957487546]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.035479818835, delta_e_rad: -0.00196154456635, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.199895184748, -2.42853706909]
      - [1.0, -0.173747700359]
      B:
      - [-46.5738678136]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0226071410198, delta_e_rad: -0.00126641834869, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.292922362635, -3.95728764707]
      - [1.0, -0.253976550217]
      B:
      - [-73.2606956946]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0308130141691, delta_e_rad: -0.00170369142727, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.21470223547, -2.82018131016]
      - [1.0, -0.18624068468]
      B:
      - [-53.6578677627]
      - [-0.0324106354183]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0276408374354, delta_e_rad: -0.00154733439166, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.272720820385, -3.40412599365]
      - [1.0, -0.223142256674]
      B:
      - [-63.5865334089]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0376708606327, delta_e_rad: -0.00207536710893, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.199895184748, -2.40992139662]
      - [1.0, -0.163646238767]
      B:
      - [-46.5646660323]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0240040621386, delta_e_rad: -0.00134170198168, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.292922362635, -3.93862526986]
      - [1.0, -0.239200264283]
      B:
      - [-73.2514619564]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0327162644719, delta_e_rad: -0.00180340135401, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.21470223547, -2.80153049042]
      - [1.0, -0.175410152171]
      B:
      - [-53.6486466014]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.026771502281, delta_e_rad: -0.00570315980558, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.301428275162, -21.0237293988]
      - [1.0, -0.236933510297]
      B:
      - [-99.2850606101]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0364887384676, delta_e_rad: -0.00775627162134, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.220936783143, -15.3323882552]
      - [1.0, -0.173757363961]
      B:
      - [-72.7275031325]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0232480305992, delta_e_rad: -0.0049475471473, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.323756295544, -24.2217645026]
      - [1.0, -0.253985545521]
      B:
      - [-114.413973741]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0316878494621, delta_e_rad: -0.00673086410112, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.237302470783, -17.6762879289]
      - [1.0, -0.18624968469]
      B:
      - [-83.8163981092]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0284257167426, delta_e_rad: -0.00605331062893, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.301428275162, -21.0057806063]
      - [1.0, -0.223151915756]
      B:
      - [-99.2745846288]
      - [-0.038869164243]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0387425156005, delta_e_rad: -0.0082311684459, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.220936783143, -15.3144540633]
      - [1.0, -0.163655905328]
      B:
      - [-72.7170415374]
      - [-0.0284897895084]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.024684727641, delta_e_rad: -0.00525160104211, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.323756295544, -24.2037804849]
      - [1.0, -0.239209261349]
      B:
      - [-114.403477433]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0336454611002, delta_e_rad: -0.00714352656023, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.237302470783, -17.6583181098]
      - [1.0, -0.175419154582]
      B:
      - [-83.805915197]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.026771502281, delta_e_rad: -0.00570315980558, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.272720820385, -19.0214694561]
      - [1.0, -0.236933510297]
      B:
      - [-89.829340552]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0364887384676, delta_e_rad: -0.00775627162134, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.199895184748, -13.8721608023]
      - [1.0, -0.173757363961]
      B:
      - [-65.8010742628]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0232480305992, delta_e_rad: -0.0049475471473, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.292922362635, -21.914929788]
      - [1.0, -0.253985545521]
      B:
      - [-103.517404814]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0316878494621, delta_e_rad: -0.00673086410112, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.21470223547, -15.9928319357]
      - [1.0, -0.18624968469]
      B:
      - [-75.8338840035]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0284257167426, delta_e_rad: -0.00605331062893, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.272720820385, -19.0052300724]
      - [1.0, -0.223151915756]
      B:
      - [-89.8198622832]
      - [-0.038869164243]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0387425156005, delta_e_rad: -0.0082311684459, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.199895184748, -13.8559346287]
      - [1.0, -0.163655905328]
      B:
      - [-65.79160901]
      - [-0.0284897895084]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.024684727641, delta_e_rad: -0.00525160104211, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.292922362635, -21.898658534]
      - [1.0, -0.239209261349]
      B:
      - [-103.507908154]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0336454611002, delta_e_rad: -0.00714352656023, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.21470223547, -15.9765735279]
      - [1.0, -0.175419154582]
      B:
      - [-75.824399464]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.025963314441, delta_e_rad: -0.00106379601909, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.301428275162, -3.78143679699]
      - [1.0, -0.236922949159]
      B:
      - [-96.2898667455]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0353869276536, delta_e_rad: -0.00142804053121, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.220936783143, -2.68259083238]
      - [1.0, -0.173746810632]
      B:
      - [-70.5334897537]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0225471317838, delta_e_rad: -0.000921745169641, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.323756295544, -4.372235827]
      - [1.0, -0.253975707948]
      B:
      - [-110.966596112]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0307322931754, delta_e_rad: -0.00123984678412, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.237302470783, -3.11545556891]
      - [1.0, -0.18623985425]
      B:
      - [-81.2909499832]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0275675543732, delta_e_rad: -0.00112662776866, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.301428275162, -3.76075374726]
      - [1.0, -0.22314135482]
      B:
      - [-96.2797072481]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0375725819764, delta_e_rad: -0.00151085297391, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.220936783143, -2.66192356337]
      - [1.0, -0.163645352273]
      B:
      - [-70.5233443714]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0239404867191, delta_e_rad: -0.000976517672142, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.323756295544, -4.35151319971]
      - [1.0, -0.23919942394]
      B:
      - [-110.956416455]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0326308212808, delta_e_rad: -0.00131237013435, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.237302470783, -3.09474839303]
      - [1.0, -0.175409324365]
      B:
      - [-81.2807834605]
      - [-0.0305226372386]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.025963314441, delta_e_rad: -0.00106379601909, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.272720820385, -3.42129995918]
      - [1.0, -0.236922949159]
      B:
      - [-87.1194032459]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0353869276536, delta_e_rad: -0.00142804053121, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.199895184748, -2.4271059912]
      - [1.0, -0.173746810632]
      B:
      - [-63.8160145391]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0225471317838, delta_e_rad: -0.000921745169641, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.292922362635, -3.95583241491]
      - [1.0, -0.253975707948]
      B:
      - [-100.398348863]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0307322931754, delta_e_rad: -0.00123984678412, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.21470223547, -2.81874551473]
      - [1.0, -0.18623985425]
      B:
      - [-73.5489547467]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0275675543732, delta_e_rad: -0.00112662776866, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.272720820385, -3.40258672371]
      - [1.0, -0.22314135482]
      B:
      - [-87.1102113197]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0375725819764, delta_e_rad: -0.00151085297391, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.199895184748, -2.40840703353]
      - [1.0, -0.163645352273]
      B:
      - [-63.8068353837]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0239404867191, delta_e_rad: -0.000976517672142, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.292922362635, -3.93708337116]
      - [1.0, -0.23919942394]
      B:
      - [-100.389138698]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 0.7,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0326308212808, delta_e_rad: -0.00131237013435, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.21470223547, -2.80001045084]
      - [1.0, -0.175409324365]
      B:
      - [-73.5397564642]
      - [-0.0305226372386]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0271425035485, delta_e_rad: -0.00783294416019, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.559795368158, -21.0326943015]
      - [1.0, -0.236938358423]
      B:
      - [-73.2833206563]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.036993330123, delta_e_rad: -0.0106545132659, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.410311168694, -15.3413325628]
      - [1.0, -0.173762197025]
      B:
      - [-53.6684825603]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0235701604306, delta_e_rad: -0.00679783928999, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.601261691725, -24.2307521152]
      - [1.0, -0.253990066824]
      B:
      - [-84.4178104859]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0321261130785, delta_e_rad: -0.00924940307165, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.440704588597, -17.6852568354]
      - [1.0, -0.186254193398]
      B:
      - [-61.8295978725]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.028819500156, delta_e_rad: -0.00831408672135, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.559795368158, -21.0152973335]
      - [1.0, -0.223156761833]
      B:
      - [-73.2727003979]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0392780099628, delta_e_rad: -0.0113072918384, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.410311168694, -15.323947933]
      - [1.0, -0.163660735603]
      B:
      - [-53.6578775209]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0250266572638, delta_e_rad: -0.00721577886296, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.601261691725, -24.2133216705]
      - [1.0, -0.239213780989]
      B:
      - [-84.4071695233]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.034110600116, delta_e_rad: -0.00981679952584, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.440704588597, -17.66783857]
      - [1.0, -0.175423661026]
      B:
      - [-61.8189710439]
      - [-0.0305226372386]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0271425035485, delta_e_rad: -0.00783294416019, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.506481523572, -19.0295805585]
      - [1.0, -0.236938358423]
      B:
      - [-66.3039567843]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.036993330123, delta_e_rad: -0.0106545132659, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.371233914533, -13.8802532711]
      - [1.0, -0.173762197025]
      B:
      - [-48.557198507]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0235701604306, delta_e_rad: -0.00679783928999, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.543998673466, -21.9230614376]
      - [1.0, -0.253990066824]
      B:
      - [-76.378019011]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0321261130785, delta_e_rad: -0.00924940307165, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.398732723016, -16.0009466606]
      - [1.0, -0.186254193398]
      B:
      - [-55.9410647417]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.028819500156, delta_e_rad: -0.00831408672135, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.506481523572, -19.0138404446]
      - [1.0, -0.223156761833]
      B:
      - [-66.294347979]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0392780099628, delta_e_rad: -0.0113072918384, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.371233914533, -13.8645243203]
      - [1.0, -0.163660735603]
      B:
      - [-48.5476034713]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0250266572638, delta_e_rad: -0.00721577886296, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.543998673466, -21.9072910352]
      - [1.0, -0.239213780989]
      B:
      - [-76.3683914735]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.034110600116, delta_e_rad: -0.00981679952584, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.398732723016, -15.9851872776]
      - [1.0, -0.175423661026]
      B:
      - [-55.9314499921]
      - [-0.0305226372386]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0260325101762, delta_e_rad: -0.00146100274487, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.559795368158, -3.7830429834]
      - [1.0, -0.236923853386]
      B:
      - [-70.2900380972]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.035479818835, delta_e_rad: -0.00196154456635, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.410311168694, -2.68417255004]
      - [1.0, -0.173747700359]
      B:
      - [-51.4763802151]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0226071410198, delta_e_rad: -0.00126641834869, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.601261691725, -4.3738442415]
      - [1.0, -0.253976550217]
      B:
      - [-80.972347873]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0308130141691, delta_e_rad: -0.00170369142727, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.440704588597, -3.1170425007]
      - [1.0, -0.18624068468]
      B:
      - [-59.3060643694]
      - [-0.0324106354183]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0276408374354, delta_e_rad: -0.00154733439166, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.559795368158, -3.76245504562]
      - [1.0, -0.223142256674]
      B:
      - [-70.2798527151]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0376708606327, delta_e_rad: -0.00207536710893, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.410311168694, -2.6635973331]
      - [1.0, -0.163646238767]
      B:
      - [-51.4662098252]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0240040621386, delta_e_rad: -0.00134170198168, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.601261691725, -4.35321740353]
      - [1.0, -0.239200264283]
      B:
      - [-80.9621421623]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0327162644719, delta_e_rad: -0.00180340135401, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.440704588597, -3.09642843678]
      - [1.0, -0.175410152171]
      B:
      - [-59.2958725594]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0260325101762, delta_e_rad: -0.00146100274487, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.506481523572, -3.42275317546]
      - [1.0, -0.236923853386]
      B:
      - [-63.5957487546]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.035479818835, delta_e_rad: -0.00196154456635, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.371233914533, -2.42853706909]
      - [1.0, -0.173747700359]
      B:
      - [-46.5738678136]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0226071410198, delta_e_rad: -0.00126641834869, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.543998673466, -3.95728764707]
      - [1.0, -0.253976550217]
      B:
      - [-73.2606956946]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0308130141691, delta_e_rad: -0.00170369142727, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.398732723016, -2.82018131016]
      - [1.0, -0.18624068468]
      B:
      - [-53.6578677627]
      - [-0.0324106354183]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0276408374354, delta_e_rad: -0.00154733439166, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.506481523572, -3.40412599365]
      - [1.0, -0.223142256674]
      B:
      - [-63.5865334089]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0376708606327, delta_e_rad: -0.00207536710893, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.371233914533, -2.40992139662]
      - [1.0, -0.163646238767]
      B:
      - [-46.5646660323]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0240040621386, delta_e_rad: -0.00134170198168, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.543998673466, -3.93862526986]
      - [1.0, -0.239200264283]
      B:
      - [-73.2514619564]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 0.85, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0327162644719, delta_e_rad: -0.00180340135401, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.398732723016, -2.80153049042]
      - [1.0, -0.175410152171]
      B:
      - [-53.6486466014]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.026771502281, delta_e_rad: -0.00570315980558, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.559795368158, -21.0237293988]
      - [1.0, -0.236933510297]
      B:
      - [-99.2850606101]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0364887384676, delta_e_rad: -0.00775627162134, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.410311168694, -15.3323882552]
      - [1.0, -0.173757363961]
      B:
      - [-72.7275031325]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0232480305992, delta_e_rad: -0.0049475471473, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.601261691725, -24.2217645026]
      - [1.0, -0.253985545521]
      B:
      - [-114.413973741]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0316878494621, delta_e_rad: -0.00673086410112, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.440704588597, -17.6762879289]
      - [1.0, -0.18624968469]
      B:
      - [-83.8163981092]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0284257167426, delta_e_rad: -0.00605331062893, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.559795368158, -21.0057806063]
      - [1.0, -0.223151915756]
      B:
      - [-99.2745846288]
      - [-0.038869164243]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0387425156005, delta_e_rad: -0.0082311684459, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.410311168694, -15.3144540633]
      - [1.0, -0.163655905328]
      B:
      - [-72.7170415374]
      - [-0.0284897895084]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.024684727641, delta_e_rad: -0.00525160104211, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.601261691725, -24.2037804849]
      - [1.0, -0.239209261349]
      B:
      - [-114.403477433]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0336454611002, delta_e_rad: -0.00714352656023, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.440704588597, -17.6583181098]
      - [1.0, -0.175419154582]
      B:
      - [-83.805915197]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.026771502281, delta_e_rad: -0.00570315980558, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.506481523572, -19.0214694561]
      - [1.0, -0.236933510297]
      B:
      - [-89.829340552]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0364887384676, delta_e_rad: -0.00775627162134, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.371233914533, -13.8721608023]
      - [1.0, -0.173757363961]
      B:
      - [-65.8010742628]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0232480305992, delta_e_rad: -0.0049475471473, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.543998673466, -21.914929788]
      - [1.0, -0.253985545521]
      B:
      - [-103.517404814]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0316878494621, delta_e_rad: -0.00673086410112, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.398732723016, -15.9928319357]
      - [1.0, -0.18624968469]
      B:
      - [-75.8338840035]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0284257167426, delta_e_rad: -0.00605331062893, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.506481523572, -19.0052300724]
      - [1.0, -0.223151915756]
      B:
      - [-89.8198622832]
      - [-0.038869164243]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0387425156005, delta_e_rad: -0.0082311684459, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.371233914533, -13.8559346287]
      - [1.0, -0.163655905328]
      B:
      - [-65.79160901]
      - [-0.0284897895084]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.024684727641, delta_e_rad: -0.00525160104211, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.543998673466, -21.898658534]
      - [1.0, -0.239209261349]
      B:
      - [-103.507908154]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: -0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0336454611002, delta_e_rad: -0.00714352656023, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.398732723016, -15.9765735279]
      - [1.0, -0.175419154582]
      B:
      - [-75.824399464]
      - [-0.0305226372387]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.025963314441, delta_e_rad: -0.00106379601909, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.559795368158, -3.78143679699]
      - [1.0, -0.236922949159]
      B:
      - [-96.2898667455]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0353869276536, delta_e_rad: -0.00142804053121, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.410311168694, -2.68259083238]
      - [1.0, -0.173746810632]
      B:
      - [-70.5334897537]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0225471317838, delta_e_rad: -0.000921745169641, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.601261691725, -4.372235827]
      - [1.0, -0.253975707948]
      B:
      - [-110.966596112]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0307322931754, delta_e_rad: -0.00123984678412, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.440704588597, -3.11545556891]
      - [1.0, -0.18623985425]
      B:
      - [-81.2909499832]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0275675543732, delta_e_rad: -0.00112662776866, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.559795368158, -3.76075374726]
      - [1.0, -0.22314135482]
      B:
      - [-96.2797072481]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0375725819764, delta_e_rad: -0.00151085297391, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.410311168694, -2.66192356337]
      - [1.0, -0.163645352273]
      B:
      - [-70.5233443714]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0239404867191, delta_e_rad: -0.000976517672142, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.601261691725, -4.35151319971]
      - [1.0, -0.23919942394]
      B:
      - [-110.956416455]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 0.95,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0326308212808, delta_e_rad: -0.00131237013435, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.440704588597, -3.09474839303]
      - [1.0, -0.175409324365]
      B:
      - [-81.2807834605]
      - [-0.0305226372386]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.025963314441, delta_e_rad: -0.00106379601909, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.506481523572, -3.42129995918]
      - [1.0, -0.236922949159]
      B:
      - [-87.1194032459]
      - [-0.0412734424435]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0353869276536, delta_e_rad: -0.00142804053121, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.371233914533, -2.4271059912]
      - [1.0, -0.173746810632]
      B:
      - [-63.8160145391]
      - [-0.0302520445296]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0225471317838, delta_e_rad: -0.000921745169641, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.543998673466, -3.95583241491]
      - [1.0, -0.253975707948]
      B:
      - [-100.398348863]
      - [-0.0442184492419]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 0.97, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0307322931754, delta_e_rad: -0.00123984678412, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.398732723016, -2.81874551473]
      - [1.0, -0.18623985425]
      B:
      - [-73.5489547467]
      - [-0.0324106354184]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0275675543732, delta_e_rad: -0.00112662776866, mach: 5.4, altitude_m: 20000.0,
        dynamic_pressure_pa: 112747.664645}
      A:
      - [-0.506481523572, -3.40258672371]
      - [1.0, -0.22314135482]
      B:
      - [-87.1102113197]
      - [-0.0388691642429]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.4, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0375725819764, delta_e_rad: -0.00151085297391, mach: 5.4, altitude_m: 22000.0,
        dynamic_pressure_pa: 82640.2444169}
      A:
      - [-0.371233914533, -2.40840703353]
      - [1.0, -0.163645352273]
      B:
      - [-63.8068353837]
      - [-0.0284897895085]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 20000.0}
      trim: {alpha_rad: 0.0239404867191, delta_e_rad: -0.000976517672142, mach: 5.8, altitude_m: 20000.0,
        dynamic_pressure_pa: 130069.665249}
      A:
      - [-0.543998673466, -3.93708337116]
      - [1.0, -0.23919942394]
      B:
      - [-100.389138698]
      - [-0.0416426172472]
    - values: {aero.without_fairing.cm_alpha_factor: 1.15, aero.without_fairing.cm_damping_factor: 1.3,
        aero.without_fairing.cm_delta_factor: 1.15, cg.without_fairing.shift_m: 0.03, inertia.without_fairing.inertia_zz_factor: 1.05,
        mass.without_fairing.mass_factor: 1.03, flight.mach: 5.8, flight.altitude_m: 22000.0}
      trim: {alpha_rad: 0.0326308212808, delta_e_rad: -0.00131237013435, mach: 5.8, altitude_m: 22000.0,
        dynamic_pressure_pa: 95336.6880036}
      A:
      - [-0.398732723016, -2.80001045084]
      - [1.0, -0.175409324365]
      B:
      - [-73.5397564642]
      - [-0.0305226372386]
    interior:
      seed: 20261223
      values:
      - [1.06504094538, 1.04329211173, 1.07788023313, 0.0147397577745, 0.983556858461, 0.993180148997,
        5.48780908339, 20061.6823496]
      - [1.11856580381, 1.27269602514, 1.13991374648, -0.0289570228659, 1.02097843848, 1.00345186897,
        5.76017139504, 21837.2301397]
      - [1.01695440414, 0.833620302191, 1.14416377083, -0.00570739684822, 0.976841010538, 0.989580379914,
        5.68527823217, 20442.1999311]
      - [0.880454756475, 0.895567244562, 1.04413183567, -0.0253828787911, 0.956828247376, 1.00522665296,
        5.78702484817, 21316.789074]
      - [1.14091535989, 1.21057687101, 0.903864163, -0.0206459602087, 1.01859789348, 1.00411342117, 5.42800882502,
        20068.6768533]
      - [0.864536050207, 1.11285165489, 1.11719666998, 0.0225462021425, 1.01852833105, 0.988853406582,
        5.53358732844, 20357.5214829]
      - [0.927490809242, 1.06944414677, 1.12940988403, 0.00821006382878, 1.03678125072, 0.99977889915,
        5.65207761403, 20309.0216793]
      - [1.03944424563, 0.923721353144, 0.925125601337, 0.0299978623619, 1.02563283046, 0.992905571658,
        5.4942226265, 20612.1045329]
      - [0.936297387887, 0.804959705293, 1.01321974743, -0.00986005162435, 1.01456331505, 1.02811746723,
        5.72923342206, 21942.4014342]
      - [1.11550666599, 1.23114414685, 0.851789746953, -0.0242813422723, 0.971570679735, 0.978786878273,
        5.68365854685, 21975.1865332]
      - [1.06743807112, 1.23262514076, 0.904561187336, 0.0177827367481, 0.973357103492, 1.01140484617,
        5.60813311768, 21122.1583958]
      - [0.881865522012, 1.14052088668, 1.08379362288, -0.0185527813467, 1.03997991688, 1.01921970355,
        5.57316751322, 21877.8193242]
      - [0.948712185148, 0.700819293614, 0.908848602903, 0.0151304392216, 0.964231322771, 0.994569177154,
        5.67445454095, 20700.4481378]
      - [0.962316881188, 0.728719031844, 1.00481263181, 0.00745987596614, 1.00815958373, 0.974142207366,
        5.68851492278, 20316.0859023]
      - [0.96451084998, 1.05674055371, 1.11515516118, 0.0296368089567, 0.978968688605, 0.991302817196,
        5.77975943936, 20722.5780973]
      - [1.08877502301, 0.866775738621, 1.01209853506, 0.0174165210956, 1.04892230701, 0.990026045359,
        5.62406971073, 20790.4756839]
      - [0.917368243866, 0.774920353643, 0.936974734519, 0.0264688182111, 1.03153727343, 1.00444079616,
        5.44828864784, 20963.6347036]
      - [1.05436501533, 0.807917898723, 0.911426724283, 0.0166483363419, 0.963442198439, 0.972258906097,
        5.45448119871, 21339.2226184]
      - [0.977150444985, 0.773233611485, 1.06381923782, -0.0168749176749, 0.983966548332, 0.976760247408,
        5.7729856393, 20416.6284148]
      - [0.998685444318, 1.16946997656, 1.08127542292, -0.00404138102883, 0.970251725363, 1.02319323815,
        5.76650769142, 20099.7762985]
      - [1.09725192983, 0.814533179534, 0.876883675828, 0.0120971489525, 1.00763638052, 1.02928317268,
        5.73122309711, 20405.586165]
      - [1.12059218704, 1.03060846026, 0.926576267485, -0.015094882428, 0.996446855492, 1.00100318093,
        5.45380662385, 20885.4003212]
      - [0.986276973573, 1.25964534729, 1.01929661902, 0.00436665847604, 0.977896588407, 0.9766721075,
        5.62671503851, 20402.5021902]
      - [0.887669918409, 1.03834502538, 0.902301566065, -0.0253895347512, 1.01915774043, 1.00520094637,
        5.67106379341, 20097.0276418]
      - [1.05520914039, 0.814368384497, 0.989676572387, 0.0269389246708, 0.984739526026, 1.02720095555,
        5.46115383816, 20115.6341664]
      - [1.14758495995, 0.968753883336, 1.12552416916, 0.0270423890604, 1.04722029585, 0.977394676393,
        5.70897444868, 20601.1932352]
      - [1.07709314706, 0.817101951871, 1.04516799639, 0.00663216430283, 0.962462300479, 1.00172728825,
        5.6491928025, 21939.6563677]
      - [0.89499220943, 0.897742316773, 1.11233925193, -0.00366368362169, 0.974041252085, 1.02884060563,
        5.43422825094, 20484.2239355]
      - [0.897462776586, 0.713199361731, 1.06653572486, -0.00587646088502, 0.956912213634, 0.9821039196,
        5.44694311022, 20826.2427066]
      - [0.866068401338, 1.2887183847, 1.14506316044, 0.0210011108662, 1.04172228504, 1.02219378645, 5.55301257902,
        21095.5848089]
      - [1.0637066728, 1.22191408911, 0.897392096431, 0.0285577142829, 0.985541303913, 1.00835502442,
        5.71354477072, 21270.9209642]
      - [0.946186477097, 1.02881514843, 1.0875670845, -0.013790849443, 1.04621469755, 0.985946087399,
        5.64968185324, 20725.2275887]
      - [1.06350745394, 0.739415392405, 1.13534669811, 0.0168236339177, 0.995263983919, 1.00127259686,
        5.50640811355, 21035.5710865]
      - [1.08583792896, 0.880493479701, 0.985947690205, -0.0191875331328, 0.998113818132, 0.983524368912,
        5.7259618201, 21352.3900367]
      - [1.14152386596, 1.23331108286, 1.00838797051, -0.0129123923116, 1.00101680769, 1.01408910065,
        5.65600623128, 21550.5167706]
      - [1.03030696947, 1.04309914953, 0.852828838834, 0.0286540656567, 0.998199500248, 1.00278554033,
        5.44681094283, 20566.4514425]
      - [0.864879690315, 1.16562381612, 0.95301090711, -0.023555692764, 1.04073112628, 0.994104456156,
        5.77595323105, 21347.5096721]
      - [1.06164664786, 0.71066431728, 0.864602072264, 0.00646309103, 1.04782323614, 1.02874619336, 5.48388817653,
        21023.8474745]
      - [1.0209677003, 1.23120365442, 1.12478591888, 0.00593929537194, 0.996542484888, 1.00713891099,
        5.67608462709, 20273.9992773]
      - [1.06078694612, 0.905892058132, 0.902353424788, -0.0162029851634, 0.986053066102, 1.01794599086,
        5.50467554496, 20021.3127925]
      - [0.934985060846, 1.28332939542, 0.868072997832, -0.0209849342458, 0.988216350647, 1.02803600078,
        5.54413134182, 20867.9855587]
      - [0.893953645597, 1.24567208361, 0.873538197901, 0.0257156527347, 0.953518721193, 1.01300202329,
        5.44689697616, 20435.378625]
      - [0.951820260007, 1.02123607218, 1.12855840997, -0.0033668557305, 0.963315276398, 0.980839216792,
        5.61740116308, 20420.5132484]
      - [1.10119506845, 1.04473672914, 1.02246952773, -0.00509007684362, 1.01893133997, 1.0144504351,
        5.66303616777, 20007.9201445]
      - [0.96611432556, 1.27877388948, 0.978842598952, -0.0100618952739, 1.01302639041, 0.979118962934,
        5.77759070312, 20728.8185698]
      - [1.00039886258, 1.28674612134, 0.957861512144, -0.0286109201567, 1.02400649245, 1.00246614997,
        5.52549009022, 21736.316252]
      - [1.04673813687, 1.24849610847, 1.12014933989, 0.00851018452259, 1.03849078582, 0.987677380972,
        5.43056737832, 20791.8748473]
      - [0.885669066057, 0.83606266566, 1.07711284361, 0.0101865601643, 1.03203401182, 1.01033423273,
        5.62550198542, 20249.6656193]
      - [0.966989169733, 0.922833615974, 0.946263972293, 0.00679754170555, 0.974930528529, 1.0016061839,
        5.52864149931, 20885.7290213]
      - [0.896204687173, 0.937562333136, 0.858609364135, -0.0223159353534, 0.955490809057, 0.98675942779,
        5.48776188048, 20306.79825]
      - [0.896742797379, 1.29597120944, 0.896702064449, -0.0232614030745, 0.997923027454, 0.978950677972,
        5.44770241244, 21437.8729445]
      - [1.10401539834, 0.743061287728, 1.10696519554, 0.0218266652441, 1.01173079674, 0.973192737969,
        5.59343307861, 20200.0594192]
      - [0.870365774591, 0.890949320334, 1.01972251469, 0.0123964308485, 0.99616826172, 0.977424485718,
        5.50013422284, 20239.6456608]
      - [1.13973189748, 0.916434251687, 0.936518422029, -0.0123984160935, 1.01045632767, 0.975737943848,
        5.62115473096, 21862.6955987]
      - [1.11463313948, 0.720109332494, 0.962089333742, 0.0249041418362, 1.00413459071, 1.00824044845,
        5.67784853061, 21974.6683788]
      - [0.975640413006, 1.16074686357, 0.93343288197, -0.00766643177964, 1.04622817135, 0.999842861385,
        5.75887535846, 20650.5825688]
      - [0.910101511352, 0.762209748989, 0.906831216812, 0.0270033249481, 0.993126745216, 0.985879399458,
        5.65048446701, 21375.6308721]
      - [1.05588049094, 0.909352303101, 0.901174067319, 0.00359370620279, 1.0476740813, 0.995794686424,
        5.61774596441, 20746.0311642]
      - [1.11486915509, 0.922854668205, 0.867188127377, -0.0289576301837, 1.02233724256, 1.01944316317,
        5.49961785235, 21110.2198464]
      - [0.933113428002, 0.865572256752, 0.876017776546, 0.0186025196576, 0.983297797251, 0.983511617387,
        5.41604003789, 20535.5725179]
      - [1.01997446172, 1.05044501689, 1.01217125236, -0.0112774753279, 1.02421251366, 0.990893286526,
        5.40957367455, 20254.3493893]
      - [1.07579684169, 0.976437351822, 1.06384716943, -0.0180385454996, 1.04140219053, 1.00872084412,
        5.49948534685, 21038.4662052]
      - [0.859784947937, 1.01033824176, 0.88915491286, 0.0157906143219, 0.99725199474, 1.02236697667,
        5.77938765779, 20024.4104489]
      - [1.05328876647, 1.11499941473, 1.03294544234, 0.028672774212, 1.03959724504, 1.00506628592, 5.60755653147,
        20808.6535183]
      - [1.07119481886, 0.951484041439, 0.996928780425, -0.0145569489114, 0.975521293326, 0.984575277621,
        5.4973682158, 20002.3030399]
      - [0.90711450192, 0.783741832446, 1.08181626481, 0.0282676402907, 0.995944292416, 1.02202634162,
        5.64779973099, 20858.5348295]
      - [0.983302423011, 0.794689299606, 1.09178931977, 0.00230744486424, 0.98578264662, 1.01122774376,
        5.76033241964, 20184.5044204]
      - [1.11228645584, 0.838728421974, 1.01264457687, 0.0119000316673, 1.01489001751, 0.997525129742,
        5.68937645433, 21278.7587631]
      - [1.00059710449, 1.19511264166, 1.05189986245, 0.00248010888235, 1.0184339145, 0.987639235361,
        5.74086246152, 20364.9978125]
      - [0.925930980387, 0.858300057256, 1.11464153994, -0.00308737588216, 1.01161972004, 0.996588014848,
        5.53069838694, 21649.0838024]
      - [1.07149764796, 1.2456090456, 0.981252012017, -0.00146318049161, 0.968975034615, 0.993193020115,
        5.52053693365, 21833.5624753]
      - [1.08849761848, 0.819021820893, 1.03727187984, -0.0275997935238, 1.00439421976, 1.00338188038,
        5.63250007294, 21741.248837]
      - [0.878015843097, 1.25919004934, 0.970616973541, -0.0284752184147, 0.998613558144, 1.01720715037,
        5.61685469032, 21612.6243334]
      - [1.04928767606, 0.803687391416, 0.873677563298, 0.012895203261, 0.964534946176, 1.0119489006,
        5.50105924397, 20726.2322723]
      - [0.986051097848, 0.969973318441, 1.11786700498, 0.0195650657178, 1.04561953275, 0.982272656318,
        5.72594167488, 21587.3988791]
      - [0.940157297509, 0.824823744591, 0.867361739777, -0.00688213039619, 0.955060267912, 1.01916950496,
        5.50876446663, 21347.5462318]
      - [0.92112964343, 1.13442941708, 1.00841831478, -0.0289880472371, 1.00925029437, 1.00696141143,
        5.48404160144, 21171.8396589]
      - [0.860466597098, 1.10856947712, 0.909462487377, -0.0154414512189, 0.964246419715, 0.973560643275,
        5.41046353984, 21493.0376727]
      - [1.04895537753, 0.899455129627, 0.86115347797, -0.00350560334468, 1.04205461887, 0.977090866604,
        5.51223873961, 21091.5529666]
      - [0.899512006346, 1.20584475416, 0.861886419264, -0.0188853040899, 1.02308485364, 0.993537715761,
        5.77745801407, 21479.9551948]
      - [0.885859153012, 1.00293543044, 1.07019705278, -0.00948183520014, 0.974544671872, 0.985212144988,
        5.5334911218, 20941.3677085]
      - [1.01884681065, 1.22554146353, 0.91311838454, -0.0106687439521, 1.00793151279, 0.998261537915,
        5.76213712166, 20744.8034499]
      - [1.10937478284, 1.07798747339, 0.966465735019, -0.028270066056, 1.04098421784, 1.01733130727,
        5.65767116538, 20889.7406413]
      - [1.06207012808, 1.1904361316, 0.964552023783, 0.0111971230996, 0.956817334183, 0.992837878877,
        5.45426242951, 20845.0566746]
      - [1.12338231423, 0.815032273808, 1.02948845201, 0.0228721073416, 0.95915198862, 1.02793021209,
        5.55074227542, 21337.3993667]
      - [0.92017024144, 1.18159901152, 0.98771027647, 0.0264322868186, 0.957481760129, 0.979776290326,
        5.72351568284, 21022.8436182]
      - [0.853020006792, 0.82268767956, 0.938948920201, -0.0104313185516, 1.0015326808, 1.02291504621,
        5.5594805523, 21970.5201257]
      - [0.977774663663, 1.01462709541, 0.910206806584, 0.00858021692846, 1.01543088332, 0.99316244225,
        5.69352544382, 20582.1991627]
      - [1.00949306622, 0.792019020878, 0.989855160944, 0.00603284562238, 1.03885495849, 1.00844260342,
        5.61535356964, 20184.1179234]
      - [0.996393427546, 1.05576573914, 1.10498968506, 0.00790563639532, 1.04624575359, 1.00014436434,
        5.55286196854, 20415.9352513]
      - [0.997642525094, 1.27194304754, 1.0391136386, 0.0195184871843, 0.950151315022, 1.00426181899,
        5.4446123317, 20166.0953267]
      - [0.863027374129, 0.712962378158, 0.965925346285, 0.0229998665968, 1.04131492335, 0.993647848103,
        5.79890470284, 21594.0234711]
      - [0.892036257064, 0.837892731418, 1.06193764112, 0.0201962798323, 0.991344277912, 0.978248687787,
        5.72398639709, 20744.223687]
      - [0.983176413511, 1.27394757264, 0.860936550268, 0.0115406842652, 0.981458453485, 1.02330452514,
        5.75397095202, 21710.9038125]
      - [0.916020082261, 1.29535419721, 0.959080000435, 0.00374164350966, 1.02044931264, 1.01452701629,
        5.69667006899, 20776.2431428]
      - [1.13360952137, 1.00772198196, 1.01591632622, -0.0280016219297, 1.04980732525, 0.9867302684, 5.57158749851,
        21295.4896062]
      - [1.11936247134, 1.10768863777, 0.939194529704, 0.00720533329943, 1.03402247717, 0.983944344913,
        5.74470611031, 20567.5166369]
      - [1.02576452649, 0.777596956899, 0.938330794038, 0.0220932713441, 1.01869807874, 1.01817601723,
        5.52167491507, 20652.4190506]
      - [1.14119665195, 0.84223385692, 0.938853833143, 0.0014834887641, 0.962271240829, 1.01621498877,
        5.72359964478, 21423.1534118]
      - [1.09452223459, 0.808572725647, 1.067979033, 0.00488210813968, 1.0233223114, 1.00113546632, 5.4396832071,
        21476.1909832]
      - [1.03257647196, 0.981375174759, 0.961222023205, 0.016199986474, 1.00662141368, 1.00124131551,
        5.72193023594, 20412.3038703]
      - [1.02129602365, 1.2323225482, 0.943328543649, 0.015403959101, 0.998407571142, 0.979878867842,
        5.69436273976, 20681.4350151]
      - [0.916126358392, 1.04105653272, 0.852192547677, 0.0233360314587, 0.959848889226, 1.00165245602,
        5.55554604851, 20701.410264]
      - [1.12424512672, 0.834186907484, 0.945652384363, -0.0291894211329, 1.01389179971, 0.998919981562,
        5.75973875592, 21074.4778755]
      - [1.09117187084, 1.18714470429, 0.925465968636, -0.00766840114645, 0.971000882649, 0.995675719663,
        5.72264135255, 20101.6895274]
      - [1.14966340568, 0.921908271561, 0.962344346389, -0.0267477928614, 0.967324751373, 1.00624910969,
        5.67801771495, 21194.3941722]
      - [0.859217159262, 0.740055555466, 1.05801419254, -0.0130810633875, 1.02738856562, 0.990436786225,
        5.72255787483, 21838.0245138]
      - [0.952361849316, 0.769893433401, 1.02006067849, 0.000812312742767, 0.966142540885, 0.992258363652,
        5.44661948633, 20713.2670489]
      - [1.10648530387, 0.823886409374, 1.05929662756, 0.00451825551231, 1.00454495228, 1.02924413865,
        5.61211297995, 21472.883935]
      - [0.997754697754, 0.818928015427, 1.01942574375, 0.0136781408436, 1.02431632873, 0.995179459516,
        5.56278539277, 21158.5930768]
      - [0.985839765213, 0.860539987056, 0.983183384786, -0.0286261007264, 1.02717801986, 1.01538277196,
        5.46923159895, 21170.7927637]
      - [0.861387783228, 0.803605496303, 1.10809659881, -0.0225450395857, 0.966101029105, 0.993741621044,
        5.64552210692, 21015.2914905]
      - [0.975442590618, 0.948531163266, 0.876043847045, -0.00297223293396, 1.00598661843, 1.00810731862,
        5.49595327585, 20196.2147603]
      - [1.11770375191, 1.01137280211, 0.979050700215, -0.00104183586501, 1.03408319957, 0.973066292858,
        5.75294261369, 21034.2165199]
      - [1.04784060283, 0.950757321413, 0.865916283046, -0.00950976850233, 1.01164393777, 0.994122972111,
        5.52301905741, 20609.6591025]
      - [1.05818779066, 1.26527099286, 1.02783102336, 0.00259801227998, 1.02209375629, 0.998009310875,
        5.7673269271, 20624.3571607]
      - [0.969670086675, 1.24210700075, 0.943901379303, -0.0151687769722, 1.0032890226, 0.98206994604,
        5.51480304629, 20543.5645962]
      - [0.939353153155, 0.895792613478, 1.05633696096, -0.0213227388895, 0.97237666579, 0.99798873336,
        5.58285245728, 20682.4803699]
      - [1.1102320941, 0.785255200395, 1.03472252959, 0.0183357350955, 0.981996767582, 1.01963686774,
        5.61350956005, 21018.6844439]
      - [0.999290974729, 0.967637770694, 0.933573825237, -0.019839947093, 1.01215859713, 1.01429559663,
        5.6601478047, 21934.4341956]
      - [0.927996092904, 0.738931810562, 1.13406179053, -0.00866600197712, 0.962123174909, 0.997811893345,
        5.6036053644, 21043.146144]
      - [0.901928935527, 0.93012468896, 0.971607920873, 0.0296880893536, 1.02174471247, 0.999885058917,
        5.44197157114, 20339.1784326]
      - [1.12731144195, 1.25345040797, 1.03046428267, -0.0214674343137, 1.01813016687, 1.02020011947,
        5.70243790811, 21825.4393339]
      - [1.04181317813, 1.09634172174, 1.018979409, 0.0055393863707, 1.00524727622, 1.00080296974, 5.4294188975,
        21032.2479378]
      - [0.960863964915, 0.968740881397, 0.993887119475, -0.0266545915609, 0.954495608158, 1.02503333269,
        5.56690589024, 21983.8400873]
      - [0.995736599733, 0.862384121824, 1.11206210811, 0.0225362292046, 0.981954562033, 1.02126671255,
        5.79060812105, 20584.458285]
      - [0.934580822601, 0.921208161173, 0.917527001498, -0.0101025578302, 0.96287909613, 0.998995886148,
        5.56422960698, 20458.9556241]
      - [0.87014554026, 1.07187137139, 1.09343506938, 0.00423721963756, 1.04491100402, 0.991681816571,
        5.57553140439, 20243.8115173]
      - [0.864516789208, 0.775910631318, 0.901746377595, 0.00609164089915, 0.97829177553, 0.978816634483,
        5.52189578389, 20612.2409847]
      - [1.06950382775, 1.04585781455, 0.981474360628, 0.00406911023417, 1.00694947433, 1.01471676555,
        5.76492064645, 20523.6690721]
      - [1.10516807809, 1.20230586474, 0.935125226679, -0.00974164661939, 1.01108028569, 1.00752609699,
        5.61896216858, 21373.8756747]
      - [0.917336975017, 1.16682496294, 1.08506997702, -0.0186151096716, 0.967210171541, 1.01755394827,
        5.78639531626, 20061.486046]
      - [1.03177535511, 0.727667302015, 1.11063822911, 0.010943676372, 0.960020490961, 1.00235218334,
        5.48499827879, 20844.0623297]
      - [1.08395372108, 0.948570145991, 1.10126585566, -0.0202278803101, 0.970560619699, 0.989548891529,
        5.64134893279, 21485.7107879]
      - [0.928072395298, 1.12585221045, 0.941248766694, 0.00494092441257, 0.990225704871, 1.00309284032,
        5.68236200573, 21445.5536042]
      - [0.927907879235, 0.787075529647, 1.09922736513, -0.0173288555607, 0.964245556366, 1.01513570798,
        5.6344811166, 20215.4291388]
      - [0.861029320927, 0.885960271244, 1.09680624448, -0.00171079962495, 1.00103117054, 0.970378532879,
        5.72357343681, 20651.5212569]
      - [0.994021758989, 1.20549169073, 0.88271564944, 0.00319296646693, 0.986292830814, 0.983371251136,
        5.47718342079, 20050.9260351]
      - [0.963398820373, 1.01475029638, 1.1214814483, 0.00441069464653, 1.04060980884, 1.02065240579,
        5.64320278713, 20683.933475]
      - [0.919250066473, 0.805910672927, 1.0779786739, 0.0155521578312, 1.01199875725, 1.00778149251,
        5.79144902979, 20003.042721]
      - [0.892167801871, 1.22800288556, 1.04164680405, 0.000157790150943, 1.03188539354, 1.01632272255,
        5.43676866941, 21318.5148057]
      - [0.916617633228, 1.14990986995, 0.874681468257, 0.0281042950895, 1.04172521475, 0.973582644752,
        5.5601490943, 20140.3512743]
      - [0.938023151437, 1.00228848195, 1.09038622886, 0.0212983844454, 1.04413602494, 1.02008656785,
        5.7715717397, 21520.1602207]
      - [0.986679568809, 1.20642965992, 0.856445567672, -0.0222158717665, 1.01184415791, 0.996781645372,
        5.66745849905, 20822.223669]
      - [0.980002519026, 0.934154529047, 0.961116962926, 0.0190050859362, 0.95730474461, 1.00696194329,
        5.51798724474, 20398.9722125]
      - [1.1498796245, 0.722197983336, 1.06178815175, 0.0115015198105, 1.03240933365, 1.01401505265, 5.74107943442,
        20010.2290231]
      - [1.06854379176, 0.836809637424, 0.862443794304, -0.0157350998613, 0.95995506658, 1.0153114736,
        5.51792641291, 20421.7504451]
      - [1.0301129483, 1.00897031764, 1.08647029006, 0.00871070376418, 1.01334903172, 0.99127081799, 5.43999361614,
        21676.4401149]
      - [1.07321537412, 0.940716939389, 0.982635120914, 0.0233847837507, 1.00547445207, 0.998709595901,
        5.57337439063, 20710.3603051]
      - [1.12436825611, 1.12784428296, 1.01020489845, -0.0115636795534, 1.02487764896, 0.998962559903,
        5.59422054985, 20718.2734438]
      - [1.12623726413, 1.13122966998, 0.892135025017, -0.013854639378, 0.974469085697, 0.974267791657,
        5.78947861652, 21887.8473373]
      - [0.891106162792, 1.05298690651, 0.940435130815, 0.00139227504736, 0.999042223033, 0.990688715179,
        5.5007868869, 20182.2072308]
      - [1.11809045874, 1.27227494569, 1.05011384543, 0.00434574500508, 1.03005097124, 1.00550531892,
        5.75786327993, 21932.8042545]
      - [1.03086600354, 1.17053059988, 0.91647635879, -0.000810184740192, 0.950738423905, 1.02624861259,
        5.51433645324, 21429.7122954]
      - [1.05204715919, 1.08412700764, 0.959645193205, 0.00219583713114, 0.961052796479, 0.998998601852,
        5.60829994306, 21255.3507138]
      - [1.00400341987, 0.971485536494, 0.96692992978, 0.0217839766602, 0.969551216117, 1.02808293893,
        5.4093195443, 21505.0890293]
      - [0.850538460426, 1.23013734817, 0.920053270324, 0.00640575645294, 0.963096488742, 1.02679437192,
        5.54306056108, 20085.1024136]
      - [1.0568435452, 0.70916250192, 1.08270629718, -0.00675879870851, 0.973172728015, 1.01082277014,
        5.5561439679, 21323.8505597]
      - [1.10942020475, 1.20431382515, 0.976223289276, 0.00645487938753, 1.04259545643, 0.975515012793,
        5.78488092595, 21571.0235509]
      - [1.05698441014, 0.735195680467, 0.966459355062, -0.0297001408449, 1.0273996345, 1.0040678289,
        5.41731023654, 20804.9335246]
      - [1.03142921632, 1.02319053323, 1.01920724106, -0.0288255614729, 0.99354335192, 0.974729740742,
        5.6720141747, 21143.4475153]
      - [0.942510620678, 1.25601658982, 0.893393742657, 0.0196325834602, 1.04821163955, 0.979373448018,
        5.77439178585, 21085.328353]
      - [0.924185249531, 0.807960345987, 0.888623234988, -0.0239159034544, 0.983544988512, 1.01330443378,
        5.4418169267, 21081.3903405]
      - [1.13937247442, 0.914664122131, 0.850107603605, -0.00775830308643, 0.98997907128, 1.01534909715,
        5.50359558811, 21240.0276094]
      - [1.08626191127, 1.26915848443, 0.98479621311, 0.0257234566578, 1.03918305502, 0.974030999575,
        5.5292192343, 20938.626924]
      - [0.993624263832, 0.941860607342, 0.960602551187, -0.00660940176467, 1.03407982364, 0.980616420976,
        5.46092486007, 21036.0582082]
      - [1.01792569431, 1.05163587528, 1.06593799105, -0.0268026379234, 1.00262895516, 0.975871883299,
        5.74829953551, 21031.9096042]
      - [1.13663386825, 0.845370134441, 1.04286759308, -0.00579562076044, 0.993475077832, 1.02137318569,
        5.65627254067, 20274.4612985]
      - [0.868016053044, 0.76497847889, 1.00096453519, -0.0141663816925, 0.973980961745, 1.02469446664,
        5.63286128642, 21595.7134041]
      - [1.0896483662, 1.05894723969, 1.11224558504, -0.025577126682, 1.01521300113, 0.980991965562, 5.58404875048,
        20543.2445407]
      - [1.11179975241, 1.19708877838, 0.884642824174, -0.0141095286084, 1.00550074145, 0.984733519404,
        5.48709211427, 20948.3104416]
      - [0.969884858419, 0.877986073065, 0.992005384329, 0.0283496212116, 0.985038235084, 1.02856047892,
        5.79049672066, 21672.6555811]
      - [1.03798154209, 0.826244399048, 1.06853350536, 0.0233515858798, 1.01455288367, 1.01669098828,
        5.51944753066, 20034.4815802]
      - [0.993088214928, 0.985759518459, 1.06713602645, 0.00583632872278, 1.01565068845, 1.00014935904,
        5.76821819268, 20474.1115822]
      - [0.932394192065, 1.01319982385, 1.09642224137, 0.029809051435, 1.04373537614, 1.01571011196, 5.42110343111,
        21500.048272]
      - [1.13956362008, 0.900061470149, 1.11680973865, 0.00336911020164, 0.954402775138, 0.984834996646,
        5.45804221103, 20151.6756191]
      - [0.911294070998, 1.23872308332, 1.06078701205, -0.0120413822276, 1.00122255024, 1.01677298482,
        5.54407705941, 21617.1265452]
      - [1.01555587609, 0.888845229181, 1.1164706268, 0.0205222602971, 0.969940636943, 1.00423280725,
        5.77894262662, 21046.3762214]
      - [0.860080709295, 0.882074167641, 0.891609001927, -0.00533726673955, 0.981348988904, 0.973419682653,
        5.66649084799, 21466.4944143]
      - [1.00250282711, 1.02102953351, 0.94809463474, 0.0051353955181, 0.99704328031, 0.971165198507,
        5.53368408965, 20687.0427573]
      - [1.05807977489, 0.921793433173, 0.871884393412, -0.0210613921192, 1.01116833675, 1.01445549848,
        5.62180912812, 20308.1359202]
      - [1.06915221476, 1.10549543432, 1.02937621198, 0.0150564702301, 1.02843635762, 0.997634081989,
        5.73380869027, 20313.3125276]
      - [0.880397927484, 1.11540381674, 0.907592247781, 0.0164696578748, 1.02875591794, 0.983716802796,
        5.66970085483, 21045.8979269]
      - [0.949021162964, 1.21687432139, 0.970525994636, -0.0118442233234, 1.01737391198, 0.985905659076,
        5.46042617075, 20934.8150671]
      - [0.970633863836, 1.16912362542, 1.09097294794, 0.0241436387094, 1.02167824619, 1.0008666147, 5.61794254643,
        20282.8015364]
      - [1.09051171348, 0.730795502515, 1.14887640331, 0.0145434543066, 0.986097015022, 0.978680691461,
        5.65353148351, 20370.8742703]
      - [1.10096432204, 1.02613296238, 0.9474143766, -0.0190542926822, 1.04094661392, 0.981770687236,
        5.66639676998, 20647.0063218]
      - [0.994867974145, 1.23317522153, 1.11524884815, -0.00997024559532, 0.995810237106, 1.02119730661,
        5.72904702479, 20538.9679136]
      - [1.12957401435, 0.768402197526, 0.938268019243, 0.00804728755333, 0.957350715085, 1.01765030826,
        5.68476293494, 20252.1994494]
      - [1.03666806054, 0.866057777502, 0.930487961032, 0.0227698712573, 0.995398060689, 0.990301017184,
        5.74909356872, 20884.5005837]
      - [1.06098119174, 1.26663601066, 0.932204296733, 0.0137777130807, 0.980439882481, 0.976190493734,
        5.67684353136, 20281.8372016]
      - [1.07326510415, 1.23298729187, 1.13737288553, 0.0134152286524, 1.00465409736, 0.970430460005,
        5.791484349, 20702.9550782]
      - [0.910596726873, 0.903026247493, 0.880825624503, -0.0186607593981, 1.02166866044, 1.00195441768,
        5.70600109583, 20632.8037437]
      - [1.02964876949, 0.86967142774, 0.873519292289, -0.0105731303655, 0.974067954365, 1.01382424892,
        5.4539054712, 21678.4664022]
      - [1.13359109053, 0.911981242438, 0.949639285367, -0.0169080843671, 0.996365895501, 1.02154295784,
        5.66464806055, 21075.0281741]
      - [1.00041683494, 0.963062245668, 0.925460215966, 0.0103911534032, 1.04468282805, 0.97777362297,
        5.46903301341, 21868.4627122]
      - [1.08323264808, 0.967685808456, 1.09070882568, 0.00720760281024, 0.969090178045, 0.992337267386,
        5.41747626773, 21674.7229745]
      - [1.03433897749, 1.0135598552, 1.06166749618, -0.0120805863451, 0.958467413687, 0.97326386189,
        5.44997598235, 21137.4939756]
      - [0.993969453372, 1.21293162845, 1.09777148868, -0.0288650569656, 1.02607636843, 1.00484995398,
        5.7526516998, 20776.5009362]
      - [1.01273448787, 1.16291646891, 1.06634674105, -0.0125080294817, 0.996143373769, 1.02192619574,
        5.69639863564, 20640.6191686]
      - [0.919493277738, 0.923244709223, 0.87633998787, 0.0164952950342, 1.01556713705, 1.00887373374,
        5.77887333832, 20318.074193]
      - [1.00252938424, 1.00008754229, 0.898204870324, 0.00783614521476, 0.969165585352, 1.00901920058,
        5.45550365308, 20319.9589781]
      - [1.14314766186, 0.814745445357, 0.906341239033, 0.0145335471184, 0.954806969326, 1.00819049077,
        5.56999490501, 20030.4650396]
      - [0.975609393338, 0.717264343499, 1.09408301515, -0.0231463468742, 1.03550594934, 1.01249997987,
        5.78602541803, 21184.8716601]
      - [1.14099120289, 1.11575991935, 0.966397536574, 0.0131761642206, 1.01220198436, 1.0136192078, 5.47303837551,
        20392.4123547]
      - [0.942953516656, 1.05785900037, 1.0005302655, -0.00466816726523, 1.01121153846, 0.983384508131,
        5.60167563768, 20604.4588048]
      - [0.874714206315, 1.05404375305, 0.911703975224, 0.00764334035413, 0.977277745058, 1.00557143553,
        5.74678828246, 20010.6545602]
      - [1.02865254568, 0.709767531924, 1.0386626628, 0.00284292373606, 0.991726498451, 0.974153704632,
        5.52934104695, 20748.4955732]
      - [1.08176229758, 1.01781071704, 0.917747095687, 0.0153202923401, 1.01320545389, 0.97000764225,
        5.54073963463, 20254.943237]
      - [1.02757199497, 0.930760514725, 1.00985084001, 0.0157605062934, 0.996813556802, 0.9860322546,
        5.40091082674, 21565.9816099]
      - [0.998315185903, 0.874161224117, 0.918613808258, -0.00193107646121, 1.02871372874, 0.98446789472,
        5.46636353841, 21077.931571]
      - [1.00576131352, 1.18042706748, 0.936548924133, -0.00370664187866, 0.98307196873, 0.976343987226,
        5.52380069615, 20935.3784655]
      - [1.10179141419, 0.851956547772, 0.960429697773, 0.00684780013972, 0.958723685836, 1.01901064885,
        5.44076622133, 21670.085589]
      - [0.851883928792, 0.919138051542, 0.851040318784, 0.00156730252583, 0.953258070468, 1.01689042403,
        5.40911185255, 20919.0699185]
      - [1.03957759067, 1.12110082838, 1.12812231506, 0.0104964909806, 1.03935446194, 0.98332451642, 5.77021805481,
        20441.4618655]
      - [1.10684215058, 1.14562569434, 0.882317773115, 0.0213404519806, 0.978574058846, 0.988500740015,
        5.76272923519, 20069.566188]
      - [1.07842370165, 0.89613290424, 1.13134216635, 0.0130601953075, 0.977974325099, 1.00630249843,
        5.69785491192, 20148.8439383]
      - [1.04760830035, 0.87552925184, 1.14917207394, 0.022956841317, 0.955846160459, 0.973843035015,
        5.6721069236, 20048.700545]
      - [1.09123679884, 1.25843126634, 0.866567549508, -0.024639905285, 0.981272010161, 0.971590134904,
        5.74990450147, 20347.6670695]
      - [0.921295955326, 0.85465639509, 1.03371350152, -0.0143785201604, 1.04691792998, 0.983787055932,
        5.65159780512, 21189.0464352]
      - [1.13888467633, 1.04880666078, 1.13653290315, 0.00649439036763, 1.0275493172, 1.01757885871, 5.46761552961,
        20162.1972523]
      - [0.947247547052, 0.851337926411, 0.877326560154, 0.0212371505597, 0.978573187369, 1.02535220136,
        5.74494432804, 21439.1527386]
      - [0.988704843658, 1.26522713226, 0.859753568621, 0.0200474313678, 0.997183572706, 0.999888430323,
        5.77622284029, 21220.0260288]
      - [1.04519041974, 1.10842390007, 0.907857440741, -0.0176320793556, 0.989771381173, 1.00001896214,
        5.53423197959, 20729.7688011]
      - [1.01639818836, 1.02070197189, 1.11327784893, -0.0175973654794, 0.967037595669, 0.98513814979,
        5.59775878873, 21413.636539]
      - [0.965954211977, 1.19226957252, 0.851875449083, -0.015521411387, 0.963795491108, 0.987051719611,
        5.55941608909, 21610.022881]
      - [0.906404573519, 0.80114441892, 0.866640039036, -0.00988640206301, 0.974581123258, 1.00859595955,
        5.59079083069, 21562.2581937]
      - [0.983439909916, 0.890576936458, 1.10763597843, -0.002416696503, 0.990203220253, 0.985206178493,
        5.50992473198, 21121.1885093]
      - [1.09212987516, 0.794321968718, 1.06936638664, 0.0221939850873, 0.963820006654, 1.01125744281,
        5.69009603178, 20357.88192]
      - [0.927943859294, 1.15793518063, 0.878285690963, 0.0230353615739, 0.952533048044, 0.993161888682,
        5.56030925778, 20591.7554106]
      - [0.925021889413, 0.969168226471, 1.10359596894, 0.0154467724579, 1.04043544236, 1.02278853439,
        5.62592518261, 21675.7975697]
      - [1.01123525662, 1.14621514247, 0.939594397382, -0.0181192928709, 1.00823080073, 0.991488017454,
        5.7722981533, 20211.3492247]
      - [0.975334705975, 1.15600577713, 0.897690832959, -0.0239180027207, 0.991755427781, 1.00437490333,
        5.5326240398, 21129.0069064]
      - [1.03526598705, 0.981575022204, 0.916446355739, -0.0197433267886, 0.964555726586, 1.00400063789,
        5.41884244672, 21181.463343]
      - [1.06368360798, 0.963989528615, 0.90384257102, 0.00700892053343, 1.0013417492, 1.02416069013,
        5.45581541094, 20593.9234846]
      - [0.869780567487, 1.25341539039, 0.94527880092, 0.0193734739717, 0.988880531102, 1.0100384141,
        5.79949165719, 20709.5640379]
      - [1.12677756699, 1.21150853583, 0.948910503236, 0.014340021877, 1.01957444744, 1.01106987762, 5.69659099135,
        20355.8412359]
      - [1.04579278851, 0.950529083909, 0.965461408133, -0.0139332342328, 0.957089732298, 0.972119766276,
        5.76276364848, 21453.8406495]
      - [1.13512081818, 1.21918814922, 0.972634759586, -0.0173830663635, 1.01654359919, 0.998667944263,
        5.41639998019, 20078.0433799]
      - [1.06780619342, 0.990138269642, 1.07672536854, 0.0211981390407, 1.00299907613, 0.984661772522,
        5.75287539749, 21739.7804196]
      - [1.06153553991, 1.29099148778, 0.951061308031, -0.00397985659883, 1.00699398166, 0.989413869829,
        5.75051570691, 21405.2068447]
      - [1.09079168996, 0.903551269295, 1.03673310005, 0.0139410739768, 1.01963029759, 0.970513681222,
        5.53245595903, 21314.9205819]
      - [0.878302025724, 0.874737644672, 0.927043444842, -0.00709449473629, 1.00290837333, 1.00225104799,
        5.70429674926, 21612.2169793]
      - [0.979257549324, 1.28549952086, 0.879739595913, -0.0129828921296, 0.999304692219, 0.987204961375,
        5.56625367035, 21866.3967291]
      - [1.04153994311, 1.29133016139, 1.03862797185, -0.00383027640975, 1.026286297, 1.02123560133, 5.71647446032,
        21869.2714767]
      - [1.14996241645, 1.0337788869, 0.895042666477, 0.0125031318935, 1.04162404858, 0.991561086618,
        5.55793504784, 21693.1754118]
      - [0.963242965877, 1.10787133301, 0.910376819228, -0.00334283703273, 0.954883539476, 1.02277052746,
        5.42978175112, 20137.3396925]
      - [1.13244350686, 0.834272077955, 0.88183463378, -0.0170041381047, 1.04350115392, 0.971611838271,
        5.62542508355, 21221.2470505]
      - [1.06113112529, 0.924332928655, 0.899138717055, -0.0015273293262, 1.03627910487, 0.996771418495,
        5.72021464669, 20194.58079]
      - [0.950914852558, 0.719476597579, 0.88242460846, -0.028134049804, 1.04906227246, 0.99208625228,
        5.47334611643, 21302.8195315]
      - [0.903910794747, 1.03906734975, 1.06327834489, 0.0232847422171, 0.998519533694, 0.970768637847,
        5.64503029364, 21820.5407063]
      - [0.910550991981, 0.983318316631, 1.11769254599, 0.0296416600182, 0.967319444823, 1.00835148908,
        5.74266837926, 20636.2018354]
      - [1.14552502679, 1.08581995882, 0.96522199235, -0.00241271963578, 0.972861763172, 1.00149393731,
        5.40813276908, 20441.6598011]
      - [0.961253830617, 1.16041220758, 1.07416305513, 0.0191737942315, 0.955239981477, 0.978155781269,
        5.50083295275, 21880.9523541]
      - [0.928658574592, 1.2368963808, 0.919448084502, 0.0252975224201, 1.03801293161, 1.02727678675,
        5.41928718629, 20274.4987255]
      - [0.907461967986, 0.764295413152, 1.01329343246, -0.0152936672807, 0.97042491876, 1.01285615033,
        5.6880007118, 20264.612469]
      - [1.04157274372, 1.276167397, 0.978981779104, -0.0167309836611, 1.03102550537, 1.00828838162, 5.65773157628,
        20316.320513]
      - [1.08800960771, 1.12757689884, 0.894580235649, -0.00620648900375, 1.04247732318, 0.970087215262,
        5.69406942513, 21921.0322094]
      - [0.917182579268, 1.04564230371, 1.10640157246, -0.00918317035598, 1.0437822189, 0.986897763971,
        5.53098109758, 21186.3779421]
      - [0.892160473425, 1.14745317638, 1.06121705043, -0.0104344124828, 1.04695896552, 1.0210382575,
        5.57587126959, 21126.9774183]
      - [1.12409379153, 1.01655300465, 0.971372529887, 0.0038651990643, 0.967000458868, 1.02459015728,
        5.41788538059, 21711.9605272]
      - [1.08495993492, 0.882864886038, 0.998789220743, 0.00589553865961, 1.00930191425, 0.983241409947,
        5.66904329668, 21353.7467124]
      - [0.938060527078, 0.708913020786, 1.07719975707, 0.0202883167161, 0.974675202828, 1.01202117858,
        5.55212504563, 20331.8086072]
      - [1.0288498687, 1.00354459953, 1.04785984183, -0.00866690582173, 0.996367837002, 0.989160791005,
        5.6766048655, 20128.7711812]
      - [1.05590386681, 0.947359484862, 0.940256646143, 0.00804412321828, 1.00843399741, 1.02391944225,
        5.54438442327, 20457.9622476]
      - [0.920830033327, 1.24501314344, 1.10676793487, 0.0186266894475, 0.954831013196, 1.00402302677,
        5.63338796267, 21648.779224]
      - [0.87290833751, 1.12107801857, 1.05185604059, -0.02011315563, 0.980937490064, 0.994075208186,
        5.5605608007, 20823.9486639]
      - [0.911410078313, 1.19566072309, 0.976353121944, 0.0176625999349, 0.999521456397, 0.997078775264,
        5.6674964356, 20855.5862731]
      - [1.14037046051, 0.956519743819, 1.1028097657, -0.0188602984706, 1.00065934269, 0.987359592482,
        5.664118508, 21908.5105486]
      - [0.960251058164, 1.23457112973, 1.07228898844, 0.004943164938, 0.972166876437, 1.00116883314,
        5.51960773234, 20530.8913412]
      - [0.886073231529, 0.872932421351, 1.1325560999, 0.0186936433581, 1.02442256281, 0.975372727158,
        5.40755896529, 20255.8489861]
      - [0.858875390691, 0.729151985102, 0.935422298343, 0.00827680647373, 1.02672081067, 1.02205413444,
        5.49357774764, 20821.8140672]
      - [1.01765993648, 0.752730280131, 0.891187204722, -0.0296300611149, 1.03597574418, 0.979037283991,
        5.50774910147, 20483.5209109]
      - [1.14371740907, 1.01002418955, 0.98463472888, -0.000115022186501, 0.951876264577, 1.00817405318,
        5.4993626206, 20482.2913986]
      - [0.980868442087, 0.755625122948, 0.90008351835, -0.0242072762367, 0.974976663026, 0.994419179812,
        5.55285024965, 20952.9779286]
      - [0.96859708958, 1.02413137373, 0.867230491719, -0.0197312961363, 0.998581545132, 0.971775381591,
        5.47080550819, 20080.4022928]
      - [1.11022934577, 1.07975680128, 1.09391011744, -0.0113627270423, 1.00417642576, 0.989604941053,
        5.47459284718, 20802.2998458]
      - [0.871719354975, 0.985311403784, 0.928427326525, 0.011524079436, 0.950543333431, 0.97852859485,
        5.59126003526, 21693.8525118]
      - [1.12703242933, 1.23199703266, 0.909014899266, -0.0159423984876, 1.0421314931, 1.00980796596,
        5.51330208061, 21000.8457852]
      - [1.13598298846, 1.02865131732, 1.14556955897, -0.0134847229013, 0.963423592551, 0.984660782909,
        5.53887917204, 21826.4141761]
      - [1.09498612046, 1.01209847515, 1.1078701492, -0.0128715271473, 1.03820040399, 1.02800953818, 5.5007071583,
        21690.4043053]
      - [1.01578895503, 0.8568773842, 1.04389239312, 0.00544599976155, 0.989298103007, 0.998771142193,
        5.57223615526, 20497.7648622]
      - [0.960935414659, 1.29315102806, 1.05704723292, 0.00256808758012, 0.992402820535, 0.992917916591,
        5.47994978326, 20251.0285092]
      - [0.976577163179, 1.03052083746, 1.0830264081, -0.00193054598432, 0.977843807921, 1.00385754775,
        5.68836798992, 21318.7515408]
      - [0.93767114818, 0.889378153682, 1.11958172039, 0.0252886652434, 1.04531951024, 1.00795498424,
        5.60637753845, 20625.9497004]
      - [0.872529337373, 1.08991080664, 0.984220905483, -0.0087887249293, 1.04358678344, 0.982689013336,
        5.48724526799, 20250.0804656]
      - [1.07033608925, 1.02871539415, 1.06397383033, 0.0176793155282, 0.970465723536, 1.00626405063,
        5.64039732716, 21559.9487606]
      - [1.04107966027, 1.0211316294, 0.881362043095, -0.0186271026758, 0.968448723248, 1.01126482529,
        5.67542162722, 21529.4165759]
      - [1.10085795657, 0.978484441596, 0.92039031902, 0.00923625055907, 1.01605802864, 1.02089456139,
        5.67935770057, 20144.8711335]
      - [0.977490649451, 0.903307354033, 0.968851023796, -0.00508720575757, 0.993490626241, 0.971495650665,
        5.55585880405, 20942.218187]
      - [0.867322733961, 1.23689486158, 1.10576618797, -0.0109007738117, 1.03456529015, 1.00002989144,
        5.7125826056, 21827.7342005]
      - [0.903626220333, 1.00789410307, 1.03277370391, -0.00158159089932, 1.01323053319, 1.01044685519,
        5.78195071681, 20642.7046313]
      - [0.972736024805, 1.08173043307, 1.14351320788, 0.0294601837352, 1.02007142188, 1.01581283605,
        5.68605693054, 21664.0378465]
      - [1.10465623843, 0.883393581183, 0.878801955593, 0.0172641041178, 0.987456823966, 1.00898309488,
        5.53752143356, 21759.7923341]
      - [0.869604103521, 0.994019597541, 1.06539199419, 0.00554117399692, 0.956723792944, 1.01282581443,
        5.78348156851, 20253.3519013]
      - [0.889991904995, 1.17507021405, 0.864550537236, 0.0274980690559, 0.986862343425, 0.971896310121,
        5.44241317981, 21062.6284575]
      - [0.949523636127, 0.888021549049, 0.967009217785, 0.0188015256701, 1.0257970017, 0.986191245197,
        5.78934894371, 21625.7567761]
      - [1.13387820172, 1.10291703738, 1.1444914435, 0.0224501320074, 1.00263841226, 1.01680853997, 5.73957277052,
        21653.5503861]
      - [0.991728926488, 0.945458500095, 0.913321558935, -0.0244312806566, 0.985748900259, 0.987266539718,
        5.68267007326, 21418.7238944]
      - [1.13448572973, 1.03804598096, 1.04115874648, -0.00369236957614, 1.00456881047, 0.998000585545,
        5.43784409531, 20839.7209693]
      - [0.930668952236, 0.96519177541, 0.990060923696, -0.0112643346147, 0.977940820718, 1.01074027509,
        5.56175281307, 21769.0611502]
      - [0.952991856462, 0.970661276292, 1.08539888656, 0.00581136660783, 1.03665490709, 1.00445851925,
        5.78600443438, 20638.6648924]
      - [0.941466175646, 0.721787486453, 1.01708260088, 0.0182025148014, 0.962314200681, 0.980044316886,
        5.60896084259, 20107.6728607]
      - [1.06312830257, 1.26122052978, 1.1003264004, -0.0130313493574, 1.03774464272, 1.00159133918, 5.4464136172,
        21104.3361097]
      - [0.955374244248, 0.947128688967, 0.928700540807, -0.01093507532, 1.0490596882, 0.971188734386,
        5.63728178472, 20706.1797555]
      - [0.862155195601, 1.17646461061, 0.88950488266, 0.0269501126707, 0.971256323034, 0.98961150726,
        5.51689291222, 21467.6450502]
      - [0.905018020418, 0.948229556262, 0.864321892301, 0.0110659390321, 0.975013348748, 0.989735387242,
        5.51423980498, 21698.4991774]
      - [0.935940173526, 1.15868556795, 1.10164357567, -0.0221612688007, 1.03256727402, 0.977348836215,
        5.49150231173, 20388.5875113]
      - [0.936613647841, 1.19044604076, 1.02422401748, -0.0269383893189, 1.01232721652, 0.972308049139,
        5.4293029022, 21652.4727037]
      - [1.01601225012, 0.776258011094, 1.09062681379, -0.00624442185773, 1.00644119787, 0.997313635058,
        5.51915062572, 20781.6669039]
      - [1.00491569569, 1.07796062841, 1.01827457375, -0.00563113856397, 0.956506367426, 1.02143337517,
        5.63180276579, 20220.6113904]
      - [0.912031058948, 1.18092769307, 1.13906505618, -0.0246574177345, 1.01698444121, 1.0259642478,
        5.46583942273, 21999.9416484]
      - [1.10092342688, 0.750453700971, 0.921044873376, -0.00916261645336, 0.951390107172, 1.01030213538,
        5.62597686977, 21925.2573567]
      - [1.04086814123, 1.09280074928, 0.875758545592, 0.00588627813737, 1.00010537963, 1.02772250509,
        5.45340109022, 20594.7852163]
      - [1.07822061631, 1.27797781968, 0.91387342177, 0.0262518997878, 1.02918116745, 1.00764441152, 5.40195092959,
        21660.2187644]
      - [0.98253922855, 1.22639723427, 1.00125241294, 0.00217300933275, 0.973498526986, 1.01231198735,
        5.75737657826, 20949.1356695]
      - [0.904175121834, 1.05864969292, 0.852022930625, 0.022472977507, 1.04626414645, 1.01716773601,
        5.47156560189, 21894.6230815]
      - [0.907832988922, 0.741750393552, 0.92196522462, 0.00509063162477, 0.981989749429, 0.993457353463,
        5.76744849511, 21786.6748158]
      - [1.06138146903, 1.04864416257, 1.12964423937, 0.0058377151129, 0.980653500643, 1.00481794435,
        5.46826818601, 20118.5613198]
      - [1.13360839529, 1.23701814606, 1.0634906944, 0.0203448517886, 1.04398604711, 0.981471542185, 5.55396383712,
        21815.4276841]
      - [0.885862667779, 1.2454702476, 1.04360906577, 0.00771866480845, 1.02044730137, 1.00018825021,
        5.78511892273, 20084.3759152]
      - [0.932621133835, 1.09561609788, 1.12862436047, -0.00498590602851, 0.96806987669, 1.0079826381,
        5.73626101841, 21594.527546]
      - [0.962097519496, 0.784293425444, 0.942254756168, 0.0198971694925, 1.03689985782, 1.02587171926,
        5.47680212329, 20075.0202939]
      - [0.950400895209, 1.19413147027, 1.03599970464, 0.0201904734552, 0.973669734688, 0.988380743768,
        5.65008687875, 21596.1975621]
      - [1.09595701736, 0.862882289711, 1.14475862009, -0.00285609117756, 1.02821414788, 0.970538366582,
        5.70783216503, 21537.6766948]
      - [1.03852040715, 1.06340766917, 1.04964377094, -0.0233029533489, 0.980719012986, 0.990738371164,
        5.59492790387, 20079.62203]
      - [1.1329362875, 1.13775997645, 1.11869625876, -0.00394695662064, 0.96927252592, 1.00960524913,
        5.77355056184, 20694.8261977]
      - [0.896290183334, 1.26509315321, 1.13044853304, -0.00984340994706, 0.968673520581, 1.01564091985,
        5.75255058016, 20071.1707012]
      - [1.13474242426, 1.16125960928, 1.09838994209, 0.00432984803431, 0.973575762996, 1.01819887598,
        5.74819448156, 20105.2874971]
      - [0.871386630402, 1.04801389443, 1.14244404879, 0.0250348412034, 0.993559758719, 1.00457907115,
        5.45285833243, 21446.7412212]
      - [1.13624467675, 0.943761635558, 1.14669509838, -0.00180596617273, 1.00569471952, 0.976226536904,
        5.58727958171, 20915.701565]
      - [1.01499137682, 0.876988748681, 0.945044152659, 0.0278316068688, 0.987682294683, 1.01567381998,
        5.4853856063, 21891.9862056]
      - [1.05024274218, 0.780812671443, 1.03713680051, -0.0165890521571, 0.978113440562, 1.02659754857,
        5.43585697784, 21456.6136831]
      - [1.00350068624, 0.916274647264, 1.09309561856, 0.00349824508688, 0.962513218264, 0.994245504941,
        5.68464147141, 21752.8254958]
      - [1.06292659144, 1.12265975538, 0.919784107313, -0.0230194233406, 1.01940543388, 1.00991974347,
        5.67776094342, 20516.1413126]
      - [1.10214022336, 1.00756387714, 1.05609110592, 0.0241790532257, 1.00302029638, 1.02424225115, 5.5239566867,
        21672.3318144]
      - [1.01138384668, 1.14711444613, 1.05320568261, -0.0167411196039, 1.0042432272, 1.02351669127, 5.78619868499,
        20885.4113194]
      - [1.00398595638, 0.834380109961, 1.13197994542, 0.0283204836612, 0.989494255837, 1.02030172294,
        5.79777571615, 20714.8821234]
      - [0.934700720974, 0.71565977184, 0.972686145444, 0.0202441051748, 1.00278492118, 1.00626098423,
        5.72742644087, 20267.186926]
      - [0.93414849733, 1.04802474405, 1.07618273201, 0.00254586166323, 1.00252678262, 0.988872877328,
        5.50389682264, 20329.0829318]
      - [1.04520101318, 1.06862189507, 1.11790485808, -0.00123638736669, 1.04437412076, 0.972409125542,
        5.4310433779, 21561.5313402]
      - [1.12211709015, 0.935228770756, 1.0230237536, -0.0115578299376, 1.00378087368, 0.97416501926,
        5.72623768612, 21113.4272988]
      - [1.00606245734, 1.06852498886, 1.07377546293, 0.0259251880719, 1.01566089868, 0.983584737473,
        5.78995772054, 20077.6699952]
      - [1.04582644305, 1.02441229993, 1.14679940866, 0.028670809203, 0.973574298144, 1.02029314589, 5.46141026853,
        20831.5462742]
      - [1.12908221723, 1.12430074542, 1.09286130335, -0.0138570205075, 0.996588239039, 1.00265421107,
        5.6207893334, 21835.1910993]
      - [1.04482042906, 1.29047899913, 1.04597830659, 0.013093176871, 0.950102275363, 1.00184971694, 5.49890048332,
        21326.951497]
      - [1.10034241223, 0.972737492782, 0.916990774972, -0.00265572064947, 1.0328393343, 0.972801932911,
        5.69333413407, 21197.5554802]
      - [1.12659670235, 0.882638594194, 1.02608063986, -0.0258416181283, 1.00145376626, 1.02627565162,
        5.74498245694, 21507.8984501]
      - [1.06767590969, 0.747944201865, 0.930651940845, -0.0282517007883, 1.00248982899, 1.02755725098,
        5.78701056754, 21874.3663804]
      - [0.990530699201, 1.18819048327, 0.945876105876, 0.00524734486293, 1.01929082356, 0.977898629106,
        5.71972243196, 21564.9050101]
      - [0.90606210354, 0.707887967173, 1.02005416375, -0.0283256049793, 1.04666114298, 1.00396738929,
        5.78112656975, 20877.0201325]
      - [0.981452168661, 0.902357933432, 0.926967449054, 0.0137566995817, 0.950917629649, 0.998215883724,
        5.60545414317, 20421.9896243]
      - [1.03766665734, 0.887675184973, 1.05046800019, 0.0169889201841, 0.95936465916, 0.970367105225,
        5.41812457426, 21713.0811309]
      - [1.0754127685, 1.25119940323, 0.94873244236, 0.0299352982761, 0.96401680904, 0.988185920912, 5.58007462692,
        20364.8969403]
      - [1.14040739153, 1.23469601022, 0.935156092624, 0.0255235985843, 0.974450653242, 0.987150771066,
        5.62359699593, 21116.5049873]
      - [0.884847195572, 0.953905375062, 1.0794429531, -0.0125368520458, 0.98811322464, 0.988167385724,
        5.47348665218, 20705.3732966]
      - [1.00373216114, 1.22560867244, 0.989044620166, -0.00413356966636, 0.98866210893, 1.01512916311,
        5.68568864651, 21463.6141832]
      - [1.12179523889, 1.10335496001, 1.02231851928, 0.00790073277996, 0.995235416369, 0.976491921524,
        5.64941163026, 20446.9339601]
      - [1.12299086364, 0.887327749163, 1.07897483859, 0.0130262496548, 1.02612962382, 0.995873644022,
        5.45612631891, 21879.1979085]
      - [0.919825955794, 1.21023337653, 0.861749062752, 0.00295859539172, 0.983543160469, 0.984974476066,
        5.54690704962, 21382.5900698]
      - [1.14348419374, 0.921201601018, 0.868003312446, -0.0211427385413, 1.01634746525, 0.979171845359,
        5.52334239516, 20188.2013085]
      - [0.925970907936, 0.98893628889, 1.01430335388, 0.000707558122502, 1.03808088659, 0.981142149803,
        5.65712364528, 20305.8342001]
      - [0.958142186542, 1.27561557629, 0.88327888202, 0.0156470239623, 1.02967556522, 1.00393605249,
        5.40568993622, 20539.8903246]
      - [0.90735914978, 0.747174007507, 0.909118921942, -0.0180276801576, 1.04406613635, 1.02753473665,
        5.42721325822, 20875.2632129]
      - [0.860109523783, 1.27786139694, 1.13300591005, 0.0145641067981, 0.996975659037, 0.976237944452,
        5.54253695392, 20531.9737927]
      - [0.996101413849, 0.841018996294, 0.887867521858, 0.0136355014654, 1.00270354494, 0.990296150327,
        5.76772262656, 21020.4235531]
      - [1.10555970643, 1.291386423, 1.14928142362, 0.0137845847747, 0.967766482266, 0.975240032589, 5.71058846348,
        21310.8075755]
      - [0.888806897836, 0.743555741998, 0.933069521746, -0.0244564413857, 0.959573316728, 0.998298679715,
        5.79501240247, 20307.2225346]
      - [1.10322118333, 1.17153152595, 0.999535120128, 0.00126853515694, 0.991840562603, 0.982652414222,
        5.55633008414, 20116.2773104]
      - [1.02168682968, 0.835706991462, 1.09164053463, -0.00134562795995, 1.01080142394, 1.00175325123,
        5.54745595103, 21021.4284057]
      - [0.859361524145, 1.1756074101, 1.12526419602, -0.0190642532748, 0.977485495037, 0.982638408232,
        5.62687168208, 21766.0932353]
      - [0.966128755268, 1.03175226278, 0.992008025159, -0.0277630784579, 0.950878575851, 0.997064804954,
        5.69327084057, 20285.2026909]
      - [1.059421642, 0.728589737899, 1.01556613048, -0.00143731544166, 0.965525101715, 0.987284887351,
        5.64236763637, 21437.8432514]
      - [0.969083632972, 1.0113828036, 1.00281315387, 0.00665462154318, 0.957519416409, 0.980859346985,
        5.54215224892, 21192.0411489]
      - [0.985650487042, 0.84229261695, 1.05614207923, -0.0298692507284, 1.02476065919, 0.987656864029,
        5.63421569962, 20157.5397704]
      - [0.962641896391, 0.747684364208, 1.08495547372, -0.00786146595855, 1.02970949807, 1.01345450174,
        5.60980214325, 21325.9702799]
      - [0.866129900806, 1.17186946987, 1.02587225087, -0.0278617844372, 0.955259245404, 1.0106144547,
        5.4067509929, 21530.4693147]
      - [0.966325765799, 0.770099588348, 1.04977177253, 0.0115396243931, 1.00248429239, 1.00358039108,
        5.53687383401, 20372.4819643]
      - [1.14301690303, 1.18649249594, 0.90595637997, -0.0157964853121, 0.964681670347, 0.978775589331,
        5.78255626348, 21971.7736073]
      - [0.910221853539, 0.9051594308, 1.10765922323, 0.00241115552583, 0.963526499566, 1.00862026322,
        5.61891694404, 20125.4577278]
      - [0.949360190407, 0.99327155798, 0.949742976071, -0.00588976890046, 1.01991520356, 0.977034316651,
        5.66997196768, 20774.3760593]
      - [0.953177761199, 1.00087371953, 0.927367935438, -0.0278535102206, 0.972181228682, 1.02205182626,
        5.49834325431, 21715.5679403]
      - [1.13189594258, 0.706960652288, 1.08749722665, 0.0127635172372, 1.04875373249, 1.00823580811,
        5.77533335887, 21631.3917426]
      - [0.952868914531, 0.710266234117, 0.930847490088, -0.0271823858721, 0.985759722007, 1.00728685031,
        5.40591448811, 20444.0300548]
      - [0.852507020759, 0.751648124992, 0.855384383071, -0.00282927029142, 0.969926129072, 0.97027205006,
        5.66518372911, 20249.0899672]
      - [0.994256594097, 0.966153118236, 1.06847549204, -0.0268500290491, 0.975881330397, 1.02803302857,
        5.68278109203, 21541.2001954]
      - [1.03117454493, 0.788537880457, 1.07114895752, -0.0131469427211, 1.01529144001, 1.02530979097,
        5.78339862092, 21647.1900631]
      - [1.11369341964, 1.20308150431, 1.08686563271, 0.00910145944955, 0.992975846148, 0.98944646063,
        5.47402790043, 20799.0745652]
      - [1.08701196845, 0.741539537241, 0.920452455294, -0.0060026955612, 0.963056940186, 0.973053801966,
        5.56830053406, 20474.7102696]
      - [1.12817575315, 1.1754164941, 0.962616415271, -0.00821473520997, 0.988778066697, 1.02425900421,
        5.5225957734, 20164.7935554]
      - [0.929152572851, 0.740304629239, 1.01890178918, -0.0283203117649, 0.950850240997, 0.991451611746,
        5.62609936633, 21621.7316414]
      - [0.935307121831, 0.939790386466, 0.951481022962, 0.0285168615046, 1.03743454849, 0.988983018863,
        5.74673252489, 21362.1418162]
      - [1.07926976762, 0.826597852958, 1.02134091329, 0.00303837510891, 1.04010952032, 1.02914434183,
        5.75667017756, 20120.9917494]
      - [0.935624288325, 1.05073120041, 0.947263484902, 0.00306235705879, 0.984487147509, 0.994313253872,
        5.62058565095, 21732.8629666]
      - [1.01187189806, 0.959924567691, 0.859488172497, -0.0125647456828, 0.955902415874, 1.02501992361,
        5.4930570791, 21194.7642281]
      - [0.866026249019, 1.11955137401, 1.04922982447, 0.00680905794835, 0.983997712026, 1.00460742649,
        5.6544878278, 21816.1969686]
      - [1.05153103242, 0.965013307771, 0.899342003918, -0.0167810747656, 0.98983434816, 0.987067538871,
        5.75417333507, 20460.8453105]
      - [0.954918430606, 1.0250466223, 1.07824543669, 0.0235070492771, 1.02543781626, 0.974874657009,
        5.53292322667, 21782.3146951]
      - [0.875812287087, 1.2173967336, 1.04091548961, -0.00460321500872, 0.950256033895, 1.02129215438,
        5.4103521705, 20247.5594877]
      - [0.867342802374, 0.757162046794, 1.0402361793, -0.019160560154, 1.04530196723, 0.988588568719,
        5.41713866004, 21739.3267025]
      - [1.02187509383, 0.806849250096, 0.92719749337, 0.017268705668, 1.04641964771, 0.980115574701,
        5.59911070913, 20265.1725042]
      - [1.05754499976, 0.789449877281, 1.14088593518, 0.0251942827823, 0.963399318866, 0.986628755225,
        5.46094408582, 21760.0818914]
      - [1.11500264157, 1.14175632277, 1.12102937902, -0.0203659329405, 0.97780365707, 1.00542782658,
        5.47243068264, 21781.4380403]
      - [0.995934948462, 1.0452067597, 0.975737711017, -0.00437390736306, 0.991721480582, 0.992556000676,
        5.66446303336, 20127.9554553]
      - [0.918883362349, 1.09462454683, 1.00871123619, -0.0182097401292, 0.988100775915, 1.02896756496,
        5.64877510037, 21529.237226]
      - [0.9064199549, 0.988424268937, 1.09279607309, -0.00794672177543, 0.991058827449, 1.01403030865,
        5.69201933379, 21538.1691051]
      - [1.00439736251, 1.29265580415, 0.879524895624, 0.0138070360238, 1.0081952637, 1.01607724623, 5.68624255675,
        21229.6622734]
      - [0.860821142934, 0.899032041688, 0.95933164593, -0.0157873023347, 0.980702193733, 1.00958374265,
        5.57493784152, 20111.885932]
      - [0.905126539245, 0.786231248983, 0.855231611776, 0.0299135633761, 1.02725521478, 0.988545970413,
        5.41382627013, 20405.191779]
      - [0.886230097673, 0.771693891396, 1.0813258763, 0.00197589311178, 1.02943104843, 0.976007797957,
        5.44116531726, 21635.0589587]
      - [1.14964569819, 0.826792885203, 0.982855435515, -0.00162206306164, 0.950943409553, 0.983001029011,
        5.49971133281, 21567.8178511]
      - [1.05803237445, 1.06748937448, 1.11877624912, -0.0170868166084, 0.987636416182, 1.00244204855,
        5.64297001092, 21331.265783]
      - [1.02254133875, 0.927311946535, 1.09275895378, 0.0185405430248, 1.02334884913, 1.01526662162,
        5.43528504004, 20955.3505913]
      - [0.931281436295, 0.935372467652, 0.88163130375, 0.00436242863704, 0.96821670677, 1.01814539975,
        5.7595328603, 20512.5688257]
      - [1.08171673433, 0.869100104916, 1.01976869289, -0.0111935038502, 1.00804777932, 1.00707112533,
        5.51249736151, 20770.2043777]
      - [0.879014840034, 0.973748070848, 0.890085148232, 0.00942417693323, 0.968058773739, 1.01619008172,
        5.64737646347, 20369.9287519]
      - [1.01907519089, 1.29958517446, 1.06981239316, -0.00842627365617, 0.961787124036, 1.02877555322,
        5.73155879946, 20323.8582936]
      - [0.949702776362, 0.736449143923, 0.989081931125, 0.0185294333204, 0.983615135143, 1.00030941858,
        5.48291004119, 20904.704587]
      - [0.967327067865, 0.953044378902, 0.895224014535, -0.0071593792339, 0.971843891942, 1.00989168546,
        5.61799420863, 21166.3845783]
      - [1.14526810204, 0.768588499395, 1.12453339501, 0.00573144943336, 0.996857081779, 1.02414600232,
        5.53752192301, 21163.656434]
      - [1.07479972091, 1.06024999452, 1.02038372118, -0.0169047972861, 0.98261130192, 0.974595539603,
        5.44927291149, 21788.7430396]
      - [1.02384434748, 0.942214898238, 1.14810902976, -0.0295992339122, 1.0153029637, 0.998741599362,
        5.78520821402, 21678.8264848]
      - [0.8738533263, 1.14923158966, 0.979080411993, -0.01485487531, 0.983653216279, 1.0005009425, 5.50854702881,
        21040.3351979]
      - [1.0625500163, 0.919062922249, 0.90006793002, -0.0281941478824, 1.03543509896, 1.00794604924,
        5.7323064145, 21295.4378037]
      - [1.02287321777, 0.777396781295, 0.948028723459, -0.0256254424968, 1.03504858505, 1.02178966531,
        5.7122707371, 21042.1258177]
      - [1.14912370903, 1.2754323083, 1.09078279102, 0.0158718482938, 1.00052817141, 0.982064821501, 5.6139955554,
        21328.8070294]
      - [1.05200702378, 1.17646574711, 1.0565204242, 0.0211554895906, 1.02939293871, 1.01063090241, 5.77110328316,
        20990.0811097]
      - [0.903549540947, 0.936885790604, 1.14269789069, 0.0019259216047, 1.00949974971, 0.9803529549,
        5.53695236814, 21222.9197115]
      - [1.03261332846, 1.10352496209, 0.934345385187, 0.0177995650864, 1.04803400323, 1.00854390635,
        5.56900913054, 21440.8871111]
      - [0.982535239713, 0.86172339945, 1.03846436221, 0.00114116312059, 0.967071019282, 1.00687328431,
        5.4201010881, 20700.2074614]
      - [0.85887432063, 1.23578201945, 1.12375399267, -0.00752225582194, 0.954508278873, 0.987866665216,
        5.54871753121, 20273.2948906]
      - [0.892715234105, 0.751079564898, 0.861133896124, 0.0246725998117, 0.967932293565, 1.01493253241,
        5.64597856487, 21516.9242231]
      - [0.884089611187, 1.15313997162, 1.02879869538, 0.0229382329449, 1.00437919837, 1.01264557261,
        5.62577816801, 21186.62519]
      - [1.03669704453, 1.0404052705, 0.911792853369, -0.0231226416438, 0.962139340948, 0.994977157961,
        5.74630438549, 20834.0275684]
      - [0.870191721041, 0.845837354345, 1.00049866801, -0.0056568906963, 1.02981833245, 1.00666059701,
        5.66850078078, 20224.1236515]
      - [1.14788020785, 1.01973473778, 0.950989716075, 0.00242835631495, 1.00254872748, 1.01159857199,
        5.50935651169, 20341.8600207]
      - [0.991130479812, 0.762689076604, 1.12617052992, -0.0108091272694, 0.950451383179, 0.991611351445,
        5.73331334774, 20315.105338]
      - [1.03740225423, 0.932866497247, 0.875366895455, 0.000914142444746, 1.03712629712, 1.02506122719,
        5.46527595033, 21233.5782771]
      - [1.11926547155, 0.777143707818, 0.900035834638, 0.00348598536357, 1.02836344238, 0.982195909802,
        5.54857226271, 20930.9288886]
      - [0.988351612879, 0.811128822907, 0.896299568628, 0.0176783441474, 0.964421739474, 0.99200951886,
        5.68774854411, 21427.569083]
      - [0.859672240259, 0.882823817504, 1.05013730551, -0.0297145988484, 1.00875909152, 0.973326774253,
        5.50982973862, 20605.3767496]
      - [1.05809067739, 1.02338921315, 1.11329909751, 0.0209722864056, 1.0216110675, 0.997998328359, 5.70763260164,
        21413.1109042]
      - [1.01646581333, 1.24147895623, 0.993187397565, -0.0237129923235, 0.997729457359, 0.993956116027,
        5.67876588732, 21326.8664483]
      - [1.08536821978, 0.893559447612, 0.90195667904, 0.00532739161868, 0.985426406214, 0.973523388312,
        5.48923899204, 21150.4833232]
      - [0.869546082341, 0.997103648264, 1.0019615465, -0.0237706930742, 1.00045145653, 1.00271649338,
        5.7378279778, 21774.7960378]
      - [0.851672429877, 1.14089278998, 1.13486721707, 0.00873640134005, 1.01843933373, 1.02601539095,
        5.59387755471, 20693.5457827]
      - [0.934503132553, 0.753324894241, 0.987028353588, 0.0226652641832, 1.03259390382, 1.0261925817,
        5.78363556367, 21251.9165545]
      - [1.01204020409, 1.17199761209, 1.14566044873, 0.0139201730192, 0.962499605768, 1.00299843916,
        5.73137296751, 20659.8915272]
      - [1.06789449654, 0.73394526638, 1.06466214198, -0.0192328024519, 1.01029560169, 1.00468828831,
        5.67450819963, 20319.3825685]
      - [0.938306558937, 1.28162482044, 0.893238336707, 0.00834565483522, 1.00172224658, 0.976427747908,
        5.73262195988, 21799.8712206]
      - [0.857274287939, 0.870910058332, 0.944558553562, 0.0200989685996, 0.968521221673, 1.01051101175,
        5.67943599106, 21894.8307985]
      - [1.02041474836, 1.212525798, 0.952481473802, 0.0104561612277, 0.973867120904, 0.998694530666,
        5.52392802142, 21635.0996265]
      - [0.855013462551, 0.754125478749, 1.00400369861, 0.0059641469818, 1.03997502769, 0.998471152347,
        5.42878086941, 20727.7683361]
      - [0.850800806719, 1.04816894447, 0.894269271712, -0.0174205009748, 1.00562084606, 1.02155255815,
        5.40257307933, 20790.0688525]
      - [1.10214279435, 0.799213565841, 0.916888722198, 0.00883263176622, 1.01764889264, 1.00735237602,
        5.77602533685, 20823.7503657]
      - [1.04206531933, 1.22924421866, 0.997621605144, -0.0247299875268, 1.04922089352, 0.980532066311,
        5.70438843864, 21168.4170221]
      - [0.939552464196, 0.856678019328, 0.875119072593, 0.0042469239111, 1.01846578363, 1.01896826049,
        5.78985418512, 20066.3728162]
      - [0.878539208124, 1.13204180044, 0.855738714434, 0.0293178276991, 1.01232727705, 1.01053434319,
        5.64277820713, 21754.4149824]
      - [1.12388978821, 1.09467737407, 0.978153138067, 0.0160860552108, 1.01059751924, 1.01702027769,
        5.71234124711, 21332.4461401]
      - [1.10182755456, 0.986047123918, 0.95870252555, 0.0035082402226, 1.0134413104, 1.0142778719, 5.50967198407,
        21710.8867381]
      - [1.04688353092, 0.793056505847, 1.0424110451, 0.011565816339, 0.953759083052, 0.996006999026,
        5.78675670525, 21664.0682074]
      - [1.00761025147, 0.871043515968, 1.08162812631, -0.028788843869, 1.03235124082, 0.974759350464,
        5.6817547825, 21230.6808717]
      - [0.988828871018, 1.13475550624, 0.962988049519, -0.0144839166899, 1.04354646293, 1.01677201452,
        5.41002728065, 21582.7964217]
      - [0.98763029341, 1.09755635123, 0.901496569853, -0.00989410797748, 1.04240915333, 0.987821857006,
        5.63704069705, 20336.5659475]
      - [1.00553227418, 0.843113093874, 1.05787883475, -0.00453213220927, 1.04324109253, 1.02999987322,
        5.66728068349, 20177.8161028]
      - [1.09840392753, 0.727459759017, 1.00511072754, -0.0131491718662, 1.03475637045, 1.01342866856,
        5.74321254735, 21930.412642]
      - [1.07287817872, 0.992690598996, 0.930247930538, -0.0152468975164, 1.01141268431, 0.979924001812,
        5.60636072675, 20429.69756]
      - [1.02558562167, 1.12041279093, 0.894696016198, 0.00682048032948, 1.04168406358, 0.999806959959,
        5.75053218631, 20528.2489003]
      - [1.13811107425, 1.25036407701, 1.0493498647, -0.0034391665687, 0.956687341913, 0.985628843031,
        5.75784095439, 21897.1727479]
      - [0.950669906576, 1.01707606021, 0.955572142239, 0.00659636345942, 1.02818862864, 0.971426265345,
        5.42374923413, 21409.0070118]
      - [1.07989479031, 0.849715016925, 1.08654718769, 0.027193786163, 0.982868265809, 1.02324473402,
        5.625351395, 21875.8718241]
      - [0.890699485305, 1.26884817235, 0.953621779123, -0.00728475099717, 1.02659846482, 1.00656416176,
        5.69023685626, 20443.4934084]
      - [1.06701593852, 0.945919632712, 0.924528224143, -0.00689995526838, 0.973902979799, 0.993441389059,
        5.65130760523, 21295.5754594]
      - [0.992863283514, 1.01213977046, 1.1035562057, -0.0168470982004, 1.02860153171, 1.02770126553,
        5.62327669725, 21207.9891098]
      - [1.05294326964, 0.955895259455, 1.01893393162, -0.0296645842008, 1.02298820349, 0.995820269735,
        5.69149174417, 20880.7904235]
      - [1.07291309145, 0.857959708512, 1.00422966935, -0.00824285969491, 0.964286484817, 1.01982207507,
        5.61147103172, 21972.7641685]
      - [0.918153147362, 0.940398767165, 1.08572423941, -0.015543917792, 1.02620533666, 1.01769344035,
        5.65797897734, 21271.0627596]
      - [1.05411692829, 0.934067022541, 1.00149947391, -0.000589457652703, 0.973588986061, 1.00764580347,
        5.68857149596, 20324.8476336]
      - [0.913196203394, 1.23676946424, 0.979471900114, -0.0249157435364, 0.997486284245, 1.02913851489,
        5.64078014937, 20482.1601201]
      - [0.97178287883, 1.28500092116, 0.975554014399, -0.00813417232556, 1.00594631097, 1.00765388256,
        5.48132695162, 21914.9577348]
      - [1.04567117315, 0.705233541241, 1.01969907562, 0.00484554742313, 0.993602538493, 0.986612390214,
        5.40258421582, 20731.0622876]
      - [0.963200519051, 1.06955092897, 1.0890654072, -0.0162344193144, 0.951527711268, 1.01976881492,
        5.78014652124, 21609.2585928]
      - [0.99171758858, 0.974438450312, 1.10917804183, 0.00682131957429, 1.03824281919, 0.984685231773,
        5.44089934064, 21594.9636285]
      - [0.850627776846, 0.98620856231, 0.861915174735, 0.0274969505766, 0.959713696516, 1.00862221164,
        5.69589922112, 20324.2023442]
      - [1.03104043662, 0.901823682316, 0.949788517995, -0.0291412459724, 0.994868136788, 1.00681219871,
        5.53572953995, 20357.2614273]
      - [0.928049204604, 1.15060286108, 0.977320120749, -0.0243710033561, 0.988212514472, 0.998659570976,
        5.64686506741, 21141.2865446]
      - [1.03541777927, 0.816339851367, 1.00553934767, -0.0152457867151, 1.02072921495, 0.986754714309,
        5.56406842067, 20790.4782705]
      - [0.899971081599, 0.939008362449, 0.883653798218, -0.0283681973337, 1.04653570576, 1.01306734755,
        5.61197700687, 20678.4976371]
      - [0.881716385931, 0.877911546868, 1.06359820323, -0.00211358020903, 0.954849114083, 0.990376948651,
        5.76001229947, 21512.4531656]
      - [0.955004221951, 1.09661396036, 1.0395051659, 0.0273151562173, 1.00516830344, 0.994239378518,
        5.76639170537, 20579.9606055]
      - [0.938784925414, 0.708200242644, 1.0380561269, -0.0119942961366, 0.990548262002, 0.977437695175,
        5.76206345245, 20174.0777029]
      - [1.09493600108, 1.02464546748, 0.991696200167, -0.00885583306027, 0.998763961102, 0.980640375771,
        5.50556823433, 21944.4256321]
      - [0.882968194483, 0.968768954285, 0.981487562276, -0.0221836624191, 0.981983430367, 1.01169565296,
        5.61899015737, 20209.2768195]
      - [1.03609818927, 1.02274231602, 0.978739853124, 0.0257147999406, 1.01668299111, 1.00084464418,
        5.7239125252, 20105.895437]
      - [0.998012602465, 1.19613800919, 1.08270562859, -0.000338342201905, 0.955724644492, 1.00986223136,
        5.79833451719, 21827.7441976]
      - [0.987819410341, 0.848815171936, 1.0124000617, 0.0163507041247, 1.00897071383, 0.992381491118,
        5.45807141012, 21117.3051179]
      - [0.978922101465, 0.933636586356, 1.11824474983, 0.0181099739059, 0.986590618629, 0.988981229139,
        5.74650981258, 20831.2607779]
      - [1.0496581265, 0.792095110928, 1.09903904855, -0.00823713475566, 0.975615839755, 0.975073966087,
        5.75828935936, 20118.2323537]
      - [1.01096143226, 0.93961298271, 1.09811830931, 0.0136413404573, 0.997309092612, 1.00320054605,
        5.5739635711, 21295.5427449]
      - [1.067915758, 0.831656035077, 1.06147501792, 0.0184698354033, 1.0045197659, 1.01325836167, 5.64920291673,
        20472.2991771]
      - [0.941335468601, 1.00019030668, 0.977506379127, -0.00480534978458, 0.98953014844, 1.00887928257,
        5.51397354396, 20734.2776698]
      - [1.0374330603, 0.81947678859, 1.14787347158, 0.00386656287621, 1.0374702691, 1.01938925797, 5.68120352868,
        20502.2541472]
      - [0.892639809942, 1.20646968965, 0.933745504699, 0.01842150953, 0.969519373538, 1.0295717881, 5.74051813828,
        21045.5364163]
      - [1.12198331797, 0.899132787078, 1.0494918088, -0.02733915035, 0.958436358458, 0.974969825621,
        5.69231176429, 20942.8878263]
      - [1.12378661071, 1.016347815, 1.02599150332, -0.0291257423988, 1.01213981448, 0.991452990832, 5.79362636477,
        20900.2729279]
      - [1.03453067182, 0.89216361884, 0.870402266182, 0.0249679045053, 0.994124401868, 1.02193267734,
        5.78124747228, 21654.3720329]
      - [0.934654876267, 1.14897033275, 0.900774842006, -0.0260601387234, 0.978139137407, 1.01701823176,
        5.52304521781, 21129.5168757]
      - [0.935408494716, 0.932419525005, 0.857616089832, -0.0219747078835, 0.983856953551, 1.00718887914,
        5.63140048289, 20148.1410288]
      - [0.997977777612, 1.00282176667, 1.07781142418, 0.00072750790162, 1.00728564265, 1.02159165412,
        5.69189571524, 21621.613373]
      - [1.08491773268, 1.0093904783, 1.10468871333, 0.0111706620468, 0.979184547581, 0.991746615333,
        5.41352387328, 20974.5072152]
      - [0.956488059854, 1.28231840005, 1.05899701526, -0.00292411292462, 0.983377205873, 1.02194701788,
        5.48464729902, 21710.6228339]
      - [1.08613577537, 1.19829204649, 0.977237855146, -0.00280514170834, 0.974810998203, 0.980896096157,
        5.73997636592, 20434.5063779]
      - [1.12360897712, 1.03196070184, 0.964466259614, 0.0282821328548, 0.973476100112, 0.998122453076,
        5.75805363107, 20970.4789898]
      - [1.10689740492, 0.794854965715, 1.13038922892, 0.0186742905248, 0.967738869455, 1.01755424692,
        5.64358609387, 21791.9374503]
      - [0.928484670132, 1.11097655636, 1.00182257686, 0.00975125138007, 0.955728419547, 0.999510486422,
        5.47561098749, 21375.0794582]
      - [1.09158692524, 1.25852757046, 0.915223790068, -0.0171198574241, 1.0376156112, 1.02759321906,
        5.55106234027, 21914.3614649]
      - [0.927353534531, 1.10724052909, 1.02763322673, -0.0278895678411, 0.976636359055, 1.0073527218,
        5.71762539218, 21938.815031]
      - [0.901844457914, 0.977790919988, 0.86752582035, 0.0272319729506, 0.979429456479, 0.982665773319,
        5.47979008077, 20037.2300699]
      - [1.12754495399, 0.947544068983, 0.991309965056, -0.018079730232, 1.0259314904, 1.02740345368,
        5.48907689275, 20579.6967052]
      - [1.03102650677, 0.872314221066, 1.10938934093, 0.0172085134064, 0.980864979678, 0.986072007527,
        5.52726748014, 21501.9183132]
      - [0.907716123485, 0.771841167888, 1.04809803091, -0.0182027537232, 1.00508670049, 0.978511933227,
        5.68715046076, 20292.0416268]
      - [1.10167507388, 1.06571954198, 1.05973096019, -0.0182038614132, 0.958588955431, 1.00472494552,
        5.48790832717, 21119.9533089]
      - [0.861026297134, 0.780021714138, 1.01742149241, -0.00564847084754, 1.01186674106, 1.02240081303,
        5.56107080093, 20985.8531014]
      - [1.01766109184, 0.998565117807, 1.0585386814, -0.0296288830846, 0.962325521658, 1.0228515146,
        5.70551085989, 20047.0283285]
      - [1.00949060683, 1.21974679451, 1.11163730649, 0.0166146683437, 0.968558941697, 1.00268418596,
        5.62079859943, 21836.8037966]
      - [0.929693166959, 1.16933360208, 1.01566218594, -0.0283721310137, 1.0468869199, 0.987033761323,
        5.54914537536, 21974.560812]
      - [1.10661064039, 1.07603407751, 0.893009662753, 0.00267309886864, 0.992328683734, 0.98160235237,
        5.535451859, 21887.9299973]
      - [0.865425302583, 0.964411671428, 0.928483630161, -0.0180672372412, 0.951961191867, 1.00759293719,
        5.47948055657, 20485.3077505]
      - [1.09313775897, 1.23958791712, 1.14867655627, -0.0223651957211, 0.951821635569, 0.997392408873,
        5.56513524912, 21845.5667701]
      - [0.87524273202, 1.23705924828, 0.894311726479, -0.0192432925032, 0.986336624325, 0.979522733834,
        5.65758608396, 20405.0883859]
      - [1.11832988362, 1.1466254278, 0.868312555249, 0.0161226228527, 0.972771551154, 1.01696101371,
        5.51755875836, 20094.5522065]
      - [0.90657124235, 0.707108993805, 1.1090991413, -0.0294728269184, 1.00041059877, 0.986994918388,
        5.71876987457, 20001.7543004]
      - [0.906671770209, 0.836511782875, 1.019102177, -0.0295596773114, 1.0222970778, 1.00925452243, 5.48241576491,
        20011.5104498]
      - [0.969436421245, 1.27671141942, 0.851621620557, -0.0299142202214, 1.01235138929, 0.970882700169,
        5.73487337939, 21258.1658417]
      - [0.904978149788, 1.27806423572, 0.878741984561, 0.0100744715326, 0.960199630495, 1.02871475295,
        5.6885939727, 20610.0702538]
      - [0.895621212177, 1.17050105672, 1.05504261751, 0.025803258619, 0.983883152708, 1.02811091488,
        5.63143222898, 21132.3978289]
      - [0.951789615713, 1.06196508826, 0.926225349591, 0.0166632508396, 0.951102304929, 1.01016898771,
        5.43648661212, 21440.4079837]
      - [1.08201909843, 0.850060884329, 1.06595621188, 0.000130805463269, 0.950370484858, 0.975587179373,
        5.532162282, 20596.0508597]
      - [0.861324899709, 0.973213099772, 0.9215895792, -0.0037956592639, 1.04734256428, 1.00856050484,
        5.79213029675, 21115.3351206]
      - [0.87055804094, 0.810197280128, 1.0487453602, 0.0138644788058, 1.00477133572, 0.972007573515,
        5.79402622044, 20350.2721473]
      - [0.962248416613, 1.26069768453, 0.954616565807, -0.000429411433608, 0.95883566467, 0.986769695635,
        5.44888668692, 20121.9996973]
      - [1.08755169852, 1.20883381296, 0.87348407053, -0.016898316949, 0.981692856213, 0.993083377343,
        5.40975020168, 20911.0440816]
      - [1.0558046511, 0.988831884074, 0.867374307569, 0.0197332732308, 1.01355913224, 0.998495984104,
        5.5433100953, 20177.5074582]
      - [1.1464925518, 1.12421226513, 1.0842423193, 0.0147379330192, 1.00353897482, 0.998479271937, 5.74309126265,
        21554.9037265]
      - [1.05700189137, 0.932927267594, 1.13781497123, 0.0216379775647, 0.986001877997, 0.999602774814,
        5.42697245626, 20074.6471834]
      - [0.853006366948, 1.0846201608, 0.873940119887, 0.00812215491159, 1.02350215614, 0.988571712933,
        5.56076188661, 20073.8639536]
      - [1.14189724943, 1.21122200399, 0.889241010051, 0.0170101651179, 1.03195619705, 0.978155322889,
        5.53484647013, 21057.3172412]
      - [1.04525184119, 1.12322844657, 0.921381282122, 0.0181959012153, 1.00589141524, 0.9796186293, 5.60980774391,
        20770.1024437]
      - [0.870088663547, 1.23644073458, 0.925503380989, 0.0062429140166, 1.0258385647, 0.987266231706,
        5.50241020402, 20874.1154792]
      - [1.10523687588, 0.994879007119, 1.14613589365, -0.0128086441802, 0.989067554511, 0.971234525115,
        5.45085849186, 20876.8368037]
      - [0.97297673502, 1.00123488659, 0.970538558599, -0.0269000786425, 0.990200445033, 0.986585449846,
        5.77005584482, 21618.7450178]
      - [0.91120078964, 1.00285249104, 1.03694446663, -0.020179311514, 1.01744353061, 1.01625316723, 5.63651527747,
        20679.5051724]
      - [1.01982787839, 0.952734669245, 1.11142445621, 0.0287213032793, 1.0201875927, 0.990692501412,
        5.79734536296, 20341.0502741]
      - [1.13477953537, 0.700267315025, 0.992643742752, 0.00133305983367, 1.01543717108, 1.00531019339,
        5.54384779147, 20405.8149311]
      - [0.987649411903, 0.971083280768, 0.920080323845, -0.0209843785419, 1.03605014533, 0.989903462548,
        5.46773014248, 20676.3551669]
      - [1.05968912937, 0.88043781169, 1.11316392902, 0.0228044109507, 1.03881276936, 0.983175019919,
        5.61840381139, 21273.0227233]
      - [1.09983074752, 0.909964704114, 1.0055907213, -0.0030620922933, 0.979063991543, 1.02878426249,
        5.4955588458, 21954.568447]
      - [1.13262036449, 0.960633198123, 0.91350094263, 0.0122530944764, 1.02556604367, 0.981642802979,
        5.40298539429, 20631.2500798]
      - [1.0779789651, 0.813166194768, 0.967096024816, 0.0242383690878, 1.01259333312, 0.994654356182,
        5.67930189935, 20088.1621345]
      - [0.901225973734, 1.13594876525, 0.885115477988, -0.00563616245852, 0.960332480356, 1.01364812263,
        5.72139457452, 21907.4666715]
      - [0.910276311747, 1.18091694783, 0.95392977206, -0.0178788768646, 1.00404418002, 1.02022707404,
        5.76552812089, 20185.7434748]
      - [1.02638852176, 1.19527286011, 0.938275224507, -0.0145647642081, 1.02582978434, 0.971046550357,
        5.47863395303, 20634.2820322]
      - [0.929283858136, 0.817703396359, 0.983814506896, -0.00569120516253, 0.954254498222, 0.974419254786,
        5.79743771418, 20624.7467399]
      - [0.970230241664, 0.975992981049, 0.999763159927, -0.00925281603822, 0.983413109474, 1.0067264516,
        5.68277539047, 21493.073454]
      - [0.959575856632, 1.25715682516, 0.879816265564, 0.00792192600788, 1.02804334696, 0.977959395514,
        5.55935005271, 20449.7595715]
      - [1.08287672423, 1.19156416319, 1.0482060271, -0.0108760730005, 1.00962461041, 0.976930070196,
        5.70083249838, 21275.4486135]
      - [1.09795045791, 1.26426259423, 1.08325022411, -0.0100854294123, 1.03724911121, 0.975339921342,
        5.49927608389, 21276.2046267]
      - [1.12767383291, 0.945745303697, 1.14133359274, -0.0287236189463, 1.00949877415, 0.994767224105,
        5.47305382321, 20422.0775665]
      - [1.09768451211, 0.718513439116, 1.03861110012, 0.029101578203, 0.973849611493, 1.02129980455,
        5.45742817658, 20135.5401776]
      - [1.10801172434, 1.25251061111, 0.930675231078, -0.0148095844463, 0.95909792042, 0.993918307013,
        5.46511381712, 21902.205486]
      - [1.14920642586, 0.850963914853, 1.06068679246, 0.0119259537273, 1.02971303506, 1.00592402884,
        5.46239421426, 20416.3299911]
      - [0.896797679272, 0.911698351431, 0.883309127171, 0.022731343071, 0.960517284815, 0.986772596229,
        5.64604193573, 20066.746431]
      - [0.862364094019, 0.805916980024, 0.993302456917, 0.0250165075438, 0.983061937902, 1.01898252237,
        5.6734260769, 21222.3571238]
      - [0.927920244728, 1.10856949912, 0.875853911946, 0.00816635178772, 0.969654138742, 0.990493610109,
        5.57696488822, 21214.5831724]
      - [0.991968966338, 0.826546141495, 0.939294570512, 0.00485617370151, 1.02870672165, 1.00670396681,
        5.78167383404, 20606.5341772]
      - [1.02859654342, 1.27230440371, 0.863357191459, -0.0174823934415, 1.02003078406, 1.02103876386,
        5.53048163956, 20603.1811829]
      - [0.981942224814, 0.800620622934, 0.937827331754, 0.00375281320333, 1.02544978039, 1.0226554941,
        5.76523255998, 20853.3955678]
      - [1.10882116637, 1.17769135438, 1.08719779299, -0.0205622859675, 0.989720597389, 1.0153044635,
        5.47781522636, 21013.6478113]
      - [0.896130629504, 1.08433310796, 1.11347705851, -0.0101279496581, 1.03837357848, 1.01205054515,
        5.5675619524, 20388.6398672]
      - [1.04997547146, 1.20268333052, 1.11912971487, 0.0239702820155, 1.01547533188, 0.97279671781, 5.61885454269,
        21410.1793841]
      - [1.12166290705, 1.1761711781, 0.959907675702, -0.0270090489798, 0.960466389914, 0.982433570343,
        5.77544274545, 20888.9920711]
      - [0.862682185195, 1.05190749817, 0.938871033385, -0.0202959553374, 0.993750251077, 0.982140369685,
        5.55161452337, 21712.651566]
      - [0.905351169739, 0.825047802308, 1.1489405712, 0.00319548809361, 0.968315072232, 1.01440348925,
        5.56578872848, 20537.0237193]
      - [1.12109154877, 1.03916992191, 1.04829407892, -0.0253199172474, 1.03277241071, 1.02818883564,
        5.49226533482, 21580.2544282]
      - [1.01275284324, 0.831986774886, 0.992229960177, 0.00791027539682, 0.975920099325, 0.975019970283,
        5.67456030006, 21128.1812977]
      - [1.0667247814, 0.846594285632, 1.05630363709, 0.0159057674329, 0.968716934181, 0.976170985706,
        5.69250907887, 21018.7440127]
      - [1.03343844261, 0.9256539621, 0.949391148065, -0.0201625415707, 0.955354443376, 1.00554634556,
        5.72692136105, 20321.1542118]
      - [0.891453757112, 1.29047305727, 1.07790710909, -0.0295435465177, 0.951479890457, 1.00257785716,
        5.56125314873, 20181.3702386]
      - [0.935640845657, 0.900378895362, 0.89770429183, -0.012424914192, 0.97621674424, 1.00847001983,
        5.41164371418, 20047.8025519]
      - [0.873067764456, 1.02813684486, 0.870056083649, -0.00442096436809, 0.978361533422, 0.970944734467,
        5.46386312477, 20703.0151387]
      - [1.06252638048, 1.19402533789, 1.1191497035, -0.0051417239564, 0.952690386485, 1.01854493068,
        5.43236994792, 20194.0296743]
      - [0.982240110026, 1.06353004968, 1.12147760342, 0.00338379469344, 0.996673419024, 0.977247100625,
        5.77291497106, 20904.4801836]
      - [0.955191603406, 1.24929620861, 1.14084965712, -0.0237808116407, 1.00666916638, 0.989387756382,
        5.61098718808, 21921.5022916]
      - [0.951248339756, 0.738783800409, 1.09400082293, 0.0270955337564, 1.02389206302, 0.994950947771,
        5.71432220231, 21274.666498]
      - [1.03484508806, 1.13255634596, 0.93457352059, -0.00481405429641, 0.989070640359, 0.999939546231,
        5.57832149305, 20763.7892908]
      - [0.950123165646, 1.21051133293, 0.964982378917, 0.0205254344334, 1.01155530807, 0.989323807294,
        5.69250838716, 20480.9325646]
      - [1.01207406839, 0.93432489308, 0.929997672447, -0.0203797336549, 1.04821807086, 0.980920521643,
        5.70700345251, 20426.2807999]
      - [0.936937895685, 1.13717443256, 1.10289762326, 0.0210841000904, 1.03096406503, 1.00144283168,
        5.51367043581, 21535.4582824]
      - [1.08110064629, 0.795877263999, 0.882628830913, 0.0283021876316, 1.04079493552, 0.996569984511,
        5.77957999655, 21708.9301769]
      - [0.922192574054, 0.962640495344, 1.13332799098, 0.00664786912695, 1.00936512182, 0.975069285612,
        5.67837838325, 20208.6121425]
      - [1.13226446779, 1.04219458242, 0.895572485723, 0.02094848015, 1.02907987434, 1.01709529541, 5.73670698479,
        20822.4862161]
      - [0.985645913911, 0.824065800816, 0.980357397644, 0.0218534268193, 1.04856686918, 1.00219663452,
        5.56733128309, 20394.669925]
      - [1.11936457129, 0.859035707557, 1.13809856865, 0.0152515960067, 1.0240836526, 1.00253770347, 5.50744589859,
        20987.7603487]
      - [0.996452254005, 0.995899656159, 1.00826799888, -0.0116491808615, 1.01549606693, 1.0183563444,
        5.76979841772, 20587.3161366]
      - [1.11851744964, 1.05681257461, 0.878660626333, 0.0151632293494, 1.03264173398, 0.989228867497,
        5.54148976609, 20658.0007884]
      - [0.909156006592, 1.20589970904, 0.891484090372, 0.0219980471475, 0.983532626919, 1.02521287056,
        5.45874824915, 21492.9239292]
      - [0.892152310009, 0.715447035105, 1.10778033034, 0.00603586914346, 1.00662937882, 1.01942643087,
        5.57526141121, 20238.9817914]
      - [0.937023942877, 0.728927547576, 1.0444006338, -0.00563668687864, 1.02593225184, 1.01396541342,
        5.68874438961, 21385.2403281]
      - [1.01358552508, 0.984486403056, 0.879586037676, -0.0150533058288, 0.980622388387, 0.994686563624,
        5.456862404, 21529.465509]
      - [1.06279133452, 0.829247347069, 1.10614487084, 0.0151604155161, 0.954783778917, 1.00345104183,
        5.59878659261, 21713.8884956]
      - [0.889821356478, 1.13696361554, 0.955199257926, 0.0175821294627, 1.03594399398, 0.971600017909,
        5.52998834531, 21306.2105394]
      - [1.08284289626, 1.27644804204, 1.0245787741, -0.0146427747416, 1.00823255115, 0.983387099867,
        5.75138395894, 21643.1688606]
      - [0.865442332179, 0.802961894849, 0.938073561825, -0.00376971166397, 1.02572653248, 1.00922010847,
        5.52506115885, 21797.3274823]
      - [1.08286468229, 0.862129043524, 1.06604095298, -0.0105274022684, 0.9512662695, 0.985783230513,
        5.74229794572, 20327.0728672]
      - [1.09222674616, 0.758003817445, 1.03595813099, -0.00471353221156, 1.04817951317, 0.982030552762,
        5.4212321389, 21417.5145416]
      - [0.978264972168, 0.943797995131, 1.06281256103, -0.0275308814831, 0.993103506962, 1.01564373914,
        5.41724222223, 21801.6170486]
      - [0.952969014042, 0.853557214993, 1.03176394778, -0.0110515009101, 1.03651900908, 1.00610266907,
        5.48159429141, 20802.3085805]
      - [1.1136988106, 0.773413276929, 1.09201973292, 0.0144390598197, 0.961969107741, 0.988541665217,
        5.44032004548, 21433.1232704]
      - [0.903711995038, 0.826083774944, 1.02713020149, 0.000412422011626, 1.04197671426, 0.988761840251,
        5.60264951324, 20003.235534]
      - [0.966262687758, 1.01986660282, 1.12844214434, 0.0033038517909, 1.01016122049, 0.972587769207,
        5.53896589116, 20014.8682207]
      - [0.902705236163, 0.88460772997, 1.0944854447, -0.0160564611903, 0.952957574059, 1.0260242407,
        5.51219369826, 21708.5709224]
      - [1.05294415306, 0.714664144134, 1.14711595625, -0.0137998942351, 1.03947346448, 1.01005689228,
        5.63546361406, 21862.0810125]
      - [0.961368983872, 1.23646183423, 1.11756391279, 0.0150491707471, 0.954276059732, 0.975358555207,
        5.47111771868, 21702.6994783]
      - [0.869268576401, 1.24837010337, 1.0507893391, 0.0268371064616, 0.950920402621, 1.01896086767,
        5.75994179532, 20370.1235721]
      - [0.952212988901, 1.24042744997, 1.13396471831, -0.000929680095639, 1.01578316591, 0.975706543443,
        5.69519451762, 21405.4403277]
      - [1.12300935427, 1.22811848525, 0.893516239738, 0.0234779614777, 0.96258703927, 0.981143831271,
        5.72166361992, 21777.3172759]
      - [1.06192849797, 1.2775937219, 1.03081210525, 0.0242753378833, 0.985240274889, 1.02585253525, 5.48741117183,
        21822.3756988]
      - [0.927310914287, 0.96338133088, 0.976942314981, -0.0194663159399, 1.04395646995, 1.02887862683,
        5.50869797792, 21745.3822156]
      - [1.00584184629, 1.2566974394, 1.00342741667, -0.020685874062, 0.998630625042, 1.02722013015, 5.44602112839,
        20918.0228765]
      - [0.937969669888, 1.17574218696, 0.886373184861, 0.0141248849819, 1.02495324631, 0.995759995514,
        5.61336580138, 21494.6338456]
      - [1.04717043605, 1.26643066569, 1.01688750795, -0.019549121678, 1.02737019323, 1.02160000126, 5.52777079934,
        20121.074783]
      - [1.03296162881, 1.08596618791, 1.08925355168, -0.0123156403073, 1.02077877782, 0.996248344759,
        5.69074219544, 20076.6414497]
      - [0.942292654576, 1.0411401021, 1.02327740906, -0.00327265541966, 1.00965633524, 1.01227084248,
        5.5261223961, 21454.5736924]
      - [0.912065059802, 1.28169930177, 1.13380878205, -0.00861299095374, 0.962810059686, 0.974112883031,
        5.61987542508, 20586.0022608]
      - [1.10189039164, 0.937154493352, 1.03977871911, 0.00731713467499, 0.977935170094, 1.01264080048,
        5.48089009013, 20734.6972047]
      - [0.980288338876, 1.15417670799, 0.924063614011, -0.00730702302303, 1.00099543682, 1.01194403416,
        5.77149916249, 21248.7429275]
      - [1.1457983892, 0.916926287727, 0.955653513521, 0.0282451293949, 1.00252212957, 1.00847516018,
        5.71516136628, 21103.620051]
      - [0.93456765186, 1.2062289986, 0.956412239965, -0.0276847708779, 1.0481556088, 0.980844352547,
        5.73142227604, 21621.4694748]
      - [0.936032131533, 1.2613510958, 0.907761941415, -0.0116391927206, 1.00906866843, 1.00870633984,
        5.42068524004, 20141.0242626]
      - [1.07123017105, 1.13855072617, 1.11246230919, -0.020887174433, 0.956145338763, 1.01134845575,
        5.75485524447, 21110.1338943]
      - [1.08291607158, 0.918139171016, 0.903497289322, -0.00652432631577, 1.03840067957, 0.976328723663,
        5.70695197097, 20608.7423682]
      - [1.01045340427, 1.15468522482, 0.913673676037, 0.00225317205963, 1.01077395541, 1.01683493046,
        5.76976433932, 21300.0381392]
      - [0.855354036595, 0.799686742536, 1.00206191334, -0.0215421184417, 0.994430709997, 1.0110865428,
        5.73200552826, 21907.2458551]
      - [1.12942836188, 0.737983077179, 1.07093493887, -0.00845115352212, 0.994833490879, 0.994718397931,
        5.79970957368, 20842.1586706]
      - [1.07449103838, 0.910558359862, 0.981666482732, 0.0240773279357, 0.955379570273, 0.988531338606,
        5.76823181352, 21662.8379602]
      - [0.914246953475, 0.757909911833, 1.02222255687, -0.00869468229233, 0.957133865204, 1.00849776771,
        5.42886543045, 21583.0708398]
      - [1.0175909468, 0.911686851337, 0.932441609211, -0.00648123524458, 0.993407258883, 0.974805240924,
        5.43174774572, 20341.8813451]
      - [0.870002736632, 1.28660273754, 1.09466289766, -0.0246833432375, 1.01266231642, 1.01144105427,
        5.50029664583, 20617.0876191]
      - [0.931641797512, 0.933029504341, 0.879648257534, 0.0120570295093, 1.02873694678, 0.975022523718,
        5.4171269465, 21396.1547021]
      - [0.87049288655, 1.29483141027, 1.11304751487, 0.0116134727096, 0.984405931971, 1.00145350875,
        5.41635741764, 21567.4080041]
      - [1.13418266075, 0.826898352192, 1.0852241176, 0.0105887909649, 1.00708672882, 1.0208678506, 5.52026784398,
        21807.3659079]
      - [0.984233934844, 1.27468301017, 0.957419710585, -0.0127741317591, 1.00268444965, 0.97360549892,
        5.76699954403, 21176.0142545]
      - [1.03165254077, 0.711636293941, 0.927339741373, -0.0252853146411, 1.01398356574, 0.979086626981,
        5.46549357956, 21362.8129502]
      - [1.06010933067, 0.927882600811, 0.980872316285, 0.000597849039328, 0.955568336551, 0.993549341028,
        5.69414472154, 21283.3515377]
      - [0.987992066904, 1.06584007513, 0.962007589119, -0.0243866772387, 0.989665255869, 1.01056357673,
        5.77149941841, 20509.8146909]
      - [0.928416114795, 1.23539136754, 1.11533064206, 0.0127691738081, 1.01095900487, 1.00166668478,
        5.68991474717, 20169.4289421]
      - [1.05934644702, 1.19569144505, 0.989744715364, 0.0160073883121, 0.950115125523, 1.01821759262,
        5.77620840418, 20302.5956391]
      - [0.877585482483, 0.850844154667, 0.927292600765, 0.0104078068806, 1.03265479655, 0.996429696507,
        5.77550693631, 20518.3196355]
      - [1.08689233488, 0.702502985825, 1.02688233471, -0.0187789960483, 0.969493558141, 0.988362970299,
        5.79883153964, 21258.306744]
      - [1.11060982792, 1.26941279345, 1.02062568357, 0.00716039991724, 1.02589059274, 1.015200678, 5.64020411892,
        21756.0443863]
      - [1.02056219172, 1.26361090605, 1.08067501357, 0.0299879912087, 0.958699502327, 1.0027104842, 5.55889318849,
        21667.6549846]
      - [1.02375628888, 0.85735774436, 0.995333767375, 0.0201168915891, 0.970393824611, 1.02722459504,
        5.59647891978, 21209.3845948]
      - [1.1374135911, 1.10308627988, 0.851722266467, 0.0199676604324, 1.03721498548, 0.986601659427,
        5.6655485571, 21447.706545]
      - [1.1478632382, 1.26926058785, 0.987653002384, 0.0080780800907, 0.967134837001, 0.983011642432,
        5.51754368198, 20139.2993593]
      - [0.908612501834, 0.860481896593, 0.941170841914, 0.00690354266831, 1.01468614647, 1.01236093883,
        5.44962896797, 21257.0034192]
      - [1.03329052558, 1.27479448923, 0.894352546584, -0.0248718920108, 0.978487821876, 1.01627935569,
        5.48864815337, 20685.8717779]
      - [1.10591404003, 0.829516455535, 1.10992103383, -0.0141209606282, 0.976664729097, 1.02025031741,
        5.40155969312, 20011.6610077]
      - [1.00764235269, 1.17406846711, 0.851605977278, -0.0017114166744, 1.01196486903, 1.02797533293,
        5.73854017181, 21924.7821554]
      - [0.924435214351, 1.14761441453, 1.08902673666, 0.00652838084834, 0.976848706963, 0.97405915924,
        5.73495678985, 21289.4980334]
      - [0.867620871684, 1.12633602575, 0.979821112338, -0.00574780982814, 1.02742056625, 1.01400853025,
        5.65184260253, 20994.9967935]
      - [1.01835709963, 0.956437587473, 1.14452008897, -0.0204886943176, 0.973434883186, 0.990852569173,
        5.42454303324, 20597.5403869]
      - [0.945429678538, 1.23543356052, 1.10798814243, 0.0217426957332, 1.00066079304, 1.00341991008,
        5.78808654288, 21096.2656759]
      - [0.933545520518, 1.24189181556, 0.924543991252, 0.0131494639629, 0.988907593234, 1.02817656307,
        5.67236023648, 20876.7982876]
      - [1.02212781523, 0.791177355103, 1.11313548296, 0.0130633240145, 0.965929965537, 0.989059361304,
        5.63395564965, 21563.7216909]
      - [1.03792445529, 1.01138944225, 0.939921812057, 0.00749961838346, 0.98720866358, 1.02910079954,
        5.59077073033, 21128.3471897]
      - [1.14566180337, 1.12326559206, 1.01016114375, 0.00271313962569, 1.00861505809, 1.02127133829,
        5.49873046378, 21779.3974069]
      - [0.941358389794, 1.10361954632, 0.968188061492, -0.0127150789478, 1.02830684222, 1.00942713037,
        5.44075744088, 20991.4678968]
      - [0.870687383873, 0.901767103112, 0.896583365743, -0.00904190441628, 1.02532838863, 1.00830806605,
        5.67367374361, 21884.6026955]
      - [1.10914105897, 0.906314857766, 0.947182370097, 0.0156906151109, 1.03063668232, 1.01202888137,
        5.67405512467, 21092.9788785]
      - [1.0454279412, 1.21233189751, 1.1054953445, -0.0115754435987, 1.02694655998, 1.0001860598, 5.52623564794,
        21507.1614032]
      - [1.05717370732, 0.816021982755, 1.03500934408, -0.0204279266064, 0.98188858398, 0.983718444736,
        5.73269536785, 21362.0649636]
      - [0.925541720179, 1.06405442756, 0.921355899412, -0.0170153589429, 0.977719160442, 1.00711519848,
        5.58562851025, 20229.7950694]
      - [0.918478298936, 1.22262849865, 0.917097639679, -0.0184429731784, 1.00777708845, 1.00797020657,
        5.48023518625, 21205.5689912]
      - [1.14183163369, 1.05933090247, 1.02504197248, 0.0120580638184, 0.951384386169, 1.02045096938,
        5.74486639332, 21925.8070916]
      - [1.14672370955, 1.27746569329, 0.884738231405, 0.00709414930745, 0.985055338726, 0.995863998057,
        5.74272129702, 20294.4529371]
      - [0.891050957788, 1.17665095256, 1.11543642308, -0.0167705686866, 1.01081536697, 0.985776007502,
        5.46116655712, 20225.3315514]
      - [1.03321962529, 0.783480199571, 0.929041259006, 0.00575756263992, 0.998525957035, 1.01418574646,
        5.67628530119, 20470.7313979]
      - [0.982989336426, 0.840785312485, 0.973495230976, -0.0171288685027, 0.978106481864, 0.996583982694,
        5.64647115353, 21506.5514489]
      - [0.887220488768, 1.25380725667, 0.977156226866, 0.0188742042971, 0.954679430425, 0.99828173904,
        5.71125104127, 20263.4453232]
      - [0.991993884419, 1.28451525236, 1.06531391542, -0.0069133597067, 0.966768009141, 1.02668271085,
        5.63603448161, 21790.5355716]
      - [1.12371195443, 0.783883343858, 1.00396928659, 0.00866225685567, 1.02261975112, 0.980436185592,
        5.78053248992, 20971.3589835]
      - [0.944854328499, 0.923991561392, 1.04166214137, -0.0162367912186, 0.958053592744, 0.970559740583,
        5.46233617505, 20992.4167985]
      - [0.956100444568, 0.732192045819, 1.12458438825, -0.0281857511935, 0.955752005561, 0.975911859563,
        5.50360170068, 20733.034473]
      - [0.85094680187, 0.792040685021, 1.00667934031, 0.0264307620375, 1.02204029012, 0.97509483957,
        5.5580520999, 21209.6899555]
      - [1.11478912729, 1.00232045835, 0.955284616464, -0.00430889310351, 1.01567841717, 0.997010143156,
        5.44839901089, 21713.9887036]
      - [1.14563381078, 0.844004777717, 1.0370884079, -0.00875390281479, 1.03212596342, 1.01814985359,
        5.43129747997, 20745.1511121]
      - [0.897337567667, 1.19962620585, 1.08114084202, -0.00521358628572, 0.966952969633, 0.994062986053,
        5.49739010582, 21570.1159141]
      - [0.966704145042, 1.02269421528, 0.889343254961, 0.0168727531064, 0.961209748458, 0.998158037799,
        5.56200980365, 20390.9742311]
      - [1.05893027676, 1.25554717667, 1.05992296781, 0.00590824809381, 1.00693286018, 1.00957033123,
        5.58992589394, 20050.0036436]
      - [0.878780138958, 0.944384167304, 0.910481781434, 0.010803136914, 0.969586121429, 1.00925585268,
        5.54853457056, 21051.6322984]
      - [0.993511775012, 0.824336030115, 0.983620192469, -0.0276135768223, 1.04397667653, 1.01125450496,
        5.4963869672, 20747.5715545]
      - [1.14287215171, 0.777019868265, 1.11118432147, 0.0180387130878, 0.997842288512, 0.979521543547,
        5.68101562371, 20405.1894301]
      - [0.850581129893, 1.11546186672, 1.11054634256, 0.0197298491325, 0.959797567316, 0.991532174451,
        5.70812996041, 20473.9017255]
      - [1.1133835951, 1.26731825533, 0.857161007761, 0.0251896710064, 1.00545286022, 0.989538973497,
        5.58895581265, 20533.9265776]
      - [0.926555466311, 1.05951365784, 1.10212717746, -0.00701130369826, 1.03683871841, 0.988490407178,
        5.59935293066, 21840.3848815]
      - [0.929645952084, 0.711258398122, 0.949598403594, -0.0202059766234, 1.02667390524, 1.02079383843,
        5.73559960959, 20526.3061318]
      - [1.10577863769, 0.901654443199, 1.10446173649, -0.00143021464766, 0.985513447893, 1.01982339932,
        5.74067772137, 21714.6221641]
      - [1.02176878347, 0.927193413422, 0.958898264358, -0.0294279898525, 0.983879454907, 0.972024447818,
        5.41691880586, 20829.6044104]
      - [1.08327682264, 0.760959629038, 0.89110217256, 0.00833376688236, 0.978541818349, 1.0269241643,
        5.56131437387, 21210.6772232]
      - [1.03361619941, 0.851593068596, 1.02107227047, -0.00603650520984, 1.01398376838, 1.00931662438,
        5.61996946697, 20975.6786934]
      - [1.0442170992, 1.07529235309, 1.07474435802, -0.0225312860146, 0.960406014387, 0.971369863363,
        5.43871155277, 21481.4728315]
      - [1.06805040836, 1.05143725976, 0.864928102087, 0.0128177547515, 0.985751164084, 1.01536304296,
        5.68403369865, 21619.9533972]
      - [0.871731461839, 1.14004387154, 0.905803981965, 0.00906063258207, 0.97326260958, 1.0085922748,
        5.78892212437, 21383.2837142]
      - [0.854307529463, 0.889481461584, 0.938413751797, 0.0202424760781, 1.03297194783, 0.989269488422,
        5.41077420025, 20999.933096]
      - [1.13616237313, 0.847198251164, 1.11507388519, 0.00229429760651, 1.00646400102, 0.975292115986,
        5.60008713612, 20773.3033813]
      - [0.850356294614, 1.24248248488, 0.976151828451, -0.00131093635804, 0.974369030902, 1.02721676632,
        5.60795659528, 20886.0256647]
      - [1.13005675335, 1.04368013259, 1.02224004079, 0.00992200402938, 1.0124673242, 0.974623677745,
        5.67796091635, 21787.1078874]
      - [0.935555322991, 1.09728639489, 1.04493243209, -0.0137554040176, 1.00878707518, 1.00015703758,
        5.43056083092, 21242.3084959]
      - [0.868444267967, 1.10194515811, 0.907572308, -0.00715821287248, 1.04014577726, 1.00248107144,
        5.56648297157, 21792.6693496]
      - [0.863257440609, 1.03748527546, 0.907081147361, 0.0295952211698, 1.04029172752, 0.991565482407,
        5.67935981852, 20567.1254502]
      - [1.00627875473, 1.26584988568, 0.940898779349, 0.0227763268248, 1.02133623354, 1.02932108444,
        5.77980341325, 20966.041383]
      - [0.920240949009, 0.960146514873, 0.861055052256, -0.0276948002704, 1.02982183125, 0.982562044033,
        5.57951850119, 20766.0604917]
      - [1.11339931806, 0.997921141666, 1.10360672418, 0.0119774239926, 0.965596278851, 1.00921502295,
        5.75349205327, 20525.7468123]
      - [0.855318074999, 1.13932821373, 0.962782651626, 0.0169401493245, 0.996602794251, 1.00563282916,
        5.48087117023, 20876.486424]
      - [1.06257584037, 0.723362927853, 1.01288593114, -0.0130032629742, 1.00315593824, 1.02918719239,
        5.41666904746, 20088.9477091]
      - [1.07435670299, 0.825500683691, 1.00182294012, -0.0268175938923, 0.964185602538, 0.993771669757,
        5.40143193918, 20140.047928]
      - [0.857336112443, 0.742892098447, 0.903527941599, -0.027809720804, 0.98872239215, 0.971905242279,
        5.55295828783, 21528.7089739]
      - [1.07267345819, 0.835147218749, 1.00252116061, 0.0033562327803, 0.976832622539, 1.00664292744,
        5.78976739639, 21925.113869]
      - [0.990110506073, 0.998144710319, 0.886069767311, 0.015607727703, 0.956726168018, 1.02464257401,
        5.58838765099, 21133.3791249]
      - [1.03422511413, 0.807205430916, 0.944534450782, 0.0227975036252, 0.997827449232, 1.00139355099,
        5.5628640931, 21795.8810947]
      - [0.870648198391, 0.930141557612, 0.954402499911, -0.0185993844701, 0.952239130263, 1.02127168892,
        5.61090265813, 21943.7375354]
      - [0.921294713398, 1.00254193263, 1.06573229651, -0.0138007227574, 0.964412513811, 1.02177237574,
        5.6571208832, 21840.5766291]
      - [0.874847778026, 1.11937191599, 1.06439802511, 0.000345054392906, 0.954345722288, 0.982179229539,
        5.74884175099, 20069.4732794]
      - [1.09187385572, 1.0767368773, 0.873923545124, 0.0252073799881, 1.02293521632, 1.01211841576, 5.46160938867,
        20521.9437262]
      - [0.855336422531, 0.83158630748, 0.998217247874, -0.0279446562346, 1.04872506148, 0.98089063476,
        5.76677463219, 20879.0907822]
      - [0.925292651223, 0.800214114296, 1.04525457029, -0.00347385763016, 0.997458290279, 1.00329100525,
        5.63136207378, 20435.3532476]
      - [1.01979021672, 0.778275319206, 0.857110746293, 0.0238644202287, 0.978796537485, 1.02778593917,
        5.44229055483, 21122.3599871]
      - [1.12862573414, 0.704653535098, 0.987649945377, -0.0113474545903, 0.953326761605, 1.02870004203,
        5.51717117406, 21389.6504092]
      - [1.07451102812, 0.798526246324, 0.866815470104, -0.00185020614598, 1.01725507152, 0.989543492477,
        5.7664704035, 20703.1753324]
      - [0.870934235734, 0.800868887361, 0.875783612031, -0.0224594450372, 1.01295087221, 0.972272783275,
        5.62510512142, 20441.2199719]
      - [0.904899667197, 1.14581653558, 1.11407912615, 0.00474484114509, 1.01564555215, 1.02953983166,
        5.72375269631, 20983.5775035]
      - [1.05783912616, 1.08151305905, 0.929659355723, 0.0127225572842, 1.03618850652, 0.991503243279,
        5.72416422947, 20256.0163153]
      - [0.872110405145, 0.739256828233, 0.97642979583, 0.0294015329654, 0.996382999972, 1.02241656617,
        5.63251615383, 21889.5582215]
      - [0.974077675131, 1.26098475412, 1.03322366545, 0.0224001041318, 0.978781629194, 1.0133974117,
        5.60209593512, 21570.9009053]
      - [0.917579673193, 0.776534924821, 0.997776833014, -0.0189792847178, 0.965849202678, 1.01918001282,
        5.43483038692, 21307.1176627]
      - [1.12790134406, 0.963321079831, 0.882908304047, 0.0119057567499, 1.0459053778, 0.998685241391,
        5.44155224871, 20114.3454355]
      - [0.899857581799, 0.824361020626, 0.883815036371, -0.0239938392136, 0.952048380996, 1.02360184982,
        5.71885158488, 21212.3159818]
      - [1.03957237045, 1.02315552018, 1.0410836859, 0.019284788215, 1.03410765764, 0.992517081728, 5.74652587257,
        21557.132547]
      - [1.06813324067, 0.802560306906, 1.14442585447, -0.0161525997512, 0.999184228082, 0.988561438177,
        5.41334652268, 20914.0330982]
      - [1.13937399978, 0.970216896787, 1.12251373807, -0.00215660961405, 1.04486452891, 0.979426712843,
        5.5979643118, 21490.0041921]
      - [0.921974106605, 1.29438396463, 0.985407216819, -0.0196672506926, 1.03165269277, 1.00397352098,
        5.57639059323, 20242.5531815]
      - [0.922573814836, 1.2654446724, 1.1006720687, 0.000818264930515, 1.00433509354, 0.975645684166,
        5.62508016891, 20549.662511]
      - [0.921028691953, 0.819882742197, 1.08043736861, 0.00360285607551, 0.955490770978, 1.01276276182,
        5.7557064177, 20414.7010543]
      - [1.08370124889, 0.746817337554, 1.00408148524, -0.000683523750089, 1.00741076743, 0.98467860674,
        5.54761644281, 20987.7398686]
      - [0.910964520351, 0.82564415635, 0.89555294184, 0.0100725119489, 1.02904654712, 0.979314599639,
        5.6291190554, 20832.1997915]
      - [0.949704164381, 1.26826153201, 0.910929046036, -0.00710692168881, 0.968834692613, 0.996850741463,
        5.56666103669, 21304.5385776]
      - [0.917123225492, 1.05362951791, 0.879644696402, -0.0100313756891, 0.9931531358, 1.02213817463,
        5.73632889852, 20623.5552193]
      - [0.867534536769, 1.09861548455, 0.861978800211, -0.00705994867872, 0.976989738196, 1.01897557211,
        5.53672711323, 21889.8227354]
      - [1.10806714758, 1.17894532095, 1.13531337988, -0.0152128302624, 1.04637309704, 1.01997647302,
        5.42315614259, 21845.2797598]
      - [0.91554946098, 1.03842409846, 0.981290365973, -0.013511457039, 0.962715454577, 1.00753929312,
        5.45473561767, 20642.8265092]
      - [0.858954214005, 1.01260275916, 1.07195853346, -0.0100926039127, 1.01810244424, 0.986330492749,
        5.66133808867, 20690.2997697]
      - [1.05733158174, 0.710576932818, 1.06780095072, 0.00953347498992, 0.962520036794, 1.01374536377,
        5.5910483145, 20902.5188447]
      - [1.11562795082, 1.19134455202, 0.951731237417, 0.0254498259663, 0.98597479977, 0.995131520472,
        5.47610211532, 20673.6966886]
      - [0.851461171911, 0.831372196406, 1.05833982752, 0.00968725820659, 0.990399247411, 1.02849692177,
        5.75823773736, 21330.9243579]
      - [0.903197067481, 1.25403739358, 0.985899682675, 0.00915598720105, 1.02112090457, 0.993503773915,
        5.71682529444, 21278.2033768]
      - [1.07900138953, 1.05822880514, 0.946470466287, 0.00735623649987, 0.959841382182, 0.987252117175,
        5.70397800773, 21355.0995202]
      - [1.12835919473, 0.877513407476, 0.873679061125, -0.0215610828407, 1.03296388064, 1.01078189798,
        5.6423432775, 21445.4801472]
      - [1.07764498739, 1.29885621677, 0.970898576357, 0.0214580383207, 1.03052528293, 1.01484770585,
        5.75455761575, 20444.2148525]
      - [1.04088620011, 1.17398724062, 1.01100056775, 0.00661385125509, 1.02936796198, 1.00269261825,
        5.78511566384, 20177.1484921]
      - [1.11464959296, 0.78518396155, 0.951851546527, -0.00549985863296, 0.980291652978, 1.01501504975,
        5.61181042956, 20415.7334934]
      - [1.09096099277, 0.886439457743, 1.02519310532, 0.02388808903, 0.970396257454, 1.02613863347, 5.41271924656,
        20479.6520043]
      - [1.11633671712, 0.925264069948, 0.986841737825, -0.0209467669766, 0.963949016317, 0.979439560983,
        5.60393212145, 21103.8769516]
      - [1.13080293276, 0.988333040333, 0.915481654013, 0.00658057304347, 1.03964386041, 1.02225229611,
        5.69171241832, 20118.9840928]
      - [0.918093808456, 1.19862095598, 1.07858597849, 0.0218324484658, 1.02681840027, 1.01895713882,
        5.43426923145, 21821.7047923]
      - [0.987753343527, 0.996030700034, 1.06697225801, -0.0102182900926, 0.978031144047, 0.974301152078,
        5.79847876724, 20756.4077732]
      - [0.997870545936, 1.11096156893, 0.937931359829, 0.0148417065706, 0.999481078311, 1.01471419568,
        5.5447004166, 21434.4841032]
      - [0.932251930663, 1.0452972026, 1.09496356007, -0.0265303132219, 1.0470044949, 1.01281237861, 5.67812031823,
        20274.7273404]
      - [1.07790455253, 1.24668825073, 0.872413297122, -0.0144360734323, 0.984469940609, 1.01888445193,
        5.74482465304, 21535.5506306]
      - [1.11859596072, 0.831678753412, 1.05360302394, 0.00990709949234, 1.04962500679, 1.01095085924,
        5.6016104409, 21599.7354727]
      - [1.05626167764, 0.708750040921, 1.07175474505, -0.0265596023271, 1.03617412425, 0.999328172418,
        5.63987231806, 21360.3381072]
      - [0.979043235161, 1.23843701495, 0.918166299712, 0.00426549241944, 0.99461164641, 1.00238451963,
        5.43064405235, 20453.9286046]
      - [1.13249884321, 1.23941068437, 0.982636638064, 0.0148383172055, 0.990608813599, 1.02660411988,
        5.63477956651, 21095.340791]
      - [1.06480678899, 1.2210138154, 1.0721308631, 0.0249166923729, 0.969699584725, 1.01793016358, 5.46545900725,
        20506.4193844]
      - [0.876137552211, 1.21740167043, 0.86500521202, 0.0081596619699, 1.03885252624, 0.977293682348,
        5.65495142932, 20684.6294455]
      - [0.952537533863, 0.928483171031, 1.03637985682, 0.0288070202768, 1.01143626014, 0.991337443163,
        5.56786642561, 21633.5967192]
      - [0.869627886595, 1.15484759377, 0.943726227127, -0.00134245341106, 1.01085420075, 0.974060033231,
        5.46326169174, 20076.1395226]
      - [1.00929766215, 1.06650785459, 1.02283697581, -0.00616612161619, 0.992860887594, 0.991500905463,
        5.60592559491, 20341.7143492]
      - [0.998675401628, 1.28201665635, 1.0415984543, 0.00174042684585, 1.03014257546, 0.980835190603,
        5.47895427072, 21089.0833283]
      - [1.03328672089, 1.13559271403, 1.06961840811, -0.0282805150778, 0.979908201273, 0.993295299952,
        5.60052971337, 21253.7763731]
      - [1.03145033387, 1.00197039646, 0.960312194701, 0.00680732867527, 1.00544910387, 1.02055718852,
        5.42106959683, 20906.3563792]
      - [0.940366028233, 1.28965262704, 1.10390315385, -0.00117484329261, 1.00734252701, 0.983917182059,
        5.47195337293, 21516.0361406]
      - [1.00684087347, 0.94311345987, 0.974886794444, -0.018680325185, 0.97737387929, 0.971814045326,
        5.57671304574, 21944.1864841]
      - [1.03326208452, 1.08610715429, 1.1049899357, -0.0273354437472, 0.998962459927, 0.982754315219,
        5.63396881068, 21119.9368705]
      - [1.07948979816, 1.17479506438, 0.978072982218, -0.0120320476657, 1.00262530329, 1.01809928011,
        5.67243134277, 21078.6845279]
      - [0.863663101685, 1.16254841915, 1.06498731056, 0.00607379880154, 0.959225524816, 0.983031033841,
        5.57494444562, 21211.3168494]
      - [1.05254654568, 0.744040138017, 1.01760474194, -0.00390004408724, 1.01007752285, 0.986817465358,
        5.61516944726, 21566.9972688]
      - [1.00795981878, 0.84098290676, 0.987277214699, 0.00302675430129, 0.954146496129, 0.984084117347,
        5.73099530394, 20494.2807907]
      - [1.09893789205, 1.05332270141, 1.01596588146, -0.0196500747565, 1.01039052023, 0.990348345503,
        5.6101140145, 20617.1780747]
      - [0.864798102445, 0.966489724349, 1.02443919351, 0.0106512034459, 1.0257836785, 0.977451496067,
        5.54547129468, 20260.3219486]
      - [0.961941985218, 0.886226222687, 1.03210245953, -0.00401864710907, 1.00875324518, 0.983922329864,
        5.49531257834, 20890.0971545]
      - [0.960514475954, 1.16893043347, 1.08482007222, 0.0222864610758, 0.954285911058, 0.970819753229,
        5.51762368916, 21575.8070803]
      - [0.928239250468, 1.00751964575, 0.971953147537, 0.00380976467782, 0.970963803156, 0.989531377675,
        5.45417113528, 21224.5062633]
      - [1.04465349177, 1.2797204516, 1.02970663159, -0.0296308781795, 1.00199725263, 0.986873253508,
        5.48131251848, 20604.0783516]
      - [1.04140104088, 1.21444791911, 1.04146899463, 0.00933189209924, 0.955549504849, 1.00756459198,
        5.53252716028, 21865.5256243]
      - [1.0710689213, 1.24203176447, 1.1312432154, 0.0264132275647, 0.977079299368, 1.02355794395, 5.71595609311,
        20811.3986431]
      - [0.88217887779, 1.02887215862, 0.859532269971, -0.0167931110569, 1.03193942678, 1.01713482027,
        5.59804873619, 20679.9818706]
      - [1.05169802812, 1.21532800351, 1.01709181826, -0.0160018528505, 1.03682187497, 0.975595195679,
        5.55379174744, 20173.64327]
      - [0.86556897436, 1.2621080837, 1.01626898105, 0.0130898495466, 0.999928758691, 1.00769655498, 5.72182105264,
        21313.9409422]
      - [1.12156662118, 1.28395560071, 1.0194751403, 0.0141069187539, 0.984655778737, 0.997289292617,
        5.4447651959, 21012.9699163]
      - [1.07689275596, 0.823289868327, 0.931312111959, 0.00757279423777, 0.997894764992, 0.985415455968,
        5.43767956553, 20445.7577047]
      - [0.956001234652, 0.984398258565, 1.08322130445, 0.0029493693097, 1.02842312165, 0.990657412772,
        5.40752510352, 21468.491613]
      - [0.983663668422, 1.28987148626, 0.856857632467, -0.00593404089252, 1.04409629843, 1.02642197195,
        5.48081925959, 20501.3555719]
      - [0.911369822479, 0.882609617008, 0.989508341224, -0.00534665458936, 0.955211753576, 0.974883648624,
        5.51242323293, 21180.8550099]
      - [1.04328733646, 0.956970014978, 0.960187225448, -0.0177512711485, 0.967658269232, 0.990545723503,
        5.4408363468, 21634.0033443]
      - [1.13083548956, 1.15315779375, 0.970399475112, -0.0162362904729, 1.04295240794, 1.02290383098,
        5.45961128419, 21604.9896254]
      - [0.927785802388, 1.24175862566, 1.11722217102, 0.0154622409516, 0.969871071149, 1.0261759741,
        5.58240690313, 21891.7448945]
      - [1.00830268862, 0.790175513104, 0.875690498812, -0.00543988233811, 1.02641751502, 0.997869428427,
        5.52278147552, 21514.7687346]
      - [0.913474916347, 1.2445810258, 0.901656048749, 0.0126076102858, 0.996578357974, 1.02492329963,
        5.4879518064, 20416.1504281]
      - [0.929607422281, 0.759372110433, 1.04584681583, -0.0121078000284, 1.04982864754, 1.02517401591,
        5.77080483727, 21791.1126412]
      - [1.0941670115, 0.758205212111, 1.09708782942, 0.00434783330436, 0.996155389697, 0.974743326282,
        5.55431750416, 20633.8744218]
      - [1.11986020795, 0.890093680083, 0.916145958654, -0.025913035546, 0.956881884755, 1.02969677994,
        5.78371971174, 21523.400692]
      - [1.06019528784, 0.794106285286, 0.957180686331, 0.0294016154631, 0.964732634422, 1.01124272975,
        5.4742164645, 21379.0604537]
      - [1.04420850792, 1.18312420087, 0.893928154169, -0.0162942962537, 1.02468431258, 1.00690678273,
        5.77574211044, 20439.0181955]
      - [0.898710107443, 0.819196151861, 0.873559408965, 0.0141831285783, 0.964234038092, 0.975029751115,
        5.45746631337, 21042.9408801]
      - [0.869003466589, 0.724384252274, 1.03689166263, 0.0120319448103, 1.04929892351, 0.978578681529,
        5.50210140697, 20345.9882864]
      - [0.983763694908, 1.13202292224, 1.08849026657, 0.023590334969, 1.00614271223, 1.02282732919, 5.60156709486,
        21470.8526292]
      - [1.11678608965, 0.705061317249, 0.997072375083, -0.0228412717693, 0.997846049481, 0.990685707511,
        5.65191940978, 20423.5262599]
      - [0.911932268227, 1.03454232357, 1.09031288792, 0.0280199215613, 0.979593580853, 0.987835167876,
        5.53317566049, 21616.0774019]
      - [0.88817788311, 1.10077644531, 0.971898308751, -0.0186743449768, 1.02041680013, 0.981616603988,
        5.58074731473, 21130.6640396]
      - [0.909125139422, 0.75343813329, 1.01359892213, -0.00804141188067, 1.04954930863, 0.992587545861,
        5.50114567786, 20147.6058563]
      - [1.00947792712, 1.13090048456, 0.954931640534, 0.00933685133143, 1.0099907531, 1.02261312077,
        5.57338415911, 20608.4198958]
      - [0.858518422367, 1.04045796825, 0.921362805936, -0.0277331044242, 1.04534730507, 0.982240328023,
        5.74891048404, 20920.6757791]
      - [0.900441384872, 1.04777506649, 0.902658920369, -0.00280572841086, 1.00984061526, 0.980179126088,
        5.71951638694, 21654.4426965]
      - [1.02319909406, 0.721094500088, 0.89884635718, 0.0185968931771, 0.98357988344, 0.974977863601,
        5.50266707089, 21387.808173]
      - [1.14195333662, 0.709067534372, 1.12523943766, -0.0145171732846, 1.01792802216, 1.00040669114,
        5.41754819599, 21176.5331353]
      - [0.969375527007, 1.16721107953, 0.925702168604, -0.0101608158725, 0.96488962152, 0.979534701351,
        5.62153972912, 21977.0142371]
      - [0.950921591638, 0.765977040138, 1.13607080074, 0.0146929772306, 0.988503299839, 0.998591408946,
        5.67211058716, 20014.4566474]
      - [0.876662160896, 1.23469695422, 1.12563486492, 0.0218256872168, 1.01297540144, 0.975609128837,
        5.73637158531, 21557.0730939]
      - [1.05366797441, 0.903680084468, 1.11561519651, -0.0205864457226, 1.03377903048, 1.00104666711,
        5.62682085363, 21767.0362914]
      - [0.859034406882, 1.23754586518, 0.970612411235, 0.0182245973265, 1.0281601525, 0.998321861291,
        5.41396693022, 21298.729976]
      - [0.97809451984, 1.18662676104, 0.929110730534, -0.010920687712, 0.986799866254, 1.0054391839,
        5.72184409851, 21508.416875]
      - [1.12862786752, 1.28319385347, 0.856659316029, -0.0122042450465, 1.02511093738, 1.01038220167,
        5.49058511315, 21583.2017718]
      - [0.870235488794, 1.08320718291, 1.07628990288, 0.0109813956543, 0.984691921311, 0.981156719084,
        5.50069556018, 20395.7357179]
      - [0.993586678727, 1.25193686435, 0.983137713349, -0.0272770948223, 1.02185511207, 0.977975440777,
        5.63344289499, 21200.6036733]
      - [0.942464643614, 1.09547962008, 1.06798689726, -0.0237727373714, 1.00814224141, 0.986572387222,
        5.52907676856, 21733.3404843]
      - [0.850682204773, 0.701216278033, 1.07763421979, 0.00205068458233, 0.975164033078, 0.98509866222,
        5.68652244163, 20521.0595114]
      - [0.884438826444, 0.764506148067, 1.12621616331, 0.00662057167889, 0.969785593439, 1.01498083122,
        5.62546361227, 21715.7255102]
      - [0.894685710187, 1.19000272666, 1.03039379728, -0.0199286867482, 0.978357071681, 1.00260745024,
        5.77659024966, 20344.8701785]
      - [1.02729025949, 0.779253622456, 0.994601264544, -0.00953957470369, 1.04396512239, 0.970974421592,
        5.61549190143, 21852.8339294]
      - [0.880342094868, 0.844636347457, 0.926884656751, -0.0271780341144, 0.979150941115, 0.983244284216,
        5.71991828657, 21977.5154098]
      - [0.959979510853, 0.796886634923, 0.990785406167, 0.00939415323812, 1.02364053853, 0.988174867115,
        5.44457791862, 20931.5655245]
      - [1.14686071676, 0.881966555814, 0.865830193018, -0.0264455587153, 0.994662243343, 1.00121482781,
        5.65001874936, 21040.7389776]
      - [1.0154044163, 0.976262854912, 1.03469439144, 0.0131541655195, 1.0116757934, 1.02206150101, 5.52536920736,
        20682.8975557]
      - [0.980150338596, 1.0295499275, 1.06356258653, 0.0147062857114, 1.00836824353, 0.971260973232,
        5.52491731934, 20242.8691648]
      - [0.962642909082, 0.721813573475, 1.00662347795, 0.0192709903412, 0.951681871299, 0.980586044037,
        5.57248491927, 20680.5691609]
      - [0.893783065832, 1.05494692662, 0.895367088914, -0.0299516991556, 1.04380782252, 1.00915825367,
        5.62176458801, 20435.9396652]
      - [1.0807463152, 0.893612291237, 1.11753745152, -0.00916352918375, 0.96469697539, 0.971390415674,
        5.40977632604, 20001.032389]
      - [0.85455465928, 1.20373816107, 1.12966801226, 0.0271823441054, 1.01271922222, 0.972367419252,
        5.45490798943, 20413.7464128]
      - [0.988975133038, 0.934421349822, 1.02054696504, 0.00723699078865, 1.02055412393, 0.982586684243,
        5.61458032656, 21664.1943062]
      - [0.850527153453, 0.83014442064, 1.02563564645, -0.015835576989, 0.988040902028, 0.980688279282,
        5.68017129431, 20174.5816604]
      - [0.897162245211, 1.02195165492, 1.08548319262, -0.0289588178117, 1.03341010431, 1.00194209462,
        5.69517814348, 20631.1633634]
      - [0.877516957568, 1.15500678627, 1.01562341913, 0.0283089138081, 1.04151455235, 0.990834943868,
        5.48788214711, 21712.7821995]
      - [0.889529365197, 0.847815672126, 0.937701215586, 0.0257416785584, 0.962718564085, 1.00783668984,
        5.59536626568, 21585.2268352]
      - [1.12211831409, 0.722950805734, 1.02338444785, -0.00697819096273, 0.985323808831, 0.977491621524,
        5.48509910837, 20093.88199]
      - [0.859197133167, 0.887439613804, 0.907438452768, -0.0134318243182, 1.01201520357, 0.997831327429,
        5.47866154372, 20230.9136009]
      - [1.06221456532, 0.725437169166, 0.919916194601, 0.00518352058409, 1.03645238418, 0.997286774974,
        5.7515400139, 21609.4074769]
      - [1.02366155262, 1.28113508651, 0.952161870354, -0.0205572414394, 1.04731235971, 0.970635499388,
        5.63131328306, 21680.9350398]
      - [1.11139274129, 1.22424810131, 1.00700225125, 0.000391687688669, 0.959899544813, 0.984422916686,
        5.44682268593, 20435.5418803]
      - [0.854397501454, 1.28172017335, 0.971785670591, -0.0147849487198, 1.0402980715, 0.986872248862,
        5.55880466299, 21790.692231]
      - [1.09799179421, 0.866826166094, 1.09387809185, -0.00364085883887, 1.00255920882, 0.97245744075,
        5.44295356851, 20388.5662535]
      - [1.03256035763, 0.978134979549, 0.996199179832, 0.0152122270731, 1.03673775753, 0.987643296062,
        5.7220552691, 21697.9657418]
      - [1.11945580189, 1.011662963, 0.943365146365, -0.000904918291976, 0.98353199222, 0.983312973565,
        5.73183703211, 21207.7850383]
      - [1.09846934268, 1.13060585929, 0.994639491813, 0.02088288059, 1.02983133908, 0.998970433719, 5.68191317718,
        21410.806258]
      - [1.06926988536, 1.2213999162, 1.14989929702, 0.0282334454233, 1.01538432947, 0.972499392521, 5.5501550263,
        21897.6829427]
      - [1.07716514004, 0.774753693909, 1.00042590887, -0.0080557612168, 0.999186429868, 0.97691263371,
        5.65610716843, 21689.6779643]
      - [0.996498903849, 1.07275251609, 0.936412801635, -0.000529442068151, 1.0049924953, 0.980985226045,
        5.56904374001, 21346.1228311]
      - [0.971700832846, 1.20027108532, 1.11108479085, -0.0132386197086, 0.980422889636, 1.02000226243,
        5.6275686451, 21544.4041473]
      - [0.955779774219, 1.21243419857, 1.11951089972, 0.021631126693, 1.04590262928, 0.990171000893,
        5.57232531536, 20910.1271776]
      - [0.858858713234, 1.20239325148, 1.04769874743, -0.00349845403786, 1.00462378446, 1.01468199501,
        5.62988266759, 20773.6767848]
      - [0.94920431181, 1.29989300365, 0.908397422617, 0.00201623785822, 1.01290021118, 1.0196645062,
        5.66606434555, 20502.7998704]
      - [0.903907972447, 1.12864344246, 0.861325949136, 0.0251244988408, 0.970255433063, 1.01553648795,
        5.66830861492, 20478.4037723]
      - [0.952023125012, 0.801253946109, 1.06406666165, -0.0194664509054, 0.950688433302, 0.976975426929,
        5.46861605979, 21320.1542449]
      - [0.964947241073, 1.27308330816, 1.01769696193, -0.0238478726963, 1.04618845205, 1.01269856925,
        5.73479167007, 21292.7052164]
      - [0.879596069839, 0.930726409295, 1.09928238841, -0.0145629921386, 0.966203550718, 1.01436783548,
        5.42440769401, 20926.8536909]
      - [1.07404502043, 0.947840897673, 1.06372323599, 0.0191353062435, 1.02134830077, 0.98849976526,
        5.57972353954, 20503.0022848]
      - [0.863726875494, 1.0891409164, 0.953114340771, 0.0163883341224, 1.0022133013, 0.992639696129,
        5.60529443147, 20945.4524807]
      - [0.908895876036, 0.870384208318, 0.944142726562, 0.00367552979756, 0.963021299006, 1.02821353358,
        5.77669714067, 21563.4990413]
      - [1.11856650386, 0.806607900038, 0.899372191196, -0.024329764865, 0.998997207477, 0.978556568321,
        5.54598406109, 21072.0554993]
      - [1.05837263703, 0.973685651143, 0.985980814194, 0.0282244070004, 0.995954661738, 0.990611739222,
        5.59739587682, 21073.1951047]
      - [0.874076902274, 0.749794344971, 1.02368713411, 0.0149491817178, 1.00546974974, 1.01261019844,
        5.53734780732, 21383.3764051]
      - [0.907094294159, 0.850284838566, 0.908567159296, 0.0263684692966, 0.964927715353, 1.01379155049,
        5.61102858646, 21881.5423533]
      - [1.0977380681, 1.08715033668, 0.963502133267, 0.0153433468617, 0.976812704341, 1.0250672504, 5.43636159786,
        21767.6241237]
      - [1.11013581313, 1.09073568078, 1.01161294354, 0.000908900061862, 0.959965277152, 1.00604017385,
        5.55841042937, 21309.1123351]
      - [0.909165431903, 0.937564127546, 0.935359684287, 0.0103891196783, 0.999870225275, 1.00032994529,
        5.71884651712, 21843.0967208]
      - [1.13772948895, 1.17173826353, 1.04849180184, -0.0208042318544, 0.962977964801, 0.990866232713,
        5.68224550909, 21304.9928054]
      - [0.863842401357, 1.18446498366, 1.11104506864, 0.00104415402977, 0.952097201997, 0.970069279268,
        5.42776253219, 21243.8895396]
      - [0.984131841266, 1.19886632129, 1.11305596103, -0.0175328306933, 0.978431768151, 0.996268723745,
        5.5078487341, 21364.1230727]
      - [0.873036791567, 0.939408405856, 0.894901119188, 0.0214670193115, 1.00230252925, 0.978533810109,
        5.63141325874, 21698.4659097]
      - [1.0530289351, 1.12572961513, 1.00222770876, -0.000904810963235, 1.00064918015, 0.986144788726,
        5.76268170473, 20850.4639461]
      - [1.11884134353, 0.925147544194, 0.913689630525, 0.00238819234233, 1.02712215526, 0.973590277964,
        5.49485981648, 20059.8581968]
      - [1.0419287155, 0.948045802026, 1.08623582577, 0.0191498066007, 0.967066605364, 0.989218356188,
        5.77419762319, 20364.1191112]
      - [0.981842037114, 1.05153670264, 1.08439735967, 0.00538489950865, 0.957741573475, 1.02894813504,
        5.73651188339, 20995.9488475]
      - [0.869803534245, 1.00391866026, 1.09025720399, -0.00498192008878, 1.03888330862, 1.01376348558,
        5.65556220877, 20536.1377504]
      - [1.0687449431, 0.842410660028, 0.997741627038, 0.000349451490384, 1.01219337609, 0.991467442397,
        5.67783430252, 21822.1793202]
      - [0.929138586693, 0.941867365845, 0.868565086757, 0.00263068364942, 1.02090811447, 0.999066353858,
        5.52266423347, 20526.6943522]
      - [1.10123679663, 1.29972701805, 0.975799490477, 0.0206737227926, 1.04746099554, 0.991334213878,
        5.51693216939, 20919.268489]
      - [0.876500536334, 0.935760595724, 1.05188286, 0.0201728430983, 0.978112144292, 0.981085901854,
        5.70668152771, 21959.7195315]
      - [0.860735371938, 0.821711373866, 0.977416028093, 0.0127934296123, 0.985299240393, 0.993274566465,
        5.79872257574, 21403.4938202]
      - [0.879804576087, 1.1049911425, 1.04650000647, -0.0277498834002, 1.0031146002, 0.993086536298,
        5.68178868588, 21768.3075418]
      - [0.922188077429, 0.8004351682, 1.12766235558, 0.0126123118838, 1.04384183565, 1.01592951412, 5.64407045605,
        21621.8961601]
      - [0.883337715006, 1.00008987324, 1.08476560976, -0.00889883934188, 1.0356378199, 1.02425767102,
        5.74317172846, 20383.9286415]
      - [0.853344245394, 0.762918921972, 0.906923189887, 0.00564370979949, 1.04267553812, 1.00621788927,
        5.46415272062, 20045.9221013]
      - [1.05040449344, 1.27897037661, 0.954339640478, -0.00261898087182, 0.976324992754, 1.02120708246,
        5.54196463939, 20894.8750539]
      - [0.926331639902, 1.08218903549, 0.970415591425, 0.0169094542232, 0.979367409799, 0.973202584748,
        5.54839757935, 21597.7262877]
      - [0.907473431018, 0.763162834101, 0.940119142581, -0.0022401631261, 0.951013817353, 0.986387795814,
        5.65321110679, 20128.3290678]
      - [0.858302610386, 1.2547153039, 1.03275946289, -0.0147880687598, 0.951865535549, 0.975505919048,
        5.49317481833, 21848.3329553]
      - [0.87369259558, 1.22193449162, 0.879357415983, 0.0150497212269, 1.04359823774, 0.987718621941,
        5.58438763009, 20809.7125343]
      - [1.03636024475, 0.80764320059, 0.959546598938, -0.0162127737057, 1.00952226351, 0.982590245297,
        5.70807751365, 20163.2272957]
      - [0.889060527611, 1.07401204086, 1.12254940059, -0.0211026398859, 0.955985951561, 1.00970453073,
        5.64234000749, 21375.6028829]
      - [1.13276423656, 1.00113463995, 0.914943316178, 0.0249933301867, 0.965657276701, 0.978447660823,
        5.5241967096, 21614.4555695]
      - [1.06791551408, 0.796371724733, 1.12611928616, -0.0165085783108, 0.973527910744, 0.983703971893,
        5.6889498431, 20833.583689]
      - [1.13708329215, 0.796272717719, 0.925114405222, -0.0126893996154, 1.01548016035, 1.02887561455,
        5.63627771216, 20827.5620672]
      - [0.92225904382, 0.741164112343, 1.08344129081, -0.024051296507, 0.994484737218, 0.981808744376,
        5.4344647479, 21412.173343]
      - [0.891232501889, 1.11102057559, 0.883926594003, 0.00495760555503, 1.01572266968, 0.97306273549,
        5.52507825316, 20436.27017]
      - [1.12128067143, 1.12449498328, 0.872232382783, -0.0286526815809, 1.04516295781, 0.979604979113,
        5.48327604211, 20061.6787349]
      - [0.919900932551, 1.18394692227, 0.862014808279, 0.00610175773776, 1.03492201384, 1.00063998349,
        5.40282198384, 20453.972787]
      - [0.86950802214, 0.930648781804, 0.963371665103, -0.0141720917078, 1.02586858418, 1.0132600401,
        5.40209244087, 21828.0943826]
      - [1.04115885903, 1.22377385634, 0.896818685135, -0.0244082567853, 1.00892988983, 0.995951850932,
        5.46498272751, 20365.9665167]
      - [0.892250064032, 0.989273124456, 1.0401338829, 0.0238103535321, 1.04127375084, 1.02572738849,
        5.57425307355, 21306.7037701]
      - [1.01337967097, 0.96877173039, 1.01126341442, 0.026874421042, 1.04266665616, 1.0066005534, 5.58112533446,
        21820.2018438]
      - [0.989140479054, 1.07784446893, 1.10465334655, 0.00815266199046, 0.980781432547, 0.978437494139,
        5.66916777631, 20425.4131914]
      - [0.970336594899, 0.944304856289, 0.974888059548, 0.011584386863, 0.988043551684, 1.01563383977,
        5.61959848036, 21239.5930255]
      - [1.00776194194, 1.07828725328, 0.98174121639, 0.0158344492442, 1.00636986403, 0.978035291596,
        5.53651339207, 21002.7262534]
      - [1.07159861539, 1.22028842336, 0.934890366986, -0.0226135914828, 0.975722569418, 1.004275414,
        5.73767998172, 20222.7841349]
      - [0.991459611161, 0.851148979427, 1.12617916222, 0.010115404999, 1.01968408455, 0.979688929401,
        5.64368080789, 21989.1519593]
      - [1.10541852714, 0.733089952353, 0.95130962569, -0.00483036368207, 0.994099232763, 0.994939157713,
        5.6011586386, 21629.0577707]
      - [1.09602453456, 1.19439679973, 0.859258672093, 0.0197724567358, 0.98232744132, 0.999184901436,
        5.61404832601, 21859.004569]
      - [1.0745541997, 1.19058567091, 0.945115210901, -0.0134878371699, 1.00933783975, 0.994376708646,
        5.5362671895, 21523.6438074]
      - [1.10960157345, 1.26540016809, 1.07214104473, -0.0273136904387, 1.02160163296, 1.00513562391,
        5.68990295556, 20034.3070808]
      - [1.10968984879, 1.03885423987, 1.00732117094, -0.0139302519067, 0.951862089922, 0.995444386598,
        5.44454331503, 20055.7486327]
      - [1.02606022426, 0.80017675681, 0.901228071429, 0.00167408701676, 1.02911400813, 0.996901346878,
        5.74591347743, 21845.5462016]
      - [1.01453538787, 0.989934846209, 1.10431245961, 0.0241558419649, 1.00697300309, 0.992861863126,
        5.50395124482, 20055.4589483]
      - [0.955783308581, 1.24227006668, 1.06013021339, -0.0221183017564, 0.973518317195, 1.01471919902,
        5.55802521056, 21760.2525434]
      - [1.08275680145, 0.775662212485, 1.12892462878, -0.0298265477867, 1.0432460478, 0.98029795058,
        5.79625153017, 20747.0625603]
      - [0.86644469987, 1.22532974062, 0.874619257319, 0.0158118805301, 0.979987372444, 0.980772184288,
        5.40185567813, 21068.149076]
      - [1.00841385022, 1.18216348917, 1.10702376401, 0.00655241412199, 1.00185670028, 1.00576469059,
        5.64835174241, 21179.8807829]
      - [1.10733961614, 1.2708228501, 1.04856099846, -0.00390123374328, 1.00785004452, 0.977662030396,
        5.45184725531, 20308.4340005]
      - [0.860183034669, 0.844386872549, 1.08210220606, 0.0228807867634, 0.984146965076, 1.01579515203,
        5.51311944988, 21950.2639627]
      - [1.03966052502, 1.08241487658, 1.05528021679, -0.0212591968383, 1.01492006842, 1.00245943303,
        5.78438786467, 21169.3093812]
      - [1.09049669636, 0.994784617152, 1.11618943702, -0.00903608963955, 0.98430149709, 0.975575111476,
        5.66017855469, 20562.8256223]
      - [0.962587079114, 0.934520187855, 1.07110287625, 0.00887932718824, 0.971101249161, 0.977540228768,
        5.74029897727, 21123.5942243]
      - [0.896004784379, 1.26432063926, 0.887660009572, 0.0192629092938, 0.982260890267, 0.972561299175,
        5.47549066421, 21195.467723]
      - [0.879180546793, 0.754487258239, 0.942337439657, 0.0242320470858, 1.01297542909, 0.994888902776,
        5.53126927146, 21817.1979937]
      - [1.02120275437, 1.29809493169, 1.08963809069, 0.00305408318443, 0.985286501053, 1.00506851976,
        5.41458021176, 20038.898928]
      - [0.987264205223, 1.11198043979, 1.04310823066, 0.000707157144747, 1.0120493513, 1.01942700665,
        5.78871131821, 20757.9914217]
      - [1.07070912824, 0.867037006231, 1.02802192785, -0.0177575159216, 0.975323725131, 0.972900880439,
        5.71679337609, 20841.9489364]
      - [1.07745945153, 0.858318360849, 0.941382694514, -0.0230174717805, 1.03697026028, 0.983552460504,
        5.5819044123, 21476.4645379]
      - [0.968968397306, 0.888255220776, 1.0539460312, -0.00575390321703, 0.993132665736, 1.00801073538,
        5.62646972246, 20283.2656558]
      - [0.898596523936, 0.954432427719, 1.0289249233, -0.0152144106816, 0.952821378761, 1.00875530519,
        5.6705215108, 20382.2375499]
      - [1.03844438805, 1.0593066585, 1.02853727813, -0.00981565418267, 0.972541542762, 0.9841139668,
        5.77315520091, 20472.4401964]
      - [1.02681548785, 1.00418636406, 1.07841984483, 0.0129576190629, 1.01204037353, 1.01412643578, 5.70151408535,
        20862.2755081]
      - [0.934346093317, 0.823798904521, 0.931743663593, -0.0178071037436, 1.03284859187, 1.02297674376,
        5.5878674648, 20693.3707742]
      - [0.966686793908, 0.792548052486, 1.01510823253, -0.00452455783111, 1.02231544861, 0.974676482674,
        5.4292794763, 21801.4351478]
      - [1.07864796619, 0.832840187569, 0.851679048981, 0.0102315334056, 1.04361961387, 0.994648529286,
        5.45978847926, 21762.4732818]
      - [0.956682448652, 0.89362481336, 0.866933862935, 0.00227534509674, 1.0416663828, 1.00289897098,
        5.7994635478, 20235.941194]
      - [0.972983625937, 0.953146527453, 1.07312545183, -0.00235279087733, 1.02090163693, 0.985410589745,
        5.61105846583, 20240.5127681]
      - [1.09219362444, 1.05118420731, 0.911305956424, -0.00663242359534, 1.00318015017, 0.976586974293,
        5.49293689567, 20786.2836205]
      - [0.895901049155, 1.25592216961, 1.05066855584, -0.0247691730775, 0.965316169918, 1.01837223062,
        5.6635159258, 21646.9669095]
      - [0.890917637458, 0.907692282928, 0.860827913266, 0.0107715591731, 1.01247505878, 0.997255128943,
        5.74168411769, 21173.9461707]
      - [1.12622024653, 0.823427980721, 0.979604031231, -0.000112306709812, 0.966764465908, 1.00918188441,
        5.5446106651, 21363.8581657]
      - [1.04166576814, 0.938387685472, 1.02335378385, -0.00502263198322, 1.01620230137, 1.01390051322,
        5.69715735193, 20056.4920365]
      - [0.86854560276, 0.913859037922, 1.0925431735, -0.0192901982657, 0.955114616031, 0.997959793104,
        5.43529455326, 20379.9836443]
      - [0.960809230158, 0.878018786614, 0.87683276287, -0.00368242279322, 1.0382417281, 0.993569068992,
        5.61036002976, 20255.8760675]
      - [1.03878571357, 1.28228640549, 1.09911758592, 0.000617575085994, 0.953154420138, 0.97969577119,
        5.77928847496, 21333.2135432]
      - [0.999410318809, 0.952140618587, 1.08587875968, -0.00355812097232, 0.960847924992, 0.971880927526,
        5.5246346382, 21191.6394596]
      - [0.94763371726, 0.911431210142, 1.08252564371, -0.0034976064677, 0.983220544855, 0.982926324102,
        5.42712888186, 21352.1723844]
      - [0.978666234066, 1.06109083874, 1.03224504606, -0.0142933439301, 0.953847504677, 0.985018138664,
        5.55439094992, 20521.5205473]
      - [1.14062685572, 0.801186445697, 0.909826431651, 0.0280614311702, 1.04141540295, 0.9933169599,
        5.62009483887, 20842.4881668]
      - [0.860786897912, 1.04939625464, 0.931281743978, 0.000210275197586, 0.968539300265, 1.0019293779,
        5.65166829991, 21104.7660446]
      - [1.13557933906, 1.07402137741, 0.949975279776, -0.0215097271392, 0.960602422931, 1.00788501261,
        5.7072673379, 21924.9924648]
      - [1.06896908686, 0.792572060497, 1.14469439766, 0.00519547211936, 0.991010911285, 1.01893344569,
        5.54915356223, 20970.4032292]
      - [0.856638706862, 0.940238283826, 1.1420901258, 0.000659866567528, 0.957852178081, 0.983908707008,
        5.58255593617, 21837.5648017]
      - [0.958256704187, 1.13376355269, 0.905007824733, -0.00487715950136, 0.983089522584, 1.01407005569,
        5.56994927123, 20549.1939322]
      - [1.12617671234, 1.0612705746, 0.901831651992, -0.0209625640076, 1.02742282397, 0.984751820172,
        5.63491199041, 20038.9514527]
      - [0.898259631088, 0.777397656937, 1.09906106537, 0.023269486776, 0.989699131563, 0.992270003995,
        5.72377637206, 21378.1999289]
      - [1.13144452209, 1.28980588562, 0.871230725252, -0.0235278942564, 1.04839731974, 0.973694454255,
        5.78691808354, 20326.0115459]
      - [1.14069374231, 0.858718253123, 1.07628569939, 0.0200347543153, 0.957696678445, 1.01829602756,
        5.49277052836, 20702.3563275]
      - [0.88939524847, 1.01853217956, 0.858053892285, -0.0206166607578, 0.996350178611, 1.02147671236,
        5.51737130589, 21141.2431096]
      - [1.02309426448, 1.1408547042, 1.001666107, -0.0161924438074, 1.01254518154, 0.974188251968, 5.62369547334,
        20558.5898148]
      - [1.06844365242, 0.77527476679, 0.861315790183, -0.0231942988245, 0.973412102245, 1.01358127193,
        5.50074132392, 21483.1644122]
      - [1.12721372241, 0.745714857967, 0.92268116006, 0.0135760474593, 0.954638016513, 0.994477691234,
        5.62668498888, 21120.3015666]
      - [1.0344339631, 0.808919043439, 1.03588401291, 0.00130410572479, 0.969572660081, 1.00502154106,
        5.47947651842, 20216.0277411]
      - [0.97524057857, 1.28725736575, 0.907769987712, -0.0184825899944, 0.955690190543, 1.01274286197,
        5.67374548409, 20405.971534]
      - [1.10462975799, 0.813619691742, 1.09653429675, -0.0197430893012, 0.973915329384, 0.976517799926,
        5.71628885706, 21268.2872196]
      - [0.892069149398, 1.23927326299, 1.02387999215, 0.0186966316064, 0.961740448262, 0.997840030322,
        5.49399832619, 21430.2232111]
      - [0.857635080548, 0.781412256365, 1.13278663862, 0.00164852778979, 1.04729179843, 1.00178236775,
        5.53299368539, 20917.5430157]
      - [1.09700484499, 0.772245672321, 0.892351782397, -0.0142985361857, 0.968546590357, 1.00999504865,
        5.62177555681, 20725.9691032]
      - [1.13387584918, 0.817426586855, 1.00192623676, 0.0111702049214, 1.03124415569, 0.998035103182,
        5.49077008591, 21138.52646]
      - [0.904896137747, 0.96091950505, 1.14866562383, 0.00757634789334, 0.966450987653, 1.00516547854,
        5.53457511497, 21486.920811]
      - [1.02907528164, 1.08226561662, 0.899225610834, -0.0197004184323, 1.01671725421, 1.00396497464,
        5.73317615792, 21867.9378906]
      A:
      - [-0.436777515808, -7.0805962687, 1.0, -0.232826268667]
      - [-0.408905998259, -16.1067419152, 1.0, -0.183421880207]
      - [-0.343148418449, -12.5366962529, 1.0, -0.227987129763]
      - [-0.334431688424, -15.2982904181, 1.0, -0.199384637617]
      - [-0.483518544705, -16.9883218075, 1.0, -0.227615300438]
      - [-0.433280403282, -2.38283139192, 1.0, -0.225165330373]
      - [-0.420967826728, -7.1016419145, 1.0, -0.229063921847]
      - [-0.340862935609, -2.14096640305, 1.0, -0.214074625175]
      - [-0.254669430793, -9.83377754999, 1.0, -0.175211606325]
      - [-0.401454362839, -15.042162453, 1.0, -0.181684661176]
      - [-0.451954158285, -5.53606796955, 1.0, -0.198098239502]
      - [-0.34587747572, -10.5281080797, 1.0, -0.173792139505]
      - [-0.280229538787, -5.52975607944, 1.0, -0.217532323131]
      - [-0.296567125602, -8.01692688273, 1.0, -0.236298871282]
      - [-0.422455987738, -1.6779423811, 1.0, -0.221418501046]
      - [-0.311390974493, -5.76942071282, 1.0, -0.213638975489]
      - [-0.266958155646, -1.62903303657, 1.0, -0.198762552084]
      - [-0.281429458013, -5.25488039323, 1.0, -0.193930961446]
      - [-0.32213784514, -15.7209616599, 1.0, -0.23537170448]
      - [-0.518444909909, -12.9392925375, 1.0, -0.235764918817]
      - [-0.32953991471, -8.25199911414, 1.0, -0.222184317014]
      - [-0.372415521466, -13.8539864075, 1.0, -0.202088096068]
      - [-0.515791387018, -9.1310345524, 1.0, -0.230093603823]
      - [-0.4311568765, -16.8251295491, 1.0, -0.236223179494]
      - [-0.336046434567, -3.42331180321, 1.0, -0.222193172663]
      - [-0.364413130602, -4.2277435719, 1.0, -0.2261105417]
      - [-0.268812468624, -7.61695661694, 1.0, -0.177451753424]
      - [-0.351935638359, -9.56122497603, 1.0, -0.208513239906]
      - [-0.270502209278, -9.86122865452, 1.0, -0.207608856169]
      - [-0.438979845308, -2.42410513918, 1.0, -0.194936544036]
      - [-0.440507704426, -2.76186694205, 1.0, -0.197708352984]
      - [-0.376039901911, -12.3802483179, 1.0, -0.217667016585]
      - [-0.263862002664, -5.48743285871, 1.0, -0.199226287859]
      - [-0.310156449486, -14.8227085174, 1.0, -0.200578795358]
      - [-0.414917934073, -13.0244293429, 1.0, -0.186417089627]
      - [-0.394870480056, -2.42295522214, 1.0, -0.211683061885]
      - [-0.397520059464, -13.3503442474, 1.0, -0.200281238664]
      - [-0.240333430553, -7.53171104339, 1.0, -0.193498693965]
      - [-0.509114299478, -9.24963721124, 1.0, -0.22957602731]
      - [-0.381843996041, -15.9692909909, 1.0, -0.229288065421]
      - [-0.476631628077, -14.048399792, 1.0, -0.200492400212]
      - [-0.503813382529, -1.8849703959, 1.0, -0.213857308191]
      - [-0.422612129918, -11.0272978477, 1.0, -0.228110997089]
      - [-0.439331957096, -13.5975543405, 1.0, -0.236999754117]
      - [-0.493367954586, -12.5601480781, 1.0, -0.223879168373]
      - [-0.401650550996, -13.9289756481, 1.0, -0.179112811354]
      - [-0.437348123403, -7.12138271557, 1.0, -0.206933585652]
      - [-0.332108474577, -6.11881888927, 1.0, -0.227724389148]
      - [-0.345489193696, -7.35210235669, 1.0, -0.204644369836]
      - [-0.388945453437, -15.5061847279, 1.0, -0.22560364031]
      - [-0.428678273656, -12.4461364338, 1.0, -0.189462259704]
      - [-0.301688184612, -5.45571101711, 1.0, -0.23690755684]
      - [-0.359040441613, -5.30483592276, 1.0, -0.230635078977]
      - [-0.289182104721, -12.011580588, 1.0, -0.183472605933]
      - [-0.226985944604, -3.62977751926, 1.0, -0.176214210086]
      - [-0.437499534479, -11.6915758871, 1.0, -0.221223678383]
      - [-0.265322462588, -1.49850824445, 1.0, -0.196816262636]
      - [-0.328971371429, -8.93915625549, 1.0, -0.213641915959]
      - [-0.316514965408, -16.4248170588, 1.0, -0.193209769982]
      - [-0.332343570274, -4.02052392073, 1.0, -0.215670151487]
      - [-0.404021228704, -12.6249106787, 1.0, -0.223355304851]
      - [-0.332438188313, -13.4100929914, 1.0, -0.19743418863]
      - [-0.441888621032, -4.85369241833, 1.0, -0.239244171605]
      - [-0.40183599826, -2.59536881705, 1.0, -0.20925295058]
      - [-0.406050470188, -15.8007009609, 1.0, -0.237439257962]
      - [-0.294657864422, -1.26900471814, 1.0, -0.2056233759]
      - [-0.341848155867, -10.409514216, 1.0, -0.23518981351]
      - [-0.292025220132, -7.21540752051, 1.0, -0.198791397744]
      - [-0.482221875424, -9.88225818623, 1.0, -0.233382151127]
      - [-0.275152688079, -8.06431561415, 1.0, -0.182780626586]
      - [-0.404369002437, -9.09476855422, 1.0, -0.177916485897]
      - [-0.265489369938, -15.3188954256, 1.0, -0.182176237305]
      - [-0.417655712401, -13.8686168828, 1.0, -0.182828998825]
      - [-0.310199533896, -6.82399282974, 1.0, -0.206621217067]
      - [-0.314460492947, -3.81924978343, 1.0, -0.193637405293]
      - [-0.292346316626, -9.94802440757, 1.0, -0.186573849026]
      - [-0.389264852376, -14.5602677495, 1.0, -0.193202936083]
      - [-0.373686874119, -10.4998387012, 1.0, -0.187628872258]
      - [-0.304227783637, -9.76333944427, 1.0, -0.202598360439]
      - [-0.409918525331, -12.5164956456, 1.0, -0.196371604861]
      - [-0.372720661925, -10.6050414008, 1.0, -0.206434319951]
      - [-0.472773833297, -13.2751833817, 1.0, -0.21848055147]
      - [-0.386547578775, -17.4380865736, 1.0, -0.205935936856]
      - [-0.450840654984, -7.2031917953, 1.0, -0.205036024778]
      - [-0.29029260377, -4.61504948235, 1.0, -0.186644235642]
      - [-0.456477436234, -1.97571486583, 1.0, -0.21180412765]
      - [-0.254737315732, -8.74259656801, 1.0, -0.170286996986]
      - [-0.393712467488, -7.4994942822, 1.0, -0.222598488559]
      - [-0.31517616861, -8.65747037492, 1.0, -0.230080245803]
      - [-0.397931552079, -7.47813326428, 1.0, -0.22137018396]
      - [-0.538087858908, -4.95028150399, 1.0, -0.224825381294]
      - [-0.234810050311, -1.93919062578, 1.0, -0.193592894326]
      - [-0.326493453999, -3.40935684448, 1.0, -0.221520964829]
      - [-0.433759478056, -5.92711937199, 1.0, -0.183229553971]
      - [-0.485590481585, -7.8469493223, 1.0, -0.211570862687]
      - [-0.33131017141, -15.9007629393, 1.0, -0.196415553133]
      - [-0.426862304515, -9.46598165169, 1.0, -0.227161584038]
      - [-0.288525911317, -4.01513453162, 1.0, -0.208478164922]
      - [-0.30424060453, -10.4786912391, 1.0, -0.191938296796]
      - [-0.258889945172, -7.68516690352, 1.0, -0.183904667186]
      - [-0.396382131314, -6.31194292895, 1.0, -0.227798610779]
      - [-0.478971002801, -6.1307083232, 1.0, -0.222196241483]
      - [-0.409353277931, -2.74817063768, 1.0, -0.211561297456]
      - [-0.30381431306, -18.4182727757, 1.0, -0.207374326914]
      - [-0.521718920857, -15.034910925, 1.0, -0.240411842475]
      - [-0.340530902024, -18.0460197547, 1.0, -0.199286973794]
      - [-0.234717872426, -9.88190052392, 1.0, -0.184622745452]
      - [-0.294317905716, -8.79360208159, 1.0, -0.209106894262]
      - [-0.27738462551, -8.53000393647, 1.0, -0.184495510942]
      - [-0.281425458471, -5.4489791028, 1.0, -0.198614348093]
      - [-0.289393072169, -14.7450835162, 1.0, -0.191132133354]
      - [-0.303844056747, -14.1808273526, 1.0, -0.206315399119]
      - [-0.380786878154, -10.6282769969, 1.0, -0.224975747746]
      - [-0.362990672508, -10.8955481358, 1.0, -0.213957069225]
      - [-0.357690955273, -12.4285228624, 1.0, -0.214993633406]
      - [-0.490868662578, -10.1442360512, 1.0, -0.222848037151]
      - [-0.475347243209, -13.2766857402, 1.0, -0.219551734918]
      - [-0.350433926728, -15.0516078221, 1.0, -0.213986724885]
      - [-0.290290369095, -5.8923536123, 1.0, -0.199865644751]
      - [-0.303539199669, -12.390053913, 1.0, -0.175734938971]
      - [-0.277260811991, -11.0649542169, 1.0, -0.203110807954]
      - [-0.356033237703, -0.851481987895, 1.0, -0.2197206674]
      - [-0.40053434086, -14.2530306439, 1.0, -0.178986774054]
      - [-0.38212796271, -7.71832838725, 1.0, -0.196712744298]
      - [-0.314512216705, -13.7803263199, 1.0, -0.169808893484]
      - [-0.351821967192, -4.15245877938, 1.0, -0.219987318821]
      - [-0.375531727701, -12.4478663287, 1.0, -0.220593210881]
      - [-0.41717511682, -7.3730136182, 1.0, -0.230206973847]
      - [-0.301680166458, -6.7309608912, 1.0, -0.218214100739]
      - [-0.418165727397, -10.1631707321, 1.0, -0.222543851264]
      - [-0.408904929183, -11.9952171512, 1.0, -0.191611892141]
      - [-0.523794611856, -16.7604549482, 1.0, -0.239283164865]
      - [-0.276252302346, -7.00606208642, 1.0, -0.204236537968]
      - [-0.33160608614, -14.7200620934, 1.0, -0.192475214863]
      - [-0.39100089645, -7.05102352145, 1.0, -0.192411728273]
      - [-0.336950473507, -15.3103158896, 1.0, -0.228214257384]
      - [-0.346816212602, -9.14060498591, 1.0, -0.226536805386]
      - [-0.503148353836, -9.4984192309, 1.0, -0.235097266852]
      - [-0.374865912635, -7.98453916633, 1.0, -0.211388468282]
      - [-0.349224500365, -5.64574583809, 1.0, -0.244001634546]
      - [-0.399374400793, -7.04253342565, 1.0, -0.185547629427]
      - [-0.454930488032, -1.5142673691, 1.0, -0.237630604897]
      - [-0.33143518593, -3.05107940243, 1.0, -0.189883327413]
      - [-0.450533377554, -15.317936623, 1.0, -0.212743239306]
      - [-0.383399143655, -4.79965237991, 1.0, -0.219104591545]
      - [-0.303755163841, -9.43065909839, 1.0, -0.240188101621]
      - [-0.341284868078, -15.4289457754, 1.0, -0.21654622832]
      - [-0.316259989185, -6.15893435554, 1.0, -0.180062371175]
      - [-0.353754899726, -4.27639491647, 1.0, -0.212551500142]
      - [-0.417137488783, -13.6844996558, 1.0, -0.213016036361]
      - [-0.379741096001, -13.3765282444, 1.0, -0.188355845018]
      - [-0.426961198789, -8.60228211146, 1.0, -0.229617223608]
      - [-0.399039905054, -8.28361773173, 1.0, -0.180280293868]
      - [-0.411893819122, -9.30577435318, 1.0, -0.183122554254]
      - [-0.394363324093, -9.260400524, 1.0, -0.196462901133]
      - [-0.325007772885, -3.36953043251, 1.0, -0.177321365366]
      - [-0.52930791127, -7.22893071864, 1.0, -0.226596695983]
      - [-0.249712815904, -11.0837976715, 1.0, -0.190381213447]
      - [-0.396602990845, -8.1868357446, 1.0, -0.1974304574]
      - [-0.259157541062, -16.2658818993, 1.0, -0.202675956225]
      - [-0.370499931634, -16.9903458913, 1.0, -0.207137732996]
      - [-0.442847685466, -3.75485810166, 1.0, -0.211661574809]
      - [-0.28629062629, -13.7465024252, 1.0, -0.193250026842]
      - [-0.317722652384, -11.866299561, 1.0, -0.19025143236]
      - [-0.44216618619, -3.49568225258, 1.0, -0.208727411279]
      - [-0.320792472226, -9.93686380449, 1.0, -0.201771438599]
      - [-0.389107674332, -16.9188951082, 1.0, -0.213255008794]
      - [-0.349398824851, -13.9530278511, 1.0, -0.225600298344]
      - [-0.261577265451, -10.8333120207, 1.0, -0.182472578951]
      - [-0.405542119797, -17.4842114951, 1.0, -0.222488050431]
      - [-0.427101308111, -13.4396932689, 1.0, -0.204634728605]
      - [-0.301531150032, -1.75636172735, 1.0, -0.184505413188]
      - [-0.338703109834, -4.2532067408, 1.0, -0.229690741795]
      - [-0.394004766508, -8.78470034152, 1.0, -0.227647743333]
      - [-0.315804243531, -0.865850894899, 1.0, -0.179995640312]
      - [-0.380856551072, -11.2235923964, 1.0, -0.230322074819]
      - [-0.404203963969, -10.0937617606, 1.0, -0.180473757829]
      - [-0.341003424235, -4.65041206128, 1.0, -0.207839359469]
      - [-0.307245023562, -8.8935336565, 1.0, -0.197089978454]
      - [-0.385840607145, -8.24934118263, 1.0, -0.217846459373]
      - [-0.370097210039, -16.8428240846, 1.0, -0.224619258304]
      - [-0.444736827342, -7.05398806929, 1.0, -0.232627191044]
      - [-0.395859941652, -3.86858528278, 1.0, -0.208285000977]
      - [-0.427904374096, -11.0739690398, 1.0, -0.203848867427]
      - [-0.466081813392, -3.2289449694, 1.0, -0.228396258269]
      - [-0.299635593191, -7.48596103403, 1.0, -0.231818737782]
      - [-0.382694496523, -15.6909184515, 1.0, -0.221899424873]
      - [-0.494297821907, -13.2403545097, 1.0, -0.219276453694]
      - [-0.332378419925, -10.3904498361, 1.0, -0.228318115669]
      - [-0.33029243228, -4.23636048193, 1.0, -0.215032887532]
      - [-0.531791524063, -7.57652737158, 1.0, -0.236586892057]
      - [-0.482756123439, -7.42935763672, 1.0, -0.22731409522]
      - [-0.346298239554, -14.0452009245, 1.0, -0.219394831055]
      - [-0.284225730679, -10.6821807014, 1.0, -0.176452423252]
      - [-0.332381274362, -15.0900441917, 1.0, -0.199516334099]
      - [-0.285728471801, -5.27929948684, 1.0, -0.17810884322]
      - [-0.315943598829, -7.18813055308, 1.0, -0.179193639697]
      - [-0.36588902586, -12.2394920647, 1.0, -0.199730750814]
      - [-0.456624620056, -17.5203547436, 1.0, -0.215641490183]
      - [-0.456066279194, -13.7773328569, 1.0, -0.214499217586]
      - [-0.378800475263, -5.04700953595, 1.0, -0.231624017845]
      - [-0.405795186769, -8.00043093633, 1.0, -0.218918881496]
      - [-0.358361910061, -8.57190936323, 1.0, -0.233836700766]
      - [-0.252576955738, -14.8368052241, 1.0, -0.202011908019]
      - [-0.430007978939, -7.69099654755, 1.0, -0.216165238429]
      - [-0.404151271823, -10.393557822, 1.0, -0.220521214085]
      - [-0.468773319999, -7.67478945006, 1.0, -0.242419718289]
      - [-0.266883290037, -9.05865942655, 1.0, -0.214955004159]
      - [-0.405279914773, -6.8262190811, 1.0, -0.233511841345]
      - [-0.299549678786, -4.74698467624, 1.0, -0.182856305628]
      - [-0.297643374573, -8.90864736138, 1.0, -0.199875493934]
      - [-0.434519126811, -10.2634777665, 1.0, -0.208145818232]
      - [-0.282578584619, -7.57604242344, 1.0, -0.175368529902]
      - [-0.342541669417, -7.2931336812, 1.0, -0.196317313854]
      - [-0.440259647679, -7.8656347202, 1.0, -0.232790543965]
      - [-0.505592078055, -6.30318180533, 1.0, -0.245015331338]
      - [-0.386483928833, -8.23912704966, 1.0, -0.23514317675]
      - [-0.390622830947, -5.01885334299, 1.0, -0.245687652232]
      - [-0.529253325806, -19.5189549656, 1.0, -0.238242938589]
      - [-0.290573014315, -11.4011695003, 1.0, -0.203071025383]
      - [-0.412254139251, -9.59629399779, 1.0, -0.222937281126]
      - [-0.302780533204, -3.37935483071, 1.0, -0.190441272312]
      - [-0.459359414708, -4.2336600801, 1.0, -0.20310231591]
      - [-0.419194342656, -14.583740695, 1.0, -0.210199264056]
      - [-0.359355670923, -13.4070059915, 1.0, -0.194039020761]
      - [-0.405719284485, -11.9022709578, 1.0, -0.186606733639]
      - [-0.273146142029, -10.0896748381, 1.0, -0.184992276224]
      - [-0.315409998557, -9.30673200882, 1.0, -0.199926420245]
      - [-0.336042367098, -5.51103531349, 1.0, -0.226226268868]
      - [-0.467089723423, -3.04676301865, 1.0, -0.217207804542]
      - [-0.306018621996, -3.99558140421, 1.0, -0.180334471584]
      - [-0.481075830343, -16.6297049285, 1.0, -0.239356696254]
      - [-0.409960340649, -14.4896702056, 1.0, -0.196670525679]
      - [-0.34771174528, -13.7620728253, 1.0, -0.191245935269]
      - [-0.362827816841, -8.24407856597, 1.0, -0.206727796215]
      - [-0.498759476944, -3.4969099978, 1.0, -0.218480008921]
      - [-0.485214797487, -7.83297344342, 1.0, -0.226593284165]
      - [-0.345928385182, -13.6287512322, 1.0, -0.201006430649]
      - [-0.486190641853, -15.9909138146, 1.0, -0.228044929778]
      - [-0.328347716766, -4.31573755326, 1.0, -0.189519708826]
      - [-0.448979668513, -10.6941507906, 1.0, -0.198581316098]
      - [-0.302790287416, -6.08942241829, 1.0, -0.197722997511]
      - [-0.293411790412, -9.19555649812, 1.0, -0.188365952711]
      - [-0.405928389476, -10.6119761628, 1.0, -0.179520558912]
      - [-0.40758251634, -9.40305067545, 1.0, -0.178015116363]
      - [-0.321238601295, -6.47143049567, 1.0, -0.18332755262]
      - [-0.467167290132, -10.9926870985, 1.0, -0.221167205262]
      - [-0.281840274882, -13.9123301829, 1.0, -0.203670714519]
      - [-0.375019435476, -11.7614920702, 1.0, -0.236613664121]
      - [-0.232272895827, -13.7517986804, 1.0, -0.191789937741]
      - [-0.335397022966, -2.1513958533, 1.0, -0.186375555706]
      - [-0.400623897284, -1.06209951701, 1.0, -0.219239964853]
      - [-0.426949339658, -11.9013118635, 1.0, -0.214611694232]
      - [-0.377971278551, -3.53058220207, 1.0, -0.178696487831]
      - [-0.468782493948, -2.22370719653, 1.0, -0.215152056605]
      - [-0.325705075553, -14.5250225214, 1.0, -0.229084900724]
      - [-0.505077504588, -15.3229405334, 1.0, -0.227103735516]
      - [-0.346201663723, -10.0468880081, 1.0, -0.18518056133]
      - [-0.349108608809, -9.73373463209, 1.0, -0.198311761484]
      - [-0.388606645761, -10.0015964973, 1.0, -0.194992332348]
      - [-0.330722356861, -8.24297420867, 1.0, -0.17257906848]
      - [-0.304423163576, -8.30248556647, 1.0, -0.198651632957]
      - [-0.29055270971, -3.98488716361, 1.0, -0.221618166821]
      - [-0.424555814657, -13.9021299479, 1.0, -0.239092403912]
      - [-0.367488073421, -8.28234790197, 1.0, -0.214515435432]
      - [-0.430734399909, -3.58506961875, 1.0, -0.184707222]
      - [-0.423591248233, -13.4608220945, 1.0, -0.209349390561]
      - [-0.449683309615, -4.12035161795, 1.0, -0.211573504956]
      - [-0.304937995505, -13.6658894644, 1.0, -0.181369539528]
      - [-0.488974765745, -8.20908599284, 1.0, -0.215971339755]
      - [-0.335474481417, -3.51855995798, 1.0, -0.22676153356]
      - [-0.260135036227, -5.5365460348, 1.0, -0.201303996736]
      - [-0.281230485984, -17.1233060209, 1.0, -0.222018980729]
      - [-0.410152180429, -11.8387547164, 1.0, -0.215327813993]
      - [-0.281162862781, -15.4001417254, 1.0, -0.20485829991]
      - [-0.419773896098, -15.3865409477, 1.0, -0.236550288006]
      - [-0.393696921156, -13.0108404675, 1.0, -0.207827647237]
      - [-0.337491782575, -4.73777628281, 1.0, -0.186825042865]
      - [-0.422668310542, -13.5479115283, 1.0, -0.198862400218]
      - [-0.337351295075, -12.5060616481, 1.0, -0.180235601299]
      - [-0.312424176883, -11.206537601, 1.0, -0.175147595964]
      - [-0.338422009026, -8.74311231985, 1.0, -0.219622078936]
      - [-0.520259184318, -8.94986865996, 1.0, -0.225834231614]
      - [-0.370024473288, -9.53243170951, 1.0, -0.196285414336]
      - [-0.327876455983, -2.32710686639, 1.0, -0.214606746978]
      - [-0.417602059298, -10.5565614431, 1.0, -0.22851261861]
      - [-0.355475387292, -5.27983804682, 1.0, -0.187079904673]
      - [-0.3574766406, -14.0054153767, 1.0, -0.188176766643]
      - [-0.405114431913, -9.25633969212, 1.0, -0.231199880536]
      - [-0.330581563616, -10.3218874638, 1.0, -0.210140006313]
      - [-0.389518339055, -9.3807405205, 1.0, -0.182836048619]
      - [-0.394313147895, -9.66326389079, 1.0, -0.220023754654]
      - [-0.352746596084, -1.40985456138, 1.0, -0.183788396519]
      - [-0.285532337114, -5.23677117222, 1.0, -0.177678703563]
      - [-0.437645950295, -8.22465187197, 1.0, -0.233230868826]
      - [-0.416228461275, -1.16865695443, 1.0, -0.202065291731]
      - [-0.294942481718, -3.78408473816, 1.0, -0.193787626805]
      - [-0.369954825572, -4.68910789002, 1.0, -0.185590893615]
      - [-0.331238001825, -14.9793554612, 1.0, -0.196323297299]
      - [-0.373622967792, -11.1368087824, 1.0, -0.203551208496]
      - [-0.315930257481, -10.1554247327, 1.0, -0.177872411093]
      - [-0.371659303083, -7.99323742682, 1.0, -0.221621897901]
      - [-0.313420401076, -4.95810983368, 1.0, -0.239293179368]
      - [-0.422406566459, -11.8186644846, 1.0, -0.194968043885]
      - [-0.345507015563, -11.7065859276, 1.0, -0.221151411697]
      - [-0.403042630293, -0.986499336202, 1.0, -0.188853557391]
      - [-0.312052052906, -4.89035838397, 1.0, -0.182109392961]
      - [-0.439481781995, -14.556154153, 1.0, -0.225047981616]
      - [-0.374176230215, -12.8946315215, 1.0, -0.183905377205]
      - [-0.2856117424, -10.9898055101, 1.0, -0.208520516772]
      - [-0.464618250425, -12.8382155076, 1.0, -0.226521420872]
      - [-0.352427374982, -11.6314853818, 1.0, -0.166243798989]
      - [-0.249290101527, -11.5308578747, 1.0, -0.175642105828]
      - [-0.411581120714, -8.29506177522, 1.0, -0.20589661375]
      - [-0.392647564967, -2.78988324791, 1.0, -0.176378057855]
      - [-0.474143191125, -9.34411518381, 1.0, -0.208560860238]
      - [-0.312486233494, -2.04810844914, 1.0, -0.170604425055]
      - [-0.250048857124, -6.70058836406, 1.0, -0.18694496792]
      - [-0.434890832911, -9.43460096889, 1.0, -0.227323305326]
      - [-0.376040941464, -4.54676764234, 1.0, -0.181602298059]
      - [-0.52793327007, -7.47421426808, 1.0, -0.242512640218]
      - [-0.383912973232, -9.68040783075, 1.0, -0.188831805643]
      - [-0.310187209621, -4.16664730333, 1.0, -0.224511406807]
      - [-0.409670911388, -3.48757618317, 1.0, -0.189706264363]
      - [-0.285776427703, -10.169851077, 1.0, -0.19688921563]
      - [-0.453935700837, -18.2625825074, 1.0, -0.237175864434]
      - [-0.460884332095, -13.360787819, 1.0, -0.218127072344]
      - [-0.562885790158, -13.4763121347, 1.0, -0.238010643092]
      - [-0.510980506415, -11.9178511669, 1.0, -0.235986109451]
      - [-0.348031708804, -1.45062432376, 1.0, -0.184542142067]
      - [-0.344541045975, -11.1497090808, 1.0, -0.211138721188]
      - [-0.275023712284, -1.99902524014, 1.0, -0.171343886474]
      - [-0.262168930963, -12.4881500279, 1.0, -0.179778021803]
      - [-0.312245200475, -7.98599017365, 1.0, -0.185160867091]
      - [-0.437196076985, -17.0756619107, 1.0, -0.22057686996]
      - [-0.324202827677, -3.6558055963, 1.0, -0.177001461426]
      - [-0.436363999625, -14.6948314519, 1.0, -0.209346310629]
      - [-0.331438813382, -2.49364352846, 1.0, -0.216044021984]
      - [-0.297064143371, -4.14455966842, 1.0, -0.232038483895]
      - [-0.414154477052, -8.5402794491, 1.0, -0.224980075206]
      - [-0.330315748805, -8.26605885275, 1.0, -0.186550610237]
      - [-0.339980923766, -13.7287184429, 1.0, -0.21015616325]
      - [-0.455918983081, -3.47664135735, 1.0, -0.2470558803]
      - [-0.382588443659, -2.53134930939, 1.0, -0.200196923267]
      - [-0.361228124899, -12.4482880446, 1.0, -0.179306417779]
      - [-0.460424863723, -6.18512335924, 1.0, -0.19006430673]
      - [-0.337256771352, -10.6323723401, 1.0, -0.206561594273]
      - [-0.30348464667, -16.5230442992, 1.0, -0.188263556587]
      - [-0.244465918798, -15.8099407717, 1.0, -0.178906105518]
      - [-0.39610777804, -7.34062131142, 1.0, -0.194979290832]
      - [-0.258478659628, -16.0019983599, 1.0, -0.213514007939]
      - [-0.377394851992, -6.50888090806, 1.0, -0.223629292801]
      - [-0.291054386486, -4.66984012876, 1.0, -0.182175745194]
      - [-0.518420912555, -2.89472225818, 1.0, -0.226898835229]
      - [-0.453850695769, -4.35381711522, 1.0, -0.203678664906]
      - [-0.358752869017, -11.3935755887, 1.0, -0.211238585692]
      - [-0.425373416319, -10.0064656536, 1.0, -0.189712362477]
      - [-0.44264868689, -9.53197038683, 1.0, -0.229452129608]
      - [-0.266940918892, -5.80742734287, 1.0, -0.174186105341]
      - [-0.417134058483, -7.22884711917, 1.0, -0.19328300281]
      - [-0.36832784791, -17.4677877131, 1.0, -0.233032086748]
      - [-0.389329781495, -9.16141084724, 1.0, -0.233728860903]
      - [-0.466515868638, -4.78623853603, 1.0, -0.210756235165]
      - [-0.256828335599, -11.7880153504, 1.0, -0.19625244328]
      - [-0.495493211369, -4.44371958993, 1.0, -0.222332965428]
      - [-0.312764679991, -6.12022017692, 1.0, -0.211212865037]
      - [-0.470931634073, -7.0352230858, 1.0, -0.203050300323]
      - [-0.324325368823, -17.7664247596, 1.0, -0.235112687558]
      - [-0.488283572946, -11.435708124, 1.0, -0.23616989404]
      - [-0.296479280969, -9.50304690457, 1.0, -0.20101754399]
      - [-0.389670666706, -11.5405268947, 1.0, -0.185115651796]
      - [-0.447701766826, -19.3374778693, 1.0, -0.232177900292]
      - [-0.257989868895, -10.0337949044, 1.0, -0.194384312553]
      - [-0.368510216498, -7.22086860296, 1.0, -0.199744994993]
      - [-0.34234382445, -18.755039662, 1.0, -0.236662344734]
      - [-0.251142168497, -10.039911533, 1.0, -0.191606239178]
      - [-0.396157409218, -13.3675581563, 1.0, -0.179597622077]
      - [-0.304104505747, -6.50239771177, 1.0, -0.221482623861]
      - [-0.396647538501, -13.9263513384, 1.0, -0.184851321075]
      - [-0.392163074497, -9.30948508238, 1.0, -0.232284818464]
      - [-0.370905090739, -10.663816523, 1.0, -0.218742102087]
      - [-0.328511780238, -13.9744511791, 1.0, -0.175411319077]
      - [-0.228909692049, -6.77711793285, 1.0, -0.188948635189]
      - [-0.275411261483, -16.1242321577, 1.0, -0.213219930782]
      - [-0.319965096785, -10.0926851363, 1.0, -0.238764772201]
      - [-0.335474425178, -15.4395021056, 1.0, -0.185006490486]
      - [-0.263459972088, -12.201132359, 1.0, -0.185608152848]
      - [-0.44378764697, -8.08978213762, 1.0, -0.2079403237]
      - [-0.301715631453, -13.0259040857, 1.0, -0.226073861813]
      - [-0.484769587349, -14.1872148119, 1.0, -0.223565828239]
      - [-0.257942434247, -15.0639961542, 1.0, -0.187604368511]
      - [-0.319168286721, -1.37174254223, 1.0, -0.199863495558]
      - [-0.340126510722, -10.8762610998, 1.0, -0.233245759804]
      - [-0.347203028484, -7.12585946482, 1.0, -0.183689221931]
      - [-0.347101963774, -12.236940123, 1.0, -0.189433360119]
      - [-0.367571664884, -5.60701813261, 1.0, -0.180526117045]
      - [-0.395623264374, -16.2723689073, 1.0, -0.230595200793]
      - [-0.317667932586, -2.41277706267, 1.0, -0.183091326926]
      - [-0.505280993181, -10.138879591, 1.0, -0.216973354052]
      - [-0.226882681897, -10.1310587089, 1.0, -0.178072197178]
      - [-0.31385811429, -5.55691269222, 1.0, -0.233103517025]
      - [-0.257911186569, -3.05084305971, 1.0, -0.179242828755]
      - [-0.367067232642, -13.4207838088, 1.0, -0.175683320545]
      - [-0.44335888251, -12.2399042822, 1.0, -0.237809807275]
      - [-0.373830528582, -12.3081869207, 1.0, -0.18410382161]
      - [-0.338660343155, -9.85061367176, 1.0, -0.187936921182]
      - [-0.456277326915, -5.74947766774, 1.0, -0.196553513395]
      - [-0.380492628983, -13.7442211158, 1.0, -0.230786440546]
      - [-0.294753272839, -0.805130383367, 1.0, -0.2188664507]
      - [-0.23969431765, -6.29831783803, 1.0, -0.184088683479]
      - [-0.283946107693, -10.3792375348, 1.0, -0.18663240699]
      - [-0.375738329467, -13.7992752965, 1.0, -0.19466252452]
      - [-0.321657917335, -4.47522788924, 1.0, -0.19644438677]
      - [-0.389258591134, -8.82014864907, 1.0, -0.221975472514]
      - [-0.319445254808, -12.8713906515, 1.0, -0.206630409872]
      - [-0.406305565723, -6.58921891047, 1.0, -0.223070918095]
      - [-0.557914320601, -14.026009361, 1.0, -0.225144254382]
      - [-0.270218406366, -4.05255894514, 1.0, -0.20266077507]
      - [-0.348202389453, -10.8190851013, 1.0, -0.197379937258]
      - [-0.269956831429, -8.88275671595, 1.0, -0.192005262857]
      - [-0.337377318841, -12.1461563011, 1.0, -0.180280637858]
      - [-0.313356606921, -15.9902297962, 1.0, -0.189664229234]
      - [-0.41480070158, -11.4466280415, 1.0, -0.199313217427]
      - [-0.315195446939, -16.4018187676, 1.0, -0.19767856086]
      - [-0.276443813485, -15.9050976191, 1.0, -0.202126871241]
      - [-0.441039321752, -6.47813115616, 1.0, -0.197773657061]
      - [-0.428433942477, -4.62937852299, 1.0, -0.20806239253]
      - [-0.321937319164, -7.28693326838, 1.0, -0.198711531958]
      - [-0.355141296989, -4.49314293767, 1.0, -0.187796928341]
      - [-0.328169424905, -8.94176197352, 1.0, -0.205516385289]
      - [-0.521596491479, -11.226119035, 1.0, -0.228966147729]
      - [-0.262220921798, -1.88031936601, 1.0, -0.186903704057]
      - [-0.406944679378, -2.24992268416, 1.0, -0.196483821056]
      - [-0.413530147008, -17.3537324311, 1.0, -0.215613831459]
      - [-0.340636606613, -10.54134813, 1.0, -0.231169813173]
      - [-0.402566106803, -10.8981193122, 1.0, -0.219712523541]
      - [-0.331881253391, -14.6164199337, 1.0, -0.233956821008]
      - [-0.307468790066, -8.32349530415, 1.0, -0.187360238284]
      - [-0.274886342469, -9.27890131119, 1.0, -0.207953141703]
      - [-0.290320762802, -4.69182231226, 1.0, -0.195278965683]
      - [-0.332508735121, -15.6373676944, 1.0, -0.219215711876]
      - [-0.347777467914, -4.35778699571, 1.0, -0.195204579251]
      - [-0.435600725827, -15.0623176742, 1.0, -0.197668651312]
      - [-0.315368205223, -8.38113252644, 1.0, -0.20067019878]
      - [-0.328839095263, -12.8989700112, 1.0, -0.184642249241]
      - [-0.426239037899, -5.71422419793, 1.0, -0.208186145805]
      - [-0.263158688151, -2.86583541897, 1.0, -0.197172106331]
      - [-0.47718378895, -6.77487442859, 1.0, -0.219183505732]
      - [-0.297176408696, -16.7341548675, 1.0, -0.228464457752]
      - [-0.420113859318, -6.01294556717, 1.0, -0.188697492771]
      - [-0.288246278079, -2.50379794637, 1.0, -0.178056100735]
      - [-0.404161154133, -6.16682220005, 1.0, -0.182573368941]
      - [-0.266345293073, -5.93740096192, 1.0, -0.206678770907]
      - [-0.377326246163, -11.597586962, 1.0, -0.199140770063]
      - [-0.30237176124, -8.69751586191, 1.0, -0.214374397321]
      - [-0.422257211811, -15.3200265607, 1.0, -0.206255263075]
      - [-0.365154977464, -9.24075463343, 1.0, -0.238906666904]
      - [-0.363999683503, -0.549558693135, 1.0, -0.18082818442]
      - [-0.381112966596, -6.32379710996, 1.0, -0.19412818318]
      - [-0.311334780537, -8.02318020585, 1.0, -0.177229938404]
      - [-0.281489228737, -6.8742451719, 1.0, -0.190663228398]
      - [-0.299979378673, -15.9388726451, 1.0, -0.2046883122]
      - [-0.348524655311, -10.4228566973, 1.0, -0.177173248606]
      - [-0.426728369008, -12.5615263193, 1.0, -0.230252834414]
      - [-0.337517697672, -11.6963089249, 1.0, -0.227520490525]
      - [-0.226631257854, -11.8944642513, 1.0, -0.178501026672]
      - [-0.389938229122, -15.0185626695, 1.0, -0.227568066711]
      - [-0.431649523964, -8.5334533086, 1.0, -0.22514972247]
      - [-0.42458287667, -11.0522492046, 1.0, -0.184929137899]
      - [-0.326548176591, -6.07051981132, 1.0, -0.190956804964]
      - [-0.27529663618, -2.86020041035, 1.0, -0.174730331849]
      - [-0.497322394728, -10.9665505072, 1.0, -0.224291633966]
      - [-0.340021501507, -11.6567894461, 1.0, -0.197796950109]
      - [-0.347464199775, -12.7223121347, 1.0, -0.19289403936]
      - [-0.351370456217, -17.7537295907, 1.0, -0.211892172652]
      - [-0.278403470295, -10.7647900744, 1.0, -0.172294813991]
      - [-0.322412282445, -11.7442150264, 1.0, -0.194047819444]
      - [-0.393104338077, -11.7607328263, 1.0, -0.228147146639]
      - [-0.491599282401, -16.1521657574, 1.0, -0.21622826779]
      - [-0.393958935921, -9.06493052955, 1.0, -0.171974189441]
      - [-0.25931140624, -8.32987071625, 1.0, -0.208072301288]
      - [-0.383333994142, -13.1672932904, 1.0, -0.187613128938]
      - [-0.301959665317, -6.16452004974, 1.0, -0.183598282468]
      - [-0.421633520678, -1.03410189817, 1.0, -0.228227956498]
      - [-0.359622318867, -18.3783401566, 1.0, -0.221259620389]
      - [-0.417166492925, -14.7433095636, 1.0, -0.201377425936]
      - [-0.298156746251, -13.4593263111, 1.0, -0.212128427939]
      - [-0.343302531465, -15.5191937948, 1.0, -0.212009983951]
      - [-0.317196348668, -8.76381206273, 1.0, -0.195426756133]
      - [-0.435523855003, -2.21604114696, 1.0, -0.225196629156]
      - [-0.303760522296, -14.2029507518, 1.0, -0.243776832247]
      - [-0.316345511044, -10.3780708611, 1.0, -0.176653822373]
      - [-0.406511397439, -15.8516557624, 1.0, -0.228596759851]
      - [-0.429087592759, -3.79654055814, 1.0, -0.239059954343]
      - [-0.413877325076, -9.1577838105, 1.0, -0.183696747444]
      - [-0.29242764906, -4.64538385183, 1.0, -0.196782166312]
      - [-0.362064256918, -4.94371170523, 1.0, -0.217009755554]
      - [-0.347721906986, -14.7636731786, 1.0, -0.246335848794]
      - [-0.32531527232, -5.62784060797, 1.0, -0.19326549382]
      - [-0.329251586479, -5.86994388104, 1.0, -0.220259531349]
      - [-0.376704834204, -10.0920682232, 1.0, -0.207465003627]
      - [-0.314438769563, -9.31404965916, 1.0, -0.219123739181]
      - [-0.460041525959, -3.80102544998, 1.0, -0.201448663587]
      - [-0.349429620926, -18.9066858589, 1.0, -0.214372035297]
      - [-0.383210616589, -19.1632181367, 1.0, -0.215880861935]
      - [-0.303976865259, -3.20462354486, 1.0, -0.185939894382]
      - [-0.412389542232, -14.7560724624, 1.0, -0.193887618028]
      - [-0.39511026482, -16.6161729214, 1.0, -0.232305709553]
      - [-0.333697591716, -8.40178774283, 1.0, -0.184145580223]
      - [-0.363372630935, -7.01752014177, 1.0, -0.199719612782]
      - [-0.415379512693, -8.30673868373, 1.0, -0.175132341097]
      - [-0.499640036507, -12.7984220155, 1.0, -0.232431756022]
      - [-0.39770661246, -3.73883414234, 1.0, -0.210842545657]
      - [-0.265839904848, -5.21151947576, 1.0, -0.178569235817]
      - [-0.389456261301, -5.72190026642, 1.0, -0.188313224205]
      - [-0.378860367285, -11.8720766676, 1.0, -0.170747761167]
      - [-0.363372477328, -14.2807420085, 1.0, -0.178567138742]
      - [-0.412041622906, -1.66747300257, 1.0, -0.235868971839]
      - [-0.350986971724, -15.1184149513, 1.0, -0.207760984306]
      - [-0.294899218976, -4.80772233263, 1.0, -0.188873091523]
      - [-0.316179993463, -14.8080959093, 1.0, -0.23607308633]
      - [-0.388403702731, -14.623140998, 1.0, -0.195328905719]
      - [-0.278646716447, -9.04363004783, 1.0, -0.198526882817]
      - [-0.445238059633, -21.1573710078, 1.0, -0.235341143613]
      - [-0.403134877455, -4.69591955085, 1.0, -0.179250156667]
      - [-0.345525947633, -12.6043100655, 1.0, -0.176039496823]
      - [-0.339143428671, -8.27163355176, 1.0, -0.17897134846]
      - [-0.389996326792, -13.5703939594, 1.0, -0.21459566378]
      - [-0.412206723283, -14.3690039455, 1.0, -0.178230011352]
      - [-0.504761079995, -14.5929386915, 1.0, -0.230561197606]
      - [-0.485506632494, -7.4186826581, 1.0, -0.227427711848]
      - [-0.306131591993, -19.1737693155, 1.0, -0.246150960796]
      - [-0.339239358375, -17.2533976635, 1.0, -0.230700211811]
      - [-0.450637946937, -16.3856302131, 1.0, -0.206491984826]
      - [-0.521744369091, -6.59355972098, 1.0, -0.213808852494]
      - [-0.425670614745, -1.71244553402, 1.0, -0.195357516187]
      - [-0.36766315347, -4.21457144495, 1.0, -0.18316961133]
      - [-0.341711354517, -11.0365198305, 1.0, -0.219884500457]
      - [-0.342874394554, -8.82283584362, 1.0, -0.205205622659]
      - [-0.335190068472, -5.30084936283, 1.0, -0.239808177891]
      - [-0.532550127212, -10.2216786957, 1.0, -0.230555227578]
      - [-0.438053122129, -13.8964623973, 1.0, -0.201295222988]
      - [-0.398551128756, -5.3989976971, 1.0, -0.229702747206]
      - [-0.382811451216, -6.7602001913, 1.0, -0.192021063463]
      - [-0.384510237853, -4.89265824792, 1.0, -0.228375587465]
      - [-0.441322724322, -6.41874042587, 1.0, -0.236487879283]
      - [-0.417598927503, -6.0446972733, 1.0, -0.204262758254]
      - [-0.421047610982, -5.34792664342, 1.0, -0.216054402203]
      - [-0.438628629811, -6.12307400409, 1.0, -0.207025896695]
      - [-0.362472758146, -13.2513676395, 1.0, -0.208435651595]
      - [-0.343725217935, -15.3078986359, 1.0, -0.193302521087]
      - [-0.378717329545, -14.0614846841, 1.0, -0.212207907809]
      - [-0.38898274419, -2.66309123928, 1.0, -0.235757582357]
      - [-0.271933326271, -10.9350420465, 1.0, -0.220235161886]
      - [-0.349520789566, -13.9666371159, 1.0, -0.211607397705]
      - [-0.296015605774, -3.84068890076, 1.0, -0.199417151297]
      - [-0.285620834839, -9.3226735568, 1.0, -0.167840005833]
      - [-0.347584730624, -7.2674490779, 1.0, -0.212401359939]
      - [-0.340806415666, -4.69922483489, 1.0, -0.239381268693]
      - [-0.381224645401, -9.08588260562, 1.0, -0.178435817183]
      - [-0.49910456384, -15.4125286858, 1.0, -0.233281891365]
      - [-0.438220255125, -13.0579598459, 1.0, -0.217541864944]
      - [-0.341538225245, -11.8966400459, 1.0, -0.229380009219]
      - [-0.338818616843, -10.9204077231, 1.0, -0.190327078066]
      - [-0.480261720966, -7.19932337193, 1.0, -0.225456846814]
      - [-0.4180925136, -12.6222616173, 1.0, -0.20348063925]
      - [-0.416471557509, -11.3940391132, 1.0, -0.19678094344]
      - [-0.363782170631, -18.4379132117, 1.0, -0.219251226788]
      - [-0.298678221232, -3.32388473671, 1.0, -0.222638124307]
      - [-0.40235974834, -12.1264033072, 1.0, -0.174191992252]
      - [-0.320559746804, -7.90568827666, 1.0, -0.216598978198]
      - [-0.401793862848, -3.11737829912, 1.0, -0.240713985873]
      - [-0.291415652832, -1.57234440114, 1.0, -0.195782516126]
      - [-0.399969104247, -6.40126044759, 1.0, -0.198318867051]
      - [-0.320279643169, -8.7878707468, 1.0, -0.222072809271]
      - [-0.47584675886, -14.2030324972, 1.0, -0.209822522384]
      - [-0.298659723654, -8.60464144857, 1.0, -0.209820898824]
      - [-0.421855209072, -14.9899075515, 1.0, -0.196158466899]
      - [-0.414641799613, -11.2757228404, 1.0, -0.220265855809]
      - [-0.404965142615, -3.47880568492, 1.0, -0.197314851733]
      - [-0.46668068575, -19.4859492068, 1.0, -0.217576373996]
      - [-0.341195566815, -11.4533359713, 1.0, -0.184324874537]
      - [-0.330505274598, -8.23416794928, 1.0, -0.214687328472]
      - [-0.327528028361, -14.3222317701, 1.0, -0.177870611096]
      - [-0.307570966264, -7.64181695235, 1.0, -0.207650599009]
      - [-0.321718142481, -6.33507085206, 1.0, -0.211603341264]
      - [-0.39990490903, -17.8757541296, 1.0, -0.230256834963]
      - [-0.555524115044, -18.3781696095, 1.0, -0.22935842329]
      - [-0.37531798906, -13.0601281704, 1.0, -0.2266976234]
      - [-0.389980756369, -9.27828551619, 1.0, -0.21469045354]
      - [-0.500469991308, -12.5673971076, 1.0, -0.220240812318]
      - [-0.405502407502, -8.91943211134, 1.0, -0.218103600998]
      - [-0.391393006304, -12.7379663469, 1.0, -0.178987096677]
      - [-0.256246107724, -1.90037728468, 1.0, -0.200276687236]
      - [-0.429762144376, -11.283528613, 1.0, -0.210726177423]
      - [-0.478912265053, -4.01686596384, 1.0, -0.2269561091]
      - [-0.360673441952, -15.7436160487, 1.0, -0.231426739771]
      - [-0.362962068125, -2.8473442026, 1.0, -0.184570787435]
      - [-0.256750927833, -2.70662162131, 1.0, -0.189004410811]
      - [-0.397176369778, -7.88015084396, 1.0, -0.239626419057]
      - [-0.387342301452, -5.61644643928, 1.0, -0.210958806218]
      - [-0.311748937368, -3.78463877468, 1.0, -0.222206822167]
      - [-0.30019917722, -6.28997200141, 1.0, -0.200493378664]
      - [-0.391286270925, -13.5572228974, 1.0, -0.219754054781]
      - [-0.387885213145, -6.68422364964, 1.0, -0.215134171194]
      - [-0.402088492761, -2.47858847574, 1.0, -0.179734481153]
      - [-0.289246216579, -7.39805598313, 1.0, -0.224107737328]
      - [-0.246917788667, -9.48737561935, 1.0, -0.192351676353]
      - [-0.327259347198, -11.7427405036, 1.0, -0.184141254776]
      - [-0.282275580317, -5.67522161739, 1.0, -0.181865580708]
      - [-0.375349614434, -3.33422907861, 1.0, -0.197681459405]
      - [-0.427351988065, -13.0272385795, 1.0, -0.192587764265]
      - [-0.247840425966, -7.37436098198, 1.0, -0.176222105333]
      - [-0.374720988939, -15.6861141584, 1.0, -0.235260506809]
      - [-0.238301543242, -9.53159637941, 1.0, -0.188567175161]
      - [-0.294811984931, -13.2444801528, 1.0, -0.171677544837]
      - [-0.30189500844, -11.0288119171, 1.0, -0.204678617698]
      - [-0.265225415515, -6.21291424001, 1.0, -0.187510593929]
      - [-0.336323384667, -9.22396348703, 1.0, -0.240799229598]
      - [-0.422662952699, -9.18774105639, 1.0, -0.241654124079]
      - [-0.297276571184, -11.1673236409, 1.0, -0.175346685789]
      - [-0.219797022284, -11.2683766724, 1.0, -0.177702712667]
      - [-0.412228364221, -4.5341544084, 1.0, -0.183262855072]
      - [-0.540835628349, -1.49123101251, 1.0, -0.226763039511]
      - [-0.423532309017, -8.60125989631, 1.0, -0.199474303718]
      - [-0.419608366576, -4.41335239776, 1.0, -0.188098403869]
      - [-0.406162780928, -3.20548855558, 1.0, -0.171550141661]
      - [-0.293657185117, -11.0379874846, 1.0, -0.173760989962]
      - [-0.450187047624, -13.9289556813, 1.0, -0.195672639767]
      - [-0.38674276943, -4.59338572946, 1.0, -0.190085319471]
      - [-0.506585573023, -15.9723075131, 1.0, -0.22587846731]
      - [-0.453209806964, -14.8657560315, 1.0, -0.239900883085]
      - [-0.344389014067, -8.51161932988, 1.0, -0.185315302889]
      - [-0.517437001691, -11.773840966, 1.0, -0.223959865736]
      - [-0.354982401811, -8.64885585124, 1.0, -0.205474548699]
      - [-0.415247438531, -11.1105357798, 1.0, -0.199641319698]
      - [-0.333608238012, -3.73332492258, 1.0, -0.202937230624]
      - [-0.388419608764, -14.0887066345, 1.0, -0.193085973702]
      - [-0.50219460079, -12.2847707881, 1.0, -0.223754280689]
      - [-0.436909289949, -16.5297737724, 1.0, -0.203528650682]
      - [-0.34777553947, -12.5132002744, 1.0, -0.226021663936]
      - [-0.40802379103, -8.80771396795, 1.0, -0.197049290419]
      - [-0.259662245362, -12.0339178362, 1.0, -0.179216993677]
      - [-0.28596160266, -14.045585348, 1.0, -0.217338664828]
      - [-0.321675988066, -3.95762881809, 1.0, -0.1915400711]
      - [-0.254670717494, -9.45478930315, 1.0, -0.179218707105]
      - [-0.358105609151, -11.6574825806, 1.0, -0.224867667539]
      - [-0.48101015337, -14.3113645672, 1.0, -0.210229392837]
      - [-0.29963605404, -4.72356187385, 1.0, -0.19040598585]
      - [-0.423085297475, -4.34064796608, 1.0, -0.180505696189]
      - [-0.259322346392, -6.74178202868, 1.0, -0.173796091554]
      - [-0.462670789416, -12.6687461598, 1.0, -0.209685446221]
      - [-0.235147164013, -14.1508060492, 1.0, -0.192263306709]
      - [-0.343165224877, -10.0600745792, 1.0, -0.199607885132]
      - [-0.435027891254, -17.697698124, 1.0, -0.224191240361]
      - [-0.513054186985, -6.23014902831, 1.0, -0.235156909608]
      - [-0.525398764354, -7.3330423513, 1.0, -0.229950725168]
      - [-0.332610504108, -6.02108633252, 1.0, -0.227212494646]
      - [-0.261804254874, -15.7832873289, 1.0, -0.20503456789]
      - [-0.402488271778, -7.51828057472, 1.0, -0.179879179058]
      - [-0.42838903739, -1.76072885228, 1.0, -0.182036651283]
      - [-0.310428848596, -4.41607180157, 1.0, -0.192042101764]
      - [-0.36453488834, -5.1870048486, 1.0, -0.19499414468]
      - [-0.536819753262, -10.0825052898, 1.0, -0.233643811552]
      - [-0.288003537839, -5.89938033237, 1.0, -0.188489379605]
      - [-0.486965745144, -16.3594362201, 1.0, -0.206587888377]
      - [-0.346918809543, -15.476528033, 1.0, -0.224934463135]
      - [-0.374027289471, -8.73658672974, 1.0, -0.175992803641]
      - [-0.417760811991, -7.02772525998, 1.0, -0.204814857851]
      - [-0.402165765234, -9.28020368661, 1.0, -0.203054484514]
      - [-0.367976271598, -15.0048581451, 1.0, -0.212357826006]
      - [-0.456595315516, -3.41025559438, 1.0, -0.206720830704]
      - [-0.470934610074, -5.58514943621, 1.0, -0.204682164903]
      - [-0.274202821277, -5.93537371003, 1.0, -0.190006335554]
      - [-0.364150500461, -7.67234901533, 1.0, -0.193927126759]
      - [-0.351884937717, -8.48660175207, 1.0, -0.173822942422]
      - [-0.379218393555, -10.9025617554, 1.0, -0.196674119224]
      - [-0.282085047232, -8.87556240467, 1.0, -0.17855801829]
      - [-0.318972101803, -6.31247493623, 1.0, -0.201146235889]
      - [-0.391064880571, -11.0526457008, 1.0, -0.186032696272]
      - [-0.292100401062, -15.09769572, 1.0, -0.200466812128]
      - [-0.444361114802, -14.6949139807, 1.0, -0.227583702231]
      - [-0.417657009611, -12.0198674286, 1.0, -0.191872562816]
      - [-0.359302542547, -7.30982889981, 1.0, -0.177446568666]
      - [-0.538962997603, -10.736313861, 1.0, -0.234079164395]
      - [-0.465025340527, -13.1652806778, 1.0, -0.227617303566]
      - [-0.313613021197, -9.13540691518, 1.0, -0.221140571392]
      - [-0.290979885132, -12.8470176734, 1.0, -0.190670314246]
      - [-0.545442241032, -4.16232842025, 1.0, -0.23338379284]
      - [-0.429556717728, -10.0731807103, 1.0, -0.176796839694]
      - [-0.288665568099, -8.74748769976, 1.0, -0.215428493241]
      - [-0.342078663164, -12.7195587473, 1.0, -0.205295175229]
      - [-0.285031955966, -16.7681194145, 1.0, -0.214114045945]
      - [-0.270404951181, -1.02467225546, 1.0, -0.200928752241]
      - [-0.312113714808, -9.57949281948, 1.0, -0.17826030536]
      - [-0.299685131667, -12.2866508294, 1.0, -0.202241236045]
      - [-0.404851817818, -8.66461339116, 1.0, -0.184415749216]
      - [-0.42189156681, -5.31891087904, 1.0, -0.223026220608]
      - [-0.523939596687, -9.65754679339, 1.0, -0.233621081709]
      - [-0.347708578548, -5.33072646811, 1.0, -0.198628494788]
      - [-0.292736525257, -15.4976887098, 1.0, -0.205916588973]
      - [-0.314686951348, -7.04039441246, 1.0, -0.231479190735]
      - [-0.466891831563, -3.30200758012, 1.0, -0.227302137169]
      - [-0.491193756432, -4.38678047606, 1.0, -0.221069153203]
      - [-0.32568693755, -8.66288683699, 1.0, -0.181048278253]
      - [-0.277386905008, -14.9945472026, 1.0, -0.220041475966]
      - [-0.304853779205, -10.1728520323, 1.0, -0.183337476393]
      - [-0.339964154049, -16.5083886109, 1.0, -0.208531490708]
      - [-0.271459862858, -7.80558233124, 1.0, -0.190890253557]
      - [-0.307279473555, -11.0888246415, 1.0, -0.203488424472]
      - [-0.36647667642, -14.0035793125, 1.0, -0.189346249105]
      - [-0.35711633576, -6.36429170615, 1.0, -0.185071862495]
      - [-0.414373047847, -5.85508462072, 1.0, -0.196738813433]
      - [-0.302183056722, -2.4305770867, 1.0, -0.199329488781]
      - [-0.316688212316, -10.3889329625, 1.0, -0.216540875363]
      - [-0.47208232251, -8.44784299467, 1.0, -0.202324178063]
      - [-0.335923126027, -7.24964826921, 1.0, -0.187666412531]
      - [-0.368958346167, -10.8206827141, 1.0, -0.190573280999]
      - [-0.338168066531, -8.13135341615, 1.0, -0.178826978554]
      - [-0.392902540748, -0.485607978189, 1.0, -0.222932410659]
      - [-0.467062636984, -3.77773980308, 1.0, -0.20535329067]
      - [-0.349873490214, -15.4230370792, 1.0, -0.214421316248]
      - [-0.415128101286, -8.74467517274, 1.0, -0.223250431403]
      - [-0.414253450861, -3.46175602657, 1.0, -0.202400195567]
      - [-0.291833848054, -14.1895323793, 1.0, -0.220927624272]
      - [-0.342794737897, -18.5361492532, 1.0, -0.226364223383]
      - [-0.249268817382, -13.5437682112, 1.0, -0.191698318842]
      - [-0.278070872452, -8.6396295459, 1.0, -0.181261859961]
      - [-0.370384417765, -5.33024791764, 1.0, -0.194535094614]
      - [-0.257926734196, -3.35710955395, 1.0, -0.178813489729]
      - [-0.306994746105, -11.4405212575, 1.0, -0.172810590887]
      - [-0.334725947183, -11.0308536402, 1.0, -0.176913293739]
      - [-0.505333740055, -10.1349870616, 1.0, -0.246017394051]
      - [-0.401595296429, -3.8908354643, 1.0, -0.21174631677]
      - [-0.3021988221, -15.2617458252, 1.0, -0.217932236894]
      - [-0.319869371753, -10.401505508, 1.0, -0.223038959929]
      - [-0.275376079963, -3.26578665888, 1.0, -0.189331753754]
      - [-0.24895628334, -12.8438936384, 1.0, -0.183919373093]
      - [-0.307432944464, -11.4676898621, 1.0, -0.221991389881]
      - [-0.314597790267, -14.8006241876, 1.0, -0.229691433474]
      - [-0.419874419933, -7.31399475076, 1.0, -0.202824714393]
      - [-0.434961214491, -7.57808562692, 1.0, -0.23576795971]
      - [-0.236059505306, -0.456608282886, 1.0, -0.174714992133]
      - [-0.4283714896, -3.12217848543, 1.0, -0.184224865713]
      - [-0.270195391706, -12.2492421768, 1.0, -0.185295744807]
      - [-0.372995637993, -7.89348679055, 1.0, -0.227779775568]
      - [-0.310743934816, -15.1071530661, 1.0, -0.196733716992]
      - [-0.338186323179, -4.4828553424, 1.0, -0.193216626611]
      - [-0.285795180753, -13.2946113904, 1.0, -0.202247782851]
      - [-0.312422348418, -9.9348384058, 1.0, -0.1928761177]
      - [-0.510430291708, -14.5334501373, 1.0, -0.227476823503]
      - [-0.492980692665, -8.9371496447, 1.0, -0.225073531176]
      - [-0.350804196617, -9.17093042129, 1.0, -0.226419308931]
      - [-0.267238537614, -10.0489020885, 1.0, -0.205575401905]
      - [-0.300659964512, -5.8862254257, 1.0, -0.214766959015]
      - [-0.450783665339, -10.2387436106, 1.0, -0.193980888346]
      - [-0.41846368267, -12.2640350296, 1.0, -0.216488226624]
      - [-0.351674598699, -8.39785710652, 1.0, -0.172407802097]
      - [-0.347533083456, -11.1134511901, 1.0, -0.169974790973]
      - [-0.403369016092, -12.3082662203, 1.0, -0.208507203859]
      - [-0.38319186681, -10.9296688096, 1.0, -0.219201694608]
      - [-0.271786740985, -7.83704351818, 1.0, -0.203884393914]
      - [-0.45145314363, -4.1465300337, 1.0, -0.21088878499]
      - [-0.297789314365, -5.36472869498, 1.0, -0.193507988228]
      - [-0.436092898615, -5.83095513524, 1.0, -0.200546554023]
      - [-0.385977036622, -8.39842631667, 1.0, -0.1989887447]
      - [-0.290091331375, -14.6466850057, 1.0, -0.189654275414]
      - [-0.512819257567, -5.23891773253, 1.0, -0.224877570613]
      - [-0.486262177261, -9.48865492812, 1.0, -0.238452785175]
      - [-0.319220195242, -13.2801466262, 1.0, -0.220394719329]
      - [-0.347676154714, -4.38622149691, 1.0, -0.208400801133]
      - [-0.34328512319, -16.0660009009, 1.0, -0.204991740624]
      - [-0.402393574188, -10.2310612132, 1.0, -0.232313288822]
      - [-0.362123443425, -2.32706074383, 1.0, -0.171099746281]
      - [-0.397762799852, -13.3417777834, 1.0, -0.224810205389]
      - [-0.373637912924, -5.02926204435, 1.0, -0.186049946022]
      - [-0.411508750866, -16.771982346, 1.0, -0.228350849388]
      - [-0.434173020008, -13.4332203249, 1.0, -0.188809913422]
      - [-0.262261903782, -6.90500204911, 1.0, -0.183833998804]
      - [-0.236580942677, -15.2658442686, 1.0, -0.194288214551]
      - [-0.477382405476, -8.23834022341, 1.0, -0.214877911711]
      - [-0.450522302115, -6.9244287764, 1.0, -0.196889156223]
      - [-0.481907598606, -3.90238175963, 1.0, -0.211190612954]
      - [-0.451378579985, -6.15750639284, 1.0, -0.221175338442]
      - [-0.300428398468, -1.33711263994, 1.0, -0.185386326078]
      - [-0.467269821179, -9.04466820972, 1.0, -0.235829611732]
      - [-0.432600900105, -12.2304694081, 1.0, -0.227984528174]
      - [-0.436156589228, -8.07803388465, 1.0, -0.200714710982]
      - [-0.404673608215, -16.3858875749, 1.0, -0.197375745239]
      - [-0.355512278115, -7.44396383381, 1.0, -0.196420236512]
      - [-0.419358087412, -7.81083538197, 1.0, -0.187036886594]
      - [-0.301402195757, -12.2609223364, 1.0, -0.180501435969]
      - [-0.389946528537, -16.3781063089, 1.0, -0.204853984535]
      - [-0.425836235619, -13.2319255876, 1.0, -0.200341912106]
      - [-0.424066213089, -6.34003097841, 1.0, -0.199851489589]
      - [-0.245648346937, -9.80468052078, 1.0, -0.189727697837]
      - [-0.354384542957, -10.2250128939, 1.0, -0.2291908216]
      - [-0.402555788526, -16.0550008272, 1.0, -0.218865457472]
      - [-0.380132427276, -5.62861965475, 1.0, -0.231733707474]
      - [-0.318510452351, -9.60951444212, 1.0, -0.2069563046]
      - [-0.400845729466, -3.01246353262, 1.0, -0.189326828396]
      - [-0.354480473785, -7.13840801136, 1.0, -0.193962016324]
      - [-0.482835320192, -17.4796332717, 1.0, -0.215167887805]
      - [-0.398676337253, -6.51152115322, 1.0, -0.174882181396]
      - [-0.485257497592, -3.68689923775, 1.0, -0.209249176685]
      - [-0.380442892126, -12.5118956935, 1.0, -0.210603151464]
      - [-0.480044075161, -14.9443224328, 1.0, -0.235666677055]
      - [-0.446109787081, -4.56129426123, 1.0, -0.196799518315]
      - [-0.459544546017, -6.66604776199, 1.0, -0.198538826234]
      - [-0.31712283648, -8.42057260108, 1.0, -0.219125322843]
      - [-0.312141751766, -6.78656557601, 1.0, -0.184997616998]
      - [-0.474511482451, -10.5158905103, 1.0, -0.21019091259]
      - [-0.321195351293, -9.57030021424, 1.0, -0.200268167778]
      - [-0.316250490813, -12.5024022117, 1.0, -0.181417147633]
      - [-0.356395657982, -12.1499639807, 1.0, -0.177073494324]
      - [-0.403596295808, -4.08909377708, 1.0, -0.172515587265]
      - [-0.254559861241, -9.35485437001, 1.0, -0.186131604275]
      - [-0.486704250544, -5.52203883231, 1.0, -0.213562297398]
      - [-0.239421728364, -10.3221033257, 1.0, -0.181151461767]
      - [-0.290232660926, -9.57157932569, 1.0, -0.219638544886]
      - [-0.32168801563, -17.4323931903, 1.0, -0.18841577529]
      - [-0.275537548482, -2.29874414992, 1.0, -0.185968700036]
      - [-0.471898456525, -15.6621267633, 1.0, -0.227650822186]
      - [-0.298715402657, -4.5703684248, 1.0, -0.202579506385]
      - [-0.272693311662, -5.0310932586, 1.0, -0.226673866404]
      - [-0.379927056108, -2.90095684648, 1.0, -0.185365738854]
      - [-0.283272799052, -18.1092775486, 1.0, -0.227096137613]
      - [-0.344409613166, -1.1713648384, 1.0, -0.185418414292]
      - [-0.382610925441, -12.2227364166, 1.0, -0.202868595202]
      - [-0.292385948101, -10.9148800304, 1.0, -0.230427952387]
      - [-0.430129260581, -7.32393013505, 1.0, -0.210901589462]
      - [-0.375714838593, -15.0979555529, 1.0, -0.215584249789]
      - [-0.347684207118, -8.33172892762, 1.0, -0.191838718252]
      - [-0.24635015462, -4.45053242708, 1.0, -0.19358758792]
      - [-0.238134631437, -12.8392825787, 1.0, -0.192031237813]
      - [-0.378946111986, -10.2875501823, 1.0, -0.179562084387]
      - [-0.332217798345, -6.18849544811, 1.0, -0.240883783751]
      - [-0.415889101832, -2.37958189574, 1.0, -0.196222215201]
      - [-0.283181693307, -12.9559987761, 1.0, -0.181691248752]
      - [-0.403480198332, -2.79939726936, 1.0, -0.188691073141]
      - [-0.412365301018, -11.49542899, 1.0, -0.191388149]
      - [-0.407151679344, -11.6637343739, 1.0, -0.180862840151]
      - [-0.431071218361, -5.6113260832, 1.0, -0.224285792783]
      - [-0.433902843527, -15.4067080719, 1.0, -0.203277036788]
      - [-0.347714862792, -12.6150225128, 1.0, -0.182188847023]
      - [-0.285684871639, -8.25824941861, 1.0, -0.226284630717]
      - [-0.257359372444, -5.93912310497, 1.0, -0.1805844351]
      - [-0.504514530433, -15.9137917136, 1.0, -0.232019721675]
      - [-0.238126650511, -10.0463596114, 1.0, -0.184470240125]
      - [-0.27493279197, -13.5748122351, 1.0, -0.181914566652]
      - [-0.277835379772, -6.06709754152, 1.0, -0.202905191387]
      - [-0.322876187831, -17.70346248, 1.0, -0.204135663158]
      - [-0.363275085282, -6.19019430212, 1.0, -0.206843319845]
      - [-0.411515659219, -5.87313087327, 1.0, -0.232997587842]
      - [-0.288063426479, -4.44146874292, 1.0, -0.217442448835]
      - [-0.402245230928, -16.5770207572, 1.0, -0.221363310735]
      - [-0.379562830672, -14.0594376501, 1.0, -0.236969886018]
      - [-0.460612480549, -1.00895587832, 1.0, -0.223847858283]
      - [-0.300729904408, -6.49048837421, 1.0, -0.187671261089]
      - [-0.351867398542, -13.9145667045, 1.0, -0.239594007997]
      - [-0.386815393391, -16.4279375417, 1.0, -0.219048265038]
      - [-0.353344987246, -0.71022636, 1.0, -0.180657475021]
      - [-0.291816743205, -1.54839090802, 1.0, -0.184611597288]
      - [-0.300467118838, -13.7994488546, 1.0, -0.235271052014]
      - [-0.351127685935, -11.9810341781, 1.0, -0.225378172992]
      - [-0.237510606798, -7.93430146687, 1.0, -0.190906877005]
      - [-0.401931177354, -12.7244499592, 1.0, -0.190040607432]
      - [-0.491837806561, -11.1182047262, 1.0, -0.220054250963]
      - [-0.392858497126, -9.60002540186, 1.0, -0.181463040335]
      - [-0.335629797186, -11.6210808553, 1.0, -0.224231357304]
      - [-0.314163969711, -5.19179410429, 1.0, -0.189189139787]
      - [-0.370239070768, -11.0419798243, 1.0, -0.205373207157]
      - [-0.379564313321, -4.69311310377, 1.0, -0.194231249998]
      - [-0.376646969217, -2.38628775573, 1.0, -0.180829426443]
      - [-0.255545529486, -11.0525821994, 1.0, -0.189369851172]
      - [-0.365364558793, -8.72119500249, 1.0, -0.195926038311]
      - [-0.41060110274, -11.6109978025, 1.0, -0.184605574087]
      - [-0.424838471721, -3.24903374607, 1.0, -0.207802631945]
      - [-0.452655225242, -9.07439000208, 1.0, -0.209211405122]
      - [-0.509472065554, -9.01569082743, 1.0, -0.218480004424]
      - [-0.463732793042, -2.28293649141, 1.0, -0.220277912659]
      - [-0.284426632048, -13.0374133159, 1.0, -0.194060832487]
      - [-0.432490983424, -14.2499482634, 1.0, -0.196915352144]
      - [-0.342766086888, -11.4867776206, 1.0, -0.197109404332]
      - [-0.362792691651, -5.50063679629, 1.0, -0.22200801508]
      - [-0.39843714511, -3.79208301079, 1.0, -0.207340630886]
      - [-0.310241587958, -7.46687490444, 1.0, -0.187288295327]
      - [-0.287193038468, -16.1121946505, 1.0, -0.204120454839]
      - [-0.350901676927, -2.74513654345, 1.0, -0.203409124539]
      - [-0.252331209275, -3.84560122191, 1.0, -0.187675435999]
      - [-0.279642310224, -1.48672807499, 1.0, -0.175764879579]
      - [-0.348306902081, -5.43907740034, 1.0, -0.171581181154]
      - [-0.390409454364, -9.92142424013, 1.0, -0.191797879802]
      - [-0.305105472726, -5.20293220216, 1.0, -0.18253803138]
      - [-0.427678945564, -16.195700873, 1.0, -0.199075912627]
      - [-0.421664746392, -7.22767941412, 1.0, -0.196323069143]
      - [-0.413634757281, -12.6053184776, 1.0, -0.19033405431]
      - [-0.307123980214, -2.30568166304, 1.0, -0.187991186887]
      - [-0.430350283263, -10.8767503449, 1.0, -0.217583676394]
      - [-0.371469705286, -10.770178382, 1.0, -0.237872551104]
      - [-0.405244967554, -5.96404790512, 1.0, -0.234354018674]
      - [-0.408747480967, -8.46031242227, 1.0, -0.202991426323]
      - [-0.380939989543, -9.70981152731, 1.0, -0.218222075685]
      - [-0.269735639854, -8.79575961916, 1.0, -0.183480805951]
      - [-0.355662265, -8.10464379547, 1.0, -0.216684331116]
      - [-0.44958905372, -4.79264085638, 1.0, -0.205263247466]
      - [-0.305054060176, -2.64736045823, 1.0, -0.182396733812]
      - [-0.294592995438, -4.71570375895, 1.0, -0.199469014452]
      - [-0.360265487732, -13.6368796804, 1.0, -0.184847015767]
      - [-0.254853054376, -4.65072035423, 1.0, -0.183647504751]
      - [-0.395821766981, -11.539856668, 1.0, -0.224478836216]
      - [-0.300725331597, -6.76945091083, 1.0, -0.229411057108]
      - [-0.478607123769, -10.6415364783, 1.0, -0.200910643318]
      - [-0.362377695892, -3.8738668772, 1.0, -0.189244837987]
      - [-0.336887240761, -10.9503641129, 1.0, -0.23881796611]
      - [-0.411646092818, -10.1903789689, 1.0, -0.179851586634]
      - [-0.436801744605, -4.12969692998, 1.0, -0.21203399529]
      - [-0.337285997842, -16.1101392669, 1.0, -0.240698711933]
      - [-0.387826333052, -13.4339168619, 1.0, -0.191919258689]
      - [-0.337634243073, -3.95010559858, 1.0, -0.186948755148]
      - [-0.30973012716, -15.3523021353, 1.0, -0.215976881225]
      - [-0.294423793684, -14.1936535057, 1.0, -0.204844011969]
      - [-0.246391923155, -12.8825128259, 1.0, -0.189215868141]
      - [-0.427830043668, -7.2639056435, 1.0, -0.225702720667]
      - [-0.442658383643, -18.8426349533, 1.0, -0.235870252965]
      - [-0.436352001636, -6.79445572372, 1.0, -0.214176938105]
      - [-0.279481028062, -9.13190431081, 1.0, -0.17090738397]
      - [-0.474413903137, -16.5138964909, 1.0, -0.220589716041]
      - [-0.327496126711, -1.9563914518, 1.0, -0.188708382207]
      - [-0.296091813438, -2.1811972792, 1.0, -0.177784821974]
      - [-0.441795665587, -8.15357234921, 1.0, -0.23054177906]
      - [-0.335611452545, -5.92565775198, 1.0, -0.194099793712]
      - [-0.384580365742, -5.21435793204, 1.0, -0.206083434735]
      - [-0.525121364986, -19.0633235039, 1.0, -0.234520899042]
      - [-0.262019735483, -5.62985259361, 1.0, -0.179876822162]
      - [-0.242956346038, -10.5193594272, 1.0, -0.185928887362]
      - [-0.387417826667, -4.68530177774, 1.0, -0.179050751406]
      - [-0.390458603617, -11.9560191585, 1.0, -0.186971573009]
      - [-0.531071109393, -20.2854036026, 1.0, -0.239318298872]
      - [-0.446269439234, -16.0189255765, 1.0, -0.230733995862]
      - [-0.254097561636, -8.13742488746, 1.0, -0.18393980925]
      - [-0.406385316813, -3.76320281589, 1.0, -0.233790657284]
      - [-0.408756918902, -12.8840212837, 1.0, -0.177304405531]
      - [-0.290705716528, -18.8045570736, 1.0, -0.223680999965]
      - [-0.43344708406, -3.68963622831, 1.0, -0.19862034475]
      - [-0.420355841911, -7.59617809394, 1.0, -0.198808671259]
      - [-0.496411957698, -11.9141797718, 1.0, -0.226188190634]
      - [-0.264687749864, -1.72135470016, 1.0, -0.170616285775]
      - [-0.389722843496, -15.3544411005, 1.0, -0.204469315281]
      - [-0.397081597631, -13.8647711412, 1.0, -0.225996060105]
      - [-0.351462572578, -7.06140130723, 1.0, -0.20959528351]
      - [-0.443430307409, -3.17189781854, 1.0, -0.198981445108]
      - [-0.235347227187, -1.60965330107, 1.0, -0.178394680643]
      - [-0.537156040609, -9.64486658262, 1.0, -0.22789409244]
      - [-0.42831232519, -9.82255256766, 1.0, -0.214466958837]
      - [-0.337801022272, -15.8325567085, 1.0, -0.219126775639]
      - [-0.278279345884, -14.0796696697, 1.0, -0.191940857241]
      - [-0.364815895454, -11.8407620059, 1.0, -0.227103759988]
      - [-0.405496879284, -14.30174183, 1.0, -0.225181584844]
      - [-0.442662472574, -14.405687049, 1.0, -0.231607768882]
      - [-0.374847925832, -6.5767133824, 1.0, -0.2090200924]
      - [-0.303160801428, -13.2219194076, 1.0, -0.20859832626]
      - [-0.241033547779, -8.14113514904, 1.0, -0.179266259767]
      - [-0.251025686282, -6.03358553677, 1.0, -0.177702520953]
      - [-0.363340718855, -9.60245206144, 1.0, -0.236810043412]
      - [-0.382306649571, -10.6410296003, 1.0, -0.233226743703]
      - [-0.385903924672, -11.7901566494, 1.0, -0.2118059974]
      - [-0.432209196022, -13.7860613075, 1.0, -0.183114740117]
      - [-0.324950613092, -5.49749652091, 1.0, -0.203907934512]
      - [-0.289460076759, -10.1199144548, 1.0, -0.189128763711]
      - [-0.395062034069, -12.9556490749, 1.0, -0.236726233458]
      - [-0.371389541181, -13.9024373112, 1.0, -0.218502601972]
      - [-0.345422777177, -10.6632578744, 1.0, -0.230737734521]
      - [-0.478824148158, -10.0729066271, 1.0, -0.203782894816]
      - [-0.344651521374, -9.98082444937, 1.0, -0.200981784299]
      - [-0.308918602365, -8.67816814733, 1.0, -0.190513554495]
      - [-0.431663305796, -14.069291276, 1.0, -0.221177444754]
      - [-0.287366728644, -3.62746896755, 1.0, -0.211075136104]
      - [-0.390741405224, -8.055657709, 1.0, -0.202023034012]
      - [-0.358473579731, -14.9900531172, 1.0, -0.178542718379]
      - [-0.289162131198, -8.61652094353, 1.0, -0.199261908541]
      - [-0.31205410857, -6.91990938065, 1.0, -0.181436836555]
      - [-0.446836811136, -10.8818569652, 1.0, -0.214512355923]
      - [-0.438280611096, -18.1503241627, 1.0, -0.241796613608]
      - [-0.274958978006, -2.35499525872, 1.0, -0.197936317558]
      - [-0.512707299196, -18.713727843, 1.0, -0.24002070182]
      - [-0.334541826131, -5.9674991155, 1.0, -0.205793262813]
      - [-0.357869594691, -12.6847108389, 1.0, -0.192498729503]
      - [-0.440121084351, -14.5007084545, 1.0, -0.225048725029]
      - [-0.263599539433, -14.5024621977, 1.0, -0.183442222543]
      - [-0.279788065051, -7.4200700322, 1.0, -0.202171769581]
      - [-0.334893537994, -10.3979142422, 1.0, -0.224315133171]
      - [-0.543560489616, -16.1108129318, 1.0, -0.223598272943]
      - [-0.297080478455, -15.6826308757, 1.0, -0.204330700683]
      - [-0.429470704562, -3.22006334166, 1.0, -0.187630445151]
      - [-0.271201998417, -6.98591041539, 1.0, -0.203756383207]
      - [-0.303355486045, -15.0471367222, 1.0, -0.211450935779]
      - [-0.276269928461, -7.13130198994, 1.0, -0.196164922115]
      - [-0.330904428027, -5.96072988513, 1.0, -0.185962372289]
      - [-0.345889539871, -13.0341670083, 1.0, -0.181627681471]
      B:
      - [-89.6881212633, -0.0405524518207]
      - [-78.1614014123, -0.0319197930996]
      - [-98.1056527745, -0.0396948494242]
      - [-83.397269236, -0.0347013555046]
      - [-72.2297714189, -0.0396457470717]
      - [-86.8845853418, -0.0392137445788]
      - [-91.3900025433, -0.0398853178299]
      - [-66.925250897, -0.0372817630386]
      - [-67.2516630146, -0.0304905747526]
      - [-58.1997039368, -0.0316202743189]
      - [-66.7993503976, -0.0344882100804]
      - [-67.4997968625, -0.0302505009486]
      - [-74.1998357205, -0.0378731608882]
      - [-84.3766620193, -0.0411441915191]
      - [-92.5826448131, -0.0385445350935]
      - [-73.7578526116, -0.0371973675775]
      - [-62.9275424333, -0.0346135994436]
      - [-62.2865811818, -0.033769846003]
      - [-94.1752241242, -0.0409759763959]
      - [-101.062292942, -0.041045361482]
      - [-73.2008982066, -0.0386802476191]
      - [-67.0669469, -0.0351914879862]
      - [-85.3830025742, -0.0400662679183]
      - [-78.491272994, -0.0411309689478]
      - [-79.9734470838, -0.0386998254952]
      - [-87.0189998658, -0.0393668790008]
      - [-70.5308460513, -0.0308854846999]
      - [-86.7370655929, -0.036314455611]
      - [-80.6812136528, -0.0361558255426]
      - [-78.2831832874, -0.0339404152256]
      - [-65.8610396371, -0.0344146969491]
      - [-82.5704545745, -0.0378974439918]
      - [-80.8005171148, -0.0346908124947]
      - [-73.211571344, -0.0349128375996]
      - [-70.4081715904, -0.0324476386835]
      - [-62.577042316, -0.0368673976433]
      - [-69.2534454805, -0.0348581959416]
      - [-57.9576583737, -0.0336923710138]
      - [-96.1154915088, -0.0399728213425]
      - [-76.9306318459, -0.03993281994]
      - [-65.8197546784, -0.0349079825517]
      - [-68.700440383, -0.0372467825995]
      - [-96.0007614704, -0.0397210785813]
      - [-89.0102757472, -0.0412675726942]
      - [-79.8885864913, -0.0389722705252]
      - [-61.1727234793, -0.0311800009345]
      - [-77.5094168391, -0.0360393058339]
      - [-87.3476146536, -0.0396535757621]
      - [-70.9688762529, -0.0356341736647]
      - [-72.0710389353, -0.0392911946437]
      - [-59.6242632295, -0.0329893699779]
      - [-90.7432607382, -0.0412572589958]
      - [-81.828604758, -0.0401695777116]
      - [-60.8664632047, -0.0319358672599]
      - [-61.6715049368, -0.0306687756618]
      - [-74.0106978423, -0.0385105355453]
      - [-63.6640321101, -0.0342628816212]
      - [-66.391533509, -0.037197690428]
      - [-60.5572528141, -0.033639608448]
      - [-65.3682803965, -0.037564558198]
      - [-77.3018758825, -0.0389045679076]
      - [-73.4023177212, -0.0343774145463]
      - [-80.7543620563, -0.0416516688906]
      - [-74.8581088548, -0.0364339552823]
      - [-85.9794246396, -0.0413553174332]
      - [-82.5265781583, -0.035798830667]
      - [-98.5950265707, -0.0409457541421]
      - [-72.5615529527, -0.0346043325154]
      - [-88.7212666526, -0.0406318928566]
      - [-72.278288831, -0.0318206862666]
      - [-64.0831063528, -0.0309725024166]
      - [-70.0997703081, -0.0317090060144]
      - [-66.9406615397, -0.0318237458229]
      - [-66.7876885699, -0.0359805863127]
      - [-74.9616905967, -0.0337041612622]
      - [-61.7664994188, -0.0324828772634]
      - [-70.3263917267, -0.0336399593117]
      - [-60.9151100277, -0.0326718743317]
      - [-58.4262939958, -0.0352775974731]
      - [-62.1786503053, -0.0341764574184]
      - [-80.7269193243, -0.0359457955101]
      - [-74.2490958247, -0.0380318926792]
      - [-72.5812430698, -0.0358504542371]
      - [-72.0572900317, -0.0357068296623]
      - [-73.2178540925, -0.032493993613]
      - [-78.253981185, -0.0368718606428]
      - [-59.1564179015, -0.0296399320898]
      - [-72.668096473, -0.0387549965003]
      - [-80.281671373, -0.0400646844588]
      - [-84.100782417, -0.0385499765392]
      - [-86.3576509536, -0.0391598950422]
      - [-66.1506684054, -0.0336925699307]
      - [-85.4123138353, -0.0385657926691]
      - [-60.673481824, -0.0318876700325]
      - [-74.3440426205, -0.036832033384]
      - [-68.9128679617, -0.0341952612883]
      - [-75.2618963128, -0.0395469891234]
      - [-68.9757908888, -0.0363037112632]
      - [-70.4950809858, -0.0334070734701]
      - [-67.6932550837, -0.0320213339983]
      - [-80.0298680444, -0.0396600307196]
      - [-75.2061364887, -0.0386850269731]
      - [-66.466623311, -0.0368395797265]
      - [-73.4370304704, -0.036095096987]
      - [-85.0311358245, -0.0418580814771]
      - [-74.6331337363, -0.0346899155948]
      - [-70.506153881, -0.0321317748825]
      - [-77.4109584418, -0.0364172505797]
      - [-72.8023199815, -0.032115536288]
      - [-70.4645911099, -0.0345808225488]
      - [-66.9944995765, -0.0332793965406]
      - [-87.37886478, -0.0359181583022]
      - [-70.3630040416, -0.0391818306135]
      - [-73.6167205719, -0.0372441805132]
      - [-65.7576623336, -0.037438659129]
      - [-83.6700422155, -0.0387935410969]
      - [-73.1869371452, -0.0382342568586]
      - [-85.1548533578, -0.0372595225392]
      - [-77.4562413125, -0.0347961862527]
      - [-61.0005248348, -0.030584604054]
      - [-87.4863138122, -0.0353621541374]
      - [-72.402485855, -0.0382700584408]
      - [-69.2406409965, -0.0311494864487]
      - [-70.0825413684, -0.034256197927]
      - [-66.435454903, -0.0295555787453]
      - [-94.7396650791, -0.0382940909068]
      - [-76.1693534753, -0.038412972428]
      - [-86.4343237802, -0.0400896773335]
      - [-70.0973624684, -0.0380014038968]
      - [-82.140380994, -0.038740640098]
      - [-65.3761189017, -0.0333554662373]
      - [-103.864059772, -0.0416569709752]
      - [-83.9808887963, -0.0355657743359]
      - [-80.1180995554, -0.0335048047949]
      - [-67.328126414, -0.0334923098098]
      - [-97.6954684995, -0.0397375200198]
      - [-89.7672152214, -0.0394397069249]
      - [-73.1842430989, -0.0409487610734]
      - [-85.1767962858, -0.0368036042225]
      - [-97.8495364061, -0.0424801877283]
      - [-67.1688466331, -0.0323081739099]
      - [-68.5662270229, -0.041386035383]
      - [-75.0312371964, -0.0330472822075]
      - [-66.7695324571, -0.0370369559352]
      - [-78.3276827055, -0.0381573186912]
      - [-92.9128041457, -0.0418185325651]
      - [-71.2309103184, -0.0377094691435]
      - [-67.3055315377, -0.0313512941053]
      - [-73.9526600387, -0.0370110272095]
      - [-76.6774328998, -0.0370895288984]
      - [-63.4995849369, -0.0327783429005]
      - [-76.2781004234, -0.039991498797]
      - [-68.9358531725, -0.0313730909772]
      - [-64.6791424511, -0.031880806139]
      - [-71.1415832898, -0.0342025415897]
      - [-62.8646394648, -0.0308750205563]
      - [-79.484181427, -0.0394621162088]
      - [-77.581501507, -0.0331446347854]
      - [-67.3966128055, -0.034361437172]
      - [-68.4322847481, -0.0352957590015]
      - [-77.5391502259, -0.0360593917501]
      - [-65.1811600389, -0.036843570202]
      - [-63.2531051123, -0.0336503223144]
      - [-59.287651454, -0.0331241732836]
      - [-68.0372381024, -0.0363468112251]
      - [-65.3154594702, -0.0351364380317]
      - [-83.893181505, -0.0371215252299]
      - [-89.1859655591, -0.0392802823174]
      - [-70.7911821159, -0.031761344144]
      - [-88.0375633234, -0.0387418002973]
      - [-63.5153979096, -0.0356337488711]
      - [-70.5798661176, -0.0321089029072]
      - [-87.108951737, -0.0400037433871]
      - [-89.4366836894, -0.0396304562443]
      - [-66.5616244784, -0.0313413945969]
      - [-94.0795222008, -0.0401172084039]
      - [-70.4587327799, -0.0314173415741]
      - [-89.3669845036, -0.0361770250681]
      - [-64.1294139161, -0.0343085606662]
      - [-71.9265556187, -0.0379363555023]
      - [-72.4720696139, -0.0391106577063]
      - [-85.7924504909, -0.0405010416292]
      - [-65.6451464325, -0.0362612050946]
      - [-68.3556215285, -0.0354987371158]
      - [-88.0333649932, -0.0397715730332]
      - [-96.5856829926, -0.0403655845471]
      - [-73.6974715687, -0.0386337283546]
      - [-93.9824328158, -0.0381731381191]
      - [-83.4872573944, -0.0397526211699]
      - [-73.088162292, -0.0374328682015]
      - [-80.0980406862, -0.0411952217211]
      - [-93.5245547607, -0.0395709304947]
      - [-70.8481737615, -0.0381946516419]
      - [-56.9390695193, -0.0307198701746]
      - [-72.0574738463, -0.0347310031517]
      - [-54.2436465364, -0.0310090375261]
      - [-70.1567495501, -0.0312007396245]
      - [-76.7314649848, -0.0347810070345]
      - [-88.0887986132, -0.0375373359862]
      - [-87.4831770615, -0.0373421014052]
      - [-74.5752047428, -0.0403232203547]
      - [-71.9167296612, -0.0381283170298]
      - [-79.9623948844, -0.0407228355617]
      - [-82.3267752436, -0.0351594472726]
      - [-73.6392168289, -0.0376469743044]
      - [-78.2271205271, -0.0383983637]
      - [-84.2583970362, -0.0422072896552]
      - [-78.6322353902, -0.0374323176327]
      - [-72.9176142655, -0.0406683060639]
      - [-63.3933352473, -0.0318408087447]
      - [-62.2581618492, -0.034805509162]
      - [-69.443602407, -0.0362446972423]
      - [-62.8203525998, -0.0305321427756]
      - [-62.2128628393, -0.0341882453499]
      - [-92.8294983131, -0.0405270117797]
      - [-80.3078039876, -0.0426587783821]
      - [-100.853255035, -0.0409421739591]
      - [-105.021017704, -0.0427828703011]
      - [-77.3207083301, -0.0414772503854]
      - [-72.988060781, -0.0353521375816]
      - [-88.9740968969, -0.0388285412377]
      - [-64.1102168883, -0.0331458706191]
      - [-64.485279723, -0.035351244041]
      - [-69.8663892055, -0.0366015737631]
      - [-80.8469458424, -0.0337800629364]
      - [-59.0934734579, -0.0324855646256]
      - [-60.3515367912, -0.0322027455751]
      - [-79.0327717775, -0.0348122175608]
      - [-92.7595605358, -0.03938819015]
      - [-70.44342779, -0.0378240352724]
      - [-70.9569484062, -0.0313898395498]
      - [-83.7139243721, -0.0416704039244]
      - [-65.00664826, -0.034241956481]
      - [-64.7905874939, -0.0333019949093]
      - [-67.1718462998, -0.0360016023978]
      - [-78.3568771283, -0.0380307534134]
      - [-78.0545100085, -0.0394513431245]
      - [-74.2787259705, -0.034985475233]
      - [-77.3506605327, -0.0397217645975]
      - [-74.0369282339, -0.0329847326916]
      - [-69.3323897187, -0.0345636851551]
      - [-69.530104375, -0.0344269595057]
      - [-64.7506210415, -0.0327853417477]
      - [-56.6256931419, -0.0312495328368]
      - [-68.4245842397, -0.0309800783744]
      - [-55.6864130468, -0.0319146375834]
      - [-75.9829722281, -0.0385217730829]
      - [-61.5427644825, -0.0354574892258]
      - [-75.8825712808, -0.041196269084]
      - [-57.7069878051, -0.0333937214413]
      - [-69.7408619696, -0.0324425390065]
      - [-93.9782183345, -0.0381671900868]
      - [-74.8738881554, -0.0373793584501]
      - [-69.4854436147, -0.031110462293]
      - [-67.591174366, -0.0374742703306]
      - [-90.2883207589, -0.0398857327496]
      - [-80.6186677621, -0.0395419920466]
      - [-57.0127873994, -0.0322301426614]
      - [-74.9661232969, -0.034529290989]
      - [-73.5182505271, -0.0339478163315]
      - [-62.1930430399, -0.0300464876525]
      - [-70.8505369693, -0.0345809360278]
      - [-88.4788565596, -0.0385937173587]
      - [-92.2162351643, -0.0416315373693]
      - [-73.2073667461, -0.0373547433406]
      - [-77.9498519197, -0.0321520769527]
      - [-81.5160492951, -0.0364522490514]
      - [-74.9493071054, -0.036834779485]
      - [-73.3938321743, -0.0315670814636]
      - [-85.3251011307, -0.037610373777]
      - [-85.201644659, -0.039500216793]
      - [-66.3527590771, -0.0350537677552]
      - [-67.9572116544, -0.0386642707006]
      - [-80.1118867914, -0.0374988341648]
      - [-68.6550609882, -0.0356688098833]
      - [-71.5970465351, -0.0412017356129]
      - [-80.2198699696, -0.0361919453215]
      - [-64.1698390566, -0.0325233049377]
      - [-63.1487886444, -0.034625410317]
      - [-76.5447591803, -0.0313758580008]
      - [-69.1467505745, -0.0304903035271]
      - [-83.530471453, -0.038243714284]
      - [-84.9268352272, -0.0393330931101]
      - [-80.7794245488, -0.0341672631287]
      - [-83.3875340393, -0.0373677239775]
      - [-75.7942162309, -0.0397994454033]
      - [-74.8840270647, -0.0325652040367]
      - [-64.3503147112, -0.0327531033363]
      - [-78.2108213581, -0.0402555120394]
      - [-71.9433200322, -0.0365906427026]
      - [-73.003301171, -0.0318208991801]
      - [-85.202699944, -0.0383003162769]
      - [-76.2557469719, -0.0319894044208]
      - [-56.443533998, -0.0309307038725]
      - [-98.6286291919, -0.0406028738843]
      - [-59.3908088636, -0.0351901257792]
      - [-66.8536080947, -0.0337267836663]
      - [-79.5258946056, -0.0323004838301]
      - [-67.1065059132, -0.0341731006783]
      - [-74.492095891, -0.0354482382766]
      - [-66.067804558, -0.0309626716988]
      - [-87.4411287601, -0.0385788737009]
      - [-89.347867204, -0.0416722482863]
      - [-73.8050011669, -0.0339503912543]
      - [-69.9311952653, -0.0385056345962]
      - [-59.9802107637, -0.0328815689215]
      - [-56.4980726877, -0.0317046974216]
      - [-84.7988225065, -0.0391945063946]
      - [-64.7106841327, -0.0320210665872]
      - [-81.1270182156, -0.0363104550382]
      - [-90.3796186538, -0.039442653228]
      - [-68.7334060914, -0.0289387776774]
      - [-62.9142267219, -0.0305702837493]
      - [-65.0859025466, -0.0358567027108]
      - [-54.2141777936, -0.0307108354174]
      - [-81.0444100262, -0.0363034775133]
      - [-49.146473212, -0.0297004753257]
      - [-64.9036216478, -0.0325346399748]
      - [-93.3384586731, -0.039593637433]
      - [-64.7532448395, -0.0316144259918]
      - [-92.8830433017, -0.0422208515153]
      - [-83.0250949625, -0.0328651174092]
      - [-73.366466261, -0.039103054278]
      - [-72.3490280574, -0.0330228805757]
      - [-79.1453494869, -0.0342713494713]
      - [-92.6397822903, -0.0413025288117]
      - [-95.7004582991, -0.0379699447836]
      - [-106.201716181, -0.0414378556036]
      - [-101.158204824, -0.0410852953215]
      - [-74.6219620353, -0.032132841098]
      - [-85.5427166628, -0.0367630680141]
      - [-58.1101621235, -0.0298288921113]
      - [-69.6773461383, -0.0313009578668]
      - [-77.1077855521, -0.0322279405715]
      - [-75.0151694154, -0.0384022371749]
      - [-67.5359730816, -0.0308136464473]
      - [-85.2873544875, -0.0364380938705]
      - [-93.7799245308, -0.0376063918417]
      - [-83.1371039939, -0.0403991554358]
      - [-85.3289852042, -0.0391826134307]
      - [-68.5958625268, -0.0324832730057]
      - [-78.1024157291, -0.0365828763506]
      - [-95.3897384019, -0.043012935691]
      - [-84.2364450603, -0.0348630319067]
      - [-72.5461798557, -0.0312096500265]
      - [-74.2913585337, -0.0330930207377]
      - [-65.8889865367, -0.0359582712458]
      - [-74.9210064097, -0.03276451955]
      - [-65.0918598605, -0.0311308038289]
      - [-65.36351254, -0.0339378483408]
      - [-79.7141698255, -0.0371646582867]
      - [-78.3416917362, -0.0389406367238]
      - [-67.429378621, -0.0317212831754]
      - [-78.3440296941, -0.0395129362065]
      - [-69.1667013399, -0.0354606633649]
      - [-81.6728340349, -0.0367872239942]
      - [-71.2198725754, -0.0330211053346]
      - [-84.0683150541, -0.0399528284846]
      - [-64.170058679, -0.0303254720655]
      - [-59.6752429761, -0.0336514400242]
      - [-70.625138846, -0.0405841733661]
      - [-82.2890045235, -0.0406980654586]
      - [-62.8030613884, -0.0367077858356]
      - [-62.3909865763, -0.0341751719581]
      - [-88.2995468711, -0.0387189472894]
      - [-68.5056442844, -0.03676544209]
      - [-86.8021462967, -0.0353458638758]
      - [-87.0604343401, -0.0409289176704]
      - [-84.2935977193, -0.0411303890414]
      - [-78.4793940755, -0.0350003646672]
      - [-77.3895684322, -0.0322225940867]
      - [-90.7208065132, -0.0404241285105]
      - [-73.9815444345, -0.0338381427327]
      - [-73.4940915964, -0.0347789600958]
      - [-89.6916748533, -0.0412101457574]
      - [-74.9118663772, -0.0333554900429]
      - [-69.4588420232, -0.0312707713854]
      - [-83.1925574379, -0.0385707134677]
      - [-64.236421878, -0.0321677148096]
      - [-98.3400795887, -0.0404490209313]
      - [-73.4208654807, -0.0380836742423]
      - [-61.9301553425, -0.0305357305079]
      - [-73.6551140245, -0.0328836332896]
      - [-72.2349584477, -0.0371359927376]
      - [-75.0042049849, -0.0415753730984]
      - [-78.0137756474, -0.0322001512037]
      - [-75.9982296109, -0.0323001785538]
      - [-79.7322730571, -0.0362122732751]
      - [-76.1306089754, -0.0393684576943]
      - [-80.233265849, -0.0389339275227]
      - [-73.958721461, -0.0326560436712]
      - [-66.3357835854, -0.0347887557868]
      - [-87.9943221892, -0.0406069052375]
      - [-63.8617580778, -0.0319745561477]
      - [-62.4993232227, -0.032982084638]
      - [-70.7313845562, -0.0314215898142]
      - [-77.9064460988, -0.0401441209289]
      - [-66.59616135, -0.0318755347629]
      - [-85.5095873541, -0.0377916517322]
      - [-62.248526609, -0.0310044786369]
      - [-72.6448580913, -0.040593314944]
      - [-73.4030081973, -0.031207819506]
      - [-72.7967844393, -0.030584866422]
      - [-85.5869396643, -0.0414088223734]
      - [-71.6244315655, -0.0320447822613]
      - [-78.0843465306, -0.0327113525657]
      - [-63.4803893235, -0.0342143969972]
      - [-83.2003788677, -0.0401899432885]
      - [-61.7371610126, -0.038122789266]
      - [-66.6338236316, -0.0320535623617]
      - [-67.669503224, -0.0324936474749]
      - [-81.8551011651, -0.0338862831954]
      - [-74.4778855047, -0.0342095857134]
      - [-76.4811025226, -0.0386419827767]
      - [-75.8102923296, -0.0359808153943]
      - [-75.7115748377, -0.0388405145935]
      - [-96.4569462832, -0.0391959497848]
      - [-71.6938160349, -0.0352913131001]
      - [-67.0589621566, -0.034361593686]
      - [-79.6436794833, -0.0334291997391]
      - [-65.1230805294, -0.0313879020253]
      - [-81.8720173685, -0.0330068164129]
      - [-71.5279723413, -0.0347048923416]
      - [-65.4399162415, -0.0344063286748]
      - [-71.1449290977, -0.0351833045667]
      - [-76.6157884819, -0.0344312697285]
      - [-79.9924110818, -0.0362163193365]
      - [-79.3594541428, -0.034599076546]
      - [-60.2113646802, -0.0326939518214]
      - [-78.1458150325, -0.0357924454615]
      - [-96.5285495175, -0.0398747393505]
      - [-60.5351095325, -0.032534571451]
      - [-73.464136595, -0.0342062224274]
      - [-76.789699817, -0.0375326271748]
      - [-83.4789647514, -0.0402509243376]
      - [-75.1775410205, -0.0382630256252]
      - [-103.174204984, -0.0407322955254]
      - [-57.2305325767, -0.0326224599024]
      - [-64.0480972178, -0.036209658974]
      - [-65.4895014596, -0.0339922756999]
      - [-80.8307380131, -0.0381758345226]
      - [-77.9419928902, -0.033978360681]
      - [-73.063959441, -0.0344080761059]
      - [-63.2943093855, -0.0349429569704]
      - [-69.9858975295, -0.0321339292521]
      - [-86.2479895678, -0.0362484171575]
      - [-71.5899834476, -0.0343172634659]
      - [-96.9532096068, -0.0381574969731]
      - [-90.1788892274, -0.0397781958571]
      - [-60.5966435123, -0.0328420671294]
      - [-63.7409871934, -0.0309900459389]
      - [-63.3972206301, -0.0317850240363]
      - [-69.9274599726, -0.0359950282407]
      - [-63.9512318541, -0.0346804781158]
      - [-72.3820665072, -0.0373157762573]
      - [-72.2204260925, -0.0359036837808]
      - [-78.1584610148, -0.0415915220295]
      - [-55.1711636876, -0.0314755341844]
      - [-70.1048637422, -0.0337900835122]
      - [-60.5585173525, -0.0308533827257]
      - [-77.5004101501, -0.0331819504787]
      - [-78.4199717421, -0.0356318984955]
      - [-58.7694230864, -0.0308478365335]
      - [-72.2648473645, -0.0400926517287]
      - [-87.7587067461, -0.0396146153175]
      - [-65.9694684186, -0.0310630252389]
      - [-75.2318062415, -0.0396262435983]
      - [-71.659193654, -0.0391959225095]
      - [-74.9079888766, -0.032183278558]
      - [-60.3313400692, -0.0332525030988]
      - [-71.1772549797, -0.0304127790937]
      - [-77.7274957703, -0.0390500393169]
      - [-68.5670685648, -0.0344323606586]
      - [-78.454779057, -0.0335790391557]
      - [-78.9976869684, -0.0368871508469]
      - [-66.9090647027, -0.0299875060686]
      - [-77.484896164, -0.0337784452956]
      - [-87.3666548413, -0.0397224573707]
      - [-81.1556671542, -0.0376466031467]
      - [-59.9757836964, -0.029937814877]
      - [-73.6656831476, -0.0362393629812]
      - [-83.0018456063, -0.032649893333]
      - [-68.0488463404, -0.031968070034]
      - [-74.7320099097, -0.0397372580837]
      - [-77.6920635863, -0.0385302212474]
      - [-73.9039724945, -0.0350566407762]
      - [-75.1262471797, -0.0369365576852]
      - [-67.0927728554, -0.0369124448514]
      - [-80.7902283501, -0.0340136573616]
      - [-85.4264962042, -0.0392039752703]
      - [-94.1517490022, -0.0424421964074]
      - [-61.7122238513, -0.0307527248969]
      - [-85.3984576895, -0.0398049432753]
      - [-84.2436425368, -0.0416236154279]
      - [-79.2169856339, -0.0319666439448]
      - [-68.7333929216, -0.0342671786394]
      - [-90.1057001806, -0.0377777099711]
      - [-101.844043597, -0.0428886561848]
      - [-76.7892076095, -0.033647411687]
      - [-85.7087954222, -0.0383503589177]
      - [-74.147827621, -0.0361266511487]
      - [-91.2325853998, -0.0381499432625]
      - [-73.4287834327, -0.035065165699]
      - [-85.9439212699, -0.0373195365648]
      - [-83.0097117302, -0.0375761761316]
      - [-61.1279300659, -0.0323591886105]
      - [-65.9973255005, -0.0337570965914]
      - [-75.4000114995, -0.0404505129232]
      - [-74.4204549209, -0.0320504423771]
      - [-78.1678444984, -0.0347818369252]
      - [-68.7371199615, -0.0304888456217]
      - [-85.277891088, -0.0404658697813]
      - [-76.5150658686, -0.0367018712948]
      - [-77.1426145939, -0.0310810280345]
      - [-69.6671118639, -0.0327888232293]
      - [-56.1879806485, -0.0297200101755]
      - [-71.3575877817, -0.0310756259485]
      - [-71.4267605181, -0.0410842924033]
      - [-74.2254299572, -0.0361790164056]
      - [-75.0005164662, -0.0328839521626]
      - [-89.950597769, -0.0411042114686]
      - [-78.1105975282, -0.0340107900893]
      - [-73.901652652, -0.0345651993187]
      - [-99.8288654436, -0.0409748326481]
      - [-74.7147335483, -0.0312009499276]
      - [-61.6738558111, -0.0306430876838]
      - [-56.4892944011, -0.0311557025375]
      - [-75.7109112289, -0.0373720078002]
      - [-78.5406444838, -0.0310245688607]
      - [-75.9552780471, -0.0401448572767]
      - [-72.8713937427, -0.0396086112318]
      - [-101.81734835, -0.0428588494323]
      - [-84.0362855201, -0.0401806309291]
      - [-63.8071002739, -0.0359426845663]
      - [-73.5806646461, -0.0372228954053]
      - [-77.6560296703, -0.0340095878772]
      - [-62.7341216391, -0.0318937505009]
      - [-86.5003420071, -0.0382917751935]
      - [-68.4903443884, -0.0357163487734]
      - [-90.9335292618, -0.0417489804019]
      - [-80.0383184664, -0.0401583929661]
      - [-62.9196744467, -0.0350554993552]
      - [-69.4333762391, -0.0400039553597]
      - [-76.7165423815, -0.0334210521331]
      - [-91.9958338392, -0.03978039594]
      - [-71.4330088425, -0.0411860122117]
      - [-60.954496816, -0.0355673036688]
      - [-69.6264192962, -0.0376194711749]
      - [-65.4503016637, -0.036051186097]
      - [-83.7449578134, -0.0362994409138]
      - [-71.0734061453, -0.0336416925369]
      - [-81.3870856449, -0.0369460895253]
      - [-94.5627953192, -0.0410429247805]
      - [-77.7970012796, -0.0383520562155]
      - [-66.7494897526, -0.0368511495754]
      - [-75.8469640609, -0.0347179601257]
      - [-63.2990639103, -0.0292160907403]
      - [-64.4496098667, -0.0369945635629]
      - [-82.555473914, -0.0416826591992]
      - [-61.9041225021, -0.0310530842565]
      - [-85.487855748, -0.0406120253834]
      - [-69.2146461262, -0.0378858656812]
      - [-87.004558882, -0.0399300995687]
      - [-72.2059220587, -0.0331283352072]
      - [-67.5169278293, -0.0392621021823]
      - [-76.8998398109, -0.0354206222361]
      - [-72.0196692912, -0.0342637507302]
      - [-89.118557288, -0.0381841800989]
      - [-84.5415710896, -0.0387777156023]
      - [-59.9771929025, -0.0303248836475]
      - [-79.127760368, -0.0377233386337]
      - [-78.6232836951, -0.0419175556783]
      - [-73.0939974282, -0.0340813665087]
      - [-63.6359299078, -0.0345282553018]
      - [-76.2723610289, -0.0386575216986]
      - [-65.6095257051, -0.0365360023529]
      - [-73.1466369918, -0.0365226453275]
      - [-78.7417556362, -0.0341560048749]
      - [-87.0420368195, -0.0383560266696]
      - [-76.3384506547, -0.0343513829391]
      - [-81.3381201411, -0.0378728010859]
      - [-62.2711294973, -0.0320881915967]
      - [-93.4610077585, -0.037383670993]
      - [-67.1150417467, -0.0309651159949]
      - [-75.4374452896, -0.0361498770951]
      - [-82.5848389732, -0.0368382445638]
      - [-86.5122851478, -0.0400869851756]
      - [-95.7087647939, -0.0399415276309]
      - [-74.2441362441, -0.0394873679115]
      - [-65.6972092162, -0.037389901681]
      - [-93.3661435691, -0.0383601180851]
      - [-89.9509117918, -0.0379663003992]
      - [-74.1367933859, -0.0311544531478]
      - [-77.9625222813, -0.0348626204208]
      - [-72.1752174873, -0.0366913852078]
      - [-78.1016163484, -0.0395153638685]
      - [-75.4564973618, -0.0402922797741]
      - [-70.063850032, -0.0321345098825]
      - [-58.580135434, -0.0328935722647]
      - [-96.6575487581, -0.0417252294115]
      - [-68.3812699378, -0.0367231120394]
      - [-74.2151899099, -0.0386953465929]
      - [-79.4046652638, -0.0349116432121]
      - [-83.8080696358, -0.0382535912892]
      - [-64.2527431857, -0.0374629296958]
      - [-58.0938663433, -0.0312936670896]
      - [-90.8938630319, -0.039026044666]
      - [-73.587633163, -0.0334812481377]
      - [-58.5366514897, -0.0320608004253]
      - [-76.3262063757, -0.0316580321889]
      - [-62.7775829317, -0.0344202024762]
      - [-72.4653908142, -0.0335184760842]
      - [-58.3171446413, -0.0306769174051]
      - [-97.6062295644, -0.0409587720181]
      - [-64.5656737821, -0.0328352713389]
      - [-66.6132105122, -0.0298885370434]
      - [-73.4082213813, -0.0356423796013]
      - [-73.8032671999, -0.0326506355268]
      - [-85.4048059529, -0.0419347933064]
      - [-94.4919515281, -0.0420884799919]
      - [-74.6345141327, -0.0305246099003]
      - [-73.1239208611, -0.0309294525706]
      - [-73.8603216028, -0.0319083346377]
      - [-94.1614870398, -0.039477575866]
      - [-80.557728371, -0.0347230033941]
      - [-62.4281400934, -0.0327384851656]
      - [-64.6401797924, -0.0298646202493]
      - [-60.4196641668, -0.030247848903]
      - [-72.211424155, -0.0340729643433]
      - [-58.8684393909, -0.0330906417952]
      - [-82.9021770671, -0.0393367821099]
      - [-95.0414299293, -0.0417714540804]
      - [-68.3024892048, -0.0322628591727]
      - [-94.3916702047, -0.0389969326094]
      - [-78.4095353798, -0.035781672743]
      - [-70.0404901718, -0.0347472376924]
      - [-71.0203558803, -0.0353261574434]
      - [-65.2875720871, -0.0336060549556]
      - [-71.7993214524, -0.0389733740559]
      - [-90.6473607299, -0.035425655394]
      - [-71.259497156, -0.0393502349677]
      - [-67.5625097212, -0.0342957473863]
      - [-68.7505985225, -0.0311884640398]
      - [-88.1678953195, -0.0378306515593]
      - [-71.7349657838, -0.0333361466281]
      - [-68.3188031028, -0.0312041711485]
      - [-72.7039442612, -0.0391670139422]
      - [-83.2814158399, -0.0366092480351]
      - [-55.146528857, -0.0331569177657]
      - [-71.5055825746, -0.0314301189373]
      - [-68.1609953494, -0.0302543039544]
      - [-73.4633077108, -0.0364983787942]
      - [-61.895029798, -0.033476818562]
      - [-75.1559662426, -0.0347460752124]
      - [-83.6719455945, -0.039026514339]
      - [-95.5878016133, -0.0409452802099]
      - [-90.5842044949, -0.0400315682973]
      - [-75.5923051711, -0.0395542744726]
      - [-81.7039316159, -0.0356854899462]
      - [-66.2158454372, -0.0313091518113]
      - [-73.0963594594, -0.031690392415]
      - [-72.5792325639, -0.0334329595109]
      - [-57.0318027487, -0.0339436501328]
      - [-83.5748510369, -0.0406926113134]
      - [-62.1949034526, -0.0328207730114]
      - [-69.2671952475, -0.0359740698755]
      - [-92.3016292795, -0.0391805196308]
      - [-56.4960629817, -0.03062622559]
      - [-82.6500805251, -0.0356520428593]
      - [-72.2290106394, -0.0353495189426]
      - [-88.2350340792, -0.036985067735]
      - [-85.4918108718, -0.0359816045087]
      - [-71.681728412, -0.0356326462004]
      - [-78.7950943662, -0.0330757999428]
      - [-68.4892117041, -0.0337614789836]
      - [-63.2974650909, -0.0302596429835]
      - [-66.4251483722, -0.0342482619583]
      - [-58.1182063243, -0.0310767089241]
      - [-68.1203908476, -0.0350158635018]
      - [-72.3892086048, -0.0323876852904]
      - [-78.2898397946, -0.0348930287027]
      - [-79.008171203, -0.0396304738062]
      - [-63.1681664929, -0.0334082872445]
      - [-72.2377745044, -0.030879905277]
      - [-77.4627644669, -0.0407530058044]
      - [-88.7395344503, -0.039644887519]
      - [-76.4701618606, -0.0385017371396]
      - [-69.948505346, -0.0331897987967]
      - [-87.3771425366, -0.0406348347379]
      - [-73.4924894281, -0.0307716335091]
      - [-77.4237014219, -0.0374993307318]
      - [-77.5449518685, -0.0357508954729]
      - [-89.3218969676, -0.0372864501237]
      - [-68.5272975096, -0.0349853570479]
      - [-59.1415596837, -0.031035779541]
      - [-73.3163044391, -0.0352198974169]
      - [-73.4080753616, -0.0321075050914]
      - [-73.3155073535, -0.0388383715099]
      - [-89.9138248435, -0.0406838806948]
      - [-67.136623215, -0.0345840638627]
      - [-71.0913415725, -0.0358567299836]
      - [-92.4541119378, -0.0403045336059]
      - [-95.8551507417, -0.039574829421]
      - [-66.2226003057, -0.0384954038382]
      - [-69.4919159184, -0.0315149645934]
      - [-78.2242729051, -0.0383055766141]
      - [-78.2692494069, -0.0319068562895]
      - [-70.6093158656, -0.0363173236629]
      - [-63.8595844478, -0.0332333443951]
      - [-75.718510843, -0.0354268494286]
      - [-73.6056188695, -0.0329698089097]
      - [-60.0402121446, -0.0322124206139]
      - [-68.7975590514, -0.0342409915693]
      - [-61.9821482588, -0.0347144560827]
      - [-85.1396980494, -0.0377044537629]
      - [-75.7804117143, -0.0352248732789]
      - [-67.6681123203, -0.0326651258524]
      - [-70.1403952943, -0.0331846682227]
      - [-56.5922829204, -0.0311290191545]
      - [-69.5301258935, -0.0388150882333]
      - [-71.9010224797, -0.0357435698139]
      - [-64.7529002191, -0.0373348614981]
      - [-95.7847043765, -0.0388648902985]
      - [-69.1326951868, -0.0352460421979]
      - [-81.3261940773, -0.0384804834606]
      - [-83.2211067774, -0.0394293552394]
      - [-62.2846260772, -0.0333737251433]
      - [-70.2020598298, -0.0315425524591]
      - [-66.03484064, -0.0338679524167]
      - [-60.1944262814, -0.0311277476658]
      - [-65.0209410129, -0.0300773186402]
      - [-73.9532742548, -0.0307907815212]
      - [-100.73702831, -0.0428342682328]
      - [-63.5703599689, -0.0368773108715]
      - [-77.4217392467, -0.0379358259784]
      - [-85.9701109227, -0.0388356361335]
      - [-58.9293749764, -0.0329685057681]
      - [-70.5838452623, -0.032019239318]
      - [-69.9077185793, -0.0386438220024]
      - [-71.3384134867, -0.0399952005756]
      - [-85.0759131458, -0.0353057116147]
      - [-77.1868827901, -0.0410491229986]
      - [-62.7739323953, -0.0304100790204]
      - [-70.7511712181, -0.0320695955919]
      - [-69.5212771749, -0.0322635721368]
      - [-67.0754433736, -0.0396748269103]
      - [-70.2621639458, -0.0342427232366]
      - [-71.2723359352, -0.0336295466205]
      - [-81.3086383185, -0.0352221042089]
      - [-73.9707357697, -0.0335775820121]
      - [-79.8598452146, -0.0396124853002]
      - [-88.0196622676, -0.0391910327112]
      - [-96.8752475423, -0.0394171630534]
      - [-72.657890982, -0.0357950942771]
      - [-66.2496023262, -0.0373936454806]
      - [-65.8070071381, -0.033771721571]
      - [-73.2329047946, -0.0376862926443]
      - [-55.6999429429, -0.0300108445336]
      - [-66.8264070699, -0.0295915755783]
      - [-76.3621431698, -0.0363116555772]
      - [-84.2465795203, -0.0381645178158]
      - [-82.8691297369, -0.0354981091389]
      - [-70.7620214757, -0.0367268912245]
      - [-79.1419434543, -0.0336796444826]
      - [-70.9533713186, -0.0349089578722]
      - [-71.2761278847, -0.0346377278226]
      - [-60.0040295021, -0.0330122081077]
      - [-79.22897897, -0.0391487363268]
      - [-87.9018895444, -0.0415128387193]
      - [-79.2934527961, -0.0383752973321]
      - [-78.2904735587, -0.0362966709161]
      - [-75.6500598506, -0.0356892477071]
      - [-76.7837052002, -0.040448658862]
      - [-63.8531092275, -0.0297886706071]
      - [-90.5986799399, -0.039133307574]
      - [-63.0200250719, -0.0323904885629]
      - [-90.6079482818, -0.0397581515109]
      - [-63.935475399, -0.0328598850295]
      - [-67.4834759444, -0.0320008714076]
      - [-74.6670306745, -0.0338208082214]
      - [-69.7307350721, -0.0374248670645]
      - [-72.6195327462, -0.0342757510093]
      - [-83.2644917351, -0.0367802978964]
      - [-65.4603551812, -0.0385094252664]
      - [-66.9502450064, -0.0322741594888]
      - [-76.0123675816, -0.0410775677385]
      - [-85.0854129163, -0.0396994823914]
      - [-70.7459372878, -0.0349514951203]
      - [-79.0833183288, -0.0343613604996]
      - [-66.9759748522, -0.034205613669]
      - [-71.766108033, -0.0325661075293]
      - [-63.9527816506, -0.0314200343638]
      - [-82.7766865576, -0.0356636312838]
      - [-73.7270984204, -0.0348748264801]
      - [-78.7424584239, -0.0347958635925]
      - [-68.8881915044, -0.0330275305011]
      - [-86.6524003901, -0.0399017645273]
      - [-80.2896788397, -0.0381083878897]
      - [-80.9763629728, -0.0403581157224]
      - [-74.5055614343, -0.0360390969256]
      - [-74.0082309479, -0.0329638389738]
      - [-67.7660392265, -0.0337750607159]
      - [-78.9774044682, -0.037471258126]
      - [-68.5935693468, -0.0304431874903]
      - [-90.9825939075, -0.0364267173394]
      - [-65.3170007293, -0.0366683720185]
      - [-82.0967358173, -0.0410423139791]
      - [-74.2967589603, -0.0342555884143]
      - [-71.844473293, -0.0345740803611]
      - [-70.6486654626, -0.0381653598174]
      - [-67.6962895368, -0.0322137692766]
      - [-62.980113348, -0.036603739734]
      - [-72.5393613918, -0.0348715346285]
      - [-63.5298698016, -0.0315864573788]
      - [-60.198409093, -0.030827780628]
      - [-73.3970261828, -0.0300284629956]
      - [-56.7778646411, -0.0324049817596]
      - [-69.767753592, -0.037192295398]
      - [-69.8035009315, -0.0315240267784]
      - [-84.9684342468, -0.038247638022]
      - [-70.7085707121, -0.0327887212802]
      - [-64.976087434, -0.0323804172071]
      - [-75.5823487944, -0.0396293883431]
      - [-62.5416402719, -0.035278418917]
      - [-77.8058058392, -0.0394785288572]
      - [-73.7175147418, -0.0322686251413]
      - [-83.5852971265, -0.0395407732264]
      - [-72.1952802771, -0.0322815907761]
      - [-69.4093120687, -0.0353207134004]
      - [-79.2620901272, -0.0401326236829]
      - [-73.2457148836, -0.036722854274]
      - [-70.74123395, -0.0375274398454]
      - [-62.3272029197, -0.0333900895237]
      - [-60.6563881794, -0.0337074562705]
      - [-75.3673580864, -0.0334395213307]
      - [-61.801425261, -0.03125424856]
      - [-101.324795482, -0.0419451111629]
      - [-78.4921215307, -0.0341544308338]
      - [-72.5831084224, -0.0316251440243]
      - [-61.7039678243, -0.0328583363637]
      - [-67.6033681057, -0.0333110353329]
      - [-54.6135316885, -0.0314871118876]
      - [-85.4929495861, -0.0390620790762]
      - [-71.02855861, -0.0353884758585]
      - [-69.2688536821, -0.0317168149276]
      - [-90.9895146092, -0.0393982928155]
      - [-77.598343145, -0.0314332500102]
      - [-93.0022578094, -0.0403913319403]
      - [-62.4966938313, -0.0321105117527]
      - [-63.7871676604, -0.0316589989215]
      - [-68.1490500304, -0.0353358011482]
      - [-66.160617828, -0.035536693968]
      - [-76.9954078925, -0.0360181283156]
      - [-85.0213836173, -0.0405799383335]
      - [-80.6590189203, -0.0378640824238]
      - [-71.1077972255, -0.038542878188]
      - [-94.300490938, -0.0412798046314]
      - [-84.9587314854, -0.0389891865341]
      - [-66.9109501557, -0.0326694177885]
      - [-90.8255757893, -0.041718724038]
      - [-86.7175772012, -0.0381350073612]
      - [-61.1212302642, -0.0314535415008]
      - [-64.6071457778, -0.0321375836365]
      - [-85.4266814703, -0.0409782042561]
      - [-72.1590314941, -0.03925298257]
      - [-62.7203322531, -0.0332259602096]
      - [-61.9672682063, -0.0330805795777]
      - [-80.3178981576, -0.0383266296151]
      - [-60.8056527378, -0.0315889884817]
      - [-84.3639772441, -0.0390555409497]
      - [-66.0500583615, -0.0329285554877]
      - [-71.992417504, -0.0357488816857]
      - [-68.2244291194, -0.0338099488255]
      - [-70.8648257229, -0.0314801977006]
      - [-68.2863400886, -0.0329627491456]
      - [-64.6200622798, -0.0341110408825]
      - [-78.6218343312, -0.0321336211709]
      - [-78.9275957321, -0.0361830707909]
      - [-81.1292244731, -0.0364245950155]
      - [-73.2109364495, -0.0380384396502]
      - [-71.5419029403, -0.0383527030929]
      - [-76.1827599676, -0.0337908239277]
      - [-73.2107935809, -0.0342737132298]
      - [-80.8242032604, -0.0343253294763]
      - [-82.0121634887, -0.0386597221054]
      - [-70.3949929199, -0.0361004157846]
      - [-70.4987662657, -0.032593971771]
      - [-65.5671021035, -0.0355402925348]
      - [-71.2075496773, -0.0354154248342]
      - [-68.9320568096, -0.0326746177133]
      - [-59.8646921023, -0.0305940311099]
      - [-60.5110849304, -0.0298719987356]
      - [-73.2950921333, -0.0333916610842]
      - [-62.8514034657, -0.0317690714918]
      - [-80.1972863419, -0.0346532974824]
      - [-78.3757594276, -0.0341885059721]
      - [-77.9560647144, -0.0331387784272]
      - [-58.9886232411, -0.0327248965689]
      - [-80.4412935184, -0.0378759462846]
      - [-73.2130722064, -0.0414314559044]
      - [-96.8028038603, -0.0407995260062]
      - [-87.9471632503, -0.0353339318668]
      - [-85.6191611862, -0.0379942307641]
      - [-66.025051592, -0.0319350538305]
      - [-65.6627007775, -0.0377342542616]
      - [-66.9691367985, -0.0357431258958]
      - [-70.5204594361, -0.0317455118463]
      - [-73.3562487087, -0.0347165793409]
      - [-71.7584710076, -0.0321724820116]
      - [-73.500896625, -0.0319665633516]
      - [-90.3933104125, -0.0390793583416]
      - [-70.7817242649, -0.0399581332263]
      - [-72.1443935437, -0.0349817513604]
      - [-64.9570609906, -0.0329477152362]
      - [-85.4685643477, -0.0415855506544]
      - [-68.4251914073, -0.0313112970087]
      - [-63.107834504, -0.0369200292282]
      - [-84.0658370496, -0.0419089749437]
      - [-84.4262027654, -0.0334080603293]
      - [-60.9641638141, -0.032548472143]
      - [-91.7671674023, -0.0376001101889]
      - [-70.6559678871, -0.0356617167756]
      - [-72.3862591285, -0.032947418671]
      - [-68.108038232, -0.0393072124547]
      - [-69.729306207, -0.0410816611546]
      - [-62.0899172769, -0.0373043627073]
      - [-57.3871528347, -0.0297553081876]
      - [-70.1831293132, -0.0384178461165]
      - [-69.0336150565, -0.0328530979492]
      - [-61.8549655117, -0.0309476549083]
      - [-93.3065770025, -0.0401417698722]
      - [-70.3761094914, -0.033790297803]
      - [-69.9336506829, -0.0358850061641]
      - [-85.1287562431, -0.0408294901237]
      - [-71.0539286071, -0.031308919563]
      - [-64.4281448414, -0.0323655892302]
      - [-55.9862416789, -0.0311662974745]
      - [-62.949987048, -0.0325505196571]
      - [-94.8071354125, -0.0416693371458]
      - [-86.6015746975, -0.040189251575]
      - [-59.6352635264, -0.032011529141]
      - [-89.9697981806, -0.0407199561334]
      - [-71.5716116826, -0.0308635176775]
      - [-90.9210481618, -0.0389360041687]
      - [-60.0713393494, -0.0345910082374]
      - [-80.8760651171, -0.0346097228529]
      - [-81.6639565537, -0.0393962293458]
      - [-67.3850605941, -0.0297007808878]
      - [-81.0581628699, -0.0355878407848]
      - [-92.5238208893, -0.039349109664]
      - [-83.9198971078, -0.0364851630392]
      - [-61.1462896344, -0.0346499996105]
      - [-58.2411767758, -0.0310565511803]
      - [-89.0265633265, -0.0396966307276]
      - [-84.7275086813, -0.0373311661698]
      - [-84.2874281181, -0.0381473448899]
      - [-62.856843628, -0.0334144010164]
      - [-89.1208185793, -0.039544648071]
      - [-91.1394072784, -0.0392063377148]
      - [-90.9244929524, -0.0403198799069]
      - [-83.1353463363, -0.0363872660503]
      - [-70.4675485673, -0.036319399299]
      - [-61.2534572791, -0.0312125083967]
      - [-50.4950143474, -0.0309383749351]
      - [-74.0543425405, -0.0412252452643]
      - [-88.2501926432, -0.0406135468772]
      - [-67.1091315156, -0.0368846432358]
      - [-75.6801887809, -0.0318714551951]
      - [-63.7048750455, -0.0354935122273]
      - [-69.5235540123, -0.0329267820622]
      - [-89.7145519436, -0.0412176028518]
      - [-89.0538932639, -0.0380564878235]
      - [-70.4611258601, -0.0401792259016]
      - [-86.5090122839, -0.0354692162989]
      - [-79.4161444142, -0.0349953780911]
      - [-72.8305395998, -0.0331748070008]
      - [-85.7455692232, -0.0385154848301]
      - [-65.4429249985, -0.0367507506669]
      - [-71.2435804449, -0.0351698308716]
      - [-66.6687878976, -0.0310716248487]
      - [-84.4503358769, -0.0346942717063]
      - [-77.2639622087, -0.0315839326868]
      - [-72.4398624037, -0.0373522538582]
      - [-77.3188166131, -0.0421051213572]
      - [-80.1759138773, -0.0344539928448]
      - [-73.8870339418, -0.0417845637095]
      - [-83.1440521209, -0.0358369742446]
      - [-61.2275711212, -0.033515334274]
      - [-79.9272025152, -0.0391859718187]
      - [-59.3966189971, -0.0319361752425]
      - [-70.1948664156, -0.035197279529]
      - [-85.6561850118, -0.0390679795732]
      - [-79.9807015972, -0.0389295906575]
      - [-84.3942579632, -0.0355677087886]
      - [-70.2983961866, -0.0326691413195]
      - [-79.4040160969, -0.0354792119315]
      - [-72.2603329032, -0.0368146088996]
      - [-67.3065174112, -0.0341573145054]
      - [-79.6783229235, -0.0323757967991]
      - [-60.5886044454, -0.0316082790605]
