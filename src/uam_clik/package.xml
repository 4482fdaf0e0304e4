<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>uam_clik</name>
  <version>0.1.0</version>
  <description>Closed-loop inverse kinematics for the aerial manipulator: velocity level with the Generalized Jacobian and acceleration level; numpy core and a thin rclpy node.</description>
  <maintainer email="uam-sim@example.org">uam-sim maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>uam_interfaces</exec_depend>
  <exec_depend>uam_sim</exec_depend>

  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-numba</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
