"""No import cycles among the package's modules: module-level and function-level imports alike.

    python scripts/check_import_cycles.py [PACKAGE_DIR ...]   (default: subsearch_env)

Reads every module's ``import`` statements with ``ast`` (wherever they stand: at the top, in a
function, under ``if TYPE_CHECKING``), resolves relative imports, and counts ``from P import
name`` as importing the submodule ``P.name`` where there is one, else ``P``. A package's
``__init__`` running before its submodules is not counted: only the imports that are written.
Prints each cycle and exits 1 if there is one.
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path


def _modules(root: Path) -> dict[str, Path]:
    out = {}
    for path in sorted(root.rglob("*.py")):
        parts = list(path.relative_to(root.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        out[".".join(parts)] = path
    return out


def _imports(name: str, path: Path, known: dict[str, Path]) -> set[str]:
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")
                anchor = anchor[: len(anchor) - (node.level - 1)]
                base = ".".join(anchor + ([base] if base else []))
            targets = [
                f"{base}.{a.name}" if f"{base}.{a.name}" in known else base for a in node.names
            ]
        else:
            continue
        found.update(t for t in targets if t in known and t != name)
    return found


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                out.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def main(argv: list[str]) -> int:
    roots = [Path(a) for a in argv] or [Path(__file__).resolve().parents[1] / "subsearch_env"]
    status = 0
    for root in roots:
        known = _modules(root.resolve())
        graph = {name: _imports(name, path, known) for name, path in known.items()}
        cycles = _cycles(graph)
        for cycle in cycles:
            print(f"cycle: {' <-> '.join(cycle)}")
        print(
            f"{root}: {len(known)} modules, {sum(map(len, graph.values()))} imports, "
            f"{len(cycles)} cycles"
        )
        status |= bool(cycles)
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
