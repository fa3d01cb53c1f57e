"""fairsep_common: shared building blocks (phases, plant, design, law, bag module, ROS helpers)."""
