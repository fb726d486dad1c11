"""argparse types shared by the sub-commands: each bad value a one-line error naming it.

They live in the library (:mod:`subsearch_env.cli_args`), whose own commands (devices,
sensitivity) take them too.
"""

from __future__ import annotations

from subsearch_env.cli_args import output_dir, positive_int, seed, writable_dir

__all__ = ["output_dir", "positive_int", "seed", "writable_dir"]
