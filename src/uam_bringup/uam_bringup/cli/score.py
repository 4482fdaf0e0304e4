"""`uam score BAG ...`: recorded runs scored offline (no ROS needed)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from uam_bringup.cli.output import write
from uam_sim.params import check_number

if TYPE_CHECKING:
    from uam_bringup.analysis.score import Score
    from uam_bringup.record import Recording

DAMAGED = 3   # exit code of `uam score` when a bag was scored but is partial or corrupt (docs/scoring.md)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument('bags', nargs='+', metavar='BAG', help='rosbag2 directories (or .mcap files)')
    parser.add_argument('--json', metavar='FILE', help="write the scores as JSON ('-': stdout)")
    parser.add_argument('--csv', metavar='FILE', help="write the scores as CSV ('-': stdout)")
    parser.add_argument('--plot', metavar='DIR', help='write PNG figures into DIR (docs/scoring.md, Figures)')
    parser.add_argument('--log', action='store_true', help='with --plot: the error figure on a log scale')
    parser.add_argument('--threshold', type=float, default=5.0, help='error threshold [mm] (default 5)')
    parser.add_argument('--band', type=float, default=0.1, help='settling band [mm] (default 0.1)')
    parser.add_argument('--phase', default='path', help='phase of the comparison table (default path)')


def score_summary(bag: Path) -> str:
    """The score table of a recorded run (what `uam score BAG` prints)."""
    from uam_bringup.analysis.bag_reader import read_recording
    from uam_bringup.analysis.score import score_recording
    from uam_bringup.analysis.tables import score_table
    return score_table(score_recording(read_recording(bag)))


def command(args: argparse.Namespace) -> int:
    """Score recorded runs offline (no ROS needed): tables, JSON, CSV, figures."""
    from uam_bringup.analysis.tables import comparison_table, scores_csv
    check_number('--threshold', args.threshold, 0.0, 1e4, low_open=True)
    check_number('--band', args.band, 0.0, 1e4, low_open=True)
    recordings, scores, failed = _scored(args.bags, args.threshold * 1e-3, args.band * 1e-3)
    if len(scores) > 1:
        print(comparison_table(scores, args.phase))
    if args.json and scores:
        write(args.json, json.dumps([s.to_dict() for s in scores], indent=2, allow_nan=True) + '\n')
    if args.csv and scores:
        write(args.csv, scores_csv(scores))
    if args.plot and scores:
        _plot(recordings, scores, Path(args.plot), args.log)
    if failed:
        return 1
    return DAMAGED if any(s.status in ('partial', 'corrupt') for s in scores) else 0


def _scored(bags: list[str], threshold: float, band: float) -> tuple[list[Recording], list[Score], bool]:
    """Each bag read and scored, its table printed; whether any could not be (said in one line each)."""
    from uam_bringup.analysis.bag_reader import BagError, read_recording
    from uam_bringup.analysis.score import score_recording
    from uam_bringup.analysis.tables import score_table
    recordings, scores, failed = [], [], False
    for bag in bags:
        try:
            recording = read_recording(bag)
            result = score_recording(recording, threshold, band)
        except BagError as error:
            print(f'uam score: {error}', file=sys.stderr)
            failed = True
            continue
        except Exception as error:  # a damaged bag must end in one line, never a traceback
            print(f'uam score: {bag}: cannot be scored ({type(error).__name__}: {error})', file=sys.stderr)
            failed = True
            continue
        recordings.append(recording)
        scores.append(result)
        print(score_table(result))
    return recordings, scores, failed


def _plot(recordings: list[Recording], scores: list[Score], out: Path, log: bool) -> None:
    from uam_bringup.analysis.figures import overlay_figure, run_figures
    out.mkdir(parents=True, exist_ok=True)
    for recording, result in zip(recordings, scores, strict=True):
        run_figures(recording, result, out, log)
    if len(scores) > 1:
        overlay_figure(recordings, scores, out / 'comparison_error.png')
    print(f'figures in {out}')
