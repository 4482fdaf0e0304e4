"""`uam export BAG --mat FILE`: the bag's recorded topics, read back with scipy.io.loadmat, equal
the bag reader's arrays; the run info comes along as text. The progress lines of `uam export`,
`uam animate` and an in-process run, and that showing them changes no number of the run."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.io import loadmat

from uam_bringup.analysis.bag_reader import read_recording
from uam_bringup.cli.main import main
from uam_bringup.configuration.run_info import RunInfo
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.export.bag import write_bag
from uam_bringup.running.runner import run_scenario

ROOT = Path(__file__).resolve().parents[2]
# A short Fig 14: the path, then a push the run is still answering when it ends.
SHORT = ('trajectory.t_path=0.3', 'trajectory.t_post=0.5', 'impulses.0.start=0.4')


def short_scenario():
    return load_scenario(ROOT / 'config' / 'scenarios' / 'fig14_acc_impulse.yaml', SHORT)


@pytest.fixture(scope='module')
def bag(tmp_path_factory) -> Path:
    scenario = short_scenario()
    return write_bag(tmp_path_factory.mktemp('export') / 'fig14', run_scenario(scenario).topics, RunInfo(scenario))


def test_mat_file_holds_every_recorded_topic(bag, tmp_path, capsys):
    out = tmp_path / 'run.mat'
    assert main(['export', str(bag), '--mat', str(out)]) == 0
    assert f'wrote {out}' in capsys.readouterr().out
    recording = read_recording(bag)
    data = loadmat(out)
    names = {topic.rsplit('/', 1)[-1]: table for topic, table in recording.topics.items()}
    assert set(names) == {'state', 'disturbance', 'measured', 'thrust', 'joint_command', 'ee_reference',
                          'clik_status', 'impulse_applied', 'run_end'}
    for name, table in names.items():
        struct = data[name][0, 0]
        assert set(struct.dtype.names) == {*table, 't'}, name
        for field, values in table.items():
            loaded = struct[field]
            if values.dtype.kind == 'U':      # text: a char row per message
                assert [str(row) for row in loaded] == values.tolist(), (name, field)
                continue
            # A time series is a column; flags are stored as uint8, as MATLAB's savemat readers expect.
            np.testing.assert_array_equal(loaded.reshape(values.shape), values.astype(loaded.dtype), f'{name}.{field}')
        np.testing.assert_allclose(struct['t'].ravel(), table['step'] * recording.dt, rtol=0, atol=1e-12)
    assert str(data['run_info'][0]) == recording.run_info.to_yaml()
    assert data['dt'][0, 0] == recording.dt == 1e-3
    assert data['run_end'][0, 0]['status'][0] == 'completed'


@pytest.mark.parametrize('name, extra, message', [
    ('run.txt', [], '--mat: run.txt must end in .mat'),
    ('run.mat', ['--out', 'x'], '--out: with --mat'),
])
def test_mat_options_are_checked(bag, tmp_path, capsys, name, extra, message):
    assert main(['export', str(bag), '--mat', str(tmp_path / name), *extra]) == 2
    assert message in capsys.readouterr().err
    assert not any(tmp_path.iterdir())


def test_export_shows_its_progress(bag, tmp_path, capsys):
    # Without a terminal (as here), a line per tenth of the work on stderr; stdout keeps the result.
    assert main(['export', str(bag), '--out', str(tmp_path / 'standard')]) == 0
    captured = capsys.readouterr()
    assert captured.out == f'wrote {tmp_path / "standard"}\n'
    lines = captured.err.splitlines()
    assert 'uam export: deriving: 801/801 steps, ~0 s left' in lines
    assert any(line.startswith('uam export: writing: ') and ' messages, ~' in line for line in lines)
    written = [line for line in lines if line.startswith('uam export: writing: ')]
    done, total = written[-1].split(': ')[2].split()[0].split('/')
    assert done == total and 10 <= len(written) <= 11


def test_animate_shows_its_progress(bag, tmp_path, capsys):
    out = tmp_path / 'run.gif'
    assert main(['animate', str(bag), '--out', str(out), '--fps', '10']) == 0
    captured = capsys.readouterr()
    assert captured.out == f'wrote {out}\n' and out.stat().st_size > 0
    frames = [line for line in captured.err.splitlines() if line.startswith('uam animate: ')]
    assert frames[-1].startswith('uam animate: 9/9 frames')      # 0.8 s at 10 frames a second


def test_an_in_process_run_shows_its_progress_and_the_same_numbers(capsys):
    from uam_bringup.running.run_progress import steps_shown
    scenario = short_scenario()
    plain = run_scenario(scenario)
    with steps_shown(scenario.steps, every=100, label='uam run') as on_step:
        shown = run_scenario(scenario, on_step=on_step)
    lines = capsys.readouterr().err.splitlines()
    assert lines[0].startswith('uam run: 100/800 steps, ~') and len(lines) == 8    # a tenth is 80 steps
    assert lines[-1].startswith('uam run: 800/800 steps')
    assert plain.topics.keys() == shown.topics.keys()
    for topic, table in plain.topics.items():
        for field, values in table.items():
            np.testing.assert_array_equal(shown.topics[topic][field], values, f'{topic}.{field}')
