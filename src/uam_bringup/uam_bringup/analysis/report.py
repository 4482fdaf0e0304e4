"""The paper reproduction table: each experiment's figures next to the paper's claim,
with the verdict of its scenario file's claim (uam_bringup.configuration.claim)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from uam_bringup.analysis.judgement import judge
from uam_bringup.analysis.score import Score
from uam_bringup.configuration.scenario import Scenario

# The paper's eight experiments (Figs 7-14), each a file in config/scenarios/.
PAPER_SCENARIOS = ('fig07_vel_open', 'fig08_vel', 'fig09_vel_3dof', 'fig10_vel_impulse',
                   'fig11_acc_open', 'fig12_acc', 'fig13_acc_3dof', 'fig14_acc_impulse')


def write_section(path: Path, name: str, text: str) -> None:
    """Put `text` between the `<!-- name:begin -->` and `<!-- name:end -->` markers of the
    Markdown file at `path` (the rest of the file is written by hand), or append both."""
    old = path.read_text() if path.exists() else ''
    begin, end = f'<!-- {name}:begin -->', f'<!-- {name}:end -->'
    if begin in old and end in old:
        new = old[:old.index(begin) + len(begin)] + '\n' + text + old[old.index(end):]
    else:
        new = f'{old}{begin}\n{text}{end}\n'
    path.write_text(new)


def _mm(x: float) -> str:
    return f'{x * 1e3:.2f} mm'


def results_markdown(runs: Sequence[tuple[Scenario, Score]], source: str) -> str:
    """The table of experiments and claims, then the evidence and notes, experiment by experiment."""
    scores = {score.scenario: score for _, score in runs}
    lines = [
        '| experiment | paper claims | path: max / rms / < 5 mm | hold: max / rms | impulse '
        '| base max abs x / z / pitch | verdict |',
        '|---|---|---|---|---|---|---|']
    verdicts = {}
    for scenario, score in runs:
        verdicts[scenario.name] = judge(scenario.claim, score, scores)
        path, hold = score.phases['path'], score.phases['hold']
        impulse = '—'
        if score.impulses:
            first = score.impulses[0]
            settle = 'never' if first.settling_time is None else f'{first.settling_time:.2f} s'
            impulse = f'peak {_mm(first.peak)}, settles in {settle}'
        b = score.base
        lines.append(f'| `{scenario.name}` | {scenario.claim.text} | {_mm(path.max)} / {_mm(path.rmse)} / '
                     f'{path.fraction_under:.1%} | {_mm(hold.max)} / {_mm(hold.rmse)} | {impulse} | '
                     f'{b["max_abs_x"]:.3f} m / {b["max_abs_z"]:.4f} m / {np.degrees(b["max_abs_pitch"]):.2f}° '
                     f'| **{verdicts[scenario.name][0]}** |')
    lines += ['', 'Evidence and differences, experiment by experiment:', '']
    for scenario, _ in runs:
        verdict, evidence = verdicts[scenario.name]
        note = scenario.claim.note
        lines.append(f'- `{scenario.name}` — {verdict}: {evidence}.' + (f' {note}' if note else ''))
    return '\n'.join(lines) + '\n\n' + f'_Source: {source}._\n'
