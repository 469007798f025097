"""Learned policies as controllers: a saved PPO run folder -> :class:`baselines.base.Controller`.

``load_policy("runs/NAME/model.zip", env)`` returns a controller (a run folder, ``runs/NAME``,
means its ``best_model.zip``, the checkpoint the selection rule kept, else its final
``model.zip``, as ``benchmarl:RUN_FOLDER`` means ``best_policy.pt``) that

1. checks that ``env``'s observation layout is the one the model was trained on (size, field
   names and ``n_neighbours``, stored in the run folder's ``policy.yml``; for run folders without
   it, derived from ``config.yml``) and raises :class:`~training.run_folder.PolicyLayoutError`
   naming both otherwise.  The policy is per robot, so a different robot count with the same
   layout (e.g. zero-shot on ``dense_20``) is fine;
2. normalises observations with the saved ``VecNormalize`` that belongs to the model file
   (``model.zip`` -> ``vecnormalize.pkl``, ``best_model.zip`` -> ``best_vecnormalize.pkl``),
   through SB3's own ``VecNormalize.normalize_obs`` (:func:`frozen_normalizer`);
3. takes the deterministic PPO action (the Gaussian mean, clipped to [-1, 1], as ``model.predict(obs,
   deterministic=True)`` gives it), computed on blocks of exactly ``env``'s robot count of rows
   (:func:`act_in_blocks`), so that a batch of several episodes' robots gives each episode's
   actions bit for bit as the episode alone, on any CPU;
4. if the run was residual (``args.yml``: ``residual: true``), adds it, scaled by the run's
   ``residual_scale``, to the reference controller's action on the same observation and clips,
   exactly as in training (:func:`training.residual.residual_actions`; with
   ``residual_gate_parked: true`` the robots that the reference has parked at their slots get
   no correction, unless a sensed neighbour is nearer than ``residual_gate_clearance_m``: see
   :class:`~training.residual.ParkedGate`);
5. if the run has memory (``args.yml``: ``policy_memory``, :mod:`training.memory`), its state
   per robot goes from step to step and is reset at every episode start: an LSTM's
   (:class:`RecurrentPPOController`) or the last K observations (:class:`FrameStackController`).

:func:`load_policy` is declared as the ``ppo`` entry point of the group ``swarm_env.policy_loaders``
in ``pyproject.toml`` (so ``swarm-eval --policy ppo:runs/NAME/model.zip`` works; see
:mod:`experiments.policies`); importing this module registers nothing.
"""

from __future__ import annotations

import pickle
import zipfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from swarm_env import SwarmEnv

from .memory import parse_policy_memory
from .residual import ParkedGate, check_gate_reference, residual_actions
from .run_folder import PolicyLayoutError, RunFolder, check_layout, model_file, stats_path_for

__all__ = ["FrameStackController", "PPOController", "PolicyLoadError", "RecurrentPPOController", "act_in_blocks",
           "frozen_normalizer", "load_normalizer", "load_policy", "memory_controller"]


def act_in_blocks(network: Callable[[np.ndarray], np.ndarray], rows: np.ndarray, block_rows: int) -> np.ndarray:
    """``network`` applied to ``rows`` ``block_rows`` rows at a time, the outputs stacked in order.

    Every call of ``network`` gets exactly ``block_rows`` rows: the last block is padded with
    zero rows, whose outputs are dropped.  Why: torch's CPU matrix kernels choose their blocking,
    and with it the order of a dot product's additions, from the matrix shapes and the CPU
    (e.g. on AVX-512 FP16 Xeons 30 rows do not round as 10 rows do), so one call on the robots
    of M episodes is not bit for bit M calls on one episode's robots.  With ``block_rows`` = the
    robot count of one episode, the robots of episode k of a batch are the rows of one call, in
    the same positions and of the same shape as when that episode runs alone: the same kernel
    on the same numbers, on every machine.
    """
    if block_rows < 1:
        raise ValueError(f"block_rows = {block_rows!r} is invalid: must be an integer >= 1")
    count = len(rows)
    if count in (block_rows, 0):  # one episode alone: the call it always was
        return network(rows)
    padded = -(-count // block_rows) * block_rows
    if padded != count:
        rows = np.concatenate([rows, np.zeros((padded - count, *rows.shape[1:]), dtype=rows.dtype)])
    # A Python loop over episodes, not robots: the price of shapes that do not depend on the batch.
    blocks = [network(rows[start:start + block_rows]) for start in range(0, padded, block_rows)]
    return np.concatenate(blocks)[:count]


def frozen_normalizer(vecnorm: Any) -> Any | None:
    """A frozen copy of a ``VecNormalize``'s observation normalisation (None if it does not
    normalise observations): its ``normalize_obs`` is SB3's own, on statistics that no longer
    update.

    The statistics are held in float32, as the observations are: the evaluations documented so
    far were computed so, and float64 statistics would move each normalised input by up to one
    float32 rounding step.
    """
    from stable_baselines3.common.running_mean_std import RunningMeanStd
    from stable_baselines3.common.vec_env import VecNormalize

    if vecnorm is None or not getattr(vecnorm, "norm_obs", True):
        return None
    # A VecNormalize without a wrapped env: what normalize_obs reads, and nothing that updates.
    # (copy.copy would fail on an unpickled VecNormalize, whose __getstate__ expects attributes
    # that only a wrapped one has.)
    frozen = VecNormalize.__new__(VecNormalize)
    stats = RunningMeanStd(shape=np.shape(vecnorm.obs_rms.mean))
    stats.mean = np.asarray(vecnorm.obs_rms.mean, dtype=np.float32).copy()
    stats.var = np.asarray(vecnorm.obs_rms.var, dtype=np.float32).copy()
    stats.count = vecnorm.obs_rms.count
    frozen.__dict__.update(
        norm_obs=True, norm_obs_keys=None, obs_rms=stats, clip_obs=vecnorm.clip_obs, epsilon=vecnorm.epsilon,
        training=False, norm_reward=False, venv=None,
    )
    return frozen


class PolicyLoadError(ValueError):
    """A saved model or its statistics cannot be read (the message names the file)."""


def load_normalizer(path: Path) -> Any | None:
    """The frozen normalisation of the ``VecNormalize`` saved at ``path`` (None if absent or off)."""
    if not path.exists():
        return None
    try:
        with open(path, "rb") as handle:
            saved = pickle.load(handle)
        return frozen_normalizer(saved)
    except (EOFError, pickle.UnpicklingError, AttributeError, ImportError, TypeError, ValueError) as exc:
        raise PolicyLoadError(f"{path}: not readable VecNormalize statistics (empty, truncated or another format): "
                              f"{type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}") from None


class PPOController:
    """A PPO policy (shared by all robots) behind the Controller interface.

    ``normalizer`` is a frozen ``VecNormalize`` (:func:`frozen_normalizer`) or None.  With
    ``reference`` and ``residual_scale`` set, actions are residuals on that controller
    (:func:`residual_actions`); a ``gate`` leaves the robots it parked uncorrected (:class:`ParkedGate`).
    ``block_rows`` (the robot count of one episode, as :func:`load_policy` sets it) makes the
    network run on blocks of that many rows (:func:`act_in_blocks`); None runs every call as one
    block, whose rounding may then depend on the batch size, so the rows are not independent.
    """

    def __init__(
        self,
        model: Any,
        *,
        normalizer: Any = None,
        reference: Any = None,
        residual_scale: float | None = None,
        gate: ParkedGate | None = None,
        block_rows: int | None = None,
        name: str = "ppo",
    ) -> None:
        if (reference is None) != (residual_scale is None):
            raise ValueError("reference and residual_scale go together (both set for a residual policy)")
        if gate is not None:
            if reference is None:
                raise ValueError("a parked gate needs a residual policy (reference and residual_scale)")
            check_gate_reference(reference, getattr(reference, "name", type(reference).__name__))
        self.model = model
        self.normalizer = normalizer
        self.reference = reference
        self.residual_scale = residual_scale
        self.gate = gate
        if block_rows is not None and (isinstance(block_rows, bool) or not isinstance(block_rows, int) or block_rows < 1):
            raise ValueError(f"block_rows = {block_rows!r} is invalid: must be an integer >= 1 (robots of one episode) or None")
        self.block_rows = block_rows
        self.name = name

    @property
    def rows_independent(self) -> bool:
        """With ``block_rows`` set, the MLP sees each episode's robots as one block of fixed shape
        (:func:`act_in_blocks`), so a batch of episodes gives each episode's actions bit for bit as
        alone, on any CPU (tested); then this is the reference's.  Without it, False."""
        if self.block_rows is None:
            return False
        return self.reference is None or bool(getattr(self.reference, "rows_independent", False))

    def reset(self, n_robots: int, seed: int | None = None) -> None:
        if self.reference is not None:
            self.reference.reset(n_robots, seed)

    def normalise(self, obs: np.ndarray) -> np.ndarray:
        """The (rows, size) float32 observations as the network sees them."""
        if self.normalizer is None:
            return np.asarray(obs, dtype=np.float32)
        return self.normalizer.normalize_obs(obs).astype(np.float32)

    def _means(self, rows: np.ndarray) -> np.ndarray:
        """The deterministic actions (before clipping) of the network on the normalised ``rows``:
        what ``model.predict(deterministic=True)`` computes.  For the Gaussian of a ``Box`` action
        space that is the mean, ``action_net`` of the actor's latent, read without building the
        distribution: the same numbers, about a third less time per call on one episode's rows
        (48 against 67-77 us on 10 rows of the shipped model)."""
        import torch as th
        from stable_baselines3.common.distributions import DiagGaussianDistribution

        policy = self.model.policy
        features = th.as_tensor(rows)
        if type(policy.action_dist) is DiagGaussianDistribution:
            latent = policy.mlp_extractor.forward_actor(policy.extract_features(features, policy.pi_features_extractor))
            return policy.action_net(latent).numpy()
        return policy.get_distribution(features).get_actions(deterministic=True).numpy()

    def act(self, obs: np.ndarray) -> np.ndarray:
        import torch as th

        obs = np.asarray(obs, dtype=np.float32)
        normalised = self.normalise(obs)
        with th.no_grad():
            if self.block_rows is None:
                action = self._means(normalised)
            else:
                action = act_in_blocks(self._means, normalised, self.block_rows)
        action = action.astype(np.float64)
        if self.reference is not None:
            reference = np.asarray(self.reference.act(obs), dtype=np.float64)
            parked = None if self.gate is None else self.gate.rows(self.reference.parked_now, obs, self.reference.layout)
            return residual_actions(reference, action, self.residual_scale, parked).astype(np.float32)
        return np.clip(action, -1.0, 1.0).astype(np.float32)


class RecurrentPPOController(PPOController):
    """A ``--policy-memory lstm`` policy (sb3-contrib ``RecurrentPPO``, ``MlpLstmPolicy``) behind
    the Controller interface: the actor's LSTM state of every row (robot) is carried from step
    to step and zeroed by :meth:`reset` (the start of an episode).  The deterministic action is
    what ``model.predict(obs, state, episode_start, deterministic=True)`` gives: the Gaussian's
    mean after the LSTM and the actor's MLP.  With ``block_rows`` the state rides along the
    observation rows through :func:`act_in_blocks`, so a batch of episodes acts as each alone.
    No residual: ``swarm-train`` refuses ``--residual`` with memory."""

    def __init__(self, model: Any, *, normalizer: Any = None, block_rows: int | None = None,
                 name: str = "ppo-lstm") -> None:
        super().__init__(model, normalizer=normalizer, block_rows=block_rows, name=name)
        lstm = model.policy.lstm_actor
        self.layers, self.units = int(lstm.num_layers), int(lstm.hidden_size)
        self.state_size = self.layers * self.units
        self.hidden: np.ndarray | None = None
        """(rows, 2 state_size) float32: each row's LSTM hidden then cell state, layer by layer."""

    def reset(self, n_robots: int, seed: int | None = None) -> None:
        self.hidden = np.zeros((n_robots, 2 * self.state_size), dtype=np.float32)

    def _step(self, rows: np.ndarray) -> np.ndarray:
        """One LSTM step on rows of [normalised observation, hidden, cell] -> [mean action, hidden, cell]."""
        import torch as th

        policy, count, size = self.model.policy, len(rows), self.state_size
        rows = th.as_tensor(rows)

        def layered(flat: th.Tensor) -> th.Tensor:  # (rows, layers*units) -> (layers, rows, units)
            return flat.reshape(count, self.layers, self.units).transpose(0, 1).contiguous()

        def flat(layered_state: th.Tensor) -> th.Tensor:
            return layered_state.transpose(0, 1).reshape(count, size)

        features = policy.extract_features(rows[:, :-2 * size], policy.pi_features_extractor)
        output, (hidden, cell) = policy.lstm_actor(features.unsqueeze(0),
                                                   (layered(rows[:, -2 * size:-size]), layered(rows[:, -size:])))
        mean = policy.action_net(policy.mlp_extractor.forward_actor(output.squeeze(0)))
        return th.cat([mean, flat(hidden), flat(cell)], dim=1).numpy()

    def act(self, obs: np.ndarray) -> np.ndarray:
        import torch as th

        obs = np.asarray(obs, dtype=np.float32)
        if self.hidden is None or len(self.hidden) != len(obs):
            self.reset(len(obs))
        rows = np.concatenate([self.normalise(obs), self.hidden], axis=1)
        with th.no_grad():
            out = self._step(rows) if self.block_rows is None else act_in_blocks(self._step, rows, self.block_rows)
        self.hidden = np.ascontiguousarray(out[:, -2 * self.state_size:], dtype=np.float32)
        return np.clip(out[:, :-2 * self.state_size], -1.0, 1.0).astype(np.float32)


class FrameStackController:
    """A ``--policy-memory framestack:K`` policy: ``inner`` (a :class:`PPOController` of the
    stacked input) acts on each row's last ``frames`` observations side by side, oldest first,
    as SB3's ``VecFrameStack`` stacked them in training (zeros before the episode's first
    observation; :meth:`reset` clears the stack)."""

    def __init__(self, inner: PPOController, frames: int, obs_size: int) -> None:
        if isinstance(frames, bool) or not isinstance(frames, int) or frames < 2:
            raise ValueError(f"frames = {frames!r} is invalid: must be an integer >= 2")
        self.inner, self.frames, self.obs_size = inner, frames, int(obs_size)
        self.stack: np.ndarray | None = None
        """(rows, frames obs_size) float32: the rows' last observations, the newest last."""
        self.name = f"{inner.name}+framestack:{frames}"

    @property
    def rows_independent(self) -> bool:
        return self.inner.rows_independent

    def reset(self, n_robots: int, seed: int | None = None) -> None:
        self.stack = np.zeros((n_robots, self.frames * self.obs_size), dtype=np.float32)
        self.inner.reset(n_robots, seed)

    def act(self, obs: np.ndarray) -> np.ndarray:
        obs = np.asarray(obs, dtype=np.float32)
        if self.stack is None or len(self.stack) != len(obs):
            self.reset(len(obs))
        self.stack = np.concatenate([self.stack[:, self.obs_size:], obs], axis=1)
        return self.inner.act(self.stack)


def memory_controller(model: Any, memory: Any, obs_size: int, **kwargs: Any) -> Any:
    """The controller of ``model`` for ``memory`` (:class:`training.memory.PolicyMemory`):
    :class:`PPOController`, :class:`RecurrentPPOController` or a :class:`FrameStackController`
    around a :class:`PPOController`; ``kwargs`` go to the PPO controller."""
    if memory.kind == "lstm":
        return RecurrentPPOController(model, **kwargs)
    controller = PPOController(model, **kwargs)
    return FrameStackController(controller, memory.frames, obs_size) if memory.kind == "framestack" else controller


def load_policy(path: str | Path, env: SwarmEnv) -> PPOController:
    """The saved PPO model at ``path`` as a controller for ``env`` (see the module docstring).

    Sets torch to one intra-op thread for this process: the policy is a small MLP on N rows,
    for which extra threads only add synchronisation (10x slower on a loaded 2-core machine).
    The network runs on blocks of ``env``'s robot count of rows (``block_rows``).
    """
    import torch as th
    from stable_baselines3 import PPO

    th.set_num_threads(1)
    model_path = model_file(path, selected=True)
    records = RunFolder.read(model_path.parent)
    records.require_backend("sb3", default="sb3")
    stats_path = stats_path_for(model_path)
    records.check_model(model_path)
    if stats_path.exists():
        records.check_model(stats_path)
    check_layout(records.expected_layout(), env.obs_layout, model_path)
    args = records.args or {}
    memory = parse_policy_memory(args.get("policy_memory"))
    algorithm = PPO
    if memory.kind == "lstm":
        from sb3_contrib import RecurrentPPO

        algorithm = RecurrentPPO
    try:
        model = algorithm.load(model_path, device="cpu")
    except (zipfile.BadZipFile, EOFError, KeyError, ValueError, RuntimeError, pickle.UnpicklingError) as exc:
        raise PolicyLoadError(f"{model_path}: not a readable SB3 model archive (empty, truncated or another "
                              f"format): {type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}") from None
    if model.observation_space.shape != (memory.frames * env.obs_layout.size,):
        raise PolicyLayoutError(
            f"model {str(model_path)!r} takes observations of shape {model.observation_space.shape}, "
            f"the env gives ({env.obs_layout.size},)" + (f" x {memory.frames} frames" if memory.frames > 1 else "")
        )
    reference = residual_scale = None
    if args.get("residual"):
        from baselines import make_controller

        reference = make_controller(args["reference"], env.obs_layout, env.config)
        residual_scale = float(args["residual_scale"])
    if memory.kind != "none":  # trained without residual (swarm-train refuses it with memory)
        return memory_controller(model, memory, env.obs_layout.size, normalizer=load_normalizer(stats_path),
                                 block_rows=env.config.n_robots, name=f"ppo:{model_path}")
    return PPOController(
        model,
        normalizer=load_normalizer(stats_path),
        reference=reference,
        residual_scale=residual_scale,
        gate=ParkedGate(float(args.get("residual_gate_clearance_m") or 0.0)) if args.get("residual_gate_parked") else None,
        block_rows=env.config.n_robots,
        name=f"ppo:{model_path}",
    )
