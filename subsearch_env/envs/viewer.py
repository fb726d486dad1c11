"""Pictures of a search, kept out of the env (Jumanji style).

Matplotlib is imported inside the functions that draw, so the env imports and steps without it.
``Viewer.rgb_array`` draws on a private Agg canvas and never touches pyplot, so it needs no display
and leaves the global backend alone; only ``Viewer.show`` goes through pyplot for a window.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..atomic import atomic_path

__all__ = ["Frame", "NoDisplayError", "Viewer", "save_animation"]


class NoDisplayError(RuntimeError):
    """``Viewer.show`` found no display or no interactive matplotlib backend."""


_NO_DISPLAY = (
    "render_mode='human' needs a display and an interactive matplotlib backend; "
    "use render_mode='rgb_array' (e.g. with save_animation) to render headless"
)
# Tab10 without red, orange and brown, which vanish into the magma belief, or grey.
_DEVICE_COLOURS = ("tab:blue", "tab:green", "tab:purple", "tab:pink", "tab:olive", "tab:cyan")
_SEA_SHALLOW, _SEA_DEEP, _LAND, _NO_DATA = "#eef2f4", "#74899a", "#d4c8a8", "#f4f4f4"
_BELIEF_ALPHA_MAX = 0.85
# A submarine seen from above, nose up; rotated per frame to the heading.
_DEVICE_OUTLINE = ((0.0, 1.0), (0.45, 0.2), (0.35, -0.8), (0.0, -0.5), (-0.35, -0.8), (-0.45, 0.2))
# Fixed margins in inches, since a layout engine per frame would halve the frame rate.
_MARGINS_IN = {"left": 0.75, "right": 0.2, "bottom": 0.55, "top": 0.5}
_SUPPORTED = "'.gif' (Pillow) or a directory of PNG frames (an existing one or a path ending '/')"


@dataclass(frozen=True, eq=False)
class Frame:
    """Everything one picture needs, in the local NED frame (x metres north, y metres east)."""

    bathymetry_depth_m: np.ndarray  # (n_x, n_y) seafloor depth on a regular grid, positive down
    bathymetry_extent_m: tuple[float, float, float, float]  # (x_min, x_max, y_min, y_max), nodes
    belief: np.ndarray  # (g_x, g_y) cell probabilities (sum ~1), each device's shared belief
    belief_extent_m: tuple[float, float, float, float]  # (x_min, x_max, y_min, y_max), cell EDGES
    tracks_m: tuple[np.ndarray, ...]  # per device, (T, 2) polyline of (x, y) positions so far
    headings_rad: tuple[float, ...]  # per device, heading clockwise from north
    swath_widths_m: tuple[float, ...]  # per device, full swath width W = 2 h tan(theta)
    device_names: tuple[str, ...]
    host_ship_m: tuple[float, float] = (0.0, 0.0)
    targets_m: np.ndarray | None = None  # (k, 2) true positions, drawn ONLY if given
    found: tuple[bool, ...] = ()  # per target, found yet (empty: none found)
    title: str = ""  # e.g. "t = 3.2 h   POS = 0.41   cost = $12,300"


def _imshow_extent(extent_m: Sequence[float]) -> tuple[float, float, float, float]:
    """(x_min, x_max, y_min, y_max) in NED -> imshow's (left, right, bottom, top): east right."""
    x_min, x_max, y_min, y_max = extent_m
    return (y_min, y_max, x_min, x_max)


def _node_edges(lo: float, hi: float, n: int) -> tuple[float, float]:
    """Edges of the cells centred on ``n`` regular nodes from ``lo`` to ``hi`` (m)."""
    # A single node has no spacing; half a metre just keeps the image non-degenerate.
    half = 0.5 * (hi - lo) / (n - 1) if n > 1 else 0.5
    return lo - half, hi + half


def _check(frame: Frame) -> None:
    n = len(frame.tracks_m)
    lengths = {len(frame.headings_rad), len(frame.swath_widths_m), len(frame.device_names)}
    if lengths != {n}:
        raise ValueError(
            "Frame needs one heading, swath width and name per track: got "
            f"{n} tracks, {len(frame.headings_rad)} headings, "
            f"{len(frame.swath_widths_m)} swath widths, {len(frame.device_names)} names"
        )
    if np.ndim(frame.bathymetry_depth_m) != 2 or np.ndim(frame.belief) != 2:
        raise ValueError("Frame bathymetry_depth_m and belief must be 2-D grids")
    if frame.targets_m is not None and frame.found:
        if len(frame.found) != len(frame.targets_m):
            raise ValueError(
                f"Frame has {len(frame.targets_m)} targets but {len(frame.found)} found flags"
            )


class _Scene:
    """One axes and its artists, updated in place per frame rather than rebuilt.

    With ``blit`` the artists that change every frame are marked animated: the rest (seafloor,
    ticks, labels), about half the drawing time, is drawn once per view and pasted back.
    """

    def __init__(self, figure: Any, blit: bool) -> None:
        import matplotlib
        from matplotlib.colors import LinearSegmentedColormap
        from matplotlib.ticker import FuncFormatter

        self.figure = figure
        self.blit = blit
        self.background: Any = None  # the pixels of the static artists, when blitting
        self.background_key: tuple[Any, ...] | None = None
        w_in, h_in = figure.get_size_inches()
        m = _MARGINS_IN
        left, right = min(m["left"] / w_in, 0.4), max(1.0 - m["right"] / w_in, 0.6)
        bottom, top = min(m["bottom"] / h_in, 0.4), max(1.0 - m["top"] / h_in, 0.6)
        figure.subplots_adjust(left=left, right=right, bottom=bottom, top=top)
        # Height over width of the axes box, which the view limits are widened to fill.
        self.box_aspect = (top - bottom) * h_in / ((right - left) * w_in)
        ax = figure.add_subplot()
        self.ax = ax
        ax.set_facecolor(_NO_DATA)
        ax.set_aspect("equal", adjustable="box")
        km = FuncFormatter(lambda v, _pos: f"{v / 1000.0:g}")
        ax.xaxis.set_major_formatter(km)
        ax.yaxis.set_major_formatter(km)
        ax.set_xlabel("east (km)")
        ax.set_ylabel("north (km)")
        ax.tick_params(labelsize=8)

        sea = LinearSegmentedColormap.from_list("subsearch_sea", [_SEA_SHALLOW, _SEA_DEEP])
        # Land (depth < 0) shows in the 'under' colour; NaN depths show as no data.
        self.sea = sea.with_extremes(under=_LAND, bad=_NO_DATA)
        self.magma = matplotlib.colormaps["magma"]
        # Both images get uint8 RGBA, which Agg resamples without colour-mapping per draw.
        blank = np.zeros((1, 1, 4), dtype=np.uint8)
        self.bathymetry = ax.imshow(blank, origin="lower", interpolation="bilinear", zorder=0)
        self.depth: np.ndarray | None = None  # the depths self.bathymetry shows
        self.bathymetry_version = 0  # bumped whenever self.bathymetry changes
        self.belief = ax.imshow(blank, origin="lower", interpolation="nearest", zorder=1)
        (self.host,) = ax.plot([], [], "^", color="black", ms=9, zorder=5)
        (self.lost,) = ax.plot([], [], "*", color="red", mec="black", mew=0.6, ms=14, zorder=6)
        (self.found,) = ax.plot([], [], "*", color="lime", mec="black", mew=0.6, ms=14, zorder=6)
        self.title = ax.set_title("", fontsize=10)
        self.names: tuple[str, ...] | None = None
        self.devices: list[tuple[Any, Any, Any]] = []  # (track line, swath band, marker)
        self.key: list[Any] = []  # name labels, standing in for a legend
        for artist in (self.belief, self.host, self.lost, self.found, self.title):
            artist.set_animated(blit)

    def _rebuild_devices(self, names: tuple[str, ...]) -> None:
        from matplotlib.patches import Polygon

        for artist in [*(a for artists in self.devices for a in artists), *self.key]:
            artist.remove()
        self.devices = []
        # Plain labels, not ax.legend(), whose layout alone costs a quarter of each frame.
        self.key = [self._label(0, "\u25b2 host ship", "black")]
        for i, name in enumerate(names):
            colour = _DEVICE_COLOURS[i % len(_DEVICE_COLOURS)]
            (line,) = self.ax.plot([], [], "-", color=colour, lw=1.6, zorder=3)
            band = Polygon(np.zeros((4, 2)), closed=True, fc=colour, ec=colour, lw=0.8, zorder=2)
            band.set_facecolor((*band.get_facecolor()[:3], 0.35))
            self.ax.add_patch(band)
            (marker,) = self.ax.plot(
                [], [], ls="none", color=colour, mec="black", mew=0.7, ms=13, zorder=4
            )
            self.devices.append((line, band, marker))
            self.key.append(self._label(i + 1, f"\u2501 {name}", colour))
        for artist in [*(a for artists in self.devices for a in artists), *self.key]:
            artist.set_animated(self.blit)
        self.names = names

    def _label(self, row: int, text: str, colour: str) -> Any:
        # Rows are spaced in points so the key keeps its look at any figure size.
        return self.ax.annotate(
            text,
            (0.98, 0.98),
            xycoords="axes fraction",
            xytext=(0.0, -13.0 * row),
            textcoords="offset points",
            color=colour,
            fontsize=8,
            fontweight="bold",
            ha="right",
            va="top",
            zorder=7,
            bbox={"fc": "white", "ec": "none", "alpha": 0.7, "pad": 1.5},
        )

    def dynamic(self) -> list[Any]:
        """The animated artists in drawing (z) order."""
        bands = [band for _, band, _ in self.devices]
        lines = [line for line, _, _ in self.devices]
        markers = [marker for _, _, marker in self.devices]
        return [
            self.belief,
            *bands,
            *lines,
            *markers,
            self.host,
            self.lost,
            self.found,
            *self.key,
            self.title,
        ]

    def render(self) -> np.ndarray:
        """Draw on the Agg canvas, pasting back the static artists while the view is unchanged."""
        canvas = self.figure.canvas
        key = (self.ax.get_xlim(), self.ax.get_ylim(), self.bathymetry_version)
        if key != self.background_key:
            canvas.draw()  # skips the animated artists
            self.background, self.background_key = canvas.copy_from_bbox(self.figure.bbox), key
        else:
            canvas.restore_region(self.background)
        for artist in self.dynamic():
            self.figure.draw_artist(artist)
        # Copy: the canvas buffer is overwritten by the next frame.
        return np.array(canvas.buffer_rgba())[:, :, :3]

    def _set_bathymetry(self, depth_m: np.ndarray, extent_m: Sequence[float]) -> None:
        x_min, x_max, y_min, y_max = extent_m
        edges = (
            *_node_edges(x_min, x_max, depth_m.shape[0]),
            *_node_edges(y_min, y_max, depth_m.shape[1]),
        )
        extent = _imshow_extent(edges)
        # The seafloor rarely changes within an episode, so colour it only when it does.
        if (
            self.depth is not None
            and extent == tuple(self.bathymetry.get_extent())
            and np.array_equal(depth_m, self.depth, equal_nan=True)
        ):
            return
        self.bathymetry.set_extent(extent)
        self.bathymetry_version += 1
        finite = depth_m[np.isfinite(depth_m)]
        deepest = max(float(finite.max()), 1.0) if finite.size else 1.0
        scaled = np.ma.masked_invalid(depth_m / deepest)
        self.bathymetry.set_data(self.sea(scaled, bytes=True))
        self.depth = depth_m.copy()

    def _set_belief(self, belief: np.ndarray, extent_m: Sequence[float]) -> None:
        p = np.nan_to_num(belief, nan=0.0).clip(min=0.0)
        peak = float(p.max()) if p.size else 0.0
        share = p / peak if peak > 0.0 else p
        # Skipping magma's black end keeps the faint tails from darkening the seafloor, and
        # sqrt alpha keeps them visible beside a sharp peak.
        rgba = self.magma(0.2 + 0.8 * share, bytes=True)
        rgba[..., 3] = np.round(255.0 * _BELIEF_ALPHA_MAX * np.sqrt(share)).astype(np.uint8)
        self.belief.set_data(rgba)
        self.belief.set_extent(_imshow_extent(extent_m))

    def _set_limits(self, east_m: np.ndarray, north_m: np.ndarray) -> None:
        """View (east_m, north_m) with a margin, widened to the axes box's shape at 1 m = 1 m."""
        centre_e, centre_n = (
            0.5 * (east_m.min() + east_m.max()),
            0.5 * (north_m.min() + north_m.max()),
        )
        half_e, half_n = 0.5 * np.ptp(east_m), 0.5 * np.ptp(north_m)
        half_e = 1.05 * max(half_e, half_n / self.box_aspect, 1.0)
        half_n = half_e * self.box_aspect
        self.ax.set_xlim(centre_e - half_e, centre_e + half_e)
        self.ax.set_ylim(centre_n - half_n, centre_n + half_n)

    def update(self, frame: Frame) -> None:
        from matplotlib.markers import MarkerStyle
        from matplotlib.path import Path as MplPath
        from matplotlib.transforms import Affine2D

        _check(frame)
        self._set_bathymetry(
            np.asarray(frame.bathymetry_depth_m, dtype=float), frame.bathymetry_extent_m
        )
        self._set_belief(np.asarray(frame.belief, dtype=float), frame.belief_extent_m)

        if frame.device_names != self.names:
            self._rebuild_devices(frame.device_names)
        outline = MplPath(_DEVICE_OUTLINE, closed=True)
        east, north = [frame.belief_extent_m[2:]], [frame.belief_extent_m[:2]]
        for (line, band, marker), track, heading, width in zip(
            self.devices, frame.tracks_m, frame.headings_rad, frame.swath_widths_m
        ):
            track = np.asarray(track, dtype=float).reshape(-1, 2)
            line.set_data(track[:, 1], track[:, 0])
            east.append(track[:, 1])
            north.append(track[:, 0])
            if len(track) == 0:
                marker.set_visible(False)
                band.set_visible(False)
                continue
            here = track[-1]
            marker.set_visible(True)
            marker.set_data([here[1]], [here[0]])
            rotate = Affine2D().rotate(-float(heading))  # heading is clockwise, rotate() is not
            marker.set_marker(MarkerStyle(outline, transform=rotate))
            band.set_visible(width > 0.0)
            band.set_xy(self._swath_band(track, float(heading), float(width)))

        host_x, host_y = frame.host_ship_m
        self.host.set_data([host_y], [host_x])
        east.append([host_y])
        north.append([host_x])

        if frame.targets_m is None:
            targets, done = np.zeros((0, 2)), np.zeros(0, dtype=bool)
        else:
            targets = np.asarray(frame.targets_m, dtype=float).reshape(-1, 2)
            done = np.zeros(len(targets), dtype=bool)
            done[: len(frame.found)] = frame.found
        self.found.set_data(targets[done, 1], targets[done, 0])
        self.lost.set_data(targets[~done, 1], targets[~done, 0])

        # Targets stay out of the limits so a picture with them differs only by the stars.
        self._set_limits(np.concatenate(east), np.concatenate(north))
        self.title.set_text(frame.title)

    @staticmethod
    def _swath_band(track: np.ndarray, heading: float, width: float) -> np.ndarray:
        """Corners (east, north) in m of the band swept since the last fix, W wide across track."""
        forward = np.array([np.sin(heading), np.cos(heading)])  # (east, north) per metre
        starboard = np.array([np.cos(heading), -np.sin(heading)])
        step = track[-1] - track[-2] if len(track) > 1 else np.zeros(2)
        # A stationary device still gets a visible sliver of its swath.
        length = max(abs(float(step[1] * forward[0] + step[0] * forward[1])), 0.1 * width)
        nose = track[-1][::-1]
        tail = nose - length * forward
        half = 0.5 * width * starboard
        return np.array([tail - half, nose - half, nose + half, tail + half])


class Viewer:
    """Draws ``Frame``s, reusing one figure per output so each frame costs only a redraw."""

    def __init__(self, size_px: tuple[int, int] = (640, 640), dpi: int = 100) -> None:
        """``size_px`` is (width, height) in pixels; ``dpi`` sets the font and line scale."""
        width, height = (int(v) for v in size_px)
        if width <= 0 or height <= 0 or dpi <= 0:
            raise ValueError(f"size_px and dpi must be positive, got {size_px} and {dpi}")
        self.size_px = (width, height)
        self.dpi = int(dpi)
        self._offscreen: _Scene | None = None
        self._window: _Scene | None = None

    def _figsize_in(self) -> tuple[float, float]:
        # Agg truncates width * dpi to int, so nudge up lest 6.4 * 100 become 639 pixels.
        width, height = self.size_px
        return ((width + 1e-3) / self.dpi, (height + 1e-3) / self.dpi)

    def rgb_array(self, frame: Frame) -> np.ndarray:
        """The picture of ``frame`` as an (height, width, 3) uint8 array."""
        if self._offscreen is None:
            from matplotlib.backends.backend_agg import FigureCanvasAgg
            from matplotlib.figure import Figure

            figure = Figure(figsize=self._figsize_in(), dpi=self.dpi)
            FigureCanvasAgg(figure)
            self._offscreen = _Scene(figure, blit=True)
        self._offscreen.update(frame)
        return self._offscreen.render()

    def show(self, frame: Frame) -> None:
        """Draw ``frame`` in an interactive window; :class:`NoDisplayError` when there is no
        display."""
        import matplotlib.pyplot as plt

        if self._window is None or not plt.fignum_exists(self._window.figure.number):
            self._window = _Scene(self._open_window(), blit=False)
        self._window.update(frame)
        self._window.figure.canvas.draw_idle()
        plt.pause(0.001)

    def _open_window(self) -> Any:
        import matplotlib.pyplot as plt

        try:
            figure = plt.figure(figsize=self._figsize_in(), dpi=self.dpi)
        except (ImportError, RuntimeError) as exc:  # a GUI backend was asked for, no display
            raise NoDisplayError(_NO_DISPLAY) from exc
        # Non-interactive canvases (Agg, pdf, inline) need no GUI framework.
        if figure.canvas.required_interactive_framework is None:
            backend = plt.get_backend()
            plt.close(figure)
            raise NoDisplayError(
                f"{_NO_DISPLAY} (matplotlib backend {backend!r} is non-interactive)"
            )
        plt.ion()
        figure.canvas.manager.set_window_title("subsearch")
        return figure

    def close(self) -> None:
        """Free the figures and close the window, if any; the viewer stays usable."""
        if self._window is not None:
            import matplotlib.pyplot as plt

            plt.close(self._window.figure)
            self._window = None
        self._offscreen = None


def save_animation(frames: Sequence[np.ndarray], path: str | Path, fps: int = 10) -> Path:
    """Save RGB frames as .gif (Pillow, no system binary), or as numbered PNG frames when path is
    a directory or ends with '/'. Any other suffix (e.g. .mp4) -> ValueError naming the supported
    formats (mp4 would need ffmpeg, a system binary).

    ``frames`` are equal-shaped (H, W, 3) uint8 arrays shown at ``fps`` frames/s. PNG frames are
    written as ``frame_00000.png``, ... (overwriting, never deleting, files already there); Pillow
    merges identical consecutive GIF frames into one longer frame. Returns the file or directory.
    """
    as_dir = str(path).endswith(("/", os.sep)) or Path(path).is_dir()
    path = Path(path)
    if not as_dir and path.suffix.lower() != ".gif":
        why = " (mp4 would need ffmpeg, a system binary)" if path.suffix.lower() == ".mp4" else ""
        raise ValueError(f"cannot save an animation to {str(path)!r}{why}: use {_SUPPORTED}")
    if fps <= 0:
        raise ValueError(f"fps must be positive, got {fps}")
    images = [np.asarray(f) for f in frames]
    if not images:
        raise ValueError("save_animation needs at least one frame")
    shape = images[0].shape
    for image in images:
        if image.dtype != np.uint8 or image.ndim != 3 or image.shape[2] != 3:
            raise ValueError(f"frames must be (H, W, 3) uint8, got {image.shape} {image.dtype}")
        if image.shape != shape:
            raise ValueError(f"frames must share one shape, got {shape} and {image.shape}")

    from PIL import Image

    pictures = [Image.fromarray(image) for image in images]
    if as_dir:
        path.mkdir(parents=True, exist_ok=True)
        for i, picture in enumerate(pictures):
            with atomic_path(path / f"frame_{i:05d}.png") as tmp:
                picture.save(tmp)
        return path
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as tmp:
        pictures[0].save(
            tmp, save_all=True, append_images=pictures[1:], duration=round(1000 / fps), loop=0
        )
    return path
