"""``subsearch devices``: EWM-TOPSIS weights, closeness and rank of the search devices (§7.3).

By default it scores the shipped catalogue (``configs/devices.yaml``). ``--matrix FILE`` scores
a decision matrix of your own instead: a CSV whose header is ``device`` followed by the five
criteria of :data:`~.devices.CRITERIA` (any order), one row per device, raw values >= 0. A
criterion on which every device scores alike is weighed 0, with a one-line warning.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
import warnings
from pathlib import Path

import numpy as np

from ..config import ConfigError
from .devices import CRITERIA, rank_devices
from .topsis import TopsisResult, ewm_topsis

__all__ = ["add_arguments", "rank_matrix_file", "run"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``subsearch devices``."""
    parser.add_argument(
        "--matrix",
        type=Path,
        metavar="FILE",
        help="CSV decision matrix: header 'device,"
        + ",".join(c.field for c in CRITERIA)
        + "', one row per device (default: the shipped configs/devices.yaml)",
    )
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")


def rank_matrix_file(path: Path) -> TopsisResult:
    """Score the decision matrix in a CSV file (module docstring); ValueError if malformed."""
    try:
        with path.open(newline="") as f:
            rows = list(csv.reader(f))
    except OSError as exc:
        raise ValueError(f"{path}: cannot read ({exc.strerror})") from None
    rows = [row for row in rows if any(cell.strip() for cell in row)]
    if not rows:
        raise ValueError(f"{path}: empty")
    header = [cell.strip() for cell in rows[0]]
    expected = ["device", *sorted(c.field for c in CRITERIA)]
    if header[:1] != ["device"] or sorted(header[1:]) != expected[1:]:
        raise ValueError(
            f"{path}: header must be 'device' and then the criteria "
            f"{', '.join(c.field for c in CRITERIA)} (any order), got {', '.join(header)}"
        )
    column = {name: k for k, name in enumerate(header)}
    names, values = [], []
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise ValueError(f"{path}:{line}: {len(row)} fields, the header has {len(header)}")
        names.append(row[0].strip())
        try:
            values.append([float(row[column[c.field]]) for c in CRITERIA])
        except ValueError:
            raise ValueError(f"{path}:{line}: criteria must be numbers, got {row[1:]}") from None
    return ewm_topsis(
        np.array(values).reshape(len(values), len(CRITERIA)),
        benefit=[c.benefit for c in CRITERIA],
        alternatives=names,
        criteria=[c.field for c in CRITERIA],
    )


def _as_json(result: TopsisResult) -> dict[str, object]:
    return {
        "criteria": [
            {
                "name": name,
                "kind": "benefit" if benefit else "cost",
                "entropy": float(e),
                "weight": float(w),
            }
            for name, benefit, e, w in zip(
                result.criteria, result.benefit, result.entropy, result.weights
            )
        ],
        "devices": [
            {"name": name, "closeness": float(r), "rank": result.rank(name)}
            for name, r in zip(result.alternatives, result.closeness)
        ],
        "ranking": list(result.ranking),
    }


def _as_table(result: TopsisResult) -> str:
    width = max(len(c) for c in result.criteria)
    lines = [
        f"EWM-TOPSIS over {len(result.alternatives)} devices (paper §4.3, Algorithm 1)",
        "",
        f"{'criterion':<{width}}  kind     entropy  weight",
    ]
    for name, benefit, e, w in zip(result.criteria, result.benefit, result.entropy, result.weights):
        lines.append(f"{name:<{width}}  {'benefit' if benefit else 'cost':<7}  {e:7.4f}  {w:6.4f}")
    name_width = max(6, *(len(n) for n in result.alternatives))
    lines += ["", f"rank  {'device':<{name_width}}  closeness"]
    closeness = dict(zip(result.alternatives, result.closeness))
    for rank, name in enumerate(result.ranking, start=1):
        lines.append(f"{rank:>4}  {name:<{name_width}}  {closeness[name]:9.4f}")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    """Print the ranking; 0 on success, 2 (with a message on stderr) for a bad input file."""
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            result = rank_devices() if args.matrix is None else rank_matrix_file(args.matrix)
    except (ConfigError, ValueError) as exc:
        print(f"subsearch devices: error: {exc}", file=sys.stderr)
        return 2
    for warning in caught:  # a criterion left out, say: one line each
        print(f"subsearch devices: warning: {warning.message}", file=sys.stderr)
    print(json.dumps(_as_json(result), indent=2) if args.json else _as_table(result))
    return 0
