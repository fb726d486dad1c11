"""Paired statistics of policies from two leaderboard.json files of the same suite and episodes.

    PYTHONPATH=. python scripts/paired_leaderboards.py A.json B.json --policy NAME --against NAME

Each leaderboard keeps every episode's restricted time, so two runs on the same suite, episode
seeds and particles (checked) pair episode by episode: the Δ of NAME (from B) against AGAINST
(from A) with the leaderboard's 95 % interval resampling scenarios, and the wins.
"""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np

from agents.stats import paired_difference


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("--policy", required=True, help="a policy of B")
    parser.add_argument("--against", required=True, help="a policy of A")
    args = parser.parse_args()
    a, b = (json.load(open(path)) for path in (args.a, args.b))
    for key in ("suite", "suite_sha256", "episode_seeds", "cloud_particles"):
        if a[key] != b[key]:
            sys.exit(f"{key}: {a[key]!r} in {args.a} but {b[key]!r} in {args.b}: not paired")
    ids = [s["id"] for s in a["scenarios"]]
    if ids != [s["id"] for s in b["scenarios"]]:
        sys.exit("scenarios: not the same, in the same order")
    mine = np.array([s["policies"][args.policy]["restricted_h"] for s in b["scenarios"]])
    theirs = np.array([s["policies"][args.against]["restricted_h"] for s in a["scenarios"]])
    means, ref = mine.mean(axis=1), theirs.mean(axis=1)
    paired = paired_difference(means, ref, 2000, a["episode_seeds"][0])
    low, high = paired["ci95"]
    print(
        f"{args.policy} vs {args.against}: Δ restricted {paired['value']:+.2f} h "
        f"[{low:+.2f}, {high:+.2f}], wins {int((means < ref).sum())}/{len(ids)}"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
