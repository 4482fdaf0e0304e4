"""Where a run starts: the scenario's `initial` section, and the state and hover command a model
derives from it (its `initial_condition`; the planar one: uam_sim.models.planar.initial_condition)."""

from __future__ import annotations

import dataclasses

import numpy as np

from uam_sim.params import vector


@dataclasses.dataclass(frozen=True)
class InitialParams:
    """Where a run starts: a scenario's `initial` section (docs/controllers.md). The coordinates
    are the x-z plane's, which every model of today moves in (docs/architecture.md, "Plant models")."""

    ee_start: tuple[float, float] = (-0.12941, -0.49902)    # end-effector at t = 0, the path's start [m]
    base_pose: tuple[float, float, float] = (0.0, 0.0, 0.0)  # (x [m], z [m], pitch [rad]) at t = 0
    q: tuple[float, ...] = ()                              # joint angles at t = 0 [rad]; empty: solved
                                                           # for ee_start with the CoGs aligned (Sec 4)

    def __post_init__(self) -> None:
        object.__setattr__(self, 'ee_start', vector('initial.ee_start', self.ee_start, 2))
        object.__setattr__(self, 'base_pose', vector('initial.base_pose', self.base_pose, 3))
        object.__setattr__(self, 'q', vector('initial.q', self.q))


@dataclasses.dataclass(frozen=True)
class InitialCondition:
    """The state a run starts from, at rest, and the base command that holds it there."""

    base_pose: np.ndarray     # the model's base coordinates (Dimensions.base_pose)
    q: np.ndarray             # joint angles [rad]
    actuation: np.ndarray     # the hover command (Dimensions.actuation), the base controller's feed-forward
