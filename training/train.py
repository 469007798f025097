"""``swarm-train``: train a shared per-robot PPO policy on a swarm scenario; one folder per run.

Usage::

    swarm-train --scenario four_nodes_10 --algo ppo --timesteps 500000 --seed 0 --n-envs 4 \\
                --out runs/NAME [--residual] [--bc-steps N] [--set FIELD=VALUE ...] \\
                [--hp KEY=VALUE ...] [--workers K] [--mix SCENARIO[:N_ROBOTS] ...]

Read top to bottom: parse arguments -> environment config (scenario + ``--set`` overrides) ->
hyperparameters (``training/hyperparams/ppo.yml``: ``default`` merged with the scenario's key,
then ``--hp``) -> the run folder's records -> vector env (:class:`SwarmVecEnv`, one slot per
robot, ``n_copies`` env copies) wrapped in ``VecNormalize`` -> PPO -> optional behaviour-cloning
warm start -> ``learn`` with the callbacks -> models, statistics and timing.

Variants
--------
plain
    PPO from scratch.
``--residual``
    the env receives ``clip(reference(obs) + scale * policy(obs), -1, 1)``; the reference is the
    potential-field controller, ``scale`` = ``residual.scale`` (``--residual-scale``).  The
    policy's output layer starts at zero, so training starts from the reference's behaviour.
    ``residual.gate_parked: true`` (``--hp``) gives the robots that the reference has parked at
    their slots no correction, so a parked robot stays put; ``residual.gate_clearance_m: d``
    exempts parked robots with a sensed neighbour nearer than ``d`` m
    (:class:`training.policies.ParkedGate`).
``--bc-steps N``
    behaviour-cloning warm start: roll out the reference controller on ``bc.episodes_per_copy``
    episodes per copy (separate env copies, seed ``--seed + 1``), then N Adam steps on the MSE
    between the policy mean and the expert actions (plus ``bc.value_weight`` times the MSE of the
    critic against the expert's discounted returns-to-go, so PPO does not start with a random
    critic), then ``log_std`` = ``bc.log_std_init``.  Observation statistics of ``VecNormalize``
    are initialised from the expert data.

``--mix SCENARIO[:N_ROBOTS]`` (repeatable)
    train on ``--scenario`` and these configs at once (scenario randomisation): the env copies
    are dealt out over them in order (:class:`SwarmVecEnv` with several configs), every config
    gets the ``--set`` overrides, and ``--n-robots`` scales the entries without their own count.
    The hyperparameters are ``--scenario``'s.

``--init-from PATH``
    warm start (fine-tuning): PPO starts from the saved model at ``PATH`` (a ``model.zip`` /
    ``best_model.zip`` or a run folder, meaning its ``model.zip``): policy, critic, ``log_std``
    and Adam state, and the ``VecNormalize`` statistics saved with it.  The source must have the
    env's observation layout and the same residual set-up (``--residual``, reference, bound) and
    network; the rest (reward weights, gate, scenarios, seed) may differ.

Run folder (``--out``)
----------------------
``config.yml`` (the env's ``SwarmConfig.to_yaml``; ``--scenario``'s with ``--mix``, whose
configs and copy counts go to ``mix.yml``), ``args.yml`` (arguments, resolved),
``command.txt``, ``hyperparams.yml`` (the merged hyperparameters), ``policy.yml`` (observation
layout the model needs; checked when loading), ``model.zip`` + ``vecnormalize.pkl`` (final),
``best_model.zip`` + ``best_vecnormalize.pkl`` (best evaluation), ``evaluations.yml``,
``timing.yml``, ``tb/`` (TensorBoard; ``--no-tb`` skips it), ``bc.yml`` (with ``--bc-steps``).

Evaluation and the best checkpoint
----------------------------------
Every ``eval.freq_timesteps`` and once at the end, the policy (deterministic actions, current
normalisation statistics) runs ``eval.episodes`` full episodes on a separate env from seeds
``eval.seed + k`` (kept apart from ``swarm-eval``'s seeds 0..19) and the team metrics of
``swarm_env.metrics`` (end deviation, near-miss events, collisions, distance) go to TensorBoard
under ``eval/``.  The budget controller (``eval.budget_from``; by default the reference
controller) is evaluated once on the same seeds at the start; its mean near-miss and collision
counts are the safety budget, and 1.2 x its mean distance travelled
the distance budget (the goals of the comparison).  A checkpoint becomes the best when its key
``(excess, distance_excess, deviation, near_misses)`` is lexicographically smaller than the best
one's, where ``excess = max(0, collisions - ref_collisions) + max(0, near_misses -
ref_near_misses)`` and ``distance_excess = max(0, distance - 1.2 x ref_distance)`` in metres
(means per episode): first stay within the controller's safety events, then within the distance
budget, then lowest mean end deviation, ties broken by fewer near-misses.  With ``--mix`` every
config is evaluated on the same seeds against its own budget; the excesses are summed over the
configs and the deviation and near-misses averaged (``evaluations.yml`` also holds each config's
row under ``per_config`` and its budget under ``budget``).

Timing (``timing.yml``, printed at the end)
-------------------------------------------
``learn_wall_s`` is the wall time of ``PPO.learn`` (rollouts, updates, callbacks, evaluations).
The time inside the adapter's ``reset``/``step_async``/``step_wait`` during it splits into
``reference_time_s``, the reference controller's calls (residual mode: part of the policy), and
``env_time_s``, the rest (the env copies and the adapter's bookkeeping).  ``env_fraction`` =
``env_time_s / (learn_wall_s - eval_time_s)`` is the share of the training loop spent in the
environment, ``reference_fraction`` the controller's, ``env_and_reference_fraction`` their sum
(the evaluations step their own env and are reported apart).
``env_steps_per_s`` counts steps of one env copy (all N robots), ``agent_steps_per_s`` robot-steps
(= SB3 timesteps).
"""

from __future__ import annotations

import argparse
import copy
import math
import os
import pickle
import shlex
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

import swarm_env
from swarm_env import SCENARIOS, SwarmConfig
from swarm_env.config import parse_assignment

from .policies import ParkedGate

HYPERPARAMS_FILE = Path(__file__).with_name("hyperparams") / "ppo.yml"
PROG = "swarm-train"


def _activations() -> dict[str, Any]:
    from torch import nn

    return {"tanh": nn.Tanh, "relu": nn.ReLU, "elu": nn.ELU, "leaky_relu": nn.LeakyReLU, "silu": nn.SiLU}


ACTIVATION_NAMES = ("tanh", "relu", "elu", "leaky_relu", "silu")
"""Names accepted for ``policy.activation_fn`` (mapped to ``torch.nn`` classes)."""


# ------------------------------------------------------------------------------------------------
# Arguments and hyperparameters
# ------------------------------------------------------------------------------------------------


def assignment_type(flag: str) -> Callable[[str], tuple[str, Any]]:
    """The argparse ``type=`` of a ``KEY=VALUE`` option: :func:`swarm_env.config.parse_assignment`
    (the rules of every CLI), its ``ValueError`` turned into the ``ArgumentTypeError`` argparse
    reports for ``flag``."""

    def parse(text: str) -> tuple[str, Any]:
        try:
            return parse_assignment(text)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(f"{flag}: {exc}") from exc

    return parse


def parse_mix_entry(text: str) -> str:
    """``SCENARIO`` or ``SCENARIO:N_ROBOTS`` for ``--mix``, checked (returned as given)."""
    name, sep, count = text.partition(":")
    if name not in SCENARIOS:
        raise argparse.ArgumentTypeError(f"--mix {text!r}: unknown scenario {name!r}; valid names: {', '.join(sorted(SCENARIOS))}")
    if sep and not (count.isdigit() and int(count) >= 1):
        raise argparse.ArgumentTypeError(f"--mix {text!r}: N_ROBOTS must be an integer >= 1, got {count!r}")
    return text


def training_configs(args: argparse.Namespace) -> list[SwarmConfig]:
    """The env configs of a run: ``--scenario`` first, then each ``--mix`` entry, all with the
    ``--set`` overrides (``--n-robots`` scales the entries without their own count)."""
    entries = [(args.scenario, args.n_robots)]
    for text in args.mix:
        name, _, count = text.partition(":")
        entries.append((name, int(count) if count else args.n_robots))
    configs = [swarm_env.make_config(name, n_robots=n, **dict(args.overrides)) for name, n in entries]
    labels = [config_label(c) for c in configs]
    repeated = sorted({label for label in labels if labels.count(label) > 1})
    if repeated:
        raise ValueError(f"--mix: {', '.join(repeated)} listed twice (with --scenario counted); each config once")
    return configs


def config_label(config: SwarmConfig) -> str:
    """``SCENARIO:N_ROBOTS``, the name of one config of a mixed run."""
    return f"{config.scenario}:{config.n_robots}"


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="four_nodes_10", choices=sorted(SCENARIOS))
    parser.add_argument("--algo", default="ppo", choices=["ppo"], help="learning algorithm (PPO only)")
    parser.add_argument("--timesteps", type=int, default=500_000, help="robot-steps to train (SB3 timesteps)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--n-envs", type=int, default=None, help="env copies (default: hyperparams n_copies)")
    parser.add_argument("--n-robots", type=int, default=None, help="scale the scenario to this many robots")
    parser.add_argument(
        "--mix", action="append", default=[], metavar="SCENARIO[:N_ROBOTS]", type=parse_mix_entry,
        help="also train on this scenario (repeatable): the env copies are dealt out evenly over --scenario "
        "and the --mix entries, in order; hyperparameters come from --scenario",
    )
    parser.add_argument("--out", required=True, help="run folder (created; files in it are overwritten)")
    parser.add_argument("--residual", action="store_true", help="learn a residual on the reference controller")
    parser.add_argument("--residual-scale", type=float, default=None, help="bound of the residual (default: hyperparams)")
    parser.add_argument("--bc-steps", type=int, default=0, help="behaviour-cloning gradient steps before PPO")
    parser.add_argument(
        "--init-from", default=None, metavar="PATH",
        help="warm start from a saved model (model.zip, best_model.zip or a run folder) and its normalisation statistics",
    )
    parser.add_argument(
        "--set", dest="overrides", action="append", default=[], metavar="FIELD=VALUE",
        type=assignment_type("--set"), help="env config override by flat field name (repeatable)",
    )
    parser.add_argument(
        "--hp", dest="hp_overrides", action="append", default=[], metavar="KEY=VALUE",
        type=assignment_type("--hp"), help="hyperparameter override, dotted key: ppo.n_steps=64",
    )
    parser.add_argument("--hyperparams", default=str(HYPERPARAMS_FILE), help="hyperparameter YAML file")
    parser.add_argument("--workers", type=int, default=0, help="env worker processes (0 = in this process)")
    parser.add_argument("--torch-threads", type=int, default=1, help="torch intra-op threads")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--no-tb", action="store_true", help="no TensorBoard logs")
    parser.add_argument("--verbose", type=int, default=0, help="SB3 verbosity (1 prints the logger table)")
    return parser


def deep_merge(base: dict[str, Any], update: dict[str, Any]) -> dict[str, Any]:
    out = copy.deepcopy(base)
    for key, value in (update or {}).items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = deep_merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def load_hyperparams(path: str | Path, scenario: str, overrides: list[tuple[str, Any]] = ()) -> dict[str, Any]:
    """``default`` merged with ``scenario``'s entry, then dotted ``overrides`` applied."""
    with open(path, encoding="utf-8") as handle:
        table = yaml.safe_load(handle) or {}
    if "default" not in table:
        raise ValueError(f"{path}: hyperparameter file needs a 'default' key")
    hp = deep_merge(table["default"], table.get(scenario) or {})
    for dotted, value in overrides:
        node = hp
        *parents, leaf = dotted.split(".")
        for key in parents:
            if not isinstance(node.get(key), dict):
                raise ValueError(f"--hp {dotted}: {key!r} is not a section; sections: {sorted(k for k, v in hp.items() if isinstance(v, dict))}")
            node = node[key]
        if leaf not in node:
            raise ValueError(f"--hp {dotted}: unknown key {leaf!r}; known here: {sorted(node)}")
        node[leaf] = value
    activation = hp["policy"].get("activation_fn", "tanh")
    if activation not in ACTIVATION_NAMES:
        raise ValueError(f"policy.activation_fn = {activation!r}; allowed: {', '.join(ACTIVATION_NAMES)}")
    residual_gate(hp.get("residual") or {})  # validated here, before any training
    for key in ("learning_rate", "clip_range"):
        if not isinstance(hp["ppo"][key], (int, float)) or isinstance(hp["ppo"][key], bool):
            raise ValueError(f"ppo.{key} = {hp['ppo'][key]!r}: must be a plain number")
    return hp


def residual_gate(residual: dict[str, Any]) -> ParkedGate | None:
    """The parked gate that the ``residual`` hyperparameters ask for (None without
    ``gate_parked``); ValueError naming the key for a bad value."""
    parked = residual.get("gate_parked", False)
    if not isinstance(parked, bool):
        raise ValueError(f"residual.gate_parked = {parked!r}: must be true or false")
    clearance = residual.get("gate_clearance_m", 0.0)
    try:
        ParkedGate(clearance)
    except ValueError:
        raise ValueError(f"residual.gate_clearance_m = {clearance!r}: must be a finite number of metres >= 0") from None
    if not parked:
        if clearance:
            raise ValueError(f"residual.gate_clearance_m = {clearance!r} needs residual.gate_parked: true")
        return None
    return ParkedGate(float(clearance))


def _write_yaml(path: Path, data: Any) -> None:
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")


# ------------------------------------------------------------------------------------------------
# Callbacks
# ------------------------------------------------------------------------------------------------


def _callbacks():
    """Callback classes (built here so that importing this module does not import torch)."""
    from stable_baselines3.common.callbacks import BaseCallback

    from swarm_env.episodes import record_episodes

    from .policies import PPOController
    from .sb3_adapter import iter_team_infos

    class TqdmProgress(BaseCallback):
        """A tqdm progress bar (SB3's own ``progress_bar=True`` needs ``rich``)."""

        def _on_training_start(self) -> None:
            from tqdm import tqdm

            total = self.locals["total_timesteps"] - self.model.num_timesteps
            self.bar = tqdm(total=total, unit="step", unit_scale=True, desc=PROG, dynamic_ncols=True, mininterval=1.0)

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

        def __init__(self, configs: list[SwarmConfig], out: Path, hp: dict[str, Any], reference: str | None,
                     residual_scale: float | None, gate: ParkedGate | None, vecnorm: Any) -> None:
            super().__init__()
            self.configs = configs
            self.labels = [config_label(c) for c in configs]
            self.out = out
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

        def _scores(self, config: SwarmConfig, stats: Any) -> dict[str, float]:
            """Mean team metrics of the current policy on ``config``'s evaluation seeds."""
            reference = None
            if self.residual_scale is not None:
                reference, _ = self._controller(self.reference, config)
            controller = PPOController(self.model, obs_stats=stats, reference=reference, residual_scale=self.residual_scale,
                                       gate=self.gate)
            summaries = self._summaries(config, controller, "ppo")
            return {
                **_means(summaries, ("deviation_m", "near_miss_events", "collisions", "distance_travelled_m")),
                "min_separation_m": float(np.min([s.min_separation_m for s in summaries])),
            }

        def evaluate(self) -> None:
            start = time.perf_counter()
            self.last_eval = self.num_timesteps
            stats = None
            if self.vecnorm is not None and self.vecnorm.norm_obs:
                rms = self.vecnorm.obs_rms
                stats = (rms.mean.astype(np.float32).copy(), rms.var.astype(np.float32).copy(),
                         float(self.vecnorm.clip_obs), float(self.vecnorm.epsilon))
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
                self.model.save(self.out / "best_model.zip")
                if self.vecnorm is not None:
                    self.vecnorm.save(self.out / "best_vecnormalize.pkl")
            for name in ("deviation_m", "near_miss_events", "collisions", "distance_travelled_m", "excess_safety_events",
                         "excess_distance_m"):
                self.logger.record(f"eval/{name}", row[name])
            self.history.append(row)
            _write_yaml(self.out / "evaluations.yml", {"rule": BEST_RULE, "budget": self.budget, "evaluations": self.history})
            self.eval_time_s += time.perf_counter() - start

    return TqdmProgress, TeamMetrics, TeamEval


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


# ------------------------------------------------------------------------------------------------
# Behaviour cloning
# ------------------------------------------------------------------------------------------------


def behaviour_clone(model: Any, vecnorm: Any, configs: list[SwarmConfig], n_copies: int, reference: str,
                    steps: int, hp: dict[str, Any], seed: int, workers: int = 0) -> dict[str, Any]:
    """Warm-start ``model``'s policy on the reference controller (see the module docstring)."""
    import torch as th

    from .sb3_adapter import SwarmVecEnv

    start = time.perf_counter()
    bc = hp["bc"]
    gamma = float(hp["ppo"]["gamma"])
    expert_env = SwarmVecEnv(configs, n_copies, seed=seed + 1, reference=reference, workers=workers)
    obs = expert_env.reset()
    horizon = int(bc["episodes_per_copy"]) * max(c.episode.max_cycles for c in configs)
    obs_buf, act_buf, rew_buf, done_buf = [], [], [], []
    for _ in range(horizon):
        next_obs, rewards, dones, infos, actions = expert_env.expert_step()
        obs_buf.append(obs)
        act_buf.append(actions)
        rew_buf.append(rewards)
        done_buf.append(dones)
        obs = next_obs
    expert_env.close()
    collect_s = time.perf_counter() - start
    raw_obs = np.concatenate(obs_buf)
    actions = np.concatenate(act_buf).astype(np.float32)
    rewards, dones = np.asarray(rew_buf), np.asarray(done_buf)
    returns = np.zeros_like(rewards, dtype=np.float64)
    running = np.zeros(rewards.shape[1])
    for t in range(len(rewards) - 1, -1, -1):
        running = rewards[t] + gamma * running * (1.0 - dones[t])
        returns[t] = running
    returns = returns.reshape(-1).astype(np.float32)
    if vecnorm is not None and vecnorm.norm_obs:
        vecnorm.obs_rms.update(raw_obs)
        obs_in = vecnorm.normalize_obs(raw_obs).astype(np.float32)
    else:
        obs_in = raw_obs.astype(np.float32)

    policy = model.policy
    policy.set_training_mode(True)
    params = [p for name, p in policy.named_parameters() if name != "log_std"]
    optimiser = th.optim.Adam(params, lr=float(bc["learning_rate"]))
    rng = np.random.default_rng(seed)
    obs_t, act_t, ret_t = th.as_tensor(obs_in), th.as_tensor(actions), th.as_tensor(returns)
    batch = int(bc["batch_size"])
    value_weight = float(bc["value_weight"])
    losses = []
    for _ in range(steps):
        idx = th.as_tensor(rng.integers(0, len(obs_in), size=batch))
        mean = policy.get_distribution(obs_t[idx]).distribution.mean
        action_loss = th.nn.functional.mse_loss(mean, act_t[idx])
        value_loss = th.nn.functional.mse_loss(policy.predict_values(obs_t[idx]).flatten(), ret_t[idx])
        loss = action_loss + value_weight * value_loss
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
        losses.append((action_loss.item(), value_loss.item()))
    with th.no_grad():
        policy.log_std.fill_(float(bc["log_std_init"]))
        mean = policy.get_distribution(obs_t[:4096]).distribution.mean
        final_action_mse = float(th.nn.functional.mse_loss(mean, act_t[:4096]))
    policy.set_training_mode(False)
    first = losses[0] if losses else (float("nan"), float("nan"))
    last = losses[-1] if losses else (float("nan"), float("nan"))
    return {
        "reference": reference,
        "samples": int(len(obs_in)),
        "steps": int(steps),
        "action_mse_first": first[0],
        "action_mse_last": last[0],
        "action_mse_final_4096": final_action_mse,
        "value_mse_first": first[1],
        "value_mse_last": last[1],
        "expert_mean_return": float(np.mean(returns)),
        "collect_s": round(collect_s, 3),
        "bc_time_s": round(time.perf_counter() - start, 3),
    }


# ------------------------------------------------------------------------------------------------
# The run
# ------------------------------------------------------------------------------------------------


def _require_registered(name: str, what: str, hint: str) -> None:
    """Stop with a message listing the valid controllers unless ``name`` is in the registry."""
    from baselines import REGISTRY

    if name not in REGISTRY:
        raise SystemExit(f"{PROG}: {what} is not in baselines.REGISTRY (have: {', '.join(sorted(REGISTRY))}); {hint}")


@dataclass(frozen=True)
class WarmStart:
    """A checked ``--init-from`` source."""

    model_path: Path
    """The saved model whose parameters PPO starts from."""
    stats_path: Path | None
    """Its ``VecNormalize`` statistics (None when the run does not normalise)."""


def check_warm_start(path: str, args: argparse.Namespace, layout: Any, residual_scale: float | None,
                     reference: str, normalise: bool) -> WarmStart:
    """The ``--init-from`` source at ``path``, or SystemExit naming what does not match this run
    (``normalise``: this run wraps the env in ``VecNormalize``)."""
    from .policies import PolicyLayoutError, check_layout, expected_layout, model_file, run_args, stats_path_for

    try:
        model_path = model_file(path)
        check_layout(expected_layout(model_path.parent), layout, model_path)
    except (PolicyLayoutError, FileNotFoundError) as exc:
        raise SystemExit(f"{PROG}: --init-from {path}: {exc}") from None
    source = run_args(model_path.parent)
    source_residual = bool(source.get("residual", False))
    mine = (bool(args.residual), reference if args.residual else None, residual_scale)
    theirs = (source_residual, source.get("reference") if source_residual else None,
              float(source["residual_scale"]) if source_residual else None)
    if mine != theirs:
        raise SystemExit(
            f"{PROG}: --init-from {path}: the model's actions mean something else: it was trained with "
            f"residual={theirs[0]}, reference={theirs[1]}, residual_scale={theirs[2]}; this run has "
            f"residual={mine[0]}, reference={mine[1]}, residual_scale={mine[2]}"
        )
    stats_path = stats_path_for(model_path)
    if normalise != stats_path.exists():
        raise SystemExit(
            f"{PROG}: --init-from {path}: this run {'normalises' if normalise else 'does not normalise'} "
            f"observations but {str(stats_path)!r} {'is missing' if normalise else 'exists'}; "
            "the policy would see differently scaled inputs (match the normalize hyperparameters)"
        )
    return WarmStart(model_path, stats_path if normalise else None)


def warm_start(model: Any, vecnorm: Any, source: WarmStart) -> None:
    """Load ``source``'s parameters (policy, critic, ``log_std``, optimizer) into ``model`` and
    its observation and return statistics into ``vecnorm``."""
    try:
        model.set_parameters(str(source.model_path), exact_match=True, device="cpu")
    except (RuntimeError, ValueError) as exc:
        raise SystemExit(
            f"{PROG}: --init-from {source.model_path}: its network differs from this run's policy "
            f"hyperparameters (net_arch, activation): {str(exc).splitlines()[0]}"
        ) from None
    if source.stats_path is not None:
        with open(source.stats_path, "rb") as handle:
            saved = pickle.load(handle)
        vecnorm.obs_rms, vecnorm.ret_rms = saved.obs_rms, saved.ret_rms


def train(args: argparse.Namespace, argv: list[str]) -> dict[str, Any]:
    t_start = time.perf_counter()
    import torch as th
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecNormalize

    from .policies import POLICY_FILE, layout_record
    from .sb3_adapter import SwarmVecEnv

    th.set_num_threads(max(1, args.torch_threads))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    configs = training_configs(args)
    config = configs[0]
    hp = load_hyperparams(args.hyperparams, args.scenario, args.hp_overrides)
    n_copies = int(args.n_envs if args.n_envs is not None else hp["n_copies"])
    reference = hp.get("reference") or "potential-field"
    residual_scale = None
    gate = residual_gate(hp["residual"]) if args.residual else None
    if args.residual:
        residual_scale = float(args.residual_scale if args.residual_scale is not None else hp["residual"]["scale"])
    if args.residual and args.bc_steps:
        raise SystemExit(f"{PROG}: --bc-steps with --residual is pointless: the residual starts at zero already")
    if args.init_from and args.bc_steps:
        raise SystemExit(f"{PROG}: --bc-steps with --init-from: the warm start would overwrite the cloned policy")
    if args.residual or args.bc_steps:
        _require_registered(reference, f"reference controller {reference!r}", "--residual and --bc-steps need it")
    budget_from = hp["eval"].get("budget_from")
    if budget_from is not None:
        _require_registered(budget_from, f"eval.budget_from = {budget_from!r}", "or null for the reference controller")
    norm = hp.get("normalize")
    warm = None
    if args.init_from:
        warm = check_warm_start(args.init_from, args, swarm_env.SwarmEnv(config).obs_layout, residual_scale,
                                reference, bool(norm))

    # -- records written before training, so a crashed run still says what it was --------------
    resolved = {**vars(args), "overrides": dict(args.overrides), "hp_overrides": dict(args.hp_overrides)}
    if Path(args.hyperparams).resolve() == HYPERPARAMS_FILE.resolve():
        resolved["hyperparams"] = "training/hyperparams/ppo.yml"  # the packaged file, not a machine path
    resolved.update(n_envs=n_copies, reference=reference, residual_scale=residual_scale,
                    residual_gate_parked=gate is not None,
                    residual_gate_clearance_m=None if gate is None else gate.clearance_m, n_robots=config.n_robots)
    (out / "config.yml").write_text(config.to_yaml(), encoding="utf-8")
    _write_yaml(out / "args.yml", resolved)
    (out / "command.txt").write_text(shlex.join([PROG, *argv]) + "\n", encoding="utf-8")
    _write_yaml(out / "hyperparams.yml", hp)

    venv = SwarmVecEnv(configs, n_copies, seed=args.seed, reference=reference if args.residual else None,
                       residual_scale=residual_scale, residual_gate=gate, workers=args.workers)
    _write_yaml(out / POLICY_FILE, {
        "algo": args.algo,
        "observation": layout_record(venv.obs_layout),
        "action": "per robot (forward speed, turn rate) fractions in [-1, 1]"
        + (f"; residual on {reference} scaled by {residual_scale}" if args.residual else "")
        + ("" if gate is None else "; none where the reference parked the robot"
           + (f" unless a neighbour is within {gate.clearance_m} m" if gate.clearance_m else "")),
        "residual": bool(args.residual),
        "reference": reference if args.residual else None,
        "residual_scale": residual_scale,
        "trained_scenario": config.scenario,
        "trained_n_robots": config.n_robots,
        "also_trained_on": [config_label(c) for c in configs[1:]],
    })
    if len(configs) > 1:
        _write_yaml(out / "mix.yml", [
            {"label": config_label(c), "copies": venv.copy_config.count(k), "config": c.to_dict()}
            for k, c in enumerate(configs)
        ])
    env = venv
    vecnorm = None
    if norm:
        vecnorm = VecNormalize(venv, gamma=float(hp["ppo"]["gamma"]), **norm)
        env = vecnorm

    policy_hp = dict(hp["policy"])
    policy_hp["activation_fn"] = _activations()[policy_hp.get("activation_fn", "tanh")]
    if args.residual:
        policy_hp["log_std_init"] = float(hp["residual"]["log_std_init"])
    model = PPO(
        "MlpPolicy", env, seed=args.seed, device="cpu", verbose=args.verbose, policy_kwargs=policy_hp,
        tensorboard_log=None if args.no_tb else str(out / "tb"), **hp["ppo"],
    )
    if warm is not None:
        warm_start(model, vecnorm, warm)
    elif args.residual and hp["residual"].get("zero_init", True):
        with th.no_grad():
            model.policy.action_net.weight.zero_()
            model.policy.action_net.bias.zero_()

    bc_info = None
    if args.bc_steps:
        bc_info = behaviour_clone(model, vecnorm, configs, n_copies, reference, args.bc_steps, hp, args.seed, args.workers)
        _write_yaml(out / "bc.yml", bc_info)
        print(f"{PROG}: behaviour cloning on {bc_info['samples']} expert samples, {args.bc_steps} steps: "
              f"action MSE {bc_info['action_mse_first']:.4f} -> {bc_info['action_mse_last']:.4f} "
              f"({bc_info['bc_time_s']:.1f} s)", flush=True)

    TqdmProgress, TeamMetrics, TeamEval = _callbacks()
    evaluator = TeamEval(configs, out, hp, reference, residual_scale, gate, vecnorm)
    callbacks = [TeamMetrics(), evaluator]
    if not args.no_progress:
        callbacks.insert(0, TqdmProgress())
    before = venv.timing()
    t_learn = time.perf_counter()
    model.learn(total_timesteps=args.timesteps, callback=callbacks, tb_log_name="ppo", progress_bar=False)
    learn_wall = time.perf_counter() - t_learn
    after = venv.timing()
    env_time, reference_time, env_steps = (after[key] - before[key] for key in ("env_time_s", "reference_time_s", "env_steps"))

    model.save(out / "model.zip")
    if vecnorm is not None:
        vecnorm.save(out / "vecnormalize.pkl")
    env.close()

    loop_s = max(learn_wall - evaluator.eval_time_s, 1e-9)
    timing = {
        "wall_time_s": round(time.perf_counter() - t_start, 3),
        "learn_wall_s": round(learn_wall, 3),
        "eval_time_s": round(evaluator.eval_time_s, 3),
        "bc_time_s": bc_info["bc_time_s"] if bc_info else 0.0,
        "env_time_s": round(env_time, 3),
        "reference_time_s": round(reference_time, 3),
        "env_fraction": round(env_time / loop_s, 4),
        "reference_fraction": round(reference_time / loop_s, 4),
        "env_and_reference_fraction": round((env_time + reference_time) / loop_s, 4),
        "env_fraction_of_learn_wall": round(env_time / learn_wall, 4),
        "agent_steps": int(model.num_timesteps),
        "env_steps": int(env_steps),
        "agent_steps_per_s": round(model.num_timesteps / learn_wall, 1),
        "env_steps_per_s": round(env_steps / learn_wall, 1),
        "env_steps_per_s_inside_env": round(env_steps / max(env_time, 1e-9), 1),
        "env_steps_per_s_inside_env_and_reference": round(env_steps / max(env_time + reference_time, 1e-9), 1),
        "n_copies": n_copies,
        "robots_per_copy": list(venv.copy_n_robots),
        "workers": args.workers,
        "torch_threads": max(1, args.torch_threads),
        "cpu_count": os.cpu_count(),
        "definitions": "env_fraction = env_time_s / (learn_wall_s - eval_time_s); env_time_s excludes "
        "reference_time_s, the reference controller's calls (residual mode); env_steps = steps of one env copy",
    }
    _write_yaml(out / "timing.yml", timing)
    best = next((r for r in reversed(evaluator.history) if r["best"]), None)
    print(
        f"{PROG}: {timing['agent_steps']} robot-steps in {timing['learn_wall_s']:.1f} s "
        f"({timing['env_steps_per_s']:.0f} env-steps/s, {timing['agent_steps_per_s']:.0f} robot-steps/s); "
        f"env share {100 * timing['env_fraction']:.1f} % of the training loop "
        f"({100 * timing['env_fraction_of_learn_wall']:.1f} % of learn wall), reference controller "
        f"{100 * timing['reference_fraction']:.1f} %, evaluations {timing['eval_time_s']:.1f} s; "
        f"wall {timing['wall_time_s']:.1f} s",
        flush=True,
    )
    if best:
        print(f"{PROG}: best checkpoint at {best['timesteps']} steps: deviation {best['deviation_m']:.3f} m, "
              f"near-misses {best['near_miss_events']:.1f}, collisions {best['collisions']:.1f} per episode "
              f"(budget from {evaluator.budgets[0]['source']}); files in {out}", flush=True)
    return timing


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.timesteps < 1:
        parser.error("--timesteps must be >= 1")
    if args.n_envs is not None and args.n_envs < 1:
        parser.error("--n-envs must be >= 1")
    if args.workers < 0:
        parser.error("--workers must be >= 0")
    try:
        configs = training_configs(args)
        hp = load_hyperparams(args.hyperparams, args.scenario, args.hp_overrides)
    except (ValueError, OSError) as exc:
        parser.error(str(exc))
    n_copies = args.n_envs if args.n_envs is not None else hp["n_copies"]
    if n_copies < len(configs):
        parser.error(f"{n_copies} env copies (--n-envs) are fewer than the {len(configs)} configs of --scenario and --mix: "
                     "each needs one copy at least")
    train(args, argv)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
