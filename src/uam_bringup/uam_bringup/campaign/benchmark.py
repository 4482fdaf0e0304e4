"""Issue 25's benchmark in space (docs/benchmark_3d.md): the spatial scenarios of campaign specs under
every CLIK algorithm and both base controllers of the spatial model, over N realizations, on the
campaign engine, and the document of its statistics.

The pass/fail criteria are frozen: each scenario's own claim (its file's `claim` section, written
before any run of it), which the campaign judges per run (uam_bringup.analysis.judgement). What the
benchmark adds to a spec is only the grid of algorithms and base controllers, taken from where those
names live, and the realizations. Each run runs alone (the per-run path): the batched engine runs the
planar model only.
"""

from __future__ import annotations

import dataclasses
import math
import os
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from uam_bringup.campaign import report, stats
from uam_bringup.campaign.command import run_spec
from uam_bringup.campaign.engine import connect, disconnect
from uam_bringup.campaign.spec import CampaignSpec, load_spec, plan
from uam_bringup.campaign.task import Row
from uam_bringup.configuration.claim import Claim
from uam_bringup.configuration.paths import scenario_path
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.running.runner import run_scenario
from uam_clik.params import ALGORITHMS
from uam_sim.control.registry import CONTROLLERS
from uam_sim.params import ParameterError
from uam_sim.topics import EE_REFERENCE, STATE

ALGORITHM_KEY, CONTROLLER_KEY = 'clik.algorithm', 'pid.controller'
# The spatial model's base controllers (CONTROLLERS' `pid` is the planar model's).
BASE_CONTROLLERS = ('spatial_pid', 'se3')
TARGET_REALIZATIONS = 200          # the figure: the frozen target of a full run
REFERENCE_ALGORITHM = 'acceleration'
# The summary's figures: (row column, name, unit, scale); the campaign report's and what a run in space adds.
FIGURES = (*report.FIGURES, ('base.peak_tilt', 'peak tilt', 'deg', 180.0 / math.pi),
           ('rotors.saturation.time', 'rotor saturation time', 's', 1.0),
           ('servo.position.time', 'joint-limit time', 's', 1.0))
PATH_SCENARIOS = ('spatial_horizontal_circle_acc', 'spatial_helix_acc', 'spatial_lemniscate_acc')
# A push's direction in space: its azimuth about z and its elevation from the horizontal (uam_sim Impulse).
HEADING, ELEVATION = 'impulses.0.heading', 'impulses.0.direction'


class SpecResult(NamedTuple):
    """A benchmark spec as run and its rows."""

    spec: CampaignSpec
    rows: list[Row]


def benchmark_spec(spec: CampaignSpec, realizations: int) -> CampaignSpec:
    """`spec` with `realizations` and its grid crossed with every algorithm (uam_clik.params.ALGORITHMS)
    and base controller (BASE_CONTROLLERS); ParameterError naming the key the spec sets itself."""
    missing = [name for name in BASE_CONTROLLERS if name not in CONTROLLERS]
    if missing:
        raise ParameterError(f'{CONTROLLER_KEY}: {missing} not among the base controllers {sorted(CONTROLLERS)}')
    for key in (ALGORITHM_KEY, CONTROLLER_KEY):
        if key in spec.keys:
            raise ParameterError(f'{spec.name}: {key} is the benchmark\'s own grid key; leave it out of the spec')
    grid = (*spec.grid, (ALGORITHM_KEY, ALGORITHMS), (CONTROLLER_KEY, BASE_CONTROLLERS))
    return dataclasses.replace(spec, realizations=realizations, grid=grid)


def run_benchmark(spec_paths: Sequence[Path], realizations: int, out: Path,
                  workers: int) -> tuple[list[SpecResult], float]:
    """Each spec of `spec_paths` as benchmark_spec makes it, run on a local cluster of `workers` into
    out/<spec name> (resuming what is there); its results and the wall time [s] of the whole."""
    specs = [benchmark_spec(load_spec(path), realizations) for path in spec_paths]
    planned = [plan(spec, {name: scenario_path(name) for name in spec.scenarios}) for spec in specs]
    start = time.monotonic()
    client = connect(workers, None)
    try:
        results = []
        for spec, runs in zip(specs, planned, strict=True):
            rows = run_spec(spec, runs, out / spec.name, client)
            if rows is None:
                raise RuntimeError(f'{spec.name}: the cluster was lost or a row could not be written '
                                   f'(the finished rows are kept in {out / spec.name})')
            results.append(SpecResult(spec, rows))
    finally:
        disconnect(client)
    return results, time.monotonic() - start


def criteria_table(claims: dict[str, Claim]) -> list[str]:
    """The frozen criteria: each scenario's claim, its thresholds as its file states them."""
    return ['| scenario | claim | criteria |', '|---|---|---|',
            *(f'| {name} | {claim.text} | {_criteria(claim)} |' for name, claim in claims.items())]


def _criteria(claim: Claim) -> str:
    """The thresholds `claim` sets, `key = value`; settling_slack only with settles_within, which it qualifies."""
    values = dataclasses.asdict(claim)
    keys = [key for key, value in values.items() if key not in ('text', 'note', 'settling_slack') and value is not None]
    if claim.settles_within is not None:
        keys.append('settling_slack')
    return ', '.join(f'{key} = {values[key]:g}' if isinstance(values[key], float) else f'{key} = {values[key]}'
                     for key in keys)


def summary_table(groups: Sequence[report.Group]) -> list[str]:
    """A row per group: the claim's share with its Wilson interval, and each of FIGURES' median with its
    bootstrap interval (a dash where no run has the figure)."""
    names = [f'{name} [{unit}] median' for _, name, unit, _ in FIGURES]
    lines = ['| group | runs | claim holds (95 % CI) | ' + ' | '.join(names) + ' |',
             '|---|---|---|' + '---|' * len(FIGURES)]
    for group in groups:
        results = group.results
        held = sum(bool(row['claim_holds']) for row in results)
        cells = [report.quantity(stats.quantile(group.column(column), 0.5), scale) for column, _, _, scale in FIGURES]
        lines.append(f'| {group.label} | {len(results)} | {report.share(stats.wilson(held, len(results)))} | '
                     + ' | '.join(cells) + ' |')
    return lines


def quantiles_table(groups: Sequence[report.Group]) -> list[str]:
    """The max error's 5 %, 50 % and 95 % quantiles per group, each with its bootstrap interval [mm]."""
    lines = ['| group | max error 5 % [mm] | median | 95 % |', '|---|---|---|---|']
    for group in groups:
        values = group.column('max_error')
        lines.append(f'| {group.label} | '
                     + ' | '.join(report.quantity(stats.quantile(values, q), 1e3) for q in (0.05, 0.5, 0.95)) + ' |')
    return lines


def algorithm_comparisons(groups: Sequence[report.Group], compared: Sequence[tuple[str, str, float]]) -> list[str]:
    """REFERENCE_ALGORITHM against each other algorithm at every other point (scenario, base controller,
    the spec's own keys), run by run on the same realizations: report.paired_row on `compared`'s figures."""
    lines = [report.PAIRED_HEADER, report.PAIRED_RULE]
    by_point: dict[tuple[str, tuple[tuple[str, object], ...]], dict[str, report.Group]] = {}
    for group in groups:
        others = dict(group.point)
        algorithm = others.pop(ALGORITHM_KEY)
        by_point.setdefault((group.scenario, tuple(others.items())), {})[algorithm] = group
    for (scenario, point), members in by_point.items():
        reference = members.get(REFERENCE_ALGORITHM)
        if reference is None:
            continue
        where = ', '.join(f'{key}={value}' for key, value in point if key in reference.varied) or '-'
        for algorithm in (name for name in ALGORITHMS if name != REFERENCE_ALGORITHM and name in members):
            for column, name, scale in compared:
                first, second = reference.by_realization(column), members[algorithm].by_realization(column)
                common = sorted(set(first) & set(second))
                result = stats.paired(np.array([first[r] for r in common]), np.array([second[r] for r in common]))
                lines.append(report.paired_row(f'{scenario}: {REFERENCE_ALGORITHM} vs {algorithm}', where, name,
                                               result, scale))
    return lines


def markdown(results: Sequence[SpecResult], wall: float, realizations: int, workers: int, command: str,
             figures: dict[str, list[Path]], relative_to: Path) -> str:
    """The generated part of docs/benchmark_3d.md: how it was run, the frozen criteria, and per spec its
    summary, quantiles, paired comparisons between algorithms and figures (a bisecting spec: its
    thresholds' quantiles and their paired comparisons)."""
    runs = sum(len(result.rows) for result in results)
    run_time = sum(row.get('wall_time') or 0.0 for result in results for row in result.rows)
    claims = {name: load_scenario(scenario_path(name)).claim for result in results for name in result.spec.scenarios}
    lines = [f'Generated by `{command}`: N = {realizations} realizations per group '
             f'(the frozen target is {TARGET_REALIZATIONS}: `tools/in-env python tools/benchmark_3d.py '
             f'--realizations {TARGET_REALIZATIONS}`), {runs} rows, {wall / 60:.1f} min wall on this machine, '
             f'{workers} worker{"s" if workers > 1 else ""} ({run_time / 60:.1f} min of run time in all).', '',
             '**Frozen criteria** (the scenario files\' claims, written before any run; not changed after):', '',
             *criteria_table(claims), '']
    for result in results:
        spec, groups = result.spec, report.groups_of(result.spec, result.rows)
        errors = sum(row['status'] == 'error' for row in result.rows)
        lines += [f'### {spec.name}', '', spec.description, '',
                  f'{len(result.rows)} {"searches" if spec.bisect else "runs"} ({errors} errors of the engine), '
                  f'campaign seed {spec.seed}.', '']
        if spec.bisect:
            lines += report.envelope_section(spec, groups)
        else:
            lines += ['**Claims and figures**: the share of realizations whose claim holds (95 % Wilson interval); '
                      'each figure\'s median over realizations with its 95 % bootstrap interval.', '',
                      *summary_table(groups), '', '**Max error quantiles** with their 95 % bootstrap intervals.', '',
                      *quantiles_table(groups), '']
        lines += [f'**Paired comparisons** of {REFERENCE_ALGORITHM} with each other algorithm, run by run on the '
                  'same realizations, Wilcoxon signed-rank test, two-sided.', '',
                  *algorithm_comparisons(groups, report.compared_figures(spec)), '']
        for path in figures.get(spec.name, []):
            lines += [f'![{path.stem}]({os.path.relpath(path, relative_to)})', '']
    return '\n'.join(lines)


def _written(fig: Any, path: Path, dpi: int) -> Path:
    """`fig` laid out, saved to `path` (its folder made) and closed; `path`."""
    import matplotlib.pyplot as plt
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def path_figure(names: Sequence[str], path: Path) -> Path:
    """One run of each scenario of `names` (its own seed and algorithm) in 3-D: the reference, the
    end-effector and the base CoG [m], side by side; written to `path`."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig = plt.figure(figsize=(4.0 * len(names), 4.4))
    for i, name in enumerate(names):
        topics = run_scenario(load_scenario(scenario_path(name))).topics
        state, reference = topics[STATE.name], topics[EE_REFERENCE.name]
        ax = fig.add_subplot(1, len(names), i + 1, projection='3d')
        for points, label, style in ((reference['position'], 'reference', 'k--'),
                                     (state['ee_position'], 'end-effector', 'C0-'),
                                     (state['base_pose'][:, :3], 'base CoG', 'C1-')):
            ax.plot(points[:, 0], points[:, 1], points[:, 2], style, lw=1.0, label=label)
        ax.set_xlabel('x [m]', fontsize=8)
        ax.set_ylabel('y [m]', fontsize=8)
        ax.set_zlabel('z [m]', fontsize=8)
        ax.tick_params(labelsize=6)
        ax.set_title(name, fontsize=8)
    ax.legend(fontsize=7, loc='upper left')
    return _written(fig, path, dpi=110)


def error_bands(spec: CampaignSpec, groups: Sequence[report.Group], path: Path) -> Path:
    """The error over time of `groups`, a panel per scenario and point of the spec's own keys: per
    algorithm (colour) and base controller (solid: the first of BASE_CONTROLLERS, dashed: the second)
    the median of ||e(t)|| across realizations and its 5-95 % band [mm, log axis]; written to `path`."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    panels: dict[str, list[report.Group]] = {}
    for group in groups:
        own = ', '.join(f'{key}={value:g}' if isinstance(value, float) else f'{key}={value}'
                        for key, value in group.point if key not in (ALGORITHM_KEY, CONTROLLER_KEY)
                        and key in group.varied)
        panels.setdefault(f'{group.scenario}' + (f' ({own})' if own else ''), []).append(group)
    columns = 2
    rows = math.ceil(len(panels) / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(11, 2.6 * rows), squeeze=False, sharex=False)
    for ax, (title, members) in zip(axes.flat, panels.items(), strict=False):
        for group in members:
            point = dict(group.point)
            colour = f'C{ALGORITHMS.index(point[ALGORITHM_KEY])}'
            style = '-' if point[CONTROLLER_KEY] == BASE_CONTROLLERS[0] else '--'
            traces = [row['trace'] for row in group.results]
            length = min(len(trace) for trace in traces)
            e = np.maximum(np.array([trace[:length] for trace in traces]) * 1e3, 1e-4)   # [mm], > 0 for the log
            t = np.arange(length) * group.results[0]['trace_dt']
            ax.plot(t, np.median(e, axis=0), style, color=colour, lw=1.0,
                    label=f'{point[ALGORITHM_KEY]}, {point[CONTROLLER_KEY]}')
            ax.fill_between(t, np.quantile(e, 0.05, axis=0), np.quantile(e, 0.95, axis=0), color=colour, alpha=0.12)
        ax.set_yscale('log')
        ax.set_title(title, fontsize=8)
        ax.set_ylabel('||e|| [mm]', fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in axes.flat[len(panels):]:
        ax.set_visible(False)
    axes.flat[0].legend(fontsize=6, ncol=2)
    for ax in axes[-1]:
        ax.set_xlabel('t [s]', fontsize=8)
    fig.suptitle(f'{spec.name}: median and 5-95 % band over {spec.realizations} realizations', fontsize=9)
    return _written(fig, path, dpi=100)


def direction_envelope(spec: CampaignSpec, groups: Sequence[report.Group], path: Path) -> Path:
    """A bisecting spec's thresholds against the push's direction in space, a panel per algorithm (row) and
    base controller (column): each direction at its azimuth (HEADING) and elevation (ELEVATION) [deg], its
    marker coloured by the median threshold over realizations and labelled with it; hollow where no
    realization failed up to the search's upper end. Written to `path`."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    assert spec.bisect is not None
    high = spec.bisect.high
    fig, axes = plt.subplots(len(ALGORITHMS), len(BASE_CONTROLLERS), figsize=(10, 2.6 * len(ALGORITHMS)),
                             squeeze=False, sharex=True, sharey=True)
    colours = matplotlib.colormaps['viridis']
    for group in groups:
        point = dict(group.point)
        ax = axes[ALGORITHMS.index(point[ALGORITHM_KEY]), BASE_CONTROLLERS.index(point[CONTROLLER_KEY])]
        azimuth = math.degrees(math.remainder(point[HEADING], 2 * math.pi))
        elevation = math.degrees(point[ELEVATION])
        if abs(abs(elevation) - 90.0) < 1e-9:
            azimuth = 0.0                                   # a vertical push has no azimuth
        median = report.nan_quantile(group.column('threshold'), 0.5)
        never = math.isnan(median)
        value = high if never else median
        ax.scatter([azimuth], [elevation], s=260, color='white' if never else colours(value / high),
                   edgecolors=colours(value / high), linewidths=1.5, zorder=2)
        ax.annotate(f'>{high:g}' if never else f'{median:.0f}', (azimuth, elevation), fontsize=7, ha='center',
                    va='center', color='black' if never or value / high > 0.5 else 'white', zorder=3)
    for ax, (algorithm, controller) in zip(axes.flat, [(a, c) for a in ALGORITHMS for c in BASE_CONTROLLERS],
                                           strict=True):
        ax.set_title(f'{algorithm}, {controller}', fontsize=8)
        ax.set_xlim(-200, 200)
        ax.set_ylim(-110, 110)
        ax.set_xticks([-180, -90, 0, 90, 180])
        ax.set_yticks([-90, -35, 0, 35, 90])
        ax.grid(alpha=0.3)
        ax.tick_params(labelsize=7)
    for ax in axes[-1]:
        ax.set_xlabel(f'azimuth ({HEADING}) [deg]', fontsize=8)
    for ax in axes[:, 0]:
        ax.set_ylabel(f'elevation ({ELEVATION}) [deg]', fontsize=8)
    fig.suptitle(f'{spec.name}: median {report.with_unit(spec.bisect.key)} at which the run fails, over '
                 f'{spec.realizations} realizations (hollow: none failed up to {high:g})', fontsize=9)
    return _written(fig, path, dpi=100)
