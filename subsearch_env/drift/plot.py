"""drift.png, the search-planning map of a drift: where the submersible may lie, and how sure.

Zoomed to the cloud (its 99.5 % box, the last known position, and the host ship where it lies
near), on the seafloor depth in lat/lon: the 50, 90 and 95 % containment contours of the
resting positions (:mod:`.containment`), a sample of those positions, the drift tracks, the
last known position and the ship, the current and wind arrows, and a kilometre scale bar.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..atomic import atomic_path
from ..ocean import build_ocean
from .containment import CONTAINMENT_SHARES, ProbabilityGrid, probability_grid
from .montecarlo import DriftResult

__all__ = ["drift_figure", "drift_title", "plot_drift"]

_CONTOUR_STYLES = {0.5: ("-", "#67000d"), 0.9: ("--", "#cb181d"), 0.95: (":", "#ef3b2c")}


def drift_title(result: DriftResult) -> str:
    """The map's title: the scenario, the time of the loss if known, what the cloud is."""
    lines = [f"{result.scenario.name}: where the submersible comes to rest"]
    if result.scenario.loss.time_utc is not None:
        when = result.scenario.loss.time_utc.rstrip("Z").replace("T", " ")
        lines.append(f"last contact {when.removesuffix(':00')} UTC")
    lines.append(f"{result.n_particles:,} simulated resting positions")
    return "\n".join(lines)


def _nice_km(width_km: float) -> float:
    """A 1-2-5 length of about a fifth of ``width_km``."""
    raw = max(width_km / 5.0, 1e-3)
    decade = 10.0 ** math.floor(math.log10(raw))
    return max(f * decade for f in (1.0, 2.0, 5.0) if f * decade <= raw * (1 + 1e-12))


def _arrow(ax, bearing_deg: float, label: str, corner: tuple[float, float]) -> None:  # noqa: ANN001
    """An arrow pointing along ``bearing_deg`` (clockwise from north) in a corner of ``ax``;
    the axes keep metres equal both ways, so a display direction is a compass one."""
    length_pt = 28.0
    b = math.radians(bearing_deg)
    ax.annotate(
        "",
        xy=corner,
        xycoords="axes fraction",
        xytext=(-length_pt * math.sin(b), -length_pt * math.cos(b)),
        textcoords="offset points",
        arrowprops={"arrowstyle": "-|>", "color": "k", "lw": 1.5},
        gid=f"arrow: {label}",
    )
    ax.annotate(
        label,
        xy=corner,
        xycoords="axes fraction",
        xytext=(0.0, -length_pt - 4.0),
        textcoords="offset points",
        ha="center",
        va="top",
        fontsize=7,
        bbox={"boxstyle": "round,pad=0.2", "fc": "white", "alpha": 0.7, "lw": 0},
    )


def plot_drift(
    result: DriftResult,
    path: str | Path,
    *,
    max_points: int = 20000,
    grid: ProbabilityGrid | None = None,
) -> Path:
    """Write the drift map of ``result`` to ``path`` (PNG) and return the path.

    ``grid``: the cloud's :func:`~.containment.probability_grid` if already made.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = drift_figure(result, max_points=max_points, grid=grid)
    path = Path(path)
    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, bbox_inches="tight")
    finally:
        plt.close(fig)
    return path


def drift_figure(
    result: DriftResult, *, max_points: int = 20000, grid: ProbabilityGrid | None = None
):  # noqa: ANN201 - a matplotlib Figure
    """The drift map as a matplotlib Figure (the caller closes it)."""
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar

    scenario = result.scenario
    ocean = build_ocean(scenario)
    frame, bathymetry = ocean.frame, ocean.bathymetry
    grid = grid if grid is not None else probability_grid(result.final_m)
    lat, lon = frame.to_latlon(result.final_m[:, 0], result.final_m[:, 1])
    host, loss, sea = scenario.host_ship, scenario.loss, scenario.sea
    loss_lat, loss_lon = scenario.last_known_latlon_deg

    # The view: the cloud's central 99.5 % and the last known position, the ship if it is near.
    lat_lo, lat_hi = np.percentile(lat, [0.25, 99.75]).tolist()
    lon_lo, lon_hi = np.percentile(lon, [0.25, 99.75]).tolist()
    lat_lo, lat_hi = min(lat_lo, loss_lat), max(lat_hi, loss_lat)
    lon_lo, lon_hi = min(lon_lo, loss_lon), max(lon_hi, loss_lon)
    cos_lat = math.cos(math.radians(host.lat_deg))
    span = max(lat_hi - lat_lo, (lon_hi - lon_lo) * cos_lat, 0.005)
    ship_shown = (
        lat_lo - span <= host.lat_deg <= lat_hi + span
        and lon_lo - span / cos_lat <= host.lon_deg <= lon_hi + span / cos_lat
    )
    if ship_shown:
        lat_lo, lat_hi = min(lat_lo, host.lat_deg), max(lat_hi, host.lat_deg)
        lon_lo, lon_hi = min(lon_lo, host.lon_deg), max(lon_hi, host.lon_deg)
    margin = 0.12 * max(lat_hi - lat_lo, (lon_hi - lon_lo) * cos_lat, 0.005)
    lat_lo, lat_hi = lat_lo - margin, lat_hi + margin
    lon_lo, lon_hi = lon_lo - margin / cos_lat, lon_hi + margin / cos_lat
    rows = (bathymetry.lat_deg >= lat_lo - 0.2) & (bathymetry.lat_deg <= lat_hi + 0.2)
    cols = (bathymetry.lon_deg >= lon_lo - 0.2) & (bathymetry.lon_deg <= lon_hi + 0.2)

    fig, ax = plt.subplots(figsize=(8, 7.5), dpi=110)
    if rows.sum() >= 2 and cols.sum() >= 2:
        mesh = ax.pcolormesh(
            bathymetry.lon_deg[cols],
            bathymetry.lat_deg[rows],
            bathymetry.depth_m[np.ix_(rows, cols)],
            cmap="Blues",
            shading="gouraud",
            alpha=0.6,
        )
        source = Path(bathymetry.source).name if bathymetry.source else "bathymetry"
        fig.colorbar(mesh, ax=ax, label=f"seafloor depth (m), {source}", fraction=0.035, pad=0.02)
    pick = np.random.default_rng(0).permutation(result.n_particles)[:max_points]
    ax.scatter(lon[pick], lat[pick], s=1, c="tab:orange", alpha=0.25, lw=0, zorder=2)
    handles = [
        Line2D([], [], ls="", marker=".", color="tab:orange", label="simulated resting positions")
    ]

    # Containment contours on the grid's centres, which map to a regular lat/lon grid.
    g_lat, _ = frame.to_latlon(grid.north_centres_m, 0.0)
    _, g_lon = frame.to_latlon(0.0, grid.east_centres_m)
    shares = sorted(CONTAINMENT_SHARES, reverse=True)
    levels = [grid.level(share) for share in shares]  # rising with falling share
    contours = ax.contour(
        g_lon, g_lat, grid.density, levels=levels, colors=[_CONTOUR_STYLES[s][1] for s in shares],
        linestyles=[_CONTOUR_STYLES[s][0] for s in shares], linewidths=1.4, zorder=4,
    )  # fmt: skip
    contours.set_gid("containment")
    handles += [
        Line2D(
            [],
            [],
            color=_CONTOUR_STYLES[s][1],
            ls=_CONTOUR_STYLES[s][0],
            label=f"{s:.0%} containment",
        )
        for s in sorted(shares)
    ]

    for track in result.trajectories_m:
        track = track[np.isfinite(track[:, 0])]
        t_lat, t_lon = frame.to_latlon(track[:, 0], track[:, 1])
        ax.plot(t_lon, t_lat, color="tab:red", lw=0.7, alpha=0.7, zorder=3)
    if len(result.trajectories_m):
        handles.append(
            Line2D([], [], color="tab:red", lw=0.7,
                   label=f"drift tracks ({len(result.trajectories_m)} particles)")
        )  # fmt: skip
    (lkp,) = ax.plot(loss_lon, loss_lat, "kx", ms=10, mew=2, zorder=5)
    lkp.set_label("last known position")
    handles.append(lkp)
    if ship_shown:
        (ship,) = ax.plot(host.lon_deg, host.lat_deg, "k^", ms=9, zorder=5)
        ship.set_label("host ship")
        handles.append(ship)
    else:
        north, east = -loss.last_known_north_m, -loss.last_known_east_m
        bearing = math.degrees(math.atan2(east, north)) % 360.0
        handles.append(
            Line2D([], [], ls="", marker="^", color="k",
                   label=f"host ship: {math.hypot(north, east) / 1000:.1f} km at {bearing:.0f}°")
        )  # fmt: skip

    current, wind = sea.current, sea.wind
    _arrow(ax, current.toward_deg, f"current {current.speed_mps:.2f} m/s\ntoward "
           f"{current.toward_deg:.0f}°", (0.08, 0.86))  # fmt: skip
    _arrow(ax, (wind.from_deg + 180.0) % 360.0, f"wind {wind.speed_10m_mps:.0f} m/s\nfrom "
           f"{wind.from_deg:.0f}°", (0.22, 0.86))  # fmt: skip

    ax.set_xlim(lon_lo, lon_hi)
    ax.set_ylim(lat_lo, lat_hi)
    ax.set_aspect(1.0 / cos_lat)
    width_km = (lon_hi - lon_lo) * frame.metres_per_deg_lon / 1000.0
    bar_km = _nice_km(width_km)
    bar_text = f"{bar_km:g} km" if bar_km >= 1 else f"{bar_km * 1000:g} m"
    scale_bar = AnchoredSizeBar(
        ax.transData, bar_km * 1000.0 / frame.metres_per_deg_lon, bar_text, "lower left",
        pad=0.4, sep=4, frameon=True, size_vertical=0.0, fontproperties={"size": 8},
    )  # fmt: skip
    scale_bar.set_gid("scale bar")
    ax.add_artist(scale_bar)
    ax.set_xlabel("longitude (deg E)")
    ax.set_ylabel("latitude (deg N)")
    ax.ticklabel_format(useOffset=False)
    ax.set_title(drift_title(result), fontsize=10)
    # below the map, where it hides none of it
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=3, fontsize=7)
    fig.tight_layout()
    return fig
