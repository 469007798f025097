"""Checkpoint selection of ``swarm-train``, one definition for every backend: the evaluation
episodes of a policy on the selection seeds, the reference controller's budget on the same
seeds, the best-checkpoint rule and the ``evaluations.yml`` record.  It imports neither SB3 nor
torch: the SB3 callback (:class:`training.callbacks.TeamEval`), the BenchMARL one
(:class:`training.benchmarl_callbacks.SelectionCallback`) and the RLlib learner
(:class:`training.rllib_backend.RLlibLearner`: the final policy only) hand it a controller of
their policy.

The best-checkpoint rule (:data:`BEST_RULE`, :func:`checkpoint_key`): first stay within the
budget controller's safety events (near-misses + collisions per episode), then within its
distance budget, then lowest end deviation, ties broken by fewer near-misses.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Any

import numpy as np

import swarm_env
from swarm_env import SwarmConfig
from swarm_env.episodes import record_episodes
from swarm_env.metrics import EPISODE_METRICS, SCORED_METRICS

from .run_folder import RunFolder, config_label
from .stopping import StopRuleMet, parse_stop_rule, stop_verdict

__all__ = [
    "BEST_RULE",
    "DISTANCE_BUDGET_FACTOR",
    "ENERGY_TOTAL",
    "EVALUATIONS_FILE",
    "EVALUATION_OBSERVERS",
    "LOGGED_METRICS",
    "SCORE_WEIGHTS",
    "Selection",
    "budget_controller",
    "by_type_fields",
    "checkpoint_key",
    "evaluation_row",
    "logged_scalars",
    "no_budget",
    "policy_scores",
    "reference_budget",
    "row_key",
    "selection_score",
    "team_means",
]

EVALUATIONS_FILE = "evaluations.yml"
"""Run-folder record of the evaluations: ``rule``, ``budget`` and one row per evaluation."""

DISTANCE_BUDGET_FACTOR = 1.2
"""Distance budget of a checkpoint: this many times the reference controller's distance travelled."""

BEST_RULE = (
    "best = lexicographically smallest (excess, distance_excess, deviation_m, near_miss_events), "
    "excess = max(0, collisions - budget.collisions) + max(0, near_miss_events - budget.near_miss_events), "
    "distance_excess = max(0, distance_travelled_m - budget.distance_travelled_m), "
    "all means per episode over the eval seeds; budget = the reference controller on the same seeds "
    f"(distance: {DISTANCE_BUDGET_FACTOR} x its distance travelled)"
)

_ROW_METRICS = SCORED_METRICS
"""The mean team metrics of an evaluation row (:data:`swarm_env.metrics.SCORED_METRICS`)."""
_SAFETY_METRICS = ("collisions", "near_miss_events")
_BUDGET_METRICS = (*_SAFETY_METRICS, *(name for name in SCORED_METRICS if name not in _SAFETY_METRICS))
"""The budget's metrics in the order ``evaluations.yml`` writes them: the safety events first."""
LOGGED_METRICS = (*_ROW_METRICS, "excess_safety_events", "excess_distance_m")
"""The figures of each evaluation row that go to TensorBoard (SB3 and RLlib under ``eval/``, BenchMARL
``selection/``); with several robot types its values by type follow (:func:`logged_scalars`)."""
_SCORE_FIELDS = (*_ROW_METRICS, "min_separation_m")
"""The fields of :func:`policy_scores` for every config; a config of several robot types adds its by-type block."""
_PLAIN_ROW_FIELDS = frozenset(("timesteps", *_SCORE_FIELDS, "excess_safety_events", "excess_distance_m", "per_config",
                               "best"))
"""The fields of an ``evaluations.yml`` row of a homogeneous swarm: any other field is a value by type."""
ENERGY_TOTAL = "energy_j"
"""The team's energy, J: in the by-type block of a row, the total its ``energy_j_type_A`` sum to
(``collisions``, the total of ``collisions_type_A_B``, is a row metric anyway)."""


SCORE_WEIGHTS = (1e6, 1e3, 1.0)
"""Weights of :func:`selection_score`: per excess safety event (per episode), per metre of excess
distance, per metre of end deviation."""

EVALUATION_OBSERVERS: list[Callable[[dict[str, Any]], None]] = []
"""Called with every evaluation row once ``evaluations.yml`` holds it, by every backend's
:class:`Selection` (``swarm-tune`` reports it to its pruner there, and may raise to end the run)."""


def selection_score(row: dict[str, Any]) -> float:
    """One number (smaller is better) that orders evaluation rows as :data:`BEST_RULE` does, for
    an optimiser that needs a scalar (``swarm-tune``): :data:`SCORE_WEIGHTS` x (excess safety
    events, excess distance in m, end deviation in m).  It agrees with the rule's order while the
    deviations stay below 1000 m and distance excesses differ by more than 1 mm; the near-miss
    tie-break is left out."""
    w_safety, w_distance, w_deviation = SCORE_WEIGHTS
    return float(w_safety * row["excess_safety_events"] + w_distance * row["excess_distance_m"]
                 + w_deviation * row["deviation_m"])


def checkpoint_key(row: dict[str, float], budget: dict[str, float]) -> tuple[float, float, float, float]:
    """Sort key of an evaluation for the best checkpoint (smaller is better; see BEST_RULE).

    ``row`` and ``budget`` hold mean ``collisions``, ``near_miss_events`` and
    ``distance_travelled_m`` per episode; ``row`` also ``deviation_m``.  Excesses are rounded so
    that float noise in the means does not decide between equal ones.
    """
    excess = max(0.0, row["collisions"] - budget["collisions"]) + max(
        0.0, row["near_miss_events"] - budget["near_miss_events"]
    )
    distance_excess = max(0.0, row["distance_travelled_m"] - budget["distance_travelled_m"])
    return (round(excess, 9), round(distance_excess, 9), row["deviation_m"], row["near_miss_events"])


def _means(summaries: list[Any], names: tuple[str, ...]) -> dict[str, float]:
    """The mean of each named team metric over episode summaries, in the order named."""
    return {name: float(np.mean([EPISODE_METRICS[name].value(summary) for summary in summaries])) for name in names}


def team_means(teams: list[dict[str, Any]]) -> dict[str, float]:
    """The mean of each team metric over the episodes of ``teams`` (``infos[...]["team"]`` dicts,
    or one score per config of a mix) that report it, in the order the metrics first appear: with
    robot types the metrics by type (``collisions_type_A_B``, ``energy_j_type_A``, ``success_rate_type_A``) come after the
    team's, and a mix of configs averages each over the episodes of the configs that have it."""
    keys = list(dict.fromkeys(key for team in teams for key in team))
    return {key: float(np.mean([team[key] for team in teams if key in team])) for key in keys}


def _by_type_means(summaries: list[Any]) -> dict[str, float]:
    """With several robot types: :data:`ENERGY_TOTAL`, then the mean per episode of each metric by
    type (:func:`swarm_env.metrics.typed_episode_metrics`: ``collisions_type_A_B``,
    ``energy_j_type_A``, ``success_rate_type_A``); empty with one type (the episodes' summaries hold none)."""
    names = list(summaries[0].typed()) if summaries else []
    if not names:
        return {}
    return {ENERGY_TOTAL: float(np.mean([EPISODE_METRICS[ENERGY_TOTAL].value(s) for s in summaries])),
            **{name: float(np.mean([s.typed()[name] for s in summaries])) for name in names}}


def by_type_fields(row: dict[str, Any]) -> list[str]:
    """The fields of an ``evaluations.yml`` row that are values by robot type (its by-type block,
    :func:`policy_scores`), in the row's order; empty for a homogeneous swarm."""
    return [name for name in row if name not in _PLAIN_ROW_FIELDS]


def logged_scalars(row: dict[str, Any]) -> dict[str, float]:
    """The figures of an evaluation row that every backend logs, by name (the caller adds its
    prefix: ``eval/``, BenchMARL ``selection/``): :data:`LOGGED_METRICS`, then with several robot
    types the row's by-type block (:func:`by_type_fields`), under the names SB3's ``team/``
    scalars of the training episodes use."""
    return {name: row[name] for name in (*LOGGED_METRICS, *by_type_fields(row))}


def _summaries(config: SwarmConfig, controller: Any, seeds: list[int], label: str) -> list[Any]:
    """The team metrics of ``controller`` on ``seeds`` (stepped together when its rows are independent)."""
    return [r.summary for r in record_episodes(config, controller, seeds, label=label)]


def no_budget() -> dict[str, Any]:
    """The budget of a run without a reference controller: no safety events, any distance."""
    return {"collisions": 0.0, "near_miss_events": 0.0, "distance_travelled_m": math.inf,
            "source": "none (no reference controller)"}


def budget_controller(name: str | None, config: SwarmConfig) -> tuple[Any, str]:
    """The controller ``name`` (default ``potential-field``) built for ``config``, and its name;
    None for a name not in ``baselines.REGISTRY``."""
    from baselines import REGISTRY, make_controller

    name = name or "potential-field"
    if name not in REGISTRY:
        return None, name
    layout = swarm_env.obs_layout(config)
    return make_controller(name, layout, config), name


def reference_budget(config: SwarmConfig, name: str | None, seeds: list[int]) -> dict[str, Any]:
    """The budget of a checkpoint on ``config``: controller ``name``'s mean collisions,
    near-misses and deviation on ``seeds`` and :data:`DISTANCE_BUDGET_FACTOR` x its distance
    (``source``: its name); :func:`no_budget` for a controller that is not registered.  A
    discrete-action config is measured with continuous actions: the budget is the reference
    controller's own (its commands are continuous)."""
    if config.control.action_type == "discrete":
        config = config.with_overrides(action_type="continuous")
    controller, name = budget_controller(name, config)
    if controller is None:
        return no_budget()
    budget = _means(_summaries(config, controller, seeds, name), _BUDGET_METRICS)
    budget["distance_travelled_m"] *= DISTANCE_BUDGET_FACTOR
    return {**budget, "source": name}


def policy_scores(config: SwarmConfig, controller: Any, seeds: list[int], label: str) -> dict[str, float]:
    """Mean team metrics of a policy's (deterministic) ``controller`` on ``config``'s ``seeds``;
    with several robot types then the by-type block: the team's energy (J) and the means of the
    metrics by type, which sum to ``collisions`` and that energy (:func:`_by_type_means`)."""
    summaries = _summaries(config, controller, seeds, label)
    return {
        **_means(summaries, _ROW_METRICS),
        "min_separation_m": float(np.min([s.min_separation_m for s in summaries])),
        **_by_type_means(summaries),
    }


def evaluation_row(timesteps: int, scores: list[dict[str, float]], budgets: list[dict[str, Any]],
                   labels: list[str]) -> tuple[dict[str, Any], tuple]:
    """The ``evaluations.yml`` row of one evaluation (without ``best``) and its key: a mix is
    scored by its summed excesses over the configs' own budgets and mean deviation.  The scores'
    by-type blocks (several robot types) follow the excesses, each averaged over the configs that
    have it (:func:`team_means`); a homogeneous swarm's row has none."""
    keys = [checkpoint_key(score, budget) for score, budget in zip(scores, budgets)]
    row: dict[str, Any] = {"timesteps": int(timesteps)}
    for name in _ROW_METRICS:
        row[name] = sum(score[name] for score in scores) / len(scores)
    row["min_separation_m"] = min(score["min_separation_m"] for score in scores)
    key = (round(sum(k[0] for k in keys), 9), round(sum(k[1] for k in keys), 9), row["deviation_m"],
           row["near_miss_events"])
    row["excess_safety_events"], row["excess_distance_m"] = key[0], key[1]
    row.update(team_means([{name: value for name, value in score.items() if name not in _SCORE_FIELDS}
                           for score in scores]))
    if len(scores) > 1:
        row["per_config"] = {
            label: {**score, "excess_safety_events": k[0], "excess_distance_m": k[1]}
            for label, score, k in zip(labels, scores, keys)
        }
    return row, key


def row_key(row: dict[str, Any]) -> tuple:
    """The key of a written ``evaluations.yml`` row (as :func:`evaluation_row` computed it)."""
    return (row["excess_safety_events"], row["excess_distance_m"], row["deviation_m"], row["near_miss_events"])


class Selection:
    """The periodic evaluations of one run and its best checkpoint, kept in ``evaluations.yml``.

    ``eval_hp`` is the run's ``eval`` hyperparameters (``episodes``, ``seed``, ``budget_from``;
    ``freq_timesteps`` is the caller's to schedule); the budget controller is
    ``eval.budget_from``, else ``reference``, else ``potential-field``.  :meth:`evaluate` scores a
    policy, marks the row ``best`` when its key is the smallest so far (then calls the backend's
    ``save_best``) and rewrites ``evaluations.yml``; with ``eval.stop_rule`` set it then judges the
    rows by :func:`training.stopping.stop_verdict` (``stop``; :meth:`check_stop` raises).  ``eval_time_s`` is the time spent in the
    budget and the evaluations (saving the best checkpoint included).
    """

    def __init__(self, configs: list[SwarmConfig], folder: RunFolder, eval_hp: dict[str, Any],
                 reference: str | None) -> None:
        self.configs = list(configs)
        self.labels = [config_label(c) for c in configs]
        self.folder = folder
        self.seeds = [int(eval_hp["seed"]) + k for k in range(int(eval_hp["episodes"]))]
        self.budget_from = eval_hp.get("budget_from") or reference
        self.history: list[dict[str, Any]] = []
        self.best_key: tuple | None = None
        self.eval_time_s = 0.0
        self.budgets = [no_budget() for _ in configs]
        self.has_budget = False
        self.stop_rule = parse_stop_rule(eval_hp.get("stop_rule"))
        self.stop: dict[str, Any] | None = None  # the stopping rule's verdict once it stopped the run

    @property
    def budget(self) -> dict[str, Any]:
        """The budget as written to ``evaluations.yml``: one, or one per config of a mix."""
        return self.budgets[0] if len(self.configs) == 1 else dict(zip(self.labels, self.budgets))

    def restore(self) -> None:
        """Take the history, the best checkpoint's key and the budget from the run folder's
        ``evaluations.yml`` (a resumed run goes on judging against the same budget)."""
        record = RunFolder.read(self.folder.path).evaluations
        if record is None:
            return
        self.history = list(record.get("evaluations") or [])
        budget = record["budget"]
        self.budgets = [budget] if len(self.configs) == 1 else [budget[label] for label in self.labels]
        best = [row for row in self.history if row.get("best")]
        if best:
            self.best_key = row_key(best[-1])
        self.has_budget = True

    def compute_budget(self) -> None:
        """The budget of every config: the budget controller on the evaluation seeds."""
        start = time.perf_counter()
        self.budgets = [reference_budget(config, self.budget_from, self.seeds) for config in self.configs]
        self.has_budget = True
        self.eval_time_s += time.perf_counter() - start

    def evaluate(self, timesteps: int, controller_for: Callable[[SwarmConfig], Any], label: str,
                 save_best: Callable[[], None]) -> dict[str, Any]:
        """Score the policy (``controller_for(config)``: its deterministic controller on that
        config) at ``timesteps`` robot-steps; returns the row appended to ``evaluations.yml``."""
        start = time.perf_counter()
        scores = [policy_scores(config, controller_for(config), self.seeds, label) for config in self.configs]
        row, key = evaluation_row(timesteps, scores, self.budgets, self.labels)
        row["best"] = self.best_key is None or key < self.best_key
        if row["best"]:
            self.best_key = key
            save_best()
        self.history.append(row)
        self.folder.write_yaml(EVALUATIONS_FILE, {"rule": BEST_RULE, "budget": self.budget, "evaluations": self.history})
        self.eval_time_s += time.perf_counter() - start
        if self.stop_rule is not None:
            self.stop = stop_verdict([r["timesteps"] for r in self.history], [r["deviation_m"] for r in self.history],
                                     self.stop_rule)
        for observer in tuple(EVALUATION_OBSERVERS):
            observer(row)
        return row

    def check_stop(self) -> None:
        """Raise :class:`training.stopping.StopRuleMet` if the stopping rule stopped the run at the
        last evaluation (the backends call it once the row is logged)."""
        if self.stop is not None:
            raise StopRuleMet(self.stop)

    def best_row(self) -> dict[str, Any] | None:
        """The row of the best checkpoint (None before the first evaluation)."""
        return next((row for row in reversed(self.history) if row["best"]), None)

    def best_summary(self, prog: str) -> str | None:
        """The line the trainers print about the best checkpoint (None without one)."""
        best = self.best_row()
        if best is None:
            return None
        return (f"{prog}: best checkpoint at {best['timesteps']} steps: deviation {best['deviation_m']:.3f} m, "
                f"near-misses {best['near_miss_events']:.1f}, collisions {best['collisions']:.1f} per episode "
                f"(budget from {self.budgets[0]['source']}); files in {self.folder.path}")
