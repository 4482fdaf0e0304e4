"""Every input is checked before anything starts: one line naming what is wrong and what is
allowed, exit code 2, no traceback, nothing written."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from uam_bringup.cli.main import main
from uam_bringup.configuration.scenario import apply_overrides, load_scenario, load_scenario_data
from uam_sim.params import ParameterError

ROOT = Path(__file__).resolve().parents[2]
SHORT = ['--set', 'trajectory.t_path=0.05', '--set', 'trajectory.t_post=0.0']
SCENARIOS = ROOT / 'config' / 'scenarios'


@pytest.fixture(autouse=True)
def repository(monkeypatch):
    monkeypatch.setenv('UAM_ROOT', str(ROOT))


def refused(capsys, *args: str) -> str:
    """Run `uam ARGS`; it must refuse with exit code 2 and one line on stderr, which is returned."""
    code = main(list(args))
    err = capsys.readouterr().err
    assert code == 2, err
    assert err.count('\n') == 1 and 'Traceback' not in err, err
    return err


@pytest.mark.parametrize('override, message', [
    ('clik.kp=[1, 2', "override 'clik.kp=[1, 2': the value is not YAML"),
    ('impulses=5', 'impulses: expected a list of impulses, got 5'),
    ('initial.ee_start=[2.0, 0.0]', 'start point [2.0, 0.0] is out of reach'),
    ('trajectory.t_path=200', 'more than the 10000000 a run may have'),
    ('impulses=[{start: 9.0}]', 'impulses[0].start: 9 s is not before the end of the run (8 s)'),
    # Before: 10 kN for 1e-9 s acted for the whole step (10 N s instead of 1e-5 N s).
    ('impulses=[{start: 7.0, duration: 1e-9, peak: 1e4, profile: rectangular}]',
     'impulses[0].duration: 1e-09 s is shorter than one step; allowed [0.001, inf) (dt = 0.001 s)'),
    ('name=../../../x', "name: '../../../x' must be letters, digits"),
    ('dt=1e-9', 'dt: 1e-09 is outside the allowed range [1e-06, 0.1]'),
    ('impulses.0.peak=3', 'impulses: expected a list of impulses'),
    ('clik.kp.x=1', "override 'clik.kp.x=1': kp is not a section"),
])
def test_bad_scenario_values_are_refused_before_the_run(capsys, tmp_path, override, message):
    extra = ['--set', 'dt=1e-6'] if 't_path=200' in override else []
    assert message in refused(capsys, 'run', 'fig12_acc', '--set', override, *extra, '--in-process',
                              '--out', str(tmp_path / 'bag'))
    assert not any(tmp_path.iterdir())


@pytest.mark.parametrize('overrides, steps, gigabytes', [(['trajectory.t_path=999'], 1_000_000, 6.2),
                                                          (['dt=1e-5'], 800_000, 5.0)])
def test_a_run_too_long_to_hold_in_memory_is_refused_with_what_it_would_need(capsys, tmp_path, overrides, steps,
                                                                             gigabytes):
    sets = [word for item in overrides for word in ('--set', item)]
    assert (f'{steps} steps would need about {gigabytes} GB of memory in one run (6.2 kB a step), more than the '
            f'4.3 GB allowed; at most 692736 steps') in refused(capsys, 'run', 'fig12_acc', *sets, '--in-process',
                                                                '--out', str(tmp_path / 'bag'))
    assert not any(tmp_path.iterdir())


def test_an_override_sets_a_list_element():
    data = load_scenario_data(SCENARIOS / 'fig10_vel_impulse.yaml')
    changed = apply_overrides(data, ['impulses.0.peak=14', 'impulses.0.direction=0.5'])
    assert changed['impulses'][0] == {**data['impulses'][0], 'peak': 14, 'direction': 0.5}
    assert data['impulses'][0]['peak'] == 12.0     # the original is left alone
    with pytest.raises(ParameterError, match=r"'impulses.1.peak=3': 1 is not an index of a list of 1; allowed 0 to 0"):
        apply_overrides(data, ['impulses.1.peak=3'])


@pytest.mark.parametrize('content, message', [
    (b'\x00\x01\xff\xfe binary', 'cannot be read as a scenario file'),
    (b'name: [unclosed', 'not a YAML scenario file'),
    (b'- a list\n- of things\n', 'a scenario file holds a mapping'),
])
def test_a_broken_scenario_file_is_named(capsys, tmp_path, content, message):
    path = tmp_path / 'broken.yaml'
    path.write_bytes(content)
    assert message in refused(capsys, 'run', str(path), '--in-process', '--out', str(tmp_path / 'bag'))


@pytest.mark.parametrize('name', ['missing.yaml', 'sub/missing.yaml', 'sub/missing'])
def test_a_missing_scenario_file_is_named_as_a_file(capsys, tmp_path, name):
    # A path is a file the user named: the scenario directory is not where it was looked for.
    path = tmp_path / name
    err = refused(capsys, 'run', str(path), '--in-process', '--out', str(tmp_path / 'bag'))
    assert err == f'uam: no such file {path}\n'


def test_an_unknown_scenario_name_lists_the_known_ones(capsys):
    err = refused(capsys, 'run', 'fig99', '--in-process')
    assert f"no scenario 'fig99' in {SCENARIOS}; known: fig07_vel_open, " in err and 'fig14_acc_impulse' in err


def test_a_directory_is_not_a_scenario(capsys, tmp_path):
    folder = tmp_path / 'folder.yaml'
    folder.mkdir()
    assert 'cannot be read as a scenario file' in refused(capsys, 'run', str(folder), '--in-process')


@pytest.mark.parametrize('value', ['0', '-1', 'nan', 'inf'])
def test_command_timeout_is_checked(capsys, tmp_path, value):
    assert '--command-timeout' in refused(capsys, 'run', 'fig12_acc', '--command-timeout', value,
                                          '--out', str(tmp_path / 'bag'))


def test_out_must_be_new_and_writable(capsys, tmp_path):
    afile = tmp_path / 'file'
    afile.write_text('')
    assert '--out: cannot create' in refused(capsys, 'run', 'fig12_acc', '--in-process', '--out', str(afile / 'bag'))
    assert '--out: cannot create' in refused(capsys, 'run', 'fig12_acc', '--in-process', '--out', '/proc/uam/bag')
    (tmp_path / 'bag.logs').mkdir()   # the logs of another run: never mixed with a new run's
    assert 'bag.logs exists already' in refused(capsys, 'run', 'fig12_acc', '--in-process',
                                                '--out', str(tmp_path / 'bag'))


def test_yaml_1_2_numbers():
    # YAML 1.1 reads 1e-4 as text; a user means a number.
    scenario = load_scenario(ROOT / 'config' / 'scenarios' / 'fig12_acc.yaml', ['dt=1e-4', 'clik.kp=1e2'])
    assert scenario.dt == 1e-4 and scenario.clik.kp == 100.0


def test_a_four_link_arm_starts(capsys, tmp_path):
    # The initial-condition solver works for every arm the parameters accept (n >= 4 included).
    arm = [item for key, value in (('masses', 0.3), ('inertias', 0.0016), ('lengths', 0.25), ('com_distances', 0.125))
           for item in ('--set', f'plant.arm.{key}={[value] * 4}')]
    assert main(['run', 'fig12_acc', *arm, *SHORT, '--in-process', '--out', str(tmp_path / 'bag')]) == 0
    assert 'completed' in capsys.readouterr().out


@pytest.mark.parametrize('option', [['--threshold', '-5'], ['--threshold', 'nan'], ['--band', '0']])
def test_score_options_are_checked(capsys, tmp_path, option):
    assert option[0] in refused(capsys, 'score', str(tmp_path), *option)


@pytest.mark.parametrize('content', ['{"a": 1}', '"text"', '7', '[1, 2]', '[{"schema_version": 1, "phases": []}]',
                                     '[' * 100_000 + ']' * 100_000])
def test_compare_refuses_what_is_not_a_saved_score(capsys, tmp_path, content):
    path = tmp_path / 'scores.json'
    path.write_text(content)
    assert main(['compare', str(path)]) == 1
    err = capsys.readouterr().err
    assert err.count('\n') == 1 and 'not a saved score' in err and 'Traceback' not in err


def test_compare_refuses_an_empty_list_and_what_is_not_a_file(capsys, tmp_path):
    empty = tmp_path / 'empty.json'
    empty.write_text('[]')
    assert main(['compare', str(empty)]) == 1
    assert 'no scores in' in capsys.readouterr().err
    fifo = tmp_path / 'fifo'
    os.mkfifo(fifo)
    assert main(['compare', str(fifo)]) == 1          # returns at once instead of blocking on the FIFO
    assert 'not a regular file' in capsys.readouterr().err
    assert main(['compare', '/dev/zero']) == 1
    assert 'not a regular file' in capsys.readouterr().err


def test_runs_never_take_the_readmes_example_domain():
    from uam_bringup.running.domain_id import DOMAIN_IDS, EXAMPLE_IDS
    readme = (ROOT / 'README.md').read_text()
    assert all(f'ROS_DOMAIN_ID={i}' in readme for i in EXAMPLE_IDS)
    assert not set(EXAMPLE_IDS) & set(DOMAIN_IDS) and 0 not in DOMAIN_IDS


def test_a_domain_another_participant_uses_is_skipped():
    # A socket bound where RTPS puts a participant of domain d (metatraffic unicast, 7400 + 250 d + 10)
    # is what a graph started by hand in that domain looks like from outside.
    import socket

    from uam_bringup.running.domain_id import PORT_BASE, domain_in_use, reserved_domain_id
    with reserved_domain_id() as first:
        taken = first.domain_id
    assert not domain_in_use(taken)
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as participant:
        participant.bind(('127.0.0.1', PORT_BASE + 250 * taken + 10))
        assert domain_in_use(taken) and not domain_in_use(taken + 1 if taken < 100 else taken - 1)
        with reserved_domain_id() as second:
            assert second.domain_id != taken
