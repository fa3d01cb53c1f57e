"""fairsep_bringup: orchestration (scenario runs, recorder, bag recovery, replay)."""
