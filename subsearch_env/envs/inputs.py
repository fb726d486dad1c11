"""What a caller hands the envs, checked at the door: actions and seeds."""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["as_seed", "check_actions"]

# numpy dtype kinds taken as actions: integers (discrete), or integers and floats (continuous).
# Bools, complex numbers, dates, strings and objects are refused, not cast.
_DISCRETE_KINDS, _CONTINUOUS_KINDS = "iu", "iuf"


def _shown(value: Any) -> str:
    """``value`` on one line, elided past a few entries."""
    if isinstance(value, np.ndarray):
        text = np.array2string(value, threshold=8, edgeitems=2, separator=", ")
    else:
        text = repr(value)
    text = " ".join(text.split())
    return text if len(text) <= 120 else text[:117] + "..."


def check_actions(actions: Any, shape: tuple[int, ...], discrete: bool) -> np.ndarray:
    """``actions`` as an array of ``shape`` holding integers (``discrete``: their range, [0, 8],
    is checked by the engine) or real numbers (continuous: finite, clipped to [-1, 1] by the
    kernel); else a one-line ``ValueError`` naming the action and what is allowed."""
    array = np.asarray(actions)
    if array.shape == shape and array.dtype.kind in (
        _DISCRETE_KINDS if discrete else _CONTINUOUS_KINDS
    ):
        return array
    allowed = (
        "integers in [0, 8] (8 headings, then hold)"
        if discrete
        else "finite real numbers, int or float (clipped to [-1, 1])"
    )
    raise ValueError(
        f"action = {_shown(actions)}: must be {allowed} of shape {shape}, got "
        f"{array.dtype.name} of shape {array.shape}"
    )


def as_seed(seed: Any, name: str = "seed") -> int | None:
    """``seed`` as a Python int >= 0 (numpy integers too), or None; else a one-line
    ``ValueError``. Gymnasium's seeding takes Python ints only."""
    if seed is None:
        return None
    if isinstance(seed, (int, np.integer)) and not isinstance(seed, (bool, np.bool_)):
        if seed >= 0:
            return int(seed)
    raise ValueError(f"{name} = {_shown(seed)}: must be an integer >= 0, or None")
