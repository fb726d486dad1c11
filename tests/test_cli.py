"""The ``subsearch`` command line (``subsearch_cli``) and the one-way layers beneath it."""

from __future__ import annotations

import ast
import re
import subprocess
import sys
from pathlib import Path

import pytest

from subsearch_cli import COMMANDS, build_parser, main

ROOT = Path(__file__).resolve().parents[1]
# each layer may import those below it, never those above
ABOVE = {
    "subsearch_env": {"baselines", "agents", "subsearch_cli"},
    "baselines": {"agents", "subsearch_cli"},
    "agents": {"subsearch_cli"},
}


def _imports(path: Path, package: str) -> set[str]:
    """The modules ``path`` imports, absolute (relative imports resolved within ``package``)."""
    module = ".".join(path.relative_to(ROOT).with_suffix("").parts)
    if path.name == "__init__.py":
        module = module.rsplit(".", 1)[0]
        here = module
    else:
        here = module.rsplit(".", 1)[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = here.rsplit(".", node.level - 1)[0] if node.level > 1 else here
                name = f"{base}.{node.module}" if node.module else base
                found.update([name] if node.module else [f"{base}.{a.name}" for a in node.names])
            else:
                found.add(node.module or "")
        elif isinstance(node, ast.Constant) and isinstance(node.value, str):
            # a dotted module path as text, for importlib: an import all the same
            if re.fullmatch(r"[a-z_]+(\.[a-z_]+)+", node.value):
                found.add(node.value)
    return found


@pytest.mark.parametrize("package", sorted(ABOVE))
def test_layers_point_one_way(package: str) -> None:
    wrong = {
        f"{path.relative_to(ROOT)}: {name}"
        for path in (ROOT / package).rglob("*.py")
        for name in _imports(path, package)
        if name.split(".")[0] in ABOVE[package]
    }
    assert not wrong, f"{package} imports a layer above it: {sorted(wrong)}"


@pytest.mark.parametrize("package", ["subsearch_env", "baselines", "agents", "subsearch_cli"])
def test_no_import_cycle(package: str) -> None:
    modules = {
        ".".join(p.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__"): p
        for p in (ROOT / package).rglob("*.py")
    }
    graph = {
        name: {m for m in _imports(path, package) if m in modules and m != name}
        for name, path in modules.items()
    }
    done: set[str] = set()

    def visit(name: str, trail: list[str]) -> None:
        if name in trail:
            raise AssertionError(f"import cycle: {' -> '.join([*trail, name])}")
        if name in done:
            return
        for other in sorted(graph[name]):
            visit(other, [*trail, name])
        done.add(name)

    for name in sorted(graph):
        visit(name, [])


def test_every_command_is_registered_and_bad_input_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    commands = [
        "drift", "devices", "evaluate", "benchmark", "train", "sensitivity", "demo", "scenario",
        "telemetry",
    ]  # fmt: skip
    assert list(COMMANDS) == commands
    assert "{" + ",".join(commands) + "}" in build_parser().format_usage()
    missing = tmp_path / "none.yaml"
    assert main(["drift", "--scenario", str(missing), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("subsearch drift: error: ") and "no such config file" in err
    with pytest.raises(SystemExit) as exit_info:
        main(["drift", "--particles", "0", "--out", str(tmp_path)])
    assert exit_info.value.code == 2
    assert "argument --particles: 0: must be >= 1" in capsys.readouterr().err


def test_python_m_runs_the_command_line() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "subsearch_cli", "--help"],
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT,
    )
    assert done.stdout.startswith("usage: subsearch ") and "evaluate" in done.stdout
