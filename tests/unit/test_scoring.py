"""Offline scoring: exact metrics on a synthetic bag with a known error signal, the
comparison of two bags, partial and broken inputs, the JSON schema, and that scoring
needs no ROS."""

from __future__ import annotations

import dataclasses
import json
import math
import re
import resource
import shutil
import struct
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
import zstandard
from mcap.data_stream import RecordBuilder
from mcap.records import Chunk, Header

from uam_bringup.analysis.bag_reader import BagError, _sequence_damage, read_recording
from uam_bringup.analysis.score import SCHEMA_VERSION, score_recording
from uam_bringup.cli.main import main
from uam_bringup.configuration.paths import scenario_dir
from uam_bringup.configuration.run_info import RunInfo
from uam_bringup.configuration.scenario import load_scenario, scenario_from_mapping
from uam_bringup.export.bag import write_bag
from uam_bringup.running.runner import run_scenario
from uam_clik.trajectory import Trajectory
from uam_sim.disturbances.impulse import Impulse, ee_force
from uam_sim.models.servo import ACCELERATION, TORQUE, VELOCITY

DT = 1e-3
STEPS = 3000                      # 3 s
T_PATH, IMPULSE = 1.0, 1.5
TAU = 0.2                         # decay time of the synthetic impulse response [s]


def error_signal(t: np.ndarray) -> np.ndarray:
    """2 mm on the path, zero until the impulse, then 10 mm decaying with TAU."""
    return np.where(t < T_PATH, 0.002, np.where(t < IMPULSE, 0.0, 0.01 * np.exp(-(t - IMPULSE) / TAU)))


def synthetic_topics(error: np.ndarray, singular_from: int | None = None):
    """A run of len(error) steps as run_info() describes it (its trajectory's reference, its impulse's
    force: uam_bringup.analysis.consistency), the end-effector `error` [m] along x off the reference."""
    n = len(error)
    steps = np.arange(n)
    zeros2, zeros3 = np.zeros((n, 2)), np.zeros((n, 3))
    scenario = run_info(steps=n - 1).scenario
    trajectory = Trajectory(scenario.trajectory, scenario.initial.ee_start, ('x', 'z'))
    reference = [np.array(part) for part in zip(*(trajectory(k * DT) for k in steps), strict=True)]
    push = np.array([ee_force(scenario.impulses, k * DT) for k in steps])
    ee = reference[0] + np.column_stack([error, np.zeros(n)])     # ||x_e - x_e,des|| = error
    singular = np.zeros(n, dtype=bool)
    if singular_from is not None:
        singular[singular_from:] = True
    # The servo at the velocity limit of joint 1 on steps 100-149, at its torque limit on both
    # joints on 200-209; the CLIK at the acceleration limit of joint 2 on 300-329.
    servo_bits, clik_bits = np.zeros((n, 2), np.uint8), np.zeros((n, 2), np.uint8)
    servo_bits[100:150, 0] = VELOCITY
    servo_bits[200:210] |= TORQUE
    clik_bits[300:330, 1] = ACCELERATION
    return {
        'uam/state': {'step': steps, 'base_pose': np.column_stack([np.linspace(0, 0.05, n), zeros2]),
                       'base_twist': zeros3, 'q': np.tile([-1.3, -1.1], (n, 1)), 'dq': np.full((n, 2), 0.5),
                       'ddq': np.full((n, 2), -2.0), 'tau': np.full((n, 2), 0.25), 'ee_position': ee,
                       'ee_velocity': zeros2, 'cog_position': zeros2, 'momentum': zeros3,
                       'saturation': servo_bits},
        'uam/disturbance': {'step': steps, 'wind_velocity': zeros2, 'wind_force': zeros2, 'ee_force': push},
        'uam/measured': {'step': steps, 'base_pose': zeros3, 'base_twist': zeros3},
        'uam/thrust': {'step': steps, 'actuation': np.column_stack([np.full(n, 47.0), np.where(steps % 2, 1.0, -1.0)])},
        'uam/joint_command': {'step': steps, 'q': np.zeros((n, 2)), 'dq': np.zeros((n, 2)), 'ddq': np.zeros((n, 2))},
        'uam/ee_reference': {'step': steps, 'position': reference[0], 'velocity': reference[1],
                             'acceleration': reference[2]},
        'uam/clik_status': {'step': steps, 'error': ee - reference[0], 'error_norm': error,
                             'manipulability': np.ones(n),
                             'arm_manipulability': np.full(n, 0.05), 'singular': singular,
                             'saturation': clik_bits},
    }


def run_info(name='synthetic', seed=3, steps=STEPS - 1) -> RunInfo:
    """A run of `steps` steps: the path until T_PATH, one impulse at IMPULSE, velocity level."""
    return RunInfo(scenario_from_mapping({
        'name': name, 'seed': seed, 'dt': DT, 'clik': {'algorithm': 'velocity'},
        'trajectory': {'t_path': min(T_PATH, steps * DT), 't_post': steps * DT - min(T_PATH, steps * DT)},
        'impulses': [{'start': IMPULSE}] if steps * DT > IMPULSE else []}), 'test')


@pytest.fixture
def synthetic_bag(tmp_path):
    t = np.arange(STEPS) * DT
    return write_bag(tmp_path / 'synthetic', synthetic_topics(error_signal(t)), run_info())


@pytest.fixture(scope='module')
def whole_bag(tmp_path_factory):
    t = np.arange(STEPS) * DT
    return write_bag(tmp_path_factory.mktemp('whole') / 'synthetic', synthetic_topics(error_signal(t)), run_info())


def test_metrics_of_a_known_signal(synthetic_bag):
    score = score_recording(read_recording(synthetic_bag), threshold=0.005, band=1e-4)
    t = np.arange(STEPS) * DT
    e = error_signal(t)
    path, hold = score.phases['path'], score.phases['hold']
    assert path.max == pytest.approx(0.002, abs=1e-15) and path.rmse == pytest.approx(0.002, abs=1e-15)
    assert path.fraction_under == 1.0 and path.std == pytest.approx(0.0, abs=1e-15)
    hold_e = e[t >= T_PATH]
    assert hold.rmse == pytest.approx(math.sqrt(np.mean(hold_e ** 2)), rel=1e-12)
    assert hold.fraction_under == pytest.approx(np.mean(hold_e < 0.005), abs=1e-15)
    # Impulse: peak 10 mm at +0 s; inside 0.1 mm from the first sample with 0.01 e^(-x/TAU) < 1e-4,
    # i.e. x > TAU ln 100 = 0.921 s, on the 1 ms grid.
    (impulse,) = score.impulses
    assert impulse.peak == pytest.approx(0.01) and impulse.peak_time == pytest.approx(0.0, abs=1e-12)
    expected = math.ceil(TAU * math.log(100) / DT) * DT
    assert impulse.settling_time == pytest.approx(expected, abs=1.5 * DT)
    assert score.effort['u2'] == {'peak': 1.0, 'rms': 1.0}
    assert score.effort['joint_torque']['peak'] == pytest.approx(0.25)
    assert score.base['x_drift'] == pytest.approx(0.05) and score.base['max_abs_x'] == pytest.approx(0.05)
    assert score.status == 'completed' and score.events == [] and score.algorithm == 'velocity'
    # A tighter threshold changes the fraction exactly.
    assert score_recording(read_recording(synthetic_bag), threshold=0.001).phases['path'].fraction_under == 0.0


def test_limit_counts_go_through_the_bag(synthetic_bag):
    score = score_recording(read_recording(synthetic_bag))
    servo, clik = score.limits['servo'], score.limits['clik']
    assert servo['velocity'] == {'steps': 50, 'time': pytest.approx(50 * DT), 'first': pytest.approx(100 * DT)}
    assert servo['torque'] == {'steps': 10, 'time': pytest.approx(10 * DT), 'first': pytest.approx(200 * DT)}
    assert servo['position']['steps'] == servo['acceleration']['steps'] == 0 and servo['position']['first'] is None
    assert clik['acceleration']['steps'] == 30 and clik['velocity']['steps'] == 0
    assert score.figures()['servo.torque.steps'] == 10


def test_singular_events_and_verdict(tmp_path):
    t = np.arange(STEPS) * DT
    bag = write_bag(tmp_path / 'singular', synthetic_topics(error_signal(t), singular_from=2000), run_info())
    score = score_recording(read_recording(bag))
    assert score.status == 'failed' and score.verdict == 'failed: arm singular from t = 2.000 s'
    assert score.events == [{'time': 2.0, 'event': 'singular', 'steps': 1000}]


def test_truncated_bag_is_scored_up_to_its_last_message(synthetic_bag, tmp_path):
    mcap = next(synthetic_bag.glob('*.mcap'))
    cut = tmp_path / 'cut'
    cut.mkdir()
    (cut / 'cut.mcap').write_bytes(mcap.read_bytes()[: mcap.stat().st_size // 2])   # no metadata.yaml either
    recording = read_recording(cut)
    score = score_recording(recording)
    assert score.status == 'partial' and 'scored up to t = ' in score.verdict
    n = len(recording.topics['uam/state']['step'])
    assert 0 < n < STEPS
    np.testing.assert_array_equal(recording.topics['uam/state']['step'], np.arange(n))


def _empty_directory(p: Path) -> Path:
    p.mkdir()
    return p


def _random_mcap(p: Path) -> Path:
    p.mkdir()
    (p / 'x.mcap').write_bytes(np.random.default_rng(0).bytes(4096))
    return p


def _text_file(p: Path) -> Path:
    p = p.with_suffix('.txt')
    p.write_text('hello')
    return p


@pytest.mark.parametrize('make, message', [
    (_empty_directory, 'not a rosbag2 MCAP bag (no .mcap file in it)'),
    (_random_mcap, 'not a readable MCAP file'),
    (_text_file, 'not a bag'),
    (lambda p: p / 'missing', 'no such file or directory'),
])
def test_broken_inputs_give_one_clear_line(tmp_path, make, message):
    path = make(tmp_path / 'input')
    with pytest.raises(BagError, match=re.escape(message)):
        read_recording(path)
    result = subprocess.run([sys.executable, '-m', 'uam_bringup.cli', 'score', str(path)], capture_output=True,
                            text=True, timeout=60)
    assert result.returncode == 1
    assert result.stderr.count('\n') == 1 and 'Traceback' not in result.stderr
    assert message in result.stderr


def test_bag_without_the_needed_topics(tmp_path):
    topics = synthetic_topics(np.zeros(10))
    del topics['uam/ee_reference']
    bag = write_bag(tmp_path / 'partial_topics', topics, run_info(steps=9))
    with pytest.raises(BagError, match='no /uam/ee_reference messages'):
        read_recording(bag)


def test_comparison_json_and_csv(synthetic_bag, tmp_path):
    t = np.arange(STEPS) * DT
    other = write_bag(tmp_path / 'other', synthetic_topics(2 * error_signal(t)), run_info('other', 4))
    out = tmp_path / 'scores.json'
    result = subprocess.run([sys.executable, '-m', 'uam_bringup.cli', 'score', str(synthetic_bag), str(other),
                             '--json', str(out), '--csv', str(tmp_path / 'scores.csv'), '--plot',
                             str(tmp_path / 'figures')], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert 'comparison of the path phase' in result.stdout
    rows = [line for line in result.stdout.splitlines() if line.startswith(('synthetic ', 'other '))]
    assert len(rows) == 2 and '2.000' in rows[0] and '4.000' in rows[1]
    data = json.loads(out.read_text())
    assert [d['scenario'] for d in data] == ['synthetic', 'other']
    # The schema documented in docs/scoring.md.
    assert set(data[0]) == {'schema_version', 'bag', 'scenario', 'algorithm', 'seed', 'status', 'verdict',
                            'duration', 't_path', 'threshold', 'band', 'phases', 'impulses', 'base', 'effort',
                            'events', 'limits', 'units'}
    assert data[0]['schema_version'] == SCHEMA_VERSION == 4
    assert set(data[0]['phases']) == {'whole', 'path', 'hold', 'impulse_0'}
    assert set(data[0]['phases']['path']) == {'max', 'rmse', 'mean', 'median', 'std', 'min', 'fraction_under'}
    assert data[0]['units'] == {'x': 'm', 'z': 'm', 'pitch': 'rad'}
    assert set(data[0]['impulses'][0]) == {'start', 'peak', 'peak_time', 'settling_time'}
    assert set(data[0]['base']) == {'max_abs_x', 'max_abs_z', 'max_abs_pitch', 'x_drift', 'max_cog_offset'}
    assert set(data[0]['effort']) == {'u1', 'u2', 'joint_rate', 'joint_acceleration', 'joint_torque'}
    assert data[1]['phases']['path']['max'] == pytest.approx(0.004)
    # Saved results tabulated by a second command (evo_res style): the same comparison table.
    compared = subprocess.run([sys.executable, '-m', 'uam_bringup.cli', 'compare', str(out)], capture_output=True,
                              text=True, timeout=60)
    assert compared.returncode == 0, compared.stderr
    table = result.stdout[result.stdout.index('comparison of the path phase'):].split('\nfigures in')[0].strip()
    assert compared.stdout.strip() == table
    broken = tmp_path / 'broken.json'
    broken.write_text('[{"schema_version": 99}]')
    rejected = subprocess.run([sys.executable, '-m', 'uam_bringup.cli', 'compare', str(broken)], capture_output=True,
                              text=True, timeout=60)
    assert rejected.returncode == 1 and 'schema_version 99' in rejected.stderr
    csv_lines = (tmp_path / 'scores.csv').read_text().splitlines()
    assert csv_lines[0] == 'bag,scenario,algorithm,seed,status,phase,max,rmse,mean,median,std,min,fraction_under'
    assert len(csv_lines) == 1 + 2 * 4
    figures = sorted(p.name for p in (tmp_path / 'figures').iterdir())
    assert figures == ['comparison_error.png', *(f'{bag}_{kind}.png' for bag in ('other', 'synthetic')
                                                 for kind in ('components', 'error', 'plane', 'states'))]


def uam_without_ros(*args: str) -> subprocess.CompletedProcess:
    """`uam ARGS` in a process where every ROS 2 Python package is unimportable (conftest.RosBlocker)."""
    script = ('import sys\n'
              f'sys.path.insert(0, {str(Path(__file__).parent)!r})\n'
              'from conftest import RosBlocker\n'
              'sys.meta_path.insert(0, RosBlocker())\n'
              'from uam_bringup.cli.main import main\n'
              f'sys.exit(main({list(args)!r}))\n')
    return subprocess.run([sys.executable, '-c', script], capture_output=True, text=True, timeout=300)


def test_scoring_imports_no_ros(synthetic_bag):
    # `uam score` must run where only numpy, rosbags, mcap, yaml and matplotlib are installed:
    # with every ROS 2 Python package made unimportable, it still scores the bag.
    result = uam_without_ros('score', str(synthetic_bag), '--plot', str(synthetic_bag.parent / 'f'))
    assert result.returncode == 0, result.stderr
    assert 'completed' in result.stdout


def test_in_process_run_needs_no_ros(tmp_path):
    # `uam run --in-process`: the scenario in one process, its bag and its score, without ROS.
    bag = tmp_path / 'bag'
    result = uam_without_ros('run', 'fig12_acc', '--set', 'trajectory.t_path=0.3', '--set', 'trajectory.t_post=0.1',
                             '--in-process', '--out', str(bag))
    assert result.returncode == 0, result.stderr
    assert f'bag {bag} (in-process' in result.stdout and 'scenario fig12_acc' in result.stdout
    assert 'uam run: 400/400 steps' in result.stderr      # its progress, on stderr
    recording = read_recording(bag)
    assert recording.partial is None and recording.run_info.scenario.trajectory.t_path == 0.3
    np.testing.assert_array_equal(recording.topics['uam/state']['step'], np.arange(401))


def test_a_run_read_at_once_equals_one_message_at_a_time(tmp_path, monkeypatch):
    """The bag reader's batch decoding (one numpy record per topic, uam_sim.cdr) gives every
    array, with its dtype and shape, of rosbags' decoding one message at a time, on a real run."""
    from uam_bringup.analysis import bag_reader
    from uam_bringup.configuration.scenario import load_scenario
    from uam_bringup.running.runner import run_scenario
    path = Path(__file__).resolve().parents[2] / 'config' / 'scenarios' / 'fig13_acc_3dof.yaml'
    scenario = load_scenario(path, ['trajectory.t_path=0.2', 'trajectory.t_post=0.05'])
    bag = write_bag(tmp_path / 'bag', run_scenario(scenario).topics, RunInfo(scenario))
    at_once = read_recording(bag).topics
    decode = bag_reader._decode
    monkeypatch.setattr(bag_reader, '_decode', lambda *args: decode(*args, batch=False))
    one_by_one = read_recording(bag).topics
    assert at_once.keys() == one_by_one.keys()
    for topic, columns in one_by_one.items():
        assert columns.keys() == at_once[topic].keys()
        for name, expected in columns.items():
            got = at_once[topic][name]
            assert (got.dtype, got.shape) == (expected.dtype, expected.shape), (topic, name)
            np.testing.assert_array_equal(got, expected, err_msg=f'{topic}.{name}')
    assert at_once['uam/state']['q'].shape == (251, 3)


def _damaged(topics, topic: str, keep: np.ndarray) -> dict:
    """`topics` with the messages of `topic` reduced (or repeated) to the rows `keep`."""
    topics[topic] = {name: values[keep] for name, values in topics[topic].items()}
    return topics


@pytest.mark.parametrize('keep, damage', [
    (np.r_[0:STEPS, 100:600], '500 duplicated'),                    # a second publisher, say
    (np.r_[0:1000, 2138:STEPS], '1138 missing'),                     # a recorder that fell behind
    (np.r_[217:STEPS], '217 missing'),                               # the first messages never arrived
])
def test_damaged_message_sequences_are_corrupt(tmp_path, keep, damage):
    t = np.arange(STEPS) * DT
    bag = write_bag(tmp_path / 'damaged', _damaged(synthetic_topics(error_signal(t)), 'uam/thrust', keep), run_info())
    score = score_recording(read_recording(bag))
    assert score.status == 'corrupt' and damage in score.verdict and '/uam/thrust' in score.verdict
    result = subprocess.run([sys.executable, '-m', 'uam_bringup.cli', 'score', str(bag)], capture_output=True,
                            text=True, timeout=120)
    assert result.returncode == 3 and 'corrupt' in result.stdout


def test_messages_out_of_step_order_are_corrupt():
    # A bag written by our recorder holds each topic in arrival order; write_bag sorts, so
    # the check is exercised on the step sequence itself.
    t = np.arange(20) * DT
    topics = _damaged(synthetic_topics(error_signal(t)), 'uam/thrust', np.r_[0:10, 11, 10, 12:20])
    assert _sequence_damage(topics) == '/uam/thrust: 1 out of order of 20 messages'
    assert _sequence_damage(synthetic_topics(error_signal(t))) is None


@pytest.mark.parametrize('cut', [1, 100])
def test_a_bag_cut_short_by_a_few_bytes_is_salvaged(synthetic_bag, tmp_path, cut):
    mcap = next(synthetic_bag.glob('*.mcap'))
    damaged = tmp_path / 'cut'
    damaged.mkdir()
    (damaged / 'cut.mcap').write_bytes(mcap.read_bytes()[:-cut])
    recording = read_recording(damaged)
    assert recording.partial and recording.corrupt is None
    assert len(recording.topics['uam/state']['step']) > STEPS // 2


def test_a_half_bag_followed_by_zeros_is_salvaged(synthetic_bag, tmp_path):
    mcap = next(synthetic_bag.glob('*.mcap'))
    damaged = tmp_path / 'zeros'
    damaged.mkdir()
    data = mcap.read_bytes()
    (damaged / 'z.mcap').write_bytes(data[:len(data) // 2] + bytes(len(data) // 2))
    recording = read_recording(damaged)
    assert recording.partial and 0 < len(recording.topics['uam/state']['step']) < STEPS


MCAP_MAGIC = b'\x89MCAP0\r\n'


def _records_of(data: bytes) -> list[tuple[int, int, int]]:
    """(opcode, offset of its content, its length) of each record of a whole .mcap."""
    records, offset = [], len(MCAP_MAGIC)
    while offset < len(data) - len(MCAP_MAGIC):
        opcode, length = struct.unpack_from('<BQ', data, offset)
        records.append((opcode, offset + 9, length))
        offset += 9 + length
    return records


@pytest.mark.parametrize('opcode, which, damage', [
    # a chunk is named by the times of its messages (where it starts depends on the bytes before it)
    (0x06, 1, r'chunk 2 of the .mcap \(messages at t = (0\.9\d\d) \.\. 1\.9\d\d s\) fails its CRC check'),
    (0x07, 0, r'the data section of the .mcap fails its CRC check'),    # a message index, outside the chunks
])
def test_a_flipped_bit_is_found_by_its_crc_and_the_bag_is_corrupt(whole_bag, tmp_path, opcode, which, damage):
    # Before: every CRC was 0; a bit flipped in a chunk changed the numbers and the bag was scored completed.
    synthetic_bag = Path(shutil.copytree(whole_bag, tmp_path / 'bag'))
    mcap = next(synthetic_bag.glob('*.mcap'))
    data = bytearray(mcap.read_bytes())
    _, start, length = [record for record in _records_of(bytes(data)) if record[0] == opcode][which]
    data[start + length // 2] ^= 0x10
    mcap.write_bytes(bytes(data))
    score = score_recording(read_recording(synthetic_bag))
    found = re.search(damage, score.verdict)
    assert score.status == 'corrupt' and found, score.verdict
    if opcode == 0x06:   # scored up to the chunk before the damage: no later than the damaged chunk's first message
        scored = re.search(r'scored up to t = (\d+\.\d+) s', score.verdict)
        assert scored and 0.9 < float(scored.group(1)) <= float(found.group(1)), score.verdict


def test_the_mcap_that_metadata_yaml_names_is_read(whole_bag, tmp_path):
    # Before: the first .mcap by name was read, here a stray half copy: partial.
    synthetic_bag = Path(shutil.copytree(whole_bag, tmp_path / 'synthetic'))
    mcap = next(synthetic_bag.glob('*.mcap'))
    (synthetic_bag / 'a_stray.mcap').write_bytes(mcap.read_bytes()[:mcap.stat().st_size // 2])
    recording = read_recording(synthetic_bag)
    assert recording.partial is None and len(recording.topics['uam/state']['step']) == STEPS
    (synthetic_bag / 'metadata.yaml').unlink()
    with pytest.raises(BagError, match=r"2 \.mcap files \(a_stray\.mcap, synthetic\.mcap\) and no metadata\.yaml"):
        read_recording(synthetic_bag)


def _garbage_metadata(bag: Path) -> str:
    (bag / 'metadata.yaml').write_text('{{{: [')
    return 'metadata.yaml: not a rosbag2 metadata file'


def _no_file_named(bag: Path) -> str:
    (bag / 'metadata.yaml').write_text('rosbag2_bagfile_information: {relative_file_paths: []}')
    return 'metadata.yaml: relative_file_paths is []; a bag here has one .mcap file'


def _flipped_bit(bag: Path) -> str:
    mcap = next(bag.glob('*.mcap'))
    data = bytearray(mcap.read_bytes())
    _, start, length = [record for record in _records_of(bytes(data)) if record[0] == 0x06][1]
    data[start + length // 2] ^= 0x10
    mcap.write_bytes(bytes(data))
    return 'corrupt: chunk 2 of the .mcap (messages at t = '


def _cut(bag: Path) -> str:
    mcap = next(bag.glob('*.mcap'))
    mcap.write_bytes(mcap.read_bytes()[:mcap.stat().st_size // 2])
    (bag / 'metadata.yaml').unlink()
    return 'partial: the .mcap ends early'


@pytest.mark.parametrize('damage, commands', [
    (_garbage_metadata, ['export', 'animate', 'replay']), (_no_file_named, ['export', 'animate', 'replay']),
    (_flipped_bit, ['export', 'animate', 'replay']),
    (_cut, ['export']),    # animate and --replay take a cut bag: what it holds, its scenario
])
def test_commands_on_a_damaged_bag_say_what_is_wrong_in_one_line(whole_bag, tmp_path, capsys, damage, commands):
    # Before: tracebacks (rosbags on a missing or garbage metadata.yaml), or a corrupt bag carried on with exit 0.
    bag = Path(shutil.copytree(whole_bag, tmp_path / 'bag'))
    message = damage(bag)
    for command in commands:
        words = ['run', '--in-process', '--replay'] if command == 'replay' else [command]
        code = main([*words, str(bag), '--out', str(tmp_path / 'out')])
        err = capsys.readouterr().err
        assert code == 2 and err.count('\n') == 1 and 'Traceback' not in err, err
        assert message in err and not (tmp_path / 'out').exists()


def _mcap_header() -> bytes:
    builder = RecordBuilder()
    Header(profile='ros2', library='test').write(builder)
    return MCAP_MAGIC + builder.end()


def _huge_record() -> bytes:
    return _mcap_header() + struct.pack('<BQ', 0x05, 2 * 2**30) + bytes(64)     # a message claiming 2 GiB


def _inflating_chunk() -> bytes:
    builder = RecordBuilder()
    Chunk(message_start_time=0, message_end_time=0, uncompressed_size=2**30, uncompressed_crc=0, compression='zstd',
          data=zstandard.compress(bytes(2**20))).write(builder)               # 1 GiB claimed from ~100 bytes
    return _mcap_header() + builder.end()


def _zeros() -> bytes:
    return _mcap_header() + bytes(200 * 2**20)                                  # 200 MiB of zeros


@pytest.mark.parametrize('content', [_huge_record, _inflating_chunk, _zeros])
def test_reading_is_bounded(tmp_path, content):
    # Lengths are checked against the file before anything is allocated and chunks against
    # MAX_CHUNK before they inflate: `uam score` ends in one line well within 1 GiB and 30 s.
    bag = tmp_path / 'bag'
    bag.mkdir()
    (bag / 'crafted.mcap').write_bytes(content())

    def limit_memory() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (2**30, 2**30))

    start = time.monotonic()
    result = subprocess.run([sys.executable, '-m', 'uam_bringup.cli', 'score', str(bag)], capture_output=True,
                            text=True, timeout=30, preexec_fn=limit_memory)
    assert time.monotonic() - start < 30
    assert result.returncode == 1 and result.stderr.count('\n') == 1, result.stderr
    assert 'not a readable MCAP file' in result.stderr and 'MemoryError' not in result.stderr


class _GarbledRunInfo(RunInfo):
    def to_yaml(self) -> str:
        return 'scenario: [not, a, mapping]\n'


@pytest.mark.parametrize('info, damage', [
    # Before: each scored "completed" against a run that was not the recorded one.
    (lambda: run_info(steps=STEPS - 1, name='other_t_path'), None),     # the true one: no damage
    (lambda: RunInfo(dataclasses.replace(run_info().scenario, trajectory=dataclasses.replace(
        run_info().scenario.trajectory, t_path=0.8, t_post=2.199)), 'test'),
     r"uam/ee_reference.position is not the run info's trajectory from t = 0.001 s"),
    (lambda: RunInfo(dataclasses.replace(run_info().scenario, impulses=(
        *run_info().scenario.impulses, Impulse(start=2.5, peak=12.0))), 'test'),
     # the triangle is 0 at its start: the first step it pushes
     r"uam/disturbance.ee_force is not what the run info's impulses give from t = 2.501 s "
     r"\(recorded \[0.0, 0.0\], expected \[-0.12, 0.0\]\)"),
    (lambda: _GarbledRunInfo(run_info().scenario, 'test'),
     r'its run info cannot be read \(run info: no scenario mapping\)'),
])
def test_run_info_that_contradicts_the_recording_makes_it_corrupt(tmp_path, info, damage):
    t = np.arange(STEPS) * DT
    bag = write_bag(tmp_path / 'bag', synthetic_topics(error_signal(t)), info())
    score = score_recording(read_recording(bag))
    if damage is None:
        assert score.status == 'completed', score.verdict
        return
    assert score.status == 'corrupt' and re.search(damage, score.verdict), score.verdict


class _FutureRunInfo(RunInfo):
    """A run info this code cannot read as a scenario (a key a later version added), its model named."""

    def to_yaml(self) -> str:
        data = yaml.safe_load(super().to_yaml())
        data['scenario']['plant']['rotor_icing'] = True
        return yaml.safe_dump(data)


def test_a_bag_whose_scenario_cannot_be_read_is_read_as_the_model_its_run_info_names(tmp_path):
    """Its arrays are read with the coordinates of the model `model.name` gives (here the spatial model's
    roll, pitch and yaw, not the planar model's x, z, pitch over a quaternion), and the bag is marked corrupt."""
    record = run_scenario(load_scenario(scenario_dir() / 'spatial_fig12_acc.yaml',
                                        ['trajectory.t_path=0.2', 'trajectory.t_post=0.1']))
    bag = write_bag(tmp_path / 'bag', record.topics, _FutureRunInfo(record.scenario, 'test'))
    recording = read_recording(bag)
    assert recording.run_info is None and recording.model.name == 'spatial'
    score, whole = score_recording(recording), score_recording(record.recording())
    assert score.status == 'corrupt' and "unknown key plant.rotor_icing" in score.verdict, score.verdict
    assert score.base['max_abs_yaw'] == whole.base['max_abs_yaw']
    assert score.phases['whole'].max == whole.phases['whole'].max
