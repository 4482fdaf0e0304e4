"""Baselines to compare the paper's algorithms against (not in the paper; docs/controllers.md):

- `fixed_base`: the CLIK of an arm on a fixed base, q_dot = J^+ (x_dot_e,des + K_P e), the usual
  first attempt. It ignores that the base moves and that the arm moves it: what the
  Generalized Jacobian and the momentum model buy is the difference to `velocity`.
- `frozen`: the arm held at its start posture, only the hover controller acting: what any
  CLIK buys at all.
"""

from __future__ import annotations

from uam_clik import kernels
from uam_clik.controller import ClikController


class FixedBaseClik(ClikController):
    algorithm = 'fixed_base'
    command_level = 'rate'
    kernel = staticmethod(kernels.fixed_base_step)


class FrozenArm(ClikController):
    algorithm = 'frozen'
    command_level = 'rate'
    kernel = staticmethod(kernels.frozen_step)
