# Longitudinal vehicle state, published by the simulator once per control step.
# SI units and radians throughout. The linear control state is x = [omega_z, alpha].

# Active plant configuration (the paper's subsystem index j).
uint8 CONFIG_WITH_FAIRING=1
uint8 CONFIG_WITHOUT_FAIRING=2

std_msgs/Header header        # stamp: simulation time of this state; frame_id: "body"
uint64 step                   # lockstep counter, 0 for the first state of a run
float64 omega_z               # pitch rate [rad/s]
float64 alpha                 # angle of attack [rad]
float64 pitch                 # pitch angle vartheta = theta + alpha [rad]
float64 flight_path_angle     # flight-path angle theta [rad]
float64 speed                 # airspeed V [m/s]
float64 altitude              # altitude H above sea level [m]
float64 downrange             # horizontal distance flown since start [m]
float64 mach                  # Mach number [-]
float64 dynamic_pressure      # q = rho V^2 / 2 [Pa]
float64 delta_e               # actual elevator deflection at the actuator output [rad]
uint8 configuration           # CONFIG_WITH_FAIRING or CONFIG_WITHOUT_FAIRING
uint8 separation_phase        # SeparationEvent phase in force at this state (ARMED = 0 before
                              # t0): a (re)started controller knows the phase from the first
                              # state, before any latched SeparationEvent has arrived
uint64 flown_command_step     # step of the ElevatorCommand flown over the interval ending at this state
bool flown_command_held       # that command was held: the answer to step - 1 was late or missing
