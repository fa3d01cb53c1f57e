"""ROS helpers shared by every fairsep node: topic names and QoS, sim-time stamps, executor."""
