cmake_minimum_required(VERSION 3.20)
project(uam_interfaces)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)

# The PyPI ROS 2 wheels export their *__rosidl_generator_py targets with the
# include directories of the machine that built the wheels (/opt/python/...).
# Those paths do not exist here and CMake's generate step rejects them, so point
# every such imported target at this interpreter's Python and NumPy headers.
# On a regular ROS 2 install the paths exist and this block changes nothing.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development NumPy)
get_property(_uam_imported DIRECTORY PROPERTY IMPORTED_TARGETS)
foreach(_target IN LISTS _uam_imported)
  if(_target MATCHES "__rosidl_generator_py$")
    get_target_property(_dirs ${_target} INTERFACE_INCLUDE_DIRECTORIES)
    set(_missing FALSE)
    foreach(_dir IN LISTS _dirs)
      if(NOT EXISTS "${_dir}")
        set(_missing TRUE)
      endif()
    endforeach()
    if(_missing)
      set_target_properties(${_target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES
        "${Python3_INCLUDE_DIRS};${Python3_NumPy_INCLUDE_DIRS}")
    endif()
  endif()
endforeach()

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/UamState.msg"
  "msg/BaseMeasurement.msg"
  "msg/ThrustCommand.msg"
  "msg/JointCommand.msg"
  "msg/EndEffectorReference.msg"
  "msg/ClikStatus.msg"
  "msg/Disturbance.msg"
  "msg/ImpulseRequest.msg"
  "msg/RunEnd.msg"
  DEPENDENCIES std_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
