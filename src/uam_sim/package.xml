<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>uam_sim</name>
  <version>0.1.0</version>
  <description>Plant of the aerial manipulator: coupled free-floating UAV + planar arm dynamics, Dryden wind, end-effector impulses, sensor noise, PID hover; numpy core and thin rclpy nodes.</description>
  <maintainer email="uam-sim@example.org">uam-sim maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <!-- uam/markers of uam export and the live view (uam_sim/recording/standard.py) -->
  <exec_depend>visualization_msgs</exec_depend>
  <!-- /tf of the standard_topics node where it is installed (it has no wheel on PyPI) -->
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>uam_interfaces</exec_depend>
  <exec_depend>ament_index_python</exec_depend>

  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-numba</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-rosbags-pip</exec_depend>
  <exec_depend>python3-foxglove-sdk-pip</exec_depend>

  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-pinocchio</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
