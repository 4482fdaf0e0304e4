"""The Python API (uam_bringup.api, docs/python_api.md): the documented example runs as it
stands in the doc, a scenario by name or path with overrides and seed, array fields expanded
into columns, and the DataFrames hold the bag's arrays."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas
import pytest

import uam_bringup
from uam_bringup.analysis.bag_reader import read_recording
from uam_bringup.api import frame
from uam_sim.models.start import InitialParams
from uam_sim.params import ParameterError

ROOT = Path(__file__).resolve().parents[2]
SHORT = ['trajectory.t_path=0.3', 'trajectory.t_post=0.1']


@pytest.fixture(autouse=True)
def repository(monkeypatch):
    monkeypatch.setenv('UAM_ROOT', str(ROOT))


def test_the_documented_example_runs(capsys):
    [example] = re.findall(r'```python\n(.*?)```', (ROOT / 'docs' / 'python_api.md').read_text(), re.S)
    exec(compile(example, 'docs/python_api.md', 'exec'), {})
    out = capsys.readouterr().out
    assert out.startswith('completed completed\npath: max ') and 'base_pose_0' in out


def test_a_run_by_name_with_a_bag_equals_its_bag(tmp_path):
    result = uam_bringup.run('fig14_acc_impulse', [*SHORT, 'impulses.0.start=0.2'], seed=4, out=tmp_path / 'bag')
    assert result.bag == tmp_path / 'bag' and result.scenario.seed == 4 and result.score.seed == 4
    assert result.scenario.trajectory.t_path == 0.3 and result.score.impulses[0].start == 0.2
    recording = read_recording(result.bag)
    assert set(result.topics) == set(recording.topics)
    state = result.topics['uam/state']
    assert list(state.columns[:5]) == ['step', 't', 'base_pose_0', 'base_pose_1', 'base_pose_2']
    assert len(state) == 401
    for topic, table in recording.topics.items():
        data = result.topics[topic]
        for field, values in table.items():
            columns = [field] if values.ndim == 1 else [f'{field}_{i}' for i in range(values.shape[1])]
            np.testing.assert_array_equal(data[columns].to_numpy().reshape(values.shape), values, f'{topic}.{field}')
    np.testing.assert_allclose(state['t'], state['step'] * 1e-3, rtol=0, atol=1e-15)


def test_a_path_runs_and_in_memory_equals_written(tmp_path):
    path = ROOT / 'config' / 'scenarios' / 'fig12_acc.yaml'
    in_memory, written = (uam_bringup.run(path, SHORT, out=out) for out in (None, tmp_path / 'bag'))
    assert in_memory.bag is None and in_memory.score.phases == written.score.phases
    # The bag adds the (empty) event topic the runner records only when an impulse comes live.
    assert set(written.topics) - set(in_memory.topics) == {'uam/impulse_applied'}
    assert written.topics['uam/impulse_applied'].empty
    for topic, data in in_memory.topics.items():
        pandas.testing.assert_frame_equal(data, written.topics[topic], obj=topic)


def test_a_bad_value_or_name_raises_what_uam_run_prints():
    with pytest.raises(ParameterError, match='clik.kp'):
        uam_bringup.run('fig12_acc', ['clik.kp=-1'])
    with pytest.raises(ParameterError, match="no scenario 'nope' in"):
        uam_bringup.run('nope')


def test_frame_expands_array_fields():
    data = frame({'step': np.arange(2), 'q': np.array([[1.0, 2.0], [3.0, 4.0]]), 'status': np.array(['a', 'b'])})
    assert list(data.columns) == ['step', 'q_0', 'q_1', 'status']
    assert data['q_1'].tolist() == [2.0, 4.0] and data['status'].tolist() == ['a', 'b']


def test_a_caller_hands_in_its_own_reference():
    """In process, a function of t in place of the scenario's trajectory: recorded as the run's reference
    and tracked; a wrong shape is refused by name before any step; the graph refuses it."""
    start = np.array(InitialParams().ee_start)

    def still(t):
        return start + np.array([0.0, 0.02 * min(t, 1.0)]), np.array([0.0, 0.02 if t < 1.0 else 0.0]), np.zeros(2)

    result = uam_bringup.run('fig12_acc', overrides=['trajectory.t_path=1.0', 'trajectory.t_post=0.5'],
                             reference=still)
    recorded = result.topics['uam/ee_reference']
    np.testing.assert_allclose(recorded['position_1'].iloc[-1], start[1] + 0.02)
    assert result.score.phases['whole'].max < 0.004
    with pytest.raises(ParameterError, match=r'reference: at t = 0 s expected three finite arrays of 2 values'):
        uam_bringup.run('fig12_acc', overrides=['trajectory.t_path=0.1', 'trajectory.t_post=0.0'],
                        reference=lambda t: (np.zeros(3), np.zeros(3), np.zeros(3)))
    with pytest.raises(ParameterError, match='reference: a caller\'s own reference runs in process only'):
        uam_bringup.run('fig12_acc', in_process=False, reference=still)
