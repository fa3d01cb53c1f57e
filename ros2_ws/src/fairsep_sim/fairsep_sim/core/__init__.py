"""ROS-free flight physics: plant, atmosphere, aerodynamics, separation sequence, integrator."""
