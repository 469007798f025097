"""Ways to start PPO other than from scratch: fine-tuning a saved model (``--init-from``) and
behaviour cloning of the reference controller (``--bc-steps``: :func:`behaviour_clone` for SB3's
PPO, :func:`behaviour_clone_benchmarl` for BenchMARL's mappo and ippo actors).

Both raise :class:`WarmStartError` (a ``ValueError``) with a message naming what does not fit;
the trainer turns it into a one-line exit.
"""

from __future__ import annotations

import pickle
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from swarm_env import SwarmConfig

from .run_folder import PolicyLayoutError, RunFolder, RunFolderError, check_layout, model_file, stats_path_for

__all__ = ["BENCHMARL_BC", "WarmStart", "WarmStartError", "behaviour_clone", "behaviour_clone_benchmarl",
           "check_warm_start", "expert_rollout", "warm_start"]


class WarmStartError(ValueError):
    """A ``--init-from`` source that does not fit the run."""


@dataclass(frozen=True)
class WarmStart:
    """A checked ``--init-from`` source."""

    model_path: Path
    """The saved model whose parameters PPO starts from."""
    stats_path: Path | None
    """Its ``VecNormalize`` statistics (None when the run does not normalise)."""


def check_warm_start(path: str, layout: Any, residual: bool, residual_scale: float | None, reference: str,
                     normalise: bool) -> WarmStart:
    """The ``--init-from`` source at ``path`` for a run with this observation ``layout`` and
    residual set-up (``normalise``: the run wraps the env in ``VecNormalize``); WarmStartError
    naming what does not match."""
    try:
        model_path = model_file(path)
        records = RunFolder.read(model_path.parent)
        records.require_backend("sb3", default="sb3")
        records.check_model(model_path)
        if stats_path_for(model_path).exists():
            records.check_model(stats_path_for(model_path))
        check_layout(records.expected_layout(), layout, model_path)
    except (PolicyLayoutError, RunFolderError, FileNotFoundError) as exc:
        raise WarmStartError(f"--init-from {path}: {exc}") from None
    source = records.args or {}
    source_residual = bool(source.get("residual", False))
    mine = (bool(residual), reference if residual else None, residual_scale)
    theirs = (source_residual, source.get("reference") if source_residual else None,
              float(source["residual_scale"]) if source_residual else None)
    if mine != theirs:
        raise WarmStartError(
            f"--init-from {path}: the model's actions mean something else: it was trained with "
            f"residual={theirs[0]}, reference={theirs[1]}, residual_scale={theirs[2]}; this run has "
            f"residual={mine[0]}, reference={mine[1]}, residual_scale={mine[2]}"
        )
    stats_path = stats_path_for(model_path)
    if normalise != stats_path.exists():
        raise WarmStartError(
            f"--init-from {path}: this run {'normalises' if normalise else 'does not normalise'} "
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
        raise WarmStartError(
            f"--init-from {source.model_path}: its network differs from this run's policy "
            f"hyperparameters (net_arch, activation): {str(exc).splitlines()[0]}"
        ) from None
    if source.stats_path is not None:
        with open(source.stats_path, "rb") as handle:
            saved = pickle.load(handle)
        vecnorm.obs_rms, vecnorm.ret_rms = saved.obs_rms, saved.ret_rms


def expert_rollout(configs: list[SwarmConfig], n_copies: int, reference: str, episodes_per_copy: int, seed: int,
                   workers: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The reference controller's own episodes, ``episodes_per_copy`` per env copy (copies seeded
    from ``seed``): raw observations (rows: step-major, then copy, then robot), its actions
    (float32, clipped to [-1, 1]), and per step the (copies x robots) rewards and done flags."""
    from .sb3_adapter import SwarmVecEnv

    expert_env = SwarmVecEnv(configs, n_copies, seed=seed, reference=reference, workers=workers)
    obs = expert_env.reset()
    horizon = int(episodes_per_copy) * max(c.episode.max_cycles for c in configs)
    obs_buf, act_buf, rew_buf, done_buf = [], [], [], []
    for _ in range(horizon):
        next_obs, rewards, dones, infos, actions = expert_env.expert_step()
        obs_buf.append(obs)
        act_buf.append(actions)
        rew_buf.append(rewards)
        done_buf.append(dones)
        obs = next_obs
    expert_env.close()
    return (np.concatenate(obs_buf), np.concatenate(act_buf).astype(np.float32), np.asarray(rew_buf),
            np.asarray(done_buf))


BENCHMARL_BC = {"episodes_per_copy": 1, "batch_size": 512, "learning_rate": 1.0e-3, "scale_init": 0.22}
"""Behaviour cloning of a BenchMARL actor (:func:`behaviour_clone_benchmarl`): expert episodes per
env copy, robot rows per Adam step, the step size, and the action-noise scale the actor's
``scale`` output is fitted to (about exp(-1.5), as the sb3 backend's ``bc.log_std_init``)."""


def behaviour_clone_benchmarl(policy: Any, config: SwarmConfig, n_copies: int, reference: str, steps: int,
                              seed: int, settings: dict[str, Any] = BENCHMARL_BC) -> dict[str, Any]:
    """Warm-start a feed-forward BenchMARL actor (``policy``, an ``Experiment.policy`` of mappo or
    ippo) on the reference controller; returns the ``bc.yml`` record.

    Rolls out the reference on ``episodes_per_copy`` episodes per copy (seed ``seed + 1``), then
    ``steps`` Adam steps on the MSE between the actor's deterministic action (the TanhNormal's
    mode, as the policy acts in evaluation) and the expert's, plus the MSE of its ``scale`` output
    to ``scale_init`` (so fine-tuning starts with small noise around the clone).  Only the actor
    learns: BenchMARL's critic (MAPPO's sees the global state) starts as initialised.
    """
    import torch as th
    from tensordict import TensorDict
    from torchrl.envs.utils import ExplorationType, set_exploration_type

    from swarm_env.torchrl import GROUP

    start = time.perf_counter()
    raw_obs, actions, _, _ = expert_rollout([config], n_copies, reference, int(settings["episodes_per_copy"]), seed + 1)
    collect_s = time.perf_counter() - start
    n = config.n_robots
    obs_t = th.as_tensor(raw_obs.astype(np.float32)).reshape(-1, n, raw_obs.shape[-1])  # one episode step per group
    act_t = th.as_tensor(actions).reshape(-1, n, actions.shape[-1])
    params = [p for p in policy.parameters() if p.requires_grad]
    optimiser = th.optim.Adam(params, lr=float(settings["learning_rate"]))
    rng = np.random.default_rng(seed)
    groups = max(1, int(settings["batch_size"]) // n)
    scale_init = float(settings["scale_init"])

    def forward(index: Any) -> tuple[Any, Any]:
        td = TensorDict({GROUP: TensorDict({"observation": obs_t[index]}, batch_size=(len(index), n))},
                        batch_size=(len(index),))
        with set_exploration_type(ExplorationType.DETERMINISTIC):
            out = policy(td)
        return out.get((GROUP, "action")), out.get((GROUP, "scale"))

    losses = []
    for _ in range(steps):
        index = th.as_tensor(rng.integers(0, len(obs_t), size=groups))
        action, scale = forward(index)
        action_loss = th.nn.functional.mse_loss(action, act_t[index])
        loss = action_loss + th.nn.functional.mse_loss(scale, th.full_like(scale, scale_init))
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
        losses.append(action_loss.item())
    with th.no_grad():
        index = th.arange(min(len(obs_t), max(1, 4096 // n)))
        action, scale = forward(index)
        final_action_mse = float(th.nn.functional.mse_loss(action, act_t[index]))
    return {
        "reference": reference,
        "samples": int(len(raw_obs)),
        "steps": int(steps),
        "action_mse_first": losses[0] if losses else float("nan"),
        "action_mse_last": losses[-1] if losses else float("nan"),
        "action_mse_final_4096": final_action_mse,
        "scale_mean_final": float(scale.mean()),
        "collect_s": round(collect_s, 3),
        "bc_time_s": round(time.perf_counter() - start, 3),
        "settings": dict(settings),
    }


def behaviour_clone(model: Any, vecnorm: Any, configs: list[SwarmConfig], n_copies: int, reference: str,
                    steps: int, hp: dict[str, Any], seed: int, workers: int = 0) -> dict[str, Any]:
    """Warm-start ``model``'s policy on the reference controller; returns the ``bc.yml`` record.

    Rolls out the reference on ``bc.episodes_per_copy`` episodes per copy (separate env copies,
    seed ``seed + 1``), then ``steps`` Adam steps on the MSE between the policy mean and the
    expert actions, plus ``bc.value_weight`` times the MSE of the critic against the expert's
    discounted returns-to-go (so PPO does not start with a random critic); then ``log_std`` =
    ``bc.log_std_init``.  The observation statistics of ``vecnorm`` are initialised from the
    expert data.
    """
    import torch as th

    start = time.perf_counter()
    bc = hp["bc"]
    gamma = float(hp["ppo"]["gamma"])
    raw_obs, actions, rewards, dones = expert_rollout(configs, n_copies, reference, int(bc["episodes_per_copy"]),
                                                      seed + 1, workers)
    collect_s = time.perf_counter() - start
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
