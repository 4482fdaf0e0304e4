"""Find a package's executables the way `ros2 run` does.

`ros2 run PKG EXE` asks the ament index for the prefix of PKG and runs
`<prefix>/lib/PKG/EXE`. Doing the same here proves that a full ROS 2 install
would find our nodes, on machines where the ROS 2 CLI is not installable.
"""

from __future__ import annotations

import os
from pathlib import Path

from ament_index_python.packages import get_package_prefix


def executable_dir(package: str) -> Path:
    """`<prefix>/lib/<package>` as found through the ament index (AMENT_PREFIX_PATH)."""
    return Path(get_package_prefix(package)) / 'lib' / package


def list_executables(package: str) -> list[str]:
    """Names of the executables `ros2 run <package> <TAB>` would offer."""
    folder = executable_dir(package)
    if not folder.is_dir():
        return []
    return sorted(p.name for p in folder.iterdir() if p.is_file() and os.access(p, os.X_OK))


def find_executable(package: str, name: str) -> Path:
    """Path of `ros2 run <package> <name>`; a clear error naming what is missing."""
    path = executable_dir(package) / name
    if not (path.is_file() and os.access(path, os.X_OK)):
        available = ', '.join(list_executables(package)) or 'none'
        raise FileNotFoundError(
            f"no executable '{name}' in package '{package}' ({path}); available: {available}")
    return path
