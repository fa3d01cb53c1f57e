"""fairsep_sim: flight physics and the simulator-side ROS 2 nodes of fairsep."""
