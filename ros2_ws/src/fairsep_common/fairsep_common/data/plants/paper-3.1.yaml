# Zhong, Fan, Wu (Aerospace 2022, 9, 132), section 3.1, exactly as printed.
# Mach 5.6, 21 km. Subsystem 1 = with fairing, subsystem 2 = without.
# State order x = [omega_z (rad/s), alpha (rad)] (not eq. 10's [alpha, omega_z]: every printed
# matrix has row 2 = alpha_dot = omega_z - a4 alpha). Input u = delta_e (rad).
# Sign variant: A(1,2) = +23.7567 / +9.2644 as printed in 3.1 (statically unstable airframe).
name: paper-3.1
source: "Zhong, Fan, Wu 2022, section 3.1"
state_order: [omega_z, alpha]
input_order: [delta_e]
modes:
  - name: with_fairing
    A: [[-0.3563, 23.7567], [1.0, -0.0955]]
    B: [[-25.4341], [0.0]]
  - name: without_fairing
    A: [[-0.3632, 9.2644], [1.0, -0.2039]]
    B: [[-74.0901], [-0.0355]]
