# Aerodynamic interference of the separating fairing acting on the vehicle at this step.
# Coefficient increments are dimensionless and referenced to the vehicle's S and L.

std_msgs/Header header        # stamp: simulation time
uint64 step                   # lockstep counter of the state this disturbance acted on
float64 delta_c_l             # lift coefficient increment [-]
float64 delta_c_d             # drag coefficient increment [-]
float64 delta_c_y             # side-force coefficient increment [-]
float64 delta_c_mz            # pitching-moment coefficient increment [-]
float64 moment_z              # disturbance pitching moment q S L delta_c_mz [N m]
float64 bolt_torque           # explosive-bolt pitching torque pulse [N m]
float64[] uncertainty_factor  # F(t) of Delta A = D F E, row-major, |F| <= 1 [-]
uint32 uncertainty_rows       # rows of F (columns of D)
uint32 uncertainty_cols       # columns of F (rows of E)
# The loads' direct contribution to the linear state's rates at this state (docs/mismatch.md,
# "Input-to-state bound"): the rates of [omega_z, alpha] with these loads minus without them,
# everything else (state, elevator, configuration) equal. Nonlinear plant: (q S L delta_c_mz +
# bolt_torque) / J_z and -q S delta_c_l / (m V); linear plant: its w(t). Zero without loads.
float64 state_rate_omega_z    # [rad/s^2]
float64 state_rate_alpha      # [rad/s]
