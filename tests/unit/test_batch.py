"""The compiled batched engine (uam_bringup.batch) against the per-node runner: every paper scenario
and the paths the paper's do not take (joint limits, the base position loop, sampled model error,
the Dryden wind, the baselines, null-space tasks, several impulses, a run that fails), bit for bit
on every recorded position at every step, the same Verdict and RunEnd, and the score's figures
streamed in the kernel equal to score_recording's on the runner's record. Short runs (0.5 s); the
full-length check of fig12_acc is bench/campaign_throughput.py --check."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from uam_bringup.analysis.report import PAPER_SCENARIOS
from uam_bringup.analysis.score import Score, score_recording
from uam_bringup.batch import inputs
from uam_bringup.batch.engine import BatchRun, run_batch
from uam_bringup.campaign.spec import plan, spec_from_mapping
from uam_bringup.campaign.task import run_many, run_one
from uam_bringup.configuration.scenario import Scenario, load_scenario
from uam_bringup.running.runner import RunRecord, run_scenario
from uam_sim.disturbances.registry import make_wind
from uam_sim.params import ParameterError
from uam_sim.termination import ExitStatus

SCENARIOS = Path(__file__).resolve().parents[2] / 'config' / 'scenarios'
SHORT = ['trajectory.t_path=0.3', 'trajectory.t_post=0.2']
POSITIONS = ('base_pose', 'q', 'dq', 'ee_position')
VARIANTS = {
    'limits_torque_control_x_sampled': ('fig12_acc', ['plant.joint_limits.velocity=2.0',
                                                      'plant.joint_limits.torque=1.5', 'pid.control_x=true',
                                                      'model_error.mode=sampled']),
    'limits_position_acceleration': ('fig08_vel', ['plant.joint_limits.position=[[-3.1416, 0.0], [-2.97, 2.97]]',
                                                   'plant.joint_limits.acceleration=30', 'clik.respect_limits=false']),
    'dryden': ('fig12_acc', ['wind.model=mil_f_8785c']),
    'singular_push': ('fig08_vel', ['impulses=[{start: 0.1, duration: 0.2, peak: 3000}]']),
    'diverging_gains': ('fig12_acc', ['clik.kp=1e6', 'clik.kd=1e5']),
    'null_space': ('fig08_vel', ['clik.null_space=manipulability']),
    'momentum_3dof': ('fig13_acc_3dof', ['clik.null_space=reaction', 'clik.base_velocity=momentum',
                                         'clik.momentum_gain=5', 'clik.gravity_masses=model']),
    'joint_limit_task_3dof': ('fig09_vel_3dof', ['clik.null_space=joint_limits', 'plant.joint_limits.position='
                                                 '[[-3.1416, 0.0], [-2.9, 2.9], [-2.5, 2.5]]']),
    'fixed_base': ('fig12_acc', ['clik.algorithm=fixed_base']),
    'frozen': ('fig12_acc', ['clik.algorithm=frozen']),
    'two_impulses': ('fig12_acc', ['impulses=[{start: 0.1, duration: 0.05, peak: 20, profile: half_sine}, '
                                   '{start: 0.12, duration: 0.1, peak: 10, profile: rectangular, direction: 1.0}]']),
}


def short(name: str, overrides: list[str] = [], seed: int | None = None) -> Scenario:  # noqa: B006 (read only)
    impulse = ['impulses.0.start=0.2'] if 'impulse' in name else []
    return load_scenario(SCENARIOS / f'{name}.yaml', SHORT + impulse + overrides, seed=seed)


def same_figures(expected: Score, got: Score, medians: bool) -> None:
    """Every figure of the score equal to 1e-12 (relative above 1: an rms of 4.7e3 rad/s^2 is 1e-16 apart)."""
    a, b = expected.figures(), got.figures()
    assert a.keys() == b.keys()
    for key, value in a.items():
        other = b[key]
        if key.endswith('.median') and not medians:
            assert other is not None and math.isnan(other), key
        elif value is None or other is None:
            assert value is other, key
        elif math.isnan(value):
            assert math.isnan(other), key
        else:
            assert abs(value - other) <= 1e-12 * max(1.0, abs(value)), (key, value, other)
    assert (got.status, got.verdict, got.events, got.duration, got.units) == (expected.status, expected.verdict,
                                                                              expected.events, expected.duration,
                                                                              expected.units)


def same_run(record: RunRecord, run: BatchRun) -> None:
    state = record.topics['uam/state']
    assert run.trace is not None
    for field in POSITIONS:
        assert np.array_equal(state[field], getattr(run.trace, field)), field   # bit for bit, every step
    assert run.verdict == record.verdict
    assert run.end == record.verdict.end
    same_figures(score_recording(record.recording()), run.score, medians=True)


@pytest.fixture(scope='module')
def paper() -> list[tuple[RunRecord, BatchRun]]:
    scenarios = [short(name) for name in PAPER_SCENARIOS]
    return list(zip([run_scenario(s) for s in scenarios], run_batch(scenarios, traces=True), strict=True))


@pytest.mark.parametrize('index', range(len(PAPER_SCENARIOS)), ids=PAPER_SCENARIOS)
def test_every_paper_scenario_is_the_runners_bit_for_bit(paper, index):
    same_run(*paper[index])


@pytest.fixture(scope='module')
def variants() -> dict[str, tuple[RunRecord, BatchRun]]:
    scenarios = {key: short(name, overrides) for key, (name, overrides) in VARIANTS.items()}
    runs = run_batch(list(scenarios.values()), traces=True)
    return {key: (run_scenario(s), run) for (key, s), run in zip(scenarios.items(), runs, strict=True)}


@pytest.mark.parametrize('key', VARIANTS)
def test_the_paths_the_paper_does_not_take_are_the_runners_too(variants, key):
    same_run(*variants[key])


def test_the_variants_take_the_paths_they_name(variants):
    limits = variants['limits_torque_control_x_sampled'][1].score.limits
    assert limits['servo']['torque']['steps'] > 0 and limits['clik']['velocity']['steps'] > 0
    assert variants['limits_position_acceleration'][1].score.limits['servo']['acceleration']['steps'] > 0
    assert variants['singular_push'][1].score.events
    assert variants['diverging_gains'][1].end.status is not ExitStatus.COMPLETED
    assert len(variants['two_impulses'][1].score.impulses) == 2


def test_scores_stream_without_traces_and_realizations_run_in_parallel():
    """Several seeds of one scenario in one batch on two threads: each the runner's (the medians need a trace)."""
    scenarios = [short('fig12_acc', seed=seed) for seed in (1, 2, 3)] + [short('fig14_acc_impulse', seed=4)]
    for scenario, run in zip(scenarios, run_batch(scenarios, threads=2, chunk=3), strict=True):
        record = run_scenario(scenario)
        assert run.trace is None and run.verdict == record.verdict
        same_figures(score_recording(record.recording()), run.score, medians=False)
        e = np.linalg.norm(record.topics['uam/ee_reference']['position'] - record.topics['uam/state']['ee_position'],
                           axis=1)
        assert np.array_equal(run.error_trace, e[::round(0.01 / scenario.dt)])


def test_the_gusts_steps_at_once_are_its_step_by_step_values():
    scenario = load_scenario(SCENARIOS / 'fig12_acc.yaml', seed=9)
    wind = make_wind(scenario.wind, scenario.seeds.wind, ('x', 'z'), scenario.dt)
    at_once = inputs.wind_velocities(scenario, ('x', 'z'))
    assert np.array_equal(at_once, np.array([wind.velocity(k * scenario.dt) for k in range(scenario.steps + 1)]))


def test_the_spatial_model_is_refused_naming_plant_model():
    with pytest.raises(ParameterError, match='plant.model'):
        run_batch([load_scenario(SCENARIOS / 'spatial_hover.yaml', SHORT)])


def test_a_campaign_task_of_realizations_gives_the_per_run_rows():
    """run_many (a Dask task of the batched engine) against run_one per run: the same columns, the same numbers
    (the score's figures to 1e-12, medians included), the same error trace; a bisection runs alone."""
    spec = spec_from_mapping({'name': 'batch', 'scenarios': ['fig08_vel', 'fig12_acc'], 'seed': 5, 'realizations': 2,
                              'points': [{'trajectory.t_path': 0.3, 'trajectory.t_post': 0.2}]})
    runs = plan(spec, {name: SCENARIOS / f'{name}.yaml' for name in spec.scenarios})
    for batched, alone in zip(run_many(runs), [run_one(run) for run in runs], strict=True):
        assert batched.keys() == alone.keys()
        for key, value in alone.items():
            if key in ('wall_time', 'worker'):
                continue
            other = batched[key]
            if isinstance(value, float) and not isinstance(other, bool):
                same = (math.isnan(value) and math.isnan(other)) or abs(value - other) <= 1e-12 * max(1.0, abs(value))
                assert same, key
            else:
                assert other == value, key
