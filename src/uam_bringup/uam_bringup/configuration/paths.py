"""Where the project's files are: the checkout's `config/` (UAM_ROOT, set by tools/env.sh, or the
current directory), else the copy that setup.py installs into uam_bringup's share directory,
found through the ament index, so that an installed workspace works from any directory.

The checkout comes first so that an edited scenario is used without a rebuild (colcon's
`--symlink-install` links the share copy to the checkout anyway).
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from uam_sim.params import ParameterError

SHARE_PACKAGE = 'uam_bringup'    # whose share directory holds config/ (src/uam_bringup/setup.py)
FASTDDS_PROFILE = Path('fastdds') / 'graph.xml'


def repository_root() -> Path:
    """The checkout this command runs from (UAM_ROOT, set by tools/env.sh, or the cwd)."""
    return Path(os.environ.get('UAM_ROOT', os.getcwd()))


def installed_config() -> Path | None:
    """share/uam_bringup/config of the installed package, None without the ament index (no ROS,
    as in the unit tests) or without the package."""
    try:
        from ament_index_python.packages import PackageNotFoundError, get_package_share_directory
    except ImportError:
        return None
    try:
        folder = Path(get_package_share_directory(SHARE_PACKAGE)) / 'config'
    except PackageNotFoundError:
        return None
    return folder if folder.is_dir() else None


def config_dir() -> Path:
    """The checkout's config/ where it has scenarios, else the installed one; the checkout's
    (missing) folder when neither is there, so that a message names where it looked."""
    checkout = repository_root() / 'config'
    if (checkout / 'scenarios').is_dir():
        return checkout
    return installed_config() or checkout


def scenario_dir() -> Path:
    return config_dir() / 'scenarios'


def _named_file(name: str, folder: Path, what: str, prefix: str = '') -> Path:
    """The file `name` names: itself where it is a path (it ends in .yaml or names a folder), else `name`.yaml in
    `folder`; a ParameterError (`prefix` its first words) naming the known names of `what` if there is none."""
    path = Path(name)
    if path.suffix == '.yaml' or path.parent != Path('.'):
        if not path.exists():
            raise ParameterError(f'{prefix}no such file {path}')
        return path
    path = folder / f'{name}.yaml'
    if not path.exists():
        known = ', '.join(sorted(p.stem for p in folder.glob('*.yaml')))
        raise ParameterError(f"{prefix}no {what} '{name}' in {folder}; known: {known}")
    return path


def scenario_path(name: str) -> Path:
    """The file of a scenario: `name` itself where it is a path, else `name`.yaml in the scenario directory."""
    return _named_file(name, scenario_dir(), 'scenario')


def vehicle_path(name: str) -> Path:
    """The vehicle file plant.vehicle names (plant.model: spatial): `name` itself where it is a path, else
    `name`.yaml in config/plants/; absolute either way, so that every node of a run reads the same file."""
    path = _named_file(name, config_dir() / 'plants', 'vehicle', 'plant.vehicle: ')
    if not path.is_file():
        raise ParameterError(f'plant.vehicle: {path} is not a file')
    return path.resolve()


def vehicle_cache() -> Path:
    """Where vehicles a bag recorded are written back when their file is gone or changed
    (configuration/run_info.py): $XDG_CACHE_HOME/uam/vehicles (~/.cache by default), created here; the
    system's temporary folder where that cannot be written."""
    base = Path(os.environ.get('XDG_CACHE_HOME') or Path.home() / '.cache')
    for folder in (base / 'uam' / 'vehicles', Path(tempfile.gettempdir()) / f'uam-vehicles-{os.getuid()}'):
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError:
            continue
        if os.access(folder, os.W_OK):
            return folder
    raise ParameterError(f'plant.vehicle: no folder to write a recorded vehicle to ({base / "uam" / "vehicles"} '
                         f'and {tempfile.gettempdir()} cannot be written)')


def use_installed_fastdds_profile() -> None:
    """Point Fast DDS at the installed discovery profile where the checkout has none: the launcher
    keeps a `FASTDDS_DEFAULT_PROFILES_FILE` that is set already (docs/architecture.md, Start-up)."""
    if 'FASTDDS_DEFAULT_PROFILES_FILE' in os.environ or (repository_root() / 'config' / FASTDDS_PROFILE).is_file():
        return
    installed = installed_config()
    if installed is not None and (installed / FASTDDS_PROFILE).is_file():
        os.environ['FASTDDS_DEFAULT_PROFILES_FILE'] = str(installed / FASTDDS_PROFILE)


def logs_of(bag: Path) -> Path:
    """Where a graph run keeps its node logs and parameter files: beside its bag."""
    return bag.with_name(bag.name + '.logs')
