"""Cell actions (``ppo.actions: cell``): the policy picks a cell of its own observation to head for.

The observation shows the belief twice: a w x w window of fine cells around the device and a
C x C map of coarse blocks (``subsearch_env.envs.core``). A cell action is one of those
w^2 + C^2 cells (window cells first, row-major, then the blocks); the device heads for its
centre at cruise speed for the decision interval, as with a waypoint. A categorical choice over
the cells the policy sees can be as sharp as the greedy search's argmax, where a continuous
waypoint from an MLP is a smooth function of the observation: cloning greedy into waypoints
loses it (``agents.pretrain``), into cells it does not have to.

The saved model's ``predict`` turns cells into the env's velocity commands
(:class:`CellPolicy`, which carries the grid's geometry in its ``policy_kwargs``).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from gymnasium import spaces
from stable_baselines3.common.vec_env import VecEnv

from baselines.base import SearchSetup
from subsearch_env.envs.types import Own

from .actions import CommandActions, CommandPolicy, waypoint_commands

__all__ = ["CellActions", "CellGeometry", "CellPolicy"]


@dataclass(frozen=True)
class CellGeometry:
    """Where the observation's cells lie: the belief grid, its blocks and the window (metres)."""

    origin_x_m: float
    origin_y_m: float
    cell_m: float
    centre_x_m: float  # the observation's positions are measured from here ...
    centre_y_m: float
    half_extent_m: float  # ... in this unit
    window_cells: int
    block_x: tuple[int, ...]  # first fine row of each coarse block, then n_x
    block_y: tuple[int, ...]

    @classmethod
    def of(cls, setup: SearchSetup) -> CellGeometry:
        g = setup.grid
        centre = setup.grid_centre_xy
        return cls(
            g.origin_x_m, g.origin_y_m, g.cell_m, float(centre[0]), float(centre[1]),
            setup.half_extent_m, setup.window_cells, tuple(int(b) for b in setup.block_x),
            tuple(int(b) for b in setup.block_y),
        )  # fmt: skip

    @classmethod
    def stack(cls, geometries: list[CellGeometry]) -> CellGeometry:
        """One geometry per row of a batch (every field an array over the rows), for a batch
        whose rows search different grids; they must share the window and the blocks' count."""
        shapes = {(g.window_cells, len(g.block_x), len(g.block_y)) for g in geometries}
        if len(shapes) != 1:
            raise ValueError(f"geometries: must share window and block counts, got {shapes}")
        fields = {
            name: np.array([getattr(g, name) for g in geometries])
            for name in cls.__dataclass_fields__
            if name != "window_cells"
        }
        return cls(window_cells=geometries[0].window_cells, **fields)

    @property
    def n_actions(self) -> int:
        return self.window_cells**2 + (self._blocks_x - 1) * (self._blocks_y - 1)

    @property
    def _blocks_x(self) -> int:
        return np.shape(self.block_x)[-1]

    @property
    def _blocks_y(self) -> int:
        return np.shape(self.block_y)[-1]

    def _window_corner(self, obs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The fine cell (i, j) of each device's window's first cell, as the kernel cuts it."""
        x = self.centre_x_m + self.half_extent_m * obs[:, Own.X].astype(np.float64)
        y = self.centre_y_m + self.half_extent_m * obs[:, Own.Y].astype(np.float64)
        half = self.window_cells // 2
        i = np.floor((x - self.origin_x_m) / self.cell_m).astype(np.int64) - half
        j = np.floor((y - self.origin_y_m) / self.cell_m).astype(np.int64) - half
        return i, j

    def waypoints(self, obs: np.ndarray, actions: np.ndarray) -> np.ndarray:
        """The centres (N, 2) of the chosen cells in the observation's frame."""
        actions = np.asarray(actions, dtype=np.int64).reshape(-1)
        w = self.window_cells
        n_by = self._blocks_y - 1
        i0, j0 = self._window_corner(obs)
        fine_i = i0 + actions // w + 0.5
        fine_j = j0 + actions % w + 0.5
        block = np.maximum(actions - w * w, 0)
        bx, by = block // n_by, block % n_by
        block_i = 0.5 * (_edge(self.block_x, bx) + _edge(self.block_x, bx + 1))
        block_j = 0.5 * (_edge(self.block_y, by) + _edge(self.block_y, by + 1))
        in_window = actions < w * w
        x = self.origin_x_m + self.cell_m * np.where(in_window, fine_i, block_i)
        y = self.origin_y_m + self.cell_m * np.where(in_window, fine_j, block_j)
        return np.column_stack(
            [(x - self.centre_x_m) / self.half_extent_m, (y - self.centre_y_m) / self.half_extent_m]
        )

    def action_of(self, obs: np.ndarray, aim_xy: np.ndarray) -> np.ndarray:
        """The cell action (N,) nearest to heading for ``aim_xy`` (N, 2), metres: its window
        cell if the window shows it, else its coarse block."""
        w = self.window_cells
        i = np.floor((aim_xy[:, 0] - self.origin_x_m) / self.cell_m).astype(np.int64)
        j = np.floor((aim_xy[:, 1] - self.origin_y_m) / self.cell_m).astype(np.int64)
        i0, j0 = self._window_corner(obs)
        di, dj = i - i0, j - j0
        in_window = (di >= 0) & (di < w) & (dj >= 0) & (dj < w)
        n_by = self._blocks_y - 1
        # the block holding each cell: the inner edges at or below it (clipped to the grid)
        bx = (np.atleast_2d(self.block_x)[:, 1:-1] <= i[:, None]).sum(axis=1)
        by = (np.atleast_2d(self.block_y)[:, 1:-1] <= j[:, None]).sum(axis=1)
        return np.where(in_window, di * w + dj, w * w + bx * n_by + by)


def _edge(edges: Any, k: np.ndarray) -> np.ndarray:
    """Edge k[n] of the block edges: one table for every row, or one table per row (stacked)."""
    table = np.asarray(edges)
    if table.ndim == 1:
        return table[k]
    return np.take_along_axis(table, k[:, None], axis=1)[:, 0]


class CellActions(CommandActions):
    """A SubSearch-v0 SB3 VecEnv whose actions are cells of the observation (module docstring)."""

    def __init__(self, venv: VecEnv, geometry: CellGeometry) -> None:
        super().__init__(venv, action_space=spaces.Discrete(geometry.n_actions))
        self.geometry = geometry

    def commands(self, obs: np.ndarray, actions: np.ndarray) -> np.ndarray:
        return waypoint_commands(obs, self.geometry.waypoints(obs, actions))

    def action_toward(self, obs: np.ndarray, aim_xy: np.ndarray) -> np.ndarray:
        return self.geometry.action_of(obs, aim_xy)


class CellPolicy(CommandPolicy):
    """An MLP actor-critic over cell actions whose ``predict`` returns velocity commands.

    ``cells``: the :class:`CellGeometry` as a dict (a policy keyword, so the saved model
    carries it).
    """

    def __init__(self, *args: Any, cells: dict[str, Any], **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.bind(CellGeometry(**cells))

    def bind(self, geometry: CellGeometry) -> None:
        """Read the cells on ``geometry`` from now on: that of the env the policy drives (a
        cell names a cell of the observation, which is laid out alike in every scenario)."""
        self.geometry = geometry
        self.cells = asdict(geometry)

    def _get_constructor_parameters(self) -> dict[str, Any]:
        return {**super()._get_constructor_parameters(), "cells": self.cells}

    def commands(self, obs: np.ndarray, actions: np.ndarray) -> np.ndarray:
        return waypoint_commands(obs, self.geometry.waypoints(obs, actions))
