"""Baselines to compare the paper's algorithms against (not in the paper; docs/controllers.md):

- `fixed_base`: the CLIK of an arm on a fixed base, q_dot = J^+ (x_dot_e,des + K_P e), the usual
  first attempt. It ignores that the base moves and that the arm moves it: what the
  Generalized Jacobian and the momentum model buy is the difference to `velocity`.
- `frozen`: the arm held at its start posture, only the hover controller acting: what any
  CLIK buys at all.
"""

from __future__ import annotations

from uam_clik import kernels
from uam_clik.controller import ClikController, ClikOutput
from uam_clik.trajectory import Reference
from uam_sim.control.pid_hover import Thrust
from uam_sim.sensors.noise import BaseState


class FixedBaseClik(ClikController):
    algorithm = 'fixed_base'

    def step(self, measured: BaseState, thrust: Thrust, reference: Reference) -> ClikOutput:
        return self._run(kernels.fixed_base_step, measured, thrust, reference)


class FrozenArm(ClikController):
    algorithm = 'frozen'

    def step(self, measured: BaseState, thrust: Thrust, reference: Reference) -> ClikOutput:
        return self._run(kernels.frozen_step, measured, thrust, reference)
