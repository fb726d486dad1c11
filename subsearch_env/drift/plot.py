"""The drift map: bathymetry in lat/lon with the resting cloud and a few trajectories."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..atomic import atomic_path
from ..ocean import build_ocean
from .montecarlo import DriftResult

__all__ = ["plot_drift"]


def plot_drift(result: DriftResult, path: str | Path, *, max_points: int = 20000) -> Path:
    """Write the drift map of ``result`` to ``path`` (PNG) and return the path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ocean = build_ocean(result.scenario)
    frame, bathymetry = ocean.frame, ocean.bathymetry
    lat, lon = frame.to_latlon(result.final_m[:, 0], result.final_m[:, 1])
    host = result.scenario.host_ship
    loss = result.scenario.loss
    loss_lat, loss_lon = frame.to_latlon(loss.last_known_north_m, loss.last_known_east_m)

    # Frame the cloud, the ship and the loss point with a margin of a few kilometres.
    margin_deg = 0.05
    lat_lo = min(lat.min(), host.lat_deg, loss_lat) - margin_deg
    lat_hi = max(lat.max(), host.lat_deg, loss_lat) + margin_deg
    lon_lo = min(lon.min(), host.lon_deg, loss_lon) - margin_deg
    lon_hi = max(lon.max(), host.lon_deg, loss_lon) + margin_deg
    rows = (bathymetry.lat_deg >= lat_lo - 0.1) & (bathymetry.lat_deg <= lat_hi + 0.1)
    cols = (bathymetry.lon_deg >= lon_lo - 0.1) & (bathymetry.lon_deg <= lon_hi + 0.1)

    fig, ax = plt.subplots(figsize=(8, 7), dpi=110)
    mesh = ax.pcolormesh(
        bathymetry.lon_deg[cols],
        bathymetry.lat_deg[rows],
        bathymetry.depth_m[np.ix_(rows, cols)],
        cmap="Blues",
        shading="gouraud",
    )
    source = Path(bathymetry.source).name if bathymetry.source else "bathymetry"
    fig.colorbar(mesh, ax=ax, label=f"seafloor depth (m), {source}")
    pick = np.random.default_rng(0).permutation(result.n_particles)[:max_points]
    ax.scatter(
        lon[pick],
        lat[pick],
        s=1,
        c="tab:orange",
        alpha=0.3,
        lw=0,
        label=f"resting positions ({result.n_particles:,} particles)",
    )
    for track in result.trajectories_m:
        track = track[np.isfinite(track[:, 0])]
        t_lat, t_lon = frame.to_latlon(track[:, 0], track[:, 1])
        ax.plot(t_lon, t_lat, color="tab:red", lw=0.8, alpha=0.8)
    ax.plot(host.lon_deg, host.lat_deg, "k^", ms=9, label="host ship")
    ax.plot(loss_lon, loss_lat, "kx", ms=9, label="last known position")
    ax.set_xlim(lon_lo, lon_hi)
    ax.set_ylim(lat_lo, lat_hi)
    ax.set_aspect(1.0 / np.cos(np.radians(host.lat_deg)))
    ax.set_xlabel("longitude (deg E)")
    ax.set_ylabel("latitude (deg N)")
    counts = ", ".join(f"{k} {v}" for k, v in result.rest_counts().items() if v)
    ax.set_title(f"{result.scenario.name}: where the submersible comes to rest\n({counts})")
    legend = ax.legend(loc="upper right", fontsize=8)
    legend.legend_handles[0].set_sizes([16])
    fig.tight_layout()
    path = Path(path)
    with atomic_path(path) as tmp:
        fig.savefig(tmp)
    plt.close(fig)
    return path
