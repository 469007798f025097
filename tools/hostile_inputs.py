"""Try many bad inputs, as a hostile user would, and count how each one ends.

    python tools/hostile_inputs.py [--configs 500] [--actions 200] [--cli] [--seed 0]

Each input ends in one of: ``clear error`` (a ``ValueError`` whose message names a config field,
an agent or the option), ``ran validly`` (observations in their space, ``state()`` in
``state_space``, nothing non-finite over a short episode), ``unclear error`` (an error that names
nothing), ``invalid run`` (it ran but produced a value outside its space or a NaN) or ``crash``
(any other exception).  The last three are bugs; the tool lists them.  Configs: 1-3 random flat
fields with values near their defaults or junk of every type (text, None, lists, huge, nan,
numpy scalars).  Actions: per-agent dicts with wrong shapes, types, NaN/inf, missing and unknown
agents.  ``--cli``: bad command lines of ``swarm-eval``, ``swarm-train`` and ``swarm-tracking``
(each must exit 2 with a one-line message naming the option, never a traceback).
"""

from __future__ import annotations

import argparse
import collections
import dataclasses
import math
import subprocess
import sys
from pathlib import Path

import numpy as np

import swarm_env
from swarm_env.config import _SECTIONS, _field_owners

FIELDS = sorted(_field_owners())
DEFAULTS = {f.name: f.default for cls in _SECTIONS.values() for f in dataclasses.fields(cls)
            if f.default is not dataclasses.MISSING}
JUNK = [None, "x", "", [], [1, 2], {"a": 1}, True, False, -1, 0, 0.5, 1, 3, 1e300, -1e300, math.nan, math.inf,
        -math.inf, np.int64(2), np.float32(0.7), np.bool_(True), np.array([1.0, 2.0]), "3e-4", 10**9]


def value_for(name: str, rng: np.random.Generator):
    default = DEFAULTS.get(name)
    kind = rng.integers(4)
    if kind == 0 and isinstance(default, bool):
        return bool(rng.integers(2))
    if kind == 0 and isinstance(default, int):
        return int(rng.integers(0, max(2, 4 * default)))
    if kind == 0 and isinstance(default, float):
        return default * float(rng.uniform(0.0, 4.0))
    if kind == 1 and isinstance(default, (int, float)) and not isinstance(default, bool):
        return float(rng.choice([rng.uniform(-1e3, 1e3), math.nan, math.inf, -math.inf, 1e-300]))
    return JUNK[rng.integers(len(JUNK))]


def run_validly(env, rng: np.random.Generator, steps: int = 12) -> str | None:
    """None if a short random episode stays valid, else what went wrong."""
    obs, _ = env.reset(seed=int(rng.integers(1000)))
    space = env.observation_space(env.possible_agents[0])
    for _ in range(steps):
        if not all(space.contains(o) for o in obs.values()):
            return "observation outside its space"
        state = env.state()
        if not (np.all(np.isfinite(state)) and env.state_space.contains(state)):
            return "state outside state_space"
        if not env.agents:
            return None
        obs, rewards, *_ = env.step({a: rng.uniform(-1, 1, 2) for a in env.agents})
        if not all(math.isfinite(r) for r in rewards.values()):
            return "non-finite reward"
    return None


def try_configs(count: int, rng: np.random.Generator, outcomes: collections.Counter, bugs: list) -> None:
    for _ in range(count):
        names = list(rng.choice(FIELDS, size=int(rng.integers(1, 4)), replace=False))
        changes = {name: value_for(name, rng) for name in names}
        scenario = str(rng.choice(["four_nodes_10", "one_node_4", "dense_20", "square_10"]))
        try:
            env = swarm_env.parallel_env(scenario, **changes)
            problem = run_validly(env, rng)
        except ValueError as exc:
            if any(name in str(exc) for name in FIELDS):
                outcomes["config: clear error"] += 1
            else:
                outcomes["config: unclear error"] += 1
                bugs.append(("unclear", scenario, changes, str(exc)))
            continue
        except Exception as exc:  # noqa: BLE001 - counting what breaks is the point
            outcomes["config: crash"] += 1
            bugs.append(("crash", scenario, changes, f"{type(exc).__name__}: {exc}"))
            continue
        if problem:
            outcomes["config: invalid run"] += 1
            bugs.append(("invalid", scenario, changes, problem))
        else:
            outcomes["config: ran validly"] += 1


BAD_ACTIONS = [np.array([math.nan, 0.0]), np.array([0.0, math.inf]), np.zeros(3), np.zeros((2, 1)), None, "fast",
               [0.1], 5.0, np.array([1e300, -1e300]), np.array(["a", "b"]), np.array([0.5, 0.5], np.float16)]


def try_actions(count: int, rng: np.random.Generator, outcomes: collections.Counter, bugs: list) -> None:
    env = swarm_env.parallel_env(max_cycles=1_000_000)
    env.reset(seed=0)
    for _ in range(count):
        actions = {a: rng.uniform(-1.5, 1.5, 2) for a in env.agents}
        for _ in range(int(rng.integers(1, 4))):
            actions[f"robot_{rng.integers(10)}"] = BAD_ACTIONS[rng.integers(len(BAD_ACTIONS))]
        if rng.random() < 0.2:
            actions.pop("robot_0", None)
        if rng.random() < 0.2:
            actions["robot_99"] = np.zeros(2)
        before = env.state().copy()
        try:
            obs, *_ = env.step(actions)
        except ValueError as exc:
            unchanged = np.array_equal(before, env.state())
            if ("robot_" in str(exc) or "action" in str(exc)) and unchanged:
                outcomes["action: clear error"] += 1
            else:
                outcomes["action: unclear error or state changed"] += 1
                bugs.append(("action", actions, str(exc)))
            continue
        except Exception as exc:  # noqa: BLE001
            outcomes["action: crash"] += 1
            bugs.append(("action crash", actions, f"{type(exc).__name__}: {exc}"))
            continue
        space = env.observation_space("robot_0")
        ok = all(space.contains(o) for o in obs.values()) and env.state_space.contains(env.state())
        outcomes["action: ran validly" if ok else "action: invalid run"] += 1


CLI_CASES = [
    ["swarm-eval", "--policy", "nonexistent"], ["swarm-eval", "--policy", "ppo:/nowhere/model.zip"],
    ["swarm-eval", "--policy", "zero", "--episodes", "0"], ["swarm-eval", "--policy", "zero", "--workers", "-1"],
    ["swarm-eval", "--policy", "zero", "--scenario", "moon"], ["swarm-eval", "--policy", "zero", "--set", "noise=maybe"],
    ["swarm-eval", "--policy", "zero", "--set", "dt_s=2.0"], ["swarm-eval", "--policy", "zero", "--set", "n_robots=1000000"],
    ["swarm-eval", "--policy", "zero", "--set", "bogus=1"], ["swarm-eval", "--policy", "zero", "--set", "=3"],
    ["swarm-eval", "--policy", "zero@max_cycles=-5"], ["swarm-eval", "--policy", "zero", "--json", "/proc/x.json"],
    ["swarm-eval", "--policy", "zero", "--gif", "out.png"], ["swarm-eval", "--policy", "zero", "--seed", "-3"],
    ["swarm-eval", "paper", "--json", "/proc/p.json"], ["swarm-eval", "paper", "--json", "p.json", "--proposed", "nope"],
    ["swarm-train", "--out", "/tmp/hostile-run", "--hp", "ppo.gamma=2"],
    ["swarm-train", "--out", "/tmp/hostile-run", "--hp", "ppo.n_steps=0"],
    ["swarm-train", "--out", "/tmp/hostile-run", "--hp", "nope.key=1"],
    ["swarm-train", "--out", "/tmp/hostile-run", "--set", "max_speed_mps=5"],
    ["swarm-train", "--out", "/tmp/hostile-run", "--timesteps", "0"],
    ["swarm-train", "--out", "/tmp/hostile-run", "--n-envs", "0"],
    ["swarm-train", "--out", "/tmp/hostile-run", "--mix", "moon"],
    ["swarm-train", "--out", "/tmp/hostile-run", "--resume"],
    ["swarm-train", "--out", "/tmp/hostile-run", "--resume", "--overwrite"],
    ["swarm-train", "--out", "/tmp/hostile-run", "--init-from", "/nowhere"],
    ["swarm-tracking", "--episodes", "0"], ["swarm-tracking", "--uncertainties", "2"],
    ["swarm-tracking", "--trajectories", "spiral"], ["swarm-tracking", "--settle-s", "100"],
]


def try_cli(outcomes: collections.Counter, bugs: list) -> None:
    bin_dir = Path(sys.executable).parent
    for case in CLI_CASES:
        result = subprocess.run([str(bin_dir / case[0]), *case[1:]], capture_output=True, text=True, timeout=300)
        lines = [line for line in result.stderr.strip().splitlines() if not line.startswith("usage:") and line.strip()
                 and not line.startswith("  ") and not line.startswith("[")]
        clear = result.returncode == 2 and "Traceback" not in result.stderr and len(lines) == 1
        outcomes["cli: clear error" if clear else "cli: unclear"] += 1
        if not clear:
            bugs.append(("cli", case, result.returncode, result.stderr[-400:]))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--configs", type=int, default=500)
    parser.add_argument("--actions", type=int, default=200)
    parser.add_argument("--cli", action="store_true")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    outcomes: collections.Counter = collections.Counter()
    bugs: list = []
    try_configs(args.configs, rng, outcomes, bugs)
    try_actions(args.actions, rng, outcomes, bugs)
    if args.cli:
        try_cli(outcomes, bugs)
    for key in sorted(outcomes):
        print(f"{key:40s} {outcomes[key]:5d}")
    print(f"{'inputs':40s} {sum(outcomes.values()):5d}")
    for bug in bugs[:30]:
        print("BUG", bug)
    return 1 if bugs else 0


if __name__ == "__main__":
    sys.exit(main())
