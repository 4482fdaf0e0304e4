"""The installed packages work from any directory: `uam` finds the scenarios that colcon
installed into uam_bringup's share directory through the ament index (uam_bringup.configuration.paths)."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

from ament_index_python.packages import get_package_share_directory

from uam_bringup.analysis.report import PAPER_SCENARIOS
from uam_bringup.running.executables import find_executable

ROOT = Path(__file__).resolve().parents[2]


def uam_elsewhere(cwd: Path, *args: str) -> subprocess.CompletedProcess:
    """The installed `uam` (lib/uam_bringup/uam, what `ros2 run uam_bringup uam` starts) in a
    directory that is no checkout, with UAM_ROOT unset."""
    env = {key: value for key, value in os.environ.items() if key != 'UAM_ROOT'}
    return subprocess.run([str(find_executable('uam_bringup', 'uam')), *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=120)


def test_uam_lists_and_finds_the_installed_scenarios_from_another_directory(tmp_path):
    installed = Path(get_package_share_directory('uam_bringup')) / 'config' / 'scenarios'
    listed = uam_elsewhere(tmp_path, 'run', '--list')
    assert listed.returncode == 0, listed.stderr
    # every scenario file of the checkout, installed: the paper's and the rest
    assert [line.split()[0] for line in listed.stdout.splitlines()] == sorted(
        path.stem for path in (ROOT / 'config' / 'scenarios').glob('*.yaml'))
    assert set(PAPER_SCENARIOS) <= {line.split()[0] for line in listed.stdout.splitlines()}
    unknown = uam_elsewhere(tmp_path, 'run', 'nope')
    assert unknown.returncode == 2 and f"no scenario 'nope' in {installed}; known: fig07_vel_open" in unknown.stderr
    # A scenario by name (the URDF of its plant needs no ROS graph), and by a file's path.
    by_name = uam_elsewhere(tmp_path, 'urdf', 'fig13_acc_3dof')
    by_path = uam_elsewhere(tmp_path, 'urdf', str(ROOT / 'config' / 'scenarios' / 'fig13_acc_3dof.yaml'))
    assert by_name.returncode == by_path.returncode == 0, by_name.stderr + by_path.stderr
    assert by_name.stdout == by_path.stdout and '<joint name="joint_3"' in by_name.stdout
    assert not any(tmp_path.iterdir())


def test_the_whole_config_folder_is_installed():
    installed = Path(get_package_share_directory('uam_bringup')) / 'config'
    checkout = sorted(path.relative_to(ROOT / 'config') for path in (ROOT / 'config').rglob('*') if path.is_file())
    assert sorted(path.relative_to(installed) for path in installed.rglob('*') if path.is_file()) == checkout
    assert {'campaigns/paper_claims.yaml', 'foxglove/uam.json', 'fastdds/graph.xml', 'plant.yaml'} <= set(
        map(str, checkout))
