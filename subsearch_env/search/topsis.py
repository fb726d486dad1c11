"""EWM-TOPSIS: entropy-weighted ranking of alternatives (paper §4.3, Algorithm 1).

For a decision matrix C (m alternatives x n criteria), step by step:

1. Min-max normalisation, Z_ij = (C_ij - min_i C_ij) / (max_i C_ij - min_i C_ij) for a benefit
   criterion; a cost criterion (lower is better) is flipped, Z_ij = (max - C_ij) / (max - min),
   so that Z = 1 is the best value of every criterion.
2. Entropy, E_j = -1/ln(m) sum_i p_ij ln p_ij with p_ij = Z_ij / sum_i Z_ij and 0 ln 0 = 0.
   Algorithm 1 writes Z_ij in place of p_ij and 1/log(n) with n undefined there (§4.2 uses n for
   the number of criteria). The sum runs over the alternatives, whose largest entropy is ln m,
   so we read it as the standard entropy weight method: proportions p_ij and 1/ln(m), m the
   number of alternatives, which keeps E_j in [0, 1].
3. Weights, P_j = (1 - E_j) / sum_j (1 - E_j): criteria that separate the alternatives more
   (lower entropy) weigh more.
4-5. Weighted distances to the ideal X+ = max_i Z_ij = 1 and anti-ideal X- = min_i Z_ij = 0,
   C+_i = sqrt(sum_j P_j (Z_ij - X+_j)^2) and C-_i = sqrt(sum_j P_j (Z_ij - X-_j)^2), with the
   weights inside the square as Algorithm 1 writes them.
6. Relative closeness R_i = C-_i / (C-_i + C+_i); the larger, the better.

A criterion on which every alternative scores alike (zero spread, max = min) carries no
information: its Z is 1 for every alternative (all at its best), its entropy 1, its weight 0,
and it is left out with a :class:`ZeroSpreadWarning`. At least one criterion must spread.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.special import xlogy

__all__ = ["TopsisResult", "ZeroSpreadWarning", "ewm_topsis"]


class ZeroSpreadWarning(UserWarning):
    """A criterion on which every alternative scores alike: weighed 0, left out."""


@dataclass(frozen=True, eq=False)
class TopsisResult:
    """Every intermediate of Algorithm 1, plus the ranking."""

    alternatives: tuple[str, ...]
    criteria: tuple[str, ...]
    benefit: tuple[bool, ...]
    normalised: NDArray[np.float64]  # Z, (m, n)
    entropy: NDArray[np.float64]  # E, (n,)
    weights: NDArray[np.float64]  # P, (n,)
    distance_ideal: NDArray[np.float64]  # C+, (m,)
    distance_anti_ideal: NDArray[np.float64]  # C-, (m,)
    closeness: NDArray[np.float64]  # R, (m,)

    @property
    def ranking(self) -> tuple[str, ...]:
        """Alternatives from best to worst (ties keep the matrix order)."""
        order = np.argsort(-self.closeness, kind="stable")
        return tuple(self.alternatives[i] for i in order)

    def rank(self, alternative: str) -> int:
        """1 for the best alternative."""
        if alternative not in self.alternatives:
            raise ValueError(
                f"alternative {alternative!r}: unknown (allowed: {', '.join(self.alternatives)})"
            )
        return self.ranking.index(alternative) + 1


def ewm_topsis(
    matrix: ArrayLike,
    benefit: Sequence[bool],
    alternatives: Sequence[str] | None = None,
    criteria: Sequence[str] | None = None,
) -> TopsisResult:
    """Rank the rows of ``matrix`` (m x n, raw values >= 0) by EWM-TOPSIS (module docstring).

    ``benefit[j]`` is True where more of criterion j is better, False for a cost.
    """
    c = np.asarray(matrix, dtype=np.float64)
    if c.ndim != 2 or c.shape[0] < 2 or c.shape[1] < 1:
        raise ValueError(
            f"decision matrix: must be 2-D with >= 2 alternatives (rows) and >= 1 criterion "
            f"(columns), got shape {c.shape}"
        )
    m, n = c.shape
    names = tuple(alternatives if alternatives is not None else (f"A{i + 1}" for i in range(m)))
    labels = tuple(criteria if criteria is not None else (f"C{j + 1}" for j in range(n)))
    flags = tuple(bool(b) for b in benefit)
    for what, given, expected in (
        ("alternatives", names, m),
        ("criteria", labels, n),
        ("benefit", flags, n),
    ):
        if len(given) != expected:
            raise ValueError(f"{what}: must have {expected} entries (the matrix is {m}x{n})")
    bad = ~np.isfinite(c)
    if bad.any():
        i, j = np.argwhere(bad)[0]
        raise ValueError(f"decision matrix[{names[i]}, {labels[j]}] = {c[i, j]}: must be finite")
    if (c < 0.0).any():
        i, j = np.argwhere(c < 0.0)[0]
        raise ValueError(f"decision matrix[{names[i]}, {labels[j]}] = {c[i, j]}: must be >= 0")
    lo, hi = c.min(axis=0), c.max(axis=0)
    flat = hi == lo
    if flat.all():
        raise ValueError(
            f"criteria {', '.join(labels)}: zero spread on every one (each alternative scores "
            "alike); at least one criterion must separate the alternatives"
        )
    for j in np.flatnonzero(flat):
        warnings.warn(
            f"criterion {labels[j]}: zero spread (every alternative scores {lo[j]:g}); it "
            "separates nothing, so it is weighed 0",
            ZeroSpreadWarning,
            stacklevel=2,
        )

    is_benefit = np.array(flags)
    spread = np.where(flat, 1.0, hi - lo)
    z = np.where(flat, 1.0, np.where(is_benefit, c - lo, hi - c) / spread)  # step 1
    p = z / z.sum(axis=0)
    entropy = -xlogy(p, p).sum(axis=0) / np.log(m)  # step 2, 0 ln 0 = 0
    entropy[flat] = 1.0  # p = 1/m exactly: no information, whatever the rounding
    weights = (1.0 - entropy) / (1.0 - entropy).sum()  # step 3
    d_plus = np.sqrt((weights * (z - 1.0) ** 2).sum(axis=1))  # step 4, X+ = 1
    d_minus = np.sqrt((weights * z**2).sum(axis=1))  # step 5, X- = 0
    closeness = d_minus / (d_minus + d_plus)  # step 6
    return TopsisResult(
        alternatives=names,
        criteria=labels,
        benefit=flags,
        normalised=z,
        entropy=entropy,
        weights=weights,
        distance_ideal=d_plus,
        distance_anti_ideal=d_minus,
        closeness=closeness,
    )
