"""The judgement of one scored run against its scenario's claim (uam_bringup.configuration.claim
says what each criterion means): a verdict, and the figures it rests on in words."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping

from uam_bringup.analysis.score import Score
from uam_bringup.configuration.claim import Claim

VERDICTS = ('reproduced', 'partly', 'not reproduced')


def _mm(x: float) -> str:
    return f'{x * 1e3:.2f} mm'


def worst_error(score: Score) -> float:
    """[m] the larger of the path's and the hold's maximum error: the figure the claims speak of."""
    return max(score.phases['path'].max, score.phases['hold'].max)


def judge(claim: Claim, score: Score, others: Mapping[str, Score] | None = None) -> tuple[str, str]:
    """(verdict, evidence): one of VERDICTS, and the figures it rests on in words."""
    others = others or {}
    path, hold = score.phases['path'], score.phases['hold']
    failed, partly, evidence = False, False, []
    if claim.min_error is not None:
        failed |= not (worst_error(score) > claim.min_error and hold.max > path.max)
        evidence.append(f'max {_mm(path.max)} on the path, {_mm(hold.max)} in the hold: the error grows')
    if claim.min_fraction_under is not None:
        failed |= not path.fraction_under > claim.min_fraction_under
        evidence.append(f'{path.fraction_under:.1%} of the path under {score.threshold * 1e3:g} mm, '
                        f'max {_mm(path.max)}, rms {_mm(path.rmse)}')
    if claim.max_error is not None:
        failed |= not worst_error(score) < claim.max_error
        evidence.append(f'max {_mm(worst_error(score))}')
    if claim.settles_within is not None:
        impulse = score.impulses[0] if score.impulses else None
        if impulse is None or impulse.settling_time is None:
            failed = True
            evidence.append(f'peak {_mm(impulse.peak)}; never settles under {score.band * 1e3:g} mm' if impulse
                            else 'no impulse in the run')
        else:
            slower = impulse.settling_time > claim.settling_slack * claim.settles_within
            partly |= slower
            evidence.append(f'peak {_mm(impulse.peak)}; under {score.band * 1e3:g} mm {impulse.settling_time:.2f} s '
                            f'after the impulse (paper: {claim.settles_within:g} s)'
                            + (': settles, but slower' if slower else ''))
    if claim.larger_than is not None and claim.larger_than in others:
        other = worst_error(others[claim.larger_than])
        partly |= not worst_error(score) > other
        evidence.append(f'{claim.larger_than}: max {_mm(other)}')
    if claim.compare_with is not None and claim.compare_with in others:
        compared = others[claim.compare_with].phases['path']
        evidence.append(f'on the path max {_mm(path.max)} vs {_mm(compared.max)}, rms {_mm(path.rmse)} vs '
                        f'{_mm(compared.rmse)} in {claim.compare_with}')
    verdict = 'not reproduced' if failed else 'partly' if partly else 'reproduced'
    return verdict, '; '.join(evidence) or score.verdict


def holds(claim: Claim, score: Score) -> bool:
    """Whether the run fully bears the claim out on its own (no comparison with other runs)."""
    return judge(dataclasses.replace(claim, larger_than=None), score)[0] == 'reproduced'
