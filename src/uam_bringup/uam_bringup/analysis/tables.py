"""Scores as text: the terminal table, CSV rows, and the comparison of several runs
(in the manner of evo_res: one row per run, the statistics as columns)."""

from __future__ import annotations

import csv
import io
from collections.abc import Sequence
from pathlib import Path

from uam_bringup.analysis.score import Score

STATS = ('max', 'rmse', 'mean', 'median', 'std', 'min', 'fraction_under')


def _mm(x: float) -> str:
    return f'{x * 1e3:9.3f}'


EVENTS_SHOWN = 10   # events a score table lists; a diverging run can have hundreds


def score_table(score: Score) -> str:
    lines = [f'{score.bag}', f'  scenario {score.scenario}, {score.algorithm} CLIK, seed {score.seed}: '
             f'{score.verdict} ({score.duration:g} s scored)',
             f'  end-effector error [mm]   {"max":>9s} {"rmse":>9s} {"mean":>9s} {"median":>9s} {"std":>9s} '
             f'{"min":>9s}  < {score.threshold * 1e3:g} mm']
    for phase, stats in score.phases.items():
        lines.append(f'    {phase:22s} {_mm(stats.max)} {_mm(stats.rmse)} {_mm(stats.mean)} {_mm(stats.median)} '
                     f'{_mm(stats.std)} {_mm(stats.min)}  {stats.fraction_under:7.1%}')
    for i, impulse in enumerate(score.impulses):
        settle = 'never' if impulse.settling_time is None else f'{impulse.settling_time:.3f} s'
        lines.append(f'  impulse {i} at {impulse.start:g} s: peak {impulse.peak * 1e3:.3f} mm at '
                     f'+{impulse.peak_time:.3f} s, inside {score.band * 1e3:g} mm after {settle}')
    b = score.base
    first = next(iter(score.units))
    lines.append('  base: ' + ', '.join([*(f'max |{name}| {b[f"max_abs_{name}"]:.4f} {unit}'
                                           for name, unit in score.units.items()),
                                         f'{first} drift {b[f"{first}_drift"]:.4f} {score.units[first]}',
                                         f'max CoG offset {b["max_cog_offset"]:.4f} m']))
    lines.append('  effort: ' + ', '.join(f'{name} peak {v["peak"]:.4g} rms {v["rms"]:.4g}'
                                          for name, v in score.effort.items()))
    for where, kinds in score.limits.items():
        acted = [f'{kind} {v["steps"]} steps from {v["first"]:.3f} s' for kind, v in kinds.items() if v['steps']]
        if acted:
            lines.append(f'  joint limits ({where}): ' + ', '.join(acted))
    for event in score.events[:EVENTS_SHOWN]:
        lines.append(f'  event: {event["event"]} at t = {event["time"]:.3f} s for {event["steps"]} steps')
    if len(score.events) > EVENTS_SHOWN:
        lines.append(f'  ... and {len(score.events) - EVENTS_SHOWN} more events (all of them in uam score --json)')
    return '\n'.join(lines)


def bag_labels(scores: Sequence[Score]) -> list[str]:
    """What names each run in a comparison: its bag's folder name, or its whole path where two
    bags share a folder name, so that two different bags never print as the same row."""
    names = [Path(score.bag).name for score in scores]
    return [score.bag if names.count(name) > 1 else name for score, name in zip(scores, names, strict=True)]


def comparison_table(scores: Sequence[Score], phase: str = 'path') -> str:
    """One row per run, named by its bag (`bag_labels`): the error statistics of `phase` [mm]."""
    labels = bag_labels(scores)
    runs = [f'{score.scenario} ({score.algorithm}, seed {score.seed})' for score in scores]
    # Columns as wide as their longest entry: a cut name could make two rows read the same.
    bag_width, run_width = max(map(len, ['bag', *labels])), max(map(len, ['run', *runs]))
    header = (f'{"bag":{bag_width}s} {"run":{run_width}s} {"status":9s} ' + ' '.join(f'{s:>9s}' for s in STATS[:-1])
              + f' {"< thr":>7s}')
    lines = [f'comparison of the {phase} phase, end-effector error [mm]', header]
    for score, label, run in zip(scores, labels, runs, strict=True):
        stats = score.phases.get(phase) or score.phases['whole']
        lines.append(f'{label:{bag_width}s} {run:{run_width}s} {score.status:9s} '
                     + ' '.join(_mm(getattr(stats, s)) for s in STATS[:-1]) + f' {stats.fraction_under:7.1%}')
    return '\n'.join(lines)


def scores_csv(scores: Sequence[Score]) -> str:
    """One row per run and phase, SI units."""
    out = io.StringIO()
    writer = csv.writer(out)
    writer.writerow(['bag', 'scenario', 'algorithm', 'seed', 'status', 'phase', *STATS])
    for score in scores:
        for phase, stats in score.phases.items():
            writer.writerow([score.bag, score.scenario, score.algorithm, score.seed, score.status, phase,
                             *(getattr(stats, s) for s in STATS)])
    return out.getvalue()
