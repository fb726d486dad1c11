"""Telemetry: what the submersible reports to the host ship, and how often (paper §7.2).

The submersible sends a report every ``report_interval_s``: always its position (a fix with a
horizontal error of ``position_error_m``, 1 sigma a component, e.g. from USBL acoustic
tracking, whose error is a fraction of a per cent of the slant range), and, if ``reports``
names them, its depth, heading and speed, each with its own error. The loss happens at a time
uniform between two reports, and the host ship learns of it when the next report fails to
come, so the last known position is up to one interval old. Between reports the vehicle holds
its reported course, depth and speed. A ``current`` report is the vehicle's ADCP (the paper's
"real-time current speed"): it narrows what the Monte Carlo assumes of the ocean current, whose
error then stands for how far the current over the drift may differ from the one measured.

:func:`apply_telemetry` maps the model onto a scenario's fields, and nothing else changes:

=====================  =======================================================================
telemetry              scenario field
=====================  =======================================================================
report_interval_s      ``loss.time_since_contact_s`` (the window the failure is drawn in; it
                       also counts against the crew's life support before the search starts)
position_error_m       ``uncertainty.position_std_m``
depth reported         ``loss.depth_std_m`` <- ``depth_error_m``
heading reported       ``loss.heading_std_deg`` <- ``heading_error_deg``
speed reported         ``uncertainty.cruise_speed_std_mps`` <- ``speed_error_mps``
current reported       ``uncertainty.current_speed_rel_std`` <- ``current_speed_error_rel``,
                       ``uncertainty.current_dir_std_deg`` <- ``current_dir_error_deg``
=====================  =======================================================================

A quantity not reported keeps the scenario's own spread (what the dive plan tells). A report
narrows the spread to the instrument's error, never widens it (``<-``: the smaller of the two),
so an interval equal to the scenario's window with errors equal to its spreads is the scenario
itself, field for field and bit for bit. The shipped scenarios take the planned cruise speed as
known (``cruise_speed_std_mps: 0``): a speed report narrows nothing there, only in a scenario
that gives the speed a spread. An
unknown heading (``loss.heading_deg: null``) stays unknown: the scenario does not say which
way the vehicle went, so a heading report cannot narrow it there.
"""

from __future__ import annotations

from dataclasses import dataclass

from .config import Config, ConfigError, bounded
from .scenario import MAX_DRIFT_TIME_S, Scenario

__all__ = ["REPORTS", "TelemetryConfig", "apply_telemetry", "parse_reports"]

# What a report can carry; position always (the last known position is the last report's).
REPORTS = ("position", "depth", "heading", "speed", "current")


def parse_reports(text: str) -> tuple[str, ...]:
    """``"position,depth"`` -> ``("position", "depth")``, checked as :class:`TelemetryConfig`
    checks ``reports`` (ConfigError naming the bad name and the allowed ones)."""
    names = tuple(name.strip() for name in text.split(",") if name.strip())
    _check_reports(names)
    return names


def _check_reports(names: tuple[str, ...]) -> None:
    for name in names:
        if name not in REPORTS:
            raise ConfigError(
                f"reports = {list(names)}: unknown report {name!r} (allowed: {', '.join(REPORTS)})"
            )
    if "position" not in names:
        raise ConfigError(
            f"reports = {list(names)}: must include position (the last known position is the "
            "last position report)"
        )
    if len(set(names)) != len(names):
        raise ConfigError(f"reports = {list(names)}: names must not repeat")


# (report, scenario section, its spread, the report's error): what each report narrows
_NARROWS = (
    ("depth", "loss", "depth_std_m", "depth_error_m"),
    ("heading", "loss", "heading_std_deg", "heading_error_deg"),
    ("speed", "uncertainty", "cruise_speed_std_mps", "speed_error_mps"),
    ("current", "uncertainty", "current_speed_rel_std", "current_speed_error_rel"),
    ("current", "uncertainty", "current_dir_std_deg", "current_dir_error_deg"),
)


@dataclass(frozen=True)
class TelemetryConfig(Config):
    """The submersible's reports: how often, what they carry and how precise each is.

    The default errors are typical instruments': a USBL fix at a few kilometres' slant range
    (~0.3 %), a pressure depth sensor, a fibre-optic gyro or INS heading, a DVL's speed;
    the current's are wider than an ADCP's own error, for the current changes over the drift.
    """

    report_interval_s: float = bounded(1800.0, gt=0.0, le=MAX_DRIFT_TIME_S)
    reports: tuple[str, ...] = ("position",)
    position_error_m: float = bounded(10.0, ge=0.0, le=10000.0)
    depth_error_m: float = bounded(1.0, ge=0.0, le=1000.0)
    heading_error_deg: float = bounded(1.0, ge=0.0, le=180.0)
    speed_error_mps: float = bounded(0.02, ge=0.0, le=20.0)
    current_speed_error_rel: float = bounded(0.1, ge=0.0, le=2.0)
    current_dir_error_deg: float = bounded(5.0, ge=0.0, le=180.0)

    def validate(self) -> None:
        _check_reports(self.reports)

    @property
    def label(self) -> str:
        """The reports as the study names them: ``position+depth+heading``."""
        return "+".join(self.reports)


def apply_telemetry(scenario: Scenario, telemetry: TelemetryConfig) -> Scenario:
    """``scenario`` as the telemetry leaves it known at the loss (the module's table)."""
    if "time_since_contact_s" in scenario.randomisation.fields:
        raise ConfigError(
            "randomisation.time_since_contact_s: a scenario whose window is drawn per episode "
            "has no one report interval; fix it to study telemetry"
        )
    loss, uncertainty = scenario.loss, scenario.uncertainty
    narrowed = {"loss": {}, "uncertainty": {}}
    for report, section, field, error in _NARROWS:
        if report in telemetry.reports:
            known = getattr(getattr(scenario, section), field)
            narrowed[section][field] = min(known, getattr(telemetry, error))
    loss = loss.replace(time_since_contact_s=telemetry.report_interval_s, **narrowed["loss"])
    uncertainty = uncertainty.replace(
        position_std_m=telemetry.position_error_m, **narrowed["uncertainty"]
    )
    return scenario.replace(loss=loss, uncertainty=uncertainty)
