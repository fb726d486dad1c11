"""The numba cache stamp: each kernel module is stamped with the package modules it imports."""

from __future__ import annotations

import importlib
from pathlib import Path

import pytest
from numba.core.dispatcher import Dispatcher

from subsearch_env import _numba_cache
from subsearch_env._numba_cache import module_dependencies, source_stamp

ROOT = Path(_numba_cache.__file__).resolve().parent


def _names(paths) -> set[str]:
    return {path.relative_to(ROOT).as_posix() for path in paths}


def test_the_env_step_depends_on_the_belief_and_sensor_modules_not_on_the_drift() -> None:
    deps = _names(module_dependencies(ROOT / "envs" / "core.py"))
    assert {"envs/core.py", "search/belief.py", "search/sensors.py"} <= deps
    assert not any(name.startswith("drift/") for name in deps)
    assert "search/stone.py" not in deps  # a sibling of belief.py that core.py never imports


def test_no_drift_module_depends_on_the_envs_or_the_search() -> None:
    for path in sorted((ROOT / "drift").glob("*.py")):
        deps = _names(module_dependencies(path))
        assert path.relative_to(ROOT).as_posix() in deps
        assert not any(name.startswith(("envs/", "search/")) for name in deps), path.name


def test_files_outside_the_package_have_no_dependencies(tmp_path) -> None:
    outside = tmp_path / "kernel.py"
    outside.write_text("from subsearch_env.search import belief\n")
    assert module_dependencies(outside) == ()


def _cached_kernels():
    """(dispatcher, its module's file) for every cached numba kernel of the package."""
    for path in sorted(ROOT.rglob("*.py")):
        if "cache=True" not in path.read_text():
            continue
        name = _numba_cache._dotted_name(path)
        module = importlib.import_module(name)
        for value in vars(module).values():
            if (
                isinstance(value, Dispatcher)
                and value.py_func.__module__ == name
                and getattr(value._cache, "_impl", None) is not None
            ):
                yield value, path


def test_every_cached_kernel_is_stamped_with_its_own_module_and_imports() -> None:
    kernels = list(_cached_kernels())
    folders = {path.parent.name for _, path in kernels}
    assert {"drift", "envs", "search"} <= folders
    for kernel, path in kernels:
        stamp = kernel._cache._impl.locator.get_source_stamp()
        assert stamp == source_stamp(path), kernel.__name__
        assert len(stamp) == 64


def test_the_env_step_and_the_drift_kernels_have_different_stamps() -> None:
    from subsearch_env.envs.core import step_batch

    stamp = step_batch._cache._impl.locator.get_source_stamp()
    for path in (ROOT / "drift").glob("*.py"):
        assert source_stamp(path) != stamp


@pytest.fixture
def fake_package(tmp_path, monkeypatch):
    """A package `fakepkg` in tmp_path, resolved by the stamp in place of subsearch_env."""
    root = tmp_path / "fakepkg"
    files = {
        "__init__.py": "from .top import top_kernel\nEXPORTED = 1\n",
        "top.py": "import numpy as np\nfrom .physics.callee import f\n",
        "physics/__init__.py": "from .callee import f\n",
        "physics/callee.py": "from ..shared import helper\ndef f(x):\n    return x\n",
        "shared.py": "def helper():\n    return 0\n",
        "physics/lazy.py": "def g():\n    from fakepkg.late import h\n    return h\n",
        "late.py": "def h():\n    return 1\n",
        "by_package.py": "from . import EXPORTED\n",
        "by_submodule.py": "from . import shared\n",
        "unrelated.py": "import math\n",
    }
    for name, text in files.items():
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(text)
    monkeypatch.setattr(_numba_cache, "_ROOT", root)
    monkeypatch.setattr(_numba_cache, "_PACKAGE", "fakepkg")
    module_dependencies.cache_clear()
    source_stamp.cache_clear()
    yield root
    module_dependencies.cache_clear()
    source_stamp.cache_clear()


def _fake_names(root: Path, name: str) -> set[str]:
    return {path.relative_to(root).as_posix() for path in module_dependencies(root / name)}


def test_imports_are_followed_transitively_through_relative_and_absolute_forms(fake_package):
    root = fake_package
    assert _fake_names(root, "top.py") == {"top.py", "physics/callee.py", "shared.py"}
    assert _fake_names(root, "physics/lazy.py") == {"physics/lazy.py", "late.py"}
    assert _fake_names(root, "by_submodule.py") == {"by_submodule.py", "shared.py"}
    # A name from the package itself: its __init__, and so everything that imports.
    assert _fake_names(root, "by_package.py") == {
        "by_package.py",
        "__init__.py",
        "top.py",
        "physics/callee.py",
        "shared.py",
    }
    assert _fake_names(root, "unrelated.py") == {"unrelated.py"}


def test_an_edit_of_a_callee_restamps_its_callers_and_nothing_else(fake_package):
    root = fake_package
    before = {name: source_stamp(root / name) for name in ("top.py", "unrelated.py", "late.py")}
    (root / "shared.py").write_text("def helper():\n    return 1\n")
    source_stamp.cache_clear()
    after = {name: source_stamp(root / name) for name in before}
    assert after["top.py"] != before["top.py"]  # top -> physics.callee -> shared
    assert after["unrelated.py"] == before["unrelated.py"]
    assert after["late.py"] == before["late.py"]


def test_the_warm_up_says_what_it_did_on_stderr(capsys) -> None:
    from subsearch_env.warmup import warm_kernels

    assert warm_kernels(progress=False) >= 0.0
    assert capsys.readouterr().err == ""
    warm_kernels()  # everything is loaded in this process now: nothing to compile
    err = capsys.readouterr().err
    assert err.startswith("numba kernels ready (cached) in ") and err.count("\n") == 1
