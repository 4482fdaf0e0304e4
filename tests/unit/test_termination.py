"""How a run ends (uam_sim.termination): the one check, the simulation that applies it, the
in-process runner and `uam run --in-process` that report it, and the bag that records it."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from uam_bringup.analysis.bag_reader import read_recording
from uam_bringup.analysis.score import score_recording
from uam_bringup.cli.main import main
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.running.runner import run_scenario
from uam_sim import topics as contract
from uam_sim.disturbances.impulse import Impulse
from uam_sim.models.registry import initial_condition
from uam_sim.simulation import PlantSimulation
from uam_sim.termination import DIVERGENCE_LIMIT, ExitStatus, end_of_step

SCENARIOS = Path(__file__).resolve().parents[2] / 'config' / 'scenarios'
# A 200 N push 0.3 s into a 2 s run: the base leaves DIVERGENCE_LIMIT at t = 0.938 s.
DIVERGING = ('trajectory.t_path=0.4', 'trajectory.t_post=1.6', 'impulses=[{start: 0.3, peak: 200.0}]')
DIVERGED_STEP = 938

ZERO = (np.zeros(3), np.zeros(3), np.zeros(2), np.zeros(2))
HOVER = (10.0, 0.0, np.zeros(2))   # the commands end_of_step sees: U1, U2, q_ddot


@pytest.mark.parametrize('position, state, commands, step, expected', [
    (np.zeros(2), ZERO, HOVER, 5, None),
    (np.zeros(2), ZERO, HOVER, 10, ExitStatus.COMPLETED),
    (np.array([DIVERGENCE_LIMIT * 0.8, DIVERGENCE_LIMIT * 0.61]), ZERO, HOVER, 5, ExitStatus.DIVERGED),
    (np.zeros(2), (np.zeros(3), np.array([0.0, math.inf, 0.0]), np.zeros(2), np.zeros(2)), HOVER, 5,
     ExitStatus.DIVERGED),
    # A failed state is a failure on the last step too, and a non-finite command names the controller.
    (np.zeros(2), (np.zeros(3), np.zeros(3), np.array([np.nan, 0.0]), np.zeros(2)), HOVER, 10, ExitStatus.DIVERGED),
    (np.zeros(2), ZERO, (10.0, 0.0, np.array([np.nan, 0.0])), 5, ExitStatus.SINGULAR),
])
def test_the_one_check(position, state, commands, step, expected):
    end = end_of_step(position, state, commands, step, 10, 0.001)
    assert (end.status if end else None) is expected
    if end:
        assert end.step == step and end.time == pytest.approx(step * 0.001) and end.reason


def test_exit_codes_tell_the_statuses_apart():
    codes = [status.exit_code for status in ExitStatus]
    assert len(set(codes)) == len(codes) and ExitStatus.COMPLETED.exit_code == 0
    assert all(status.failed == (status.exit_code != 0) for status in ExitStatus)


def _simulation(steps: int, impulses: tuple[Impulse, ...] = ()) -> PlantSimulation:
    scenario = load_scenario(SCENARIOS / 'fig12_acc.yaml')
    initial = initial_condition(scenario.plant, scenario.initial)
    return PlantSimulation(scenario.plant, scenario.wind, 1, impulses, (initial.base_pose, initial.q),
                           initial.actuation, scenario.dt, steps)


def test_finished_impulses_are_retired_from_the_simulation():
    # Before: every impulse of the run stayed in the list and cost every later step.
    short, long = (Impulse(start=0.0, duration=0.002, peak=1.0, profile='rectangular'),
                   Impulse(start=0.0, duration=0.01, peak=2.0, profile='rectangular'))
    simulation = _simulation(10, (short, long))
    forces = []
    for _ in range(3):
        forces.append(simulation.sample().disturbance.ee_force[0])
        simulation.advance(np.array(HOVER[:2]), np.zeros(2))
    assert simulation.impulses == (long,)
    assert forces == [-3.0, -3.0, -2.0] and simulation.sample().disturbance.ee_force[0] == -2.0


def test_the_simulation_ends_at_its_last_step_and_takes_no_step_after():
    simulation = _simulation(3)
    for _ in range(3):
        assert simulation.end is None
        simulation.advance(np.array(HOVER[:2]), np.zeros(2))
    assert simulation.end is not None and simulation.end.status is ExitStatus.COMPLETED and simulation.end.step == 3
    with pytest.raises(RuntimeError, match='the run has ended at step 3'):
        simulation.advance(np.array(HOVER[:2]), np.zeros(2))


def test_a_command_that_is_not_finite_ends_the_run_as_singular():
    simulation = _simulation(100)
    simulation.advance(np.array(HOVER[:2]), np.array([np.nan, 0.0]))
    assert simulation.end is not None and simulation.end.status is ExitStatus.SINGULAR
    assert simulation.end.step == 1 and 'commands of step 0' in simulation.end.reason


@pytest.fixture(scope='module')
def diverging():
    return run_scenario(load_scenario(SCENARIOS / 'fig14_acc_impulse.yaml', DIVERGING))


def test_a_diverging_run_ends_at_the_state_that_left_the_bounds(diverging):
    end = diverging.verdict.end
    assert end.status is ExitStatus.DIVERGED and end.step == DIVERGED_STEP
    assert end.reason == f'base beyond {DIVERGENCE_LIMIT:g} m'
    assert not diverging.verdict.completed and f'at t = {end.time:.3f} s' in diverging.verdict.reason
    state = diverging.topics[contract.STATE.name]
    x, z = state['base_pose'][-1, :2]
    assert math.hypot(x, z) > DIVERGENCE_LIMIT > math.hypot(*state['base_pose'][-2, :2])
    # Every node answered the state that ended the run, as in the graph.
    for topic in contract.STEPPED:
        np.testing.assert_array_equal(diverging.topics[topic.name]['step'], np.arange(DIVERGED_STEP + 1))
    run_end = diverging.topics[contract.RUN_END.name]
    assert run_end['step'].tolist() == [DIVERGED_STEP] and run_end['status'].tolist() == ['diverged']


def test_a_completed_run_records_its_end(diverging):
    record = run_scenario(load_scenario(SCENARIOS / 'fig12_acc.yaml', ('trajectory.t_path=0.2',
                                                                      'trajectory.t_post=0.0')))
    assert record.verdict.end.status is ExitStatus.COMPLETED and record.verdict.end.step == 200
    assert record.topics[contract.RUN_END.name]['status'].tolist() == ['completed']
    assert score_recording(record.recording()).status == 'completed'


def test_uam_run_in_process_names_the_end_in_one_line_and_fails(tmp_path, capsys, diverging):
    bag = tmp_path / 'bag'
    code = main(['run', str(SCENARIOS / 'fig14_acc_impulse.yaml'), '--in-process', '--out', str(bag),
                     *(arg for override in DIVERGING for arg in ('--set', override))])
    out, err = capsys.readouterr()
    assert code == ExitStatus.DIVERGED.exit_code
    # The one line naming the end, last (the progress lines come before it).
    assert err.splitlines()[-1] == f'uam run: {diverging.verdict.end.line()}' and err.count('diverged') == 1
    assert 'Traceback' not in out + err
    # The bag is whole: a failed run, not a partial one; scored from the end it records.
    recording = read_recording(bag)
    assert recording.partial is None and recording.end == diverging.verdict.end
    score = score_recording(recording)
    assert score.status == 'failed' and score.verdict == f'failed: {diverging.verdict.end.line()}'
