# Health and switching state of the controller, published once per answered state and once
# per separation event received (the simulator's lockstep event handshake waits for the latter).

std_msgs/Header header                  # stamp: time of the state last answered
uint8 active_mode                       # ElevatorCommand.MODE_*
string gain_set_id                      # GainSet.id of the certificate in use
float64 lyapunov_value                  # V = z^T P z over the full state z = [omega_z - omega0_c,
                                        # alpha - alpha0_c (, xi)] in SI [-] (about the point of
                                        # the airframe's configuration c; xi: integrator_state)
bool saturated                          # elevator command was clipped at the limit
bool mode_mismatch                      # active_mode differs from the configuration of the
                                        # state last answered (VehicleState.configuration): the
                                        # gains of one configuration fly the other (docs/mismatch.md)
float64[] integrator_state              # xi [rad s] used for this step's command (before this
                                        # step's update); empty for a design without integrator
                                        # and in a status of a separation event (no command)
                                        # (placed before a uint64: rclpy's CDR aligns an empty
                                        # float64[] to 8, and so does every reader at the uint64)
uint64 late_steps                       # states that arrived later than the stale limit
uint64 missed_steps                     # lockstep counter gaps (states never seen)
uint64 rejected_states                  # NaN, out-of-range or stale states held by the watchdog
uint64 switch_count                     # number of gain switches since start
uint8 separation_phase                  # last SeparationEvent.phase received (ARMED if none)
builtin_interfaces/Time last_switch_time  # sim time of the last switch (zero if none)
uint64 states_answered                  # states answered since this controller started (drops
                                        # to a small value at a restart: analyze counts restarts)
uint64 refused_foreign                  # state/separation messages refused: not from the simulator
uint64 refused_out_of_order             # ... refused: publication sequence number not increasing
uint64 refused_phase                    # ... refused: phase out of order, or disagreeing with the
                                        # state's configuration (fairsep_common.integrity)
