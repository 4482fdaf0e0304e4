"""Metrics of a run over its recorded topics (plain numpy; the same arrays come from the
in-process runner and from a bag).

The end-effector error is e(t_k) = ||x_e,des(t_k) - x_e(t_k)||, the true end-effector
position of the state against the reference, matched by step (both are stamped
with the step's simulated time). Phases: path [0, T_path), hold [T_path, end], and
after each impulse [start, end].
"""

from __future__ import annotations

import dataclasses

import numpy as np

from uam_bringup.record import Topics
from uam_sim.models.base import PlantModel
from uam_sim.topics import EE_REFERENCE, STATE

THRESHOLD = 0.005      # [m] "below 5 mm" (Sec 5.1.1)
SETTLING_BAND = 1e-4   # [m] "under 0.1 mm" (Sec 5.1.2)


@dataclasses.dataclass(frozen=True)
class ErrorStats:
    max: float
    rmse: float
    mean: float
    median: float
    std: float
    min: float
    fraction_under: float     # share of samples with e < threshold

    @classmethod
    def of(cls, e: np.ndarray, threshold: float = THRESHOLD) -> ErrorStats:
        if len(e) == 0:
            nan = float('nan')
            return cls(nan, nan, nan, nan, nan, nan, nan)
        return cls(float(e.max()), float(np.sqrt(np.mean(e ** 2))), float(e.mean()), float(np.median(e)),
                   float(e.std()), float(e.min()), float(np.mean(e < threshold)))


@dataclasses.dataclass(frozen=True)
class ImpulseResponse:
    start: float              # [s]
    peak: float               # [m]
    peak_time: float          # [s] after the start
    settling_time: float | None   # [s] after the start, after which e stays inside the band; None: never


def ee_error_components(topics: Topics) -> tuple[np.ndarray, np.ndarray]:
    """(steps, x_e,des - x_e: steps x 2, its x and z) over the steps present in both the state and
    the reference."""
    state, reference = topics[STATE.name], topics[EE_REFERENCE.name]
    steps, i, j = np.intersect1d(state['step'], reference['step'], return_indices=True)
    return steps, reference['position'][j] - state['ee_position'][i]


def error_norm(components: np.ndarray) -> np.ndarray:
    """e [m], the norm of x_e,des - x_e over its last axis (one step's components, or steps x axes): the
    one formula of the scored error, which the Gymnasium environment's reward sums (uam_gym)."""
    return np.linalg.norm(components, axis=-1)


def ee_error(topics: Topics) -> tuple[np.ndarray, np.ndarray]:
    """(steps, e) over the steps present in both the state and the reference."""
    steps, components = ee_error_components(topics)
    return steps, error_norm(components)


def impulse_response(t: np.ndarray, e: np.ndarray, start: float, band: float = SETTLING_BAND) -> ImpulseResponse:
    after = t >= start - 1e-12
    ta, ea = t[after] - start, e[after]
    k = int(np.argmax(ea))
    outside = np.nonzero(ea >= band)[0]
    if len(outside) == 0:
        settling = 0.0
    elif outside[-1] == len(ea) - 1:
        settling = None
    else:
        settling = float(ta[outside[-1] + 1])
    return ImpulseResponse(start, float(ea[k]), float(ta[k]), settling)


def base_excursion(topics: Topics, model: PlantModel) -> dict[str, float]:
    """Per base coordinate of the model (Dimensions.pose_tangent, e.g. x, z, pitch; PlantModel.coordinates)
    its largest magnitude `max_abs_<name>`; the drift of the first from start to end; and the largest
    offset of the whole system's CoG from the base CoG along the first axis (the paper's alignment, Sec 4)."""
    coordinates = model.dimensions.pose_tangent
    pose = model.coordinates(topics[STATE.name]['base_pose'])
    cog = topics[STATE.name]['cog_position']
    excursion = {f'max_abs_{name}': float(np.abs(pose[:, i]).max()) for i, name in enumerate(coordinates)}
    if 'roll' in coordinates:
        # A model in space tilts about two axes at once: the planar model's tilt is its max_abs_pitch.
        excursion['peak_tilt'] = peak_tilt(pose[:, coordinates.index('roll')], pose[:, coordinates.index('pitch')])
    return {**excursion, f'{coordinates[0]}_drift': float(pose[-1, 0] - pose[0, 0]),
            'max_cog_offset': float(np.abs(cog[:, 0] - pose[:, 0]).max())}


def peak_tilt(roll: np.ndarray, pitch: np.ndarray) -> float:
    """The largest angle [rad] between the base's z axis and the world's over a run of Z-Y-X angles
    (roll, pitch [rad]; the yaw does not tilt): cos(tilt) = R_zz = cos(roll) cos(pitch), taken in half
    angles, sin^2(tilt/2) = sin^2(roll/2) + cos(roll) sin^2(pitch/2), which keeps small tilts exact."""
    half = np.sin(roll / 2) ** 2 + np.cos(roll) * np.sin(pitch / 2) ** 2
    return float((2 * np.arcsin(np.sqrt(np.clip(half, 0.0, 1.0)))).max())
