"""Stage-by-stage profile of the vector env: microseconds per copy-step, by stage, at M copies.

Where a step of :func:`swarm_env.vector_env` spends its time, as the copies grow: each stage's
functions (looked up by name in :data:`STAGES`) are wrapped with ``time.perf_counter``
accumulators while the env steps under random actions, and pymunk's own C step
(``cpSpaceStep``) is timed inside the physics stage (:func:`swarm_env.bench.pymunk_step_clock`).
A stage's time is exclusive: a wrapped call made inside another stage's call counts for its own
stage and not for the enclosing one, except inside the physics stage, which keeps everything it
calls (the world reads of the dynamic model included).  "other" is the rest of the step
(validation, snapshots, the info dict...), so the stages add up to the profiled step.  Only calls
inside ``SwarmVectorEnv.step`` count (the resets of ended copies between steps do not).  The
wrappers cost about a microsecond per call; the last row is the same step timed without them, in
turns alternating with the profiled ones.
A function not found (renamed by a refactor) is skipped and named in the output; its time then
falls into its caller's stage or "other".  Usage::

    python tools/stage_profile.py                                  # N = 10 at 1, 64 and 256 copies
    python tools/stage_profile.py --robots 100 --copies 1 16 64 --physics exact shared --json out/stages.json
    python tools/stage_profile.py --override radio_mac=tdma --override radio_slots_per_step=10
"""

from __future__ import annotations

import argparse
import functools
import importlib
import json
import sys
import time
from collections import defaultdict
from pathlib import Path
from typing import Any

import numpy as np
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import swarm_env  # noqa: E402
from swarm_env import bench  # noqa: E402

STAGES: dict[str, tuple[str, ...]] = {
    "actuation": ("swarm_env.vector:SwarmVectorEnv._actuate",),
    "physics substeps": (
        "swarm_env.vector:SwarmVectorEnv._simulate",
        "swarm_env.actuation:KinematicMotion.substep",
        "swarm_env.actuation:DynamicMotion.substep",
        "swarm_env.actuation:KinematicMotion.substep_shared",
        "swarm_env.actuation:DynamicMotion.substep_shared",
        "swarm_env.world:SharedWorld.substep_kinematic",
        "swarm_env.world:SharedWorld.substep_dynamic",
        # World and a shared space's blocks inherit these from _SpaceDriver (one definition)
        "swarm_env.world:_SpaceDriver.substep_kinematic",
        "swarm_env.world:_SpaceDriver.substep_dynamic",
        "swarm_env.world:_SharedSpace.substep_kinematic",
    ),
    "world read": (
        "swarm_env.world:SharedWorld.read_state",
        "swarm_env.world:SharedWorld.read_pose",
        "swarm_env.world:_SpaceDriver.read_state",
        "swarm_env.world:_SpaceDriver.read_pose",
        "swarm_env.world:WorldBatch.read_pose",
    ),
    "schedule": ("swarm_env.vector:SwarmVectorEnv._timed",),
    "proximity": ("swarm_env.proximity:query",),
    "radio": (
        "swarm_env.channel:SharedChannel.radio_inputs",
        "swarm_env.sensors:_radio_table",
        "swarm_env.radio:hear",
        "swarm_env.radio:transmit",
        "swarm_env.radio:deliver",
        "swarm_env.radio:draw_radio_noise",
    ),
    "sensors": ("swarm_env.sensors:sense_table", "swarm_env.sensors:sense", "swarm_env.sensors:sensed_order"),
    "observation": ("swarm_env.observation:build_observations",),
    "metrics": (
        "swarm_env.vector:SwarmVectorEnv._measure",
        "swarm_env.vector:SwarmVectorEnv._episode_end",
        "swarm_env.metrics:slot_distances",
        "swarm_env.metrics:NearMissTracker.update",
        "swarm_env.metrics:EpisodeLedger.record",
        "swarm_env.energy:step_energy_j",
    ),
    "reward": (
        "swarm_env.vector:SwarmVectorEnv._reward",
        "swarm_env.rewards:reward_terms",
        "swarm_env.rewards:total_reward",
    ),
}
"""Stage -> the functions that make it, as ``module:qualname`` (a method as ``Class.name``)."""
ROOT = "swarm_env.vector:SwarmVectorEnv.step"
ABSORBING = frozenset({"physics substeps"})
"""Stages that keep the time of the wrapped calls made inside them."""
C_STEP = "of which pymunk C step"
ROWS = ("physics substeps", C_STEP, *[s for s in STAGES if s != "physics substeps"], "other",
        "total (profiled)", "total without the profiler")
"""The table's rows, top to bottom."""


class StageClock:
    """Exclusive wall time per stage over the calls made inside the root (``step``) calls."""

    def __init__(self) -> None:
        self.seconds: defaultdict[str, float] = defaultdict(float)
        self._stack: list[list[Any]] = []  # frames: [stage, start, time of the nested stages' calls]

    def reset(self) -> None:
        self.seconds.clear()

    def timed(self, stage: str, function: Any) -> Any:
        """``function`` timed as part of ``stage`` (when called inside a step)."""
        stack = self._stack
        seconds = self.seconds

        @functools.wraps(function)
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            if not stack or stack[-1][0] == stage or stack[-1][0] in ABSORBING:
                return function(*args, **kwargs)  # outside a step, or counted by the enclosing call
            frame = [stage, time.perf_counter(), 0.0]
            stack.append(frame)
            try:
                return function(*args, **kwargs)
            finally:
                elapsed = time.perf_counter() - frame[1]
                stack.pop()
                seconds[stage] += elapsed - frame[2]
                stack[-1][2] += elapsed

        return wrapper

    def timed_root(self, function: Any) -> Any:
        """``function`` (the step) as the frame the stages are counted in: its own time is "other"."""
        stack = self._stack
        seconds = self.seconds

        @functools.wraps(function)
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            if stack:
                return function(*args, **kwargs)
            frame = ["other", time.perf_counter(), 0.0]
            stack.append(frame)
            try:
                return function(*args, **kwargs)
            finally:
                elapsed = time.perf_counter() - frame[1]
                stack.pop()
                seconds["total (profiled)"] += elapsed
                seconds["other"] += elapsed - frame[2]

        return wrapper


def _resolve(target: str) -> tuple[Any, str, Any] | None:
    """(owner, attribute name, raw attribute) of ``module:qualname``; None if any part is missing."""
    module_name, _, qualname = target.partition(":")
    try:
        owner: Any = importlib.import_module(module_name)
    except ImportError:
        return None
    *path, name = qualname.split(".")
    for part in path:
        owner = getattr(owner, part, None)
        if owner is None:
            return None
    raw = owner.__dict__.get(name) if isinstance(owner, type) else getattr(owner, name, None)
    return None if raw is None else (owner, name, raw)


class Instrumented:
    """While active, the stage functions of :data:`STAGES` and the root are wrapped by ``clock``.

    A module-level function is replaced wherever a ``swarm_env`` module holds it under any name
    (``from .sensors import sense`` makes ``swarm_env.vector.sense`` the one the step calls); a
    method is replaced on its class.  Everything is restored on exit.
    """

    def __init__(self, clock: StageClock) -> None:
        self.clock = clock
        self.missing: list[str] = []
        self._undo: list[tuple[Any, str, Any]] = []

    def __enter__(self) -> Instrumented:
        for stage, targets in STAGES.items():
            for target in targets:
                if not self._wrap(target, lambda f, s=stage: self.clock.timed(s, f)):
                    self.missing.append(target)
        if not self._wrap(ROOT, self.clock.timed_root):
            raise SystemExit(f"stage_profile: {ROOT} not found: nothing to profile")
        return self

    def __exit__(self, *exc: object) -> None:
        for owner, name, raw in reversed(self._undo):
            setattr(owner, name, raw)
        self._undo.clear()

    def _wrap(self, target: str, make: Any) -> bool:
        found = _resolve(target)
        if found is None:
            return False
        owner, name, raw = found
        if isinstance(owner, type):
            if isinstance(raw, staticmethod):
                wrapped: Any = staticmethod(make(raw.__func__))
            elif isinstance(raw, classmethod):
                wrapped = classmethod(make(raw.__func__))
            else:
                wrapped = make(raw)
            self._replace(owner, name, raw, wrapped)
            return True
        wrapped = make(raw)
        for module_name, module in list(sys.modules.items()):
            if module is None or not (module_name == "swarm_env" or module_name.startswith("swarm_env.")):
                continue
            for attribute, value in list(vars(module).items()):
                if value is raw:
                    self._replace(module, attribute, raw, wrapped)
        return True

    def _replace(self, owner: Any, name: str, raw: Any, wrapped: Any) -> None:
        self._undo.append((owner, name, raw))
        setattr(owner, name, wrapped)


def _make_env(n_robots: int, copies: int, physics: str, overrides: dict[str, Any]) -> Any:
    extra = {} if physics == "exact" else {"physics": physics}
    return swarm_env.vector_env("four_nodes_10", n_envs=copies, n_robots=n_robots, **extra, **overrides)


def _run_steps(step: Any, seconds: float, min_steps: int = 1) -> tuple[int, float]:
    """(steps, wall seconds) of ``step(k)`` calls for about ``seconds`` (at least ``min_steps``)."""
    steps, start = 0, time.perf_counter()
    while steps < min_steps or time.perf_counter() - start < seconds:
        step(steps)
        steps += 1
    return steps, time.perf_counter() - start


def profile_column(n_robots: int, copies: int, physics: str, seconds: float,
                   overrides: dict[str, Any], rounds: int = 4) -> dict[str, Any]:
    """One column: microseconds per copy-step by stage (:data:`ROWS`) for M = ``copies``.

    The profiled steps (``seconds`` in all) and the plain ones (half as long) alternate in
    ``rounds`` turns, so that the machine's drift touches both alike."""
    venv = _make_env(n_robots, copies, physics, overrides)
    step = bench._vector_stepper(venv)
    for k in range(2):  # warm-up: first allocations, caches
        step(k)
    clock = StageClock()
    steps = plain_steps = 0
    plain_s = c_step_s = 0.0
    c_step_timed = True
    missing: list[str] = []
    for _ in range(rounds):
        done, wall = _run_steps(step, seconds / (2 * rounds), min_steps=1)
        plain_steps, plain_s = plain_steps + done, plain_s + wall
        with Instrumented(clock) as instrumented, bench.pymunk_step_clock() as c_clock:
            done, _ = _run_steps(step, seconds / rounds, min_steps=1)
        steps += done
        missing = instrumented.missing
        c_step_timed = c_step_timed and c_clock is not None
        c_step_s += 0.0 if c_clock is None else c_clock.seconds
    venv.close()
    per_copy_step_us = 1e6 / (steps * copies)
    us = {stage: clock.seconds.get(stage, 0.0) * per_copy_step_us for stage in ROWS}
    us[C_STEP] = c_step_s * per_copy_step_us if c_step_timed else None
    us["total without the profiler"] = plain_s * 1e6 / (plain_steps * copies)
    return {"n_robots": n_robots, "copies": copies, "physics": physics, "steps": steps,
            "us_per_copy_step": us, "missing": missing}


def markdown(columns: list[dict[str, Any]]) -> str:
    """The columns as a Markdown table, microseconds per copy-step (share of the profiled step)."""
    heads = [f"x{c['copies']}" + ("" if c["physics"] == "exact" else f" {c['physics']}") for c in columns]
    lines = [f"| us per copy-step (N = {columns[0]['n_robots']}) | " + " | ".join(heads) + " |",
             "|---|" + "---:|" * len(columns)]
    for stage in ROWS:
        cells = []
        for column in columns:
            us = column["us_per_copy_step"]
            value, total = us[stage], us["total (profiled)"]
            if value is None:
                cells.append("n/a")
            elif stage.startswith("total"):
                cells.append(f"{value:,.1f}")
            else:
                cells.append(f"{value:,.1f} ({100 * value / total:.0f} %)" if total > 0 else f"{value:,.1f}")
        lines.append(f"| {stage} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _override(text: str) -> tuple[str, Any]:
    field, sep, value = text.partition("=")
    if not sep or not field:
        raise argparse.ArgumentTypeError(f"{text!r}: expected FIELD=VALUE (a flat config field, e.g. radio_mac=tdma)")
    return field, yaml.safe_load(value)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--robots", type=int, default=10, help="robots per copy")
    parser.add_argument("--copies", type=int, nargs="+", default=[1, 64, 256], help="numbers of copies, one column each")
    parser.add_argument("--seconds", type=float, default=2.0, help="profiled stepping per column, s")
    parser.add_argument("--physics", nargs="+", choices=bench.PHYSICS_MODES, default=["exact"],
                        help="physics paths (shared: where vector_env accepts physics='shared')")
    parser.add_argument("--override", type=_override, action="append", default=[], metavar="FIELD=VALUE",
                        help="a config override, as for parallel_env (repeatable)")
    parser.add_argument("--json", type=Path, help="write the columns to this JSON file")
    args = parser.parse_args(argv)
    if args.robots < 1 or min(args.copies) < 1 or args.seconds <= 0:
        parser.error("--robots and --copies must be >= 1 and --seconds > 0")
    physics = list(args.physics)
    if "shared" in physics and (refusal := bench.shared_physics_refusal()) is not None:
        print(f"physics 'shared' skipped: vector_env refuses it ({refusal})")
        physics.remove("shared")
    if not physics:
        parser.error("no physics path left to profile")
    overrides = dict(args.override)
    columns = [profile_column(args.robots, m, mode, args.seconds, overrides) for m in args.copies for mode in physics]
    missing = sorted({name for column in columns for name in column["missing"]})
    print(markdown(columns))
    if missing:
        print("\nnot found in this engine (skipped; their time falls into the caller's stage or 'other'): "
              + ", ".join(missing))
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        payload = {"overrides": overrides, "rows": list(ROWS), "columns": columns, "missing": missing,
                   "numpy": np.__version__}
        args.json.write_text(json.dumps(payload, indent=2) + "\n")


if __name__ == "__main__":
    main()
