<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>fairsep_analysis</name>
  <version>0.1.0</version>
  <description>Flight analysis of fairsep bags (ROS-free): per-phase metrics, the Lyapunov decay bound, reports and figures, command diffs; the analyze executable.</description>
  <maintainer email="fairsep@example.com">fairsep developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>fairsep_common</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
