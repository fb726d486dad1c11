"""The episode's pure, batch-first core: one compiled step for E episodes of A devices each.

``step_batch`` moves every device through its decision interval in ``sub_steps`` legs (turn
toward the commanded heading within the turn-rate limit, then a straight leg). After each
device's leg: the detection test of every target not yet found, and the Bayesian update of
its episode's shared belief for the leg's swath (``search.belief``; looks are independent, so
fusing them one after another is exact), with the same sensor model (``search.sensors``). A
particle belief takes a device's straight run of legs as one look when the run ends: the
sensor models make any cut of a path into legs give the same looks, and one look visits the
particles near the run once rather than once per leg. Then the clock, cost and the team's
reward, and each device's observation. SubSearch-v0 is E = 1, A = 1; its vector env E = N,
A = 1; the PettingZoo env A = number of devices. Episodes run in parallel threads; nothing
here exists twice. Python calls it through ``run_batch`` (``run_one`` for one episode,
without threads), which view its arrays from a table of their addresses
(:func:`buffer_table`): a call then unboxes two arguments, not 26.
"""

from __future__ import annotations

import math
import types
from collections.abc import Sequence

import numba
import numpy as np
from llvmlite import ir
from numba import types as nb_types
from numba.core import cgutils
from numba.extending import intrinsic

from ..search.belief import (
    _MAX_POD,
    CHUNK,
    cell_mass,
    update_grid_row,
    update_particle_row,
)
from ..search.sensors import SensorKernel, point_pod
from .types import KernelParams

__all__ = [
    "AGENT_COLUMNS",
    "N_FEATURES",
    "POSITION_CLIP",
    "STEP_BUFFERS",
    "buffer_table",
    "discrete_actions",
    "fill_coarse",
    "observe_rows",
    "reset_rows",
    "run_batch",
    "run_one",
    "step_batch",
    "step_one",
]

N_FEATURES = 7  # x, y (grid half-extents from its centre), sin, cos heading, speed, time left, POS
POSITION_CLIP = 20.0  # half-extents: room for the transit from the host ship
# Per-device constants, (A, 10): the kernel's view of each DeviceSpec.
AGENT_COLUMNS = (
    "speed_mps", "turn_rate_rps", "swath_width_m", "hourly_cost_usd", "ready_at_s",
    "leaves_at_s", "sensor_model", "sensor_reach_m", "sensor_pd", "sensor_hazard_m2",
)  # fmt: skip
_SPEED, _TURN, _SWATH, _COST_RATE, _READY, _LEAVES, _MODEL, _REACH, _PD, _HAZARD = range(10)
_ELAPSED, _POS, _COST, _SWEPT, _UNBILLED = range(5)
_NO_RUN, _RUN, _FIRST_RUN = range(3)  # a device's straight run not yet looked along
_ON_HEADING_RAD = 1e-12  # a heading error below this is rounding, not a turn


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
    x, y, heading = device[e, a, 0], device[e, a, 1], device[e, a, 2]
    command = math.sqrt(an * an + ae * ae)
    turn = 0.0
    if command > 1e-9:
        wanted = (math.atan2(ae, an) - heading + math.pi) % (2.0 * math.pi) - math.pi
        if abs(wanted) > _ON_HEADING_RAD:
            limit = agent[a, _TURN] * dt
            turn = min(max(wanted, -limit), limit)
    speed = min(command, 1.0) * agent[a, _SPEED]
    mean_heading = heading + 0.5 * turn
    x1 = x + speed * dt * math.cos(mean_heading)
    y1 = y + speed * dt * math.sin(mean_heading)
    device[e, a, 0], device[e, a, 1] = x1, y1
    if turn != 0.0:
        device[e, a, 2] = (heading + turn + math.pi) % (2.0 * math.pi) - math.pi
    device[e, a, 3] = speed
    return x, y, x1, y1, mean_heading


def _prefetcher(write: int):  # noqa: ANN202
    """An intrinsic (array, offset): ask the cache for the line of element ``offset`` of the
    array's data (C order), to read (``write`` 0) or to write (1)."""

    @intrinsic
    def prefetch(typingctx, array, offset):  # noqa: ANN001, ANN202 - numba's protocol
        def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
            data = context.make_array(signature.args[0])(context, builder, args[0]).data
            address = builder.bitcast(builder.gep(data, [args[1]]), cgutils.voidptr_t)
            i32 = ir.IntType(32)
            function = cgutils.get_or_insert_function(
                builder.module,
                ir.FunctionType(ir.VoidType(), [cgutils.voidptr_t, i32, i32, i32]),
                "llvm.prefetch.p0",
            )
            builder.call(function, [address, i32(write), i32(3), i32(1)])
            return context.get_dummy_value()

        return nb_types.void(array, nb_types.intp), codegen

    return prefetch


_prefetch_read, _prefetch_write = _prefetcher(0), _prefetcher(1)


@numba.njit(cache=True, inline="always")
def _prefetch_episode(
    e: int, device: np.ndarray, raster: np.ndarray, coarse: np.ndarray, obs: np.ndarray,
    particle_weights: np.ndarray, index_start: np.ndarray, p: KernelParams,
) -> None:  # fmt: skip
    """Hint the caches with what episode ``e``'s step will touch first, so that the memory
    latency of the next episode overlaps the arithmetic of this one."""
    n_x, n_y = raster.shape[1], raster.shape[2]
    for k in range(0, coarse.shape[1] * coarse.shape[2], 8):
        _prefetch_read(coarse, e * coarse.shape[1] * coarse.shape[2] + k)
    for k in range(0, obs.shape[1] * obs.shape[2], 16):
        _prefetch_write(obs, e * obs.shape[1] * obs.shape[2] + k)
    # around the first device only: a hint need not cover a fleet
    half = p.window_cells // 2
    ci = int(math.floor((device[e, 0, 0] - p.grid_x0_m) / p.cell_m))
    cj = int(math.floor((device[e, 0, 1] - p.grid_y0_m) / p.cell_m))
    j0, j1 = max(cj - half, 0), min(cj + half, n_y - 1)
    if j0 <= j1:
        for i in range(max(ci - half, 0), min(ci + half, n_x - 1) + 1):
            _prefetch_write(raster, (e * n_x + i) * n_y + j0)
            _prefetch_write(raster, (e * n_x + i) * n_y + j1)
    if p.particles:
        cells = p.index_split * p.index_split
        for i in range(max(ci - 1, 0), min(ci + 1, n_x - 1) + 1):
            for j in range(max(cj - 1, 0), min(cj + 1, n_y - 1) + 1):
                c = i * n_y + j
                for n in range(index_start[c * cells], index_start[(c + 1) * cells], 8):
                    _prefetch_write(particle_weights, e * particle_weights.shape[1] + n)


@numba.njit(cache=True, inline="always")
def _sensor(agent: np.ndarray, a: int) -> SensorKernel:
    return SensorKernel(int(agent[a, _MODEL]), agent[a, _REACH], agent[a, _PD], agent[a, _HAZARD])


@numba.njit(cache=True, inline="always")
def _look(
    e: int, x0: float, y0: float, x1: float, y1: float, first: bool, sensor: SensorKernel,
    clock: np.ndarray, grid_weights: np.ndarray, particle_weights: np.ndarray,
    mass: np.ndarray, points: np.ndarray, index_start: np.ndarray, raster: np.ndarray,
    p: KernelParams, scratch: np.ndarray, changed: np.ndarray,
) -> None:  # fmt: skip
    """Bayes' update of episode e's belief after a missed look along (x0, y0) -> (x1, y1), and
    its probability of success so far; ``changed`` (i0, i1, j0, j1) grows to the cells whose
    mass the look changed."""
    n_x, n_y = raster.shape[1], raster.shape[2]
    reach = sensor.reach_m
    # the cells within reach of the look, unclipped
    li0 = int(math.floor((min(x0, x1) - reach - p.grid_x0_m) / p.cell_m))
    li1 = int(math.floor((max(x0, x1) + reach - p.grid_x0_m) / p.cell_m))
    lj0 = int(math.floor((min(y0, y1) - reach - p.grid_y0_m) / p.cell_m))
    lj1 = int(math.floor((max(y0, y1) + reach - p.grid_y0_m) / p.cell_m))
    if li1 < 0 or li0 >= n_x or lj1 < 0 or lj0 >= n_y:
        return  # off the grid (in transit): the belief has no mass there
    if p.particles:
        looked = update_particle_row(
            particle_weights[e], mass, e, raster[e], points, index_start, p.index_split,
            p.grid_x0_m, p.grid_y0_m, p.cell_m, n_y, x0, y0, x1, y1, first, sensor, scratch,
        )  # fmt: skip
    else:
        looked = update_grid_row(
            grid_weights[e], mass, e, p.grid_x0_m, p.grid_y0_m, p.cell_m, p.subsamples, x0, y0,
            x1, y1, first, sensor,
        )  # fmt: skip
    clock[e, _POS] += (1.0 - clock[e, _POS]) * looked
    if looked > 0.0:
        changed[0], changed[1] = min(changed[0], li0), max(changed[1], li1)
        changed[2], changed[3] = min(changed[2], lj0), max(changed[3], lj1)


@numba.njit(cache=True, parallel=True)
def step_batch(
    actions: np.ndarray,  # (E, A, 2) commanded velocity, fractions of cruise speed (north, east)
    device: np.ndarray,  # (E, A, 4) x_m, y_m, heading_rad, speed_mps
    on_station: np.ndarray,  # (E, A) bool: the sensor has looked since deployment
    clock: np.ndarray,  # (E, 5) elapsed_s, pos, cost_usd, swept_m2, unbilled_s
    targets: np.ndarray,  # (E, K, 2) true resting positions
    found: np.ndarray,  # (E, K) bool
    found_at_s: np.ndarray,  # (E, K) mission clock of each find (inf until found)
    key: np.ndarray,  # (E,) uint64 per-episode key of the detection draws
    steps: np.ndarray,  # (E,) int64 decisions taken this episode
    done: np.ndarray,  # (E,) bool
    grid_weights: np.ndarray,  # (E, n_x, n_y) grid belief, or unused (E, 1, 1)
    particle_weights: np.ndarray,  # (E, N) particle belief, or unused (E, 1)
    mass: np.ndarray,  # (E,) the belief's total weight Z
    points: np.ndarray,  # (N, 2) particle positions (particle belief) or (0, 2)
    index_start: np.ndarray,  # (n_x n_y S^2 + 1,) first particle of each index cell, or (1,)
    raster: np.ndarray,  # (E, n_x, n_y) cell masses: the weights themselves for a grid belief
    coarse: np.ndarray,  # (E, C, C) unnormalised mass of each coarse block
    block_x: np.ndarray,  # (C + 1,) first fine row of each coarse block
    block_y: np.ndarray,  # (C + 1,)
    agent: np.ndarray,  # (A, 10) per-device constants, AGENT_COLUMNS
    obs: np.ndarray,  # (E, A, D) float32 out
    reward: np.ndarray,  # (E,) out: the team's
    reward_parts: np.ndarray,  # (E, 3) out: time, cost, shaping
    terminated: np.ndarray,  # (E,) out: every target found
    truncated: np.ndarray,  # (E,) out: out of time (life support, or every device spent)
    p: KernelParams,
) -> bool:
    """One decision interval of every episode, in place; False (nothing done) if an action is
    not finite. Finite actions are clipped to [-1, 1]."""
    n_episodes, n_agents = device.shape[0], device.shape[1]
    for e in range(n_episodes):
        for a in range(n_agents):
            if not (math.isfinite(actions[e, a, 0]) and math.isfinite(actions[e, a, 1])):
                return False
    n_x, n_y = raster.shape[1], raster.shape[2]
    leg_s = p.interval_s / p.sub_steps
    # workspaces, a row per episode: made once a call, not once an episode
    scratches = np.empty((n_episodes, CHUNK), dtype=np.int64)
    changes = np.empty((n_episodes, 4), dtype=np.int64)  # cells i0, i1, j0, j1 whose mass changed
    # each device's straight run not yet looked along: x0, y0, x1, y1, heading
    runs = np.empty((n_episodes, n_agents, 5))
    run_states = np.empty((n_episodes, n_agents), dtype=np.int8)
    for e in numba.prange(n_episodes):
        if e + 1 < n_episodes:
            _prefetch_episode(e + 1, device, raster, coarse, obs, particle_weights, index_start, p)
        terminated[e] = False
        truncated[e] = False
        if done[e]:
            reward[e] = 0.0  # stepped after its end: the callers refuse this
            continue
        scratch, changed, run, run_state = scratches[e], changes[e], runs[e], run_states[e]
        changed[0], changed[1], changed[2], changed[3] = n_x, -1, n_y, -1
        run_state[:] = _NO_RUN
        elapsed0, pos0, mass0 = clock[e, _ELAPSED], clock[e, _POS], mass[e]
        cost_usd = 0.0
        for leg in range(p.sub_steps):
            dt = min(leg_s, p.horizon_s - clock[e, _ELAPSED])
            now = clock[e, _ELAPSED]
            for a in range(n_agents):
                if now >= agent[a, _LEAVES]:
                    continue  # spent: back aboard, no longer paid for
                cost_usd += agent[a, _COST_RATE] * dt / 3600.0
                if now < agent[a, _READY]:
                    continue  # still launching and descending
                an = min(max(actions[e, a, 0], -1.0), 1.0)
                ae = min(max(actions[e, a, 1], -1.0), 1.0)
                x0, y0, x1, y1, heading = _leg(device, e, a, an, ae, agent, dt)
                first = not on_station[e, a]
                on_station[e, a] = True
                sensor = _sensor(agent, a)
                if not p.particles:
                    _look(e, x0, y0, x1, y1, first, sensor, clock, grid_weights,
                          particle_weights, mass, points, index_start, raster, p, scratch,
                          changed)  # fmt: skip
                elif run_state[a] != _NO_RUN and heading == run[a, 4]:
                    run[a, 2], run[a, 3] = x1, y1  # the straight run goes on
                else:
                    # A straight run's particles are looked at once, when it ends: cutting a
                    # path into legs changes no look (``sensors``), and the targets are tested
                    # leg by leg below, so nothing reads the belief in between.
                    if run_state[a] != _NO_RUN:
                        _look(e, run[a, 0], run[a, 1], run[a, 2], run[a, 3],
                              run_state[a] == _FIRST_RUN, sensor, clock, grid_weights,
                              particle_weights, mass, points, index_start, raster, p, scratch,
                              changed)  # fmt: skip
                    run[a, 0], run[a, 1], run[a, 2], run[a, 3], run[a, 4] = x0, y0, x1, y1, heading
                    run_state[a] = _FIRST_RUN if first else _RUN
                half = 0.5 * agent[a, _SWATH]
                length = device[e, a, 3] * dt  # its speed times its time: the chord
                clock[e, _SWEPT] += length * agent[a, _SWATH] + (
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
                    if _uniform(key[e], counter) < min(pod, _MAX_POD):
                        found[e, k] = True
                        found_at_s[e, k] = now + dt
            clock[e, _ELAPSED] = now + dt
            all_found = True
            for k in range(targets.shape[1]):
                all_found = all_found and found[e, k]
            if all_found:
                terminated[e] = True
                break
            spent = True
            for a in range(n_agents):
                spent = spent and clock[e, _ELAPSED] >= agent[a, _LEAVES]
            if clock[e, _ELAPSED] >= p.horizon_s or spent:
                truncated[e] = True
                break
        for a in range(n_agents):
            if run_state[a] != _NO_RUN:
                _look(e, run[a, 0], run[a, 1], run[a, 2], run[a, 3], run_state[a] == _FIRST_RUN,
                      _sensor(agent, a), clock, grid_weights, particle_weights, mass, points,
                      index_start, raster, p, scratch, changed)  # fmt: skip
        done[e] = terminated[e] or truncated[e]
        steps[e] += 1
        hours = (clock[e, _ELAPSED] - elapsed0 + clock[e, _UNBILLED]) / 3600.0
        if clock[e, _UNBILLED] > 0.0:  # the time before the first device is on station
            cost_usd += p.initial_cost_usd
            clock[e, _UNBILLED] = 0.0
        clock[e, _COST] += cost_usd
        shaping = 0.0
        if p.shaping_scale > 0.0:
            after = 0.0 if terminated[e] else p.shaping_scale * clock[e, _POS]
            shaping = p.shaping_gamma * after - p.shaping_scale * pos0
        reward_parts[e, 0] = -hours
        reward_parts[e, 1] = -p.cost_weight_per_kusd * cost_usd / 1000.0
        reward_parts[e, 2] = shaping
        reward[e] = reward_parts[e, 0] + reward_parts[e, 1] + shaping
        rescaled = mass[e] > mass0  # the belief was rescaled to sum 1: every cell changed
        if rescaled:
            changed[0], changed[1], changed[2], changed[3] = 0, n_x - 1, 0, n_y - 1
        i0, i1 = max(changed[0], 0), min(changed[1], n_x - 1)
        j0, j1 = max(changed[2], 0), min(changed[3], n_y - 1)
        belief_changed = i0 <= i1 and j0 <= j1
        if belief_changed:
            if p.particles and rescaled:  # else the updates kept the raster up to date
                _raster_particles(
                    particle_weights, index_start, p.index_split, raster, e, i0, i1, j0, j1
                )
            fill_coarse(raster, block_x, block_y, e, i0, i1, j0, j1, coarse)
        _observe_episode(e, device, clock, raster, coarse, agent, p, obs, belief_changed)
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
    agent: np.ndarray, p: KernelParams, obs: np.ndarray, map_changed: bool,
) -> None:  # fmt: skip
    """Fill obs[e] (A, D): per device its features, the coarse map, its window, teammates.

    ``map_changed`` False: the belief is as at the last fill, whose coarse maps obs[e] holds.
    """
    n_x, n_y = raster.shape[1], raster.shape[2]
    n_c, w = p.coarse_cells, p.window_cells
    n_agents = device.shape[1]
    centre_x = p.grid_x0_m + 0.5 * n_x * p.cell_m
    centre_y = p.grid_y0_m + 0.5 * n_y * p.cell_m
    top = 0.0
    for bx in range(n_c):
        for by in range(n_c):
            top = max(top, coarse[e, bx, by])
    scale = 1.0 / top if top > 0.0 else 0.0
    cell_scale = n_x * n_y / (n_c * n_c) * scale
    map_start = N_FEATURES
    window_start = map_start + n_c * n_c
    for a in range(n_agents):
        x, y = device[e, a, 0], device[e, a, 1]
        obs[e, a, 0] = min(max((x - centre_x) / p.half_extent_m, -POSITION_CLIP), POSITION_CLIP)
        obs[e, a, 1] = min(max((y - centre_y) / p.half_extent_m, -POSITION_CLIP), POSITION_CLIP)
        obs[e, a, 2] = math.sin(device[e, a, 2])
        obs[e, a, 3] = math.cos(device[e, a, 2])
        obs[e, a, 4] = device[e, a, 3] / agent[a, _SPEED]
        obs[e, a, 5] = max(0.0, 1.0 - clock[e, _ELAPSED] / min(p.horizon_s, agent[a, _LEAVES]))
        obs[e, a, 6] = clock[e, _POS]
        # the coarse map is the team's: computed once, copied to the others; kept as it was
        # while the belief is (most steps in transit)
        if map_changed and a == 0:
            k = map_start
            for bx in range(n_c):
                for by in range(n_c):
                    obs[e, 0, k] = coarse[e, bx, by] * scale
                    k += 1
        elif map_changed:
            obs[e, a, map_start:window_start] = obs[e, 0, map_start:window_start]
        # the window's cells on the grid, rows [r0, r1) and columns [c0, c1); zeros off it
        ci = int(math.floor((x - p.grid_x0_m) / p.cell_m)) - w // 2
        cj = int(math.floor((y - p.grid_y0_m) / p.cell_m)) - w // 2
        r0, r1 = min(max(-ci, 0), w), min(max(n_x - ci, 0), w)
        c0, c1 = min(max(-cj, 0), w), min(max(n_y - cj, 0), w)
        if r0 > 0 or r1 < w or c0 > 0 or c1 < w:
            obs[e, a, window_start : window_start + w * w] = 0.0
        for di in range(r0, r1):
            k = window_start + di * w
            for dj in range(c0, c1):
                obs[e, a, k + dj] = min(raster[e, ci + di, cj + dj] * cell_scale, 1.0)
        k = window_start + w * w
        for m in range(n_agents):  # teammates, in agent order, skipping itself
            if m == a:
                continue
            tx = (device[e, m, 0] - centre_x) / p.half_extent_m
            ty = (device[e, m, 1] - centre_y) / p.half_extent_m
            obs[e, a, k] = min(max(tx, -POSITION_CLIP), POSITION_CLIP)
            obs[e, a, k + 1] = min(max(ty, -POSITION_CLIP), POSITION_CLIP)
            k += 2


@numba.njit(cache=True)
def observe_rows(
    device: np.ndarray, clock: np.ndarray, raster: np.ndarray, coarse: np.ndarray,
    agent: np.ndarray, p: KernelParams, obs: np.ndarray, rows: np.ndarray,
) -> None:  # fmt: skip
    """Fill obs[e] (A, D) from scratch for each episode e of ``rows`` (after a reset).

    Maps are relative to the densest coarse block, so they lie in [0, 1] whatever the total
    mass: the coarse map is each block's mass over the largest; the window is each cell's mass
    times the cells per block over the largest block's mass, clipped at 1.
    """
    for e in rows:
        _observe_episode(e, device, clock, raster, coarse, agent, p, obs, True)


# ``step_batch``'s arrays in its argument order, (name, dtype, ndim) each. Python hands the
# step a table of their addresses and shapes rather than the arrays: on an empty kernel, the
# 25 arrays and the params cost 1,136 ns a call to unbox, the table and the params 238 ns.
STEP_BUFFERS = (
    ("actions", np.float64, 3), ("device", np.float64, 3), ("on_station", np.bool_, 2),
    ("clock", np.float64, 2), ("targets", np.float64, 3), ("found", np.bool_, 2),
    ("found_at_s", np.float64, 2), ("key", np.uint64, 1), ("steps", np.int64, 1),
    ("done", np.bool_, 1), ("grid_weights", np.float64, 3), ("particle_weights", np.float64, 2),
    ("mass", np.float64, 1), ("points", np.float64, 2), ("index_start", np.int64, 1),
    ("raster", np.float64, 3), ("coarse", np.float64, 3), ("block_x", np.int64, 1),
    ("block_y", np.int64, 1), ("agent", np.float64, 2), ("obs", np.float32, 3),
    ("reward", np.float64, 1), ("reward_parts", np.float64, 2), ("terminated", np.bool_, 1),
    ("truncated", np.bool_, 1),
)  # fmt: skip


def buffer_table(buffers: Sequence[np.ndarray]) -> np.ndarray:
    """The (25, 4) int64 table of ``buffers``' addresses and shapes (padded with 1s) that
    :func:`run_batch` and :func:`run_one` step on.

    The table does not keep the arrays alive: its owner must hold them as long as it steps.
    Each must be C-contiguous, of its STEP_BUFFERS dtype and dimensions, which the views assume.
    """
    if len(buffers) != len(STEP_BUFFERS):
        raise ValueError(f"buffers: {len(buffers)} arrays, the step takes {len(STEP_BUFFERS)}")
    table = np.ones((len(STEP_BUFFERS), 4), dtype=np.int64)
    for row, array, (name, dtype, ndim) in zip(table, buffers, STEP_BUFFERS):
        if not (
            isinstance(array, np.ndarray)
            and array.dtype == dtype
            and array.ndim == ndim
            and array.flags.c_contiguous
        ):
            raise ValueError(f"buffer {name}: must be a C-contiguous {ndim}-d {dtype.__name__}")
        row[0] = array.ctypes.data
        row[1 : 1 + ndim] = array.shape
    return table


@intrinsic
def _pointer(typingctx, address):  # noqa: ANN001, ANN202 - numba's intrinsic protocol
    """The integer ``address`` as a void pointer, for ``numba.carray``."""

    def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
        return builder.inttoptr(args[0], cgutils.voidptr_t)

    return nb_types.voidptr(address), codegen


@numba.njit(cache=True, inline="always")
def _view1(table: np.ndarray, k: int, dtype):  # noqa: ANN001, ANN202
    return numba.carray(_pointer(table[k, 0]), (table[k, 1],), dtype)


@numba.njit(cache=True, inline="always")
def _view2(table: np.ndarray, k: int, dtype):  # noqa: ANN001, ANN202
    return numba.carray(_pointer(table[k, 0]), (table[k, 1], table[k, 2]), dtype)


@numba.njit(cache=True, inline="always")
def _view3(table: np.ndarray, k: int, dtype):  # noqa: ANN001, ANN202
    return numba.carray(_pointer(table[k, 0]), (table[k, 1], table[k, 2], table[k, 3]), dtype)


@numba.njit(cache=True, inline="always")
def _step_buffers(table: np.ndarray):  # noqa: ANN202 - the STEP_BUFFERS, as views
    f8, b1, i8 = np.float64, np.bool_, np.int64
    return (
        _view3(table, 0, f8), _view3(table, 1, f8), _view2(table, 2, b1), _view2(table, 3, f8),
        _view3(table, 4, f8), _view2(table, 5, b1), _view2(table, 6, f8),
        _view1(table, 7, np.uint64), _view1(table, 8, i8), _view1(table, 9, b1),
        _view3(table, 10, f8), _view2(table, 11, f8), _view1(table, 12, f8),
        _view2(table, 13, f8), _view1(table, 14, i8), _view3(table, 15, f8),
        _view3(table, 16, f8), _view1(table, 17, i8), _view1(table, 18, i8),
        _view2(table, 19, f8), _view3(table, 20, np.float32), _view1(table, 21, f8),
        _view2(table, 22, f8), _view1(table, 23, b1), _view1(table, 24, b1),
    )  # fmt: skip


@numba.njit(cache=True)
def run_batch(table: np.ndarray, p: KernelParams) -> bool:
    """:func:`step_batch` on the arrays of ``table`` (:func:`buffer_table`)."""
    return step_batch(*_step_buffers(table), p)


@numba.njit(cache=True)
def run_one(table: np.ndarray, p: KernelParams) -> bool:
    """:func:`step_one` on the arrays of ``table``: one episode, no threads."""
    return step_one(*_step_buffers(table), p)


@numba.njit(cache=True)
def reset_rows(
    table: np.ndarray,  # the step's buffers (:func:`buffer_table`)
    p: KernelParams,
    rows: np.ndarray,  # (R,) int64 episodes to start again
    start_s: float,  # the mission clock when the first device is on station
    prior_particles: np.ndarray,  # (N,) a particle belief's prior weights, or unused (1,)
    prior_cells: np.ndarray,  # (V, n_x, n_y) each variant's prior cell masses
    prior_coarse: np.ndarray,  # (V, C, C) their coarse blocks
    variant: np.ndarray,  # (E,) int64 each episode's scenario variant
) -> None:
    """Put episodes ``rows`` back at their start and fill their observations: the devices at
    the host ship, the clock at ``start_s``, nothing found, the belief at its variant's prior.
    Their targets and detection keys are the caller's draws."""
    (_, device, on_station, clock, _, found, found_at_s, _, steps, done, _, particle_weights,
     mass, _, _, raster, coarse, _, _, agent, obs, _, _, _, _) = _step_buffers(table)  # fmt: skip
    for e in rows:
        device[e] = 0.0  # the origin of the frame
        on_station[e] = False
        clock[e] = 0.0
        clock[e, _ELAPSED] = start_s
        clock[e, _UNBILLED] = start_s  # billed with the first step
        found[e] = False
        found_at_s[e] = np.inf
        steps[e] = 0
        done[e] = False
        if p.particles:
            particle_weights[e] = prior_particles
        raster[e] = prior_cells[variant[e]]  # a grid belief's raster is its weights
        mass[e] = 1.0
        coarse[e] = prior_coarse[variant[e]]
    observe_rows(device, clock, raster, coarse, agent, p, obs, rows)
