"""The Python API: run a scenario and get its score and recorded topics as pandas DataFrames
(docs/python_api.md).

    import uam_bringup
    result = uam_bringup.run('fig12_acc', overrides=['clik.kp=50'], seed=3)
    result.score.phases['path'].max            # [m]
    result.topics['uam/state']                 # a DataFrame: step, t, base_pose_0, base_pose_1, ...

In-process by default (the runner, no ROS needed; `out` also writes the bag), or through the node
graph (`in_process=False`: the launcher, as `uam run` does, into `out` or bags/<run>). The
same numbers either way (docs/architecture.md). Imports here are deferred, so that importing
uam_bringup stays cheap.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import pandas as pd

    from uam_bringup.analysis.score import Score
    from uam_bringup.configuration.scenario import Scenario
    from uam_bringup.record import Recording, Topics


class RunFailed(RuntimeError):
    """The node graph failed (a node exited, a timeout, ...): the launcher's reason."""


@dataclasses.dataclass(frozen=True)
class Result:
    """A finished run: its complete scenario, its score (`uam score`'s, docs/scoring.md), its
    recorded topics (by contract name, `uam/state`, ...: one DataFrame each, a row per message)
    and its bag (None for an in-process run without `out`)."""

    scenario: Scenario
    score: Score
    topics: dict[str, pd.DataFrame]
    bag: Path | None


def frame(table: Mapping[str, Any]) -> pd.DataFrame:
    """One topic's arrays as a DataFrame: a column per scalar field, an array field expanded into
    `field_0`, `field_1`, ... (`base_pose_0` is x)."""
    import numpy as np
    import pandas as pd
    columns: dict[str, np.ndarray] = {}
    for name, values in table.items():
        array = np.asarray(values)
        if array.ndim == 1:
            columns[name] = array
        else:
            columns.update({f'{name}_{i}': column for i, column in enumerate(array.reshape(len(array), -1).T)})
    return pd.DataFrame(columns)


def frames(topics: Topics, dt: float) -> dict[str, pd.DataFrame]:
    """Every topic as a DataFrame, with `t` = step * dt [s] after `step`."""
    result = {}
    for topic, table in topics.items():
        data = frame(table)
        data.insert(1, 't', data['step'] * dt)
        result[topic] = data
    return result


def load(scenario: str | Path, overrides: Iterable[str] = (), seed: int | None = None) -> Scenario:
    """A scenario by name (config/scenarios, or the installed copy) or by a file's path, with
    `key=value` overrides (as `uam run --set`) and a seed."""
    from uam_bringup.configuration.paths import scenario_path
    from uam_bringup.configuration.scenario import load_scenario
    return load_scenario(scenario_path(str(scenario)), list(overrides), seed)


def run(scenario: str | Path, overrides: Iterable[str] = (), seed: int | None = None, in_process: bool = True,
        out: str | Path | None = None, reference: Callable[[float], Any] | None = None) -> Result:
    """Run `scenario` (a name or a path) with `overrides` and `seed`, score it, and return its
    Result; raises ParameterError for a bad value (as `uam run` refuses it), RunFailed where the
    graph failed. A run the simulation ends early (diverged, singular) is a Result whose score
    says `failed`. `reference`, in process only: the caller's own desired end-effector motion in
    place of the scenario's trajectory, t [s] -> (position [m], velocity [m/s], acceleration
    [m/s^2]) in the model's world axes (uam_bringup.running.runner.run_scenario)."""
    loaded = load(scenario, overrides, seed)
    bag = Path(out) if out is not None else None
    if reference is not None and not in_process:
        from uam_sim.params import ParameterError
        raise ParameterError('reference: a caller\'s own reference runs in process only (in_process=True); '
                             'the graph\'s CLIK node follows the scenario\'s trajectory')
    if in_process:
        return _in_process(loaded, bag, reference)
    from uam_bringup.configuration.scenario import default_bag
    return _through_graph(loaded, bag or default_bag(loaded))


def _in_process(scenario: Scenario, bag: Path | None, reference: Callable[[float], Any] | None) -> Result:
    from uam_bringup.analysis.bag_reader import read_recording
    from uam_bringup.configuration.paths import repository_root
    from uam_bringup.configuration.run_info import REFERENCES, RunInfo, git_revision
    from uam_bringup.export.bag import write_bag
    from uam_bringup.running.runner import run_scenario
    record = run_scenario(scenario, reference=reference)
    if bag is None:
        return _result(record.recording(), None)
    write_bag(bag, record.topics, RunInfo(scenario, git_revision(repository_root()),
                                          reference=REFERENCES[0] if reference is None else REFERENCES[1]))
    return _result(read_recording(bag), bag)


def _through_graph(scenario: Scenario, bag: Path) -> Result:
    from uam_bringup.analysis.bag_reader import read_recording
    from uam_bringup.configuration.paths import logs_of, repository_root
    from uam_bringup.running.launcher import run_graph
    from uam_sim.termination import ExitStatus
    graph = run_graph(scenario, bag, logs_of(bag), repository_root(), progress=lambda line: None)
    if graph.end.status is ExitStatus.FAILED:
        raise RunFailed(f'{scenario.name}: {graph.reason} (node logs in {graph.logs})')
    return _result(read_recording(bag), bag)


def _result(recording: Recording, bag: Path | None) -> Result:
    from uam_bringup.analysis.score import score_recording
    assert recording.run_info is not None      # both the runner's record and our bags carry it
    return Result(recording.run_info.scenario, score_recording(recording), frames(recording.topics, recording.dt),
                  bag)
