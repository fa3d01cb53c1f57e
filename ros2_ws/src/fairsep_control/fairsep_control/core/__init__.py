"""ROS-free control core: plants, LMI synthesis, certificates, control law."""
