"""The statistics of a campaign: how often a claim holds, quantiles of a figure, paired
comparisons (docs/campaigns.md).

- A proportion k/n gets the Wilson score interval: unlike the normal approximation it stays
  inside [0, 1] and keeps close to its nominal coverage at k = 0 or k = n and small n.
- A quantile gets a percentile-bootstrap interval (scipy.stats.bootstrap), seeded, so a
  report is the same every time it is made from the same rows.
- Two algorithms on the same realizations are compared pair by pair with the Wilcoxon
  signed-rank test (no assumption of normality; the error distributions are skewed).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy import stats

CONFIDENCE = 0.95
BOOTSTRAP_RESAMPLES = 2000
BOOTSTRAP_SEED = 0


@dataclasses.dataclass(frozen=True)
class Interval:
    value: float
    low: float
    high: float


def wilson(successes: int, trials: int, confidence: float = CONFIDENCE) -> Interval:
    """The share successes/trials with its Wilson score interval."""
    if trials <= 0:
        return Interval(math.nan, math.nan, math.nan)
    z = float(stats.norm.ppf(0.5 + confidence / 2))
    p = successes / trials
    denominator = 1 + z * z / trials
    centre = (p + z * z / (2 * trials)) / denominator
    half = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / denominator
    return Interval(p, max(0.0, centre - half), min(1.0, centre + half))


def quantile(values: np.ndarray, q: float, confidence: float = CONFIDENCE) -> Interval:
    """The q-quantile of `values` (NaN dropped) with a percentile-bootstrap interval."""
    x = np.asarray(values, dtype=float)
    x = x[np.isfinite(x)]
    if len(x) == 0:
        return Interval(math.nan, math.nan, math.nan)
    value = float(np.quantile(x, q))
    if len(x) < 2 or np.all(x == x[0]):
        return Interval(value, value, value)
    result = stats.bootstrap((x,), lambda sample, axis: np.quantile(sample, q, axis=axis),
                             confidence_level=confidence, n_resamples=BOOTSTRAP_RESAMPLES, method='percentile',
                             rng=np.random.default_rng(BOOTSTRAP_SEED), vectorized=True)
    return Interval(value, float(result.confidence_interval.low), float(result.confidence_interval.high))


@dataclasses.dataclass(frozen=True)
class Paired:
    pairs: int
    median_difference: float     # median of a - b
    first_larger: float          # share of pairs with a > b
    p_value: float               # two-sided Wilcoxon signed-rank


def paired(a: np.ndarray, b: np.ndarray) -> Paired:
    """a against b, element by element (the same realization in both)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    keep = np.isfinite(a) & np.isfinite(b)
    d = a[keep] - b[keep]
    if len(d) == 0:
        return Paired(0, math.nan, math.nan, math.nan)
    p = float(stats.wilcoxon(d).pvalue) if np.any(d != 0) else 1.0
    return Paired(len(d), float(np.median(d)), float(np.mean(d > 0)), p)
