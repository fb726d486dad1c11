"""The evaluation's statistics: percentile-bootstrap and Wilson intervals over episodes.

Every interval is a 95 % one (but :func:`paired_interval`'s, at the level asked). A statistic
is reported as ``{"value": x, "ci95": [low, high]}`` (JSON-ready), null where it does not exist
(no finds, a median that is never reached).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["Z95", "bootstrap", "mean_found", "paired_difference", "paired_interval", "wilson"]

Z95 = 1.959963984540054  # two-sided 95 % normal quantile
_BOOTSTRAP_CHUNK = 250  # resamples drawn at once: bounds memory to 250 x episodes indices


def _value(x: float) -> float | None:
    """A JSON number, or null where the statistic does not exist (no finds, median unreached)."""
    return float(x) if math.isfinite(x) else None


def _interval(point: float, resampled: NDArray) -> dict[str, Any]:
    """A statistic and the 2.5 and 97.5 % points of its resampled values."""
    finite = resampled[~np.isnan(resampled)]
    if finite.size == 0:
        return {"value": _value(point), "ci95": [None, None]}
    # no interpolation: resampled medians may be infinite (fewer than half found)
    low, high = np.quantile(finite, [0.025, 0.975], method="inverted_cdf")
    return {"value": _value(point), "ci95": [_value(low), _value(high)]}


def bootstrap(
    statistic: Callable[[NDArray[np.intp]], NDArray[np.float64]],
    n: int,
    resamples: int,
    seed: int,
) -> dict[str, Any]:
    """A statistic of n episodes and its 95 % percentile-bootstrap interval.

    ``statistic`` maps episode indices (k, n) to k values. Every call with the same ``n`` and
    ``seed`` draws the same resamples, so the statistics of different policies on the same
    episodes are resampled alike.
    """
    point = float(statistic(np.arange(n)[None])[0])
    rng = np.random.default_rng(seed)
    values = [
        statistic(rng.integers(0, n, (min(_BOOTSTRAP_CHUNK, resamples - done), n)))
        for done in range(0, resamples, _BOOTSTRAP_CHUNK)
    ]
    return _interval(point, np.concatenate(values))


def paired_difference(
    values: NDArray, reference: NDArray, resamples: int = 2000, seed: int = 0
) -> dict[str, Any]:
    """Mean over episodes of ``values - reference`` ((n,) each, the same episodes), with its
    bootstrap interval: resampling episodes, not policies, keeps each pair together."""
    difference = np.asarray(values, dtype=np.float64) - np.asarray(reference, dtype=np.float64)
    return bootstrap(lambda idx: difference[idx].mean(axis=1), difference.size, resamples, seed)


def paired_interval(
    values: NDArray, reference: NDArray, level: float, resamples: int = 2000, seed: int = 0
) -> tuple[float, float]:
    """The two-sided ``level`` percentile-bootstrap interval of the mean of ``values -
    reference`` over paired episodes ((n,) each)."""
    difference = np.asarray(values, dtype=np.float64) - np.asarray(reference, dtype=np.float64)
    rng = np.random.default_rng(seed)
    means = difference[rng.integers(0, difference.size, (resamples, difference.size))].mean(1)
    tail = 0.5 * (1.0 - level)
    low, high = np.quantile(means, [tail, 1.0 - tail], method="inverted_cdf")
    return float(low), float(high)


def wilson(found: NDArray, n: int) -> tuple[NDArray, NDArray]:
    """Pointwise 95 % Wilson score interval of the proportions found / n."""
    p = found / n
    z2 = Z95 * Z95
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = Z95 * np.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    # the interval holds p itself; min and max keep rounding at p = 0 or 1 from moving it off
    return np.minimum(centre - half, p).clip(0.0), np.maximum(centre + half, p).clip(max=1.0)


def mean_found(times: NDArray) -> NDArray[np.float64]:
    """Mean of the finite times (the finds) in each row; NaN for a row without one."""
    found = np.isfinite(times)
    count = found.sum(axis=1)
    total = np.where(found, times, 0.0).sum(axis=1)
    return np.where(count > 0, total / np.maximum(count, 1), np.nan)
