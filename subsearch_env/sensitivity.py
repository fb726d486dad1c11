"""Sensitivity of the resting cloud to one scenario parameter (paper §8, Figs 14-15).

:func:`sensitivity` runs the Monte Carlo drift once per value of a parameter with the same seed
at every step (common random numbers): each particle keeps its failure point, its forcing draws
and its noise, so the change of the mean resting position from one step to the next is the
parameter's, not Monte Carlo noise. Positions are metres in the local NED frame at the host
ship (x north, y east, z down).

A sweep is given as relative changes of the scenario's value (``-20%:+20%``) or as absolute
values (``a:b``), see :func:`parse_range`; values outside the field's allowed range (a negative
speed, a zero drag coefficient) raise :class:`~subsearch_env.config.ConfigError` naming the
parameter and the range it may take.
"""

from __future__ import annotations

import dataclasses
import json
import math
import re
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .atomic import atomic_path
from .config import Config, ConfigError
from .drift import DriftResult, simulate_drift
from .scenario import Scenario

__all__ = [
    "PARAMETERS",
    "CloudStats",
    "Parameter",
    "SensitivityResult",
    "SensitivityStep",
    "Sweep",
    "parse_range",
    "resolve_parameter",
    "sensitivity",
]

Value = float | tuple[float, ...]  # a scalar field, or a per-axis tuple scaled by one factor


@dataclass(frozen=True)
class Parameter:
    """A scenario number that :func:`sensitivity` can vary, and the field it lives in."""

    name: str
    field: str  # dotted Scenario field, e.g. "sea.current.speed_mps"
    unit: str
    meaning: str


PARAMETERS: dict[str, Parameter] = {
    p.name: p
    for p in (
        Parameter(
            "current_speed", "sea.current.speed_mps", "m/s", "surface speed of the ocean current"
        ),
        Parameter(
            "drag_coefficient",
            "submersible.drag_coefficient",
            "",
            "quadratic drag coefficient C_d (submersible.dynamics: physical)",
        ),
        Parameter("wind_speed", "sea.wind.speed_10m_mps", "m/s", "10-m wind speed v10 of eqs 4-5"),
        Parameter(
            "ingress_rate",
            "submersible.ingress_rate_m3ps",
            "m^3/s",
            "water ingress rate of eq 10's V_w(t)",
        ),
        Parameter(
            "seafloor_friction",
            "sea.seafloor_friction",
            "",
            "Coulomb friction of the glide on the seafloor",
        ),
    )
}
"""The parameters by name. ``drag_coefficient`` resolves per scenario, see
:func:`resolve_parameter`."""

# The paper's dynamics (eqs 9-10) have a linear drag k per axis and no C_d: there the drag
# coefficient is k, all three axes scaled by one factor so their ratio (the hull's shape) stays.
_PAPER_DRAG = Parameter(
    "drag_coefficient",
    "submersible.linear_drag_kgps",
    "kg/s",
    "linear drag k of eqs 9-10, all three axes by one factor (submersible.dynamics: paper)",
)


def resolve_parameter(scenario: Scenario, name: str) -> Parameter:
    """The field that parameter ``name`` varies in ``scenario``; ConfigError if unknown or unused.

    ``drag_coefficient`` is ``submersible.drag_coefficient`` under the physical dynamics and
    ``submersible.linear_drag_kgps`` under the paper's. Under ``uncertainty.mode: paper`` the
    current and wind speeds are replaced by the per-particle draws of §7.4.1, so varying them
    would change nothing: that is an error too.
    """
    if name not in PARAMETERS:
        raise ConfigError(f"parameter {name!r}: unknown (known: {', '.join(PARAMETERS)})")
    if name == "drag_coefficient" and scenario.submersible.dynamics == "paper":
        return _PAPER_DRAG
    if name in ("current_speed", "wind_speed") and scenario.uncertainty.mode == "paper":
        raise ConfigError(
            f"parameter {name!r}: {PARAMETERS[name].field} is unused under uncertainty.mode "
            "'paper' (the Monte Carlo draws the current and wind from the paper_*_range_mps "
            "ranges); vary those ranges in the scenario, or use uncertainty.mode 'physical'"
        )
    return PARAMETERS[name]


@dataclass(frozen=True)
class Sweep(Config):
    """The points of a sweep: relative changes (fractions, -0.2 = -20 %) or absolute values."""

    points: tuple[float, ...]
    relative: bool = True

    def validate(self) -> None:
        if len(self.points) < 2:
            raise ConfigError(f"points = {list(self.points)}: a sweep needs at least 2 steps")


_NUMBER = r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
_RANGE = re.compile(rf"^\s*({_NUMBER})\s*(%?)\s*:\s*({_NUMBER})\s*(%?)\s*$")


def parse_range(text: str, steps: int) -> Sweep:
    """``steps`` evenly spaced points from ``"-20%:+20%"`` (relative) or ``"a:b"`` (absolute)."""
    if isinstance(steps, bool) or not isinstance(steps, int) or steps < 2:
        raise ConfigError(f"steps = {steps!r}: must be an integer >= 2")
    match = _RANGE.match(text)
    if match is None:
        raise ConfigError(
            f"range {text!r}: malformed; write LOW%:HIGH% for changes relative to the scenario's "
            "value (e.g. -20%:+20%) or LOW:HIGH for absolute values (e.g. 0.1:0.4)"
        )
    low, low_pct, high, high_pct = match.groups()
    if low_pct != high_pct:
        raise ConfigError(
            f"range {text!r}: both ends must be relative (with %) or both absolute (without)"
        )
    if not float(low) < float(high):
        raise ConfigError(f"range {text!r}: the low end must be below the high end")
    scale = 0.01 if low_pct else 1.0
    points = np.linspace(float(low), float(high), steps) * scale
    return Sweep(points=tuple(float(p) for p in points), relative=bool(low_pct))


def _get(config: Config, field: str) -> Any:
    for part in field.split("."):
        config = getattr(config, part)
    return config


def _with(config: Config, field: str, value: Any) -> Any:
    """A copy of ``config`` with the dotted ``field`` set (every level validated again)."""
    head, _, rest = field.partition(".")
    if not rest:
        return config.replace(**{head: value})
    return config.replace(**{head: _with(getattr(config, head), rest, value)})


def _bounds(scenario: Scenario, field: str) -> Any:
    """The ``bounded(...)`` limits declared on the dotted ``field`` (None when it has none)."""
    *parents, leaf = field.split(".")
    owner = _get(scenario, ".".join(parents)) if parents else scenario
    declared = {f.name: f for f in dataclasses.fields(owner)}  # type: ignore[arg-type]
    return declared[leaf].metadata.get("bounds")


Limit = tuple[str, float]  # ("<=" or "<", the limit)


def _interval(low: Limit | None, high: Limit | None, name: str, fmt: Callable[[float], str]) -> str:
    """``"0 <= value <= 5"`` from the limits at either end (``fmt`` formats the numbers)."""
    text = f"{fmt(low[1])} {low[0]} {name}" if low else name
    return f"{text} {high[0]} {fmt(high[1])}" if high else text


def _allowed(param: Parameter, bounds: Any, base: Value) -> str:
    """The allowed range of a parameter, absolute and (for a positive base) relative."""
    low: Limit | None = None
    if bounds.ge is not None or bounds.gt is not None:
        low = ("<=", bounds.ge) if bounds.ge is not None else ("<", bounds.gt)
    high: Limit | None = None
    if bounds.le is not None or bounds.lt is not None:
        high = ("<=", bounds.le) if bounds.le is not None else ("<", bounds.lt)
    unit = f" {param.unit}" if param.unit else ""
    text = _interval(low, high, "value", "{:g}".format) + unit
    base_values = np.atleast_1d(base)
    if np.all(base_values > 0):
        # A factor f = 1 + r scales every element: the smallest must clear the lower limit,
        # the largest stay under the upper one.
        rel_low = low and (low[0], 100.0 * (low[1] / base_values.min() - 1.0))
        rel_high = high and (high[0], 100.0 * (high[1] / base_values.max() - 1.0))
        relative = _interval(rel_low, rel_high, "change", "{:+.4g}%".format)
        text += f", i.e. {relative} of the base {_fmt(base)}{unit}"
    return text


def _fmt(value: Value) -> str:
    if isinstance(value, tuple):
        return "(" + ", ".join(f"{v:g}" for v in value) + ")"
    return f"{value:g}"


def _values(
    scenario: Scenario, param: Parameter, base: Value, sweep: Sweep
) -> tuple[list[Value], list[float | None]]:
    """The parameter's value and relative change at each point of the sweep, bounds checked."""
    if sweep.relative:
        if np.all(np.atleast_1d(base) == 0.0):
            raise ConfigError(
                f"parameter {param.name!r}: {param.field} = 0 in this scenario, so a relative "
                "range cannot vary it; give an absolute range LOW:HIGH"
            )
        values: list[Value] = [
            tuple(b * (1.0 + r) for b in base) if isinstance(base, tuple) else base * (1.0 + r)
            for r in sweep.points
        ]
        relative: list[float | None] = list(sweep.points)
    else:
        if isinstance(base, tuple):
            raise ConfigError(
                f"parameter {param.name!r}: {param.field} has one value per axis {_fmt(base)}, "
                "scaled by one factor; give a relative range such as -20%:+20%"
            )
        values = list(sweep.points)
        relative = [v / base - 1.0 if base != 0.0 else None for v in sweep.points]
    bounds = _bounds(scenario, param.field)
    if bounds is not None:
        for value, change in zip(values, relative):
            for number in np.atleast_1d(value):
                problem = bounds.check(float(number))
                if problem is None:
                    continue
                unit = f" {param.unit}" if param.unit else ""
                reach = f"{_fmt(value)}{unit}"
                if sweep.relative:
                    reach = f"{100.0 * change:+.4g}% of the base {_fmt(base)}{unit} = {reach}"
                raise ConfigError(
                    f"parameter {param.name!r} ({param.field}): the range reaches {reach}, but "
                    f"{param.field} {problem}; allowed: {_allowed(param, bounds, base)}"
                )
    return values, relative


def _xyz(vector: np.ndarray) -> tuple[float, float, float]:
    return (float(vector[0]), float(vector[1]), float(vector[2]))


@dataclass(frozen=True)
class CloudStats:
    """Mean and spread of one resting cloud (metres, NED)."""

    mean_position_m: tuple[float, float, float]
    std_major_m: float  # std along the major principal axis of the horizontal cloud
    std_minor_m: float  # std along the minor principal axis
    major_axis_deg: float  # the major axis, degrees clockwise from north, in [0, 180)
    std_z_m: float  # std of the resting depth
    radius_p95_m: float  # 95th percentile of the horizontal distance from the mean
    rest_counts: dict[str, int]

    @classmethod
    def of(cls, result: DriftResult) -> CloudStats:
        """The statistics of a drift result's resting positions."""
        final = result.final_m
        mean = final.mean(axis=0)
        eigenvalues, eigenvectors = np.linalg.eigh(np.cov(final[:, :2].T))
        major = eigenvectors[:, 1]  # eigh sorts ascending: the last is the major axis
        return cls(
            mean_position_m=_xyz(mean),
            std_major_m=float(np.sqrt(max(eigenvalues[1], 0.0))),
            std_minor_m=float(np.sqrt(max(eigenvalues[0], 0.0))),
            major_axis_deg=float(np.degrees(np.arctan2(major[1], major[0])) % 180.0),
            std_z_m=float(final[:, 2].std(ddof=1)),
            radius_p95_m=float(np.percentile(np.hypot(*(final[:, :2] - mean[:2]).T), 95)),
            rest_counts=result.rest_counts(),
        )

    def spread(self) -> dict[str, float]:
        """The spread figures by name (metres; the axis in degrees)."""
        return {
            "std_major_m": self.std_major_m,
            "std_minor_m": self.std_minor_m,
            "major_axis_deg": self.major_axis_deg,
            "std_z_m": self.std_z_m,
            "radius_p95_m": self.radius_p95_m,
        }


@dataclass(frozen=True)
class SensitivityStep:
    """One step of a sweep: the parameter's value and the cloud it gives."""

    relative_change: float | None  # fraction of the base value; None when the base is 0
    value: Value
    stats: CloudStats
    delta_mean_m: tuple[float, float, float]  # mean resting position minus the base's
    # Standard error of delta_mean_m from the paired per-particle differences: with common
    # random numbers it is far below the clouds' own standard error of the mean.
    delta_mean_se_m: tuple[float, float, float]


@dataclass(frozen=True, eq=False)
class SensitivityResult:
    """A sweep of one parameter: the base cloud and the cloud at every step."""

    scenario: Scenario
    parameter: Parameter
    base_value: Value
    base: CloudStats
    steps: tuple[SensitivityStep, ...]
    relative: bool  # the sweep was given as relative changes
    n_particles: int
    seed: int
    wall_s: float

    @property
    def delta_mean_m(self) -> np.ndarray:
        """(n_steps, 3) change of the mean resting position from the base, metres."""
        return np.array([s.delta_mean_m for s in self.steps])

    def slope_m_per_percent(self) -> tuple[float, float, float] | None:
        """Least-squares slope of (dx, dy, dz) against the relative change, metres per +1 %.

        One number per axis to rank the axes' sensitivity; None when the base value is 0.
        """
        if self.steps[0].relative_change is None:
            return None
        percent = 100.0 * np.array([s.relative_change for s in self.steps], dtype=float)
        delta = self.delta_mean_m
        if not np.any(percent == 0.0):  # the base is a point of the line too
            percent, delta = np.append(percent, 0.0), np.vstack([delta, np.zeros(3)])
        return _xyz(np.polyfit(percent, delta, 1)[0])

    def to_json(self) -> str:
        """The sweep as JSON text (the content of ``sensitivity.json``)."""

        def plain(value: Value) -> float | list[float]:
            return list(value) if isinstance(value, tuple) else value

        slope = self.slope_m_per_percent()
        data = {
            "scenario": self.scenario.name,
            "parameter": self.parameter.name,
            "field": self.parameter.field,
            "unit": self.parameter.unit,
            "meaning": self.parameter.meaning,
            "n_particles": self.n_particles,
            "seed": self.seed,
            "sweep": "relative" if self.relative else "absolute",
            "common_random_numbers": True,
            "frame": "local NED at the host ship: x north, y east, z down (m)",
            "base_value": plain(self.base_value),
            "relative_changes": [s.relative_change for s in self.steps],
            "values": [plain(s.value) for s in self.steps],
            "base": {
                "mean_position_m": list(self.base.mean_position_m),
                "spread": self.base.spread(),
                "rest_counts": self.base.rest_counts,
            },
            "steps": [
                {
                    "relative_change": s.relative_change,
                    "value": plain(s.value),
                    "mean_position_m": list(s.stats.mean_position_m),
                    "delta_mean_m": list(s.delta_mean_m),
                    "delta_mean_se_m": list(s.delta_mean_se_m),
                    "spread": s.stats.spread(),
                    "rest_counts": s.stats.rest_counts,
                }
                for s in self.steps
            ],
            "slope_m_per_percent": None if slope is None else dict(zip("xyz", slope)),
            "wall_s": self.wall_s,
        }
        return json.dumps(data, indent=2)

    def table(self) -> str:
        """A Markdown table of the sweep: change, value, delta of the mean and the spread."""
        unit = f" ({self.parameter.unit})" if self.parameter.unit else ""
        lines = [
            f"| change | {self.parameter.field}{unit} | dx (m) | dy (m) | dz (m) | "
            "std major (m) | std minor (m) | std z (m) | radius p95 (m) |",
            "|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
        ]
        for s in self.steps:
            change = "" if s.relative_change is None else f"{100.0 * s.relative_change:+.1f}%"
            dx, dy, dz = s.delta_mean_m
            st = s.stats
            lines.append(
                f"| {change} | {_fmt(s.value)} | {dx:+.1f} | {dy:+.1f} | {dz:+.1f} | "
                f"{st.std_major_m:.0f} | {st.std_minor_m:.0f} | {st.std_z_m:.0f} | "
                f"{st.radius_p95_m:.0f} |"
            )
        return "\n".join(lines)

    def plot(self, path: str | Path) -> Path:
        """Write the sweep's figure (PNG): delta x, y, z of the mean (as the paper's Fig 14) and
        the spread against the relative change (or the value when the base is 0)."""
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        if self.steps[0].relative_change is None:  # a base of 0: only absolute sweeps get here
            x = np.array([s.value for s in self.steps], dtype=float)
            x_label = f"{self.parameter.field} ({self.parameter.unit or '-'})"
        else:
            x = 100.0 * np.array([s.relative_change for s in self.steps], dtype=float)
            x_label = f"change of {self.parameter.field} (%), base {_fmt(self.base_value)}"
        fig, (ax_mean, ax_spread) = plt.subplots(1, 2, figsize=(11, 4.2), dpi=110)
        delta = self.delta_mean_m
        se = np.array([s.delta_mean_se_m for s in self.steps])
        for k, (axis, colour) in enumerate(
            zip(("x (north)", "y (east)", "z (down)"), ("tab:blue", "tab:orange", "tab:green"))
        ):
            ax_mean.errorbar(
                x,
                delta[:, k],
                yerr=2.0 * se[:, k],
                marker="o",
                ms=4,
                capsize=2,
                color=colour,
                label=f"Δ{axis}",
            )
        ax_mean.axhline(0.0, color="0.6", lw=0.8)
        ax_mean.set_xlabel(x_label)
        ax_mean.set_ylabel("change of the mean resting position (m)")
        ax_mean.set_title("mean position (error bars: 2 paired standard errors)", fontsize=9)
        ax_mean.legend(fontsize=8)
        for name, label in (
            ("std_major_m", "std, major axis"),
            ("std_minor_m", "std, minor axis"),
            ("std_z_m", "std, depth"),
            ("radius_p95_m", "95 % radius"),
        ):
            ax_spread.plot(
                x, [getattr(s.stats, name) for s in self.steps], marker="o", ms=4, label=label
            )
        ax_spread.set_xlabel(x_label)
        ax_spread.set_ylabel("spread of the resting cloud (m)")
        ax_spread.set_title("spread", fontsize=9)
        ax_spread.legend(fontsize=8)
        fig.suptitle(
            f"{self.scenario.name}: sensitivity to {self.parameter.name} "
            f"({self.n_particles:,} particles, seed {self.seed}, common random numbers)",
            fontsize=10,
        )
        fig.tight_layout()
        path = Path(path)
        with atomic_path(path) as tmp:
            fig.savefig(tmp)
        plt.close(fig)
        return path


def sensitivity(
    scenario: Scenario,
    parameter: str,
    values_or_relative: Sweep,
    n_particles: int,
    seed: int = 0,
) -> SensitivityResult:
    """Drift ``n_particles`` particles at the base value and at each point of the sweep.

    ``parameter`` is a name of :data:`PARAMETERS`; ``values_or_relative`` the sweep (relative
    changes or absolute values, :func:`parse_range` builds one from text). Every run uses
    ``seed`` (common random numbers). ConfigError for an unknown parameter or a value outside
    the field's range, before anything runs.
    """
    if (
        isinstance(n_particles, bool)
        or not isinstance(n_particles, (int, np.integer))
        or n_particles < 2
    ):
        raise ConfigError(f"n_particles = {n_particles!r}: must be an integer >= 2")
    param = resolve_parameter(scenario, parameter)
    base_value: Value = _get(scenario, param.field)
    values, relative = _values(scenario, param, base_value, values_or_relative)
    start = time.perf_counter()
    base_run = simulate_drift(scenario, int(n_particles), seed)
    base_stats = CloudStats.of(base_run)
    steps = []
    for value, change in zip(values, relative):
        # The base point of a sweep is the base run itself: the same seed gives the same bits.
        run = (
            base_run
            if value == base_value
            else simulate_drift(_with(scenario, param.field, value), int(n_particles), seed)
        )
        stats = CloudStats.of(run)
        paired = run.final_m - base_run.final_m
        se = paired.std(axis=0, ddof=1) / math.sqrt(n_particles)
        steps.append(
            SensitivityStep(
                relative_change=change,
                value=value,
                stats=stats,
                delta_mean_m=_xyz(paired.mean(axis=0)),
                delta_mean_se_m=_xyz(se),
            )
        )
    return SensitivityResult(
        scenario=scenario,
        parameter=param,
        base_value=base_value,
        base=base_stats,
        steps=tuple(steps),
        relative=values_or_relative.relative,
        n_particles=int(n_particles),
        seed=seed,
        wall_s=time.perf_counter() - start,
    )
