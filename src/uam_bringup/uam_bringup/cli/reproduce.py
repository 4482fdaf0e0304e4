"""`uam reproduce`: the paper's eight experiments, scored and tabulated against its claims."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING

from uam_bringup.configuration.paths import logs_of, repository_root, scenario_path

if TYPE_CHECKING:
    from uam_bringup.analysis.score import Score
    from uam_bringup.configuration.scenario import Scenario
    from uam_bringup.record import Recording


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument('--in-process', action='store_true', help='run in one process, not the graph')
    parser.add_argument('--out', metavar='FILE.md',
                        help='the results table (default: docs/results.md through the graph; with '
                        '--in-process, results.md in the bags folder, so the tracked file is kept); '
                        'the figures go into figures/ beside it')
    parser.add_argument('--bags', help='folder for the eight bags of a graph run, and for the '
                        'table of an --in-process one (default: bags/reproduce_<time>)')


def command(args: argparse.Namespace) -> int:
    """Run the eight paper scenarios (through the node graph unless --in-process), score them,
    and write the results table (docs/results.md; with --in-process bags/reproduce_<time>/results.md)
    and the figures beside it."""
    from uam_bringup.analysis.report import PAPER_SCENARIOS, results_markdown, write_section
    from uam_bringup.analysis.score import score_recording
    from uam_bringup.configuration.scenario import load_scenario
    scored = []
    bags = Path(args.bags) if args.bags else repository_root() / 'bags' / f'reproduce_{time.strftime("%Y%m%d-%H%M%S")}'
    out = Path(args.out) if args.out else reproduce_default_out(args.in_process, bags)
    figures = out.parent / 'figures'
    for i, name in enumerate(PAPER_SCENARIOS, 1):
        scenario = load_scenario(scenario_path(name))
        how = 'in-process' if args.in_process else 'node graph'
        print(f'[{i}/{len(PAPER_SCENARIOS)}] {name}: {scenario.duration:g} s simulated ({how})', flush=True)
        recording = _reproduced_in_process(scenario) if args.in_process else _reproduced_in_graph(scenario, bags)
        if recording is None:
            return 1
        score = score_recording(recording)
        _paper_figures(recording, score, figures)
        scored.append((scenario, score))
    source = ('in-process runner (`uam reproduce --in-process`), seed 1; figures in [figures/](figures/)'
              if args.in_process else
              f'the node graph with recording (`uam reproduce`), seed 1; bags in `{bags.name}/`, figures in '
              '[figures/](figures/)')
    table = results_markdown(scored, source)
    out.parent.mkdir(parents=True, exist_ok=True)
    write_section(out, 'results', table)
    print(table)
    print(f'wrote {out} and the figures in {figures}')
    return 0


def reproduce_default_out(in_process: bool, bags: Path) -> Path:
    """Where `uam reproduce` writes its table without --out: the tracked docs/results.md for the
    graph, whose runs it documents; for --in-process, beside the bags' folder, so that a quick
    run never overwrites the documented results."""
    return bags / 'results.md' if in_process else repository_root() / 'docs' / 'results.md'


def _reproduced_in_process(scenario: Scenario) -> Recording:
    from uam_bringup.running.runner import run_scenario
    return run_scenario(scenario).recording()


def _reproduced_in_graph(scenario: Scenario, bags: Path) -> Recording | None:
    """The scenario through the node graph, recorded into bags/NAME and read back; None (and a
    line on stderr) where the graph failed."""
    from uam_bringup.analysis.bag_reader import read_recording
    from uam_bringup.running.launcher import run_graph
    bag = bags / scenario.name
    run = run_graph(scenario, bag, logs_of(bag), repository_root(),
                    progress=lambda line: print(f'    {line}', flush=True))
    if not run.completed:
        print(f'uam reproduce: {scenario.name} failed: {run.reason}', file=sys.stderr)
        return None
    print(f'    real-time factor {run.real_time_factor:.2f}; bag {bag}', flush=True)
    return read_recording(bag)


def _paper_figures(recording: Recording, score: Score, figures: Path) -> None:
    """The two figures of a paper experiment, NAME_error.png and NAME_plane.png, into `figures`."""
    from uam_bringup.analysis.figures import error_figure, plane_figure
    figures.mkdir(parents=True, exist_ok=True)
    error_figure(recording, score, figures / f'{score.scenario}_error.png')
    plane_figure(recording, score, figures / f'{score.scenario}_plane.png')
