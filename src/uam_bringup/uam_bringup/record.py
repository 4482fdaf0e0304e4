"""A recorded run, whoever recorded it (the in-process runner, or a bag read back by
uam_bringup.analysis.bag_reader): its topics as arrays, in the layout of the graph's contract
(uam_sim.topics), and what it says about itself."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from uam_bringup.configuration.run_info import RunInfo
from uam_sim import topics as contract
from uam_sim.disturbances.impulse import Impulse
from uam_sim.models.base import Dimensions, PlantModel
from uam_sim.models.registry import make_model
from uam_sim.params import DT, UamParams
from uam_sim.termination import ExitStatus, RunEnd

# Per topic (by its contract name), one array per field over the steps, plus `step` (stamp / dt).
Topics = dict[str, dict[str, np.ndarray]]


@dataclasses.dataclass
class Recording:
    """A recorded run: its topics as arrays and what it says about itself."""

    path: Path
    topics: Topics
    run_info: RunInfo | None   # None for a bag without (readable) run info
    partial: str | None        # why the recording is incomplete, None when it is whole
    corrupt: str | None = None  # what is wrong with the messages it holds, None when nothing is
    fallback_model: str = UamParams().model   # without run info: the plant model its arrays are read as

    @property
    def dt(self) -> float:
        return self.run_info.scenario.dt if self.run_info else DT

    @property
    def model(self) -> PlantModel:
        """The run's plant model (for a bag without readable run info, `fallback_model` with its defaults:
        the model a run info's text names, else the planar one)."""
        return make_model(self.run_info.scenario.plant if self.run_info else UamParams(model=self.fallback_model))

    @property
    def dimensions(self) -> Dimensions:
        """The coordinates of the run's plant model."""
        return self.model.dimensions

    @property
    def end(self) -> RunEnd | None:
        """How the run ended, as its plant published it (None: a bag that predates RunEnd, or cut
        before the end)."""
        return run_end(self.topics, self.dt)

    @property
    def impulses(self) -> tuple[Impulse, ...]:
        """Every impulse of the run: the scenario's, then those the plant took while running."""
        scripted = self.run_info.scenario.impulses if self.run_info else ()
        live = self.topics.get(contract.IMPULSE_APPLIED.name)
        if not live:
            return scripted
        fields = [name for name in contract.IMPULSE_APPLIED.fields if name in live]   # a bag before `heading`: 0
        rows = zip(*(live[name].tolist() for name in fields), strict=True)
        return scripted + tuple(Impulse(**dict(zip(fields, values, strict=True))) for values in rows)


def run_end(topics: Topics, dt: float) -> RunEnd | None:
    """The RunEnd of a record (the in-process runner's or a bag's), None where it has none."""
    table = topics.get(contract.RUN_END.name)
    if not table or not len(table['step']):
        return None
    step = int(table['step'][-1])
    try:
        status = ExitStatus(str(table['status'][-1]))
    except ValueError:
        return None
    return RunEnd(status, step, step * dt, str(table['reason'][-1]))


