"""`uam campaign SPEC` and `uam campaign report DIR` (uam_bringup.campaign; docs/campaigns.md)."""

from __future__ import annotations

import argparse
from pathlib import Path

from uam_sim.params import ParameterError


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument('target', metavar='SPEC|report', help="a campaign spec (.yaml), or 'report'")
    parser.add_argument('folder', nargs='?', metavar='DIR', help='with report: the results folder')
    parser.add_argument('--out', help='results folder (default: bags/campaigns/<name>); the same folder '
                        'resumes an interrupted campaign')
    parser.add_argument('--workers', type=int, help='worker processes of the local cluster '
                        '(default: one per core)')
    parser.add_argument('--scheduler', metavar='ADDRESS', help='an existing Dask scheduler, tcp://HOST:PORT')
    parser.add_argument('--graph-sample', type=int, default=0, metavar='K',
                        help='also run K of the runs through the node graph and check their scores')
    parser.add_argument('--per-run', action='store_true',
                        help='run each realization alone through the per-node runner (default: the compiled '
                        'batched engine, a batch of realizations per task)')
    parser.add_argument('--batch', type=int, metavar='N',
                        help='realizations per task of the batched engine (default 16: campaign.command.BATCH)')
    parser.add_argument('--markdown', metavar='FILE', help='with report: write the report there')
    parser.add_argument('--figures', metavar='DIR', help='with report: figures folder (default DIR/figures)')


def command(args: argparse.Namespace) -> int:
    """Run a campaign spec on Dask (`uam campaign SPEC.yaml`), or report on its results
    (`uam campaign report DIR`); docs/campaigns.md."""
    from uam_bringup.campaign.command import report_campaign, run_campaign
    if args.target == 'report':
        if not args.folder:
            raise ParameterError('uam campaign report DIR: name the results folder')
        return report_campaign(Path(args.folder), Path(args.markdown) if args.markdown else None,
                               Path(args.figures) if args.figures else None)
    if args.folder:
        raise ParameterError(f'uam campaign {args.target}: one spec, then options (--out DIR for the results)')
    return run_campaign(Path(args.target), Path(args.out) if args.out else None, args.workers, args.scheduler,
                        args.graph_sample, args.per_run, args.batch)
