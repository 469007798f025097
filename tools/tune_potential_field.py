"""A declared Optuna search for the ``potential-field@tuned`` gains (issue 31 item 5), tuning seeds only.

The study (declared here, before any result; v1, 60 trials over 13 fields on 40 + 40 episodes and
3 tracking seeds per trial, was stopped after one trial: on the loaded machine a trial took
minutes of wall time): TPE (seed 0) over :data:`SEARCH_SPACE`, a fixed
budget of :data:`N_TRIALS` trials (the first two enqueued: the default gains and the default gains
at the full cruise speed), a median pruner on the staged loss, and every episode on the tuning
seeds 1000-1999 (:data:`EVAL_SEEDS`, :data:`TRACK_SEEDS`).  Each trial is scored in stages, the
loss reported after each (the pruner compares trials at the same stage):

0. ``potential-field[gains]`` on ``four_nodes_10``, default noise, seeds 1000-1015;
1. the same on 1016-1031 (the loss now over all 32);
2. ``+cbf`` (default filter gains) on the same 32 seeds;
3. the moving formation (``moving_four_nodes_10``, dynamic model, adaptive low level, u = 0.2,
   d = 0.3, alternating, 60 s scored over 30-60 s as ``swarm-tracking``), seeds 1000-1001.

Loss (:func:`loss`; lower is better): the goals of item 5 as penalties with a margin
(``10 max(0, 0.95 - settled) + 100 max(0, deviation - 0.025 m)``), then the contacts
(``0.1 x`` unfiltered contacts per episode ``+`` contacts per episode with ``+cbf``), the
filtered deviation above 3 cm (``20 max(0, dev_cbf - 0.03 m)``) and the tracking error
(``error % of L / 50``).  The storage is resumable (an sqlite file outside the repository):
rerunning continues the study up to the budget.  Usage::

    PYTHONPATH=$PWD nice -n 10 python tools/tune_potential_field.py --storage /work/tuned_study/pf.db
    PYTHONPATH=$PWD python tools/tune_potential_field.py --storage /work/tuned_study/pf.db --report record.json
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

STUDY_NAME = "potential-field-tuned-v2"
N_TRIALS = 40
"""The trial budget (the enqueued start points included; trials abandoned by a killed worker are not counted).

Run with two worker processes on one storage (``--worker 0`` and ``--worker 1``; each: the loop
below), nice -n 10.  Trial 3 repeats trial 2: both workers first ran with sampler seed 0.  After
trial 3 three hand-picked points were enqueued (:data:`ENQUEUED_LATER`, from probes on seeds
1000-1023: the cruise speed dominates settling)."""
SAMPLER_SEED = 0
EVAL_SEEDS = (tuple(range(1000, 1016)), tuple(range(1016, 1032)))
"""``four_nodes_10`` seeds of stage 0 and stage 1 (tuning range)."""
TRACK_SEEDS = (1000, 1001)
"""Moving-formation seeds of stage 3 (tuning range)."""
SEARCH_SPACE: dict[str, tuple[float, float, bool]] = {
    "cruise_speed_mps": (0.08, 0.20, False),
    "park_in_m": (0.008, 0.03, False),
    "park_gap_m": (0.005, 0.04, False),  # park_out_m = park_in_m + park_gap_m
    "k_theta": (0.3, 1.0, False),
    "ghost_gain_per_m": (1.0, 6.0, True),
    "repulsion_gain": (0.3, 3.0, True),
    "influence_frac": (0.5, 1.0, False),
    "clearance_m": (0.10, 0.15, False),
    "lookahead_m": (0.02, 0.10, False),
    "tracker_weight": (0.1, 0.6, False),
    "feedforward_park_gain_per_s": (0.2, 2.0, True),
}
"""(low, high, log) of each searched field; ``caution`` (on/off, start in 0.2-0.4 m) is searched too."""


def loss(stats: dict[str, float]) -> float:
    """The declared loss of the stats known so far (missing stages add nothing)."""
    value = 10.0 * max(0.0, 0.95 - stats["settled"]) + 100.0 * max(0.0, stats["deviation_m"] - 0.025)
    value += 0.1 * stats["contacts"]
    if "cbf_contacts" in stats:
        value += stats["cbf_contacts"] + 20.0 * max(0.0, stats["cbf_deviation_m"] - 0.03)
    if "track_pct" in stats:
        value += stats["track_pct"] / 50.0
    return value


def gains_of(params: dict[str, Any]) -> dict[str, Any]:
    """The ``PotentialFieldGains`` fields of a trial's parameters."""
    fields = {k: v for k, v in params.items() if k in SEARCH_SPACE and k != "park_gap_m"}
    if "park_in_m" in params:
        fields["park_out_m"] = params["park_in_m"] + params["park_gap_m"]
    if params.get("caution", False):
        fields["caution_start_m"] = params["caution_start_m"]
    return fields


def _episodes(spec: str, seeds: tuple[int, ...]) -> dict[str, float]:
    from experiments.configs import build_config
    from experiments.policies import run_episodes

    results = run_episodes(build_config("four_nodes_10", []), spec, list(seeds))
    s = [r.summary for r in results]
    return {
        "settled": float(np.mean([x.converged for x in s])),
        "deviation_m": float(np.mean([x.deviation_m for x in s])),
        "contacts": float(np.mean([x.collisions for x in s])),
    }


def _mean_of(parts: list[tuple[int, dict[str, float]]]) -> dict[str, float]:
    total = sum(n for n, _ in parts)
    return {k: sum(n * p[k] for n, p in parts) / total for k in parts[0][1]}


def track_pct(spec: str, seed: int) -> float:
    """RMS moving-formation error, % of L, as ``swarm-tracking``'s worst formation cell (u 0.2, d 0.3, adaptive)."""
    from experiments.tracking import episodes as tracking

    return float(tracking.run_formation(0.2, 0.3, "adaptive", seed, controller=spec)["error_pct"])


def objective(trial: Any) -> float:
    import optuna
    from experiments.policies import gains_spec

    params: dict[str, Any] = {}
    for name, (low, high, log) in SEARCH_SPACE.items():
        params[name] = trial.suggest_float(name, low, high, log=log)
    params["caution"] = trial.suggest_categorical("caution", [False, True])
    if params["caution"]:
        params["caution_start_m"] = trial.suggest_float("caution_start_m", 0.2, 0.4)
    spec = gains_spec("potential-field", **gains_of(params))
    trial.set_user_attr("spec", spec)
    parts = []
    stats: dict[str, float] = {}
    for stage, seeds in enumerate(EVAL_SEEDS):
        parts.append((len(seeds), _episodes(spec, seeds)))
        stats = _mean_of(parts)
        trial.report(loss(stats), stage)
        if trial.should_prune():
            trial.set_user_attr("stats", stats)
            raise optuna.TrialPruned()
    all_seeds = tuple(s for seeds in EVAL_SEEDS for s in seeds)
    filtered = _episodes(spec + "+cbf", all_seeds)
    stats.update(cbf_contacts=filtered["contacts"], cbf_deviation_m=filtered["deviation_m"], cbf_settled=filtered["settled"])
    trial.report(loss(stats), 2)
    if trial.should_prune():
        trial.set_user_attr("stats", stats)
        raise optuna.TrialPruned()
    stats["track_pct"] = float(np.mean([track_pct(spec, seed) for seed in TRACK_SEEDS]))
    trial.set_user_attr("stats", stats)
    return loss(stats)


DEFAULT_START = {
    "cruise_speed_mps": 0.10, "park_in_m": 0.02, "park_gap_m": 0.02, "k_theta": 0.5,
    "ghost_gain_per_m": 2.0, "repulsion_gain": 1.0, "influence_frac": 0.8,
    "clearance_m": 0.12, "lookahead_m": 0.05, "tracker_weight": 0.3, "feedforward_park_gain_per_s": 0.5, "caution": False,
}
"""The default gains as a point of the search space (enqueued first), and again at cruise 0.2 m/s."""


ENQUEUED_LATER = (
    {"cruise_speed_mps": 0.20, "k_theta": 0.8},
    {"cruise_speed_mps": 0.20, "ghost_gain_per_m": 4.0, "feedforward_park_gain_per_s": 1.5, "tracker_weight": 0.4},
    {"cruise_speed_mps": 0.20, "park_in_m": 0.015, "park_gap_m": 0.015},
)
"""Changes to :data:`DEFAULT_START` enqueued by hand after trial 3 (``study.enqueue_trial``)."""


def study(storage: str, worker: int = 0) -> Any:
    import optuna

    # one seed per worker: two samplers of one seed would propose the same trials
    sampler = optuna.samplers.TPESampler(seed=SAMPLER_SEED + worker, n_startup_trials=12)
    pruner = optuna.pruners.MedianPruner(n_startup_trials=8, n_warmup_steps=0)
    s = optuna.create_study(study_name=STUDY_NAME, storage=storage, sampler=sampler, pruner=pruner,
                            direction="minimize", load_if_exists=True)
    if not s.trials:
        s.enqueue_trial(DEFAULT_START)
        s.enqueue_trial({**DEFAULT_START, "cruise_speed_mps": 0.20})
    return s


def record(s: Any) -> dict[str, Any]:
    """The search record: the declaration, every trial, the best one."""
    import optuna

    trials = [
        {"number": t.number, "state": t.state.name, "loss": t.value, "params": t.params,
         "spec": t.user_attrs.get("spec"), "stats": t.user_attrs.get("stats"),
         "cpu_s": t.user_attrs.get("cpu_s")}
        for t in s.trials
    ]
    complete = [t for t in s.trials if t.state == optuna.trial.TrialState.COMPLETE]
    best = min(complete, key=lambda t: t.value) if complete else None
    return {
        "study": STUDY_NAME, "sampler": f"TPE seed {SAMPLER_SEED} (+ worker index), 12 startup trials",
        "pruner": "median, 8 startup trials, after each stage", "budget_trials": N_TRIALS,
        "eval_seeds": [min(EVAL_SEEDS[0]), max(EVAL_SEEDS[-1])], "track_seeds": list(TRACK_SEEDS),
        "search_space": {k: list(v) for k, v in SEARCH_SPACE.items()} | {"caution_start_m": [0.2, 0.4, False]},
        "loss": loss.__doc__ + " " + (__doc__ or "").split("Loss (")[1].split("The storage")[0].strip(),
        "n_complete": len(complete),
        "n_pruned": sum(t.state == optuna.trial.TrialState.PRUNED for t in s.trials),
        "cpu_s_total": sum(t.user_attrs.get("cpu_s", 0.0) for t in s.trials),
        "best": None if best is None else {"number": best.number, "loss": best.value, "spec": best.user_attrs["spec"],
                                            "gains": gains_of(best.params), "stats": best.user_attrs["stats"]},
        "trials": trials,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--storage", required=True, help="sqlite file of the study (outside the repository)")
    parser.add_argument("--report", help="write the search record (JSON) and stop")
    parser.add_argument("--worker", type=int, default=0, help="worker index K of this process: its sampler's seed is 0 + K")
    args = parser.parse_args(argv)
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    path = Path(args.storage)
    path.parent.mkdir(parents=True, exist_ok=True)
    s = study(f"sqlite:///{path.resolve()}", args.worker)
    if args.report:
        Path(args.report).write_text(json.dumps(record(s), indent=1, default=float) + "\n")
        return 0
    while (done := len([t for t in s.trials if t.state.is_finished()])) < N_TRIALS:
        start = time.process_time()
        trial = s.ask()
        try:
            value = objective(trial)
            trial.set_user_attr("cpu_s", time.process_time() - start)
            s.tell(trial, value)
            state = f"loss {value:.3f}"
        except optuna.TrialPruned:
            trial.set_user_attr("cpu_s", time.process_time() - start)
            s.tell(trial, state=optuna.trial.TrialState.PRUNED)
            state = "pruned"
        best = s.best_value if any(t.state == optuna.trial.TrialState.COMPLETE for t in s.trials) else math.nan
        print(f"[{done + 1}/{N_TRIALS}] trial {trial.number}: {state} ({time.process_time() - start:.0f} CPU-s); "
              f"best {best:.3f}; {trial.user_attrs.get('stats')}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
