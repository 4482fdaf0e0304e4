"""Unit tests: pure math, controllers, scenarios and scoring on synthetic data. They run
with no ROS package importable: when pytest runs only this folder, importing one fails
the test that tried, so a ROS dependency creeping into the core is caught here."""

from __future__ import annotations

import importlib.abc
import sys
from pathlib import Path

import pytest

ROS_PACKAGES = ('rclpy', 'rcl_interfaces', 'rosidl_runtime_py', 'rosidl_parser', 'builtin_interfaces', 'std_msgs',
                'rosgraph_msgs', 'uam_interfaces', 'ament_index_python', 'rpyutils')
HERE = Path(__file__).resolve().parent


class RosBlocker(importlib.abc.MetaPathFinder):
    """Refuses every ROS package, as on a machine without ROS."""

    def find_spec(self, name, path=None, target=None):
        if name.split('.')[0] in ROS_PACKAGES:
            raise ModuleNotFoundError(f'{name}: ROS is not importable in the unit tests', name=name)
        return None


def pytest_configure(config: pytest.Config) -> None:
    only_unit = all(HERE in Path(arg.split('::')[0]).resolve().parents or Path(arg).resolve() == HERE
                    for arg in config.args)
    if not only_unit:
        return
    loaded = sorted(name for name in sys.modules if name.split('.')[0] in ROS_PACKAGES)
    if loaded:
        raise pytest.UsageError(f'ROS modules loaded before the unit tests started: {", ".join(loaded)}')
    sys.meta_path.insert(0, RosBlocker())
