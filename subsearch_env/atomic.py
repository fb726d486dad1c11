"""Output files written whole or not at all.

Each is written under a temporary name in its own folder, flushed to disk, then renamed into
place (a rename within one file system is atomic): a full disk, an error or a kill midway leaves
the previous file, or none, and at worst a hidden ``.NAME.*.tmp.SUFFIX`` that no reader opens.
"""

from __future__ import annotations

import os
import secrets
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from pathlib import Path

__all__ = ["atomic_path", "write_bytes", "write_text"]


@contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """A fresh temporary path beside ``path`` for a writer that takes a file name (numpy,
    matplotlib, SB3, Pillow); renamed onto ``path`` when the block ends, removed if it raises.

    The temporary name keeps ``path``'s suffix, from which such writers pick the format (and to
    which numpy and SB3 would otherwise add ``.npz`` or ``.zip``)."""
    path = Path(path)
    tmp = path.with_name(f".{path.stem}.{secrets.token_hex(4)}.tmp{path.suffix}")
    try:
        yield tmp
        with open(tmp, "rb+") as written:  # its data on disk before the name points at it
            os.fsync(written.fileno())
        os.replace(tmp, path)
    except BaseException as exc:
        with suppress(OSError):
            tmp.unlink()
        if isinstance(exc, OSError) and exc.errno is not None:
            # name the file the caller asked for, not the temporary one that is gone
            raise OSError(exc.errno, exc.strerror, str(path)) from exc
        raise


def write_bytes(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically (module docstring)."""
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)


def write_text(path: str | Path, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically (module docstring)."""
    write_bytes(path, text.encode())
