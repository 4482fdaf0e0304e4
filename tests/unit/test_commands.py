"""The `uam` subcommands around runs: `uam compare` naming each bag, `uam reproduce --in-process`
keeping the tracked results and writing the figures."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from test_scoring import DT, STEPS, error_signal, run_info, synthetic_topics

from uam_bringup.analysis import report
from uam_bringup.cli.main import main
from uam_bringup.export.bag import write_bag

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

