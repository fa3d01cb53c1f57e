<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>fairsep_montecarlo</name>
  <version>0.1.0</version>
  <description>Monte Carlo dispersion campaigns for fairsep: seeded dispersions flown in batches on Dask, per-run table, statistics and report, switching stress, worst runs re-flown through the ROS processes; the montecarlo executable.</description>
  <maintainer email="fairsep@example.com">fairsep developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>fairsep_common</exec_depend>
  <exec_depend>fairsep_sim</exec_depend>
  <exec_depend>fairsep_control</exec_depend>
  <exec_depend>fairsep_analysis</exec_depend>
  <exec_depend>fairsep_bringup</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-dask</exec_depend>
  <exec_depend>python3-distributed</exec_depend>
  <exec_depend>python3-pyarrow</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
