"""fairsep Monte Carlo campaigns: seeded dispersions on Dask, statistics, reports, refly on ROS."""
