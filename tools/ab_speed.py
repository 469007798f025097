"""CPU time per step of this checkout against another one, in one process, in alternating turns.

Usage::

    git worktree add /tmp/base main        # or any checkout of the code to compare against
    PYTHONPATH=. python tools/ab_speed.py --base /tmp/base --work single10 --rounds 40 --steps 30
    PYTHONPATH=. python tools/ab_speed.py --base /tmp/base --work vec256 --rounds 10 --steps 3

The base checkout's ``swarm_env`` is copied under another package name (``swarm_env_ab_base``,
in a temporary directory) so that both versions load in one process; their envs then step in
turns of ``--steps`` steps, alternating which goes first, and each turn's CPU time
(``time.process_time``) is one sample.  On a loaded machine the two versions see the same load
within a turn, so the median of the per-turn ratios (new / base) is far steadier than rates
measured minutes apart.  ``--work``: ``singleN`` (one PettingZoo env of N robots, MPE2's
``simple_formation_v2`` with as many agents in the same turns when N <= 100 and ``mpe2`` is
installed) or ``vecM`` (``vector_env`` of M copies of ``--robots`` robots, 10 by default, on
the ``--physics`` path, ``exact`` by default; ``--sensing fast`` puts this checkout's envs on
that sensing path, the base's keep their default).  Random actions drawn
beforehand; the scenario is ``four_nodes_10`` scaled to N.
"""

from __future__ import annotations

import argparse
import importlib
import re
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Callable

import numpy as np

BASE_PACKAGE = "swarm_env_ab_base"


def load_base(checkout: Path, into: Path) -> Any:
    """The ``swarm_env`` package of ``checkout``, imported as :data:`BASE_PACKAGE` from a copy in ``into``."""
    source = checkout / "swarm_env"
    if not (source / "__init__.py").is_file():
        raise ValueError(f"--base {checkout} has no swarm_env package")
    target = into / BASE_PACKAGE
    shutil.copytree(source, target, ignore=shutil.ignore_patterns("__pycache__"))
    for path in target.glob("*.py"):
        text = path.read_text()
        # absolute imports of the package point at the copy (relative ones already do)
        text = re.sub(r"\bfrom swarm_env([ .])", rf"from {BASE_PACKAGE}\1", text)
        text = re.sub(r"^(\s*)import swarm_env$", rf"\1import {BASE_PACKAGE} as swarm_env", text, flags=re.M)
        path.write_text(text)
    sys.path.insert(0, str(into))
    return importlib.import_module(BASE_PACKAGE)


def env_stepper(env: Any, seed: int = 0) -> Callable[[], None]:
    """One step of the reset parallel env under a pool of random actions (a new episode when one ends)."""
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    agents = list(env.agents)
    spaces = [env.action_space(a) for a in agents]
    pool = [{a: rng.uniform(s.low, s.high).astype(s.dtype) for a, s in zip(agents, spaces)} for _ in range(64)]
    count = [0]

    def step() -> None:
        if not env.agents:
            env.reset()
        env.step(pool[count[0] % 64])
        count[0] += 1

    return step


def vector_stepper(package: Any, copies: int, robots: int = 10, physics: str = "exact",
                   overrides: dict | None = None, sensing: str = "exact") -> Callable[[], None]:
    """One step of ``copies`` copies under a pool of random actions (ended copies reset first)."""
    extra = {} if physics == "exact" else {"physics": physics}  # a base from before the option takes the default
    if sensing != "exact":
        extra["sensing"] = sensing
    venv = package.vector_env("four_nodes_10", n_envs=copies, n_robots=robots, **extra, **(overrides or {}))
    venv.reset(seed=0)
    pool = np.random.default_rng(0).uniform(-1.0, 1.0, (8, copies, robots, 2)).astype(np.float32)
    count = [0]

    def step() -> None:
        ended = venv.ended
        if ended.any():
            venv.reset(copies=np.flatnonzero(ended))
        venv.step(pool[count[0] % 8])
        count[0] += 1

    return step


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--base", type=Path, required=True, help="checkout to compare against (holds swarm_env/)")
    parser.add_argument("--work", default="single10", help="singleN or vecM")
    parser.add_argument("--rounds", type=int, default=30, help="turns of each version")
    parser.add_argument("--steps", type=int, default=20, help="steps per turn")
    parser.add_argument("--robots", type=int, default=10, help="robots per copy of vecM")
    parser.add_argument("--physics", default="exact", help="vector_env physics path of vecM (exact, shared, shared_force)")
    parser.add_argument("--sensing", default="exact",
                        help="vector_env sensing path of this checkout's vecM (exact, fast); the base keeps its default")
    parser.add_argument("--set", action="append", default=[], metavar="FIELD=VALUE",
                        help="a config override of both versions' envs (YAML value), e.g. radio_mac=aloha; repeatable")
    args = parser.parse_args(argv)
    match = re.fullmatch(r"(single|vec)(\d+)", args.work)
    if match is None or int(match.group(2)) < 1:
        raise SystemExit(f"--work {args.work!r} is invalid: singleN or vecM with N, M >= 1")
    if args.rounds < 2 or args.steps < 1:
        raise SystemExit("--rounds must be >= 2 and --steps >= 1")
    import swarm_env
    from swarm_env.config import parse_assignment  # the one reading of KEY=VALUE

    try:
        overrides = dict(parse_assignment(item) for item in args.set)
    except ValueError as exc:
        raise SystemExit(f"--set: {exc}") from None

    with tempfile.TemporaryDirectory() as scratch:
        base = load_base(args.base.resolve(), Path(scratch))
        kind, size = match.group(1), int(match.group(2))
        packages = {"base": base, "new": swarm_env}
        if kind == "single":
            steppers = {name: env_stepper(p.parallel_env("four_nodes_10", n_robots=size, **overrides)) for name, p in packages.items()}
            if size <= 100:
                try:
                    from mpe2 import simple_formation_v2
                except ImportError:
                    pass
                else:
                    steppers["mpe2"] = env_stepper(
                        simple_formation_v2.parallel_env(N=size, continuous_actions=True, max_cycles=100)
                    )
        else:
            steppers = {name: vector_stepper(p, size, args.robots, args.physics, overrides,
                                             args.sensing if name == "new" else "exact")
                        for name, p in packages.items()}
        for step in steppers.values():  # warm-up: caches, first allocations
            for _ in range(3):
                step()
        times: dict[str, list[float]] = {name: [] for name in steppers}
        for turn in range(args.rounds):
            names = list(steppers) if turn % 2 == 0 else list(reversed(steppers))
            for name in names:
                step = steppers[name]
                start = time.process_time()
                for _ in range(args.steps):
                    step()
                times[name].append((time.process_time() - start) / args.steps)
    ratios = [new / old for new, old in zip(times["new"], times["base"])]
    low, _, high = statistics.quantiles(ratios, n=4)
    best = ", ".join(f"{name} {min(values) * 1e6:,.1f}" for name, values in times.items())
    line = (f"{args.work}: new / base CPU time per step, median {statistics.median(ratios):.3f} "
            f"[quartiles {low:.3f}, {high:.3f}] over {args.rounds} turns of {args.steps} steps; "
            f"best us per step: {best}")
    if "mpe2" in times:
        against = {name: statistics.median(m / o for m, o in zip(times["mpe2"], times[name])) for name in ("base", "new")}
        line += f"; MPE2 / ours (median per turn): base {against['base']:.2f}x, new {against['new']:.2f}x"
    print(line)


if __name__ == "__main__":
    main()
