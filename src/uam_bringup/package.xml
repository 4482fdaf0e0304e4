<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>uam_bringup</name>
  <version>0.1.0</version>
  <description>Starting and judging whole runs of the aerial manipulator: scenario files, the in-process runner, the node-graph launcher, offline scoring of bags, the paper reproduction and the uam command.</description>
  <maintainer email="uam-sim@example.org">uam-sim maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>uam_sim</exec_depend>
  <exec_depend>uam_clik</exec_depend>
  <exec_depend>uam_interfaces</exec_depend>
  <exec_depend>ament_index_python</exec_depend>

  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-mcap-pip</exec_depend>
  <exec_depend>python3-rosbags-pip</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-dask</exec_depend>
  <exec_depend>python3-distributed</exec_depend>
  <exec_depend>python3-pyarrow-pip</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <!-- the Python API's DataFrames (api.py) -->
  <exec_depend>python3-pandas</exec_depend>
  <!-- uam layout (foxglove_layout.py) -->
  <exec_depend>python3-foxglove-sdk-pip</exec_depend>
  <!-- uam animate writes GIFs with matplotlib's PillowWriter -->
  <exec_depend>python3-pil</exec_depend>

  <test_depend>python3-pytest</test_depend>
  <!-- make test spreads the unit tests over the cores, a file per worker -->
  <test_depend>python3-pytest-xdist</test_depend>
  <test_depend>python3-mypy</test_depend>
  <test_depend>python3-psutil</test_depend>
  <test_depend>ruff-pip</test_depend>
  <test_depend>python3-evo-pip</test_depend>
  <test_depend>python3-websockets</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
