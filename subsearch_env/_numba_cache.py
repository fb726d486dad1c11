"""Numba's on-disk cache, stamped with each kernel's own source and the sources it imports.

Numba stamps a cached function with its own file only. Our kernels call and inline functions
of other modules (the env's step inlines the belief update and the sensor model, the convoy
the drift step), so an edit to ``search/belief.py`` would leave ``envs/core.py`` running its
cached old code, silently. Here every compiled function of the package is stamped instead with
the hash of its module and of every package module that module imports, followed transitively
through the ``import`` statements (read with ``ast``, never executed). An edit recompiles the
kernels of the edited module and of the modules that import it, and nothing else. It is
imported first by ``subsearch_env/__init__.py``, before any kernel is decorated.
"""

from __future__ import annotations

import ast
import functools
import hashlib
from pathlib import Path

from numba.core import caching
from numba.core.caching import InTreeCacheLocator, UserProvidedCacheLocator, UserWideCacheLocator

__all__ = ["module_dependencies", "source_stamp"]

_ROOT = Path(__file__).resolve().parent
_PACKAGE = _ROOT.name


def _module_path(dotted: str) -> Path | None:
    """The file of a module of this package (``pkg/x.py`` or ``pkg/x/__init__.py``), or None."""
    parts = dotted.split(".")
    if parts[0] != _PACKAGE:
        return None
    base = _ROOT.joinpath(*parts[1:])
    for path in (base.with_suffix(".py"), base / "__init__.py"):
        if path.is_file():
            return path
    return None


def _dotted_name(path: Path) -> str:
    parts = path.relative_to(_ROOT).with_suffix("").parts
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join((_PACKAGE, *parts))


def _direct_imports(path: Path) -> set[Path]:
    """The package's module files that ``path`` imports anywhere in its body.

    ``from .x import name`` depends on ``x``; ``from . import x`` on the submodule ``x`` alone
    when it is one (the package's ``__init__`` provides nothing else then), else on the package.
    """
    tree = ast.parse(path.read_bytes(), filename=str(path))
    here = _dotted_name(path)
    package = here if path.name == "__init__.py" else here.rpartition(".")[0]
    found: set[Path] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                found.add(_module_path(alias.name))
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                target = ".".join([*base, node.module] if node.module else base)
            else:
                target = node.module or ""
            submodules = [_module_path(f"{target}.{alias.name}") for alias in node.names]
            found.update(submodules)
            if not all(submodules):
                found.add(_module_path(target))
    found.discard(None)
    found.discard(path)
    return found


@functools.cache
def module_dependencies(py_file: str | Path) -> tuple[Path, ...]:
    """``py_file`` and every package module it imports, transitively, sorted; () outside it."""
    start = Path(py_file).resolve()
    if not start.is_relative_to(_ROOT) or not start.is_file():
        return ()
    seen = {start}
    todo = [start]
    while todo:
        for dep in _direct_imports(todo.pop()):
            if dep not in seen:
                seen.add(dep)
                todo.append(dep)
    return tuple(sorted(seen))


@functools.cache
def source_stamp(py_file: str | Path) -> str:
    """sha256 of the sources ``py_file``'s kernels can be compiled from: its module_dependencies."""
    digest = hashlib.sha256()
    for path in module_dependencies(py_file):
        digest.update(path.relative_to(_ROOT).as_posix().encode() + b"\0")
        digest.update(path.read_bytes() + b"\0")
    return digest.hexdigest()


class _PackageStamp:
    """Locator mixin: only for this package's functions, stamped with their module's imports."""

    _py_file: str

    def get_source_stamp(self) -> str:
        return source_stamp(self._py_file)

    @classmethod
    def from_function(cls, py_func, py_file):  # noqa: ANN001, ANN206 - numba's signature
        if not Path(py_file).resolve().is_relative_to(_ROOT):
            return None
        return super().from_function(py_func, py_file)


class _UserProvided(_PackageStamp, UserProvidedCacheLocator):
    pass


class _InTree(_PackageStamp, InTreeCacheLocator):
    pass


class _UserWide(_PackageStamp, UserWideCacheLocator):
    pass


# In numba's own order of preference (NUMBA_CACHE_DIR first), ahead of its locators; the class
# lost its underscore in numba 0.61.
_cache_impl = getattr(caching, "CacheImpl", None) or caching._CacheImpl
_cache_impl._locator_classes[0:0] = [_UserProvided, _InTree, _UserWide]
