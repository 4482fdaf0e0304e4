"""`uam campaign SPEC` and `uam campaign report DIR`: what the command line calls."""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np
from distributed import Client

from uam_bringup.analysis.report import write_section
from uam_bringup.campaign import report
from uam_bringup.campaign.engine import ClusterLost, connect, disconnect, execute
from uam_bringup.campaign.results import SPEC, Journal, JournalError, check_folder, load_rows, write_tables
from uam_bringup.campaign.spec import CampaignSpec, PlannedRun, load_spec, plan
from uam_bringup.campaign.task import Row
from uam_bringup.configuration.paths import logs_of, repository_root, scenario_path
from uam_bringup.configuration.scenario import load_scenario
from uam_sim.params import ParameterError

BATCH = 16   # realizations per task of the batched engine (uam_bringup.batch)


def run_campaign(spec_path: Path, out: Path | None, workers: int | None, scheduler: str | None,
                 graph_sample: int, per_run: bool = False, batch: int | None = None) -> int:
    spec = load_spec(spec_path)
    runs = plan(spec, {name: scenario_path(name) for name in spec.scenarios})
    if not 0 <= graph_sample <= len(runs):
        raise ParameterError(f'--graph-sample: expected 0 to {len(runs)} runs (the campaign has {len(runs)}), '
                             f'got {graph_sample}')
    folder = out or campaign_folder(spec)
    batch = BATCH if batch is None else batch
    if not 1 <= batch <= 4096:
        raise ParameterError(f'--batch: expected 1 to 4096 runs per task, got {batch}')
    check_folder(folder, spec, runs)   # before the cluster starts: refused at once
    client = connect(workers, scheduler)
    try:
        rows = run_spec(spec, runs, folder, client, 1 if per_run else batch)
    finally:
        disconnect(client)
    if rows is None:
        return 1
    if graph_sample:
        return check_graph_sample(runs, rows, graph_sample, folder)
    return 0


def campaign_folder(spec: CampaignSpec) -> Path:
    """Where a campaign's results go unless told: bags/campaigns/<name> of the checkout."""
    return repository_root() / 'bags' / 'campaigns' / spec.name


def run_spec(spec: CampaignSpec, runs: list[PlannedRun], folder: Path, client: Client,
             batch: int = 1) -> list[Row] | None:
    """The planned runs of `spec` on the client's workers, journaled in `folder` (resuming what is
    there), `batch` runs per task in the batched engine (1: each run alone, the per-run path): every
    row, or None when the cluster was lost or a row could not be written (the finished rows are kept)."""
    start = time.monotonic()
    journal = Journal(folder, spec, runs)
    print(f'uam campaign: {spec.name}, {len(runs)} runs ({len(journal.done)} done already) into {folder}', flush=True)
    stopped = ''
    try:
        info = client.scheduler_info()
        print(f'uam campaign: {len(info["workers"])} workers at {info["address"]}', flush=True)
        ran = execute(runs, journal, client, batch=batch)
    except (ClusterLost, JournalError) as error:
        stopped = f'uam campaign: stopped, {error}; {len(journal.done)} of {len(runs)} runs done, kept in {folder}; '
        stopped += 'the same command resumes' + (' once there is space' if isinstance(error, JournalError) else '')
    finally:
        tables = journal.close()
    if stopped or tables:   # one line, even when a full disk stops both the journal and the tables
        print('; '.join(filter(None, [stopped, tables])) if stopped else f'uam campaign: {tables}', file=sys.stderr)
    if stopped:
        return None
    errors = sum(row['status'] == 'error' for row in journal.rows)
    print(f'uam campaign: {ran} runs in {time.monotonic() - start:.1f} s '
          f'({60 * ran / max(time.monotonic() - start, 1e-9):.0f} runs/min); {len(journal.rows)} of {len(runs)} '
          f'done, {errors} errors; results in {folder}', flush=True)
    return journal.rows


def sample(runs: list[PlannedRun], count: int) -> list[PlannedRun]:
    """`count` runs spread evenly over the campaign."""
    return [runs[i] for i in sorted({int(round(i)) for i in np.linspace(0, len(runs) - 1, count)})]


def check_graph_sample(runs: list[PlannedRun], rows: list[Row], count: int, folder: Path) -> int:
    """Run `count` of the runs through the node graph with recording; their scores must equal
    the in-process rows figure for figure (to SAME_FIGURE: a batched row's means and rms are sums
    the kernel accumulates step by step, which round otherwise than numpy's over the recording)."""
    from uam_bringup.analysis.bag_reader import read_recording
    from uam_bringup.analysis.score import score_recording
    from uam_bringup.campaign.task import judged
    from uam_bringup.running.launcher import run_graph
    by_id = {row['run_id']: row for row in rows}
    failed = 0
    for run in sample(runs, count):
        bag = folder / 'graph' / run.run_id.replace('/', '_')
        if bag.exists():
            raise ParameterError(f'--graph-sample: {bag} exists; remove {bag.parent} to check the sample again')
        scenario = run.build()
        result = run_graph(scenario, bag, logs_of(bag), repository_root())
        if not result.completed:
            print(f'uam campaign: graph run {run.run_id} failed: {result.reason}', file=sys.stderr)
            failed += 1
            continue
        graph = judged(scenario.claim, score_recording(read_recording(bag)))
        differ = [key for key, value in graph.items() if not _same(value, by_id[run.run_id].get(key))]
        print(f'uam campaign: graph run {run.run_id}: ' + (f'DIFFERS in {", ".join(differ)}' if differ else
                                                         'equals the in-process run'), flush=True)
        failed += bool(differ)
    return 1 if failed else 0


SAME_FIGURE = 1e-12   # relative: the rounding of a sum over a run's steps


def _same(a: object, b: object) -> bool:
    if isinstance(a, float) and isinstance(b, float):
        if math.isnan(a) and math.isnan(b):
            return True
        return math.isclose(a, b, rel_tol=SAME_FIGURE, abs_tol=SAME_FIGURE * 1e-3)
    return a == b


def report_campaign(folder: Path, markdown_out: Path | None, figures: Path | None) -> int:
    rows = load_rows(folder)
    if not (folder / SPEC).exists():
        raise ParameterError(f'{folder}: no {SPEC}; not a campaign results folder')
    spec = load_spec(folder / SPEC)
    write_tables(folder, rows)
    claims = {name: load_scenario(scenario_path(name)).claim.text for name in spec.scenarios}
    written = report.write_figures(spec, report.groups_of(spec, rows), figures or folder / 'figures') if rows else []
    text = report.markdown(spec, rows, claims, written, markdown_out.parent if markdown_out else None)
    if markdown_out:
        write_section(markdown_out, f'campaign:{spec.name}', text + '\n')
        print(f'wrote {markdown_out}')
    print(text)
    return 0
