"""The machine hours of a declared study (issue 33: "Say the study's total machine hours up front"),
from short runs of its own methods on this machine.

Usage::

    nice -n 10 python tools/study_hours.py [--spec experiments/grids/study_v2.yml] [--timesteps 256000] \\
        [--json out/study_hours.json] [--reuse earlier.json]

Each method of the study runs once for ``--timesteps`` robot-steps with the study's own arguments
(its track, reward, memory, warm start; the declared defaults in place of tuned values, which do
not exist yet), evaluated once at the end on ``eval.episodes`` of the study's selection seeds.
The tool reads the process's CPU time (user + system, ``resource.getrusage`` of the child) and
splits it by the run's ``timing.yml`` wall shares into: the training loop per robot-step, one
evaluation, and the rest (start-up, behaviour cloning).  CPU seconds rather than wall seconds:
with ``--torch-threads 1`` and no env workers a run uses one core, so its CPU time is its wall
time on an otherwise idle core, whatever else the machine runs while it is measured.

A study run then costs ``steps x loop + evaluations x evaluation + rest``, between the stop rule's
``min_timesteps`` and the cap ``training.robot_steps``; the ablation's cells run to their budgets;
each swarm-tune search (training/searches/*.yml) is ``n_trials`` trials of ``trial_timesteps``
(no pruning: an upper bound).  Core hours: two runners (``swarm-eval study run`` twice, the run
locks keep them apart) share a 2-core machine's wall clock.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from experiments.study import DEFAULT_STUDY_V2, ablation_study, load_study, train_command  # noqa: E402

SEARCHES = Path(__file__).resolve().parent.parent / "training" / "searches"


def _strip(args: list[str], flag: str, takes_value: bool = True) -> list[str]:
    out, skip = [], False
    for k, arg in enumerate(args):
        if skip:
            skip = False
            continue
        if arg == flag:
            skip = takes_value
            continue
        out.append(arg)
    return out


def _hp_key(value: str) -> str:
    return value.partition("=")[0]


def measure(study: Any, method: Any, timesteps: int, folder: Path) -> dict[str, Any]:
    """One short run of ``method``: CPU seconds per robot-step of the loop, per evaluation, and the rest."""
    track = study.tracks[0]
    args = train_command(study, track, method, 0, folder)
    args = _strip(_strip(args, "--tuned-from"), "--timesteps")
    # drop the study's evaluation schedule and stop rule: one evaluation, at the end
    kept, k = [], 0
    while k < len(args):
        if args[k] == "--hp" and _hp_key(args[k + 1]) in ("eval.freq_timesteps", "eval.stop_rule"):
            k += 2
            continue
        kept.append(args[k])
        k += 1
    command = [sys.executable, "-m", "training.train", *kept, "--timesteps", str(timesteps),
               "--hp", f"eval.freq_timesteps={timesteps}", "--no-tb", "--checkpoint-every", "0"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.time()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    wall = time.time() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    out = Path(kept[kept.index("--out") + 1])
    timing = yaml.safe_load((out / "timing.yml").read_text())
    evaluations = len(yaml.safe_load((out / "evaluations.yml").read_text())["evaluations"])
    share = cpu / max(timing["wall_time_s"], 1e-9)  # CPU seconds per wall second of this run
    loop_cpu = (timing["learn_wall_s"] - timing["eval_time_s"]) * share
    eval_cpu = timing["eval_time_s"] * share / max(evaluations, 1)
    return {"method": method.name, "timesteps": timesteps, "cpu_s": round(cpu, 1), "wall_s": round(wall, 1),
            "load_1min": round(os.getloadavg()[0], 1), "evaluations": evaluations,
            "loop_cpu_s_per_mstep": round(loop_cpu / timesteps * 1e6, 1), "eval_cpu_s": round(eval_cpu, 1),
            "rest_cpu_s": round(max(cpu - loop_cpu - eval_cpu * evaluations, 0.0), 1),
            "eval_episodes": int(timing.get("eval_episodes", 0) or 0)}


def run_hours(rate: dict[str, Any], steps: int, every: int) -> float:
    """Hours of one run of ``steps`` robot-steps evaluated every ``every`` (and at the end)."""
    evaluations = math.ceil(steps / every)
    return (steps * rate["loop_cpu_s_per_mstep"] / 1e6 + evaluations * rate["eval_cpu_s"] + rate["rest_cpu_s"]) / 3600


def estimate(study: Any, rates: dict[str, dict[str, Any]]) -> dict[str, Any]:
    rows, low_total, high_total = [], 0.0, 0.0
    for method in study.methods:
        rate = rates[method.name]
        rule = study.method_stop_rule(method)
        low_steps = rule["min_timesteps"] if rule else study.budget(method)
        low = run_hours(rate, low_steps, study.eval_every_robot_steps) * len(study.train_seeds)
        high = run_hours(rate, study.budget(method), study.eval_every_robot_steps) * len(study.train_seeds)
        rows.append({"method": method.name, "runs": len(study.train_seeds), "hours_at_min": round(low, 1),
                     "hours_at_cap": round(high, 1), "one_run_hours_at_cap": round(high / len(study.train_seeds), 2)})
        low_total += low
        high_total += high
    result: dict[str, Any] = {"methods": rows, "study_hours_min": round(low_total, 1), "study_hours_cap": round(high_total, 1)}
    if study.ablation is not None:
        cells = ablation_study(study)
        base = rates[study.ablation["method"]]
        hours = sum(run_hours(base, cells.budget(m), cells.eval_every_robot_steps) for m in cells.methods)
        result["ablation_hours"] = round(hours * len(cells.train_seeds), 1)
    searches = {}
    for path in sorted(SEARCHES.glob("*.yml")):
        search = yaml.safe_load(path.read_text())
        rate = rates.get(search["method"])
        if rate is None:
            continue
        trial = run_hours(rate, int(search["trial_timesteps"]), int(search["fixed"]["eval.freq_timesteps"]))
        searches[path.name] = round(trial * int(search["n_trials"]), 1)
    result["search_hours_upper"] = searches
    return result


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spec", type=Path, default=DEFAULT_STUDY_V2)
    parser.add_argument("--timesteps", type=int, default=256_000)
    parser.add_argument("--only", action="append", default=[], metavar="METHOD")
    parser.add_argument("--json", type=Path, default=None)
    parser.add_argument("--reuse", type=Path, default=None, metavar="JSON",
                        help="an earlier --json: keep its methods' rates, measure only the others")
    args = parser.parse_args(argv)
    study = load_study(args.spec)
    rates = json.loads(args.reuse.read_text())["rates"] if args.reuse is not None else {}
    methods = [study.method(name) for name in args.only] if args.only else list(study.methods)
    methods = [m for m in methods if m.name not in rates]
    with tempfile.TemporaryDirectory(prefix="study_hours_") as tmp:
        for method in methods:
            rates[method.name] = rate = measure(study, method, args.timesteps, Path(tmp))
            print(json.dumps(rate), flush=True)
    result = {"spec": str(args.spec), "rates": rates,
              **(estimate(study, rates) if len(rates) == len(study.methods) else {})}
    print(yaml.safe_dump(result, sort_keys=False))
    if args.json is not None:
        args.json.write_text(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
