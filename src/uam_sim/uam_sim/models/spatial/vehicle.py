"""Vehicle files (config/plants/*.yaml) read into SpatialParams: the fields of SpatialParams, the arm
from its joints or from a URDF (urdf.py), relative to the file."""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from uam_sim.models.spatial.params import SpatialArm, SpatialParams
from uam_sim.models.spatial.urdf import arm_from_urdf
from uam_sim.params import ParameterError, from_mapping, quoted, to_mapping
from uam_sim.yaml_loading import load_yaml


def arm_from_mapping(data: Mapping[str, Any], where: Path | None = None) -> SpatialArm:
    """The arm of a vehicle file's `arm` section: `joints` (a list of ArmJoint mappings) or `urdf` (a
    file, relative to `where`) with `root` and `tip` links, and the mount pose and `ee` either way."""
    data = dict(data)
    if 'urdf' in data:
        path = Path(data.pop('urdf'))
        path = path if path.is_absolute() or where is None else where / path
        root, tip = data.pop('root', None), data.pop('tip', None)
        if not isinstance(root, str) or not isinstance(tip, str):
            raise ParameterError(f'plant.arm: an arm from a URDF needs its root and tip links, got '
                                 f'{quoted((root, tip))}')
        parsed = arm_from_urdf(path.read_text(), root, tip)
        return from_mapping(SpatialArm, {'joints': parsed.joints, 'ee': parsed.ee, **data}, 'plant.arm')
    return from_mapping(SpatialArm, data, 'plant.arm')


def load_vehicle(path: str | Path) -> SpatialParams:
    """A vehicle file of config/plants/ (YAML: the fields of SpatialParams; `arm` as arm_from_mapping reads it)."""
    path = Path(path)
    data = load_yaml(path)
    if not isinstance(data, Mapping):
        raise ParameterError(f'{path}: expected a mapping, got {quoted(data)}')
    data = dict(data)
    arm = data.pop('arm', None)
    vehicle = from_mapping(SpatialParams, data, 'plant')
    if arm is None:
        return vehicle
    if not isinstance(arm, Mapping):
        raise ParameterError(f'plant.arm: expected a mapping, got {quoted(arm)}')
    return dataclasses.replace(vehicle, arm=arm_from_mapping(arm, path.parent))


@functools.lru_cache(maxsize=16)
def vehicle_file(path: str) -> SpatialParams:
    """The vehicle file at `path` read once a process: every node and scoring builds the model again, and the
    run info records the vehicle the model was built from (configuration/run_info.py)."""
    return load_vehicle(path)


def vehicle_mapping(vehicle: SpatialParams) -> dict[str, Any]:
    """`vehicle` as a vehicle file's mapping, its arm as joints (an arm from a URDF as read from it): a file
    of it read by load_vehicle gives `vehicle` back. What a bag records of its vehicle."""
    return to_mapping(vehicle)
