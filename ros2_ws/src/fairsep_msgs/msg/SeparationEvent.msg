# Phase of the fairing-separation sequence (paper section 2.1). Published reliable and
# transient-local, one message per phase change, so late joiners learn the current phase.

uint8 ARMED=0                 # sequence armed, fairing attached
uint8 BOLT_FIRED=1            # t0: explosive bolts fire, fairing disconnects
uint8 FORWARD_PUSH=2          # t1: forward-push motor drives the fairing along the slideway
uint8 CLEAR_OF_BODY=3         # t2: fairing mostly pulled out (about 0.12 s after t0)
uint8 SAFE_DISTANCE=4         # t3: axial gap equals the body length (about 0.22 s after t0)
uint8 LATERAL_PUSH_DONE=5     # t4: lateral push complete, fairing gone

std_msgs/Header header        # stamp: simulation time at which the phase began
uint8 phase                   # one of the constants above
float64 time_since_bolt       # time since t0 [s]; negative while ARMED
float64 relative_position_x   # fairing position relative to its stowed place, body x (forward) [m]
float64 relative_position_y   # fairing position relative to its stowed place, body y (up) [m]
