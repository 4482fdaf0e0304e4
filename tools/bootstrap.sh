#!/usr/bin/env bash
# Make this checkout a working ROS 2 workspace: a virtual environment with the
# pinned wheels of requirements.txt, and the colcon build of src/ in install/.
# Idempotent: each stage runs again only when its inputs changed.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
venv="$root/.venv"
python=${UAM_PYTHON:-python3.11}
cd "$root"

say() { printf 'bootstrap: %s\n' "$*" >&2; }

if ! command -v "$python" >/dev/null 2>&1; then
  say "needs CPython 3.11 (the ROS 2 wheels are built for it): '$python' not found; set UAM_PYTHON"
  exit 1
fi
for tool in gcc g++ make; do
  command -v "$tool" >/dev/null || { say "needs '$tool' to build uam_interfaces (apt-get install build-essential)"; exit 1; }
done

if [ ! -x "$venv/bin/python" ]; then
  say "creating $venv"
  "$python" -m venv "$venv"
fi

stamp_of() { sha256sum "$@" | sha256sum | cut -d' ' -f1; }

req_stamp=$(stamp_of requirements.txt)
if [ "$(cat "$venv/.requirements.stamp" 2>/dev/null)" != "$req_stamp" ]; then
  say "installing requirements.txt"
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r requirements.txt 2> >(grep -v "^WARNING: Location" >&2)
  echo "$req_stamp" > "$venv/.requirements.stamp"
fi

# Python sources are symlinked into install/, so only the files that shape the
# build (manifests, messages, entry points) call for a new colcon build.
build_inputs=$(find src -type f \( -name package.xml -o -name CMakeLists.txt -o -name setup.py \
  -o -name setup.cfg -o -name '*.msg' -o -path '*/resource/*' \) | sort)
# config/ is installed file by file (src/uam_bringup/setup.py) as links to the checkout: a file
# added or removed calls for a build, an edit does not.
config_names=$(find config -type f | sort | sha256sum | cut -d' ' -f1)
build_stamp=$(printf '%s %s\n' "$(stamp_of requirements.txt $build_inputs)" "$config_names" | sha256sum | cut -d' ' -f1)
if [ "$(cat install/.build.stamp 2>/dev/null)" != "$build_stamp" ]; then
  say "building the workspace with colcon"
  mkdir -p log
  (
    # shellcheck disable=SC1091
    source "$venv/bin/activate"
    # rosidl finds its typesupports through the ament index of the wheels' prefix.
    export AMENT_PREFIX_PATH="$venv"
    colcon --log-base log build --symlink-install --base-paths src \
      --build-base build --install-base install \
      > "$root/log/colcon-build.txt" 2>&1 || { tail -n 40 "$root/log/colcon-build.txt" >&2; say "colcon build failed (log/colcon-build.txt)"; exit 1; }
  )
  echo "$build_stamp" > install/.build.stamp
fi
say "ready (source tools/env.sh to use the workspace in a shell)"
