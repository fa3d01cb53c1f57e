# Elevator actuator of fairsep (OUR ASSUMPTION: the paper gives no actuator model).
# First-order lag with position and rate limits, typical of a fast electromechanical fin actuator.
description: "first-order lag 20 ms, +-20 deg, +-300 deg/s (fairsep assumption)"
time_constant_s: 0.02
position_limit_deg: 20.0
rate_limit_deg_s: 300.0
