# Elevator command of the switching controller, one per VehicleState.

uint8 MODE_WITH_FAIRING=1     # gains K_1 (subsystem 1)
uint8 MODE_WITHOUT_FAIRING=2  # gains K_2 (subsystem 2)

std_msgs/Header header        # stamp equals the stamp of the VehicleState this answers
uint64 step                   # step echoed from that VehicleState
float64 delta_e               # commanded elevator deflection after saturation [rad]
float64 delta_e_unsaturated   # K_j x before saturation [rad]
uint8 mode                    # active gain set, MODE_*
bool hold                     # true when the watchdog replaced K_j x by a safe hold command
