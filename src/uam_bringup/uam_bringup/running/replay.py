"""A recorded run, run again: its scenario with every impulse it had, live ones included, so
that the bag alone gives the run again, to the last bit (`uam run --replay BAG`)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

from uam_bringup.analysis.bag_reader import BagError, read_intact
from uam_bringup.configuration.scenario import Scenario
from uam_sim.params import ParameterError


def replayed(bag: str | Path) -> Scenario:
    """The scenario of the run recorded in `bag`; ParameterError naming what is wrong."""
    try:
        recording = read_intact(bag)
    except BagError as error:
        raise ParameterError(f'--replay: {error}') from None
    if recording.run_info is None:
        raise ParameterError(f'--replay: {bag} has no run info to replay')
    return dataclasses.replace(recording.run_info.scenario, impulses=recording.impulses)
