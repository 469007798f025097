"""A compiled (numba) kernel for the sensing stage: is it bit for bit, and does it pay?

The measurement behind docs/benchmarks.md's section "A compiled kernel for the sensing stage
(numba), 2026-12-25".  Not part of the library: numba is not a dependency, and the kernel was
not landed (it does not reach the 1.3x of the whole step that would pay for it).

The kernel replaces the numpy passes of ``swarm_env.sensors._sense_links`` and ``_table`` (the
Kalman filters of eq. 3, the IR reading, its line of sight, the gate and its history, the fusion
of eq. 1, the masks and the stable sort of the neighbour table) with two ``@njit`` loops over
the robots, one pass per robot; it leaves to numpy what numpy computes with SIMD code whose bits
libm (which numba calls) does not reproduce: ``abs`` of the complex links, ``log10`` of the path
loss, ``exp`` of eq. 2 and ``arctan2`` (tools/numba_bit_check.py), the noise draws (the copies'
own generators) and the bearings.  numpy's complex product runs as two fused multiply-adds in its
AVX2 / AVX-512 loops; the kernel does the same (``llvm.fma``).  No fast-math.  It covers the
default sensing of ``four_nodes_10`` (noisy sensors, dense link tables, the ideal channel, one
robot type, no static occluders); other configurations take the numpy path.

    python tools/numba_sensing.py check --copies 256 --steps 30   # env hashes, and random inputs
    python tools/numba_sensing.py speed --copies 256 --turns 40   # whole step and stage, alternating turns
    python tools/numba_sensing.py compile                         # JIT time, cold and cached

``speed`` runs two vector envs in one process, the numpy path and the kernel, in alternating
turns of CPU time (as tools/ab_speed.py), and times ``sense_table`` inside them.  Needs numba
(0.68.0 measured), in a venv of its own.
"""

from __future__ import annotations

import argparse
import functools
import hashlib
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

try:
    import numba
    from numba.core import types
    from numba.extending import intrinsic
except ImportError:
    raise SystemExit("numba is not installed: this tool needs numba 0.68.0, in a venv of its own (docs/benchmarks.md, "
                     "the compiled-kernel section, says how)") from None

import swarm_env  # noqa: E402
import swarm_env.vector as vector_module  # noqa: E402
from swarm_env import sensors as S  # noqa: E402


@intrinsic
def _fma(typingctx, a, b, c):  # noqa: ARG001 (numba's intrinsic signature)
    """``a * b + c`` rounded once (llvm.fma; a hardware instruction where the CPU has one)."""
    signature = types.float64(types.float64, types.float64, types.float64)

    def codegen(context, builder, sig, args):  # noqa: ARG001
        return builder.fma(*args)

    return signature, codegen


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _np_max(a, b):
    """np.maximum of two float64 (NaN propagates)."""
    if a != a:
        return a
    return a if a >= b else b


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _sort_less(a, b):
    """numpy's float order for sorting: NaN after every number."""
    return a < b or (b != b and a == a)


@numba.njit(cache=True, nogil=True, error_model="numpy")
def kalman_links(
    path_loss_dbm, shadowing_db, fading, observed, columns, scratch_col, step, fading_db,
    estimate_dbm, variance_db2, last_step, process_var, meas_var, memory_steps,
):
    """Eq. (3) per link, as :func:`swarm_env.sensors.filtered_rssi` with ``tracked`` None.

    ``path_loss_dbm`` (rows, K + 1) is the log-distance RSSI; ``shadowing_db``, ``estimate_dbm``,
    ``variance_db2`` and ``last_step`` are the state's (rows, W) tables (the last three updated
    in place), ``step`` (rows,) each row's step count.  Returns the links' estimates and variances.
    """
    rows, width = path_loss_dbm.shape
    out_estimate = np.empty((rows, width))
    out_variance = np.empty((rows, width))
    cols = np.empty(width, dtype=np.intp)
    for r in range(rows):
        now = step[r]
        for j in range(width):  # every read of the row before its writes (the scratch column repeats)
            c = columns[r, j] if observed[r, j] else scratch_col
            cols[j] = c
            rssi = (path_loss_dbm[r, j] + shadowing_db[r, c]) + fading_db * fading[r, j]
            unseen = max(now - last_step[r, c], 0)
            steps = float(unseen)
            predicted = variance_db2[r, c] + process_var * steps
            continuing_r = meas_var * (1.0 if steps <= memory_steps else 0.0)
            gain = 1.0 - continuing_r / (predicted + continuing_r)
            prior = estimate_dbm[r, c]
            out_estimate[r, j] = prior + gain * (rssi - prior)
            out_variance[r, j] = gain * meas_var
        for j in range(width):
            c = cols[j]
            estimate_dbm[r, c] = out_estimate[r, j]
            variance_db2[r, c] = out_variance[r, j]
            last_step[r, c] = now
    return out_estimate, out_variance


@numba.njit(cache=True, nogil=True, error_model="numpy")
def ir_fuse_table(
    rssi_range, kalman_variance, dist, link, origin, valid, columns, scratch_col, step,
    ir_noise, dropout_u, outlier_u, outlier_value_u, occluders, copy_last_row, candidates,
    ir_last_m, ir_last_step, bearing_noise, params, flags, n_table,
):
    """The IR reading, its line of sight, the gate, the fusion and the neighbour table.

    As :func:`swarm_env.sensors.ir_ranges`, :func:`~swarm_env.sensors.gate_ir`,
    :func:`~swarm_env.sensors.fuse`, the masks of ``_sense_links`` and ``_table`` (rows,
    K + 1 links: K listed neighbours, then the beacon).  ``occluders`` (rows, C) lists the
    robots that may block (-1: the row's ``copy_last_row``); ``candidates`` (rows, K) the listed
    neighbours; ``ir_last_m`` / ``ir_last_step`` the state's IR history (updated in place).
    ``params`` holds, in order: radius, IR band low and high, noise fraction, dropout and
    outlier probabilities, gate sigma, history window s, closing speed m/s, dt s, the fixed
    alpha, ln(10)^2 / (10 n)^2, shadowing^2, the end margin, the shortest link^2 and gap;
    ``flags``: fold-back, occlusion, gate on, history gate, inverse-variance fusion, and whether
    numpy's complex product rounds as two fused multiply-adds (:func:`numpy_product_is_fused`).
    Returns the table's (rows, n_table + 1) link, bearing noise, fused, valid, IR entered, IR
    read, IR range, RSSI range and alpha, and its (rows, n_table) indices.
    """
    rows, width = dist.shape
    k = width - 1
    radius, low, high, noise_frac = params[0], params[1], params[2], params[3]
    dropout_p, outlier_p, sigma, history_s = params[4], params[5], params[6], params[7]
    closing, dt_s, fixed_alpha, log_scale2 = params[8], params[9], params[10], params[11]
    shadow2, end_margin, min_len2, min_gap = params[12], params[13], params[14], params[15]
    foldback, occlusion, gate, history, inverse_variance = flags[0], flags[1], flags[2], flags[3], flags[4]
    fused_product = flags[5]
    low2 = low**2
    span = high - low
    radius2 = radius * radius
    n_occ = occluders.shape[1]
    kept_width = n_table + 1
    t_link = np.empty((rows, kept_width), dtype=np.complex128)
    t_noise = np.empty((rows, kept_width))
    t_fused = np.empty((rows, kept_width))
    t_valid = np.empty((rows, kept_width), dtype=np.bool_)
    t_entered = np.empty((rows, kept_width), dtype=np.bool_)
    t_read = np.empty((rows, kept_width), dtype=np.bool_)
    t_ir = np.empty((rows, kept_width))
    t_rssi = np.empty((rows, kept_width))
    t_alpha = np.empty((rows, kept_width))
    t_index = np.empty((rows, n_table), dtype=np.intp)
    fused = np.empty(width)
    rr = np.empty(width)
    alpha_row = np.empty(width)
    ir_row = np.empty(width)
    ir_raw = np.empty(width)
    read_row = np.empty(width, dtype=np.bool_)
    entered_row = np.empty(width, dtype=np.bool_)
    cols = np.empty(width, dtype=np.intp)
    key = np.empty(k)
    order = np.empty(k, dtype=np.intp)
    for r in range(rows):
        now = step[r]
        origin_x, origin_y = origin[r].real, origin[r].imag
        for j in range(width):
            offset = 2.0 * radius if j < k else radius
            true_gap = dist[r, j] - offset
            gap = true_gap
            if foldback:
                folded = low2 / _np_max(true_gap, min_gap)
                gap = folded if true_gap < low else true_gap
            gap = gap + (noise_frac * gap) * ir_noise[r, j]
            outlier = low + span * outlier_value_u[r, j]
            if outlier_u[r, j] < outlier_p:
                gap = outlier
            ok = (dropout_u[r, j] >= dropout_p) & (gap >= low) & (gap <= high) & valid[r, j]
            if ok and occlusion and n_occ:
                d = dist[r, j]
                len2 = _np_max(d * d, min_len2)
                along_limit = (1.0 - end_margin) * len2
                across_limit = radius2 * len2
                ar, ai = link[r, j].real, -link[r, j].imag  # conj(link)
                blocked = False
                for c in range(n_occ):
                    o = occluders[r, c]
                    if o < 0:
                        o = copy_last_row[r]
                    br, bi = origin[o].real - origin_x, origin[o].imag - origin_y
                    if fused_product:  # numpy's complex product in its FMA loops
                        along = _fma(ar, br, -(ai * bi))
                        across = _fma(ar, bi, ai * br)
                    else:  # ... and in its plain one
                        along = ar * br - ai * bi
                        across = ar * bi + ai * br
                    # bitwise, not short-circuit: unpredictable branches cost more than the tests
                    blocked |= (along > 0.0) & (along < along_limit) & (across * across < across_limit)
                ok = not blocked
            ir_range = gap + offset
            spread = noise_frac * gap
            ir_var = spread * spread
            rssi = rssi_range[r, j]
            rssi_var = (rssi * rssi) * (log_scale2 * (shadow2 + kalman_variance[r, j]))
            entered = ok
            if gate:
                entered = ok & (abs(ir_range - rssi) <= sigma * np.sqrt(ir_var + rssi_var))
                if history:
                    c = columns[r, j] if ok else scratch_col
                    cols[j] = c
                    elapsed = float(now - ir_last_step[r, c]) * dt_s
                    bound = sigma * np.sqrt(2.0 * ir_var) + closing * elapsed
                    agrees = (elapsed <= history_s) & (abs(ir_range - ir_last_m[r, c]) <= bound)
                    entered = entered | (ok & agrees)
            alpha = ir_var / (ir_var + rssi_var) if inverse_variance else fixed_alpha
            if not entered:
                alpha = 1.0
            mask = 1.0 if valid[r, j] else 0.0
            fused[j] = (alpha * rssi + (1.0 - alpha) * ir_range) * mask
            rr[j] = rssi * mask
            alpha_row[j] = alpha * mask
            ir_raw[j] = ir_range
            ir_row[j] = ir_range * (1.0 if ok else 0.0)
            read_row[j] = ok
            entered_row[j] = entered
        if gate and history:  # the row's writes after all its reads
            for j in range(width):
                c = cols[j]
                ir_last_m[r, c] = ir_raw[j]  # every read reading, entered or not (unread ones: scratch)
                ir_last_step[r, c] = now
        # The table: a stable insertion sort of the valid neighbours by fused range.
        for j in range(k):
            key[j] = fused[j] if valid[r, j] else np.inf
            order[j] = j
        for j in range(1, k):
            current, index = key[j], order[j]
            i = j
            while i > 0 and _sort_less(current, key[i - 1]):
                key[i] = key[i - 1]
                order[i] = order[i - 1]
                i -= 1
            key[i] = current
            order[i] = index
        for t in range(kept_width):
            j = order[t] if t < n_table else k
            t_link[r, t] = link[r, j]
            t_noise[r, t] = bearing_noise[r, j]
            t_fused[r, t] = fused[j]
            t_valid[r, t] = valid[r, j]
            t_entered[r, t] = entered_row[j]
            t_read[r, t] = read_row[j]
            t_ir[r, t] = ir_row[j]
            t_rssi[r, t] = rr[j]
            t_alpha[r, t] = alpha_row[j]
            if t < n_table:
                t_index[r, t] = candidates[r, j] if valid[r, j] else -1
    return t_link, t_noise, t_fused, t_valid, t_entered, t_read, t_ir, t_rssi, t_alpha, t_index


@numba.njit(cache=True, error_model="numpy")
def _fused_conj_products(a, b):
    out = np.empty(a.size, dtype=np.complex128)
    for i in range(a.size):
        ar, ai, br, bi = a[i].real, -a[i].imag, b[i].real, b[i].imag
        out[i] = complex(_fma(ar, br, -(ai * bi)), _fma(ar, bi, ai * br))
    return out


@functools.lru_cache(maxsize=1)
def numpy_product_is_fused() -> bool:
    """Whether numpy's complex product ``conj(a) * b`` rounds as two fused multiply-adds on this
    CPU (its AVX2 / AVX-512 loops), as the kernel's then does; else as plain products and sums.
    Decided on 4,096 random pairs (the two roundings differ in about a quarter of them)."""
    rng = np.random.default_rng(0)
    a = rng.normal(size=4096) + 1j * rng.normal(size=4096)
    b = rng.normal(size=4096) + 1j * rng.normal(size=4096)
    expected = np.conj(a) * b
    fused = _fused_conj_products(a, b)
    if np.array_equal(fused.view(np.float64), expected.view(np.float64)):
        return True
    plain = (a.real * b.real - (-a.imag) * b.imag) + 1j * (a.real * b.imag + (-a.imag) * b.real)
    if np.array_equal(plain.view(np.float64), expected.view(np.float64)):
        return False
    raise SystemExit("numpy's complex product here is neither the fused nor the plain rounding: the kernel cannot match it")


def _kernel_supports(cfg: Any, state: Any, inputs: dict[str, object]) -> bool:
    """True where :func:`_kernel_table` computes what the numpy path does: noisy sensors, dense
    link tables, the ideal channel, no cross-talk, no static occluders and one robot type."""
    robots = inputs.get("robots")
    geometry = inputs["geometry"]
    scalar = robots is None or all(
        not isinstance(getattr(robots, name), np.ndarray)
        for name in ("radius_m", "ir_min_range_m", "ir_max_range_m", "comm_range_m", "ir_noise_frac", "beacon_rx_range_m")
    )
    return (cfg.noise and state.link_partner is None and inputs.get("radio") is None and scalar
            and cfg.ir_crosstalk_per_emitter == 0.0 and geometry._bounds.shape[1] == 0)  # type: ignore[attr-defined]


def _kernel_table(
    cfg: Any,
    state: Any,
    rngs: Sequence[np.random.Generator],
    n_neighbours: int,
    *,
    positions_m: np.ndarray,
    headings_rad: np.ndarray,
    beacon_m: np.ndarray,
    neighbour_idx: np.ndarray,
    occluder_idx: np.ndarray,
    robot_radius_m: float | None = None,
    geometry: Any,  # noqa: ARG001 (no static occluders: see _kernel_supports)
    step: int | np.ndarray,
    dt_s: float,
    radio: Any = None,  # noqa: ARG001 (the ideal channel)
    ir_emitting: np.ndarray | None = None,  # noqa: ARG001 (no cross-talk)
    robots: Any = None,
) -> tuple[Any, np.ndarray]:
    """``_table(_sense_links(...))`` of one block, through the two kernels above."""
    positions = np.ascontiguousarray(positions_m, dtype=np.float64)
    beacons = np.ascontiguousarray(beacon_m, dtype=np.float64)
    heading = np.asarray(headings_rad, dtype=np.float64)
    rows, k = np.shape(neighbour_idx)
    n = state.n_robots
    if robots is None:
        robots = S.SensingParams(robot_radius_m, cfg.ir_min_range_m, cfg.ir_max_range_m, cfg.comm_range_m)
    beacon_rx_range_m = cfg.beacon_rx_range_m if robots.beacon_rx_range_m is None else robots.beacon_rx_range_m
    links = S.sight_links(state, positions, beacons, neighbour_idx, robots.comm_range_m, beacon_rx_range_m)
    if PARTS_CPU_S:  # the links' abs alone (sight_links computes it), for the floor
        start = time.process_time()
        np.abs(links.link)
        ABS_CPU_S[0] += time.process_time() - start
    if isinstance(step, (int, np.integer)):
        step_rows = np.full(rows, step, dtype=np.int64)
    else:
        step_rows = np.repeat(np.asarray(step, dtype=np.int64), n)
    noise = S.draw_sensor_noise(rngs, n, k + 1)
    process_var, meas_var = cfg.kalman_process_var_db2, cfg.kalman_meas_var_db2
    path_loss = S.path_loss_rssi_dbm(links.dist_m, cfg.rssi_ref_dbm, cfg.rssi_path_loss_exp)
    estimate, variance = kalman_links(
        path_loss, state.shadowing_db, noise.fading, links.valid, links.columns, state._scratch_col, step_rows,
        cfg.rssi_fading_db, state.rssi_estimate_dbm, state.rssi_variance_db2, state.last_update_step,
        process_var, meas_var, S._kalman_memory_steps(process_var, meas_var),
    )
    rssi_range = S.rssi_distance_m(estimate, cfg.rssi_ref_dbm, cfg.rssi_path_loss_exp)
    noise_frac = cfg.ir_noise_frac if robots.ir_noise_frac is None else robots.ir_noise_frac
    params = np.array([
        robots.radius_m, robots.ir_min_range_m, robots.ir_max_range_m, noise_frac, cfg.ir_dropout_prob,
        cfg.ir_outlier_prob, cfg.fusion_gate_sigma, cfg.fusion_history_s, cfg.fusion_history_closing_mps, dt_s,
        cfg.fusion_alpha, (S._LN10 / (10.0 * cfg.rssi_path_loss_exp)) ** 2, cfg.rssi_shadowing_db**2, S._END_MARGIN,
        S._MIN_LINK_LEN2_M2, S.MIN_IR_GAP_M,
    ], dtype=np.float64)
    flags = (cfg.ir_foldback, cfg.ir_occlusion, bool(cfg.fusion_gate_sigma > 0),
             cfg.fusion_gate is S.FusionGate.HISTORY, cfg.fusion is S.Fusion.INVERSE_VARIANCE, numpy_product_is_fused())
    occluders = np.asarray(occluder_idx, dtype=np.intp).reshape(rows, -1)
    t_link, t_noise, fused, valid, entered, read, ir_range, rssi, alpha, index = ir_fuse_table(
        rssi_range, variance, links.dist_m, links.link, links.origin, links.valid, links.columns, state._scratch_col,
        step_rows, noise.ir, noise.dropout, noise.outlier, noise.outlier_value, occluders,
        state._copy_start[:, 0] + (n - 1), links.neighbour_idx, state.ir_last_m, state.ir_last_step, noise.bearing,
        params, flags, n_neighbours,
    )
    sensed_heading = heading + cfg.heading_noise_rad * noise.heading
    if state._has_bias:
        sensed_heading += S._copies_heading_bias_rad(state, positions)
    received = S.row_counts(links.valid)
    table = S._LinkReadings(
        S.wrap_angle(sensed_heading), heading, t_link, cfg.bearing_noise_rad * t_noise, fused, valid, entered, read,
        ir_range, rssi, alpha, np.zeros(fused.shape), (np.ones(rows, dtype=np.int64), received, received),
    )
    return table._replace(bearing=S._bearings(table), link=None, bearing_noise=None), index


ABS_CPU_S = [0.0]
KERNEL_BLOCKS = [0]
"""Blocks sensed by the kernel so far (the rest took the numpy path)."""


def sense_table_kernel(cfg: Any, state: Any, rng: Any, n_neighbours: int, **inputs: Any) -> tuple[Any, np.ndarray]:
    """``swarm_env.sensors.sense_table`` with each supported block through :func:`_kernel_table`."""
    rngs = (rng,) if isinstance(rng, np.random.Generator) else tuple(rng)
    n, n_copies = state.n_robots, state.n_copies
    per_block = max(1, S.SENSE_BLOCK_ROWS // n)
    blocks = []
    for first in range(0, n_copies, per_block):
        stop = min(n_copies, first + per_block)
        block_inputs = S._block_inputs(inputs, first, stop, n) if n_copies > per_block else dict(inputs)
        block_state = state.copies(first, stop) if n_copies > per_block else state
        if _kernel_supports(cfg, block_state, block_inputs):
            KERNEL_BLOCKS[0] += 1
            table, index = _kernel_table(cfg, block_state, rngs[first:stop], n_neighbours, **block_inputs)
        else:
            links = S._sense_links(cfg, block_state, rngs[first:stop], **block_inputs)
            table, index = S._table(links, block_inputs["neighbour_idx"], n_neighbours)
            if table.bearing is None:
                table = table._replace(bearing=S._bearings(table), link=None, bearing_noise=None)
        blocks.append((table, S._local_index(index, -first * n)))
    if len(blocks) == 1:
        return S._readings(blocks[0][0]), blocks[0][1]
    tables = [table for table, _ in blocks]
    joined = S._LinkReadings(
        **{name: None if getattr(tables[0], name) is None else np.concatenate([getattr(t, name) for t in tables])
           for name in S._LinkReadings._fields if name != "packets"},
        packets=tuple(np.concatenate([t.packets[i] for t in tables]) for i in range(3)),
    )
    return S._readings(joined), np.concatenate([index for _, index in blocks])


NUMPY_SENSE_TABLE = vector_module.sense_table
ENGINE = ["numpy"]
"""Which sense_table the vector envs of this process call (set before each env's step)."""
STAGE_CPU_S = {"numpy": 0.0, "kernel": 0.0}


def _dispatch(*args: Any, **kwargs: Any) -> Any:
    start = time.process_time()
    result = (sense_table_kernel if ENGINE[0] == "kernel" else NUMPY_SENSE_TABLE)(*args, **kwargs)
    STAGE_CPU_S[ENGINE[0]] += time.process_time() - start
    return result


def install() -> None:
    """Route the vector envs' sense_table through :func:`_dispatch` (the numpy path while ENGINE is numpy)."""
    vector_module.sense_table = _dispatch


def stepper(engine: str, copies: int, physics: str, seed: int = 0) -> Any:
    """One step of ``copies`` copies of four_nodes_10 (ended copies reset first) on ``engine``."""
    venv = swarm_env.vector_env("four_nodes_10", n_envs=copies, physics=physics)
    ENGINE[0] = engine
    venv.reset(seed=seed)
    pool = np.random.default_rng(seed).uniform(-1.0, 1.0, (8, copies, venv.n_robots, 2)).astype(np.float32)
    count = [0]

    def step() -> tuple:
        ENGINE[0] = engine
        ended = venv.ended
        if ended.any():
            venv.reset(copies=np.flatnonzero(ended))
        out = venv.step(pool[count[0] % 8])
        count[0] += 1
        return out

    return step


def _digest(parts: Any, digest: Any) -> None:
    if isinstance(parts, dict):
        for key in sorted(parts):
            digest.update(str(key).encode())
            _digest(parts[key], digest)
    elif isinstance(parts, (tuple, list)):
        for part in parts:
            _digest(part, digest)
    else:
        array = np.ascontiguousarray(parts)
        digest.update(str(array.dtype).encode() + str(array.shape).encode() + array.tobytes())


def env_hash(engine: str, copies: int, steps: int, physics: str, seed: int) -> str:
    """sha256 of the observations, rewards, terminations, truncations and infos of ``steps`` steps;
    every 7th step a random quarter of the copies is reset first (so the copies' step counts differ)."""
    venv = swarm_env.vector_env("four_nodes_10", n_envs=copies, physics=physics)
    ENGINE[0] = engine
    digest, rng = hashlib.sha256(), np.random.default_rng(seed)
    _digest(venv.reset(seed=seed), digest)
    for step in range(1, steps + 1):
        if step % 7 == 0:
            _digest(venv.reset(copies=np.flatnonzero(rng.random(copies) < 0.25)), digest)
        _digest(venv.step(rng.uniform(-1.0, 1.0, (copies, venv.n_robots, 2)).astype(np.float32)), digest)
    return digest.hexdigest()


def random_block_check(batches: int, seed: int) -> tuple[int, int]:
    """Random inputs: returns (links compared, links differing).

    Each batch takes a real block's inputs and replaces the positions (uniform, with some robots
    put exactly on or within 1e-9 m of another), the neighbour and occluder lists (random
    robots of the copy, random padding), the step counts and the state's tables (random
    filters, some never updated, random IR history), then runs the numpy path and the kernel on
    copies of the same state and compares every output and the states after, bit for bit.
    """
    captured: list[tuple] = []

    def capture(cfg: Any, state: Any, rng: Any, n_neighbours: int, **inputs: Any) -> Any:
        if not captured:
            captured.append((cfg, state, n_neighbours, inputs))
        return NUMPY_SENSE_TABLE(cfg, state, rng, n_neighbours, **inputs)

    installed, vector_module.sense_table = vector_module.sense_table, capture
    try:
        venv = swarm_env.vector_env("four_nodes_10", n_envs=128, physics="shared_force")
        venv.reset(seed=seed)
        venv.step(np.zeros((128, venv.n_robots, 2), np.float32))
    finally:
        vector_module.sense_table = installed
    cfg, state0, n_neighbours, inputs0 = captured[0]
    rng = np.random.default_rng(seed)
    n, copies = state0.n_robots, state0.n_copies
    rows = n * copies
    compared = differing = 0
    for _ in range(batches):
        inputs = dict(inputs0)
        positions = np.column_stack([rng.uniform(0.0, 3.2, rows), rng.uniform(0.0, 2.0, rows)])
        twins = rng.random(rows) < 0.03  # on top of (or a hair from) the previous robot of the copy
        twins[::n] = False
        source = np.flatnonzero(twins) - 1
        positions[twins] = positions[source] + rng.choice([0.0, 1e-9], (source.size, 1))
        inputs["positions_m"] = positions
        inputs["headings_rad"] = rng.uniform(-4.0, 4.0, rows)
        inputs["beacon_m"] = np.column_stack([rng.uniform(0.0, 3.2, rows), rng.uniform(0.0, 2.0, rows)])
        local = np.arange(rows) % n
        base = (np.arange(rows) // n * n)[:, None]
        listed = (local[:, None] + rng.integers(1, n, (rows, inputs0["neighbour_idx"].shape[1]))) % n + base
        inputs["neighbour_idx"] = np.where(rng.random(listed.shape) < 0.2, -1, listed)
        occluders = (local[:, None] + rng.integers(0, n, inputs0["occluder_idx"].shape)) % n + base
        inputs["occluder_idx"] = np.where(rng.random(occluders.shape) < 0.2, -1, occluders)
        now = int(rng.integers(1, 500))
        inputs["step"] = now if rng.random() < 0.5 else rng.integers(0, now + 1, copies)
        fresh = {
            "rssi_estimate_dbm": rng.uniform(-90.0, -40.0, state0.rssi_estimate_dbm.shape),
            "rssi_variance_db2": np.where(rng.random(state0.rssi_variance_db2.shape) < 0.2, np.inf,
                                          rng.uniform(0.01, 20.0, state0.rssi_variance_db2.shape)),
            "last_update_step": rng.integers(-5, now + 1, state0.last_update_step.shape),
            "ir_last_m": rng.uniform(0.0, 1.0, state0.ir_last_m.shape),
            "ir_last_step": rng.integers(-5, now + 1, state0.ir_last_step.shape),
        }
        results = []
        for engine in ("numpy", "kernel"):
            fields = {f: getattr(state0, f) for f in state0.__dataclass_fields__ if state0.__dataclass_fields__[f].init}
            fields.update({name: value.copy() for name, value in fresh.items()})
            run_state = S.SensorState(**fields)
            generators = [np.random.Generator(np.random.PCG64(1000 + c)) for c in range(copies)]
            function = NUMPY_SENSE_TABLE if engine == "numpy" else sense_table_kernel
            readings, index = function(cfg, run_state, generators, n_neighbours, **inputs)
            results.append((readings, index, {name: getattr(run_state, name) for name in fresh}))
        (a, a_index, a_state), (b, b_index, b_state) = results
        for name in S.Readings.__dataclass_fields__:
            x, y = np.ascontiguousarray(getattr(a, name)), np.ascontiguousarray(getattr(b, name))
            same = (x.view(np.uint8).reshape(x.shape[0], -1) == y.view(np.uint8).reshape(y.shape[0], -1)).all(axis=1)
            compared += same.size
            differing += int(np.count_nonzero(~same))
        differing += int(np.count_nonzero(a_index != b_index))
        for name in fresh:
            differing += int(np.count_nonzero(a_state[name].view(np.uint8) != b_state[name].view(np.uint8)))
    return compared, differing


def check(args: argparse.Namespace) -> None:
    for physics in args.physics:
        hashes = {engine: env_hash(engine, args.copies, args.steps, physics, args.seed) for engine in ("numpy", "kernel")}
        verdict = "identical" if hashes["numpy"] == hashes["kernel"] else "DIFFER"
        verdict += f", {KERNEL_BLOCKS[0]} blocks through the kernel"
        KERNEL_BLOCKS[0] = 0
        print(f"{args.copies} copies, {physics}, {args.steps} steps, seed {args.seed}: {verdict} "
              f"(numpy {hashes['numpy'][:16]}, kernel {hashes['kernel'][:16]})")
    compared, differing = random_block_check(args.batches, args.seed)
    robots = args.batches * 1280
    print(f"random inputs: {args.batches} batches of 1,280 robots ({robots:,} robots, {robots * 10:,} sensed links; "
          f"{compared:,} (robot, field) rows of the readings compared): {differing} differ "
          f"(readings, table indices or state entries)")


PARTS_CPU_S: dict[str, float] = {}
"""CPU time of the kernel path's parts (wrapped in ``speed``), s."""
FLOOR_PARTS = ("draw_sensor_noise", "_bearings", "wrap_angle", "path_loss_rssi_dbm", "rssi_distance_m", "abs")


def _timed(name: str, function: Any) -> Any:
    def timed(*args: Any, **kwargs: Any) -> Any:
        if ENGINE[0] != "kernel":
            return function(*args, **kwargs)
        start = time.process_time()
        result = function(*args, **kwargs)
        PARTS_CPU_S[name] = PARTS_CPU_S.get(name, 0.0) + time.process_time() - start
        return result
    return timed


def _wrap_parts() -> None:
    """Time the kernel path's parts: the kernels, and what stays in numpy (the floor).  The
    wrappers pass the numpy path's calls through untimed (a call's overhead each)."""
    for name in ("draw_sensor_noise", "_bearings", "path_loss_rssi_dbm", "rssi_distance_m", "sight_links"):
        setattr(S, name, _timed(name, getattr(S, name)))
    wrap, heading_wrap = S.wrap_angle, _timed("wrap_angle", S.wrap_angle)
    # "wrap_angle" is the heading's wrap alone: the bearings' (2-D) is part of _bearings
    S.wrap_angle = lambda angle: heading_wrap(angle) if angle.ndim == 1 else wrap(angle)
    globals()["kalman_links"] = _timed("kalman_links (kernel)", kalman_links)
    globals()["ir_fuse_table"] = _timed("ir_fuse_table (kernel)", ir_fuse_table)


def speed(args: argparse.Namespace) -> None:
    steppers = {engine: stepper(engine, args.copies, args.physics) for engine in ("numpy", "kernel")}
    for step in steppers.values():
        for _ in range(3):
            step()
    for key in STAGE_CPU_S:
        STAGE_CPU_S[key] = 0.0
    if args.parts:
        _wrap_parts()
    times: dict[str, list[float]] = {name: [] for name in steppers}
    stage_times: dict[str, list[float]] = {name: [] for name in steppers}
    for turn in range(args.turns):
        for name in (list(steppers) if turn % 2 == 0 else list(reversed(steppers))):
            stage_before = STAGE_CPU_S[name]
            start = time.process_time()
            for _ in range(args.steps):
                steppers[name]()
            times[name].append((time.process_time() - start) / args.steps)
            stage_times[name].append((STAGE_CPU_S[name] - stage_before) / args.steps)
    ratios = [k / n for k, n in zip(times["kernel"], times["numpy"])]
    low, _, high = statistics.quantiles(ratios, n=4)
    stage_ratios = [k / n for k, n in zip(stage_times["kernel"], stage_times["numpy"])]
    stage_low, _, stage_high = statistics.quantiles(stage_ratios, n=4)
    copy_steps = args.turns * args.steps * args.copies
    # medians over the turns, us per copy-step (a burst of load in one turn does not carry)
    stage = {name: statistics.median(values) / args.copies * 1e6 for name, values in stage_times.items()}
    print(f"{args.copies} copies, {args.physics}: kernel / numpy CPU time per step, median {statistics.median(ratios):.3f} "
          f"[quartiles {low:.3f}, {high:.3f}] over {args.turns} turns of {args.steps} steps "
          f"(whole step {1 / statistics.median(ratios):.2f}x faster); best us per step: "
          f"numpy {min(times['numpy']) * 1e6:,.0f}, kernel {min(times['kernel']) * 1e6:,.0f}")
    print(f"sense_table, us per copy-step (CPU, median turn): numpy {stage['numpy']:.1f}, kernel {stage['kernel']:.1f}; "
          f"kernel / numpy median {statistics.median(stage_ratios):.3f} [quartiles {stage_low:.3f}, {stage_high:.3f}]")
    if args.parts:
        parts = {name: value / copy_steps * 1e6 for name, value in PARTS_CPU_S.items()}
        print("kernel path's parts, us per copy-step: " + ", ".join(f"{k} {v:.2f}" for k, v in parts.items()))
        # what numpy must keep: the draws, the bearings (arctan2 and their wrap), the heading's wrap, eq. 2's exp,
        # the path loss's log10 and the links' abs (timed alone on the same arrays: see _abs_cpu_s)
        floor = sum(parts.get(name, 0.0) for name in FLOOR_PARTS) + ABS_CPU_S[0] / copy_steps * 1e6
        step_numpy = statistics.median(times["numpy"]) / args.copies * 1e6
        bound = step_numpy / (step_numpy - (stage["numpy"] - floor))
        print(f"floor (numpy's share that a kernel cannot take bit for bit): {floor:.1f} us per copy-step; "
              f"whole numpy step {step_numpy:.1f}: with everything else in sensing free, at most {bound:.2f}x")


def compile_time(args: argparse.Namespace) -> None:
    """First step with an empty cache (the kernels compile) and with the cache (they load)."""
    with tempfile.TemporaryDirectory() as cache:
        # the env's construction and reset (which senses) on numpy, then on the kernel: the difference is the JIT
        code = ("import time; t = time.perf_counter(); import tools.numba_sensing as m; t1 = time.perf_counter(); "
                "m.stepper('numpy', 8, 'shared_force')(); t2 = time.perf_counter(); "
                "m.stepper('kernel', 8, 'shared_force')(); t3 = time.perf_counter(); "
                "print(f'{t1 - t:.2f} {(t3 - t2) - (t2 - t1):.2f}')")
        env = {**os.environ, "NUMBA_CACHE_DIR": cache, "PYTHONPATH": str(Path(__file__).resolve().parent.parent)}
        for label in ("cold cache", "warm cache"):
            out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True,
                                 cwd=Path(__file__).resolve().parent.parent)
            imported, first = out.stdout.split()
            print(f"{label}: import {imported} s; first reset and step on the kernel, less the same on numpy "
                  f"(8 copies): {first} s")


def main(argv: Sequence[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("check", help="bit identity: env hashes and random block inputs")
    p.add_argument("--copies", type=int, default=256)
    p.add_argument("--steps", type=int, default=30)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--batches", type=int, default=20, help="random input batches (1,280 robots each)")
    p.add_argument("--physics", nargs="+", default=["shared_force", "exact"])
    p = sub.add_parser("speed", help="kernel against numpy, alternating turns in one process")
    p.add_argument("--copies", type=int, default=256)
    p.add_argument("--physics", default="shared_force")
    p.add_argument("--turns", type=int, default=40)
    p.add_argument("--steps", type=int, default=3)
    p.add_argument("--parts", action="store_true", help="also time the kernel path's parts, and the floor")
    sub.add_parser("compile", help="JIT compile time with a cold and a warm cache")
    args = parser.parse_args(argv)
    install()
    {"check": check, "speed": speed, "compile": compile_time}[args.command](args)


if __name__ == "__main__":
    main()
