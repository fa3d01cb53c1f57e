# Zhong, Fan, Wu (Aerospace 2022, 9, 132), section 3.2, exactly as printed.
# Mach 5.6, 21 km. Subsystem 1 = with fairing, subsystem 2 = without.
# State order x = [omega_z (rad/s), alpha (rad)]; input u = delta_e (rad).
# Sign variant: A(1,2) = -23.7567 / -9.2644 as printed in 3.2 (stable, lightly damped airframe).
# Norm-bounded uncertainty Delta A_j = D_j F_j E_j with F^T F <= I (printed F_1 = F_2 = I).
name: paper-3.2
source: "Zhong, Fan, Wu 2022, section 3.2"
state_order: [omega_z, alpha]
input_order: [delta_e]
modes:
  - name: with_fairing
    A: [[-0.3563, -23.7567], [1.0, -0.0955]]
    B: [[-25.4341], [0.0]]
    D: [[2.5], [0.01]]
    E: [[0.0, 1.0]]
  - name: without_fairing
    A: [[-0.3632, -9.2644], [1.0, -0.2039]]
    B: [[-74.0901], [-0.0355]]
    D: [[2.0], [0.009]]
    E: [[0.0, 1.0]]
