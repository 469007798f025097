"""The swarm as a BenchMARL task family: one task per scenario, so that BenchMARL's algorithms
(MAPPO, IPPO, MASAC, MADDPG, ...) run on it.

::

    from benchmarl.algorithms import MappoConfig
    from benchmarl.experiment import Experiment, ExperimentConfig
    from benchmarl.models.mlp import MlpConfig
    from training.benchmarl_tasks import SwarmTask

    task = SwarmTask.FOUR_NODES_10.get_task(config={"max_cycles": 600})   # overrides by flat name
    experiment = Experiment(task=task, algorithm_config=MappoConfig.get_from_yaml(),
                            model_config=MlpConfig.get_from_yaml(), seed=0,
                            config=ExperimentConfig.get_from_yaml())
    experiment.run()

A task's ``config`` holds ``swarm_env`` config overrides by flat field name (``max_cycles``,
``noise``, ``n_robots``, ``collision_weight``, ...; :func:`swarm_env.make_config`), or a whole
``SwarmConfig.to_dict()`` under ``"swarm_config"``, and the training env's engine under
``"physics"`` (``exact``, the default, or ``shared``; the evaluation env is always exact), its
sensing path under ``"sensing"`` (``exact``, the default, or ``fast``; the evaluation env always
senses exactly), and the
agent groups under ``"group_by"``: ``all`` (the default, one group ``"robots"``, so one policy
shared by every robot) or ``type`` (one group per robot type, named after it: BenchMARL trains
one policy per type; :func:`swarm_env.torchrl.agent_groups`); no YAML file is needed (``get_task()`` without a config means the scenario's defaults).  Each env BenchMARL
asks for is :func:`swarm_env.torchrl_env` with ``num_envs`` copies in one batch (the
"vectorised" path of BenchMARL, like VMAS: no ``SerialEnv``).  The config's ``action_type`` decides
the actions: ``continuous`` (the default) supports BenchMARL's continuous algorithms,
``discrete`` (``Categorical`` indices into ``swarm_env.action_table``, as BenchMARL's VMAS tasks
give them) its discrete ones (QMIX, VDN, IQL) and the discrete variants of MAPPO, IPPO, MASAC,
ISAC: BenchMARL picks the variant from what the task supports.  Specs:
one group ``"robots"`` (or one per type); observation ``("robots", "observation")``; infos
``("robots", "info", ...)`` (logged by BenchMARL); the global ``state`` (MAPPO's and MASAC's
centralised critics take it); done flags per copy, which BenchMARL expands to the group.

The env of a task is seeded with BenchMARL's experiment seed (copy seeds
:func:`swarm_env.vector.copy_seeds`); the evaluation env gets ``seed +``
:data:`EVAL_SEED_OFFSET`, apart from the training copies.
"""

from __future__ import annotations

import copy
from collections.abc import Callable
from typing import Any

import swarm_env
from swarm_env import SCENARIOS
from swarm_env.config import ActionType

from .extras import require_extra
from .hyperparameters import (GROUP_BY_CHOICES, PHYSICS_CHOICES, SENSING_CHOICES, check_physics_available,
                              check_sensing_available)

require_extra("the BenchMARL task family", "benchmarl", "benchmarl.environments.common", "torchrl.data", "torchrl.envs")

from benchmarl.environments.common import Task, TaskClass  # noqa: E402 - after the check of the extra
from torchrl.data import Composite  # noqa: E402
from torchrl.envs import EnvBase  # noqa: E402

from swarm_env.torchrl import agent_groups  # noqa: E402

__all__ = ["ENV_NAME", "EVAL_SEED_OFFSET", "SwarmTask", "SwarmTaskClass", "task_for"]

ENV_NAME = "swarm"
"""BenchMARL's environment name of the family (``swarm/four_nodes_10``)."""

EVAL_SEED_OFFSET = 100_000
"""The evaluation env (``num_envs == evaluation_episodes`` and built first) is seeded apart."""


class SwarmTaskClass(TaskClass):
    """One swarm scenario with config overrides, as BenchMARL's TaskClass."""

    def __init__(self, name: str, config: dict[str, Any] | None) -> None:
        super().__init__(name=name, config=dict(config or {}))
        self._built = 0

    @property
    def scenario(self) -> str:
        return self.name.lower()

    @property
    def physics(self) -> str:
        """The training env's engine, ``config["physics"]``: ``exact`` (default) or ``shared``
        (:data:`training.hyperparameters.PHYSICS_CHOICES`); ValueError for another value."""
        return self._engine_choice("physics", PHYSICS_CHOICES)

    @property
    def sensing(self) -> str:
        """The training env's sensing path, ``config["sensing"]``: ``exact`` (default) or ``fast``
        (:data:`training.hyperparameters.SENSING_CHOICES`); ValueError for another value."""
        return self._engine_choice("sensing", SENSING_CHOICES)

    def _engine_choice(self, key: str, choices: tuple[str, ...]) -> str:
        """``config[key]`` (default ``exact``) if one of ``choices``, else a ValueError naming the task and key."""
        value = self.config.get(key, "exact")
        if value not in choices:
            raise ValueError(f"task {ENV_NAME}/{self.scenario}: {key} = {value!r} is invalid; "
                             f"must be one of {', '.join(choices)}")
        return value

    @property
    def group_by(self) -> str:
        """The agent groups, ``config["group_by"]``: ``all`` (default, one group of every robot) or
        ``type`` (one group per robot type); ValueError for another value."""
        group_by = self.config.get("group_by", "all")
        if group_by not in GROUP_BY_CHOICES:
            raise ValueError(f"task {ENV_NAME}/{self.scenario}: group_by = {group_by!r} is invalid; "
                             f"must be one of {', '.join(GROUP_BY_CHOICES)}")
        return group_by

    def swarm_config(self) -> swarm_env.SwarmConfig:
        """The env config of the task (checked: bad overrides raise ``ValueError`` naming the field).

        ``config["swarm_config"]`` (a ``SwarmConfig.to_dict()``) replaces the scenario's preset;
        the other keys are overrides by flat field name.
        """
        overrides = copy.deepcopy(self.config)
        overrides.pop("physics", None)
        overrides.pop("sensing", None)
        overrides.pop("group_by", None)
        whole = overrides.pop("swarm_config", None)
        base = swarm_env.SwarmConfig.from_dict(whole) if whole is not None else None
        return swarm_env.make_config(self.scenario, config=base, **overrides)

    def get_env_fun(self, num_envs: int, continuous_actions: bool, seed: int | None, device: Any) -> Callable[[], EnvBase]:
        config = self.swarm_config()
        if continuous_actions != (config.control.action_type is ActionType.CONTINUOUS):
            asked, has = ("continuous", "discrete") if continuous_actions else ("discrete", "continuous")
            raise ValueError(f"task {ENV_NAME}/{self.scenario}: {asked} actions asked for, but the config has "
                             f"action_type = {has!r} (set action_type={asked}, or use a {has}-action algorithm)")
        check_physics_available(self.physics)
        check_sensing_available(self.sensing)
        # BenchMARL builds the evaluation env first: seed it apart from the training copies.
        evaluation = self._built == 0
        env_seed = None if seed is None else int(seed) + (EVAL_SEED_OFFSET if evaluation else 0)
        # the evaluation env steps the exact physics whatever the training env's engine
        physics = "exact" if evaluation else self.physics
        sensing = "exact" if evaluation else self.sensing  # and senses exactly
        group_by = self.group_by
        self._built += 1

        def make() -> EnvBase:
            from swarm_env.torchrl import SwarmTorchRLEnv

            # exact: the call as before the physics choice existed (the documented runs)
            extra = {} if physics == "exact" else {"physics": physics}
            if sensing != "exact":
                extra["sensing"] = sensing
            if group_by != "all":
                extra["group_by"] = group_by
            env = SwarmTorchRLEnv(config, n_envs=num_envs, device=device, **extra)
            if env_seed is not None:
                env.set_seed(env_seed)
            return env

        return make

    def supports_continuous_actions(self) -> bool:
        return self.swarm_config().control.action_type is ActionType.CONTINUOUS

    def supports_discrete_actions(self) -> bool:
        return self.swarm_config().control.action_type is ActionType.DISCRETE

    def has_render(self, env: EnvBase) -> bool:
        return False

    def max_steps(self, env: EnvBase) -> int:
        return int(self.swarm_config().episode.max_cycles)

    def group_map(self, env: EnvBase) -> dict[str, list[str]]:
        base = getattr(env, "base_env", env)
        return dict(base.group_map)

    def observation_spec(self, env: EnvBase) -> Composite:
        spec = env.full_observation_spec_unbatched.clone()
        for group in self.group_map(env):
            if "info" in spec[group].keys():
                del spec[(group, "info")]
        for key in ("state", "info"):
            if key in spec.keys():
                del spec[key]
        return spec

    def info_spec(self, env: EnvBase) -> Composite | None:
        spec = env.full_observation_spec_unbatched.clone()
        groups = self.group_map(env)
        if not all("info" in spec[g].keys() for g in groups):
            return None
        for group in groups:
            del spec[(group, "observation")]
        for key in ("state", "info"):
            if key in spec.keys():
                del spec[key]
        return spec

    def state_spec(self, env: EnvBase) -> Composite | None:
        return Composite({"state": env.full_observation_spec_unbatched["state"].clone()})

    def action_spec(self, env: EnvBase) -> Composite:
        return env.full_action_spec_unbatched

    def action_mask_spec(self, env: EnvBase) -> Composite | None:
        return None

    @staticmethod
    def env_name() -> str:
        return ENV_NAME


def _task_members() -> dict[str, None]:
    return {name.upper(): None for name in SCENARIOS}


class _SwarmTaskBase(Task):
    @staticmethod
    def associated_class() -> type[SwarmTaskClass]:
        return SwarmTaskClass

    def get_task(self, config: dict[str, Any] | None = None) -> SwarmTaskClass:
        """The task with ``config`` overrides (none: the scenario's defaults; no YAML is read)."""
        return SwarmTaskClass(name=self.name, config=config)


SwarmTask = _SwarmTaskBase("SwarmTask", _task_members())
"""The task family: one member per scenario (``SwarmTask.FOUR_NODES_10``, ``SwarmTask.DENSE_20``, ...)."""
SwarmTask.__doc__ = "BenchMARL tasks of the swarm, one per scenario of ``swarm_env.SCENARIOS``."


def task_for(scenario: str, overrides: dict[str, Any] | None = None) -> SwarmTaskClass:
    """The task of ``scenario`` with config ``overrides``; ``ValueError`` naming the valid scenarios."""
    if scenario not in SCENARIOS:
        raise ValueError(f"scenario = {scenario!r} is invalid; valid: {', '.join(sorted(SCENARIOS))}")
    task = SwarmTask[scenario.upper()].get_task(config=dict(overrides or {}))
    task.swarm_config()  # check the overrides now
    task.physics  # noqa: B018 - and the engine choice
    task.sensing  # noqa: B018 - and the sensing path
    agent_groups(task.swarm_config(), task.group_by)  # and the groups (a type may not name one)
    return task
