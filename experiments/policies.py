"""Policy specs: the text that names a controller on the command line, and episodes of it.

``NAME``
    a scripted controller from ``baselines.REGISTRY`` (``zero``, ``random``, ``potential-field``,
    ...).
``PREFIX:PATH``
    a trained policy: the loader registered for ``PREFIX`` builds it, ``loader(PATH, env)``,
    returning an object with the :class:`baselines.base.Controller` interface.  Loaders come
    from two places, both explicit (nothing registers itself on import):

    - the entry-point group ``swarm_env.policy_loaders`` (:data:`LOADER_GROUP`) of the installed
      distributions, read on first use; this package's ``pyproject.toml`` declares
      ``ppo = "training.policies:load_policy"`` (SB3 run folders and models),
      ``rllib = "training.rllib_backend:load_policy"`` and
      ``benchmarl = "training.benchmarl_backend:load_policy"`` (run folders of those backends;
      their extras must be installed).  Being package metadata, it is found in spawned
      worker processes too;
    - :func:`register_loader` for programmatic use (tests, notebooks).  Such a loader lives in
      the calling process only: jobs run in worker processes do not see it.

:func:`run_episode` and :func:`run_episodes` resolve a spec to a controller (:func:`make_policy`)
and hand it to the recorder, :mod:`swarm_env.episodes`.

Not here: the controllers (``baselines``), the PPO loader (``training.policies``) or the
recording of an episode (:mod:`swarm_env.episodes`).
"""

from __future__ import annotations

import functools
import os
from collections.abc import Callable, Sequence
from importlib.metadata import EntryPoint, entry_points
from typing import Any

from swarm_env import SwarmConfig
from swarm_env.env import SwarmEnv
from swarm_env.episodes import EpisodeResult, record_episode, record_episodes

__all__ = [
    "LOADER_GROUP",
    "PolicyLoader",
    "loader_prefixes",
    "make_policy",
    "policy_forms",
    "policy_load_error",
    "policy_loader",
    "policy_spec_error",
    "register_loader",
    "run_episode",
    "run_episodes",
    "validate_policy_spec",
]

LOADER_GROUP = "swarm_env.policy_loaders"
"""Entry-point group of the ``PREFIX:PATH`` loaders: name = prefix, value = ``module:function``."""

PolicyLoader = Callable[[str, SwarmEnv], Any]
"""``(path, env) -> Controller``: builds a controller from a saved model for this env."""

_registered: dict[str, PolicyLoader] = {}
"""Loaders given to :func:`register_loader` in this process, by prefix."""


def register_loader(prefix: str, loader: PolicyLoader) -> None:
    """Make ``PREFIX:PATH`` specs load through ``loader(path, env)`` in this process (it takes
    precedence over an entry point of the same name)."""
    if not isinstance(prefix, str) or not prefix or ":" in prefix:
        raise ValueError(f"loader prefix {prefix!r} is invalid: a non-empty name without ':'")
    if not callable(loader):
        raise ValueError(f"loader for prefix {prefix!r} is not callable: {loader!r}")
    _registered[prefix] = loader


@functools.cache
def _entry_points() -> dict[str, EntryPoint]:
    """The declared loaders by prefix (read once per process: metadata does not change)."""
    return {point.name: point for point in entry_points(group=LOADER_GROUP)}


def loader_prefixes() -> list[str]:
    """Every prefix a ``PREFIX:PATH`` spec may use, sorted."""
    return sorted({*_registered, *_entry_points()})


def policy_loader(prefix: str) -> PolicyLoader:
    """The loader of ``PREFIX:PATH`` specs: the registered one, else the entry point's (loaded now);
    ``ValueError`` naming the prefix, and the entry point if it fails to load."""
    if prefix in _registered:
        return _registered[prefix]
    point = _entry_points().get(prefix)
    if point is None:
        raise ValueError(f"unknown policy prefix {prefix!r}: no loader registered; valid policies: {policy_forms()}")
    try:
        loader = point.load()
    except (ImportError, AttributeError) as exc:
        raise ValueError(
            f"policy prefix {prefix!r}: its loader, the entry point {point.value!r} of group "
            f"{LOADER_GROUP!r}, failed to load: {exc}"
        ) from exc
    if not callable(loader):
        raise ValueError(f"policy prefix {prefix!r}: the entry point {point.value!r} is not callable")
    return loader


def _registry() -> dict[str, Any]:
    from baselines import REGISTRY

    return REGISTRY


def policy_forms() -> str:
    """Human-readable list of the valid policy specs (for error messages and --help)."""
    names = ", ".join(sorted(_registry()))
    hooks = ", ".join(f"{p}:PATH" for p in loader_prefixes())
    return f"a controller name ({names}) or a trained policy ({hooks})"


def validate_policy_spec(spec: str) -> None:
    """Raise ``ValueError`` (or ``FileNotFoundError``) if ``spec`` cannot be resolved.

    Cheap: checks the name, the prefix's loader and the path's existence, loads no model.
    """
    if not isinstance(spec, str) or not spec:
        raise ValueError(f"policy spec {spec!r} is invalid; valid policies: {policy_forms()}")
    if spec in _registry():
        return
    prefix, sep, path = spec.partition(":")
    if not sep or not prefix:
        raise ValueError(f"unknown policy {spec!r}; valid policies: {policy_forms()}")
    if prefix not in loader_prefixes():
        raise ValueError(f"unknown policy prefix {prefix!r} in {spec!r}; valid policies: {policy_forms()}")
    if not path:
        raise ValueError(f"policy {spec!r} names no path: use {prefix}:PATH")
    if not os.path.exists(path):
        raise FileNotFoundError(f"policy {spec!r}: path {path!r} does not exist")
    policy_loader(prefix)


def policy_spec_error(spec: str) -> str | None:
    """Why ``spec`` cannot be resolved, ending with the valid forms (for a CLI's error), or None."""
    try:
        validate_policy_spec(spec)
    except (ValueError, FileNotFoundError) as exc:
        return str(exc) if "valid" in str(exc) else f"{exc}; valid policies: {policy_forms()}"
    return None


def policy_load_error(spec: str, config: SwarmConfig) -> str | None:
    """Why the policy ``spec`` cannot be built for ``config`` (a missing, empty, truncated or
    foreign model file, broken statistics, a run folder whose files disagree, a layout the model
    was not trained on), in one line; None if it can.  The CLIs call it before any episode runs."""
    problem = policy_spec_error(spec)
    if problem or spec in _registry():
        return problem
    env = SwarmEnv(config)
    try:
        make_policy(spec, env)
    except (ValueError, OSError, ImportError) as exc:  # ImportError: a loader's optional extra is missing
        return f"policy {spec!r}: {str(exc).splitlines()[0]}"
    finally:
        env.close()
    return None


def make_policy(spec: str, env: SwarmEnv) -> Any:
    """The controller a policy spec names, built for ``env`` (see the module docstring)."""
    validate_policy_spec(spec)
    registry = _registry()
    if spec in registry:
        return registry[spec](env.obs_layout, env.config)
    prefix, _, path = spec.partition(":")
    return policy_loader(prefix)(path, env)


def run_episode(
    config: SwarmConfig,
    spec: str,
    seed: int,
    *,
    record_frames: bool = False,
    max_steps: int | None = None,
) -> EpisodeResult:
    """One episode of the policy ``spec`` on ``config`` from ``seed``, recorded (labelled ``spec``;
    ``record_frames`` and ``max_steps`` as in :func:`swarm_env.episodes.record_episode`)."""
    env = SwarmEnv(config, render_mode="rgb_array" if record_frames else None)
    try:
        controller = make_policy(spec, env)
        return record_episode(config, controller, seed, label=spec, record_frames=record_frames, max_steps=max_steps, env=env)
    finally:
        env.close()


def run_episodes(
    config: SwarmConfig, spec: str, seeds: Sequence[int], *, max_steps: int | None = None
) -> list[EpisodeResult]:
    """:func:`run_episode` for each of ``seeds``, the same results bit for bit (tested), but for a
    policy whose rows are independent all episodes are stepped together in one
    :class:`~swarm_env.SwarmVectorEnv`, one controller call per step for all of them."""
    env = SwarmEnv(config)
    try:
        controller = make_policy(spec, env)
        return record_episodes(config, controller, seeds, label=spec, max_steps=max_steps, env=env)
    finally:
        env.close()
