"""The 3-D benchmark's specs and document (uam_bringup/campaign/benchmark.py): its grid from where the
names live, the frozen criteria as the scenario files state them, the paired comparisons of algorithms."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from scipy import stats as scipy_stats

from uam_bringup.campaign import benchmark, report
from uam_bringup.campaign.spec import load_spec, plan
from uam_bringup.campaign.task import identity
from uam_bringup.configuration.paths import repository_root, scenario_path
from uam_bringup.configuration.scenario import load_scenario
from uam_clik.params import ALGORITHMS
from uam_sim.params import ParameterError

SPECS = repository_root() / 'config' / 'campaigns'


@pytest.mark.parametrize('name', ['benchmark_3d.yaml', 'benchmark_3d_push.yaml', 'benchmark_3d_envelope.yaml'])
def test_every_spec_runs_every_algorithm_and_base_controller_on_spatial_scenarios(name):
    spec = benchmark.benchmark_spec(load_spec(SPECS / name), 3)
    assert dict(spec.grid)[benchmark.ALGORITHM_KEY] == ALGORITHMS
    assert dict(spec.grid)[benchmark.CONTROLLER_KEY] == benchmark.BASE_CONTROLLERS
    assert spec.realizations == 3
    for scenario in spec.scenarios:
        loaded = load_scenario(scenario_path(scenario))
        assert loaded.plant.model == 'spatial' and loaded.claim.text, scenario
    assert load_spec(SPECS / name).realizations == benchmark.TARGET_REALIZATIONS


def test_a_spec_that_sets_the_benchmark_s_own_keys_is_refused():
    spec = load_spec(SPECS / 'benchmark_3d.yaml')
    with pytest.raises(ParameterError, match="benchmark_3d: clik.algorithm is the benchmark's own grid key"):
        benchmark.benchmark_spec(dataclasses.replace(spec, grid=(('clik.algorithm', ('velocity',)),)), 2)


def test_the_frozen_criteria_are_the_scenario_files_thresholds():
    lines = benchmark.criteria_table({name: load_scenario(scenario_path(name)).claim
                                      for name in ('spatial_push_acc', 'spatial_wind_light_acc')})
    assert lines[2] == ('| spatial_push_acc | the push is rejected: error under 0.1 mm within 2 s of it | '
                        'settles_within = 2, settling_slack = 1 |')
    assert lines[3].endswith('| max_error = 0.015 |')


def test_algorithms_are_compared_run_by_run_on_the_same_realizations():
    """Synthetic rows: the acceleration level's max error is the velocity level's minus a known amount per
    realization, at each base controller; the table's median difference, share and Wilcoxon p are those."""
    spec = benchmark.benchmark_spec(load_spec(SPECS / 'benchmark_3d.yaml'), 8)
    spec = dataclasses.replace(spec, scenarios=('spatial_fig12_acc',))
    rng = np.random.default_rng(3)
    base = rng.uniform(1e-3, 5e-3, spec.realizations)
    gain = rng.uniform(-1e-4, 1e-3, spec.realizations)
    rows = []
    for run in plan(spec, {'spatial_fig12_acc': scenario_path('spatial_fig12_acc')}):
        algorithm = dict(run.point)['clik.algorithm']
        error = base[run.realization] - (gain[run.realization] if algorithm == 'acceleration' else 0.0)
        rows.append({**identity(run), 'status': 'completed', 'claim_holds': True, 'max_error': error,
                     'path.rmse': error / 2})
    lines = benchmark.algorithm_comparisons(report.groups_of(spec, rows), report.compared_figures(spec))
    ours = [line for line in lines if 'acceleration vs velocity' in line and 'max error' in line]
    assert len(ours) == len(benchmark.BASE_CONTROLLERS)
    cells = [cell.strip() for cell in ours[0].split('|')[1:-1]]
    assert cells[3] == '8' and float(cells[4]) == pytest.approx(float(f'{np.median(-gain) * 1e3:.3g}'))
    assert cells[5] == f'{np.mean(-gain > 0):.1%}'
    assert float(cells[6]) == pytest.approx(float(f'{scipy_stats.wilcoxon(-gain).pvalue:.2g}'))
    compared = len(report.compared_figures(spec))
    assert len(lines) == 2 + len(benchmark.BASE_CONTROLLERS) * (len(ALGORITHMS) - 1) * compared


def test_the_envelope_pushes_toward_the_axes_and_the_diagonals():
    """benchmark_3d_envelope.yaml's points as the plant applies them (Impulse.force in space): the unit
    vectors of the six axes and the eight diagonals, each once, the push at the path's end."""
    spec = load_spec(SPECS / 'benchmark_3d_envelope.yaml')
    wanted = {tuple(v) for v in np.vstack([np.eye(3), -np.eye(3)])}
    wanted |= {(x / np.sqrt(3), y / np.sqrt(3), z / np.sqrt(3)) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)}
    directions = []
    for run in plan(spec, {'spatial_push_acc': scenario_path('spatial_push_acc')}):
        if run.realization == 0:
            scenario = run.build()
            impulse = scenario.impulses[0]
            assert impulse.start == scenario.trajectory.t_path
            force = impulse.force(impulse.start + impulse.duration / 2, (0, 1, 2))
            directions.append(force / np.linalg.norm(force))
    assert len(directions) == len(wanted) == 14
    for vector in wanted:
        assert sum(np.allclose(d, vector, atol=1e-12) for d in directions) == 1, vector
