"""`uam compare JSON ...`: saved scores in one table."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from uam_bringup.cli.output import write

MAX_SCORE_FILE = 16 * 2**20   # [bytes] a saved score of a large comparison is a few hundred kB


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument('results', nargs='+', metavar='JSON', help='files written by uam score --json')
    parser.add_argument('--phase', default='path', help='phase to compare (default path)')
    parser.add_argument('--csv', metavar='FILE', help="also write them as CSV ('-': stdout)")


def command(args: argparse.Namespace) -> int:
    """Tabulate scores saved by `uam score --json` (one comparison table, like evo_res)."""
    from uam_bringup.analysis.score import Score
    from uam_bringup.analysis.tables import comparison_table, scores_csv
    scores = []
    for path in map(Path, args.results):
        try:
            # Only a regular file of sane size: a FIFO would block, /dev/zero would fill the memory.
            if not path.is_file():
                raise ValueError('not a regular file')
            if path.stat().st_size > MAX_SCORE_FILE:
                raise ValueError(f'larger than {MAX_SCORE_FILE // 2**20} MiB')
            items = json.loads(path.read_text())
            if not isinstance(items, list) or not all(isinstance(item, dict) for item in items):
                raise ValueError('expected the list of scores that uam score --json writes')
            scores += [Score.from_dict(item) for item in items]
        except (OSError, ValueError, KeyError, TypeError, AttributeError, RecursionError) as error:
            print(f'uam compare: {path}: not a saved score ({type(error).__name__}: {error})', file=sys.stderr)
            return 1
    if not scores:
        print('uam compare: no scores in ' + ', '.join(args.results), file=sys.stderr)
        return 1
    print(comparison_table(scores, args.phase))
    if args.csv:
        write(args.csv, scores_csv(scores))
    return 0
