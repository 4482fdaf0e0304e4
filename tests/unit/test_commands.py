"""The `uam` subcommands around runs: `uam compare` naming each bag, `uam reproduce --in-process`
keeping the tracked results and writing the figures, `uam params` writing the nodes' files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml
from test_scoring import DT, STEPS, error_signal, run_info, synthetic_topics

from uam_bringup.analysis import report
from uam_bringup.cli.main import main
from uam_bringup.configuration.run_info import RunInfo
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.export.bag import write_bag
from uam_bringup.running.node_parameters import node_parameters
from uam_sim.graph import GRAPH, RECORDER
from uam_sim.models.registry import initial_condition
from uam_sim.params import unflatten

ROOT = Path(__file__).resolve().parents[2]


def _scored(capsys, tmp_path: Path, *bags: Path) -> Path:
    """`uam score BAGS --json`: the saved file."""
    saved = tmp_path / f'scores_{len(list(tmp_path.glob("scores_*")))}.json'
    assert main(['score', *map(str, bags), '--json', str(saved)]) == 0
    capsys.readouterr()
    return saved


def _rows(table: str) -> list[str]:
    """The rows of a comparison table (below its title and header)."""
    return table.strip().splitlines()[2:]


def test_compare_names_each_bag(capsys, tmp_path):
    # Two bags of the same scenario, algorithm and seed: the rows differ by the bag's name, and by
    # its whole path where the names are the same.
    topics = synthetic_topics(error_signal(np.arange(STEPS) * DT))
    first = write_bag(tmp_path / 'run_a', topics, run_info())
    second = write_bag(tmp_path / 'run_b', topics, run_info())
    twin = write_bag(tmp_path / 'elsewhere' / 'run_a', topics, run_info())
    assert main(['compare', str(_scored(capsys, tmp_path, first, second))]) == 0
    rows = _rows(capsys.readouterr().out)
    assert [row.split()[0] for row in rows] == ['run_a', 'run_b']
    assert all('synthetic (velocity, seed 3)' in row for row in rows)
    assert main(['compare', str(_scored(capsys, tmp_path, first)), str(_scored(capsys, tmp_path, twin))]) == 0
    rows = _rows(capsys.readouterr().out)
    assert [row.split()[0] for row in rows] == [str(first), str(twin)]


def test_reproduce_in_process_keeps_the_tracked_results_and_writes_figures(capsys, tmp_path, monkeypatch):
    # A checkout of its own (its config/ is the real one) so that the defaults land in tmp_path.
    (tmp_path / 'config').symlink_to(ROOT / 'config')
    (tmp_path / 'docs').mkdir()
    monkeypatch.setenv('UAM_ROOT', str(tmp_path))
    monkeypatch.setattr(report, 'PAPER_SCENARIOS', ('fig12_acc',))
    assert main(['reproduce', '--in-process']) == 0
    out = capsys.readouterr().out
    assert not any((tmp_path / 'docs').iterdir())          # docs/results.md is not written
    [table] = (tmp_path / 'bags').glob('reproduce_*/results.md')
    assert f'wrote {table} and the figures in {table.parent / "figures"}' in out
    assert '| `fig12_acc` |' in table.read_text()
    assert sorted(p.name for p in (table.parent / 'figures').iterdir()) == ['fig12_acc_error.png',
                                                                           'fig12_acc_plane.png']


def test_reproduce_out_names_the_table(capsys, tmp_path, monkeypatch):
    monkeypatch.setenv('UAM_ROOT', str(ROOT))
    monkeypatch.setattr(report, 'PAPER_SCENARIOS', ('fig12_acc',))
    target = tmp_path / 'mine' / 'results.md'
    assert main(['reproduce', '--in-process', '--out', str(target)]) == 0
    capsys.readouterr()
    assert '<!-- results:begin -->' in target.read_text()
    assert (tmp_path / 'mine' / 'figures' / 'fig12_acc_error.png').is_file()



def test_params_writes_what_uam_run_hands_each_node_and_the_run_info(capsys, tmp_path):
    # A graph started by hand (`ros2 run ... --params-file`) gets the launcher's parameters, and its bag the
    # run info a `uam run` bag has: the complete scenario.
    out, bag = tmp_path / 'params', tmp_path / 'bag'
    assert main(['params', 'fig08_vel', '--seed', '5', '--set', 'clik.kp=50', '--out', str(out),
                 '--bag', str(bag)]) == 0
    printed = capsys.readouterr().out
    scenario = load_scenario(ROOT / 'config' / 'scenarios' / 'fig08_vel.yaml', ['clik.kp=50'], 5)
    expected = node_parameters(scenario, initial_condition(scenario.plant, scenario.initial), bag, 10.0)
    for spec in GRAPH:
        written = yaml.safe_load((out / f'{spec.name}.params.yaml').read_text())[spec.name]['ros__parameters']
        info = written.pop('run_info', None)
        assert written == unflatten(expected[spec.name]) and (info is not None) == (spec is RECORDER)
        assert f'--params-file {out / spec.name}.params.yaml' in printed
    recorder = yaml.safe_load((out / 'recorder.params.yaml').read_text())['recorder']['ros__parameters']
    assert RunInfo.from_yaml(recorder['run_info']).scenario == scenario
    assert printed.strip().splitlines()[-1].startswith('  ros2 run uam_sim plant ')   # the plant last
    assert main(['params', 'fig08_vel', '--out', str(out)]) == 2
    assert f'--out: {out} exists already' in capsys.readouterr().err
