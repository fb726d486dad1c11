"""The drift kernels' compile options, in one place."""

from __future__ import annotations

import numba

__all__ = ["FASTMATH", "inline", "jit", "parallel_jit"]

# Only the fast-math flags that cannot change a finite result: "contract" (fused multiply-add),
# "reassoc", "arcp", "afn" and "nsz" let LLVM round differently wherever it sees more of the
# code, and a kernel that calls a compiled function carries its own, separately optimised copy
# of it: a fresh compile and a cached load run different copies, and gave different bits.
FASTMATH = frozenset({"nnan", "ninf"})

# error_model="numpy": IEEE division, without the branch per division that Python's
# ZeroDivisionError needs, which would also keep the lane loop from vectorising.
jit = numba.njit(cache=True, nogil=True, fastmath=set(FASTMATH), error_model="numpy")
inline = numba.njit(
    cache=True, nogil=True, fastmath=set(FASTMATH), inline="always", error_model="numpy"
)
parallel_jit = numba.njit(cache=True, parallel=True, fastmath=set(FASTMATH), error_model="numpy")
