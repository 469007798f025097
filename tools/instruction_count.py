"""Machine instructions per env step, counted by valgrind's callgrind: a load-independent A/B.

On a shared machine CPU time per step moves by tens of per cent with the load, so savings of a
few per cent hide in the noise of even alternating turns (``tools/ab_speed.py``).  The number of
instructions a step executes does not depend on the load.  Each checkout runs the workload once
under callgrind (``PYTHONHASHSEED=0``), which collects only inside ``operator.call`` (its
``--toggle-collect``): the counted steps run through it, the set-up and a few warm-up steps do
not, so the profile holds the steps alone.  Usage::

    PYTHONPATH=. python tools/instruction_count.py --work single10 --steps 300 --base /tmp/base
    PYTHONPATH=. python tools/instruction_count.py --work vec256 --steps 12 --base /tmp/base --breakdown

``--work``: ``single10`` (one ``parallel_env()`` of ``four_nodes_10``, random actions) or
``vecM`` (``vector_env`` of M copies of 10 robots on ``--physics``, ``shared_force`` by
default).  ``--base`` (repeatable) adds checkouts (folders holding ``swarm_env/``) to compare
with this one.  ``--config FIELD=VALUE`` (repeatable) overrides the env's config, e.g.
``--config radio_mac=tdma`` for the shared radio channel.  ``--breakdown`` sorts each step's instructions by where they run (numpy's
dispatch and allocation, the Python interpreter, numpy's inner loops, libm, pymunk, ...), from
``callgrind_annotate``'s per-function counts.  Needs ``valgrind`` (with ``callgrind_annotate``);
a run takes 50-100 times the workload's own time.

``--frozen-heap`` freezes Python's garbage-collector heap after the warm-up (``gc.collect();
gc.freeze()``).  A large swarm's set-up leaves hundreds of thousands of collector-tracked objects
(pymunk's bodies, shapes and joints) whose first full collection comes some tens of steps after
a reset; without the flag it may land in one checkout's counted steps and not the other's (about
10 % of four counted steps at 1,000 robots), which says nothing about the code compared.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path


ROOT = Path(__file__).resolve().parent.parent

WORKLOAD = r"""
import operator
import sys
import numpy as np
import swarm_env
import json
work, physics, steps = sys.argv[1], sys.argv[2], int(sys.argv[3])
overrides = json.loads(sys.argv[4])
frozen_heap = len(sys.argv) > 5 and sys.argv[5] == "frozen"
if work.startswith("single"):
    env = swarm_env.parallel_env("four_nodes_10", n_robots=int(work[6:]), **overrides)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    pool = [{a: rng.uniform(-1, 1, 2).astype(np.float32) for a in env.possible_agents} for _ in range(16)]
    def step(i):
        if not env.agents:
            env.reset(seed=i)
        env.step(pool[i % 16])
    warm_up = 20
else:
    copies = int(work[3:])
    extra = {} if physics == "exact" else {"physics": physics}
    venv = swarm_env.vector_env("four_nodes_10", n_envs=copies, **extra, **overrides)
    venv.reset(seed=0)
    pool = np.random.default_rng(0).uniform(-1, 1, (8, copies, 10, 2))
    def step(i):
        if venv.ended.any():
            venv.reset(copies=np.flatnonzero(venv.ended))
        venv.step(pool[i % 8])
    warm_up = 3
for i in range(warm_up):
    step(i)
if frozen_heap:  # no full collection of the set-up's objects can land in the counted steps
    import gc
    gc.collect()
    gc.freeze()
for i in range(warm_up, warm_up + steps):
    operator.call(step, i)  # callgrind collects inside operator.call only
"""

CATEGORIES = (  # first match wins; matched against callgrind_annotate's "file:function [object]"
    ("pymunk (C)", r"Munk2D|chipmunk"),
    ("random draws", r"numpy/random|pcg64|random_standard"),
    ("libm (transcendentals)", r"libm\.so|e_atan2|e_pow|e_exp|e_log|s_sin|s_cos"),
    ("numpy inner loops and copies",
     r"memcpy|memset|memmove|(?:DOUBLE|FLOAT|BOOL|LONG|LONGLONG|CDOUBLE|INT|UINT|ULONG|UBYTE|BYTE)_\w+|sort"),
    ("numpy dispatch, allocation, indexing", r"numpy"),
    ("malloc and free", r"malloc|[^_]free\b|_int_free"),
    ("Python interpreter and objects", r"Python-3|libpython|pycore_|Include/"),
)


def callgrind(checkout: Path, work: str, physics: str, steps: int, out_file: Path, overrides: dict,
              frozen_heap: bool = False) -> int:
    """Instructions of ``steps`` steps of the workload; their profile is left in ``out_file``.
    ``frozen_heap``: the collector's heap is frozen after the warm-up (``gc.freeze``)."""
    command = ["valgrind", "--tool=callgrind", "--collect-atstart=no", "--toggle-collect=_operator_call",
               f"--callgrind-out-file={out_file}", sys.executable, "-c", WORKLOAD, work, physics, str(steps),
               json.dumps(overrides), "frozen" if frozen_heap else "live"]
    result = subprocess.run(command, **checkout_process(checkout), capture_output=True, text=True, check=False)
    match = re.search(r"Collected : (\d+)", result.stderr)
    if result.returncode != 0 or match is None or int(match.group(1)) == 0:
        raise SystemExit(f"callgrind failed for {checkout} ({work}, {steps} steps):\n{result.stderr[-2000:]}")
    return int(match.group(1))


def checkout_process(checkout: Path) -> dict:
    """The environment and working folder of a ``python -c`` workload that imports ``checkout``'s
    ``swarm_env``: ``-c`` puts the working folder first on ``sys.path`` (before ``PYTHONPATH``),
    so the workload runs inside the checkout, or every checkout would count the caller's code."""
    return {"env": {**os.environ, "PYTHONHASHSEED": "0", "PYTHONPATH": str(checkout)}, "cwd": str(checkout)}


def by_category(profile: Path) -> dict[str, int]:
    """Instructions of a callgrind profile by :data:`CATEGORIES` (exclusive per function)."""
    text = subprocess.run(["callgrind_annotate", "--threshold=100", str(profile)], capture_output=True,
                          text=True, check=True).stdout
    totals: dict[str, int] = {}
    listing = text.split("file:function", 1)[-1]
    for line in listing.splitlines():
        match = re.match(r"\s*([\d,]+)\s+\(", line)
        if match is None:
            continue
        name = category(line)
        totals[name] = totals.get(name, 0) + int(match.group(1).replace(",", ""))
    return totals


def category(line: str) -> str:
    """The :data:`CATEGORIES` label of one ``callgrind_annotate`` function line ("other" if none)."""
    return next((label for label, pattern in CATEGORIES if re.search(pattern, line)), "other")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--work", default="single10", help="single10 or vecM")
    parser.add_argument("--physics", default="shared_force", help="vector_env physics path of vecM")
    parser.add_argument("--steps", type=int, default=300, help="steps counted")
    parser.add_argument("--base", type=Path, action="append", default=[], help="a checkout to compare with (repeatable)")
    parser.add_argument("--config", action="append", default=[], metavar="FIELD=VALUE",
                        help="a config override of the env (repeatable), e.g. radio_mac=tdma")
    parser.add_argument("--breakdown", action="store_true", help="instructions per step by where they run")
    parser.add_argument("--frozen-heap", action="store_true",
                        help="freeze the garbage collector's heap after the warm-up (large swarms: see the docstring)")
    args = parser.parse_args(argv)
    if not re.fullmatch(r"single\d+|vec\d+", args.work):
        raise SystemExit(f"--work {args.work!r} is invalid: single10 or vecM")
    from swarm_env.config import parse_assignment  # the one reading of KEY=VALUE

    try:
        overrides = dict(parse_assignment(item) for item in args.config)
    except ValueError as exc:
        raise SystemExit(f"--config: {exc}") from None
    if args.steps < 1:
        raise SystemExit("--steps must be >= 1")
    if shutil.which("valgrind") is None or (args.breakdown and shutil.which("callgrind_annotate") is None):
        raise SystemExit("valgrind (and callgrind_annotate for --breakdown) must be installed")
    checkouts = {"this": ROOT, **{f"base {path}": path.resolve() for path in args.base}}
    for name, path in checkouts.items():
        if not (path / "swarm_env" / "__init__.py").is_file():
            raise SystemExit(f"{path} has no swarm_env package")
    per_step: dict[str, float] = {}
    with tempfile.TemporaryDirectory() as scratch:
        for name, path in checkouts.items():
            profile = Path(scratch) / f"{len(per_step)}.out"
            per_step[name] = callgrind(path, args.work, args.physics, args.steps, profile, overrides,
                                       args.frozen_heap) / args.steps
            print(f"{name}: {per_step[name]:,.0f} instructions per step ({args.work}, {args.steps} steps"
                  f"{''.join(f', {item}' for item in args.config)})")
            if args.breakdown:
                shares = by_category(profile)
                total = sum(shares.values())
                for label in sorted(shares, key=lambda key: -shares[key]):
                    print(f"    {label:40s} {100 * shares[label] / total:5.1f} %")
    for name in list(checkouts)[1:]:
        print(f"this / {name}: {per_step['this'] / per_step[name]:.4f}")


if __name__ == "__main__":
    main()
