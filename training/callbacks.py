"""SB3 callbacks of ``swarm-train``: a progress bar, team metrics of the training episodes, and
the periodic team evaluation that keeps the best checkpoint.

The best-checkpoint rule (:data:`BEST_RULE`, :func:`checkpoint_key`): first stay within the
budget controller's safety events (near-misses + collisions per episode), then within its
distance budget, then lowest end deviation, ties broken by fewer near-misses.
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

import swarm_env
from swarm_env import SwarmConfig
from swarm_env.episodes import record_episodes

from .policies import PPOController, frozen_normalizer
from .residual import ParkedGate
from .run_folder import RunFolder, config_label, read_yaml
from .sb3_adapter import iter_team_infos

__all__ = ["BEST_RULE", "DISTANCE_BUDGET_FACTOR", "TeamEval", "TeamMetrics", "TqdmProgress", "checkpoint_key"]


class TqdmProgress(BaseCallback):
    """A tqdm progress bar (SB3's own ``progress_bar=True`` needs ``rich``)."""

    def _on_training_start(self) -> None:
        from tqdm import tqdm

        total = self.locals["total_timesteps"] - self.model.num_timesteps
        self.bar = tqdm(total=total, unit="step", unit_scale=True, desc="swarm-train", dynamic_ncols=True, mininterval=1.0)

    def _on_step(self) -> bool:
        # SB3 overshoots total_timesteps to the end of the rollout: keep the bar at 100 %
        self.bar.update(min(self.training_env.num_envs, self.bar.total - self.bar.n))
        return True

    def _on_training_end(self) -> None:
        self.bar.close()


class TeamMetrics(BaseCallback):
    """Logs the team metrics of training episodes (``infos[...]["team"]``) under ``team/``."""

    def _on_rollout_start(self) -> None:
        self.teams: list[dict[str, Any]] = []

    def _on_step(self) -> bool:
        self.teams.extend(iter_team_infos(self.locals["infos"]))
        return True

    def _on_rollout_end(self) -> None:
        if self.teams:
            for key in self.teams[0]:
                self.logger.record(f"team/{key}", float(np.mean([t[key] for t in self.teams])))

class TeamEval(BaseCallback):
    """Periodic team evaluation; keeps the best checkpoint (rule: module docstring)."""

    def __init__(self, configs: list[SwarmConfig], folder: RunFolder, hp: dict[str, Any], reference: str | None,
                 residual_scale: float | None, gate: ParkedGate | None, vecnorm: Any) -> None:
        super().__init__()
        self.configs = configs
        self.labels = [config_label(c) for c in configs]
        self.folder = folder
        self.freq = int(hp["eval"]["freq_timesteps"])
        self.seeds = [int(hp["eval"]["seed"]) + k for k in range(int(hp["eval"]["episodes"]))]
        self.reference = reference
        self.budget_from = hp["eval"].get("budget_from") or reference
        self.residual_scale = residual_scale
        self.gate = gate
        self.vecnorm = vecnorm
        self.last_eval = 0
        self.best_key: tuple | None = None
        self.history: list[dict[str, Any]] = []
        self.eval_time_s = 0.0
        self.budgets = [{"collisions": 0.0, "near_miss_events": 0.0, "distance_travelled_m": math.inf,
                         "source": "none (no reference controller)"} for _ in configs]
        self._restored = False

    def restore(self) -> None:
        """Take the history, the best checkpoint's key and the budget from the run folder's
        ``evaluations.yml`` (a resumed run goes on judging against the same budget)."""
        path = self.folder.path / "evaluations.yml"
        if not path.is_file():
            return
        record = read_yaml(path)
        self.history = list(record.get("evaluations") or [])
        budget = record["budget"]
        self.budgets = [budget] if len(self.configs) == 1 else [budget[label] for label in self.labels]
        best = [row for row in self.history if row.get("best")]
        if best:
            row = best[-1]
            self.best_key = (row["excess_safety_events"], row["excess_distance_m"], row["deviation_m"],
                             row["near_miss_events"])
        self.last_eval = int(self.history[-1]["timesteps"]) if self.history else 0
        self._restored = True
    @property
    def budget(self) -> dict[str, Any]:
        """The budget as written to ``evaluations.yml``: one, or one per config of a mix."""
        return self.budgets[0] if len(self.configs) == 1 else dict(zip(self.labels, self.budgets))

    def _controller(self, name: str | None, config: SwarmConfig):
        from baselines import REGISTRY, make_controller

        name = name or "potential-field"
        if name not in REGISTRY:
            return None, name
        layout = swarm_env.SwarmEnv(config).obs_layout
        return make_controller(name, layout, config), name

    def _summaries(self, config: SwarmConfig, controller: Any, label: str) -> list[Any]:
        """The team metrics of ``controller`` on the evaluation seeds (stepped together)."""
        return [r.summary for r in record_episodes(config, controller, self.seeds, label=label)]

    def _on_training_start(self) -> None:
        if self._restored:  # the budget came with the run's evaluations
            return
        start = time.perf_counter()
        for k, config in enumerate(self.configs):
            controller, name = self._controller(self.budget_from, config)
            if controller is not None:
                summaries = self._summaries(config, controller, name)
                budget = _means(summaries, ("collisions", "near_miss_events", "deviation_m", "distance_travelled_m"))
                budget["distance_travelled_m"] *= DISTANCE_BUDGET_FACTOR
                self.budgets[k] = {**budget, "source": name}
        self.eval_time_s += time.perf_counter() - start

    def _on_step(self) -> bool:
        if self.num_timesteps - self.last_eval >= self.freq:
            self.evaluate()
        return True

    def _on_training_end(self) -> None:
        if self.last_eval != self.num_timesteps or self.best_key is None:
            self.evaluate()
        # SB3 dumps the logger only between rollouts: without this the final evaluation (the only
        # one of a run shorter than eval.freq_timesteps) never reaches TensorBoard.
        self.logger.dump(step=self.num_timesteps)

    def _scores(self, config: SwarmConfig, stats: Any) -> dict[str, float]:
        """Mean team metrics of the current policy on ``config``'s evaluation seeds."""
        reference = None
        if self.residual_scale is not None:
            reference, _ = self._controller(self.reference, config)
        controller = PPOController(self.model, normalizer=stats, reference=reference, residual_scale=self.residual_scale,
                                   gate=self.gate)
        summaries = self._summaries(config, controller, "ppo")
        return {
            **_means(summaries, ("deviation_m", "near_miss_events", "collisions", "distance_travelled_m")),
            "min_separation_m": float(np.min([s.min_separation_m for s in summaries])),
        }

    def evaluate(self) -> None:
        start = time.perf_counter()
        self.last_eval = self.num_timesteps
        stats = frozen_normalizer(self.vecnorm)
        scores = [self._scores(config, stats) for config in self.configs]
        keys = [checkpoint_key(score, budget) for score, budget in zip(scores, self.budgets)]
        row: dict[str, Any] = {"timesteps": int(self.num_timesteps)}
        for name in ("deviation_m", "near_miss_events", "collisions", "distance_travelled_m"):
            row[name] = sum(score[name] for score in scores) / len(scores)
        row["min_separation_m"] = min(score["min_separation_m"] for score in scores)
        # A mix is scored by its summed excesses over the configs' own budgets and mean deviation.
        key = (round(sum(k[0] for k in keys), 9), round(sum(k[1] for k in keys), 9), row["deviation_m"],
               row["near_miss_events"])
        row["excess_safety_events"], row["excess_distance_m"] = key[0], key[1]
        if len(self.configs) > 1:
            row["per_config"] = {
                label: {**score, "excess_safety_events": k[0], "excess_distance_m": k[1]}
                for label, score, k in zip(self.labels, scores, keys)
            }
        row["best"] = self.best_key is None or key < self.best_key
        if row["best"]:
            self.best_key = key
            self.folder.save_model(self.model, self.vecnorm, prefix="best_")
        for name in ("deviation_m", "near_miss_events", "collisions", "distance_travelled_m", "excess_safety_events",
                     "excess_distance_m"):
            self.logger.record(f"eval/{name}", row[name])
        self.history.append(row)
        self.folder.write_yaml("evaluations.yml", {"rule": BEST_RULE, "budget": self.budget, "evaluations": self.history})
        self.eval_time_s += time.perf_counter() - start


def _means(summaries: list[Any], names: tuple[str, ...]) -> dict[str, float]:
    """The mean of each named team metric over episode summaries, in the order named."""
    return {name: float(np.mean([getattr(summary, name) for summary in summaries])) for name in names}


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


DISTANCE_BUDGET_FACTOR = 1.2
"""Distance budget of a checkpoint: this many times the reference controller's distance travelled."""

BEST_RULE = (
    "best = lexicographically smallest (excess, distance_excess, deviation_m, near_miss_events), "
    "excess = max(0, collisions - budget.collisions) + max(0, near_miss_events - budget.near_miss_events), "
    "distance_excess = max(0, distance_travelled_m - budget.distance_travelled_m), "
    "all means per episode over the eval seeds; budget = the reference controller on the same seeds "
    f"(distance: {DISTANCE_BUDGET_FACTOR} x its distance travelled)"
)
