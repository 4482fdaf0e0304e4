"""The base-controller interface: what holds the base while the CLIK moves the arm (the paper's
PID hover, Eq 2), one command per step (docs/architecture.md, "Plant models")."""

from __future__ import annotations

from typing import NamedTuple, Protocol

import numpy as np

from uam_sim.vectors import Vector


class BaseCommand(NamedTuple):
    """A base controller's command of one step: the fields of uam_sim.topics.THRUST."""

    actuation: np.ndarray   # the model's actuation (Dimensions.actuation; planar: U1 [N], U2 [N m])


class HoverController(Protocol):
    """A stateful base controller: one `update` per step, in step order, with that step's base state."""

    def update(self, base_pose: Vector, base_twist: Vector, dt: float) -> BaseCommand:
        """The command of this step for the base pose and twist (the model's coordinates)."""
