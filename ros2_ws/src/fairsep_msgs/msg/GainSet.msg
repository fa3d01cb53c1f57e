# The certificate a run flies with: LMI state-feedback gains u = K_j x for every mode, the
# common Lyapunov matrices and the independent verification results. Transient-local.
# Matrices are row-major; x = [omega_z, alpha] unless state_order says otherwise (with integral
# action [omega_z, alpha, alpha_integral]: see integrator_* below).

std_msgs/Header header        # stamp: sim time at which the controller adopted this gain set
string id                     # content hash of the gain set as flown: the design and the
                              # operating points (x_trim, u_trim, trim_* grids) it is flown about
string[] mode_names           # mode j -> name, e.g. ["with_fairing", "without_fairing"]
string[] state_order          # names of the state components, e.g. ["omega_z", "alpha"]
uint32 n_states               # n
uint32 n_inputs               # m
float64[] gains               # K_j stacked mode-major, each m x n row-major [rad per state unit]
float64[] p                   # common Lyapunov matrix P = W^-1, n x n row-major
float64[] w                   # W, n x n row-major
bool has_region               # a pole region C(d, r) was imposed
float64 region_d              # d: disk C(d, r) has centre -d - r [1/s]
float64 region_r              # r: radius of the disk [1/s]
float64 decay_rate            # certified V decay rate 2d: V(t) <= V(0) exp(-decay_rate t) [1/s]
float64[] x_trim              # operating points x0_j [rad/s, rad], n per mode (fixed), or with
                              # a trim schedule n per (mode, Mach node, q node), mode-major;
                              # n = n_states without the integrator (omega_z, alpha)
float64[] u_trim              # operating points u0_j (trim elevator) [rad], m per mode, or m per
                              # (mode, Mach node, q node) with a schedule
                              # the law flown: u = sat(u0_c + K_j z), z = [x - x0_c, xi], with
                              # (x0_c, u0_c) the point of the airframe's configuration c,
                              # bilinear in the state's (mach, dynamic_pressure) when scheduled
float64[] trim_mach           # Mach nodes of the trim schedule (empty: fixed operating points)
float64[] trim_dynamic_pressure  # dynamic-pressure nodes of the trim schedule [Pa] (empty: fixed)
float64 u_limit               # elevator saturation applied by the controller [rad]
float64 u_max                 # elevator limit guaranteed on the invariant ellipsoid [rad]; 0 = none
string theorem                # "1", "2", "3", "4" or "4-corrected"
string formulation            # which formulation, e.g. "paper eq. 27 as printed"
string plant                  # plant preset name or file
string solver                 # e.g. "CLARABEL"
string solver_status          # solver's own status string
float64 solve_time            # solver time [s]
string status                 # "certified" or "uncertified"
string[] check_names          # independent verification checks
bool[] check_passed           # whether each check passed
float64[] check_margins       # margin of each check (positive = satisfied) [-]
# Mismatch certificate (docs/mismatch.md): plant mode i flown with the gains of mode j != i.
# Empty arrays = not computed (a gains file written before it existed).
uint32[] mismatch_plant_modes   # i of each mismatched pair (1-based)
uint32[] mismatch_gain_modes    # j of each mismatched pair (1-based)
float64[] mismatch_growth_rates # beta_ij: V = x^T P x grows at most like exp(beta_ij t) [1/s]
float64 mismatch_window_factor  # V grows by at most this factor over tau_max [-] (e; 0 = none)
float64 mismatch_required_window_s  # window certified by --mismatch-window [s] (0 = none)
string design_id              # id of the design alone, as in its gains file (gain_set.id):
                              # matches the bag to the file; id above covers the points too
# Integral action and the envelope-robust certificate (docs/synthesis.md). Empty strings and
# zeros: none (the paper's designs; bags recorded before these fields existed).
string integrator_state       # name of the integral state xi in state_order, "" = no integrator
float64 integrator_period     # T of xi_{k+1} = xi_k + T (alpha_k - alpha0_c) [s]; 0 = none
string integrator_rule        # anti-windup and reset rule flown (fairsep_common.control_law)
bool has_lmi_region           # an LMI region (decay + damping sector) was certified
float64 region_decay          # every closed-loop pole has Re < -region_decay [1/s]
float64 region_sector_half_angle_deg  # damping sector half angle theta: zeta >= cos(theta) [deg]
string envelope_id            # envelope (vertex file) the design is certified over, "" = a plant
string envelope_sha256        # SHA-256 of that file (hex): the re-check refuses another file
