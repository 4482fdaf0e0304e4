"""The paper reproduction table: each experiment's figures next to the paper's claim,
with a verdict computed from the figures (REFERENCE.md lists the claims)."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np

from uam_clik.scoring.metrics import ErrorStats, ImpulseResponse
from uam_clik.scoring.score import Score


@dataclasses.dataclass(frozen=True)
class ExperimentResult:
    name: str
    claim: str
    completed: bool
    verdict_reason: str
    path: ErrorStats
    hold: ErrorStats
    impulse: ImpulseResponse | None
    base: dict[str, float]


def experiment_result(claim: str, score: Score) -> ExperimentResult:
    """The figures the table shows, taken from the run's score."""
    return ExperimentResult(score.scenario, claim, score.status == 'completed', score.verdict,
                            score.phases['path'], score.phases['hold'],
                            score.impulses[0] if score.impulses else None, score.base)


def _mm(x: float) -> str:
    return f'{x * 1e3:.2f} mm'


def judge(result: ExperimentResult, by_name: dict[str, ExperimentResult]) -> tuple[str, str]:
    """(verdict, evidence) of one experiment against its claim."""
    p, h = result.path, result.hold
    worst = max(p.max, h.max)
    name = result.name
    if name in ('fig07_vel_open', 'fig11_acc_open'):
        ok = worst > 0.02 and h.max > p.max
        return ('reproduced' if ok else 'not reproduced',
                f'max {_mm(p.max)} on the path, {_mm(h.max)} in the hold: the error grows')
    if name in ('fig08_vel', 'fig09_vel_3dof'):
        ok = p.fraction_under > 0.9
        evidence = f'{p.fraction_under:.1%} of the path under 5 mm, max {_mm(p.max)}, rms {_mm(p.rmse)}'
        if name == 'fig09_vel_3dof' and 'fig08_vel' in by_name:
            evidence += f' (2-DOF: max {_mm(by_name["fig08_vel"].path.max)})'
        return ('reproduced' if ok else 'not reproduced', evidence)
    if name == 'fig12_acc':
        smoother = ''
        if 'fig08_vel' in by_name:
            smoother = f'; rms {_mm(p.rmse)} vs {_mm(by_name["fig08_vel"].path.rmse)} at velocity level'
        return ('reproduced' if worst < 0.004 else 'not reproduced', f'max {_mm(worst)}{smoother}')
    if name == 'fig13_acc_3dof':
        two = by_name.get('fig12_acc')
        larger = two is not None and worst > max(two.path.max, two.hold.max)
        verdict = 'reproduced' if worst < 0.004 and larger else ('partly' if worst < 0.004 else 'not reproduced')
        evidence = f'max {_mm(worst)}' + (f' vs {_mm(max(two.path.max, two.hold.max))} for 2 DOF' if two else '')
        return verdict, evidence
    if name in ('fig10_vel_impulse', 'fig14_acc_impulse') and result.impulse is not None:
        claimed = 7.0 if name == 'fig10_vel_impulse' else 0.3
        settle = result.impulse.settling_time
        evidence = f'peak {_mm(result.impulse.peak)}; '
        if settle is None:
            return 'not reproduced', evidence + 'never settles under 0.1 mm'
        evidence += f'under 0.1 mm {settle:.2f} s after the impulse (paper: {claimed:g} s)'
        if settle <= 1.2 * claimed:
            return 'reproduced', evidence
        return 'partly', evidence + ': settles, but slower'
    return ('completed' if result.completed else 'failed', result.verdict_reason)


def results_markdown(results: Sequence[ExperimentResult], notes: dict[str, str], source: str) -> str:
    by_name = {r.name: r for r in results}
    lines = [
        '| experiment | paper claims | path: max / rms / < 5 mm | hold: max / rms | impulse '
        '| base max abs x / z / pitch | verdict |',
        '|---|---|---|---|---|---|---|']
    verdicts = {}
    for r in results:
        verdict, evidence = judge(r, by_name)
        verdicts[r.name] = (verdict, evidence)
        impulse = '—'
        if r.impulse is not None:
            settle = 'never' if r.impulse.settling_time is None else f'{r.impulse.settling_time:.2f} s'
            impulse = f'peak {_mm(r.impulse.peak)}, settles in {settle}'
        b = r.base
        lines.append(f'| `{r.name}` | {r.claim} | {_mm(r.path.max)} / {_mm(r.path.rmse)} / '
                     f'{r.path.fraction_under:.1%} | {_mm(r.hold.max)} / {_mm(r.hold.rmse)} | {impulse} | '
                     f'{b["max_abs_x"]:.3f} m / {b["max_abs_z"]:.4f} m / {np.degrees(b["max_abs_pitch"]):.2f}° '
                     f'| **{verdict}** |')
    lines += ['', 'Evidence and differences, experiment by experiment:', '']
    for r in results:
        verdict, evidence = verdicts[r.name]
        note = notes.get(r.name, '')
        lines.append(f'- `{r.name}` — {verdict}: {evidence}.' + (f' {note}' if note else ''))
    return '\n'.join(lines) + '\n\n' + f'_Source: {source}._\n'


# Why an experiment differs from the paper, where it does (the analyses are in docs/controllers.md).
NOTES = {
    'fig10_vel_impulse': 'Eq 14 propagates known forces only, so the impulse stays in the controller\'s momentum '
                         'error for good and the P term holds a standing error J_b H_b^-1 dh / K_P; the claim does '
                         'not follow from the equations as printed. With the proposed correction '
                         '`clik.momentum_gain=5` (not in the paper) it settles within about a second.',
    'fig14_acc_impulse': 'The acceleration level measures the base velocity, so it recovers; its K_P = 100, '
                         'K_D = 20 closed loop (a double pole at 10 rad/s) decays like (1 + 10 t) e^(-10 t), which '
                         'from a peak of centimetres needs about a second to reach 0.1 mm, not 0.3 s.',
    'fig13_acc_3dof': 'With the minimum-norm solution and the start posture of docs/controllers.md the redundant '
                      'arm tracks as well as or better than the 2-DOF one; the paper\'s 3-DOF start posture is '
                      'not given.',
}
