<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>uam_gym</name>
  <version>0.1.0</version>
  <description>Gymnasium environments over the aerial manipulator's plant: a residual or direct joint command on the in-process lock-step, and a vector environment on the batched engine; no rclpy.</description>
  <maintainer email="uam-sim@example.org">uam-sim maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>uam_sim</exec_depend>
  <exec_depend>uam_clik</exec_depend>
  <exec_depend>uam_bringup</exec_depend>

  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-gymnasium-pip</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
