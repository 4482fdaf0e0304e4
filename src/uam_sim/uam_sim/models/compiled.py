"""The compiled interface of a plant model: what the controllers' kernels ask of the model they
believe in, dispatched by numba on the type of the model's data.

Each model keeps its parameters in a NamedTuple class of its own (the planar model's
`PlanarChain`), and registers, in its own module, an implementation of each function below for
that type (`numba.extending.overload`). A CLIK kernel calls `terms(model, pose, q)`; numba
compiles it once per model type with that model's arithmetic inlined, so the kernels are free of
any model's dimensions and a new model adds implementations, not branches (docs/architecture.md,
"Plant models"). Called from Python, these raise: a model's typed entry points are its own.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np


class ModelTerms(NamedTuple):
    """The kinematic and inertial terms of one configuration (paper Eqs 3, 5, 6), any dimensions:
    b base coordinates, n joints, t task coordinates, m momentum coordinates."""

    ee: np.ndarray      # end-effector position (t,) [m]
    jb: np.ndarray      # J_b (t, b)
    jm: np.ndarray      # J (t, n)
    hb: np.ndarray      # H_b (m, b)
    hbm: np.ndarray     # H_bm (m, n)
    cogs: np.ndarray    # link CoGs (n, t) [m]


def _compiled_only(name: str) -> Any:
    def stub(*_: Any) -> Any:
        raise NotImplementedError(f'{name} is compiled: call it from a numba kernel (a model registers it)')
    stub.__name__ = stub.__qualname__ = name
    return stub


# terms(model, pose, q) -> ModelTerms
terms = _compiled_only('terms')
# zero_acceleration_terms(model, pose, twist, q, dq) -> (x_e_ddot_0 (t,), h_dot_0 (m,)) of Eqs 27-28
zero_acceleration_terms = _compiled_only('zero_acceleration_terms')
# known_wrench(model, pose, cogs, actuation) -> the known wrench (m,) about the base CoG (Eqs 15-16),
# `actuation` the model's actuation array (Dimensions.actuation)
known_wrench = _compiled_only('known_wrench')
# momentum_rate(model, wrench, velocity, p) -> h_dot (m,): the wrench and the moving point's term
momentum_rate = _compiled_only('momentum_rate')
# arm_offset_cost(model, pose, cogs) -> 1/2 d^2 [m^2], d the arm CoG's horizontal offset from the base CoG
arm_offset_cost = _compiled_only('arm_offset_cost')
# displaced(model, pose, delta) -> the pose moved by the small displacement `delta` (PlantModel.displaced):
# what the sensor's noise does to a pose
displaced = _compiled_only('displaced')
