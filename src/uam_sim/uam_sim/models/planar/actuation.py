"""The planar model's actuation: what its base controller commands and its rotors apply."""

from __future__ import annotations

from typing import NamedTuple


class Thrust(NamedTuple):
    """The hover command of one step (the fields of uam_sim.topics.THRUST)."""

    u1: float    # thrust along the body z axis [N]
    u2: float    # torque on the base [N m]
