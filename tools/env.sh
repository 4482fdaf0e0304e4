# Source this file to use the workspace in a shell: `source tools/env.sh`.
# It activates the virtual environment and the colcon install, and keeps DDS
# traffic on this host. Run tools/bootstrap.sh first (the Makefile does).
_uam_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# shellcheck disable=SC1091
source "$_uam_root/.venv/bin/activate"
export AMENT_PREFIX_PATH="$_uam_root/.venv${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
# shellcheck disable=SC1091
source "$_uam_root/install/setup.bash"
export RMW_IMPLEMENTATION=${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}
export ROS_AUTOMATIC_DISCOVERY_RANGE=${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}
export UAM_ROOT="$_uam_root"
export PATH="$_uam_root/bin:$PATH"
unset _uam_root
