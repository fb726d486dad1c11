"""The drift kernels' compile options, in one place."""

from __future__ import annotations

import numba

__all__ = ["FASTMATH", "inline", "jit", "parallel_jit"]

FASTMATH = True

# error_model="numpy": IEEE division, without the branch per division that Python's
# ZeroDivisionError needs, which would also keep the lane loop from vectorising.
jit = numba.njit(cache=True, nogil=True, fastmath=FASTMATH, error_model="numpy")
inline = numba.njit(cache=True, nogil=True, fastmath=FASTMATH, inline="always", error_model="numpy")
parallel_jit = numba.njit(cache=True, parallel=True, fastmath=FASTMATH, error_model="numpy")
