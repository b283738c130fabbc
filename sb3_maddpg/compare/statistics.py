"""The statistics over seeds of a comparison's table: mean, sample std and a percentile bootstrap
confidence interval of the mean (rliable's interval estimate for one task, computed with numpy)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

CONFIDENCE = 0.95
BOOTSTRAP_RESAMPLES = 10_000
# One fixed seed for every interval: a table written twice from the same evaluations is the same table,
# and a row's interval does not depend on the other rows.
BOOTSTRAP_SEED = 0


def mean_std(values: Sequence[float]) -> tuple[float, float]:
    """The mean and the sample standard deviation (ddof 1; 0 for one value; NaN for none).

    :param values: one number per seed
    """
    x = np.asarray(values, dtype=float)
    if not len(x):
        return math.nan, math.nan
    return float(x.mean()), float(x.std(ddof=1)) if len(x) > 1 else 0.0


def bootstrap_ci(
    values: Sequence[float],
    confidence: float = CONFIDENCE,
    resamples: int = BOOTSTRAP_RESAMPLES,
    seed: int = BOOTSTRAP_SEED,
) -> tuple[float, float]:
    """The percentile bootstrap confidence interval of the mean over seeds.

    Draws ``resamples`` sets of ``len(values)`` seeds with replacement (``numpy.random.default_rng(seed)``,
    one ``integers(0, n, (resamples, n))`` call), takes each set's mean, and returns the
    ``(1 - confidence) / 2`` and ``(1 + confidence) / 2`` quantiles of those means (``numpy.percentile``,
    linear interpolation): rliable's stratified bootstrap with a single task. One value gives the value
    itself twice (every resample is that seed); none gives NaN.

    :param values: one number per seed
    :param confidence: the interval's coverage
    :param resamples: the number of bootstrap resamples
    :param seed: the resampling's random seed
    """
    x = np.asarray(values, dtype=float)
    if not len(x):
        return math.nan, math.nan
    picks = np.random.default_rng(seed).integers(0, len(x), size=(resamples, len(x)))
    low, high = np.percentile(x[picks].mean(axis=1), [50 * (1 - confidence), 50 * (1 + confidence)])
    return float(low), float(high)
