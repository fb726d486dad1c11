"""The episode's pure, batch-first core: one compiled step for E episodes of A devices each.

``step_batch(state, params, p)`` moves every device through its decision interval in
``sub_steps`` legs (turn toward the commanded heading within the turn-rate limit, then a
straight leg). After each device's leg: the detection test of every target not yet found, and
the Bayesian update of its episode's shared belief for the leg's swath (``search.belief``;
looks are independent, so fusing them one after another is exact), with the same sensor model
(``search.sensors``). A particle belief takes a device's straight run of legs as one look when
the run ends: the sensor models make any cut of a path into legs give the same looks, and one
look visits the particles near the run once rather than once per leg. Then the clock, cost
and the team's reward, and each device's observation. Each episode reads its own scene's row
of :class:`~.types.EnvParams` (grid, cloud, devices). SubSearch-v0 is E = 1, A = 1; its
vector env E = N, A = 1; the PettingZoo env A = number of devices. Episodes run in parallel
threads; nothing here exists twice. A moving target (``KernelParams.moving``) is where its
path is at the decision's midpoint through all its legs, the belief's particles too
(``search.moving``), so a straight run is still one look; the raster follows the particles
whenever the clock enters a new slice.

Python calls it through ``run_batch`` (``run_one`` for one episode, without threads) on a
table of the arrays' addresses and shapes (:func:`buffer_table`), which compiled code views
as the :class:`~.types.EnvState` and :class:`~.types.EnvParams` again: a call then unboxes
two arguments, not thirty. The table's rows and the views follow from the declarations in
``types``.
"""

from __future__ import annotations

import math
import types

import numba
import numpy as np
from numba import types as nb_types
from numba.core import cgutils
from numba.extending import intrinsic

from ..search.moving import bin_raster, move_raster, path_point, slice_at
from ..search.sensors import point_pod
from ..search.update import CHUNK, MAX_POD, cell_mass
from .looks import look, look_run, sensor_of
from .types import (
    POSITION_CLIP,
    TRAIT_CLIP,
    Agent,
    Budget,
    Clock,
    Device,
    EnvParams,
    EnvState,
    Grid,
    KernelParams,
    Own,
    RewardPart,
    Trait,
    array_specs,
)

__all__ = [
    "buffer_table",
    "discrete_actions",
    "fill_coarse",
    "observe_rows",
    "reset_rows",
    "run_batch",
    "run_one",
    "step_batch",
    "step_one",
    "views",
]

_NO_RUN, _RUN, _FIRST_RUN = range(3)  # a device's straight run not yet looked along
_ON_HEADING_RAD = 1e-12  # a heading error below this is rounding, not a turn
_N_OWN = len(Own)
_N_TRAITS = len(Trait)


def discrete_actions() -> np.ndarray:
    """The discrete variant's 9 actions as velocity commands: N, NE, E, ..., NW, then hold."""
    angles = np.radians(np.arange(8) * 45.0)
    table = np.zeros((9, 2))
    table[:8, 0], table[:8, 1] = np.cos(angles), np.sin(angles)
    return table


@numba.njit(cache=True, inline="always")
def _uniform(key: np.uint64, counter: int) -> float:
    """A uniform draw on [0, 1) from a counter-based hash: reproducible in any thread."""
    x = key ^ np.uint64(counter) * np.uint64(0xD1B54A32D192ED03)
    x = (x ^ (x >> np.uint64(33))) * np.uint64(0xFF51AFD7ED558CCD)
    x = (x ^ (x >> np.uint64(33))) * np.uint64(0xC4CEB9FE1A85EC53)
    x = x ^ (x >> np.uint64(33))
    return float(x >> np.uint64(11)) * 2.0**-53


@numba.njit(cache=True)
def fill_coarse(
    raster: np.ndarray, block_x: np.ndarray, block_y: np.ndarray, e: int, i0: int, i1: int,
    j0: int, j1: int, coarse: np.ndarray,
) -> None:  # fmt: skip
    """Recompute the coarse blocks of episode e that hold fine cells [i0, i1] x [j0, j1]."""
    for bx in range(coarse.shape[1]):
        if block_x[bx + 1] <= i0 or block_x[bx] > i1:
            continue
        for by in range(coarse.shape[2]):
            if block_y[by + 1] <= j0 or block_y[by] > j1:
                continue
            total = 0.0
            for i in range(block_x[bx], block_x[bx + 1]):
                for j in range(block_y[by], block_y[by + 1]):
                    total += raster[e, i, j]
            coarse[e, bx, by] = total


@numba.njit(cache=True)
def _raster_particles(
    weights: np.ndarray, index_start: np.ndarray, split: int, raster: np.ndarray, e: int,
    i0: int, i1: int, j0: int, j1: int,
) -> None:  # fmt: skip
    n_y = raster.shape[2]
    for i in range(i0, i1 + 1):
        for j in range(j0, j1 + 1):
            raster[e, i, j] = cell_mass(weights, e, index_start, split, i * n_y + j)


@numba.njit(cache=True, inline="always")
def _leg(
    device: np.ndarray, e: int, a: int, an: float, ae: float, agent: np.ndarray, dt: float
) -> tuple[float, float, float, float, float]:
    """Turn toward the command within the turn-rate limit, then run straight: (x0, y0, x1, y1,
    the leg's heading).

    A turn at constant rate moves along the mean heading: the leg is the arc's chord. A heading
    already within rounding of the command is kept as it is, so that a straight run's legs
    share one heading exactly and its looks can be taken as one (``step_batch``).
    """
    x, y = device[e, a, Device.X_M], device[e, a, Device.Y_M]
    heading = device[e, a, Device.HEADING_RAD]
    command = math.sqrt(an * an + ae * ae)
    turn = 0.0
    if command > 1e-9:
        wanted = (math.atan2(ae, an) - heading + math.pi) % (2.0 * math.pi) - math.pi
        if abs(wanted) > _ON_HEADING_RAD:
            limit = agent[a, Agent.TURN_RATE_RPS] * dt
            turn = min(max(wanted, -limit), limit)
    speed = min(command, 1.0) * agent[a, Agent.SPEED_MPS]
    mean_heading = heading + 0.5 * turn
    x1 = x + speed * dt * math.cos(mean_heading)
    y1 = y + speed * dt * math.sin(mean_heading)
    device[e, a, Device.X_M], device[e, a, Device.Y_M] = x1, y1
    if turn != 0.0:
        device[e, a, Device.HEADING_RAD] = (heading + turn + math.pi) % (2.0 * math.pi) - math.pi
    device[e, a, Device.SPEED_MPS] = speed
    return x, y, x1, y1, mean_heading


@numba.njit(cache=True, parallel=True)
def step_batch(s: EnvState, q: EnvParams, p: KernelParams) -> bool:
    """One decision interval of every episode, in place; False (nothing done) if a command is
    not finite. Finite commands are clipped to [-1, 1]."""
    # Each field is taken out of its tuple, one assignment each, before the parallel loop:
    # numba's parfors lose the writes to an array reached through a tuple's attribute inside
    # ``prange``, or unpacked from a tuple of such attributes (numba 0.6x).
    commands = s.commands
    device = s.device
    on_station = s.on_station
    clock = s.clock
    targets = s.targets
    target_index = s.target_index
    found = s.found
    found_at_s = s.found_at_s
    key = s.key
    steps = s.steps
    done = s.done
    scene = s.scene
    particle_weights = s.particle_weights
    mass = s.mass
    raster = s.raster
    coarse = s.coarse
    raster_slice = s.raster_slice
    obs = s.obs
    reward = s.reward
    reward_parts = s.reward_parts
    terminated = s.terminated
    truncated = s.truncated
    grids = q.grid
    budgets = q.budget
    agents = q.agent
    points = q.points
    index_start = q.index_start
    block_x = q.block_x
    block_y = q.block_y
    path_xy = q.path_xy
    path_order = q.path_order
    path_start = q.path_start
    path_shift = q.path_shift_m
    cell_shifts = q.path_cell_shift_m
    mover_starts = q.path_mover_start
    path_movers = q.path_movers
    n_episodes, n_agents = device.shape[0], device.shape[1]
    for e in range(n_episodes):
        for a in range(n_agents):
            if not (math.isfinite(commands[e, a, 0]) and math.isfinite(commands[e, a, 1])):
                return False
    n_x, n_y = raster.shape[1], raster.shape[2]
    leg_s = p.interval_s / p.sub_steps
    # workspaces, a row per episode: made once a call, not once an episode
    scratches = np.empty((n_episodes, CHUNK), dtype=np.int64)
    changes = np.empty((n_episodes, 4), dtype=np.int64)  # cells i0, i1, j0, j1 whose mass changed
    # each device's straight run not yet looked along: x0, y0, x1, y1, heading
    runs = np.empty((n_episodes, n_agents, 5))
    run_states = np.empty((n_episodes, n_agents), dtype=np.int8)
    for episode in numba.prange(n_episodes):
        # prange counts in uint64, range (the serial twin) in int64: one type for both, so
        # that the functions called with it compile once
        e = np.int64(episode)
        terminated[e] = False
        truncated[e] = False
        if done[e]:
            reward[e] = 0.0  # stepped after its end: the callers refuse this
            continue
        sc = scene[e]
        agent, grid, horizon_s = agents[sc], grids[sc], budgets[sc, Budget.HORIZON_S]
        scene_points, scene_index = points[sc], index_start[sc]
        scene_path, scene_order, scene_start = path_xy[sc], path_order[sc], path_start[sc]
        scene_shift, slice_s = path_shift[sc], budgets[sc, Budget.SLICE_S]
        scratch, changed, run, run_state = scratches[e], changes[e], runs[e], run_states[e]
        changed[0], changed[1], changed[2], changed[3] = n_x, -1, n_y, -1
        run_state[:] = _NO_RUN
        elapsed0, pos0, mass0 = clock[e, Clock.ELAPSED_S], clock[e, Clock.POS], mass[e]
        cost_usd = 0.0
        ks, fs = 0, 0.0  # a moving target's slice at the decision's midpoint, for all its legs
        if p.moving:
            ks, fs = slice_at(elapsed0 + 0.5 * p.interval_s, slice_s, scene_path.shape[0])
            for k in range(targets.shape[1]):  # each target where its path is then
                if not found[e, k]:
                    tx, ty = path_point(scene_path, ks, fs, target_index[e, k])
                    targets[e, k, 0], targets[e, k, 1] = tx, ty
        for leg in range(p.sub_steps):
            dt = min(leg_s, horizon_s - clock[e, Clock.ELAPSED_S])
            now = clock[e, Clock.ELAPSED_S]
            for a in range(n_agents):
                if now >= agent[a, Agent.LEAVES_AT_S]:
                    continue  # spent: back aboard, no longer paid for
                cost_usd += agent[a, Agent.HOURLY_COST_USD] * dt / 3600.0
                if now < agent[a, Agent.READY_AT_S]:
                    continue  # still launching and descending
                an = min(max(commands[e, a, 0], -1.0), 1.0)
                ae = min(max(commands[e, a, 1], -1.0), 1.0)
                x0, y0, x1, y1, heading = _leg(device, e, a, an, ae, agent, dt)
                first = not on_station[e, a]
                on_station[e, a] = True
                sensor = sensor_of(agent, a)
                if not p.particles:
                    look(e, x0, y0, x1, y1, first, sensor, clock, particle_weights, mass,
                          scene_points, scene_index, raster, grid, p, scratch, changed)  # fmt: skip
                elif run_state[a] != _NO_RUN and heading == run[a, 4]:
                    run[a, 2], run[a, 3] = x1, y1  # the straight run goes on
                else:
                    # A straight run's particles are looked at once, when it ends: cutting a
                    # path into legs changes no look (``sensors``), and the targets are tested
                    # leg by leg below, so nothing reads the belief in between.
                    if run_state[a] != _NO_RUN:
                        look_run(e, run[a], run_state[a] == _FIRST_RUN, sensor, clock,
                                  particle_weights, mass, raster, grid, p, scene_points,
                                  scene_index, scratch, ks, fs, raster_slice, scene_path,
                                  scene_order, scene_start, scene_shift, cell_shifts[sc],
                                  changed)  # fmt: skip
                    run[a, 0], run[a, 1], run[a, 2], run[a, 3], run[a, 4] = x0, y0, x1, y1, heading
                    run_state[a] = _FIRST_RUN if first else _RUN
                swath_m = agent[a, Agent.SWATH_WIDTH_M]
                half = 0.5 * swath_m
                length = device[e, a, Device.SPEED_MPS] * dt  # its speed times its time: the chord
                clock[e, Clock.SWEPT_M2] += length * swath_m + (
                    math.pi * half * half if first else 0.0
                )
                dx, dy = x1 - x0, y1 - y0
                for k in range(targets.shape[1]):
                    if found[e, k]:
                        continue
                    pod = point_pod(
                        targets[e, k, 0], targets[e, k, 1], x0, y0, dx, dy, dx * dx + dy * dy,
                        sensor, first,
                    )  # fmt: skip
                    counter = ((steps[e] * p.sub_steps + leg) * n_agents + a) * 64 + k
                    if _uniform(key[e], counter) < min(pod, MAX_POD):
                        found[e, k] = True
                        found_at_s[e, k] = now + dt
            clock[e, Clock.ELAPSED_S] = now + dt
            all_found = True
            for k in range(targets.shape[1]):
                all_found = all_found and found[e, k]
            if all_found:
                terminated[e] = True
                break
            spent = True
            for a in range(n_agents):
                spent = spent and clock[e, Clock.ELAPSED_S] >= agent[a, Agent.LEAVES_AT_S]
            if clock[e, Clock.ELAPSED_S] >= horizon_s or spent:
                truncated[e] = True
                break
        for a in range(n_agents):
            if run_state[a] != _NO_RUN:
                look_run(e, run[a], run_state[a] == _FIRST_RUN, sensor_of(agent, a), clock,
                          particle_weights, mass, raster, grid, p, scene_points, scene_index,
                          scratch, ks, fs, raster_slice, scene_path, scene_order, scene_start,
                          scene_shift, cell_shifts[sc], changed)  # fmt: skip
        done[e] = terminated[e] or truncated[e]
        steps[e] += 1
        hours = (clock[e, Clock.ELAPSED_S] - elapsed0 + clock[e, Clock.UNBILLED_S]) / 3600.0
        if clock[e, Clock.UNBILLED_S] > 0.0:  # the time before the first device is on station
            cost_usd += budgets[sc, Budget.INITIAL_COST_USD]
            clock[e, Clock.UNBILLED_S] = 0.0
        clock[e, Clock.COST_USD] += cost_usd
        shaping = 0.0
        if p.shaping_scale > 0.0:
            after = 0.0 if terminated[e] else p.shaping_scale * clock[e, Clock.POS]
            shaping = p.shaping_gamma * after - p.shaping_scale * pos0
        reward_parts[e, RewardPart.TIME] = -hours
        reward_parts[e, RewardPart.COST] = -p.cost_weight_per_kusd * cost_usd / 1000.0
        reward_parts[e, RewardPart.SHAPING] = shaping
        reward[e] = reward_parts[e, RewardPart.TIME] + reward_parts[e, RewardPart.COST] + shaping
        rescaled = mass[e] > mass0  # the belief was rescaled to sum 1: every cell changed
        if p.moving:  # predict: the raster follows the particles into the clock's slice
            k_now = slice_at(clock[e, Clock.ELAPSED_S], slice_s, scene_path.shape[0])[0]
            if not rescaled and k_now == raster_slice[e] + 1:
                move_raster(particle_weights[e], path_movers[sc], mover_starts[sc],
                            raster_slice[e], raster[e], changed)  # fmt: skip
            elif rescaled or k_now != raster_slice[e]:
                bin_raster(particle_weights[e], scene_order, scene_start, k_now, raster[e])
                rescaled = True
            raster_slice[e] = k_now
        if rescaled:
            changed[0], changed[1], changed[2], changed[3] = 0, n_x - 1, 0, n_y - 1
        i0, i1 = max(changed[0], 0), min(changed[1], n_x - 1)
        j0, j1 = max(changed[2], 0), min(changed[3], n_y - 1)
        belief_changed = i0 <= i1 and j0 <= j1
        if belief_changed:
            if p.particles and rescaled and not p.moving:  # else the updates kept it up to date
                _raster_particles(
                    particle_weights, scene_index, p.index_split, raster, e, i0, i1, j0, j1
                )
            fill_coarse(raster, block_x, block_y, e, i0, i1, j0, j1, coarse)
        _observe_episode(e, device, clock, raster, coarse, agent, grid, horizon_s, p, obs,
                         belief_changed)  # fmt: skip
    return True


def _serial_twin(kernel: numba.core.registry.CPUDispatcher, name: str):  # noqa: ANN202
    """The same Python function compiled without threads, under its own name: numba names its
    cache files by qualified name, and two dispatchers of one name would load each other's."""
    func = types.FunctionType(kernel.py_func.__code__, kernel.py_func.__globals__, name)
    func.__qualname__ = name
    func.__doc__ = f"``{kernel.__name__}`` without threads: one episode pays more than it gains."
    return numba.njit(cache=True)(func)


step_one = _serial_twin(step_batch, "step_one")


@numba.njit(cache=True)
def _observe_episode(
    e: int, device: np.ndarray, clock: np.ndarray, raster: np.ndarray, coarse: np.ndarray,
    agent: np.ndarray, grid: np.ndarray, horizon_s: float, p: KernelParams, obs: np.ndarray,
    map_changed: bool,
) -> None:  # fmt: skip
    """Fill obs[e] (A, D) as :class:`~.types.ObsLayout` lays it out: per device its own
    features, the coarse map, its window, its teammates; ``agent`` and ``grid`` are the
    episode's scene's.

    ``map_changed`` False: the belief is as at the last fill, whose coarse maps obs[e] holds.
    """
    n_x, n_y = raster.shape[1], raster.shape[2]
    n_c, w = p.coarse_cells, p.window_cells
    n_agents = device.shape[1]
    gx0, gy0, cell_m = grid[Grid.ORIGIN_X_M], grid[Grid.ORIGIN_Y_M], grid[Grid.CELL_M]
    half_extent_m = grid[Grid.HALF_EXTENT_M]
    centre_x = gx0 + 0.5 * n_x * cell_m
    centre_y = gy0 + 0.5 * n_y * cell_m
    top = 0.0
    for bx in range(n_c):
        for by in range(n_c):
            top = max(top, coarse[e, bx, by])
    scale = 1.0 / top if top > 0.0 else 0.0
    cell_scale = n_x * n_y / (n_c * n_c) * scale
    map_start = _N_OWN
    window_start = map_start + n_c * n_c
    for a in range(n_agents):
        x, y = device[e, a, Device.X_M], device[e, a, Device.Y_M]
        row = obs[e, a]
        row[Own.X] = min(max((x - centre_x) / half_extent_m, -POSITION_CLIP), POSITION_CLIP)
        row[Own.Y] = min(max((y - centre_y) / half_extent_m, -POSITION_CLIP), POSITION_CLIP)
        row[Own.SIN_HEADING] = math.sin(device[e, a, Device.HEADING_RAD])
        row[Own.COS_HEADING] = math.cos(device[e, a, Device.HEADING_RAD])
        row[Own.SPEED] = device[e, a, Device.SPEED_MPS] / agent[a, Agent.SPEED_MPS]
        row[Own.TIME_LEFT] = max(
            0.0, 1.0 - clock[e, Clock.ELAPSED_S] / min(horizon_s, agent[a, Agent.LEAVES_AT_S])
        )
        row[Own.POS] = clock[e, Clock.POS]
        # the coarse map is the team's: computed once, copied to the others; kept as it was
        # while the belief is (most steps in transit)
        if map_changed and a == 0:
            k = map_start
            for bx in range(n_c):
                for by in range(n_c):
                    row[k] = coarse[e, bx, by] * scale
                    k += 1
        elif map_changed:
            row[map_start:window_start] = obs[e, 0, map_start:window_start]
        # the window's cells on the grid, rows [r0, r1) and columns [c0, c1); zeros off it
        ci = int(math.floor((x - gx0) / cell_m)) - w // 2
        cj = int(math.floor((y - gy0) / cell_m)) - w // 2
        r0, r1 = min(max(-ci, 0), w), min(max(n_x - ci, 0), w)
        c0, c1 = min(max(-cj, 0), w), min(max(n_y - cj, 0), w)
        if r0 > 0 or r1 < w or c0 > 0 or c1 < w:
            row[window_start : window_start + w * w] = 0.0
        for di in range(r0, r1):
            k = window_start + di * w
            for dj in range(c0, c1):
                row[k + dj] = min(raster[e, ci + di, cj + dj] * cell_scale, 1.0)
        k = window_start + w * w
        if p.traits:
            _observe_traits(row, k, agent, a, clock[e, Clock.ELAPSED_S], horizon_s, cell_m,
                            half_extent_m, p.interval_s)  # fmt: skip
            k += _N_TRAITS
        width = 3 if p.teammate_slots > 0 else 2  # slots add a flag: the teammate is there
        for m in range(n_agents):  # teammates, in agent order, skipping itself
            if m == a:
                continue
            tx = (device[e, m, Device.X_M] - centre_x) / half_extent_m
            ty = (device[e, m, Device.Y_M] - centre_y) / half_extent_m
            row[k] = min(max(tx, -POSITION_CLIP), POSITION_CLIP)
            row[k + 1] = min(max(ty, -POSITION_CLIP), POSITION_CLIP)
            if width == 3:
                row[k + 2] = 1.0
            k += width
        for _ in range(n_agents - 1, p.teammate_slots):  # the empty slots
            row[k : k + 3] = 0.0
            k += 3


@numba.njit(cache=True)
def _observe_traits(
    row: np.ndarray, k: int, agent: np.ndarray, a: int, elapsed_s: float, horizon_s: float,
    cell_m: float, half_extent_m: float, interval_s: float,
) -> None:  # fmt: skip
    """Device a's :class:`~.types.Trait` columns, from row[k] on."""
    speed_mps = agent[a, Agent.SPEED_MPS]
    turn_rps = agent[a, Agent.TURN_RATE_RPS]
    turn_m = speed_mps / turn_rps if turn_rps > 0.0 else TRAIT_CLIP * cell_m
    left_s = max(0.0, min(horizon_s, agent[a, Agent.LEAVES_AT_S]) - elapsed_s)
    values = (
        speed_mps * interval_s / cell_m, agent[a, Agent.SWATH_WIDTH_M] / cell_m,
        turn_m / cell_m, agent[a, Agent.SENSOR_PD], cell_m / half_extent_m,
        left_s / 43200.0, min(elapsed_s / horizon_s, 1.0),
    )  # fmt: skip
    for t in range(_N_TRAITS):
        row[k + t] = min(max(values[t], 0.0), TRAIT_CLIP)


@numba.njit(cache=True)
def observe_rows(s: EnvState, q: EnvParams, p: KernelParams, rows: np.ndarray) -> None:
    """Fill obs[e] (A, D) from scratch for each episode e of ``rows`` (after a reset).

    Maps are relative to the densest coarse block, so they lie in [0, 1] whatever the total
    mass: the coarse map is each block's mass over the largest; the window is each cell's mass
    times the cells per block over the largest block's mass, clipped at 1.
    """
    for e in rows:
        sc = s.scene[e]
        _observe_episode(e, s.device, s.clock, s.raster, s.coarse, q.agent[sc], q.grid[sc],
                         q.budget[sc, Budget.HORIZON_S], p, s.obs, True)  # fmt: skip


# --- the buffer table ----------------------------------------------------------------------

_SPECS = {**array_specs(EnvState), **array_specs(EnvParams)}


def buffer_table(state: EnvState, params: EnvParams) -> np.ndarray:
    """The (fields, 5) int64 table of the arrays' addresses and shapes (padded with 1s), in the
    order of the fields of EnvState then EnvParams, that :func:`run_batch`, :func:`run_one`
    and :func:`reset_rows` take.

    The table does not keep the arrays alive: its owner must hold them as long as it steps.
    Each must be C-contiguous, of its declared dtype and dimensions, which the views assume.
    """
    arrays = (*state, *params)
    table = np.ones((len(_SPECS), 5), dtype=np.int64)
    for row, array, (name, spec) in zip(table, arrays, _SPECS.items(), strict=True):
        if not (
            isinstance(array, np.ndarray)
            and array.dtype == spec.dtype
            and array.ndim == spec.ndim
            and array.flags.c_contiguous
        ):
            raise ValueError(
                f"buffer {name}: must be a C-contiguous {spec.ndim}-d {spec.dtype.__name__}"
            )
        row[0] = array.ctypes.data
        row[1 : 1 + spec.ndim] = array.shape
    return table


@intrinsic
def _pointer(typingctx, address):  # noqa: ANN001, ANN202 - numba's intrinsic protocol
    """The integer ``address`` as a void pointer, for ``numba.carray``."""

    def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
        return builder.inttoptr(args[0], cgutils.voidptr_t)

    return nb_types.voidptr(address), codegen


def _compile_views():  # noqa: ANN202
    """``views(table) -> (EnvState, EnvParams)`` of :func:`buffer_table`'s arrays, compiled.

    Written out from the declarations, one ``numba.carray`` per field: compiled code needs the
    dtype and number of dimensions of each view as constants. The source is attributed to this
    file, whose cache entry it shares.
    """
    fields = []
    for k, (name, spec) in enumerate(_SPECS.items()):
        shape = "".join(f"table[{k}, {1 + d}], " for d in range(spec.ndim))
        fields.append(f"{name}=carray(pointer(table[{k}, 0]), ({shape}), {spec.dtype.__name__})")
    n_state = len(EnvState._fields)
    source = (
        "def views(table):\n"
        f"    return (EnvState({', '.join(fields[:n_state])}),\n"
        f"            EnvParams({', '.join(fields[n_state:])}))\n"
    )
    namespace = {"carray": numba.carray, "pointer": _pointer, "EnvState": EnvState,
                 "EnvParams": EnvParams, **{t.__name__: t for t in
                 (np.float64, np.float32, np.int64, np.int32, np.uint64, np.bool_)}}  # fmt: skip
    exec(compile(source, __file__, "exec"), namespace)  # noqa: S102 - our own declarations
    return numba.njit(cache=True, inline="always")(namespace["views"])


views = _compile_views()


@numba.njit(cache=True)
def run_batch(table: np.ndarray, p: KernelParams) -> bool:
    """:func:`step_batch` on the arrays of ``table`` (:func:`buffer_table`)."""
    s, q = views(table)
    return step_batch(s, q, p)


@numba.njit(cache=True)
def run_one(table: np.ndarray, p: KernelParams) -> bool:
    """:func:`step_one` on the arrays of ``table``: one episode, no threads."""
    s, q = views(table)
    return step_one(s, q, p)


@numba.njit(cache=True)
def reset_rows(table: np.ndarray, p: KernelParams, rows: np.ndarray) -> None:
    """Put episodes ``rows`` back at the start of their scenes (``EnvState.scene``, set by the
    caller) and fill their observations: the devices at the host ship, the clock at the
    scene's start, nothing found, the belief at the scene's prior. Their targets and detection
    keys are the caller's draws."""
    s, q = views(table)
    for e in rows:
        sc = s.scene[e]
        s.device[e] = 0.0  # the origin of the frame
        s.on_station[e] = False
        s.clock[e] = 0.0
        s.clock[e, Clock.ELAPSED_S] = q.budget[sc, Budget.START_S]
        s.clock[e, Clock.UNBILLED_S] = q.budget[sc, Budget.START_S]  # billed with the first step
        s.found[e] = False
        s.found_at_s[e] = np.inf
        s.steps[e] = 0
        s.done[e] = False
        s.reward[e] = 0.0  # a reset's info shows no step's reward
        s.reward_parts[e] = 0.0
        if p.particles:
            s.particle_weights[e] = q.prior_particles[sc]
        if p.moving:  # the prior's cells are binned at the start's slice
            start_s = q.budget[sc, Budget.START_S]
            s.raster_slice[e] = slice_at(start_s, q.budget[sc, Budget.SLICE_S],
                                         q.path_xy.shape[1])[0]  # fmt: skip
        s.raster[e] = q.prior_cells[sc]
        s.mass[e] = 1.0
        s.coarse[e] = q.prior_coarse[sc]
    observe_rows(s, q, p, rows)
