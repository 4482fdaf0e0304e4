"""`uam campaign report`: a campaign's rows as statistics (Markdown) and figures.

Per group (a base scenario at one point): how often the scenario's claim holds, with its
Wilson interval; the median and the 5 % / 95 % quantiles of the figures that judge the
paper's claims, each with a bootstrap interval; the spec's pairs compared run by run on the
same realizations; and figures: the max error per group, the error envelope over time (median
and 5-95 % band of e(t) across realizations), and the claim-holding share against each
numeric grid key.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from uam_bringup.analysis.figures import legible_log_axis
from uam_bringup.campaign import stats
from uam_bringup.campaign.spec import CampaignSpec, override
from uam_bringup.campaign.task import Row

FIGURES = (('max_error', 'max error', 'mm', 1e3), ('path.rmse', 'rms error on the path', 'mm', 1e3),
           ('impulse_0.peak', 'impulse peak error', 'mm', 1e3),
           ('impulse_0.settling_time', 'settling time after the impulse', 's', 1.0))


@dataclasses.dataclass(frozen=True)
class Group:
    scenario: str
    point: tuple[tuple[str, Any], ...]
    rows: tuple[Row, ...]
    varied: frozenset[str]          # the keys whose value differs between the campaign's points

    @property
    def where(self) -> str:
        """The group's point, by the keys that vary only."""
        return ', '.join(override(key, value) for key, value in self.point if key in self.varied)

    @property
    def label(self) -> str:
        return f'{self.scenario} ({self.where})' if self.where else self.scenario

    @property
    def results(self) -> list[Row]:
        """The rows of runs that ran (not those recorded as an error of the engine)."""
        return [row for row in self.rows if row['status'] != 'error']

    def column(self, name: str) -> np.ndarray:
        return np.array([_number(row, name) for row in self.results], dtype=float)

    def by_realization(self, name: str) -> dict[int, float]:
        return {row['realization']: _number(row, name) for row in self.results}


def _number(row: Row, name: str) -> float:
    """A row's figure, NaN where the row has none (a search that never failed, a run never settled)."""
    value = row.get(name)
    return np.nan if value is None else value


def nan_quantile(values: np.ndarray, q: float) -> float:
    """The q-quantile of the finite values, NaN when there are none."""
    return float(np.nanquantile(values, q)) if np.any(np.isfinite(values)) else np.nan


def groups_of(spec: CampaignSpec, rows: Sequence[Row]) -> list[Group]:
    """The rows by scenario and point, in spec order."""
    by_key: dict[tuple[str, int], list[Row]] = {}
    for row in rows:
        scenario, index, _ = row['run_id'].rsplit('/', 2)
        by_key.setdefault((scenario, int(index)), []).append(row)
    points = spec.grid_points
    varied = frozenset(key for key in spec.keys if len({json.dumps(dict(p).get(key)) for p in points}) > 1)
    return [Group(scenario, points[index], tuple(sorted(by_key[(scenario, index)], key=lambda r: r['realization'])),
                  varied)
            for scenario in spec.scenarios for index in range(len(points)) if (scenario, index) in by_key]


def share(interval: stats.Interval) -> str:
    return f'{interval.value:.1%} [{interval.low:.1%}, {interval.high:.1%}]'


def quantity(interval: stats.Interval, scale: float) -> str:
    if math.isnan(interval.value):
        return '-'
    return f'{interval.value * scale:.3g} [{interval.low * scale:.3g}, {interval.high * scale:.3g}]'


def claims_table(groups: Sequence[Group], claims: dict[str, str]) -> list[str]:
    lines = ['| group | claim | runs | errors | claim holds (95 % CI) |', '|---|---|---|---|---|']
    for group in groups:
        results = group.results
        held = sum(bool(row['claim_holds']) for row in results)
        lines.append(f'| {group.label} | {claims.get(group.scenario, "")} | {len(results)} | '
                     f'{len(group.rows) - len(results)} | {share(stats.wilson(held, len(results)))} |')
    return lines


def figures_table(groups: Sequence[Group]) -> list[str]:
    lines = ['| group | figure | median | 5 % | 95 % |', '|---|---|---|---|---|']
    for group in groups:
        for column, name, unit, scale in FIGURES:
            values = group.column(column)
            if not np.any(np.isfinite(values)):
                continue
            never = int(np.sum(~np.isfinite(values)))
            label = f'{name} [{unit}]' + (f' ({never} never)' if never and column.endswith('settling_time') else '')
            cells = ' | '.join(quantity(stats.quantile(values, q), scale) for q in (0.5, 0.05, 0.95))
            lines.append(f'| {group.label} | {label} | {cells} |')
    return lines


def comparisons_table(spec: CampaignSpec, groups: Sequence[Group],
                      columns: Sequence[tuple[str, str, float]]) -> list[str]:
    """Each pair of the spec at each point, on each (column, name, scale) of `columns`."""
    lines = [PAIRED_HEADER, PAIRED_RULE]
    by_key = {(group.scenario, group.point): group for group in groups}
    for a, b in spec.compare:
        for point in spec.grid_points:
            if (a, point) not in by_key or (b, point) not in by_key:
                continue
            where = by_key[(a, point)].where or '-'
            for column, name, scale in columns:
                first, second = by_key[(a, point)].by_realization(column), by_key[(b, point)].by_realization(column)
                common = sorted(set(first) & set(second))
                result = stats.paired(np.array([first[r] for r in common]), np.array([second[r] for r in common]))
                lines.append(paired_row(f'{a} vs {b}', where, name, result, scale))
    return lines


PAIRED_HEADER = '| pair (A vs B) | point | figure | pairs | median A - B | A larger in | p (Wilcoxon) |'
PAIRED_RULE = '|---|---|---|---|---|---|---|'


def paired_row(pair: str, where: str, name: str, result: stats.Paired, scale: float) -> str:
    """A row of PAIRED_HEADER's table: the pair, its point, the figure and the comparison (scaled by `scale`)."""
    if result.pairs == 0:
        return f'| {pair} | {where} | {name} | 0 | - | - | - |'
    return (f'| {pair} | {where} | {name} | {result.pairs} | {result.median_difference * scale:.3g} | '
            f'{result.first_larger:.1%} | {result.p_value:.2g} |')


def compared_figures(spec: CampaignSpec) -> tuple[tuple[str, str, float], ...]:
    """The row figures two groups of `spec` are compared on, (column, name, scale): a bisecting spec's
    threshold, else the max error and the path's rms error [mm]."""
    if spec.bisect:
        return (('threshold', spec.bisect.key, 1.0),)
    return (('max_error', 'max error [mm]', 1e3), ('path.rmse', 'rms error on the path [mm]', 1e3))


def envelope_section(spec: CampaignSpec, groups: Sequence[Group]) -> list[str]:
    """A bisecting spec's envelope in words and its table (envelope_table), as a report's lines."""
    assert spec.bisect is not None
    return [f'**Envelope.** Per realization, the smallest {spec.bisect.key} in [{spec.bisect.low:g}, '
            f'{spec.bisect.high:g}] at which the run fails (arm singular or base diverged), by bisection to '
            f'{spec.bisect.tolerance:g}; median and 5 % / 95 % quantiles with 95 % bootstrap intervals.', '',
            *envelope_table(spec, groups), '']


def envelope_table(spec: CampaignSpec, groups: Sequence[Group]) -> list[str]:
    assert spec.bisect is not None
    key, high = spec.bisect.key, spec.bisect.high
    lines = [f'| group | searches | threshold of {key}: median | 5 % | 95 % | never failed up to {high:g} |',
             '|---|---|---|---|---|---|']
    for group in groups:
        values = group.column('threshold')
        cells = ' | '.join(quantity(stats.quantile(values, q), 1.0) for q in (0.5, 0.05, 0.95))
        lines.append(f'| {group.label} | {len(group.results)} | {cells} | {int(np.sum(np.isnan(values)))} |')
    return lines


def _save(fig: Any, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    return path


# The unit of a scenario key, by its last part (the keys a campaign varies or bisects).
UNITS = {'peak': 'N', 'direction': 'rad', 'start': 's', 'duration': 's', 't_path': 's', 't_post': 's', 'dt': 's',
         'mass': 'kg', 'length': 'm', 'mean_speed': 'm/s'}


def unit_of(key: str) -> str | None:
    return UNITS.get(key.rsplit('.', 1)[-1])


def with_unit(key: str) -> str:
    """`impulses.0.peak [N]`; the key alone where its unit is not known."""
    unit = unit_of(key)
    return f'{key} [{unit}]' if unit else key


def _varied_keys(spec: CampaignSpec, groups: Sequence[Group]) -> list[tuple[str, tuple[Any, ...], bool]]:
    """The grid keys with more than one value: (key, values, whether every value is a number;
    a flag or a name is a category)."""
    varied = groups[0].varied if groups else frozenset()
    return [(key, values, all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values))
            for key, values in spec.grid if key in varied and len(values) > 1]


def _categories(ax: Any, values: Sequence[Any], key: str) -> None:
    """The x axis of a category key: one tick per value, named (`false`, `true`, `velocity`)."""
    ax.set_xticks(range(len(values)), [str(v).lower() if isinstance(v, bool) else str(v) for v in values])
    ax.set_xlim(-0.5, len(values) - 0.5)
    ax.set_xlabel(f'{key} (categories)')


def _positions(values: Sequence[Any], numeric: bool, x: Sequence[Any], series: int, count: int) -> np.ndarray:
    """Where a series' points go on x: the values of a numeric key; a category's index, each series
    a little to the side of the others, so that their bars do not hide each other."""
    if numeric:
        return np.asarray(x, dtype=float)
    offset = 0.0 if count == 1 else 0.25 * (series / (count - 1) - 0.5)
    return np.array([list(values).index(v) for v in x], dtype=float) + offset


def _series(groups: Sequence[Group], key: str) -> dict[str, list[Group]]:
    """The groups drawn against `key`, one series per scenario and value of the other varied keys."""
    series: dict[str, list[Group]] = {}
    for group in groups:
        others = ', '.join(override(k, v) for k, v in group.point if k in group.varied and k != key)
        series.setdefault(f'{group.scenario} ({others})' if others else group.scenario, []).append(group)
    return series


def _around(angles: np.ndarray) -> bool:
    """Whether directions go round the circle (no gap of half a turn or more between neighbours),
    so that the polar curve is closed; else the chord back to the first would cross the centre."""
    ordered = np.sort(np.mod(angles, 2 * np.pi))
    gaps = np.diff(np.append(ordered, ordered[0] + 2 * np.pi))
    return len(angles) > 2 and bool(gaps.max() < np.pi)


def envelope_figures(spec: CampaignSpec, groups: Sequence[Group], folder: Path) -> list[Path]:
    """The threshold against each varied key (polar for a direction, categories for a flag or a
    name), one series per scenario and value of the other varied keys, and the settling time
    against the bisected value over every survived attempt."""
    import matplotlib.pyplot as plt
    assert spec.bisect is not None
    written = []
    for key, values, numeric in _varied_keys(spec, groups):
        polar = numeric and key.endswith('direction')
        fig = plt.figure(figsize=(6, 5.5) if polar else (7, 3.8))
        ax: Any = fig.add_subplot(projection='polar' if polar else None)   # PolarAxes where polar
        series = _series(groups, key)
        for n, (label, members) in enumerate(series.items()):
            rows = sorted(((dict(g.point)[key], g.column('threshold')) for g in members),
                          key=lambda item: item[0] if numeric else values.index(item[0]))
            x = _positions(values, numeric, [value for value, _ in rows], n, len(series))
            median, low, high = (np.array([nan_quantile(v, q) for _, v in rows]) for q in (0.5, 0.05, 0.95))
            # A point where no run failed is drawn at the search's upper end, hollow: "at least this".
            never = np.isnan(median)
            median, low, high = (np.where(never, spec.bisect.high, a) for a in (median, low, high))
            if polar and _around(x):
                x, median, low, high, never = (np.append(a, a[0]) for a in (x, median, low, high, never))
            if numeric:
                line, = ax.plot(x, median, marker='o', label=f'{label}: median')
                ax.fill_between(x, low, high, alpha=0.2, color=line.get_color())
            else:   # categories have no order between them: no line joins them
                spread = [np.maximum(0.0, median - low), np.maximum(0.0, high - median)]
                line, _, _ = ax.errorbar(x, median, yerr=spread, fmt='o', capsize=3, label=f'{label}: median')
            if never.any():
                ax.plot(x[never], median[never], 'o', mfc='white', color=line.get_color(),
                        label=f'{label}: none failed up to {spec.bisect.high:g}')
        threshold = with_unit(spec.bisect.key)
        if polar:
            ax.set_title(f'{threshold} at which the run fails (radius, 5-95 % band)\nagainst {key} '
                         '(angle, shown in degrees)', fontsize=9)
            ax.set_rlabel_position(67.5)      # the radius' numbers, with their unit beyond the last
            ax.text(np.radians(67.5), ax.get_rmax() * 1.12, f'[{unit_of(spec.bisect.key) or "-"}]', fontsize=8,
                    ha='center')
            ax.legend(fontsize=7, loc='upper center', bbox_to_anchor=(0.5, -0.06))
        else:
            ax.set_title(f'{spec.bisect.key} at which the run fails, against {key} (5-95 % band)', fontsize=9)
            ax.set_ylabel(threshold)
            if numeric:
                ax.set_xlabel(with_unit(key))
            else:
                _categories(ax, values, key)
            ax.legend(fontsize=7, loc='best')
        written.append(_save(fig, folder / f'{spec.name}_threshold_{key.replace(".", "_")}.png'))
        plt.close(fig)
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for scenario in spec.scenarios:
        attempts = [(value, settling) for g in groups if g.scenario == scenario for row in g.results
                    for value, completed, settling in row['tested'] if completed and settling is not None]
        if attempts:
            values, settling = zip(*attempts, strict=True)
            ax.scatter(values, settling, s=8, alpha=0.5, label=scenario)
    ax.set_xlabel(with_unit(spec.bisect.key))
    ax.set_ylabel('settling time [s]')
    ax.set_title('settling time under the band after the impulse, runs that did not fail', fontsize=9)
    ax.legend(fontsize=7)
    written.append(_save(fig, folder / f'{spec.name}_settling.png'))
    plt.close(fig)
    return written


def write_figures(spec: CampaignSpec, groups: Sequence[Group], folder: Path) -> list[Path]:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    folder.mkdir(parents=True, exist_ok=True)
    if spec.bisect:
        return envelope_figures(spec, groups, folder)
    written = []

    # As wide as the group names need beside a plot of 5 inches, so that neither is cut.
    width = 5.5 + 0.075 * max(len(group.label) for group in groups)
    fig, ax = plt.subplots(figsize=(width, 0.45 * len(groups) + 1.5))
    ax.boxplot([group.column('max_error')[np.isfinite(group.column('max_error'))] * 1e3 for group in groups],
               orientation='horizontal', tick_labels=[group.label for group in groups], whis=(5, 95))
    legible_log_axis(ax, 'x')
    ax.set_xlabel('max end-effector error [mm]; box: quartiles, whiskers: 5-95 %')
    ax.set_title(f'{spec.name}: {spec.realizations} realizations per group')
    written.append(_save(fig, folder / f'{spec.name}_max_error.png'))
    plt.close(fig)

    fig, axes = plt.subplots(len(spec.scenarios), 1, figsize=(8, 2.4 * len(spec.scenarios)), squeeze=False)
    for ax, scenario in zip(axes[:, 0], spec.scenarios, strict=True):
        for group in (g for g in groups if g.scenario == scenario):
            traces = [row['trace'] for row in group.results]
            length = min(len(trace) for trace in traces)
            e = np.array([trace[:length] for trace in traces]) * 1e3
            t = np.arange(length) * group.results[0]['trace_dt']
            line, = ax.plot(t, np.median(e, axis=0), lw=1.2, label=group.label)
            ax.fill_between(t, np.quantile(e, 0.05, axis=0), np.quantile(e, 0.95, axis=0), alpha=0.25,
                            color=line.get_color())
        ax.set_ylabel('‖e‖ [mm]')
        ax.set_title(f'{scenario}: median and 5-95 % band', fontsize=9)
        ax.legend(fontsize=7)
    axes[-1, 0].set_xlabel('t [s]')
    written.append(_save(fig, folder / f'{spec.name}_error_band.png'))
    plt.close(fig)

    for key, values, numeric in _varied_keys(spec, groups):
        fig, ax = plt.subplots(figsize=(7, 3.5))
        series = _series(groups, key)
        for n, (label, members) in enumerate(series.items()):
            points = sorted(((dict(g.point)[key], g) for g in members),
                            key=lambda item: item[0] if numeric else values.index(item[0]))
            shares = [stats.wilson(sum(bool(r['claim_holds']) for r in g.results), len(g.results)) for _, g in points]
            x = _positions(values, numeric, [value for value, _ in points], n, len(series))
            value = np.array([s.value for s in shares])
            # Clipped at 0: at 0 or n of n, Wilson's bound equals the share up to rounding.
            below, above = (np.maximum(0.0, a) for a in (value - [s.low for s in shares],
                                                         np.array([s.high for s in shares]) - value))
            ax.errorbar(x, value, yerr=[below, above], marker='o', capsize=3, label=label,
                        ls='-' if numeric else 'none')
        if numeric:
            ax.set_xlabel(with_unit(key))
        else:
            _categories(ax, values, key)
        ax.set_ylabel('claim holds (95 % CI)')
        ax.set_ylim(-0.02, 1.02)
        ax.legend(fontsize=7)
        written.append(_save(fig, folder / f'{spec.name}_{key.replace(".", "_")}.png'))
        plt.close(fig)
    return written


def markdown(spec: CampaignSpec, rows: Sequence[Row], claims: dict[str, str], figures: Sequence[Path] = (),
             relative_to: Path | None = None) -> str:
    groups = groups_of(spec, rows)
    errors = sum(row['status'] == 'error' for row in rows)
    wall = sum(row.get('wall_time') or 0.0 for row in rows)
    varied = ', '.join(f'{key} in {json.dumps(list(values))}' for key, values in spec.grid) or 'nothing'
    lines = [f'### {spec.name}', '', spec.description, '',
             f'{len(rows)} of {spec.size} runs done ({errors} errors of the engine); {len(spec.scenarios)} scenarios, '
             f'{spec.realizations} realizations each (campaign seed {spec.seed}), varied: {varied}; '
             f'{wall / 60:.1f} min of run time in all.', '']
    if spec.bisect:
        lines += envelope_section(spec, groups)
    else:
        lines += ['**Claims.** The share of realizations in which the scenario\'s claim holds by its own '
                  'thresholds (`uam_bringup/configuration/claim.py`, as `uam reproduce` judges it), with its 95 % '
                  'Wilson interval.', '',
                  *claims_table(groups, claims), '',
                  '**Figures.** Median and 5 % / 95 % quantiles over realizations, each with its 95 % bootstrap '
                  'interval.', '', *figures_table(groups), '']
    if spec.compare:
        lines += ['**Paired comparisons**, run by run on the same realizations (the same seeds), Wilcoxon '
                  'signed-rank test, two-sided.', '', *comparisons_table(spec, groups, compared_figures(spec)), '']
    for path in figures:
        shown = os.path.relpath(path, relative_to) if relative_to else path
        lines += [f'![{path.stem}]({shown})', '']
    return '\n'.join(lines)
