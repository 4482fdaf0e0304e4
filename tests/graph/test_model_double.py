"""A second plant model, from outside the tree, through every layer: the test double
tests/doubles/point_mass.py (a point-mass base pushed by a force, base coordinates (x, z), linear
momentum only), named by its import path in a scenario, run by `uam run` in process and as the
graph, recorded and scored. Nothing outside its module knows it."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
import yaml

from uam_bringup.analysis.bag_reader import read_recording
from uam_sim import topics as contract

TESTS = Path(__file__).parents[1]
DOUBLE = 'doubles.point_mass:PointMassModel'
# The fig12 circle, acceleration level, for 0.4 s on the double, every disturbance acting.
SCENARIO = {
    'name': 'point_mass_circle', 'description': 'the fig12 circle on the point-mass double', 'seed': 3,
    'dt': 0.001, 'plant': {'model': DOUBLE}, 'clik': {'algorithm': 'acceleration', 'kp': 100.0, 'kd': 20.0},
    'initial': {'ee_start': [-0.12941, -0.49902]},
    'trajectory': {'shape': 'circle', 'diameter': 0.15, 'center_angle': 1.5707963267948966, 't_path': 0.3,
                   't_post': 0.1, 'profile': 'quintic'},
    'wind': {'enabled': True}, 'noise': {'enabled': True}, 'model_error': {'mode': 'none'},
    'impulses': [{'start': 0.2, 'duration': 0.02, 'peak': 2.0, 'direction': 3.0}],
}


def _scenario(tmp_path: Path) -> Path:
    path = tmp_path / 'point_mass_circle.yaml'
    path.write_text(yaml.safe_dump(SCENARIO))
    return path


@pytest.fixture(scope='module')
def kernels(tmp_path_factory) -> Path:
    """numba's cache for the double's runs, apart from the project's (docs/architecture.md, "Plant
    models"): the CLIK kernels compiled for its data type are indexed by that type, which only a
    process that can import it can read. A copy of the project's, so only those are compiled."""
    cache = tmp_path_factory.mktemp('kernels') / 'numba-cache'
    project = os.environ.get('NUMBA_CACHE_DIR')
    if project and Path(project).is_dir():
        shutil.copytree(project, cache)
    return cache


def _uam(kernels: Path, *args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST', NUMBA_CACHE_DIR=str(kernels),
               PYTHONPATH=os.pathsep.join([str(TESTS), os.environ.get('PYTHONPATH', '')]))
    return subprocess.run([shutil.which('uam') or 'uam', *args], env=env, capture_output=True, text=True,
                          timeout=280)


def test_a_model_named_by_its_import_path_runs_in_process_and_as_the_graph_alike(tmp_path, kernels):
    scenario = _scenario(tmp_path)
    bags = {}
    for mode in ('in_process', 'graph'):
        bags[mode] = tmp_path / mode
        result = _uam(kernels, 'run', str(scenario), '--out', str(bags[mode]),
                      *(['--in-process'] if mode == 'in_process' else []))
        assert result.returncode == 0, result.stdout + result.stderr
        # Scored in the model's own coordinates: no pitch, its actuation's names.
        assert 'base: max |x| ' in result.stdout and 'pitch' not in result.stdout, result.stdout
        assert 'effort: fx peak ' in result.stdout and ', fz peak ' in result.stdout, result.stdout
    recordings = {mode: read_recording(bag) for mode, bag in bags.items()}
    graph, in_process = recordings['graph'], recordings['in_process']
    assert graph.partial is None and graph.end is not None and not graph.end.status.failed
    assert graph.run_info is not None and graph.run_info.scenario.plant.model == DOUBLE
    assert graph.dimensions.base_pose == ('x', 'z') and graph.dimensions.momentum == ('px', 'pz')
    # The graph runs the same objects on the same messages: every field equal to the last bit.
    for topic, table in in_process.topics.items():
        for field, values in table.items():
            assert graph.topics[topic][field].tobytes() == values.tobytes(), (topic, field)
    state = graph.topics[contract.STATE.name]
    steps = 401
    assert state['base_pose'].shape == state['momentum'].shape == (steps, 2)
    assert graph.topics[contract.THRUST.name]['actuation'].shape == (steps, 2)
    assert graph.topics[contract.MEASURED.name]['base_twist'].shape == (steps, 2)
    # The CLIK tracks on the double's own terms: the circle's first 0.3 s within 5 mm (wind,
    # noise and a 2 N push acting; 2.5 mm seen), the weight held by its base controller.
    error = np.linalg.norm(state['ee_position'] - graph.topics[contract.EE_REFERENCE.name]['position'], axis=1)
    assert error.max() < 5e-3, error.max()
    assert abs(state['base_pose'][:, 1]).max() < 0.05
