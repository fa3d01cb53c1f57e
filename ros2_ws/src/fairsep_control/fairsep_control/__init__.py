"""fairsep_control: LMI gain synthesis, the switching control law and the controller node."""
