"""Gymnasium environments over the aerial manipulator's plant (docs/learning.md), registered by id:

    uam/Scenario-v0          any scenario file (`scenario=`, default fig08_vel), any action mode
    uam/VelocityCircle-v0    fig08_vel: the velocity-level CLIK's circle, a residual joint rate
    uam/AccelerationCircle-v0  fig12_acc: the acceleration level's circle, a residual joint acceleration
    uam/VelocityPush-v0      fig10_vel_impulse: the velocity level's push, a residual joint rate

`gymnasium.make(id, **kwargs)` builds a UamEnv (uam_gym.env), `gymnasium.make_vec(id, n)` the vector
environment of as many realizations on the batched engine (uam_gym.vector)."""

from __future__ import annotations

import gymnasium

from uam_gym.spaces import ACTIONS, EnvParams

ENVIRONMENTS = {
    'uam/Scenario-v0': {},
    'uam/VelocityCircle-v0': {'scenario': 'fig08_vel', 'action': 'residual_rate'},
    'uam/AccelerationCircle-v0': {'scenario': 'fig12_acc', 'action': 'residual_acceleration'},
    'uam/VelocityPush-v0': {'scenario': 'fig10_vel_impulse', 'action': 'residual_rate'},
}

for _id, _kwargs in ENVIRONMENTS.items():
    if _id not in gymnasium.registry:
        gymnasium.register(_id, entry_point='uam_gym.env:UamEnv', vector_entry_point='uam_gym.vector:UamVectorEnv',
                           kwargs=_kwargs)

__all__ = ['ACTIONS', 'ENVIRONMENTS', 'EnvParams']
