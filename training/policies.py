"""Learned policies as controllers: a saved PPO run folder -> :class:`baselines.base.Controller`.

``load_policy("runs/NAME/model.zip", env)`` returns a controller that

1. checks that ``env``'s observation layout is the one the model was trained on (size, field
   names and ``n_neighbours``, stored in the run folder's ``policy.yml``; for run folders without
   it, derived from ``config.yml``) and raises :class:`PolicyLayoutError` naming both otherwise.
   The policy is per robot, so a different robot count with the same layout (e.g. zero-shot on
   ``dense_20``) is fine;
2. normalises observations with the saved ``VecNormalize`` statistics that belong to the model
   file (``model.zip`` -> ``vecnormalize.pkl``, ``best_model.zip`` -> ``best_vecnormalize.pkl``);
3. takes the deterministic PPO action (the Gaussian mean, clipped to [-1, 1], as ``model.predict(obs,
   deterministic=True)`` gives it);
4. if the run was residual (``args.yml``: ``residual: true``), adds it, scaled by the run's
   ``residual_scale``, to the reference controller's action on the same observation and clips:
   ``clip(reference(obs) + scale * policy(obs), -1, 1)``, exactly as in training (see
   :func:`residual_actions`; with ``residual_gate_parked: true`` the robots that the reference
   has parked at their slots get no correction, unless a sensed neighbour is nearer than
   ``residual_gate_clearance_m``: see :class:`ParkedGate`).

:func:`load_policy` is declared as the ``ppo`` entry point of the group ``swarm_env.policy_loaders``
in ``pyproject.toml`` (so ``swarm-eval --policy ppo:runs/NAME/model.zip`` works; see
:mod:`experiments.policies`); importing this module registers nothing.
"""

from __future__ import annotations

import math
import pickle
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from swarm_env import ObsLayout, SwarmConfig, SwarmEnv

__all__ = [
    "POLICY_FILE",
    "PPOController",
    "ParkedGate",
    "PolicyLayoutError",
    "check_layout",
    "expected_layout",
    "layout_record",
    "load_policy",
    "model_file",
    "run_args",
    "stats_path_for",
]

POLICY_FILE = "policy.yml"
"""Run-folder file with the observation layout (and action semantics) the model expects."""


class PolicyLayoutError(ValueError):
    """The env's observation layout differs from the one a saved model was trained on."""


def layout_record(layout: ObsLayout) -> dict[str, Any]:
    """What a model depends on in the observation layout (written to ``policy.yml``)."""
    return {
        "obs_size": int(layout.size),
        "n_neighbours": int(layout.n_neighbours),
        "obs_fields": list(layout.names),
        "range_bound_m": float(layout.range_bound_m),
        "vector_bound_m": float(layout.vector_bound_m),
    }


def stats_path_for(model_path: Path) -> Path:
    """The ``VecNormalize`` statistics saved with ``model_path`` (``<prefix>vecnormalize.pkl``)."""
    name = model_path.name
    prefix = name[: -len("model.zip")] if name.endswith("model.zip") else f"{model_path.stem}_"
    return model_path.with_name(f"{prefix}vecnormalize.pkl")


def check_layout(expected: dict[str, Any], layout: ObsLayout, model_path: Path | str) -> None:
    """Raise :class:`PolicyLayoutError` unless ``layout`` matches the stored ``expected`` one."""
    actual = layout_record(layout)
    problems = []
    for key in ("obs_size", "n_neighbours"):
        if int(expected[key]) != actual[key]:
            problems.append(f"{key} {expected[key]} (model) != {actual[key]} (env)")
    if list(expected["obs_fields"]) != actual["obs_fields"]:
        problems.append("observation field names/order differ")
    if problems:
        raise PolicyLayoutError(
            f"cannot run the model {str(model_path)!r} on this env: it was trained on observations of size "
            f"{expected['obs_size']} with n_neighbours={expected['n_neighbours']}, but the env gives size "
            f"{actual['obs_size']} with n_neighbours={actual['n_neighbours']} ({'; '.join(problems)}). "
            f"Build the env with n_neighbours={expected['n_neighbours']} (e.g. --set n_neighbours="
            f"{expected['n_neighbours']}); a different robot count with the same layout is fine."
        )


def residual_actions(
    reference_actions: np.ndarray, policy_actions: np.ndarray, scale: float, parked: np.ndarray | None = None
) -> np.ndarray:
    """``clip(reference + scale * clip(policy, -1, 1), -1, 1)`` on (rows, 2) arrays; rows where
    ``parked`` (rows,) is true keep the reference's action (no correction)."""
    correction = scale * np.clip(policy_actions, -1.0, 1.0)
    if parked is not None:
        correction = np.where(np.asarray(parked, dtype=bool)[..., None], 0.0, correction)
    return np.clip(reference_actions + correction, -1.0, 1.0)


def check_gate_reference(controller: Any, name: str) -> None:
    """Raise unless ``controller`` can say which robots it parked (``parked_now``) and reads the
    observations through a ``layout`` (the gate's clearance reads the neighbour fields with it)."""
    if not (hasattr(controller, "parked_now") and hasattr(controller, "layout")):
        raise ValueError(
            f"residual_gate_parked needs a reference controller that parks robots (has parked_now and layout); "
            f"{name!r} does not: use a scripted baseline such as 'potential-field', or gate_parked: false"
        )


@dataclass(frozen=True)
class ParkedGate:
    """Which robots a residual policy leaves uncorrected: those the reference controller has
    parked at their slots (its ``parked_now``), so that a parked robot stays put, except those
    with a sensed neighbour nearer than ``clearance_m``, which keep the correction so that the
    policy can still make room for a robot passing by."""

    clearance_m: float = 0.0
    """Fused neighbour range below which a parked robot keeps its correction, m (0: every parked robot is gated)."""

    def __post_init__(self) -> None:
        value = self.clearance_m
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
            raise ValueError(f"gate clearance_m = {value!r} is invalid: must be a finite number of metres >= 0")

    def rows(self, parked: np.ndarray, obs: np.ndarray, layout: ObsLayout) -> np.ndarray:
        """(rows,) bool: the robots to leave uncorrected, from the reference's (rows,) ``parked``
        and the (rows, size) observations it acted on."""
        parked = np.asarray(parked, dtype=bool)
        if self.clearance_m == 0.0:
            return parked
        sensed = layout.get(obs, "nbr_valid") > 0.5
        crowded = np.any(sensed & (layout.get(obs, "nbr_range_m") < self.clearance_m), axis=1)
        return parked & ~crowded


class PPOController:
    """A PPO policy (shared by all robots) behind the Controller interface.

    ``obs_stats`` is ``(mean, var, clip_obs, epsilon)`` from ``VecNormalize`` or None.  With
    ``reference`` and ``residual_scale`` set, actions are residuals on that controller
    (:func:`residual_actions`); a ``gate`` leaves the robots it parked uncorrected (:class:`ParkedGate`).
    """

    def __init__(
        self,
        model: Any,
        *,
        obs_stats: tuple[np.ndarray, np.ndarray, float, float] | None = None,
        reference: Any = None,
        residual_scale: float | None = None,
        gate: ParkedGate | None = None,
        name: str = "ppo",
    ) -> None:
        if (reference is None) != (residual_scale is None):
            raise ValueError("reference and residual_scale go together (both set for a residual policy)")
        if gate is not None:
            if reference is None:
                raise ValueError("a parked gate needs a residual policy (reference and residual_scale)")
            check_gate_reference(reference, getattr(reference, "name", type(reference).__name__))
        self.model = model
        self.obs_stats = obs_stats
        self.reference = reference
        self.residual_scale = residual_scale
        self.gate = gate
        self.name = name

    @property
    def rows_independent(self) -> bool:
        """The MLP acts row by row (with one torch thread, as :func:`load_policy` sets, a batch
        gives each row's action bit for bit as alone; tested), so this is the reference's."""
        return self.reference is None or bool(getattr(self.reference, "rows_independent", False))

    def reset(self, n_robots: int, seed: int | None = None) -> None:
        if self.reference is not None:
            self.reference.reset(n_robots, seed)

    def normalise(self, obs: np.ndarray) -> np.ndarray:
        if self.obs_stats is None:
            return np.asarray(obs, dtype=np.float32)
        mean, var, clip, eps = self.obs_stats
        return np.clip((obs - mean) / np.sqrt(var + eps), -clip, clip).astype(np.float32)

    def act(self, obs: np.ndarray) -> np.ndarray:
        import torch as th

        obs = np.asarray(obs, dtype=np.float32)
        with th.no_grad():  # the Gaussian mean: what model.predict(deterministic=True) returns, less overhead
            action = self.model.policy.get_distribution(th.as_tensor(self.normalise(obs))).get_actions(deterministic=True)
        action = action.numpy().astype(np.float64)
        if self.reference is not None:
            reference = np.asarray(self.reference.act(obs), dtype=np.float64)
            parked = None if self.gate is None else self.gate.rows(self.reference.parked_now, obs, self.reference.layout)
            return residual_actions(reference, action, self.residual_scale, parked).astype(np.float32)
        return np.clip(action, -1.0, 1.0).astype(np.float32)


def _read_yaml(path: Path) -> dict[str, Any]:
    with open(path, encoding="utf-8") as handle:
        return yaml.safe_load(handle) or {}


def model_file(path: str | Path) -> Path:
    """The model file ``path`` names (a run folder means its ``model.zip``); FileNotFoundError if absent."""
    model_path = Path(path)
    if model_path.is_dir():
        model_path = model_path / "model.zip"
    if not model_path.is_file():
        raise FileNotFoundError(f"no model file at {str(model_path)!r}")
    return model_path


def run_args(folder: Path) -> dict[str, Any]:
    """The run folder's ``args.yml`` ({} for folders without one)."""
    return _read_yaml(folder / "args.yml") if (folder / "args.yml").exists() else {}


def expected_layout(folder: Path) -> dict[str, Any]:
    """The :func:`layout_record` a run folder's model was trained on (``policy.yml``, or from ``config.yml``)."""
    record = folder / POLICY_FILE
    if record.exists():
        return _read_yaml(record)["observation"]
    config_file = folder / "config.yml"
    if not config_file.exists():
        raise FileNotFoundError(
            f"run folder {str(folder)!r} has neither {POLICY_FILE} nor config.yml: cannot tell which "
            "observation layout the model expects"
        )
    config = SwarmConfig.from_yaml(config_file.read_text(encoding="utf-8"))
    return layout_record(SwarmEnv(config).obs_layout)


def load_obs_stats(path: Path) -> tuple[np.ndarray, np.ndarray, float, float] | None:
    """``(mean, var, clip_obs, epsilon)`` from a saved ``VecNormalize`` (None if absent or off)."""
    if not path.exists():
        return None
    with open(path, "rb") as handle:
        vecnorm = pickle.load(handle)
    if not getattr(vecnorm, "norm_obs", True):
        return None
    rms = vecnorm.obs_rms
    return (
        np.asarray(rms.mean, dtype=np.float32),
        np.asarray(rms.var, dtype=np.float32),
        float(vecnorm.clip_obs),
        float(vecnorm.epsilon),
    )


def load_policy(path: str | Path, env: SwarmEnv) -> PPOController:
    """The saved PPO model at ``path`` as a controller for ``env`` (see the module docstring).

    Sets torch to one intra-op thread for this process: the policy is a small MLP on N rows,
    for which extra threads only add synchronisation (10x slower on a loaded 2-core machine).
    """
    import torch as th
    from stable_baselines3 import PPO

    th.set_num_threads(1)
    model_path = model_file(path)
    folder = model_path.parent
    check_layout(expected_layout(folder), env.obs_layout, model_path)
    model = PPO.load(model_path, device="cpu")
    if model.observation_space.shape != (env.obs_layout.size,):
        raise PolicyLayoutError(
            f"model {str(model_path)!r} takes observations of shape {model.observation_space.shape}, "
            f"the env gives ({env.obs_layout.size},)"
        )
    args = run_args(folder)
    reference = residual_scale = None
    if args.get("residual"):
        from baselines import make_controller

        reference = make_controller(args["reference"], env.obs_layout, env.config)
        residual_scale = float(args["residual_scale"])
    return PPOController(
        model,
        obs_stats=load_obs_stats(stats_path_for(model_path)),
        reference=reference,
        residual_scale=residual_scale,
        gate=ParkedGate(float(args.get("residual_gate_clearance_m") or 0.0)) if args.get("residual_gate_parked") else None,
        name=f"ppo:{model_path}",
    )

