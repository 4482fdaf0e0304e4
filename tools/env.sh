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
# numba's on-disk cache of a kernel is keyed by its own file's time stamp, not by the files of the
# kernels it inlines (a model's overloads, compiled_tuples.py): a stale kernel then runs old code.
# One cache folder per version of every file that numba compiles, so a change to any recompiles.
_uam_kernels=$(cd "$_uam_root" && grep -rlE --include='*.py' '^(import|from) numba' src | sort \
  | xargs cat | sha256sum | cut -c1-16)
export NUMBA_CACHE_DIR="$_uam_root/build/numba-cache/$_uam_kernels"
unset _uam_kernels
export PATH="$_uam_root/bin:$PATH"
unset _uam_root
