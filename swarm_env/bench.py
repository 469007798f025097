"""Throughput benchmark: env-steps/s and agent-steps/s with random actions and full sensing.

    python -m swarm_env.bench [--json FILE] [--robots 4 10 20 100 500] [--seconds 2] [--with-dynamic]
                              [--with-radio] [--vector-envs 16] [--scaling 10:16 10:64 10:256 10:1024 100:64]
                              [--large 1000 10000] [--no-c-step]

Each row times the parallel env on ``four_nodes_10`` scaled to N robots (default noise, every
sensor on), with actions drawn beforehand from a seeded generator so that sampling is not
timed.  When ``mpe2`` is installed, MPE2's ``simple_formation_v2`` with the same N runs in the
same process right after, the same way, so the two can be compared as a ratio: absolute figures
drift with the machine's load.  ``--with-dynamic`` adds the dynamic motion model with the adaptive
low level under 20 % parameter uncertainty and 30 % disturbance (:data:`DYNAMIC_OVERRIDES`),
timed right after the kinematic model, and its cost per step as a multiple of the kinematic one.
``--vector-envs M`` (default 16, 0 = off) also times :func:`swarm_env.vector_env` with M copies
in one process, as env-steps/s summed over the copies, and its speed-up over the single env.
``--with-radio`` adds the shared radio channel (:data:`RADIO_OVERRIDES`: slotted ALOHA and TDMA),
each timed right after the ideal channel in the single env and, with ``--vector-envs``, in the
vector env, with its cost per step as a multiple of the ideal channel's.

Every row also gives the fraction of the step's wall time spent inside pymunk's own C step
(``cpSpaceStep``, timed in a separate pass so that the clock does not slow the throughput figure;
``--no-c-step`` skips it).

``--scaling N:M ...`` (default :data:`DEFAULT_SCALING`; nothing after it = off) times the vector
env of M copies of N robots against VMAS's ``navigation`` scenario with N agents and M copies
(``num_envs``) on the CPU, torch on one thread, random actions drawn beforehand, env-steps/s
summed over the copies (when ``vmas`` is installed: the ``bench`` extra).  Where
:func:`swarm_env.vector_env` accepts ``physics="shared"`` (copies sharing pymunk spaces), both
engines of :data:`ENGINE_MODES` are timed (every physics path, then ``shared_force`` with
``sensing="fast"``), the default (``exact``) first.  Each scaling row names its targets
(:data:`TARGETS`) and whether each engine meets them.

``--large N ...`` (default :data:`DEFAULT_LARGE`; nothing after it = off) times one env of N
robots with the process's resident memory after it is built and stepped; a size the config
refuses (ValueError) gives a row ``refused: <message>`` instead of an error.
"""

from __future__ import annotations

import argparse
import gc
import json
import math
import os
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from . import parallel_env, vector_env

DEFAULT_ROBOTS = (4, 10, 20, 100, 500)
DYNAMIC_OVERRIDES: dict[str, Any] = {
    "dynamics": "dynamic",
    "low_level": "adaptive",
    "param_uncertainty": 0.2,
    "disturbance_frac": 0.3,
}
"""The dynamic-model row: wheel forces, eq. (14) low level, the paper's worst uncertainty case."""
RADIO_OVERRIDES: dict[str, dict[str, Any]] = {
    "aloha": {"radio_mac": "aloha", "radio_slots_per_step": 10},
    "tdma": {"radio_mac": "tdma", "radio_slots_per_step": 10},
}
"""The radio rows: the two channel models at ten slots per step."""
DEFAULT_VECTOR_ENVS = 16
"""Copies in the vector-env column (a typical number of parallel envs for PPO)."""
DEFAULT_SCALING: tuple[tuple[int, int], ...] = ((10, 16), (10, 64), (10, 256), (10, 1024), (100, 64))
"""(robots, copies) points of the vector-env scaling rows, each against VMAS at the same point."""
DEFAULT_LARGE = (1000, 10000)
"""Robot counts of the one-env large-swarm rows."""
PHYSICS_MODES = ("exact", "shared", "shared_force")
"""The vector env's physics paths: ``exact`` (the default: one pymunk space per copy),
``shared`` (``physics="shared"``: copies sharing pymunk spaces) and ``shared_force`` (shared
spaces, robots driven by bounded forces instead of joints)."""
ENGINE_MODES: dict[str, dict[str, str]] = {
    **{mode: ({} if mode == "exact" else {"physics": mode}) for mode in PHYSICS_MODES},
    "shared_force_fast": {"physics": "shared_force", "sensing": "fast"},
}
"""The vector env's engines timed in the scaling rows, each the keywords of ``vector_env``: the
physics paths, then the fastest opt-in engine (``shared_force`` with ``sensing="fast"``); each is
timed where the engine accepts its keywords (a refused one gives ``<mode>_refused``)."""
VMAS_SCENARIO = "navigation"
"""VMAS's peer scenario: N agents driving to goals, with collisions and lidar (its defaults)."""
TARGETS: dict[str, dict[Any, dict[str, float]]] = {
    "single": {10: {"ratio_vs_mpe2": 5.0}},
    "vector": {
        (10, 64): {"ratio_vs_vmas": 3.0},
        (10, 256): {"env_steps_per_s": 30_000.0, "ratio_vs_vmas": 3.0},
        (100, 64): {"env_steps_per_s": 3_000.0},
    },
}
"""Issue 28's targets (lower bounds): per robot count for the single env, per (robots, copies)
for the vector env; ``ratio_vs_*`` are ours / the peer's env-steps/s in the same run."""
_ACTION_POOL = 64
_MB = 1024 * 1024


def _steps_per_s(step: Callable[[int], None], seconds: float, warmup: int = 3, check_every: int = 8) -> float:
    """Calls per second of ``step(k)`` over about ``seconds``, after ``warmup`` warm-up calls
    (imports, caches, first allocations); the clock is read every ``check_every`` calls."""
    for k in range(warmup):
        step(k)
    steps, start = 0, time.perf_counter()
    deadline = start + seconds
    while True:
        step(steps)
        steps += 1
        if steps % check_every == 0 and time.perf_counter() >= deadline:
            break
    return steps / (time.perf_counter() - start)


def _env_stepper(env: Any, seed: int = 0) -> Callable[[int], None]:
    """``step(k)``: one step of the reset parallel env ``env`` under the k-th of a pool of
    seeded random actions (a new episode when the last one ended)."""
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    agents = list(env.agents)
    spaces = [env.action_space(a) for a in agents]
    pool = [
        {a: rng.uniform(s.low, s.high).astype(s.dtype) for a, s in zip(agents, spaces)}
        for _ in range(_ACTION_POOL)
    ]

    def step(k: int) -> None:
        if not env.agents:
            env.reset()
        env.step(pool[k % _ACTION_POOL])

    return step


def _vector_stepper(venv: Any, seed: int = 0) -> Callable[[int], None]:
    """``step(k)``: one step of all copies of ``venv`` under the k-th of a pool of seeded random
    actions, after resetting the copies whose episode ended."""
    venv.reset(seed=seed)
    rng = np.random.default_rng(seed)
    pool = rng.uniform(-1.0, 1.0, size=(_ACTION_POOL, venv.n_envs, venv.n_robots, 2)).astype(np.float32)

    def step(k: int) -> None:
        ended = venv.ended
        if ended.any():
            venv.reset(copies=np.flatnonzero(ended))
        venv.step(pool[k % _ACTION_POOL])

    return step


def _time_env(make: Callable[[], Any], seconds: float, seed: int = 0) -> float:
    """Env-steps per second of ``make()`` under random actions, over about ``seconds``."""
    env = make()
    rate = _steps_per_s(_env_stepper(env, seed), seconds)
    env.close()
    return rate


def _time_vector_env(n_envs: int, n_robots: int, seconds: float, seed: int = 0, **overrides: Any) -> float:
    """Env-steps per second, summed over the copies, of ``vector_env(n_envs)`` under random actions."""
    venv = vector_env("four_nodes_10", n_envs=n_envs, n_robots=n_robots, **overrides)
    return n_envs * _steps_per_s(_vector_stepper(venv, seed), seconds)


def _mpe2_factory(n_robots: int) -> Callable[[], Any] | None:
    try:
        from mpe2 import simple_formation_v2
    except ImportError:
        return None
    return lambda: simple_formation_v2.parallel_env(N=n_robots, continuous_actions=True, max_cycles=100)


# -- pymunk's C step -------------------------------------------------------------------------


@dataclass
class PymunkStepClock:
    """What :func:`pymunk_step_clock` measured while its block ran."""

    seconds: float = 0.0
    """Wall time inside pymunk's C step, s."""
    calls: int = 0
    """C step calls (one per space per substep)."""


class _TimedLib:
    """pymunk's cffi ``lib`` with its two space-step functions timed; everything else forwarded."""

    def __init__(self, lib: Any, clock: PymunkStepClock) -> None:
        self._lib = lib
        self._clock = clock

    def __getattr__(self, name: str) -> Any:
        return getattr(self._lib, name)

    def _timed(self, function: Any, space: Any, dt: float) -> None:
        start = time.perf_counter()
        try:
            function(space, dt)
        finally:
            self._clock.seconds += time.perf_counter() - start
            self._clock.calls += 1

    def cpSpaceStep(self, space: Any, dt: float) -> None:  # noqa: N802 - chipmunk's name
        self._timed(self._lib.cpSpaceStep, space, dt)

    def cpHastySpaceStep(self, space: Any, dt: float) -> None:  # noqa: N802 - chipmunk's name
        self._timed(self._lib.cpHastySpaceStep, space, dt)


@contextmanager
def pymunk_step_clock() -> Iterator[PymunkStepClock | None]:
    """Time pymunk's own C step (``cpSpaceStep``, or ``cpHastySpaceStep`` for a threaded space)
    while the block runs; yields the :class:`PymunkStepClock` (None where this pymunk has no
    module-level ``lib`` in ``pymunk.space`` to wrap).

    ``pymunk.Space.step`` calls the C function through the cffi ``lib`` that ``pymunk.space``
    imports; the block swaps that name for a proxy (an instrument of the benchmark: the engine
    itself touches pymunk only in :mod:`swarm_env.world`), so the time leaves out pymunk's Python
    wrapper (body checks, the add-later queue) but includes the contact callbacks the C step
    calls back into Python.  The proxy costs a Python call per C step: time throughput without it.
    """
    try:
        import pymunk.space as space_module

        lib = space_module.lib
    except (ImportError, AttributeError):
        yield None
        return
    clock = PymunkStepClock()
    space_module.lib = _TimedLib(lib, clock)
    try:
        yield clock
    finally:
        space_module.lib = lib


def _c_step_fraction(step: Callable[[int], None], seconds: float) -> float | None:
    """Fraction of the wall time of ``step`` calls over about ``seconds`` (at least one call)
    spent in pymunk's C step; None when the clock cannot be installed or saw no C step."""
    with pymunk_step_clock() as clock:
        if clock is None:
            return None
        calls, start = 0, time.perf_counter()
        while True:
            step(calls)
            calls += 1
            if time.perf_counter() - start >= seconds:
                break
        wall = time.perf_counter() - start
    return clock.seconds / wall if clock.calls else None


# -- peers and options -----------------------------------------------------------------------


def shared_physics_refusal() -> str | None:
    """None when :func:`swarm_env.vector_env` builds with ``physics="shared"``, else why not
    (the keyword is not there yet, or the value is refused)."""
    try:
        vector_env("four_nodes_10", n_envs=2, n_robots=2, physics="shared").close()
    except (TypeError, ValueError) as error:
        return f"{type(error).__name__}: {error}"
    return None


def _vmas_stepper(n_envs: int, n_agents: int, seed: int = 0) -> Callable[[int], None] | None:
    """``step(k)``: one step of VMAS's navigation scenario (N agents, ``n_envs`` copies, CPU)
    under the k-th of a pool of random actions drawn beforehand; None without ``vmas``.

    VMAS's spawning square (half-width 1 by default, at any N) grows with sqrt(N / 10) so that N > 10
    agents keep the density of its 10-agent default (100 agents do not fit the default square).
    Import it here only: it imports the old ``gym`` package.
    """
    try:
        import vmas
    except ImportError:
        return None
    spawn_m = math.sqrt(max(n_agents, 10) / 10)
    env = vmas.make_env(
        VMAS_SCENARIO, num_envs=n_envs, device="cpu", continuous_actions=True, seed=seed, n_agents=n_agents,
        world_spawning_x=spawn_m, world_spawning_y=spawn_m,
    )
    env.reset()
    pool = [[env.get_random_action(agent) for agent in env.agents] for _ in range(_ACTION_POOL)]

    def step(k: int) -> None:
        env.step(pool[k % _ACTION_POOL])

    return step


def _time_vmas(n_envs: int, n_agents: int, seconds: float) -> float | None:
    """VMAS's env-steps per second summed over its copies, torch on one thread (restored after);
    None without ``vmas``."""
    try:
        import torch
    except ImportError:
        return None
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        step = _vmas_stepper(n_envs, n_agents)
        return None if step is None else n_envs * _steps_per_s(step, seconds, warmup=1, check_every=1)
    finally:
        torch.set_num_threads(threads)


def _rss_bytes() -> int | None:
    """This process's resident memory now, bytes (None off Linux)."""
    try:
        with open("/proc/self/statm") as statm:
            return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        return None


def _targets_met(row: dict[str, Any], targets: dict[str, float], prefix: str = "") -> bool | None:
    """Whether ``row``'s ``prefix + metric`` values reach every target measured (None: none was)."""
    checks = [row[prefix + metric] >= bound for metric, bound in targets.items() if prefix + metric in row]
    return all(checks) if checks else None


# -- the rows ----------------------------------------------------------------------------------


def run(
    robots: tuple[int, ...] = DEFAULT_ROBOTS,
    seconds: float = 2.0,
    *,
    with_dynamic: bool = False,
    with_radio: bool = False,
    vector_envs: int = DEFAULT_VECTOR_ENVS,
    c_step: bool = True,
) -> list[dict[str, Any]]:
    """One row per robot count: our throughput, the dynamic model's and the vector env's if asked,
    MPE2's if installed, and the fraction of our step in pymunk's C step if ``c_step``."""
    rows = []
    for n in robots:
        env = parallel_env("four_nodes_10", n_robots=n)
        step = _env_stepper(env)
        ours = _steps_per_s(step, seconds)
        row: dict[str, Any] = {
            "n_robots": n,
            "env_steps_per_s": round(ours, 1),
            "agent_steps_per_s": round(ours * n, 1),
        }
        if c_step:
            row["pymunk_c_step_fraction"] = _rounded(_c_step_fraction(step, seconds / 2), 4)
        env.close()
        if with_dynamic:
            dynamic = _time_env(lambda: parallel_env("four_nodes_10", n_robots=n, **DYNAMIC_OVERRIDES), seconds)
            row["dynamic_env_steps_per_s"] = round(dynamic, 1)
            row["dynamic_cost_ratio"] = round(ours / dynamic, 2)
        if with_radio:
            for mac, overrides in RADIO_OVERRIDES.items():
                rate = _time_env(lambda: parallel_env("four_nodes_10", n_robots=n, **overrides), seconds)
                row[f"{mac}_env_steps_per_s"] = round(rate, 1)
                row[f"{mac}_cost_ratio"] = round(ours / rate, 2)
        if vector_envs > 0:
            vector = _time_vector_env(vector_envs, n, seconds)
            row["vector_n_envs"] = vector_envs
            row["vector_env_steps_per_s"] = round(vector, 1)
            row["vector_speedup"] = round(vector / ours, 2)
            if with_radio:
                for mac, overrides in RADIO_OVERRIDES.items():
                    rate = _time_vector_env(vector_envs, n, seconds, **overrides)
                    row[f"vector_{mac}_env_steps_per_s"] = round(rate, 1)
                    row[f"vector_{mac}_cost_ratio"] = round(vector / rate, 2)
        mpe2 = _mpe2_factory(n)
        if mpe2 is not None:
            theirs = _time_env(mpe2, seconds)
            row["mpe2_env_steps_per_s"] = round(theirs, 1)
            row["ratio_vs_mpe2"] = round(ours / theirs, 2)
        targets = TARGETS["single"].get(n)
        if targets:
            row["targets"] = dict(targets)
            row["targets_met"] = _targets_met(row, targets)
        rows.append(row)
        print(_format_row(row), flush=True)
    return rows


def run_scaling(
    points: tuple[tuple[int, int], ...] = DEFAULT_SCALING, seconds: float = 2.0, *, c_step: bool = True
) -> list[dict[str, Any]]:
    """One row per (robots, copies) point: the vector env on each physics path the installed
    engine has (``shared`` where :func:`shared_physics_refusal` is None), then VMAS at the same point if installed."""
    refusal = shared_physics_refusal()
    modes = tuple(ENGINE_MODES) if refusal is None else PHYSICS_MODES[:1]
    if refusal is not None:
        print(f"vector env: physics='shared' not timed ({refusal})", flush=True)
    rows = []
    for n_robots, n_envs in points:
        row: dict[str, Any] = {"n_robots": n_robots, "n_envs": n_envs, "physics_modes": list(modes)}
        if refusal is not None:
            row["shared_refused"] = refusal
        for mode in modes:
            prefix = "" if mode == "exact" else f"{mode}_"
            try:  # the default path gets no keyword: it is what every caller runs
                venv = vector_env("four_nodes_10", n_envs=n_envs, n_robots=n_robots, **ENGINE_MODES[mode])
            except ValueError as error:
                row[f"{prefix}refused"] = f"{type(error).__name__}: {error}"
                continue
            step = _vector_stepper(venv)
            rate = n_envs * _steps_per_s(step, seconds, warmup=1, check_every=1)
            row[f"{prefix}env_steps_per_s"] = round(rate, 1)
            row[f"{prefix}agent_steps_per_s"] = round(rate * n_robots, 1)
            if c_step:
                row[f"{prefix}pymunk_c_step_fraction"] = _rounded(_c_step_fraction(step, seconds / 2), 4)
            venv.close()
            del venv, step
            gc.collect()  # free this path's copies before the next is built (1,024 copies are large)
            if prefix and "env_steps_per_s" in row:
                row[f"{prefix}speedup"] = round(rate / row["env_steps_per_s"], 2)
        vmas = _time_vmas(n_envs, n_robots, seconds)
        if vmas is not None:
            row["vmas_env_steps_per_s"] = round(vmas, 1)
            for mode in modes:
                prefix = "" if mode == "exact" else f"{mode}_"
                if f"{prefix}env_steps_per_s" in row:
                    row[f"{prefix}ratio_vs_vmas"] = round(row[f"{prefix}env_steps_per_s"] / vmas, 2)
        targets = TARGETS["vector"].get((n_robots, n_envs))
        if targets:
            row["targets"] = dict(targets)
            row["targets_met"] = {
                mode: _targets_met(row, targets, "" if mode == "exact" else f"{mode}_") for mode in modes
            }
        rows.append(row)
        print(_format_scaling_row(row), flush=True)
    return rows


def run_large(robots: tuple[int, ...] = DEFAULT_LARGE, seconds: float = 2.0, *, c_step: bool = True) -> list[dict[str, Any]]:
    """One row per robot count: one env's throughput, reset time and resident memory, or
    ``refused`` with the config's message when it rejects the size."""
    rows = []
    for n in robots:
        row: dict[str, Any] = {"n_robots": n}
        gc.collect()
        rss_before = _rss_bytes()
        try:
            env = parallel_env("four_nodes_10", n_robots=n)
        except ValueError as error:
            row["refused"] = f"{type(error).__name__}: {error}"
        else:
            start = time.perf_counter()
            step = _env_stepper(env)  # resets the env
            row["reset_s"] = round(time.perf_counter() - start, 3)
            rate = _steps_per_s(step, seconds, warmup=1, check_every=1)
            row["env_steps_per_s"] = round(rate, 2)
            row["agent_steps_per_s"] = round(rate * n, 1)
            if c_step:
                row["pymunk_c_step_fraction"] = _rounded(_c_step_fraction(step, seconds / 2), 4)
            rss = _rss_bytes()
            if rss is not None and rss_before is not None:
                row["rss_mb"] = round(rss / _MB, 1)
                row["rss_increase_mb"] = round((rss - rss_before) / _MB, 1)
            env.close()
            del env, step
        rows.append(row)
        print(_format_large_row(row), flush=True)
    return rows


def _rounded(value: float | None, digits: int) -> float | None:
    return None if value is None else round(value, digits)


# -- printing ----------------------------------------------------------------------------------


def _percent(fraction: float | None) -> str:
    return "n/a" if fraction is None else f"{100 * fraction:.1f} %"


def _format_row(row: dict[str, Any]) -> str:
    text = f"N={row['n_robots']:>4}  {row['env_steps_per_s']:>10.1f} env-steps/s  {row['agent_steps_per_s']:>11.1f} agent-steps/s"
    if "pymunk_c_step_fraction" in row:
        text += f"  (pymunk C step {_percent(row['pymunk_c_step_fraction'])})"
    if "dynamic_env_steps_per_s" in row:
        text += f"  | dynamic {row['dynamic_env_steps_per_s']:>8.1f} env-steps/s, cost {row['dynamic_cost_ratio']:.2f}x"
    for mac in RADIO_OVERRIDES:
        if f"{mac}_cost_ratio" in row:
            text += f"  | {mac} cost {row[f'{mac}_cost_ratio']:.2f}x"
    if "vector_env_steps_per_s" in row:
        text += f"  | vector x{row['vector_n_envs']} {row['vector_env_steps_per_s']:>9.1f} env-steps/s, {row['vector_speedup']:.1f}x"
    for mac in RADIO_OVERRIDES:
        if f"vector_{mac}_cost_ratio" in row:
            text += f"  | vector {mac} cost {row[f'vector_{mac}_cost_ratio']:.2f}x"
    if "mpe2_env_steps_per_s" in row:
        text += f"  | MPE2 simple_formation_v2 {row['mpe2_env_steps_per_s']:>8.1f} env-steps/s  ratio {row['ratio_vs_mpe2']:.1f}x"
    return text + _format_targets(row)


def _format_targets(row: dict[str, Any]) -> str:
    if "targets" not in row:
        return ""
    wanted = ", ".join(
        f">= {bound:,.0f} env-steps/s" if metric == "env_steps_per_s" else f"{metric} >= {bound:g}"
        for metric, bound in row["targets"].items()
    )
    met = row["targets_met"]
    verdicts = {"": met} if not isinstance(met, dict) else {f"{mode} ": value for mode, value in met.items()}
    said = ", ".join(f"{name}{'n/a' if value is None else 'met' if value else 'NOT met'}" for name, value in verdicts.items())
    return f"  | target {wanted}: {said}"


def _format_scaling_row(row: dict[str, Any]) -> str:
    text = f"vector N={row['n_robots']:>4} x{row['n_envs']:<5}"
    for mode in row["physics_modes"]:
        prefix = "" if mode == "exact" else f"{mode}_"
        if f"{prefix}refused" in row:
            text += f"  | {mode} refused: {row[f'{prefix}refused']}"
            continue
        text += f"  | {mode} {row[f'{prefix}env_steps_per_s']:>9.1f} env-steps/s"
        if f"{prefix}pymunk_c_step_fraction" in row:
            text += f" (pymunk C step {_percent(row[f'{prefix}pymunk_c_step_fraction'])})"
        if f"{prefix}speedup" in row:
            text += f", {row[f'{prefix}speedup']:.2f}x exact"
    if "vmas_env_steps_per_s" in row:
        ratios = ", ".join(
            f"{mode} {row[key]:.2f}x" for mode in row["physics_modes"]
            if (key := ("" if mode == "exact" else f"{mode}_") + "ratio_vs_vmas") in row
        )
        text += f"  | VMAS {VMAS_SCENARIO} {row['vmas_env_steps_per_s']:>9.1f} env-steps/s  ours/VMAS {ratios}"
    else:
        text += "  | VMAS not installed"
    return text + _format_targets(row)


def _format_large_row(row: dict[str, Any]) -> str:
    text = f"large N={row['n_robots']:>6}"
    if "refused" in row:
        return text + f"  refused: {row['refused']}"
    text += (f"  {row['env_steps_per_s']:>8.2f} env-steps/s  {row['agent_steps_per_s']:>10.1f} agent-steps/s"
             f"  reset {row['reset_s']:.2f} s")
    if "rss_mb" in row:
        text += f"  RSS {row['rss_mb']:,.0f} MB (+{row['rss_increase_mb']:,.0f} MB for this env)"
    if "pymunk_c_step_fraction" in row:
        text += f"  pymunk C step {_percent(row['pymunk_c_step_fraction'])}"
    return text


def _scaling_point(text: str) -> tuple[int, int]:
    robots, sep, copies = text.partition(":")
    try:
        point = int(robots), int(copies)
    except ValueError:
        point = (0, 0)
    if not sep or min(point) < 1:
        raise argparse.ArgumentTypeError(f"{text!r}: expected ROBOTS:COPIES, two positive integers (e.g. 10:256)")
    return point


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--json", type=Path, help="write the rows to this JSON file")
    parser.add_argument("--robots", type=int, nargs="+", default=list(DEFAULT_ROBOTS), help="robot counts")
    parser.add_argument("--seconds", type=float, default=2.0, help="timing budget per row, s")
    parser.add_argument("--with-dynamic", action="store_true", help="add the dynamic model + adaptive low level")
    parser.add_argument("--with-radio", action="store_true", help="add the ALOHA and TDMA radio channels")
    parser.add_argument(
        "--vector-envs", type=int, default=DEFAULT_VECTOR_ENVS, help="copies for the vector-env column (0 = off)"
    )
    parser.add_argument(
        "--scaling", type=_scaling_point, nargs="*", default=list(DEFAULT_SCALING), metavar="ROBOTS:COPIES",
        help="vector-env scaling points against VMAS (none = off)",
    )
    parser.add_argument(
        "--large", type=int, nargs="*", default=list(DEFAULT_LARGE), metavar="ROBOTS",
        help="robot counts of the one-env large-swarm rows with memory (none = off)",
    )
    parser.add_argument("--no-c-step", action="store_true", help="skip the pymunk C-step fraction passes")
    args = parser.parse_args(argv)
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.touch()  # fail on an unwritable path before spending minutes measuring
    if args.vector_envs < 0:
        parser.error(f"--vector-envs {args.vector_envs}: must be >= 0")
    if any(n < 1 for n in args.large):
        parser.error(f"--large {args.large}: robot counts must be >= 1")
    c_step = not args.no_c_step
    rows = run(tuple(args.robots), args.seconds, with_dynamic=args.with_dynamic, with_radio=args.with_radio,
               vector_envs=args.vector_envs, c_step=c_step)
    scaling_rows = run_scaling(tuple(args.scaling), args.seconds, c_step=c_step) if args.scaling else []
    large_rows = run_large(tuple(args.large), args.seconds, c_step=c_step) if args.large else []
    if args.json is not None:
        payload = {
            "dynamic_overrides": DYNAMIC_OVERRIDES if args.with_dynamic else None,
            "radio_overrides": RADIO_OVERRIDES if args.with_radio else None,
            "rows": rows,
            "scaling_rows": scaling_rows,
            "large_rows": large_rows,
            "vmas_scenario": VMAS_SCENARIO,
        }
        args.json.write_text(json.dumps(payload, indent=2) + "\n")


if __name__ == "__main__":
    main()
