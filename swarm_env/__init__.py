"""swarm-env: a PettingZoo environment for swarm formation control of small mobile robots.

Quick start::

    import swarm_env
    env = swarm_env.parallel_env()                     # default scenario "four_nodes_10"
    obs, infos = env.reset(seed=0)
    while env.agents:
        actions = {a: env.action_space(a).sample() for a in env.agents}
        obs, rewards, terminations, truncations, infos = env.step(actions)

``parallel_env(scenario=..., n_robots=..., **overrides)`` builds any named scenario (see
``swarm_env.SCENARIOS``) with any config field overridden by its flat name
(``activation="simultaneous"``, ``noise=False``, ``max_cycles=300``).  ``env(...)`` gives the
AEC form.  ``action_type="discrete"`` makes every action an index into ``action_table(config)``
(docs/actions.md).  ``vector_env(n_envs=M, ...)`` runs M copies as one batch of arrays
(training, sweeps; a Gymnasium vector env); ``torchrl_env(n_envs=M, ...)`` is that batch as a TorchRL ``EnvBase``
(optional extra ``torchrl``).
``register_task(name, cls)`` adds a task (extra reward terms, observation fields, a termination
rule: :mod:`swarm_env.tasks`, docs/tasks.md), selected with ``task=name``.
The environment is registered as ``swarm_env/SwarmFormation-v0`` for
``pettingzoo.make("parallel", ...)`` where the installed PettingZoo has a registry.
"""

from __future__ import annotations

import numbers
from typing import Any

import pettingzoo
from pettingzoo.utils.conversions import parallel_to_aec_wrapper
from pettingzoo.utils.wrappers import OrderEnforcingWrapper

from .actuation import action_table
from .config import RobotType, SwarmConfig
from .env import ENV_NAME, SwarmEnv
from .observation import ObsLayout, obs_layout
from .robots import RobotParams, robot_params
from .scenarios import DEFAULT_SCENARIO, SCENARIOS, scenario_config
from .tasks import ObsField, Task, TaskObservation, TaskStep, known_task_names, register_task
from .vector import SwarmVectorEnv

__all__ = [
    "ENV_NAME",
    "ENV_ID",
    "SCENARIOS",
    "ObsField",
    "ObsLayout",
    "RobotParams",
    "RobotType",
    "SwarmConfig",
    "SwarmEnv",
    "SwarmVectorEnv",
    "Task",
    "TaskObservation",
    "TaskStep",
    "action_table",
    "env",
    "known_task_names",
    "make_config",
    "obs_layout",
    "parallel_env",
    "register_task",
    "robot_params",
    "torchrl_env",
    "vector_env",
]
__version__ = "0.2.0"

ENV_ID = "swarm_env/SwarmFormation-v0"


def make_config(
    scenario: str = DEFAULT_SCENARIO,
    *,
    n_robots: int | None = None,
    config: SwarmConfig | None = None,
    **overrides: Any,
) -> SwarmConfig:
    """The configuration ``parallel_env`` would use: a preset (or ``config``) plus overrides."""
    base = config if config is not None else scenario_config(scenario, n_robots)
    if config is not None and n_robots is not None and n_robots != config.n_robots:
        from .scenarios import scale

        base = scale(config, n_robots)
    return base.with_overrides(**overrides) if overrides else base


def parallel_env(
    scenario: str = DEFAULT_SCENARIO,
    *,
    n_robots: int | None = None,
    render_mode: str | None = None,
    config: SwarmConfig | None = None,
    **overrides: Any,
) -> SwarmEnv:
    """A new parallel environment of the named scenario (or ``config``) with overrides."""
    return SwarmEnv(make_config(scenario, n_robots=n_robots, config=config, **overrides), render_mode=render_mode)


def vector_env(
    scenario: str = DEFAULT_SCENARIO,
    *,
    n_envs: int,
    n_robots: int | None = None,
    config: SwarmConfig | None = None,
    autoreset_mode: str = "disabled",
    physics: str = "exact",
    sensing: str = "exact",
    n_workers: int = 1,
    **overrides: Any,
) -> SwarmVectorEnv:
    """``n_envs`` independent copies of :func:`parallel_env`'s swarm, stepped together on arrays.

    Copy m behaves exactly like ``parallel_env(...)`` reset with its own seed (see
    :mod:`swarm_env.vector`); for many copies in one process this is several times faster.
    A ``gymnasium.vector.VectorEnv``; ``autoreset_mode="same_step"`` restarts ended copies
    within ``step``.  ``physics="shared"`` steps the copies side by side in shared pymunk spaces
    (faster for many copies, equal to the exact path up to the last bits; see
    :mod:`swarm_env.vector`).  ``sensing="fast"`` draws every copy's sensor noise from one
    generator and wraps angles by arithmetic (faster; copy m is then no longer ``parallel_env``
    with its seed; see :mod:`swarm_env.vector`; with ``n_workers`` each worker's group has its own stream).  ``n_workers=W > 1`` steps the copies in W worker processes, W
    groups at once, with the same API and numbers (a :class:`~swarm_env.processes.ProcessVectorEnv`).
    """
    if isinstance(n_workers, bool) or not isinstance(n_workers, numbers.Integral) or n_workers < 1:
        raise ValueError(f"n_workers = {n_workers!r} is invalid: must be an integer >= 1 (1: no worker processes)")
    engine = SwarmVectorEnv if n_workers == 1 else _process_vector_env(int(n_workers))
    built = make_config(scenario, n_robots=n_robots, config=config, **overrides)
    if n_workers > 1 and built.control.action_type == "discrete":
        raise ValueError(f"n_workers = {n_workers}: worker processes take continuous actions only (their shared "
                         "action buffer is (M, N, 2) floats); use n_workers=1 with action_type='discrete'")
    if n_workers > 1 and built.control.message_dim:
        raise ValueError(f"n_workers = {n_workers}: worker processes take (M, N, 2) actions only (their shared action "
                         f"buffer has no message columns); use n_workers=1 with message_dim = {built.control.message_dim}")
    return engine(built, n_envs=n_envs, autoreset_mode=autoreset_mode, physics=physics, sensing=sensing)


def _process_vector_env(n_workers: int) -> Any:
    """:class:`~swarm_env.processes.ProcessVectorEnv` with ``n_workers``, built as ``SwarmVectorEnv``
    is (its module, which starts processes, is imported only when asked for)."""
    from functools import partial

    from .processes import ProcessVectorEnv

    return partial(ProcessVectorEnv, n_workers=n_workers)


def torchrl_env(
    scenario: str = DEFAULT_SCENARIO,
    *,
    n_envs: int,
    n_robots: int | None = None,
    config: SwarmConfig | None = None,
    device: Any = "cpu",
    physics: str = "exact",
    sensing: str = "exact",
    categorical_actions: bool = True,
    group_by: str = "all",
    **overrides: Any,
) -> Any:
    """A TorchRL ``EnvBase`` over ``n_envs`` copies of the swarm (batch size ``[n_envs]``, one
    group ``"robots"`` of N agents, or with ``group_by="type"`` one group per robot type, the
    global ``state``); see :mod:`swarm_env.torchrl`.
    With ``action_type="discrete"`` the actions are ``Categorical`` indices, or ``OneHot`` vectors
    with ``categorical_actions=False`` (TorchRL's VMAS convention).
    Needs the optional extra: ``pip install -c constraints.txt -e ".[torchrl]"``."""
    from .torchrl import SwarmTorchRLEnv

    return SwarmTorchRLEnv(make_config(scenario, n_robots=n_robots, config=config, **overrides), n_envs=n_envs,
                           device=device, physics=physics, sensing=sensing, categorical_actions=categorical_actions, group_by=group_by)


class _CheckedAEC(parallel_to_aec_wrapper):
    """PettingZoo's ``parallel_to_aec`` that checks each action when it is given: a bad one is
    refused at once (ValueError naming the agent), nothing is stored, and the env stays usable
    (the plain conversion took it and failed only when the cycle's last agent stepped)."""

    def step(self, action: Any) -> None:
        agent = self.agent_selection
        if not (self.terminations.get(agent) or self.truncations.get(agent)):
            self.env.check_action(agent, action)  # None, the dead agents' action, included
        super().step(action)


def env(
    scenario: str = DEFAULT_SCENARIO,
    *,
    n_robots: int | None = None,
    render_mode: str | None = None,
    config: SwarmConfig | None = None,
    **overrides: Any,
) -> pettingzoo.AECEnv:
    """The AEC form of :func:`parallel_env` (PettingZoo's ``parallel_to_aec``, with each action
    checked when it is given)."""
    par = parallel_env(scenario, n_robots=n_robots, render_mode=render_mode, config=config, **overrides)
    return OrderEnforcingWrapper(_CheckedAEC(par))  # as parallel_to_aec wraps its conversion


if hasattr(pettingzoo, "register"):  # the registry arrived in PettingZoo 1.28
    if ENV_ID not in pettingzoo.parallel_registry:
        pettingzoo.register("parallel", ENV_ID, entry_point=parallel_env)
        pettingzoo.register("aec", ENV_ID, entry_point=env)
