"""Draw the frozen benchmark suites once: ``configs/suites/{val,test,test-fleet,val-fleet}.yaml``.

    PYTHONPATH=. python scripts/make_suites.py            # refuses to overwrite a suite
    PYTHONPATH=. python scripts/make_suites.py --out /tmp/suites

The suites are published once and never change: results name the suite's version, so a new
draw is a new version, never an edit. Each suite is drawn by the shipped generator
(``configs/generator.yaml``) from its own seed range, all below the train seeds:

- ``val``: 50 single-device instances picked from the first 200 seeds of 100,000..199,999;
- ``test``: 100 single-device instances picked from the first 400 seeds of 200,000..299,999;
- ``test-fleet``: 50 fleet instances picked from the first 240 seeds of 300,000..399,999;
- ``val-fleet``: 24 fleet instances picked from the first 120 seeds of 400,000..499,999;
- ``test-moving``: 20 single-device instances whose targets keep drifting while searched
  (``drift_probability: 1``), picked from the first 80 seeds of 500,000..599,999.

val (val-fleet) is picked by the same rule as test (test-fleet), with about half its quotas,
so that choices made on val are made on the test suite's mix of cases.

Tags (thresholds at the last known position, LKP):

- the sea (``ionian``, ``caribbean``);
- ``shallow``: seafloor < 1,000 m; ``deep``: >= 3,000 m; ``mid`` between;
- ``slope``: ETOPO5 seabed gradient >= 0.05 (2.9 deg; central differences over +-2.5 km),
  the continental flanks, where hulls glide on touchdown;
- ``neutral``: at least half of a 300-particle drift (seed 0) ends at neutral buoyancy;
- ``long_contact``: time since contact >= 2 h;
- ``moving`` (test-moving only): at least half of that drift still moves an hour after the
  search clock's start (neutral hulls drift on; others come to rest later than that);
- the device (single) or ``devices-N`` and ``targets-K`` (fleet).

The pick: half the suite from each sea. Within a sea, for each quota in turn
(the rarest first; ``neutral+deep`` counts candidates with both tags: hulls hanging above deep
water), the lowest-seed candidates with that tag join until the quota holds, counting those
already in; the sea's remaining places go to the lowest seeds left. Every
step is in seed order, so the pick is deterministic.
"""

from __future__ import annotations

import argparse
import sys
import textwrap
import time
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from subsearch_env.atomic import write_text
from subsearch_env.config import to_mapping
from subsearch_env.drift import STATUS_NAMES, simulate_drift
from subsearch_env.envs.generator import generate, shipped_generator
from subsearch_env.envs.instances import Instance
from subsearch_env.envs.suites import SUITE_SEEDS
from subsearch_env.ocean.sea import build_ocean

SUITES_DIR = Path(__file__).resolve().parents[1] / "subsearch_env" / "configs" / "suites"
VERSION = 1
SHALLOW_M, DEEP_M = 1000.0, 3000.0
SLOPE = 0.05
SLOPE_STEP_M = 2500.0
LONG_CONTACT_S = 7200.0
NEUTRAL_SHARE = 0.5
TAG_PARTICLES = 300
MOVING_AFTER_S = 3600.0
SEAS = ("ionian", "caribbean")

# (suite, fleet, candidates, size, quotas per sea: tag -> at least, rarest first)
PLANS = {
    "val": (
        False,
        200,
        50,
        {"neutral+deep": 3, "shallow": 4, "neutral": 5, "slope": 5, "long_contact": 6,
         "deep": 8, "rov": 6, "auv": 6, "sonar": 6},
    ),
    "test": (
        False,
        400,
        100,
        {"neutral+deep": 5, "shallow": 8, "neutral": 10, "slope": 10, "long_contact": 12,
         "deep": 15, "rov": 12, "auv": 12, "sonar": 12},
    ),
    "test-fleet": (
        True,
        240,
        50,
        {"neutral+deep": 3, "shallow": 4, "neutral": 5, "slope": 5, "long_contact": 6,
         "deep": 8, "devices-1": 5, "devices-2": 5, "devices-3": 5, "targets-2": 4, "targets-3": 4},
    ),
    "val-fleet": (
        True,
        120,
        24,
        {"neutral+deep": 1, "shallow": 2, "neutral": 2, "slope": 2, "long_contact": 3,
         "deep": 4, "devices-1": 2, "devices-2": 2, "devices-3": 2, "targets-2": 2, "targets-3": 2},
    ),
    "test-moving": (
        False,
        80,
        20,
        {"moving": 8, "neutral": 3, "rov": 2, "auv": 2, "sonar": 2},
    ),
}  # fmt: skip
MOVING = {"test-moving"}  # drawn with drift_probability 1: every target keeps drifting


@dataclass(frozen=True)
class Candidate:
    seed: int
    instance: Instance
    tags: tuple[str, ...]


def tags_of(instance: Instance) -> tuple[str, ...]:
    """The tags of an instance (see the module docstring); drifts TAG_PARTICLES particles."""
    scenario, env = instance.scenario, instance.env
    ocean = build_ocean(scenario)
    x, y = scenario.loss.last_known_north_m, scenario.loss.last_known_east_m
    h = SLOPE_STEP_M
    d = ocean.depth_at(np.array([x + h, x - h, x, x, x]), np.array([y, y, y + h, y - h, y]))
    seafloor_m = float(d[4])
    gradient = float(np.hypot((d[0] - d[1]) / (2 * h), (d[2] - d[3]) / (2 * h)))
    tags = [instance.sea]
    tags.append("shallow" if seafloor_m < SHALLOW_M else "deep" if seafloor_m >= DEEP_M else "mid")
    if gradient >= SLOPE:
        tags.append("slope")
    drift = simulate_drift(scenario, TAG_PARTICLES, 0)
    status = drift.status
    if np.mean(status == STATUS_NAMES.index("neutral")) >= NEUTRAL_SHARE:
        tags.append("neutral")
    if scenario.search.target_motion == "drift":
        late = drift.time_to_rest_s > scenario.loss.time_since_contact_s + MOVING_AFTER_S
        drifting = (status == STATUS_NAMES.index("neutral")) | late
        if np.mean(drifting) >= NEUTRAL_SHARE:
            tags.append("moving")
    if scenario.loss.time_since_contact_s >= LONG_CONTACT_S:
        tags.append("long_contact")
    if env.fleet:
        tags += [f"devices-{len(env.devices)}", f"targets-{env.n_targets}"]
    else:
        tags.append(env.device)
    return tuple(tags)


def candidates(name: str, fleet: bool, count: int) -> list[Candidate]:
    config = shipped_generator()
    if name in MOVING:
        config = config.replace(drift_probability=1.0)
    seeds = SUITE_SEEDS[name]
    out = []
    for seed in range(seeds.start, seeds.start + count):
        instance = generate(config, seed, fleet=fleet)
        out.append(Candidate(seed, instance, tags_of(instance)))
    return out


def pick(pool: list[Candidate], size: int, quotas: dict[str, int]) -> list[Candidate]:
    """The stratified pick of the module docstring."""
    chosen: list[Candidate] = []
    per_sea = size // len(SEAS)
    for sea in SEAS:
        in_sea = [c for c in pool if c.tags[0] == sea]
        picked: list[Candidate] = []
        for tag, least in quotas.items():
            parts = set(tag.split("+"))  # "neutral+deep": both tags
            have = sum(parts <= set(c.tags) for c in picked)
            for c in in_sea:
                if have >= least:
                    break
                if parts <= set(c.tags) and c not in picked:
                    picked.append(c)
                    have += 1
            if have < least:
                sys.exit(f"{sea}: only {have} candidates tagged {tag} (quota {least}): draw more")
        if len(picked) > per_sea:
            sys.exit(f"{sea}: the quotas need {len(picked)} places of {per_sea}: lower them")
        picked += [c for c in in_sea if c not in picked][: per_sea - len(picked)]
        chosen += picked
    return sorted(chosen, key=lambda c: c.seed)


def header(name: str, description: str) -> str:
    lines = [
        f"Frozen benchmark suite '{name}', version {VERSION}. It never changes once published:",
        "results name this suite, its version and the code's version; a new draw is a new",
        "version. Drawn by scripts/make_suites.py with the shipped configs/generator.yaml;",
        "each entry holds its whole scenario, so later code defaults cannot change it.",
        "Reproduce one entry: subsearch scenario --seed SEED --out s.yaml [--fleet]",
        "(with the generator of the code version that drew the suite).",
        "",
        *textwrap.wrap(description, 96),
    ]
    return "".join(f"# {line}".rstrip() + "\n" for line in lines)


def write_suite(name: str, fleet: bool, chosen: list[Candidate], out: Path) -> Path:
    seeds = SUITE_SEEDS[name]
    description = (
        f"{len(chosen)} {'fleet' if fleet else 'single-device'} instances from generator seeds "
        f"{seeds.start:,}..{seeds.stop - 1:,}. Tags at the last known position: sea; shallow "
        f"(< {SHALLOW_M:.0f} m), mid, deep (>= {DEEP_M:.0f} m); slope (seabed gradient >= "
        f"{SLOPE}); neutral (>= {NEUTRAL_SHARE:.0%} of a {TAG_PARTICLES}-particle drift at "
        f"neutral buoyancy); long_contact (>= {LONG_CONTACT_S / 3600:.0f} h since contact); "
        "the device, or devices-N and targets-K."
    )
    if name in MOVING:
        description += (
            " Every target keeps drifting while it is searched for (search.target_motion: "
            "drift; the generator's drift_probability 1)."
        )
    body = {
        "suite": name,
        "version": VERSION,
        "fleet": fleet,
        "episode_seed": 0,
        "description": description,
        "entries": [
            {"id": f"{name}-{k:03d}", "seed": c.seed, "tags": list(c.tags),
             **to_mapping(c.instance)}
            for k, c in enumerate(chosen)
        ],
    }  # fmt: skip
    path = out / f"{name}.yaml"
    text = yaml.safe_dump(body, sort_keys=False, default_flow_style=None, width=100)
    write_text(path, header(name, description) + text)
    return path


def composition(chosen: list[Candidate]) -> str:
    counts = Counter(tag for c in chosen for tag in c.tags)
    by_sea = {sea: Counter(t for c in chosen if c.tags[0] == sea for t in c.tags) for sea in SEAS}
    rows = [f"  all: {dict(sorted(counts.items()))}"]
    rows += [f"  {sea}: {dict(sorted(by_sea[sea].items()))}" for sea in SEAS]
    return "\n".join(rows)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", type=Path, default=SUITES_DIR, help="folder of the suite files")
    parser.add_argument("--suites", default=",".join(PLANS), help="which suites to draw")
    parser.add_argument("--force", action="store_true", help="overwrite (a published suite: no)")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    names = [n for n in args.suites.split(",") if n]
    for name in names:
        if (args.out / f"{name}.yaml").exists() and not args.force:
            sys.exit(f"{args.out / name}.yaml exists: suites are frozen (--force to redraw)")
    for name in names:
        fleet, n_candidates, size, quotas = PLANS[name]
        start = time.perf_counter()
        pool = candidates(name, fleet, n_candidates)
        chosen = pick(pool, size, quotas)
        path = write_suite(name, fleet, chosen, args.out)
        wall = time.perf_counter() - start
        neutral = sum("neutral" in c.tags for c in pool)
        print(
            f"{path}: {len(chosen)} of {len(pool)} candidates ({neutral} tagged neutral), "
            f"{wall:.0f} s"
        )
        print(composition(chosen))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
