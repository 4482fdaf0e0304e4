"""Campaigns: specs and seeds, the journal and resume, the Dask engine (a killed worker, an
external scheduler), and the statistics on rows with known answers."""

from __future__ import annotations

import errno
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import cloudpickle
import dask
import numpy as np
import psutil
import pyarrow.parquet as pq
import pytest
from distributed import Client, LocalCluster

from uam_bringup.analysis.score import score_recording
from uam_bringup.campaign import controllers as controllers_table, report, stats
from uam_bringup.campaign.engine import RUNS_PER_WORKER, SCHEDULER_CONFIG, execute
from uam_bringup.campaign.results import CSV, JOURNAL, LOCK, PARQUET, SPEC, TORN, Journal, read_rows, write_tables
from uam_bringup.campaign.spec import PlannedRun, load_spec, plan, realization_seed, spec_from_mapping
from uam_bringup.campaign.task import error_row, identity, run_one, search_many
from uam_bringup.cli.main import main
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.running.runner import run_scenario
from uam_sim.params import ParameterError

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / 'config' / 'scenarios'
SHORT = {'trajectory.t_path': 0.15, 'trajectory.t_post': 0.05}


def files(*names: str) -> dict[str, Path]:
    return {name: SCENARIOS / f'{name}.yaml' for name in names}


def small_spec(**changes) -> dict:
    spec = {'name': 'test', 'scenarios': ['fig08_vel', 'fig12_acc'], 'seed': 3, 'realizations': 3,
            'points': [SHORT], 'compare': [['fig08_vel', 'fig12_acc']]}
    spec.update(changes)
    return spec


def uam(*args: str, **kwargs) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, '-m', 'uam_bringup.cli', *args], capture_output=True, text=True,
                          cwd=ROOT, env=dict(os.environ, UAM_ROOT=str(ROOT)), **kwargs)


def write_spec(tmp_path: Path, spec: dict) -> Path:
    path = tmp_path / 'spec.yaml'
    path.write_text(json.dumps(spec))   # JSON is YAML
    return path


# --- specs and seeds ---------------------------------------------------------------------------

def test_seeds_depend_on_the_campaign_seed_and_the_realization_only():
    spec = spec_from_mapping(small_spec(grid={'clik.kp': [50.0, 100.0]}))
    runs = plan(spec, files('fig08_vel', 'fig12_acc'))
    assert len(runs) == spec.size == 2 * 2 * 3
    assert [r.seed for r in runs] == [r.seed for r in plan(spec, files('fig08_vel', 'fig12_acc'))]
    by_realization: dict[int, set[int]] = {}
    for run in runs:
        by_realization.setdefault(run.realization, set()).add(run.seed)
    # Every point and scenario of one realization shares its seed (paired draws); realizations differ.
    assert all(len(seeds) == 1 for seeds in by_realization.values())
    assert len({seeds.pop() for seeds in by_realization.values()}) == 3
    assert runs[0].seed == realization_seed(3, 0) != realization_seed(4, 0)


def test_a_run_is_reproduced_alone_by_its_command():
    spec = spec_from_mapping(small_spec(grid={'clik.kp': [80.0]}))
    run = plan(spec, files('fig08_vel', 'fig12_acc'))[4]
    row = run_one(run)
    command = run.command.split()
    assert command[:3] == ['uam', 'run', run.scenario]
    seed = int(command[command.index('--seed') + 1])
    sets = [command[i + 1].strip("'") for i, word in enumerate(command) if word == '--set']
    alone = load_scenario(SCENARIOS / f'{run.scenario}.yaml', sets, seed)
    figures = score_recording(run_scenario(alone).recording()).figures()
    assert {key: row[key] for key in figures} == figures
    assert row['realization'] == 1 and row['set.clik.kp'] == 80.0


@pytest.mark.parametrize('change, message', [
    ({'colour': 'red'}, 'colour: not a campaign key; allowed: name, description, scenarios'),
    ({'realizations': 0}, 'realizations: expected an integer in [1, 100000], got 0'),
    ({'grid': {'clik.kp': []}}, 'grid.clik.kp: an empty list gives no runs'),
    ({'grid': {'clik.kp': 5}}, 'grid.clik.kp: expected a list of values, got 5'),
    ({'scenarios': []}, 'scenarios: name at least one scenario'),
    ({'compare': [['fig08_vel', 'fig09_vel_3dof']]}, "compare: 'fig09_vel_3dof' is not one of the scenarios"),
    ({'grid': {'trajectory.t_path': [1.0]}}, 'points[0].trajectory.t_path: also a grid key'),
    ({'scenarios': ['fig12_acc', 'fig12_acc'], 'compare': []}, "scenarios: 'fig12_acc' is listed 2 times"),
])
def test_bad_specs_name_the_key(change, message):
    with pytest.raises(ParameterError) as error:
        spec_from_mapping(small_spec(**change))
    assert message in str(error.value)


@pytest.mark.parametrize('keys', [7, 12])
def test_a_huge_grid_is_refused_without_building_it(keys):
    grid = {f'clik.k{i}': [float(v) for v in range(10)] for i in range(keys)}
    start = time.monotonic()
    with pytest.raises(ParameterError, match=rf'the spec has {2 * 10 ** keys * 3} runs \(2 scenarios x '
                                             rf'{10 ** keys} points x 3 realizations\), more than the 1000000'):
        spec_from_mapping(small_spec(grid=grid, points=[]))
    assert time.monotonic() - start < 1.0   # 42 s and 3.5 GB for 7 keys before; 12 never returned


def test_a_bad_scenario_key_fails_before_anything_runs():
    spec = spec_from_mapping(small_spec(grid={'clik.kq': [1.0]}))
    with pytest.raises(ParameterError, match=r'fig08_vel at .*clik.kq=1.0: unknown key clik.kq; allowed: algorithm'):
        plan(spec, files('fig08_vel', 'fig12_acc'))


def test_bad_command_lines_give_one_line_and_start_nothing(tmp_path):
    spec = write_spec(tmp_path, small_spec(grid={'clik.kp': []}))
    result = uam('campaign', str(spec), '--out', str(tmp_path / 'out'))
    assert result.returncode == 2 and result.stderr.strip().count('\n') == 0, result.stderr
    assert 'grid.clik.kp: an empty list' in result.stderr
    good = write_spec(tmp_path, small_spec())
    start = time.monotonic()
    result = uam('campaign', str(good), '--out', str(tmp_path / 'out'), '--scheduler', 'tcp://127.0.0.1:9',
                 timeout=120)
    assert result.returncode == 2, result.stderr
    assert 'uam: --scheduler: cannot reach tcp://127.0.0.1:9 within 10 s' in result.stderr
    assert time.monotonic() - start < 60
    assert not (tmp_path / 'out').exists()
    result = uam('campaign', str(good), '--out', str(tmp_path / 'out'), '--scheduler', 'tcp://127.0.0.1:9',
                 '--workers', '2')
    assert result.returncode == 2 and 'uam: --workers: a scheduler has the workers started for it' in result.stderr


# --- the journal and resume --------------------------------------------------------------------

def test_a_torn_last_line_is_a_run_not_done(tmp_path):
    spec = spec_from_mapping(small_spec())
    runs = plan(spec, files('fig08_vel', 'fig12_acc'))
    journal = Journal(tmp_path, spec, runs)
    journal.append(error_row(runs[0], 'first'))
    journal.append(error_row(runs[1], 'second'))
    journal.close()
    with open(tmp_path / JOURNAL, 'a') as handle:
        handle.write('{"run_id": "fig08_vel/0/2", "sta')
    assert [row['run_id'] for row in read_rows(tmp_path)] == [runs[0].run_id, runs[1].run_id]
    other = spec_from_mapping(small_spec(realizations=4))
    with pytest.raises(ParameterError, match='holds the results of another spec'):
        Journal(tmp_path, other, plan(other, files('fig08_vel', 'fig12_acc')))


def test_a_point_that_sets_a_mapping_goes_to_both_tables(tmp_path):
    limits = {'velocity': 5.55, 'position': [[-3.1, 0.0], [-2.9, 2.9]]}
    rows = [{'run_id': 'a/0/0', 'status': 'completed', 'set.plant.joint_limits': limits, 'trace': [0.0, 1.0]},
            {'run_id': 'a/1/0', 'status': 'completed', 'trace': [0.5]}]
    write_tables(tmp_path, rows)
    assert pq.read_table(tmp_path / PARQUET).column('set.plant.joint_limits').to_pylist()[0] == limits
    text = (tmp_path / CSV).read_text()
    assert 'trace' not in text.splitlines()[0] and json.dumps(limits).replace('"', '""') in text


def journal_of(folder: Path, spec_mapping: dict | None = None, scenario_files: dict[str, Path] | None = None):
    """A Journal on `folder` for a spec (small_spec() unless told) and its planned runs."""
    spec = spec_from_mapping(spec_mapping or small_spec())
    runs = plan(spec, scenario_files or files(*spec.scenarios))
    return Journal(folder, spec, runs), runs


def test_a_torn_last_line_is_set_aside_before_the_next_row(tmp_path):
    journal, runs = journal_of(tmp_path)
    journal.append(error_row(runs[0], 'first'))
    journal.close()
    fragment = '{"run_id": "fig08_vel/0/2", "sta'
    with open(tmp_path / JOURNAL, 'a') as handle:   # what a full disk leaves mid-write
        handle.write(fragment)
    journal, _ = journal_of(tmp_path)
    journal.append(error_row(runs[1], 'second'))
    journal.close()
    assert (tmp_path / TORN).read_text() == fragment + '\n'
    assert [row['run_id'] for row in read_rows(tmp_path)] == [runs[0].run_id, runs[1].run_id]
    # A whole row that lost only its newline is kept, and the folder stays usable.
    with open(tmp_path / JOURNAL, 'a') as handle:
        handle.write(json.dumps(error_row(runs[2], 'third')))
    journal, _ = journal_of(tmp_path)
    journal.append(error_row(runs[3], 'fourth'))
    journal.close()
    assert [row['run_id'] for row in read_rows(tmp_path)] == [run.run_id for run in runs[:4]]
    assert (tmp_path / TORN).read_text() == fragment + '\n'


@pytest.mark.parametrize('content', [b'', b'\x00\x00\x00', b'name: [unclosed'])
def test_an_empty_or_unreadable_spec_file_is_written_again(tmp_path, content):
    (tmp_path / SPEC).write_bytes(content)   # an older campaign's write on a full disk
    journal, runs = journal_of(tmp_path)
    journal.append(error_row(runs[0], 'first'))
    journal.close()
    assert load_spec(tmp_path / SPEC) == spec_from_mapping(small_spec())
    # With runs in the journal the spec cannot be guessed: refused, naming the file.
    (tmp_path / SPEC).write_bytes(content)
    with pytest.raises(ParameterError, match=f'{SPEC} is empty or unreadable but {JOURNAL} holds runs'):
        journal_of(tmp_path)


def test_the_spec_file_is_written_whole_or_not_at_all(tmp_path, monkeypatch):
    real_write = os.write

    def full_disk(fd: int, data: bytes) -> int:
        # A real full disk cannot be had in a test: the write stores a part, then fails as one would.
        if os.readlink(f'/proc/self/fd/{fd}').endswith(SPEC + '.tmp'):
            real_write(fd, data[:10])
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        return real_write(fd, data)
    monkeypatch.setattr(os, 'write', full_disk)
    with pytest.raises(ParameterError, match='cannot write .*No space left on device'):
        journal_of(tmp_path / 'out')
    assert sorted(path.name for path in (tmp_path / 'out').iterdir()) == [LOCK]
    monkeypatch.undo()
    journal, _ = journal_of(tmp_path / 'out')   # the folder is usable: not "another spec"
    journal.close()
    assert load_spec(tmp_path / 'out' / SPEC) == spec_from_mapping(small_spec())


@pytest.mark.parametrize('line', ['{"foo": 1}', '[1, 2]', '{"run_id": "fig08_vel/0/0"}', '"text"',
                                  '{"run_id": 5, "status": "completed"}', '{"run_id": "a", "status": null}'])
def test_a_row_of_the_wrong_shape_is_named(capsys, tmp_path, monkeypatch, line):
    journal, runs = journal_of(tmp_path)
    journal.append(error_row(runs[0], 'first'))
    journal.close()
    with open(tmp_path / JOURNAL, 'a') as handle:
        handle.write(line + '\n')
    with pytest.raises(ParameterError, match=f'{JOURNAL}:2: not a journal row'):
        journal_of(tmp_path)
    monkeypatch.setenv('UAM_ROOT', str(ROOT))
    assert main(['campaign', 'report', str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.count('\n') == 1 and f'{JOURNAL}:2: not a journal row' in err and 'Traceback' not in err, err


def test_a_second_campaign_on_the_same_folder_is_refused_at_once(tmp_path):
    spec = write_spec(tmp_path, small_spec())
    out = tmp_path / 'out'
    holder = subprocess.Popen(   # another process holding the folder, as a running campaign does
        [sys.executable, '-c', 'import sys, time; sys.path.insert(0, sys.argv[1]); import test_campaign as t; '
         'journal, _ = t.journal_of(t.Path(sys.argv[2])); print("held", flush=True); time.sleep(120)',
         str(Path(__file__).parent), str(out)], cwd=ROOT, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline() == 'held\n'
        start = time.monotonic()
        result = uam('campaign', str(spec), '--out', str(out), '--workers', '1', timeout=120)
        assert result.returncode == 2 and result.stderr.count('\n') == 1, result.stderr
        assert f'--out: {out} is in use by another `uam campaign` (pid {holder.pid})' in result.stderr
        assert 'workers at' not in result.stdout and time.monotonic() - start < 30   # no cluster started
        with pytest.raises(ParameterError, match='is in use by another `uam campaign`'):
            journal_of(out)
    finally:
        holder.kill()
        holder.wait(timeout=30)
    journal, _ = journal_of(out)   # the lock ends with its process, however it ends
    journal.close()


def test_a_scenario_edited_between_stop_and_resume_is_refused(tmp_path):
    scenario = tmp_path / 'fig12_acc.yaml'
    text = (SCENARIOS / 'fig12_acc.yaml').read_text()
    scenario.write_text(text)
    spec = small_spec(scenarios=['fig12_acc'], compare=[])
    journal, _ = journal_of(tmp_path / 'out', spec, {'fig12_acc': scenario})
    journal.close()
    scenario.write_text('# a comment changes nothing\n' + text)
    journal, _ = journal_of(tmp_path / 'out', spec, {'fig12_acc': scenario})
    journal.close()
    scenario.write_text(text + 'seed: 7\n')
    with pytest.raises(ParameterError, match=r'the scenario fig12_acc changed since this campaign started'):
        journal_of(tmp_path / 'out', spec, {'fig12_acc': scenario})


def test_a_full_disk_stops_the_campaign_in_one_line_and_keeps_every_row(capsys, tmp_path, monkeypatch):
    spec = write_spec(tmp_path, small_spec(realizations=2))
    out = tmp_path / 'out'
    real_write, rows_written = os.write, []

    def full_disk(fd: int, data: bytes) -> int:
        # A real full disk cannot be had in a test: after two rows the journal's write stores
        # part of the third row, then fails with ENOSPC, as a filling disk does.
        if os.readlink(f'/proc/self/fd/{fd}').endswith(JOURNAL):
            if len(rows_written) == 2:
                real_write(fd, data[:25])
                raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
            rows_written.append(data)
        return real_write(fd, data)
    monkeypatch.setattr(os, 'write', full_disk)
    monkeypatch.setenv('UAM_ROOT', str(ROOT))
    assert main(['campaign', str(spec), '--out', str(out), '--workers', '1']) == 1
    err = capsys.readouterr().err
    stopped = [line for line in err.splitlines() if 'No space left on device' in line]
    assert len(stopped) == 1 and 'Traceback' not in err, err
    assert (f'stopped, cannot write {out / JOURNAL} (No space left on device, errno 28); 2 of 4 runs done, '
            f'kept in {out}; the same command resumes once there is space') in stopped[0]
    assert len(read_rows(out)) == 2
    monkeypatch.setattr(os, 'write', real_write)   # space again
    assert main(['campaign', str(spec), '--out', str(out), '--workers', '1']) == 0
    ids = [json.loads(line)['run_id'] for line in (out / JOURNAL).read_text().splitlines()]
    assert len(ids) == len(set(ids)) == 4 and (out / TORN).exists()


def test_a_killed_campaign_resumes_with_the_missing_runs_only(tmp_path):
    spec = write_spec(tmp_path, small_spec(realizations=8))
    out = tmp_path / 'out'
    command = [sys.executable, '-m', 'uam_bringup.cli', 'campaign', str(spec), '--out', str(out), '--workers', '1']
    process = subprocess.Popen(command, cwd=ROOT, env=dict(os.environ, UAM_ROOT=str(ROOT)), start_new_session=True,
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and len(read_rows(out)) < 3:
        time.sleep(0.05)
    os.killpg(process.pid, signal.SIGKILL)   # the campaign and its workers, without warning
    process.wait(timeout=30)
    kept = {row['run_id'] for row in read_rows(out)}
    assert 3 <= len(kept) < 16
    result = uam('campaign', str(spec), '--out', str(out), '--workers', '1', timeout=300)
    assert result.returncode == 0, result.stderr
    assert f'({len(kept)} done already)' in result.stdout
    lines = [json.loads(line) for line in (out / JOURNAL).read_text().splitlines() if line.endswith('}')]
    ids = [row['run_id'] for row in lines]
    assert sorted(ids) == sorted(run.run_id for run in plan(spec_from_mapping(small_spec(realizations=8)),
                                                            files('fig08_vel', 'fig12_acc')))
    assert len(ids) == len(set(ids)) == 16       # none lost, none done twice
    assert (out / PARQUET).exists()


# --- the Dask engine ---------------------------------------------------------------------------

def dies_once(run: PlannedRun, marker: Path, always: str):
    """A task that kills its worker process: every time for run `always`, the first time for the others."""
    if run.run_id == always or not marker.exists():
        marker.touch()
        os._exit(1)
    return {**identity(run), 'status': 'completed'}


@pytest.fixture
def local_client():
    with dask.config.set(SCHEDULER_CONFIG):
        cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    client = Client(cluster)
    yield client
    client.close()
    cluster.close()


def test_a_worker_that_dies_costs_that_run_only(tmp_path, local_client):
    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    spec = spec_from_mapping(small_spec(realizations=2))
    runs = plan(spec, files('fig08_vel', 'fig12_acc'))
    journal = Journal(tmp_path / 'out', spec, runs)
    marker = tmp_path / 'died'
    always = runs[3].run_id
    ran = execute(runs, journal, local_client, task=lambda run: dies_once(run, marker, always))
    journal.close()
    rows = {row['run_id']: row for row in read_rows(tmp_path / 'out')}
    assert ran == len(rows) == 4
    assert rows[always]['status'] == 'error' and 'KilledWorker' in rows[always]['error']
    # The run whose worker died the first time was retried and finished.
    assert [rows[r.run_id]['status'] for r in runs if r.run_id != always] == ['completed'] * 3


def tasks_in_flight(dask_scheduler) -> int:
    """The scheduler's tasks not finished yet (queued, waiting or running)."""
    return sum(task.state in ('queued', 'no-worker', 'waiting', 'processing') for task in dask_scheduler.tasks.values())


def test_runs_are_submitted_in_a_bounded_window(tmp_path, local_client):
    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    spec = spec_from_mapping(small_spec(realizations=30))
    runs = plan(spec, files('fig08_vel', 'fig12_acc'))
    journal = Journal(tmp_path / 'out', spec, runs)
    in_flight: list[int] = []
    real_append = journal.append

    def append(row):   # as each row arrives: how much the scheduler holds
        in_flight.append(local_client.run_on_scheduler(tasks_in_flight))
        real_append(row)
    journal.append = append
    ran = execute(runs, journal, local_client, task=lambda run: time.sleep(0.1) or {**identity(run), 'status': 'done'})
    journal.close()
    assert ran == len(read_rows(tmp_path / 'out')) == 60
    window = RUNS_PER_WORKER * 2
    assert max(in_flight) <= window < 60, in_flight    # all 60 at once before
    assert sorted(in_flight)[len(in_flight) // 2] >= window - 2, in_flight   # and the window kept full


@pytest.fixture
def external_cluster(tmp_path):
    """A `dask scheduler` and one `dask worker` on 127.0.0.1, started as a user would."""
    scheduler_file = tmp_path / 'scheduler.json'
    dask_cli = str(Path(sys.executable).with_name('dask'))
    env = dict(os.environ, UAM_ROOT=str(ROOT), DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES='1',
               DASK_DISTRIBUTED__SCHEDULER__WORKER_SATURATION='1.0')
    scheduler = subprocess.Popen([dask_cli, 'scheduler', '--host', '127.0.0.1', '--port', '0', '--no-dashboard',
                                  '--scheduler-file', str(scheduler_file)], env=env, stderr=subprocess.DEVNULL)
    processes = [scheduler]
    try:
        deadline = time.monotonic() + 60
        while not scheduler_file.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        address = json.loads(scheduler_file.read_text())['address']
        worker = subprocess.Popen([dask_cli, 'worker', address, '--nworkers', '1', '--nthreads', '1',
                                   '--no-dashboard'], env=env, stderr=subprocess.DEVNULL)
        processes.append(worker)
        with Client(address, timeout=30) as client:
            client.wait_for_workers(1, timeout=60)
        yield address, scheduler, worker
    finally:
        for process in reversed(processes):
            if process.poll() is None:
                process.terminate()
                process.wait(timeout=30)


def test_a_campaign_on_an_external_scheduler_and_worker(tmp_path, external_cluster):
    address, _, worker = external_cluster
    spec = write_spec(tmp_path, small_spec(realizations=2))
    result = uam('campaign', str(spec), '--out', str(tmp_path / 'out'), '--scheduler', address, timeout=300)
    assert result.returncode == 0, result.stderr
    assert f'1 workers at {address}' in result.stdout
    pids = {child.pid for child in psutil.Process(worker.pid).children(recursive=True)}
    rows = read_rows(tmp_path / 'out')
    assert len(rows) == 4
    assert {int(row['worker'].rsplit(':', 1)[1]) for row in rows} <= pids   # run by that worker


def test_a_lost_scheduler_keeps_the_finished_runs(tmp_path, external_cluster):
    address, scheduler, _ = external_cluster
    spec = write_spec(tmp_path, small_spec(realizations=10))
    out = tmp_path / 'out'
    campaign = subprocess.Popen([sys.executable, '-m', 'uam_bringup.cli', 'campaign', str(spec), '--out', str(out),
                                 '--scheduler', address], cwd=ROOT, env=dict(os.environ, UAM_ROOT=str(ROOT)),
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and len(read_rows(out)) < 2:
        time.sleep(0.05)
    scheduler.kill()
    _, stderr = campaign.communicate(timeout=120)
    kept = read_rows(out)
    assert campaign.returncode == 1, stderr
    assert 2 <= len(kept) < 20 and all(row["status"] == "completed" for row in kept), [r.get("error") for r in kept]
    assert f'the scheduler is gone; {len(kept)} of 20 runs done, kept in {out}; the same command resumes' in stderr
    assert 2 <= len(kept) < 20 and all(row["status"] == "completed" for row in kept), [r.get("error") for r in kept]
    result = uam('campaign', str(spec), '--out', str(out), '--workers', '1', timeout=300)
    assert result.returncode == 0, result.stderr
    assert len(read_rows(out)) == 20


# --- statistics --------------------------------------------------------------------------------

def test_wilson_interval_of_90_in_100():
    interval = stats.wilson(90, 100)
    assert interval.value == 0.9
    # Wilson 95 %: (p + z²/2n ± z sqrt(p(1-p)/n + z²/4n²)) / (1 + z²/n), z = 1.959964
    assert interval.low == pytest.approx(0.8256, abs=1e-4)
    assert interval.high == pytest.approx(0.9448, abs=1e-4)
    assert stats.wilson(0, 10).low == 0.0 and stats.wilson(10, 10).high == pytest.approx(1.0)


def test_quantile_and_paired_on_known_data():
    x = np.arange(1.0, 102.0)
    median = stats.quantile(x, 0.5)
    assert median.value == 51.0 and median.low < 51.0 < median.high
    assert stats.quantile(x, 0.5) == median      # seeded: the same report every time
    rng = np.random.default_rng(0)
    b = rng.normal(size=50)
    result = stats.paired(b + 1.0, b)
    assert result.pairs == 50 and result.median_difference == pytest.approx(1.0)
    assert result.first_larger == 1.0 and result.p_value < 1e-6


def test_report_of_synthetic_rows_gives_the_known_share():
    spec = spec_from_mapping(small_spec(scenarios=['fig12_acc'], compare=[], realizations=100))
    runs = plan(spec, files('fig12_acc'))
    rows = [{**identity(run), 'status': 'completed', 'claim_holds': run.realization < 90,
             'max_error': 0.001 * (1 + run.realization), 'path.rmse': 0.0005, 'trace': [0.0, 0.001], 'trace_dt': 0.1}
            for run in runs]
    text = report.markdown(spec, rows, {'fig12_acc': 'max error always below 4 mm'})
    assert '| fig12_acc | max error always below 4 mm | 100 | 0 | 90.0% [82.6%, 94.5%] |' in text
    assert '| fig12_acc | max error [mm] | 50.5 [' in text


def test_report_figures_of_a_grid_and_of_an_envelope(tmp_path):
    spec = spec_from_mapping(small_spec(scenarios=['fig12_acc'], compare=[], realizations=5,
                                        grid={'clik.kp': [50.0, 100.0]}))
    runs = plan(spec, files('fig12_acc'))
    rows = [{**identity(run), 'status': 'completed', 'claim_holds': run.realization < 3, 'max_error': 0.001,
             'path.rmse': 0.0005, 'trace': [0.0, 0.001, 0.002], 'trace_dt': 0.1} for run in runs]
    written = report.write_figures(spec, report.groups_of(spec, rows), tmp_path / 'grid')
    assert sorted(path.name for path in written) == ['test_clik_kp.png', 'test_error_band.png', 'test_max_error.png']
    envelope = spec_from_mapping(small_spec(scenarios=['fig10_vel_impulse'], compare=[], realizations=3,
                                            points=[{**SHORT, 'impulses.0.start': 0.1}],
                                            grid={'impulses.0.direction': [0.0, 1.5, 3.0]},
                                            bisect={'key': 'impulses.0.peak', 'low': 0.0, 'high': 64.0,
                                                    'tolerance': 1.0}))
    runs = plan(envelope, files('fig10_vel_impulse'))
    rows = [{**identity(run), 'status': 'completed', 'threshold': None if run.run_id.split('/')[1] == '2' else 12.0,
             'tested': [[64.0, False, None], [12.0, False, None], [11.0, True, 0.8]]} for run in runs]
    written = report.write_figures(envelope, report.groups_of(envelope, rows), tmp_path / 'envelope')
    assert sorted(path.name for path in written) == ['test_settling.png', 'test_threshold_impulses_0_direction.png']
    text = report.markdown(envelope, rows, {})
    assert '| fig10_vel_impulse (impulses.0.direction=3.0) | 3 | - | - | - | 3 |' in text
    assert '| fig10_vel_impulse (impulses.0.direction=0.0) | 3 | 12 [12, 12] |' in text


def test_a_flag_or_a_name_is_drawn_as_categories(tmp_path):
    # pid.control_x is true or false: a figure each for the grid and the envelope, two named ticks,
    # the series beside each other, no line joining the categories.
    grid = {'pid.control_x': [False, True], 'clik.algorithm': ['velocity', 'acceleration']}
    spec = spec_from_mapping(small_spec(scenarios=['fig12_acc'], compare=[], realizations=3, grid=grid))
    rows = [{**identity(run), 'status': 'completed', 'claim_holds': run.realization < 2, 'max_error': 0.001,
             'path.rmse': 0.0005, 'trace': [0.0, 0.001], 'trace_dt': 0.1} for run in plan(spec, files('fig12_acc'))]
    groups = report.groups_of(spec, rows)
    written = report.write_figures(spec, groups, tmp_path / 'grid')
    assert {'test_pid_control_x.png', 'test_clik_algorithm.png'} <= {path.name for path in written}
    assert [(key, numeric) for key, _, numeric in report._varied_keys(spec, groups)] == [
        ('pid.control_x', False), ('clik.algorithm', False)]
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots()
    report._categories(ax, [False, True], 'pid.control_x')
    assert [label.get_text() for label in ax.get_xticklabels()] == ['false', 'true']
    assert ax.get_xlabel() == 'pid.control_x (categories)'
    plt.close(fig)
    # Two series per category, a quarter of a tick apart; a numeric key keeps its values.
    np.testing.assert_allclose(report._positions([False, True], False, [True, False], 1, 2), [1.125, 0.125])
    np.testing.assert_allclose(report._positions([0.5, 2.0], True, [2.0, 0.5], 1, 2), [2.0, 0.5])
    assert report.with_unit('impulses.0.peak') == 'impulses.0.peak [N]' and report.with_unit('clik.kp') == 'clik.kp'
    # A polar curve is closed only where the directions go round the circle.
    assert not report._around(np.array([0.0, 1.5707963, 3.141592653589793]))
    assert report._around(np.array([0.0, 1.6, 3.2, 4.8]))


def test_a_search_finds_the_threshold_within_its_tolerance():
    # fig10 without wind and noise at the maximum model error is deterministic: the bisection's
    # threshold must fail and the value one tolerance below must not.
    spec = spec_from_mapping({'name': 'search', 'scenarios': ['fig10_vel_impulse'], 'realizations': 1,
                              'points': [{'trajectory.t_path': 0.5, 'trajectory.t_post': 1.5, 'impulses.0.start': 0.5}],
                              'bisect': {'key': 'impulses.0.peak', 'low': 0.0, 'high': 40.0, 'tolerance': 1.0}})
    run, = plan(spec, files('fig10_vel_impulse'))
    row = run_one(run)
    threshold, survived = row['threshold'], row['survived']
    assert threshold is not None and survived is not None and 0 < threshold - survived <= 1.0
    assert len(row['tested']) <= spec.bisect.steps
    assert not run_scenario(run.build(f'impulses.0.peak={threshold}')).verdict.completed
    assert run_scenario(run.build(f'impulses.0.peak={survived}')).verdict.completed


def test_searches_side_by_side_in_the_batched_engine_try_what_each_alone_tries():
    # Three realizations (model error sampled, wind and noise on) in two directions: every search of the batch
    # tries the same values with the same verdicts as the per-run search, and finds the same threshold.
    spec = spec_from_mapping({'name': 'searches', 'scenarios': ['fig10_vel_impulse'], 'realizations': 3,
                              'points': [{'trajectory.t_path': 0.3, 'trajectory.t_post': 0.7, 'impulses.0.start': 0.3,
                                          'model_error.mode': 'sampled', 'wind.enabled': True,
                                          'noise.enabled': True}],
                              'grid': {'impulses.0.direction': [0.0, 3.141592653589793]},
                              'bisect': {'key': 'impulses.0.peak', 'low': 0.0, 'high': 64.0, 'tolerance': 2.0}})
    runs = plan(spec, files('fig10_vel_impulse'))
    batched = search_many(runs)   # (run_many hands a task's searches to it)
    assert len(batched) == len(runs) == 6
    for run, row in zip(runs, batched, strict=True):
        alone = run_one(run)
        assert row['run_id'] == run.run_id and row['status'] == 'completed'
        assert (row['threshold'], row['survived'], row['verdict']) == (alone['threshold'], alone['survived'],
                                                                       alone['verdict'])
        assert [attempt[:2] for attempt in row['tested']] == [attempt[:2] for attempt in alone['tested']]
        for (*_, settling), (*_, expected) in zip(row['tested'], alone['tested'], strict=True):
            assert (settling is None) == (expected is None)
            assert settling is None or settling == pytest.approx(expected, abs=1e-9)
    assert {row['threshold'] for row in batched} - {None}   # some searches found a threshold within the range


# --- the controllers table ---------------------------------------------------------------------

def test_the_controllers_table_plans_every_variant_and_takes_medians():
    """Every variant's overrides are valid on its scenarios (plan builds each one), and a line of
    the table is the medians of that variant's rows, found by its point."""
    def path(name):
        return SCENARIOS / f'{name}.yaml'
    rows = {}
    for links in (2, 3):
        for kind, spec in controllers_table.specs(links, 2).items():
            runs = plan(spec, files(*spec.scenarios))
            assert len(runs) == spec.size == len(spec.grid_points) * spec.realizations
            rows[f'{links}:{kind}'] = [
                {**identity(run), 'status': 'completed', 'path.max': 0.001 * (1 + run.realization),
                 'path.rmse': 0.0005, 'base.max_abs_x': 0.1, 'base.max_abs_pitch': 0.01,
                 **{f'servo.{kind}.steps': 0 for kind in ('position', 'velocity', 'acceleration')},
                 'servo.torque.steps': 7 * run.realization, 'impulse_0.peak': 0.02, 'impulse_0.settling_time': None,
                 'threshold': 13.5 if run.realization == 0 else None} for run in runs]
    lines = controllers_table.table(rows).splitlines()
    assert len(lines) == 2 + len(controllers_table.VARIANTS)
    assert lines[2] == ('| velocity (paper) | 1.5 | 0.5 | 100 | 10 | 0 / 0 / 0 / 3.5 | - | 20 | - | 13.5 (3 never) |')
