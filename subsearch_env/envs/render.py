"""``render`` and ``close`` of the envs: frames from the engine, pictures from the viewer."""

from __future__ import annotations

import warnings

import gymnasium as gym
import numpy as np

__all__ = ["Rendered"]


class Rendered:
    """Mixin for an env with ``engine``, ``render_mode``, ``render_target`` and a method
    ``_tracks_m()`` giving each device's track so far, (T, 2) metres.

    The viewer (and matplotlib) is imported on the first frame only. Headless, ``human`` mode
    warns once and shows nothing, as matplotlib's ``show`` does on a non-interactive backend.
    """

    _viewer = None
    _headless = False  # human mode found no display: render() is a no-op
    RENDER_MODES = ("human", "rgb_array")

    def _set_render_mode(self, render_mode: str | None, render_target: bool) -> None:
        if render_mode is not None and render_mode not in self.RENDER_MODES:
            from ..config import ConfigError

            raise ConfigError(
                f"render_mode = {render_mode!r}: must be one of {list(self.RENDER_MODES)}"
            )
        self.render_mode = render_mode
        self.render_target = render_target

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            gym.logger.warn("render() without a render_mode: pass render_mode='rgb_array'")
            return None
        from .viewer import Viewer

        if self.render_mode == "human" and self._headless:
            return None
        if self._viewer is None:
            self._viewer = Viewer()
        frame = self.engine.frame(0, self._tracks_m(), self.render_target)
        if self.render_mode == "rgb_array":
            return self._viewer.rgb_array(frame)
        from .viewer import NoDisplayError

        try:
            self._viewer.show(frame)
        except NoDisplayError as exc:
            self._headless = True
            warnings.warn(f"{exc}; human mode shows nothing", UserWarning, stacklevel=2)
        return None

    def close(self) -> None:
        if self._viewer is not None:
            self._viewer.close()
            self._viewer = None
